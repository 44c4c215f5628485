//! The particle shifting step of δ⁺-SPH after each integration step: the shifts of
//! `shifting.rs` (along a free surface only, `surface.rs`), the optional clamp, the run's shift
//! statistics, and the move of the positions (added to the fluid's accumulated shift where it
//! is tracked, `ParticleSet::accumulated_shift`).

use super::shifting::{shifts, shifts_and_lambda, ShiftInputs};
use super::{surface, DeltaSph};
use crate::boundary::Boundary;
use crate::context::Evaluation;
use crate::dimension::{Dim, Rotations};
use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::particles::ParticleSet;
use crate::schemes::SchemeError;
use crate::smoothing::{Lengths, LengthsRef};
use crate::vector::norm;
use rayon::prelude::*;
use std::time::Instant;

impl<K: Kernel<D>, const D: usize> DeltaSph<K, D>
where
    Dim<D>: Rotations<D>,
{
    /// Shifts the fluid's positions after a step that ended at `time` with step `dt`.
    pub(super) fn apply_shifting(
        &mut self,
        fluid: &mut ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        context: &mut Evaluation<D>,
        time: f64,
        dt: f64,
    ) -> Result<(), SchemeError> {
        context.prepare(fluid, boundary, domain, time)?;
        // the ghosts keep the values of the last extrapolation
        context.gather_fluid(fluid);
        context.gather_ghosts(&boundary.ghosts);
        context.with_lengths(|context, lengths| match lengths {
            LengthsRef::Uniform(l) => self.shift_with(fluid, domain, context, l, dt),
            LengthsRef::PerParticle(l) => self.shift_with(fluid, domain, context, l, dt),
        });
        Ok(())
    }

    fn shift_with<L: Lengths>(
        &mut self,
        fluid: &mut ParticleSet<D>,
        domain: &Domain<D>,
        context: &mut Evaluation<D>,
        lengths: L,
        dt: f64,
    ) {
        let src = context.view(fluid);
        let prm = self.parameters;
        let u_max = fluid.velocity.iter().map(norm).fold(0.0, f64::max);
        let start = Instant::now();
        shift_pass::<K, D, L>(
            &prm,
            domain,
            context.list(),
            lengths,
            (src.x, src.rho, src.mass),
            &self.volume,
            &mut self.lambda,
            dt * u_max,
            &mut self.shift,
        );
        context.count_pass("shifting", start);
        // |δr|/Δx at each particle's own spacing
        let clamp = prm.shifting.clamp;
        let mut clamped = 0u64;
        for (i, s) in self.shift.iter_mut().enumerate() {
            if let Some(c) = clamp {
                if norm(s) * (1.0 / lengths.spacing(i)) > c {
                    *s = [0.0; D];
                    clamped += 1;
                }
            }
        }
        self.statistics.clamped += clamped;
        self.statistics.record_step(
            self.shift
                .iter()
                .enumerate()
                .map(|(i, s)| norm(s) * (1.0 / lengths.spacing(i))),
        );
        let shift = &self.shift;
        if let Some(total) = fluid.accumulated_shift.as_mut() {
            total
                .par_iter_mut()
                .zip(shift.par_iter())
                .for_each(|(t, s)| {
                    for k in 0..D {
                        t[k] += s[k];
                    }
                });
        }
        fluid
            .position
            .par_iter_mut()
            .zip(shift.par_iter())
            .for_each(|(x, s)| {
                for k in 0..D {
                    x[k] += s[k];
                }
                domain.wrap(x);
            });
    }
}

/// The shifting pass of the fluid into `out` (R, n and φ from `prm`; `dt_u_max` is Δt U_max for
/// the classic displacement δr, U_max for the consistent velocity δu). With a free surface it
/// also fills the fluid's λ (the first `out.len()` of `lambda`, which goes on with the ghosts'
/// λ = 1) from the same pairs and keeps only the tangential shift near the surface
/// (`surface.rs`); without, `lambda` is not read.
#[allow(clippy::too_many_arguments)]
pub(super) fn shift_pass<K: Kernel<D>, const D: usize, L: Lengths>(
    prm: &crate::SchemeParameters,
    domain: &Domain<D>,
    list: &crate::neighbours::NeighbourList,
    lengths: L,
    (x, rho, mass): (&[crate::vector::Vector<D>], &[f64], &[f64]),
    volume: &[f64],
    lambda: &mut [f64],
    dt_u_max: f64,
    out: &mut [crate::vector::Vector<D>],
) {
    let inputs = ShiftInputs {
        domain,
        list,
        lengths,
        x,
        rho,
        mass,
        volume,
        dt_u_max,
        factor: prm.shifting.factor,
        r: prm.shifting.r,
        n: prm.shifting.n,
    };
    if prm.free_surface {
        let n = out.len();
        shifts_and_lambda::<K, D, L>(&inputs, out, &mut lambda[..n]);
        let surface = surface::SurfaceInputs {
            domain,
            list,
            lengths,
            x,
            volume,
            lambda: &*lambda,
        };
        surface::correct_near_surface::<K, D, L>(&surface, out);
    } else {
        shifts::<K, D, L>(&inputs, out);
    }
}
