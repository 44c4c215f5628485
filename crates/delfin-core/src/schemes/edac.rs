//! Entropically damped artificial compressibility (Ramachandran & Puri 2019, Comput. Fluids
//! 179:579), internal-flow form with transport velocity, PySPH 1.0b2's `EDACScheme` semantics
//! (docs/theory.md §10.3).
//!
//! As TVF, but `p̃_ij = [ρ_j (p_i − p̄_i) + ρ_i (p_j − p̄_i)]/(ρ_i + ρ_j)` with p̄_i the plain mean of
//! p over i's neighbourhood, and the pressure evolves by
//! `Dp_i/Dt = Σ_j (ρ_i/ρ_j) c0² m_j u_ij·∇_i W_ij + Σ_j (1/m_i)(σ_i⁻² + σ_j⁻²) η_ij (r_ij·∇_i W_ij)/(r² + 0.01h²) (p_i − p_j)`,
//! `η_ij = 2 ν_e ρ_i ρ_j/(ρ_i + ρ_j)`, `ν_e = α_e h c0 / 8`.
//!
//! Integrator: PySPH's `EDACTVFStep` under `PECIntegrator` (midpoint with a lagged predictor):
//! predict `u = u⁰ + Δt/2 a_old; ũ = u + Δt/2 â_old; r = r⁰ + Δt/2 ũ; p = p⁰ + Δt/2 ṗ_old`,
//! evaluate, then correct `u = u⁰ + Δt a; ũ = u + Δt â; r = r⁰ + Δt ũ; p = p⁰ + Δt ṗ`.

use super::tvf::{PressureLaw, Tvf};
use super::{Scheme, SchemeError, SchemeParameters, ShiftStatistics};
use crate::boundary::{finish_loads, Boundary};
use crate::context::Evaluation;
use crate::dimension::{Dim, Rotations};
use crate::domain::Domain;
use crate::integrator::Stages;
use crate::kernel::Kernel;
use crate::particles::ParticleSet;

/// EDAC scheme.
pub struct Edac<K: Kernel<D>, const D: usize> {
    core: Tvf<K, D>,
    /// The state at the start of the step: positions, velocities and pressures.
    stages: Stages<D>,
}

impl<K: Kernel<D>, const D: usize> Edac<K, D>
where
    Dim<D>: Rotations<D>,
{
    /// An EDAC scheme with the given parameters.
    pub fn new(parameters: SchemeParameters) -> Self {
        Edac {
            core: Tvf::with_law(parameters, PressureLaw::Edac),
            stages: Stages::default(),
        }
    }
}

impl<K: Kernel<D>, const D: usize> Scheme<D> for Edac<K, D>
where
    Dim<D>: Rotations<D>,
{
    fn parameters(&self) -> &SchemeParameters {
        &self.core.parameters
    }

    fn resize(&mut self, n_fluid: usize, boundary: &Boundary<D>) -> Result<(), SchemeError> {
        self.core.resize_arrays(n_fluid, boundary)?;
        self.stages.resize(n_fluid, false);
        Ok(())
    }

    fn initialise(
        &mut self,
        fluid: &mut ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        context: &mut Evaluation<D>,
    ) -> Result<(), SchemeError> {
        boundary.begin_step();
        self.core.evaluate(fluid, boundary, domain, context, 0.0)?;
        finish_loads(boundary);
        Ok(())
    }

    fn time_step(&self, h: f64) -> f64 {
        self.core.parameters.pysph_time_step(h)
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
            .save(&fluid.position, &fluid.velocity, &fluid.pressure);
        self.core
            .midpoint_update(fluid, domain, self.stages.saved(), 0.5 * dt);
        boundary.begin_step();
        self.core
            .evaluate(fluid, boundary, domain, context, time + 0.5 * dt)?;
        finish_loads(boundary);
        self.core
            .midpoint_update(fluid, domain, self.stages.saved(), dt);
        Ok(())
    }

    fn reorder(&mut self, order: &[u32]) {
        self.core.reorder_arrays(order);
    }

    fn restart_state(&self) -> Vec<f64> {
        self.core.carried_state()
    }

    fn restore_restart_state(&mut self, state: &[f64]) -> bool {
        self.core.restore_carried_state(state)
    }

    fn shift_statistics(&self) -> Option<&ShiftStatistics> {
        None
    }

    fn bytes(&self) -> usize {
        self.core.work_bytes() + self.stages.bytes()
    }
}
