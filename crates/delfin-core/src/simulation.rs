//! The time loop: a particle set, a domain and a scheme, stepped with stability checks and
//! periodic spatial re-sorting. Cases never write their own time loop.

use crate::boundary::Boundary;
use crate::context::Evaluation;
use crate::counters::Counters;
use crate::dimension::{Dim, Rotations};
use crate::domain::Domain;
use crate::neighbours::{CellGrid, NeighbourList};
use crate::particles::ParticleSet;
use crate::particles::ReorderScratch;
use crate::schemes::{
    build, check_wall_models, Scheme, SchemeError, SchemeFamily, SchemeKind, SchemeParameters,
};

/// Why a run stopped.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// The scheme could not evaluate (e.g. the box is too small for the kernel).
    Scheme(SchemeError),
    /// A quantity left its admissible range.
    Unstable {
        /// Step number at which it was detected (after the step).
        step: u64,
        /// Simulation time.
        time: f64,
        /// Stable identifier of the offending particle.
        particle: u64,
        /// Which quantity.
        quantity: &'static str,
        /// Its value.
        value: f64,
        /// The admissible range of the quantity, where it has one.
        allowed: Option<(f64, f64)>,
    },
}

impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StepError::Scheme(e) => write!(f, "{e}"),
            StepError::Unstable {
                step,
                time,
                particle,
                quantity,
                value,
                allowed,
            } => {
                write!(f, "unstable at step {step}, t = {time:.6}: particle {particle} has {quantity} = {value:.6}")?;
                match allowed {
                    Some((lo, hi)) => write!(f, " (admissible {lo} to {hi})"),
                    None => write!(f, " (not finite)"),
                }
            }
        }
    }
}

impl std::error::Error for StepError {}

impl From<SchemeError> for StepError {
    fn from(e: SchemeError) -> Self {
        StepError::Scheme(e)
    }
}

/// The admissible density band, as multiples of ρ0, for a scheme. Where ρ comes from the
/// continuity equation (δ family, WCSPH) a density of half or twice ρ0 means a pressure of the
/// order of ρ0 c0², far beyond any weakly compressible flow: the run has failed. Where ρ is a
/// summation density (TVF, EDAC) it only weights the pairs, and two particles passing close by
/// can transiently double it, so the band is wider.
pub fn default_density_band(kind: SchemeKind) -> (f64, f64) {
    match kind.family() {
        SchemeFamily::Tvf | SchemeFamily::Edac => (0.1, 10.0),
        SchemeFamily::Delta | SchemeFamily::Wcsph => (0.5, 2.0),
    }
}

/// A running simulation of one fluid.
pub struct Simulation<const D: usize>
where
    Dim<D>: Rotations<D>,
{
    /// The fluid particles.
    pub fluid: ParticleSet<D>,
    /// The box.
    pub domain: Domain<D>,
    /// Walls and bodies.
    pub boundary: Boundary<D>,
    scheme: Box<dyn Scheme<D>>,
    context: Evaluation<D>,
    time: f64,
    steps: u64,
    /// Re-sort particles along the cell order every this many steps (0: never).
    pub resort_interval: u64,
    /// Admissible density band, as multiples of ρ0.
    pub density_band: (f64, f64),
    grid: CellGrid<D>,
    scratch: ReorderScratch<D>,
}

impl<const D: usize> Simulation<D>
where
    Dim<D>: Rotations<D>,
{
    /// Builds the scheme for `parameters` and performs its initial evaluation.
    pub fn new(
        parameters: SchemeParameters,
        fluid: ParticleSet<D>,
        domain: Domain<D>,
    ) -> Result<Self, StepError> {
        Self::with_boundary(parameters, fluid, Boundary::new(), domain)
    }

    /// As [`new`](Self::new), with walls and bodies.
    pub fn with_boundary(
        parameters: SchemeParameters,
        fluid: ParticleSet<D>,
        boundary: Boundary<D>,
        domain: Domain<D>,
    ) -> Result<Self, StepError> {
        let scheme = build::<D>(parameters)?;
        let mut sim = Simulation {
            fluid,
            domain,
            boundary,
            scheme,
            context: Evaluation::new(parameters.evaluation_settings()),
            time: 0.0,
            steps: 0,
            resort_interval: 50,
            density_band: default_density_band(parameters.kind),
            grid: CellGrid::default(),
            scratch: ReorderScratch::default(),
        };
        sim.resize()?;
        sim.scheme.initialise(
            &mut sim.fluid,
            &mut sim.boundary,
            &sim.domain,
            &mut sim.context,
        )?;
        sim.check()?;
        Ok(sim)
    }

    /// Sizes the context's and the scheme's arrays for the current particles and gathers their
    /// smoothing lengths. Call it after inserting or removing particles or changing their
    /// smoothing lengths; a step never calls it, so a step allocates nothing.
    pub fn resize(&mut self) -> Result<(), StepError> {
        check_wall_models(self.scheme.parameters().kind, &self.boundary)?;
        self.context.resize(&self.fluid, &self.boundary.ghosts);
        self.scheme.resize(self.fluid.len(), &self.boundary)?;
        Ok(())
    }

    /// Current time.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Steps taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The scheme.
    pub fn scheme(&self) -> &dyn Scheme<D> {
        self.scheme.as_ref()
    }

    /// The time step the scheme would take now.
    pub fn time_step(&self) -> f64 {
        self.scheme.time_step(self.context.lengths().smallest())
    }

    /// Takes one step of at most `max_dt`; returns the step taken.
    pub fn step(&mut self, max_dt: f64) -> Result<f64, StepError> {
        let dt = self.time_step().min(max_dt);
        self.scheme.step(
            &mut self.fluid,
            &mut self.boundary,
            &self.domain,
            &mut self.context,
            self.time,
            dt,
        )?;
        self.time += dt;
        self.steps += 1;
        self.boundary.accumulate_impulse(dt);
        self.check()?;
        if self.resort_interval > 0 && self.steps.is_multiple_of(self.resort_interval) {
            self.resort()?;
        }
        Ok(dt)
    }

    /// Steps until `t_end` (the last step is shortened to land on it), calling `observe` after
    /// each step.
    pub fn advance_to(
        &mut self,
        t_end: f64,
        mut observe: impl FnMut(&Self),
    ) -> Result<(), StepError> {
        let tolerance = 1e-12 * t_end.abs().max(1.0);
        while t_end - self.time > tolerance {
            self.step(t_end - self.time)?;
            observe(self);
        }
        Ok(())
    }

    /// The scheme, mutable (for restarts).
    pub fn scheme_mut(&mut self) -> &mut dyn Scheme<D> {
        self.scheme.as_mut()
    }

    /// Reads the smoothing lengths per particle even when they are all equal (the path that
    /// adaptive refinement takes), from the next step on. Both paths give the same bits; this is
    /// how the tests check it.
    pub fn store_lengths_per_particle(&mut self, on: bool) {
        self.context.lengths_mut().set_always_per_particle(on);
        self.context
            .gather_lengths(&self.fluid, &self.boundary.ghosts);
    }

    /// The smoothing lengths of the fluid and the ghosts, as the passes read them.
    pub fn lengths(&self) -> &crate::smoothing::SmoothingLengths {
        self.context.lengths()
    }

    /// The work counters of every evaluation so far.
    pub fn counters(&self) -> &Counters {
        self.context.counters()
    }

    /// The current neighbour lists (fluid, then ghosts).
    pub fn neighbours(&self) -> &NeighbourList {
        self.context.list()
    }

    /// Forces the neighbour lists to be rebuilt at the next evaluation.
    pub fn invalidate_neighbours(&mut self) {
        self.context.invalidate();
    }

    /// The positions (fluid, then ghosts) the current neighbour lists were built from, `None`
    /// when the next evaluation rebuilds them anyway. A checkpoint saves them, so that a
    /// resumed run rebuilds the same lists ([`restore_neighbours`](Self::restore_neighbours))
    /// and visits the neighbours in the same order as a run that never stopped, and writing a
    /// checkpoint changes nothing in the run.
    pub fn neighbour_reference(&self) -> Option<&[crate::vector::Vector<D>]> {
        self.context.neighbour_reference()
    }

    /// Rebuilds the neighbour lists from positions saved by
    /// [`neighbour_reference`](Self::neighbour_reference) (after [`resize`](Self::resize));
    /// refused when their count is not that of the fluid and the ghosts.
    pub fn restore_neighbours(
        &mut self,
        reference: &[crate::vector::Vector<D>],
    ) -> Result<(), String> {
        let expected = self.fluid.len() + self.boundary.ghosts.len();
        if reference.len() != expected {
            return Err(format!(
                "{} neighbour reference positions for {expected} particles and ghosts",
                reference.len()
            ));
        }
        self.context
            .restore_neighbours(reference, &self.domain)
            .map_err(|e| e.to_string())
    }

    /// Bytes held per fluid particle by the particle set, the context and the scheme, measured
    /// from the capacities of their arrays.
    pub fn bytes_per_particle(&self) -> f64 {
        let total = self.fluid.bytes() + self.context.bytes() + self.scheme.bytes();
        total as f64 / self.fluid.len().max(1) as f64
    }

    /// Sets the clock (for restarts).
    pub fn set_clock(&mut self, time: f64, steps: u64) {
        self.time = time;
        self.steps = steps;
    }

    /// Recomputes p from ρ through the scheme's equation of state (a no-op for EDAC, whose
    /// pressure is a state variable). Schemes leave p at its value from the last evaluation,
    /// which for multi-stage integrators lags the final density; call this before output.
    pub fn refresh_pressure(&mut self) {
        if let Some(eos) = self.scheme.parameters().equation_of_state() {
            for (p, &rho) in self.fluid.pressure.iter_mut().zip(&self.fluid.density) {
                *p = eos.pressure(rho);
            }
        }
    }

    /// Re-orders the particles along the cell order of the neighbour grid, for cache locality.
    pub fn resort(&mut self) -> Result<(), StepError> {
        let radius = self.context.support();
        self.grid
            .build(&self.fluid.position, &self.domain, radius)
            .map_err(|e| StepError::Scheme(SchemeError::Box(e)))?;
        let order = self.grid.ordering();
        self.fluid.reorder(order, &mut self.scratch);
        self.scheme.reorder(order);
        self.context.invalidate();
        if !self.context.lengths().is_uniform() {
            self.context
                .gather_lengths(&self.fluid, &self.boundary.ghosts);
        }
        Ok(())
    }

    /// Checks every particle for non-finite values and densities outside the band.
    fn check(&self) -> Result<(), StepError> {
        let rho0 = self.scheme.parameters().rho0;
        let (lo, hi) = (self.density_band.0 * rho0, self.density_band.1 * rho0);
        let f = &self.fluid;
        for i in 0..f.len() {
            let bad = |quantity, value| StepError::Unstable {
                step: self.steps,
                time: self.time,
                particle: f.id[i],
                quantity,
                value,
                allowed: None,
            };
            let rho = f.density[i];
            if !rho.is_finite() || rho < lo || rho > hi {
                return Err(StepError::Unstable {
                    step: self.steps,
                    time: self.time,
                    particle: f.id[i],
                    quantity: "density",
                    value: rho,
                    allowed: Some((lo, hi)),
                });
            }
            for k in 0..D {
                if !f.velocity[i][k].is_finite() {
                    return Err(bad("velocity", f.velocity[i][k]));
                }
                if !f.position[i][k].is_finite() {
                    return Err(bad("position", f.position[i][k]));
                }
            }
            if !f.pressure[i].is_finite() {
                return Err(bad("pressure", f.pressure[i]));
            }
        }
        Ok(())
    }
}
