//! Forces of the fluid on the ghosts, pair by pair, so that the loads on a body are minus the
//! pair forces its ghosts exert on the fluid (docs/theory.md §12.1):
//! `F_g = Σ_i m_i [ ((p_i + p_g)/ρ_i) ∇_i W_ig V_g − K ν (ρ0/ρ_i) π_ig ∇_i W_ig V_g ]`, the pair
//! terms of δ⁺-SPH's momentum equation (Sun et al. 2017, CMAME 315:25, Eq. 3) in their symmetric
//! form (or Morris et al. 1997's viscous pair form, `2ν (ρ0/ρ_i) u_ig (r_ig·∇_i W_ig)/r² V_g`,
//! where the scheme takes it, or the corrected form's `φ_ig π_ig`, `φ_ig = C_i(e_ig)` the
//! fluid particle's fourth-moment correction, `viscosity.rs`; its pair force lies along r_ig as
//! Monaghan's, so the torque about the body needs no lever). Tensile-instability control (`p_g − p_i` where `p_i < 0`, Sun et al. 2018, AOR 72:60,
//! Eq. 9) stabilises the fluid particle's own acceleration; applied to the loads it would erase
//! the suction behind a body (measured: the towed cylinder's pressure drag at Re = 40 drops by
//! a third), so the loads keep `p_i + p_g`, as docs/theory.md §12.1–12.2 writes them. With TIC off the
//! loads equal minus the fluid's momentum change exactly.
//!
//! With TIC on, a closed body ([`super::Body::closed`]) whose surface pressure p̄ is negative
//! has it removed from every pair, `p_i + p_g − 2p̄`. In the continuum a uniform pressure
//! exerts no load on a closed body, but the pair sum of a uniform pressure is not zero where
//! the fluid next to the body is unevenly spaced (at the rear of a towed cylinder the
//! particles come closer to the wall than at the front). Where the pressure is positive, the
//! symmetric form holds and the fluid feels that same uneven sum and settles until it balances
//! (a disc at rest in a hydrostatic tank gets its buoyancy from the plain sum), so a positive
//! p̄ is left in. Under tension TIC removes the sum from the fluid's own equation, and the pair
//! sum of the level is pure error; under TIC the level also drifts negative (the towed
//! cylinder's tank settles near p = −1.3 ρU²), and that level alone added 0.15 to the
//! cylinder's pressure drag at Re = 100, D/Δx = 30 (docs/validation.md). The removal is the
//! same for every pair of the body, so that it stays zero in the continuum. With TIC off
//! nothing is removed, so that momentum stays conserved to round-off.

use super::{Boundary, Ghosts};
use crate::dimension::{Dim, Rotations};
use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::neighbours::NeighbourList;
use crate::pairs::pair_geometry;
use crate::smoothing::Lengths;
use crate::vector::{dot, norm2, Vector};
use crate::viscosity::{correction_at, Correction, Viscosity};
use rayon::prelude::*;

/// Inputs of the loads pass (the same arrays the rates pass reads, fluid then ghosts).
pub(crate) struct LoadInputs<'a, const D: usize, L> {
    pub domain: &'a Domain<D>,
    pub list: &'a NeighbourList,
    pub n_fluid: usize,
    pub lengths: L,
    pub x: &'a [Vector<D>],
    pub u: &'a [Vector<D>],
    pub rho: &'a [f64],
    pub p: &'a [f64],
    pub mass: &'a [f64],
    pub volume: &'a [f64],
    /// K ν ρ0 (or α h c0 ρ0, at the fluid particle's h).
    pub viscosity: Viscosity,
    /// With the corrected viscous term, the fluid's fourth-moment corrections (the rates
    /// pass's); empty otherwise.
    pub viscous_correction: &'a [Correction],
}

/// Fills the ghosts' pressure forces and, when `VISCOUS`, their viscous forces (and with Morris
/// et al.'s viscous term their first moments); `reference` holds, per body, the pressure
/// removed from each of its pairs (0 for none).
pub(crate) fn ghost_loads<K: Kernel<D>, const D: usize, const VISCOUS: bool, L: Lengths>(
    inp: &LoadInputs<D, L>,
    reference: &[f64],
    ghosts: &mut Ghosts<D>,
) {
    let Ghosts {
        pressure_force,
        force_per_pressure,
        viscous_force,
        viscous_lever,
        body,
        ..
    } = ghosts;
    let body = &body[..];
    let forces = pressure_force
        .par_iter_mut()
        .zip(force_per_pressure.par_iter_mut())
        .zip(viscous_force.par_iter_mut());
    if VISCOUS && inp.viscosity.is_morris() {
        // sized once: the ghosts' number is fixed
        viscous_lever.resize(body.len(), [[0.0; D]; D]);
        forces
            .zip(viscous_lever.par_iter_mut())
            .enumerate()
            .for_each(|(g, (((fp, dp), fv), lever))| {
                (*fp, *dp, *fv, *lever) =
                    ghost_load::<K, D, true, true, L>(inp, reference, body, g);
            });
    } else {
        forces.enumerate().for_each(|(g, ((fp, dp), fv))| {
            let (p, d, v, _) = ghost_load::<K, D, VISCOUS, false, L>(inp, reference, body, g);
            *fp = p;
            *dp = d;
            if VISCOUS {
                *fv = v;
            }
        });
    }
}

/// The pressure force, its derivative by the ghost's pressure, the viscous force and (with
/// `MORRIS`) the viscous forces' first moment of ghost `g`'s pairs.
#[inline(always)]
fn ghost_load<K: Kernel<D>, const D: usize, const VISCOUS: bool, const MORRIS: bool, L: Lengths>(
    inp: &LoadInputs<D, L>,
    reference: &[f64],
    body: &[u32],
    g: usize,
) -> (Vector<D>, Vector<D>, Vector<D>, [Vector<D>; D]) {
    let n_fluid = inp.n_fluid;
    let a = n_fluid + g;
    let xg = &inp.x[a];
    let ug = &inp.u[a];
    let vg = inp.volume[a];
    let p_g = inp.p[a];
    let p_ref2 = 2.0 * reference[body[g] as usize];
    let mut pressure = [0.0; D];
    let mut per_pressure = [0.0; D];
    let mut viscous = [0.0; D];
    let mut lever = [[0.0; D]; D];
    for &i in inp.list.of(a) {
        let i = i as usize;
        if i >= n_fluid {
            continue;
        }
        // the pair as the rates pass sees it: destination i (fluid), source g
        let h = inp.lengths.pair(i, a);
        let (r_ig, r, _w, f) = pair_geometry::<K, D>(inp.domain, &inp.x[i], xg, h);
        let p_i_term = inp.p[i] - p_ref2;
        let m_over_rho = inp.mass[i] / inp.rho[i];
        let fv = f * vg;
        // m_i a_i = −(m_i/ρ_i)(p_g + p̃_i) f V_g r_ig; the force on the ghost is minus it
        let pf = m_over_rho * (p_g + p_i_term) * fv;
        for k in 0..D {
            pressure[k] += pf * r_ig[k];
            per_pressure[k] += m_over_rho * fv * r_ig[k];
        }
        if VISCOUS {
            let mut u_gi = [0.0; D];
            for k in 0..D {
                u_gi[k] = ug[k] - inp.u[i][k];
            }
            if MORRIS {
                // m_i a_i = c (m_i/ρ_i)(−u_gi f V_g); the force on the ghost is minus it,
                // acting at the fluid particle (lever r_ig about the ghost)
                for k in 0..D {
                    let force = fv * m_over_rho * u_gi[k];
                    viscous[k] += force;
                    for (c, row) in lever.iter_mut().enumerate() {
                        row[k] += r_ig[c] * force;
                    }
                }
            } else if inp.viscosity.is_corrected() {
                // the rates pass's pair factor of a ghost source, C_i(e_ig) (`rates.rs`)
                let r2 = norm2(&r_ig);
                let phi = correction_at::<D>(&inp.viscous_correction[i], &r_ig, r2);
                let pv = -dot(&u_gi, &r_ig) / r2 * fv * phi * m_over_rho;
                for k in 0..D {
                    viscous[k] -= pv * r_ig[k];
                }
            } else {
                let pv = -dot(&u_gi, &r_ig) / (r * r) * fv * m_over_rho;
                for k in 0..D {
                    viscous[k] -= pv * r_ig[k];
                }
            }
        }
    }
    if VISCOUS {
        // the coefficient outside the ghost's sum: exact for a physical viscosity; the
        // artificial one takes the ghost's h (equal to its fluid neighbours' but where the
        // resolution changes at the wall)
        let c = inp.viscosity.coefficient(inp.lengths.of(a));
        for k in 0..D {
            viscous[k] *= c;
        }
        if MORRIS {
            lever = lever.map(|row| row.map(|v| v * c));
        }
    }
    (pressure, per_pressure, viscous, lever)
}

/// Adds to the fluid's accelerations `du` the pair terms of the free bodies' stage solve:
/// ghost `g`'s pressure changes by `δp_g` ([`Ghosts::pressure_change`]), so each fluid
/// neighbour's acceleration changes by `−(δp_g/ρ_i) V_g ∇_i W_ig`, the same pair's part of the
/// momentum equation, and the body's loads by minus its sum (`added_mass.rs`): fluid and body
/// keep their total momentum. Ghost by ghost in order, so the sums do not depend on the
/// thread count.
pub(crate) fn take_up_pressure_changes<K: Kernel<D>, const D: usize, L: Lengths>(
    inp: &LoadInputs<D, L>,
    ghosts: &Ghosts<D>,
    du: &mut [Vector<D>],
) {
    let n_fluid = inp.n_fluid;
    for (g, &dp) in ghosts.pressure_change.iter().enumerate() {
        if dp == 0.0 {
            continue;
        }
        let a = n_fluid + g;
        let xg = &inp.x[a];
        let vg = inp.volume[a];
        for &i in inp.list.of(a) {
            let i = i as usize;
            if i >= n_fluid {
                continue;
            }
            let h = inp.lengths.pair(i, a);
            let (r_ig, _r, _w, f) = pair_geometry::<K, D>(inp.domain, &inp.x[i], xg, h);
            let c = -dp * f * vg / inp.rho[i];
            for k in 0..D {
                du[i][k] += c * r_ig[k];
            }
        }
    }
}

/// The loads of a one-evaluation step are those of its evaluation (no body moves freely).
pub(crate) fn finish_loads<const D: usize>(boundary: &mut Boundary<D>)
where
    Dim<D>: Rotations<D>,
{
    let zero = [0.0; D];
    boundary.stage(&zero, 0.0, 1.0, true);
    boundary.finish_step(0.0);
}
