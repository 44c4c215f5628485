//! The particle shifting step of δ⁺-SPH after each integration step: the shifts of
//! `shifting.rs` (along a free surface only, `surface.rs`), the optional clamp, the run's shift
//! statistics, and the move of the positions.

use super::shifting::{shifts, shifts_and_lambda, ShiftInputs};
use super::{surface, DeltaSph};
use crate::boundary::Boundary;
use crate::context::Evaluation;
use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::particles::ParticleSet;
use crate::schemes::SchemeError;
use crate::vector::norm;
use rayon::prelude::*;
use std::time::Instant;

impl<K: Kernel<D>, const D: usize> DeltaSph<K, D> {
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
        let src = context.view(fluid);
        let list = context.list();
        let prm = self.parameters;
        let h = prm.h();
        let u_max = fluid.velocity.iter().map(norm).fold(0.0, f64::max);
        let cfl_ma = dt * u_max / h;
        let w_dx = K::value(prm.dx, h);
        let inputs = ShiftInputs {
            domain,
            list,
            h,
            x: src.x,
            rho: src.rho,
            mass: src.mass,
            volume: &self.volume,
            prefactor: cfl_ma * (2.0 * h) * (2.0 * h) * prm.shift_factor,
            inverse_w_dx: 1.0 / w_dx,
            r: prm.shift_r,
            n: prm.shift_n,
        };
        let start = Instant::now();
        if prm.free_surface {
            let n = fluid.len();
            shifts_and_lambda::<K, D>(&inputs, &mut self.shift, &mut self.lambda[..n]);
            let surface = surface::SurfaceInputs {
                domain,
                list,
                h,
                x: src.x,
                volume: &self.volume,
                lambda: &self.lambda,
            };
            surface::correct_near_surface::<K, D>(&surface, &mut self.shift);
        } else {
            shifts::<K, D>(&inputs, &mut self.shift);
        }
        context.count_pass("shifting", start);
        let inv_dx = 1.0 / prm.dx;
        let clamp = prm.shift_clamp;
        let mut clamped = 0u64;
        for s in self.shift.iter_mut() {
            if let Some(c) = clamp {
                if norm(s) * inv_dx > c {
                    *s = [0.0; D];
                    clamped += 1;
                }
            }
        }
        self.statistics.clamped += clamped;
        self.statistics
            .record_step(self.shift.iter().map(|s| norm(s) * inv_dx));
        let shift = &self.shift;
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
        Ok(())
    }
}
