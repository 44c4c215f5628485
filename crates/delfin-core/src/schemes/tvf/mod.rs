//! Transport-velocity formulation (Adami, Hu & Adams 2013, J. Comput. Phys. 241:292) with PySPH
//! 1.0b2's `TVFScheme` semantics (docs/theory.md §10.2).
//!
//! Summation density `ρ_i = m_i σ_i`, `σ_i = Σ_j W_ij` (self included); EOS `p = p0(ρ/ρ0 − 1)`;
//! pressure `a_i = −(1/m_i) Σ_j (σ_i⁻² + σ_j⁻²) p̃_ij ∇_i W_ij`,
//! `p̃_ij = (ρ_j p_i + ρ_i p_j)/(ρ_i + ρ_j)`; background pressure into the transport
//! acceleration `â_i = −(p_b/m_i) Σ_j (σ_i⁻² + σ_j⁻²) ∇_i W_ij`; viscosity
//! `(1/m_i) Σ_j (σ_i⁻² + σ_j⁻²) η̄_ij (r_ij·∇_i W_ij)/(r² + 0.01h²) u_ij`; artificial stress
//! `(1/m_i) Σ_j (σ_i⁻² + σ_j⁻²) ½(A_i + A_j)·∇_i W_ij` with `A = ρ u ⊗ (ũ − u)`.
//! Kick–drift–kick: `u += Δt/2 a; ũ = u + Δt/2 â; r += Δt ũ;` evaluate; `u += Δt/2 a`.
//!
//! Walls as in PySPH's `TVFScheme` with solids (Adami, Hu & Adams 2012, JCP 231:7057): the
//! summation density and the pressure and background-pressure terms run over fluid and ghosts;
//! the ghosts carry the Shepard-extrapolated pressure (`SolidWallPressureBC`), the density
//! `ρ0(p/p0 + 1)`, the inverse volume of their lattice, and the no-slip velocity `2u_w − ũ`
//! that the viscous term sees (`SetWallVelocity`, `SolidWallNoSlipBC`); the artificial stress
//! runs over the fluid only.

mod passes;
mod walls;

use super::{Scheme, SchemeError, SchemeParameters, ShiftStatistics};
use crate::boundary::{finish_loads, Boundary, Slip};
use crate::context::Evaluation;
use crate::dimension::{Dim, Rotations};
use crate::domain::Domain;
use crate::eos::EquationOfState;
use crate::footprint::bytes;
use crate::kernel::Kernel;
use crate::particles::{gather, ParticleSet};
use crate::vector::Vector;
use rayon::prelude::*;
use std::marker::PhantomData;
use walls::WallSources;

/// Which pressure-rate law runs alongside the transport-velocity momentum equation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum PressureLaw {
    /// TVF: pressure from summation density through `p = p0(ρ/ρ0 − 1)`.
    StateEquation,
    /// EDAC: pressure evolved by its own equation, with the neighbourhood mean subtracted.
    Edac,
}

/// Transport-velocity scheme; also the core of EDAC (`edac.rs`, which builds on it).
pub struct Tvf<K: Kernel<D>, const D: usize> {
    pub(crate) parameters: SchemeParameters,
    law: PressureLaw,
    eos: EquationOfState,
    sigma: Vec<f64>,
    pressure_mean: Vec<f64>,
    au: Vec<Vector<D>>,
    auhat: Vec<Vector<D>>,
    uhat: Vec<Vector<D>>,
    ap: Vec<f64>,
    scratch_vectors: Vec<Vector<D>>,
    scratch_scalars: Vec<f64>,
    /// The TVF-specific source arrays (fluid then ghosts), with walls.
    extra: WallSources<D>,
    slip: Vec<Slip>,
    _kernel: PhantomData<K>,
}

impl<K: Kernel<D>, const D: usize> Tvf<K, D>
where
    Dim<D>: Rotations<D>,
{
    /// A TVF scheme with the given parameters.
    pub fn new(parameters: SchemeParameters) -> Self {
        Self::with_law(parameters, PressureLaw::StateEquation)
    }

    pub(crate) fn with_law(parameters: SchemeParameters, law: PressureLaw) -> Self {
        let p0 = parameters.rho0 * parameters.c0 * parameters.c0;
        Tvf {
            parameters,
            law,
            eos: EquationOfState::Background {
                rho0: parameters.rho0,
                p0,
                b: 1.0,
            },
            sigma: Vec::new(),
            pressure_mean: Vec::new(),
            au: Vec::new(),
            auhat: Vec::new(),
            uhat: Vec::new(),
            ap: Vec::new(),
            scratch_vectors: Vec::new(),
            scratch_scalars: Vec::new(),
            extra: WallSources::default(),
            slip: Vec::new(),
            _kernel: PhantomData,
        }
    }

    pub(crate) fn resize_arrays(
        &mut self,
        n: usize,
        boundary: &Boundary<D>,
    ) -> Result<(), SchemeError> {
        if boundary.has_free_bodies() {
            return Err(SchemeError::FreeBodiesUnsupported(
                self.parameters.kind.name(),
            ));
        }
        self.slip.clear();
        self.slip.extend(boundary.bodies().iter().map(|b| b.slip));
        let all = if boundary.is_empty() {
            0
        } else {
            n + boundary.ghosts.len()
        };
        let z = [0.0; D];
        let s = &mut self.extra;
        s.u_wall.resize(all, z);
        s.uhat.resize(all, z);
        s.sigma.resize(all, 0.0);
        self.sigma.resize(n, 0.0);
        self.pressure_mean.resize(n, 0.0);
        self.au.resize(n, [0.0; D]);
        self.auhat.resize(n, [0.0; D]);
        self.ap.resize(n, 0.0);
        // PySPH 1.0b2 starts with ũ = 0, so the artificial stress of the initial evaluation is
        // −ρ u ⊗ u (a one-off start-up error that delfin reproduces for comparability).
        self.uhat.resize(n, [0.0; D]);
        self.scratch_vectors.reserve(n);
        self.scratch_scalars.reserve(n);
        Ok(())
    }

    /// First kick and drift: `u += Δt/2 a; ũ = u + Δt/2 â; r += Δt ũ`.
    pub(crate) fn kick_drift(&mut self, fluid: &mut ParticleSet<D>, domain: &Domain<D>, dt: f64) {
        let (au, auhat) = (&self.au, &self.auhat);
        fluid
            .position
            .par_iter_mut()
            .zip(fluid.velocity.par_iter_mut())
            .zip(self.uhat.par_iter_mut())
            .enumerate()
            .for_each(|(i, ((x, u), uh))| {
                for k in 0..D {
                    u[k] += 0.5 * dt * au[i][k];
                    uh[k] = u[k] + 0.5 * dt * auhat[i][k];
                    x[k] += dt * uh[k];
                }
                domain.wrap(x);
            });
    }

    /// Second kick `u += Δt/2 a`.
    pub(crate) fn kick(&mut self, fluid: &mut ParticleSet<D>, dt: f64) {
        let au = &self.au;
        fluid
            .velocity
            .par_iter_mut()
            .enumerate()
            .for_each(|(i, u)| {
                for k in 0..D {
                    u[k] += 0.5 * dt * au[i][k];
                }
            });
    }

    /// EDAC's stage from the saved state: `u = u⁰ + c a; ũ = u + c â; r = r⁰ + c ũ; p = p⁰ + c ṗ`.
    pub(crate) fn midpoint_update(
        &mut self,
        fluid: &mut ParticleSet<D>,
        domain: &Domain<D>,
        saved: (&[Vector<D>], &[Vector<D>], &[f64]),
        c: f64,
    ) {
        let (x0, u0, p0) = saved;
        let (au, auhat, ap) = (&self.au, &self.auhat, &self.ap);
        fluid
            .position
            .par_iter_mut()
            .zip(fluid.velocity.par_iter_mut())
            .zip(fluid.pressure.par_iter_mut().zip(self.uhat.par_iter_mut()))
            .enumerate()
            .for_each(|(i, ((x, u), (p, uh)))| {
                for k in 0..D {
                    u[k] = u0[i][k] + c * au[i][k];
                    uh[k] = u[k] + c * auhat[i][k];
                    x[k] = x0[i][k] + c * uh[k];
                }
                *p = p0[i] + c * ap[i];
                domain.wrap(x);
            });
    }

    /// The kick's accelerations of the last evaluation (and EDAC's pressure rate), for a
    /// checkpoint.
    pub(crate) fn carried_state(&self) -> Vec<f64> {
        let mut v = Vec::new();
        super::carried::push_vectors(&mut v, &self.au);
        super::carried::push_vectors(&mut v, &self.auhat);
        v.extend_from_slice(&self.ap);
        v
    }

    /// Restores [`carried_state`](Self::carried_state); false if it does not fit.
    pub(crate) fn restore_carried_state(&mut self, state: &[f64]) -> bool {
        let mut r = super::carried::Reader::new(state);
        r.vectors(&mut self.au)
            && r.vectors(&mut self.auhat)
            && r.scalars(&mut self.ap)
            && r.finished()
    }

    pub(crate) fn reorder_arrays(&mut self, order: &[u32]) {
        gather(&mut self.au, order, &mut self.scratch_vectors);
        gather(&mut self.auhat, order, &mut self.scratch_vectors);
        gather(&mut self.uhat, order, &mut self.scratch_vectors);
        gather(&mut self.ap, order, &mut self.scratch_scalars);
        gather(&mut self.sigma, order, &mut self.scratch_scalars);
        gather(&mut self.pressure_mean, order, &mut self.scratch_scalars);
    }

    pub(crate) fn work_bytes(&self) -> usize {
        let e = &self.extra;
        bytes(&self.sigma)
            + bytes(&self.pressure_mean)
            + bytes(&self.au)
            + bytes(&self.auhat)
            + bytes(&self.uhat)
            + bytes(&self.ap)
            + bytes(&self.scratch_vectors)
            + bytes(&self.scratch_scalars)
            + bytes(&e.u_wall)
            + bytes(&e.uhat)
            + bytes(&e.sigma)
    }
}

impl<K: Kernel<D>, const D: usize> Scheme<D> for Tvf<K, D>
where
    Dim<D>: Rotations<D>,
{
    fn parameters(&self) -> &SchemeParameters {
        &self.parameters
    }

    fn resize(&mut self, n_fluid: usize, boundary: &Boundary<D>) -> Result<(), SchemeError> {
        self.resize_arrays(n_fluid, boundary)
    }

    fn initialise(
        &mut self,
        fluid: &mut ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        context: &mut Evaluation<D>,
    ) -> Result<(), SchemeError> {
        boundary.begin_step();
        self.evaluate(fluid, boundary, domain, context, 0.0)?;
        finish_loads(boundary);
        Ok(())
    }

    fn time_step(&self, h: f64) -> f64 {
        self.parameters.pysph_time_step(h)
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
        self.kick_drift(fluid, domain, dt);
        boundary.begin_step();
        self.evaluate(fluid, boundary, domain, context, time + dt)?;
        finish_loads(boundary);
        self.kick(fluid, dt);
        Ok(())
    }

    fn reorder(&mut self, order: &[u32]) {
        self.reorder_arrays(order);
    }

    fn restart_state(&self) -> Vec<f64> {
        self.carried_state()
    }

    fn restore_restart_state(&mut self, state: &[f64]) -> bool {
        self.restore_carried_state(state)
    }

    fn shift_statistics(&self) -> Option<&ShiftStatistics> {
        None
    }

    fn bytes(&self) -> usize {
        self.work_bytes()
    }
}

#[cfg(test)]
mod tests;
