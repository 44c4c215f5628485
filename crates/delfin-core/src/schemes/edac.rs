//! Entropically damped artificial compressibility (Ramachandran & Puri 2019, Comput. Fluids
//! 179:579), internal-flow form with transport velocity, PySPH 1.0b2's `EDACScheme` semantics
//! (equations.md §3).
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
use super::{Counters, Scheme, SchemeError, SchemeParameters};
use crate::boundary::Boundary;
use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::neighbours::NeighbourList;
use crate::particles::ParticleSet;
use crate::vector::Vector;

/// EDAC scheme.
pub struct Edac<K: Kernel<D>, const D: usize> {
    core: Tvf<K, D>,
    x0: Vec<Vector<D>>,
    u0: Vec<Vector<D>>,
    p0: Vec<f64>,
}

impl<K: Kernel<D>, const D: usize> Edac<K, D> {
    /// An EDAC scheme with the given parameters.
    pub fn new(parameters: SchemeParameters) -> Self {
        Edac {
            core: Tvf::with_law(parameters, PressureLaw::Edac),
            x0: Vec::new(),
            u0: Vec::new(),
            p0: Vec::new(),
        }
    }
}

impl<K: Kernel<D>, const D: usize> Scheme<D> for Edac<K, D> {
    fn parameters(&self) -> &SchemeParameters {
        &self.core.parameters
    }

    fn initialise(
        &mut self,
        fluid: &mut ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
    ) -> Result<(), SchemeError> {
        self.core.resize(fluid, boundary)?;
        self.x0.resize(fluid.len(), [0.0; D]);
        self.u0.resize(fluid.len(), [0.0; D]);
        self.p0.resize(fluid.len(), 0.0);
        boundary.begin_step();
        self.core.evaluate(fluid, boundary, domain, 0.0)?;
        super::tvf::finish_loads(boundary);
        Ok(())
    }

    fn supports_walls(&self) -> bool {
        true
    }

    fn time_step(&self, _fluid: &ParticleSet<D>) -> f64 {
        self.core.parameters.pysph_time_step()
    }

    fn step(
        &mut self,
        fluid: &mut ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        time: f64,
        dt: f64,
    ) -> Result<(), SchemeError> {
        self.x0.copy_from_slice(&fluid.position);
        self.u0.copy_from_slice(&fluid.velocity);
        self.p0.copy_from_slice(&fluid.pressure);
        self.core
            .midpoint_update(fluid, domain, (&self.x0, &self.u0, &self.p0), 0.5 * dt);
        boundary.begin_step();
        self.core
            .evaluate(fluid, boundary, domain, time + 0.5 * dt)?;
        super::tvf::finish_loads(boundary);
        self.core
            .midpoint_update(fluid, domain, (&self.x0, &self.u0, &self.p0), dt);
        Ok(())
    }

    fn reorder(&mut self, order: &[u32]) {
        self.core.reorder_arrays(order);
    }

    fn counters(&self) -> Counters {
        self.core.counters
    }

    fn neighbours(&self) -> &NeighbourList {
        &self.core.search.list
    }

    fn bytes_per_particle(&self) -> usize {
        self.core.work_bytes()
    }
}
