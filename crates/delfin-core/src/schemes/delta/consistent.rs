//! The shifting velocity of consistent δ⁺-SPH (Sun, Colagrossi, Marrone, Antuono & Zhang 2019,
//! CMAME 348:912; docs/theory.md §7), computed in every evaluation:
//! `δu_i = −(2h_i)² (U_max/h_i) Σ_j [1 + R (W_ij/W(Δx))ⁿ] ∇_i W_ij · φ m_j/(ρ_i + ρ_j)`, the
//! classic shift of `shifting.rs` per unit time (δu = δr/Δt), with the same prefactor φ
//! (`shift_factor`). With φ = 1 it is the transcription `−Ma (2h) c0 Σ_j […] ∇W V_j` of
//! docs/theory.md §7.1 (Ma c0 = U_max; TrixiParticles' `ConsistentShiftingSun2019` has that form);
//! the default φ = 2 gives the particles the same displacement per step as the classic
//! default (docs/validation-taylor-green.md §5 and §8 measure both). δu is capped at
//! `cap × U_max`, with `U_max` the largest particle speed of the stage. Next to a free
//! surface it keeps only its component along the surface and updates λ (`surface.rs`, the same
//! pass as the classic shift, `shift_step::shift_pass`).
//! The ghosts sum into δu_i, and carry the mirror image of the fluid's δu Shepard-interpolated
//! at their position (the normal component reversed, `δu_g = δũ − 2(δũ·n)n`, as the free-slip
//! velocity), so that the flux ∇·(ρδu) through a wall cancels pair by pair and a closed box
//! keeps its volume. With δu_g = 0 (the form TrixiParticles uses) the wall pairs carry a net
//! flux `2ρ_i δu_i·∇W V_g`, and a lid-driven cavity at Re = 100 grew 0.14 % in volume per unit
//! time and went unstable at t = 9.8 (docs/validation-taylor-green.md §8).

use super::shift_step::shift_pass;
use super::DeltaSph;
use crate::boundary::Boundary;
use crate::context::Evaluation;
use crate::dimension::{Dim, Rotations};
use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::pairs::pair_geometry;
use crate::particles::ParticleSet;
use crate::smoothing::Lengths;
use crate::vector::dot;
use crate::vector::norm;
use rayon::prelude::*;
use std::time::Instant;

impl<K: Kernel<D>, const D: usize> DeltaSph<K, D>
where
    Dim<D>: Rotations<D>,
{
    /// Fills `shift_velocity` (fluid part; the ghosts' stays zero) when `recompute` (otherwise
    /// the stored, frozen δu is kept), and `transport`, `u + δu`.
    pub(super) fn shift_velocity<L: Lengths>(
        &mut self,
        fluid: &ParticleSet<D>,
        boundary: &Boundary<D>,
        domain: &Domain<D>,
        context: &mut Evaluation<D>,
        lengths: L,
        recompute: bool,
    ) {
        let n = fluid.len();
        if !recompute {
            self.update_transport(fluid);
            return;
        }
        let prm = self.parameters;
        let u_max = fluid.velocity.iter().map(norm).fold(0.0, f64::max);
        let src = context.view(fluid);
        let start = Instant::now();
        shift_pass::<K, D, L>(
            &prm,
            domain,
            context.list(),
            lengths,
            (src.x, src.rho, src.mass),
            &self.volume,
            &mut self.lambda,
            u_max,
            &mut self.shift_velocity[..n],
        );
        context.count_pass("shift velocity", start);
        let cap = prm.shifting.velocity_cap * u_max;
        for s in self.shift_velocity[..n].iter_mut() {
            let size = norm(s);
            if size > cap {
                let scale = cap / size;
                for k in 0..D {
                    s[k] *= scale;
                }
            }
        }
        if !boundary.is_empty() {
            self.mirror_onto_ghosts::<L>(fluid, boundary, domain, context, lengths);
        }
        self.update_transport(fluid);
    }

    /// The ghosts' δu: the fluid's, Shepard-interpolated at the ghost, with its normal
    /// component reversed.
    fn mirror_onto_ghosts<L: Lengths>(
        &mut self,
        fluid: &ParticleSet<D>,
        boundary: &Boundary<D>,
        domain: &Domain<D>,
        context: &Evaluation<D>,
        lengths: L,
    ) {
        let n = fluid.len();
        let list = context.list();
        let x = context.view(fluid).x;
        let normal = &boundary.ghosts.normal;
        let (fluid_shift, ghost_shift) = self.shift_velocity.split_at_mut(n);
        let fluid_shift = &*fluid_shift;
        ghost_shift.par_iter_mut().enumerate().for_each(|(g, s_g)| {
            let row = n + g;
            let mut sum_w = 0.0;
            let mut sum = [0.0; D];
            for &j in list.of(row) {
                let j = j as usize;
                if j >= n {
                    continue;
                }
                let h = lengths.pair(row, j);
                let (_r, _d, w, _f) = pair_geometry::<K, D>(domain, &x[row], &x[j], h);
                sum_w += w;
                for k in 0..D {
                    sum[k] += w * fluid_shift[j][k];
                }
            }
            if sum_w > 0.0 {
                for v in sum.iter_mut() {
                    *v /= sum_w;
                }
            }
            let dn = 2.0 * dot(&sum, &normal[g]);
            for k in 0..D {
                s_g[k] = sum[k] - dn * normal[g][k];
            }
        });
    }

    /// `transport = u + δu` for the fluid.
    fn update_transport(&mut self, fluid: &ParticleSet<D>) {
        let n = fluid.len();
        for ((t, u), s) in self.transport[..n]
            .iter_mut()
            .zip(&fluid.velocity)
            .zip(&self.shift_velocity[..n])
        {
            for k in 0..D {
                t[k] = u[k] + s[k];
            }
        }
    }
}
