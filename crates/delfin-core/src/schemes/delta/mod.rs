//! The δ-SPH family: δ⁺-SPH, δ-SPH and the 2020 report's three iterations (docs/theory.md §9.4).
//!
//! Sun, Colagrossi, Marrone & Zhang (2017), "The δ-plus-SPH model: simple procedures for a
//! further improvement of the SPH scheme", CMAME 315:25–49; docs/theory.md §3–7.
//!
//! Order of work in one evaluation (`evaluate.rs`), after the context's placing of the walls and
//! bodies, gathering of positions and neighbour update: pressure from the linear EOS → fluid
//! values into the sources → ghost values from the fluid (`walls.rs`) → renormalised density
//! gradient, tensor and gradient in one pass (only when the diffusive terms are evaluated and
//! RDGC is on) → (the corrected viscous term only, with the diffusive terms) the fluid's
//! fourth-moment corrections (`viscosity.rs`) → continuity + momentum → (with `fixed_volume`, the volume rate removed from
//! continuity: `volume.rs`) → loads on the bodies. After the integration step,
//! particle shifting (`shift_step.rs`; with a free surface, along it only: `surface.rs`).
//!
//! Integrators: classical RK4 with the diffusive terms optionally frozen over the stages
//! (Sun et al. 2017 §3.3), and forward Euler (the 2020 report's iterations, docs/theory.md §9.2).

mod consistent;
#[cfg(test)]
mod consistent_tests;
mod evaluate;
mod rates;
mod renormalisation;
mod shift_step;
mod shifting;
pub mod surface;
mod volume;
mod walls;

pub use crate::viscosity::Viscosity;
pub use rates::{rates, RateInputs, RateOutputs};
pub use renormalisation::renormalised_density_gradient;
pub use shifting::{shifts, shifts_and_lambda, ShiftInputs};

use super::{IntegratorKind, Scheme, SchemeError, SchemeParameters, ShiftStatistics};
use crate::boundary::{Boundary, Slip};
use crate::context::Evaluation;
use crate::dimension::{Dim, Rotations};
use crate::domain::Domain;
use crate::eos::EquationOfState;
use crate::footprint::bytes;
use crate::integrator::{StageRates, StageTarget, Stages};
use crate::kernel::Kernel;
use crate::particles::ParticleSet;
use crate::vector::{norm, Vector};
use crate::viscosity::{Correction, ViscousTerm, MAX_QUARTICS};
use std::marker::PhantomData;

/// δ-SPH family scheme, monomorphised over kernel `K` and dimension `D`.
pub struct DeltaSph<K: Kernel<D>, const D: usize> {
    parameters: SchemeParameters,
    eos: EquationOfState,
    stages: Stages<D>,
    du: Vec<Vector<D>>,
    drho: Vec<f64>,
    diffusive_du: Vec<Vector<D>>,
    diffusive_drho: Vec<f64>,
    /// V = m/ρ of the fluid, then of the ghosts.
    volume: Vec<f64>,
    /// ⟨∇ρ⟩ of the fluid, then of the ghosts.
    grad_rho: Vec<Vector<D>>,
    shift: Vec<Vector<D>>,
    /// λ of the fluid, then 1 for the ghosts (only with a free surface).
    lambda: Vec<f64>,
    /// Consistent shifting: δu of the fluid, then 0 for the ghosts.
    shift_velocity: Vec<Vector<D>>,
    /// The corrected viscous term only: the fluid's fourth-moment corrections.
    viscous_correction: Vec<Correction>,
    /// Consistent shifting: the transport velocity u + δu of the fluid.
    transport: Vec<Vector<D>>,
    slip: Vec<Slip>,
    statistics: ShiftStatistics,
    max_acceleration: f64,
    _kernel: PhantomData<K>,
}

impl<K: Kernel<D>, const D: usize> DeltaSph<K, D>
where
    Dim<D>: Rotations<D>,
{
    /// A scheme with the given parameters (work arrays are sized by [`Scheme::resize`]).
    pub fn new(parameters: SchemeParameters) -> Self {
        DeltaSph {
            parameters,
            eos: EquationOfState::Linear {
                rho0: parameters.rho0,
                c0: parameters.c0,
            },
            stages: Stages::default(),
            du: Vec::new(),
            drho: Vec::new(),
            diffusive_du: Vec::new(),
            diffusive_drho: Vec::new(),
            volume: Vec::new(),
            grad_rho: Vec::new(),
            shift: Vec::new(),
            lambda: Vec::new(),
            shift_velocity: Vec::new(),
            viscous_correction: Vec::new(),
            transport: Vec::new(),
            slip: Vec::new(),
            statistics: ShiftStatistics::default(),
            max_acceleration: 0.0,
            _kernel: PhantomData,
        }
    }

    /// True with consistent shifting (particles moving with u + δu).
    fn consistent(&self) -> bool {
        self.parameters.consistent_shifting()
    }

    /// Sets the fluid to `y0 + c k` for the latest stage rates, and accumulates `w k`.
    fn stage_update(
        &mut self,
        fluid: &mut ParticleSet<D>,
        domain: &Domain<D>,
        c: f64,
        w: f64,
        first: bool,
    ) {
        let target = StageTarget {
            x: &mut fluid.position,
            u: &mut fluid.velocity,
            s: &mut fluid.density,
        };
        let rates = StageRates {
            position: self.consistent().then_some(&self.transport[..]),
            velocity: &self.du,
            velocity_part: Some(&self.diffusive_du),
            scalar: &self.drho,
            scalar_part: Some(&self.diffusive_drho),
        };
        self.stages.stage(target, &rates, c, w, first, domain);
    }

    /// Consistent shifting, where the fluid's shifts are tracked: adds `c δu` of the latest
    /// evaluation to the accumulated shift, `c` the weight with which the stage's transport
    /// velocity `u + δu` enters the step's position update (Δt/6 × 1, 2, 2, 1 for RK4, Δt for
    /// Euler), so that `r − S` is the same update with `u` alone.
    fn accumulate_shift_velocity(&self, fluid: &mut ParticleSet<D>, c: f64) {
        if !self.consistent() {
            return;
        }
        let Some(total) = fluid.accumulated_shift.as_mut() else {
            return;
        };
        let n = total.len();
        for (t, s) in total.iter_mut().zip(&self.shift_velocity[..n]) {
            for k in 0..D {
                t[k] += c * s[k];
            }
        }
    }

    /// The shift statistics of a consistent step: |δu| Δt / Δx of the last evaluation's δu
    /// (at the nominal spacing).
    fn record_shift_velocity(&mut self, dt: f64) {
        let scale = dt / self.parameters.dx;
        let n = self.transport.len();
        self.statistics
            .record_step(self.shift_velocity[..n].iter().map(|s| norm(s) * scale));
    }

    fn record_max_acceleration(&mut self) {
        self.max_acceleration = self
            .du
            .iter()
            .zip(&self.diffusive_du)
            .map(|(a, b)| {
                let mut s = [0.0; D];
                for k in 0..D {
                    s[k] = a[k] + b[k];
                }
                norm(&s)
            })
            .fold(0.0, f64::max);
    }
}

impl<K: Kernel<D>, const D: usize> Scheme<D> for DeltaSph<K, D>
where
    Dim<D>: Rotations<D>,
{
    fn parameters(&self) -> &SchemeParameters {
        &self.parameters
    }

    fn resize(&mut self, n: usize, boundary: &Boundary<D>) -> Result<(), SchemeError> {
        let z = [0.0; D];
        let all = n + boundary.ghosts.len();
        self.stages.resize(n, true);
        self.du.resize(n, z);
        self.drho.resize(n, 0.0);
        self.diffusive_du.resize(n, z);
        self.diffusive_drho.resize(n, 0.0);
        self.volume.resize(all, 0.0);
        self.grad_rho.resize(all, z);
        self.shift.resize(n, z);
        if self.parameters.viscosity.term == ViscousTerm::Corrected {
            self.viscous_correction.resize(n, [0.0; MAX_QUARTICS]);
        }
        if self.consistent() {
            self.shift_velocity.resize(all, z);
            self.shift_velocity[n..].fill(z);
            self.transport.resize(n, z);
        }
        if self.parameters.free_surface {
            // the ghosts count as inside the fluid (λ = 1)
            self.lambda.resize(all, 1.0);
            self.lambda[n..].fill(1.0);
        }
        self.slip.clear();
        self.slip.extend(boundary.bodies().iter().map(|b| b.slip));
        Ok(())
    }

    fn initialise(
        &mut self,
        fluid: &mut ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        context: &mut Evaluation<D>,
    ) -> Result<(), SchemeError> {
        // a first extrapolation so that the ghosts carry values before the first evaluation
        if context.has_ghosts() {
            let eos = self.eos;
            for (p, &rho) in fluid.pressure.iter_mut().zip(&fluid.density) {
                *p = eos.pressure(rho);
            }
            context.prepare(fluid, boundary, domain, 0.0)?;
            context.gather_fluid(fluid);
            context.gather_ghosts(&boundary.ghosts);
            self.update_ghosts_now(boundary, domain, context);
        }
        self.evaluate(fluid, boundary, domain, context, 0.0, true)?;
        self.record_max_acceleration();
        Ok(())
    }

    fn time_step(&self, h: f64) -> f64 {
        let prm = &self.parameters;
        let mut dt = prm.time_step.cfl * h / prm.c0;
        if prm.nu > 0.0 {
            dt = dt.min(prm.time_step.viscous_factor * h * h / prm.nu);
        }
        if self.max_acceleration > 0.0 {
            dt = dt.min(0.25 * (h / self.max_acceleration).sqrt());
        }
        dt
    }

    fn step(
        &mut self,
        fluid: &mut ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        context: &mut Evaluation<D>,
        time: f64,
        dt: f64,
    ) -> Result<(), SchemeError> {
        self.stages
            .save(&fluid.position, &fluid.velocity, &fluid.density);
        boundary.begin_step();
        let mut f = [0.0; D];
        f.copy_from_slice(&self.parameters.body_force[..D]);
        match self.parameters.integrator {
            IntegratorKind::Euler => {
                self.evaluate(fluid, boundary, domain, context, time, true)?;
                self.record_max_acceleration();
                self.stage_update(fluid, domain, dt, 1.0, true);
                self.accumulate_shift_velocity(fluid, dt);
                boundary.stage(&f, dt, 1.0, true);
                boundary.finish_step(dt);
            }
            IntegratorKind::RungeKutta4 => {
                let freeze = self.parameters.frozen_diffusion;
                let half = time + 0.5 * dt;
                let sixth = dt / 6.0;
                self.evaluate(fluid, boundary, domain, context, time, true)?;
                self.record_max_acceleration();
                self.stage_update(fluid, domain, 0.5 * dt, 1.0, true);
                self.accumulate_shift_velocity(fluid, sixth);
                boundary.stage(&f, 0.5 * dt, 1.0, true);
                self.evaluate(fluid, boundary, domain, context, half, !freeze)?;
                self.stage_update(fluid, domain, 0.5 * dt, 2.0, false);
                self.accumulate_shift_velocity(fluid, 2.0 * sixth);
                boundary.stage(&f, 0.5 * dt, 2.0, false);
                self.evaluate(fluid, boundary, domain, context, half, !freeze)?;
                self.stage_update(fluid, domain, dt, 2.0, false);
                self.accumulate_shift_velocity(fluid, 2.0 * sixth);
                boundary.stage(&f, dt, 2.0, false);
                self.evaluate(fluid, boundary, domain, context, time + dt, !freeze)?;
                self.stage_update(fluid, domain, 0.0, 1.0, false);
                self.accumulate_shift_velocity(fluid, sixth);
                boundary.stage(&f, 0.0, 1.0, false);
                let target = StageTarget {
                    x: &mut fluid.position,
                    u: &mut fluid.velocity,
                    s: &mut fluid.density,
                };
                self.stages.finish(target, dt / 6.0, domain);
                boundary.finish_step(dt / 6.0);
            }
            IntegratorKind::PredictorCorrector | IntegratorKind::KickDriftKick => {
                unreachable!("refused when the scheme is built (schemes::build)")
            }
        }
        if self.consistent() {
            self.record_shift_velocity(dt);
            if !boundary.is_empty() {
                boundary.place(domain, time + dt);
            }
        } else if self.parameters.shifting.enabled {
            self.apply_shifting(fluid, boundary, domain, context, time + dt, dt)?;
        } else if !boundary.is_empty() {
            // leave the ghosts placed at the end of the step, for output and loads
            boundary.place(domain, time + dt);
        }
        Ok(())
    }

    fn reorder(&mut self, order: &[u32]) {
        // Only the frozen diffusive rates and the acceleration bound outlive a step; the
        // diffusive rates are recomputed at the first stage, so nothing needs permuting.
        let _ = order;
    }

    fn shift_statistics(&self) -> Option<&ShiftStatistics> {
        self.parameters.shifting.enabled.then_some(&self.statistics)
    }

    fn restart_state(&self) -> Vec<f64> {
        // the acceleration bound sets the next time step; the statistics feed the run record
        let s = &self.statistics;
        let mut v = vec![
            self.max_acceleration,
            s.max,
            s.sum,
            s.samples as f64,
            s.clamped as f64,
            s.last_max,
            s.last_mean,
        ];
        v.extend(s.histogram.iter().map(|&c| c as f64));
        v
    }

    fn restore_restart_state(&mut self, state: &[f64]) -> bool {
        let bins = self.statistics.histogram.len();
        if state.len() != 7 + bins {
            return false;
        }
        self.max_acceleration = state[0];
        let s = &mut self.statistics;
        s.max = state[1];
        s.sum = state[2];
        s.samples = state[3] as u64;
        s.clamped = state[4] as u64;
        s.last_max = state[5];
        s.last_mean = state[6];
        for (h, &c) in s.histogram.iter_mut().zip(&state[7..]) {
            *h = c as u64;
        }
        true
    }

    fn bytes(&self) -> usize {
        self.stages.bytes()
            + bytes(&self.du)
            + bytes(&self.drho)
            + bytes(&self.diffusive_du)
            + bytes(&self.diffusive_drho)
            + bytes(&self.volume)
            + bytes(&self.grad_rho)
            + bytes(&self.shift)
            + bytes(&self.lambda)
            + bytes(&self.shift_velocity)
            + bytes(&self.viscous_correction)
            + bytes(&self.transport)
    }
}
