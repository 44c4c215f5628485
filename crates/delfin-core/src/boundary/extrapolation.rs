//! Ghost values from the fluid: Shepard-interpolated pressure with the body force and the wall
//! acceleration, density from the inverse equation of state, and the wall condition on the
//! velocity.
//!
//! Adami, Hu & Adams (2012), JCP 231:7057, Eq. 22–23 and 27; docs/theory.md §11.2–11.3:
//! `p_g = Σ_f [p_f + ρ_f (f − a_g)·(r_g − r_f)] W_gf / Σ_f W_gf`, `ũ_g = Σ_f u_f W_gf / Σ_f W_gf`;
//! no-slip `u_g = 2 u_w − ũ_g`; free-slip mirrors only the normal component,
//! `u_g = ũ_g + 2 [(u_w − ũ_g)·n] n` (Marrone et al. 2011, CMAME 200:1526). The ghost's density
//! gradient is the one the extrapolation assumes, `∇ρ_g = ρ_g (f − a_g)/c0²` for the linear
//! equation of state, so that the δ-term sees a consistent hydrostatic field. The pass also
//! keeps `q_g = Σ_f ρ_f (r_g − r_f) W_gf / Σ_f W_gf`, by which `p_g` follows `a_g`, for the
//! free bodies' stage solve (`added_mass.rs`).

use super::{Ghosts, Slip};
use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::neighbours::NeighbourList;
use crate::pairs::pair_geometry;
use crate::smoothing::Lengths;
use crate::vector::{dot, Vector};
use rayon::prelude::*;

/// Inputs of the extrapolation pass. Ghost `g` is row `n_fluid + g` of `list`, whose sources
/// are the fluid (indices below `n_fluid`) followed by the ghosts.
pub(crate) struct ExtrapolationInputs<'a, const D: usize, L> {
    pub domain: &'a Domain<D>,
    pub list: &'a NeighbourList,
    pub n_fluid: usize,
    pub lengths: L,
    pub x: &'a [Vector<D>],
    pub u: &'a [Vector<D>],
    pub rho: &'a [f64],
    pub p: &'a [f64],
    pub body_force: Vector<D>,
    pub rho0: f64,
    pub c0: f64,
    /// Wall condition per body.
    pub slip: &'a [Slip],
}

/// Fills the ghosts' pressure, density, velocity, density gradient and fluid support.
pub(crate) fn extrapolate<K: Kernel<D>, const D: usize, L: Lengths>(
    inp: &ExtrapolationInputs<D, L>,
    ghosts: &mut Ghosts<D>,
) {
    let Ghosts {
        body,
        position,
        normal,
        wall_velocity,
        wall_acceleration,
        pressure,
        pressure_per_acceleration,
        density,
        velocity,
        density_gradient,
        support,
        ..
    } = ghosts;
    let c2 = inp.c0 * inp.c0;
    pressure
        .par_iter_mut()
        .zip(density.par_iter_mut())
        .zip(velocity.par_iter_mut())
        .zip(density_gradient.par_iter_mut())
        .zip(support.par_iter_mut())
        .zip(pressure_per_acceleration.par_iter_mut())
        .enumerate()
        .for_each(|(g, (((((p_g, rho_g), u_g), grad_g), support_g), q_g))| {
            let xg = &position[g];
            let mut f_minus_a = [0.0; D];
            for k in 0..D {
                f_minus_a[k] = inp.body_force[k] - wall_acceleration[g][k];
            }
            let mut sum_w = 0.0;
            let mut sum_p = 0.0;
            let mut sum_u = [0.0; D];
            let mut sum_q = [0.0; D];
            for &j in inp.list.of(inp.n_fluid + g) {
                let j = j as usize;
                if j >= inp.n_fluid {
                    continue;
                }
                let h = inp.lengths.pair(inp.n_fluid + g, j);
                let (r_gj, _r, w, _f) = pair_geometry::<K, D>(inp.domain, xg, &inp.x[j], h);
                sum_w += w;
                sum_p += w * (inp.p[j] + inp.rho[j] * dot(&f_minus_a, &r_gj));
                for k in 0..D {
                    sum_u[k] += w * inp.u[j][k];
                    sum_q[k] += w * inp.rho[j] * r_gj[k];
                }
            }
            let uw = &wall_velocity[g];
            *support_g = sum_w;
            if sum_w > 0.0 {
                *p_g = sum_p / sum_w;
                for k in 0..D {
                    sum_u[k] /= sum_w;
                    q_g[k] = sum_q[k] / sum_w;
                }
            } else {
                *p_g = 0.0;
                *q_g = [0.0; D];
                sum_u = *uw;
            }
            *rho_g = inp.rho0 + *p_g / c2;
            match inp.slip[body[g] as usize] {
                Slip::NoSlip => {
                    for k in 0..D {
                        u_g[k] = 2.0 * uw[k] - sum_u[k];
                    }
                }
                Slip::FreeSlip => {
                    let n_g = &normal[g];
                    let mut d = [0.0; D];
                    for k in 0..D {
                        d[k] = uw[k] - sum_u[k];
                    }
                    let dn = 2.0 * dot(&d, n_g);
                    for k in 0..D {
                        u_g[k] = sum_u[k] + dn * n_g[k];
                    }
                }
            }
            for k in 0..D {
                grad_g[k] = *rho_g * f_minus_a[k] / c2;
            }
        });
}
