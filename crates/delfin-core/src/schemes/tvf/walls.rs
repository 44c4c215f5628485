//! TVF and EDAC walls with PySPH's semantics (Adami, Hu & Adams 2012, JCP 231:7057): the ghost
//! values from the fluid (`SolidWallPressureBC`, `SetWallVelocity`; EDAC's walls at ρ0 with
//! summed volumes) and the loads the fluid exerts on them.

use super::{PressureLaw, Tvf};
use crate::boundary::{extrapolate, Boundary, ExtrapolationInputs};
use crate::context::Evaluation;
use crate::dimension::{Dim, Rotations};
use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::pairs::pair_geometry;
use crate::particles::ParticleSet;
use crate::smoothing::Lengths;
use crate::vector::Vector;
use rayon::prelude::*;

impl<K: Kernel<D>, const D: usize> Tvf<K, D>
where
    Dim<D>: Rotations<D>,
{
    /// Ghost pressure, density and velocity from the fluid (Adami et al. 2012, Eq. 22–23 and
    /// 27–28), then the source arrays: fluid followed by ghosts.
    pub(super) fn update_ghosts<L: Lengths>(
        &mut self,
        fluid: &ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        context: &mut Evaluation<D>,
        lengths: L,
    ) {
        let n = fluid.len();
        let prm = &self.parameters;
        context.gather_fluid(fluid);
        let e = &mut self.extra;
        e.sigma[..n].copy_from_slice(&self.sigma);
        e.uhat[..n].copy_from_slice(&self.uhat);
        let mut body_force = [0.0; D];
        body_force.copy_from_slice(&prm.body_force[..D]);
        let s = &context.sources;
        let inputs = ExtrapolationInputs {
            domain,
            list: context.list(),
            n_fluid: n,
            lengths,
            x: &s.x,
            u: &s.u,
            rho: &s.rho,
            p: &s.p,
            body_force,
            rho0: prm.rho0,
            // ρ0 (p/p0 + 1) with p0 = ρ0 c0² is the linear inverse ρ0 + p/c0²
            c0: prm.c0,
            slip: &self.slip,
        };
        extrapolate::<K, D, L>(&inputs, &mut boundary.ghosts);
        context.count_untimed_pass();
        let g = &boundary.ghosts;
        let s = &mut context.sources;
        s.u[n..].copy_from_slice(&g.velocity);
        e.u_wall[..n].copy_from_slice(&fluid.velocity);
        e.u_wall[n..].copy_from_slice(&g.wall_velocity);
        s.p[n..].copy_from_slice(&g.pressure);
        if self.law == PressureLaw::Edac {
            // PySPH's EDAC keeps the walls at ρ0 with mass ρ0 V, and sums their inverse
            // volume over fluid and walls (`VolumeSummation`, self included)
            let list = context.list();
            let x = &context.sources.x;
            e.sigma[n..].par_iter_mut().enumerate().for_each(|(k, sg)| {
                let a = n + k;
                let mut sum = K::value(0.0, lengths.of(a));
                for &j in list.of(a) {
                    let j = j as usize;
                    let h = lengths.pair(a, j);
                    let (_r, _d, w, _f) = pair_geometry::<K, D>(domain, &x[a], &x[j], h);
                    sum += w;
                }
                *sg = sum;
            });
            context.count_untimed_pass();
            let s = &mut context.sources;
            for k in 0..g.len() {
                s.rho[n + k] = prm.rho0;
                s.mass[n + k] = prm.rho0 * g.volume[k];
            }
        } else {
            s.rho[n..].copy_from_slice(&g.density);
            for (k, (sg, mg)) in e.sigma[n..].iter_mut().zip(&mut s.mass[n..]).enumerate() {
                // PySPH's solid `V = 1/volume`
                *sg = 1.0 / g.volume[k];
                *mg = g.density[k] * g.volume[k];
            }
        }
    }

    /// Forces of the fluid on the ghosts: minus the pressure and viscous pair forces each ghost
    /// exerts on its fluid neighbours, as the momentum pass computes them.
    pub(super) fn ghost_loads<L: Lengths>(
        &mut self,
        fluid: &ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        context: &Evaluation<D>,
        lengths: L,
    ) {
        let n = fluid.len();
        let prm = &self.parameters;
        let nu = prm.nu;
        let s = &context.sources;
        let sigma = &self.extra.sigma;
        let list = context.list();
        let pmean = &self.pressure_mean;
        let edac = self.law == PressureLaw::Edac;
        let g = &mut boundary.ghosts;
        g.pressure_force
            .par_iter_mut()
            .zip(g.viscous_force.par_iter_mut())
            .enumerate()
            .for_each(|(k, (fp, fv))| {
                let a = n + k;
                let (xg, rho_g, p_g) = (&s.x[a], s.rho[a], s.p[a]);
                let vg2 = 1.0 / (sigma[a] * sigma[a]);
                let mut pressure = [0.0; D];
                let mut viscous = [0.0; D];
                for &i in list.of(a) {
                    let i = i as usize;
                    if i >= n {
                        continue;
                    }
                    let h = lengths.pair(i, a);
                    let eta2 = 0.01 * h * h;
                    let (r_ig, r, _w, f) = pair_geometry::<K, D>(domain, &s.x[i], xg, h);
                    let rho_i = s.rho[i];
                    let v2 = 1.0 / (sigma[i] * sigma[i]) + vg2;
                    let p_ref = if edac { pmean[i] } else { 0.0 };
                    let p_tilde =
                        (rho_g * (s.p[i] - p_ref) + rho_i * (p_g - p_ref)) / (rho_i + rho_g);
                    let (eta_i, eta_j) = (nu * rho_i, nu * rho_g);
                    let eta = if eta_i + eta_j > 0.0 {
                        2.0 * eta_i * eta_j / (eta_i + eta_j)
                    } else {
                        0.0
                    };
                    let visc = v2 * eta * f * r * r / (r * r + eta2);
                    for d in 0..D {
                        // m_i a_i from g is −p̃ v2 f r_ig + visc u_ig; the ghost takes minus it
                        pressure[d] += p_tilde * v2 * f * r_ig[d];
                        viscous[d] -= visc * (s.u[i][d] - s.u[a][d]);
                    }
                }
                *fp = pressure;
                *fv = viscous;
            });
        boundary.sum_stage_loads(domain);
    }
}

/// The TVF-specific source arrays (fluid followed by ghosts) for runs with walls, beside the
/// context's positions, velocities, densities, pressures and masses.
#[derive(Debug, Default)]
pub(super) struct WallSources<const D: usize> {
    /// The velocity the EDAC pressure rate sees: the fluid's, then the walls' own.
    pub(super) u_wall: Vec<Vector<D>>,
    /// Transport velocities ũ.
    pub(super) uhat: Vec<Vector<D>>,
    /// Number densities σ (the ghosts': PySPH's `1/V`, or EDAC's sums).
    pub(super) sigma: Vec<f64>,
}
