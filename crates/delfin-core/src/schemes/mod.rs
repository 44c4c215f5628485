//! SPH schemes: the δ-SPH family (δ⁺-SPH, δ-SPH, the 2020 report's three iterations) and the reference
//! schemes WCSPH, TVF and EDAC with PySPH 1.0b2's semantics.
//!
//! A scheme owns what one right-hand-side evaluation computes and the stage order of its
//! integrator (RK4 or Euler for the δ family; predictor–corrector for WCSPH; kick–drift–kick for
//! TVF and EDAC). Each is a preset selectable by name through [`SchemeKind`].

mod carried;
pub mod delta;
pub mod edac;
mod parameters;
pub mod tvf;
pub mod wcsph;

pub use parameters::{
    DensityDiffusion, IntegratorKind, SchemeFamily, SchemeKind, SchemeParameters, Shifting,
    TimeStep, TvfParameters, UnknownScheme, ViscousParameters, WcsphParameters,
};

use crate::boundary::{Boundary, WallModel};
use crate::context::Evaluation;
use crate::dimension::{Dim, Rotations};
use crate::domain::Domain;
use crate::neighbours::GridError;
use crate::particles::ParticleSet;

/// Statistics of the particle shifts |δr|/Δx, accumulated over the run.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ShiftStatistics {
    /// Largest |δr|/Δx seen.
    pub max: f64,
    /// Sum of |δr|/Δx over all particles and steps.
    pub sum: f64,
    /// Number of shifts accumulated.
    pub samples: u64,
    /// Shifts zeroed by the optional clamp.
    pub clamped: u64,
    /// Histogram counts for the bins of [`ShiftStatistics::BIN_EDGES`] (last bin open-ended).
    pub histogram: [u64; 9],
    /// Largest |δr|/Δx in the most recent step.
    pub last_max: f64,
    /// Mean |δr|/Δx in the most recent step.
    pub last_mean: f64,
}

impl ShiftStatistics {
    /// Lower edges of the histogram bins of |δr|/Δx.
    pub const BIN_EDGES: [f64; 9] = [0.0, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.075, 0.1];

    /// Mean |δr|/Δx over the run.
    pub fn mean(&self) -> f64 {
        if self.samples == 0 {
            0.0
        } else {
            self.sum / self.samples as f64
        }
    }

    pub(crate) fn record_step(&mut self, shifts: impl Iterator<Item = f64>) {
        let mut step_max = 0.0f64;
        let mut step_sum = 0.0;
        let mut n = 0u64;
        for s in shifts {
            step_max = step_max.max(s);
            step_sum += s;
            n += 1;
            let bin = Self::BIN_EDGES.iter().rposition(|&e| s >= e).unwrap_or(0);
            self.histogram[bin] += 1;
        }
        self.max = self.max.max(step_max);
        self.sum += step_sum;
        self.samples += n;
        self.last_max = step_max;
        self.last_mean = if n > 0 { step_sum / n as f64 } else { 0.0 };
    }
}

/// Errors a scheme can raise while it is built or stepped.
#[derive(Debug, Clone, PartialEq)]
pub enum SchemeError {
    /// The particles do not fit a neighbour grid (a periodic box too small for the radius, or
    /// particles spread far beyond the box).
    Box(GridError),
    /// The scheme cannot integrate free bodies.
    FreeBodiesUnsupported(&'static str),
    /// A body's wall model is not one the scheme implements.
    WallModel {
        /// The scheme's name.
        scheme: &'static str,
        /// The body's name.
        body: String,
        /// The body's model.
        model: WallModel,
        /// The models the scheme implements.
        implemented: &'static [WallModel],
    },
    /// The scheme does not step with this integrator.
    Integrator {
        /// The scheme's name.
        scheme: &'static str,
        /// The integrator's name.
        integrator: &'static str,
    },
}

impl std::fmt::Display for SchemeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SchemeError::Box(b) => b.fmt(f),
            SchemeError::FreeBodiesUnsupported(name) => write!(
                f,
                "scheme `{name}` cannot move free bodies; use a δ-SPH-family scheme ({})",
                SchemeKind::delta_family_allowed()
            ),
            SchemeError::WallModel {
                scheme,
                body,
                model,
                implemented,
            } => {
                let names: Vec<&str> = implemented.iter().map(|m| m.name()).collect();
                write!(
                    f,
                    "body `{body}`: scheme `{scheme}` does not implement the `{}` wall model (it implements: {})",
                    model.name(),
                    names.join(", ")
                )
            }
            SchemeError::Integrator { scheme, integrator } => write!(
                f,
                "scheme `{scheme}` does not step with the `{integrator}` integrator"
            ),
        }
    }
}

impl std::error::Error for SchemeError {}

impl From<GridError> for SchemeError {
    fn from(b: GridError) -> Self {
        SchemeError::Box(b)
    }
}

/// What a scheme provides to the simulation: the physics of one evaluation and the stage order
/// of its integrator. The neighbour search, the source arrays and the counters live in the
/// [`Evaluation`] context the simulation owns and passes in.
pub trait Scheme<const D: usize>: Send
where
    Dim<D>: Rotations<D>,
{
    /// The resolved parameters.
    fn parameters(&self) -> &SchemeParameters;

    /// Sizes the work arrays for `n_fluid` fluid particles and the ghosts of `boundary`. Called
    /// before the first evaluation and whenever the particle count changes; allocates nothing
    /// when the sizes are those of the last call.
    fn resize(&mut self, n_fluid: usize, boundary: &Boundary<D>) -> Result<(), SchemeError>;

    /// Performs the initial evaluation at t = 0.
    fn initialise(
        &mut self,
        fluid: &mut ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        context: &mut Evaluation<D>,
    ) -> Result<(), SchemeError>;

    /// The stable time step for the current state, where `h` is the smallest smoothing length.
    fn time_step(&self, h: f64) -> f64;

    /// Advances the fluid (and the walls and bodies) from `time` by `dt`.
    fn step(
        &mut self,
        fluid: &mut ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        context: &mut Evaluation<D>,
        time: f64,
        dt: f64,
    ) -> Result<(), SchemeError>;

    /// Re-orders the scheme's persistent per-particle arrays (`new[k] = old[order[k]]`) after
    /// the simulation re-sorted the fluid.
    fn reorder(&mut self, order: &[u32]);

    /// The state beyond the particles that carries from one step to the next, for an exact
    /// restart.
    fn restart_state(&self) -> Vec<f64>;

    /// Restores what [`restart_state`](Self::restart_state) returned; false if it does not fit.
    fn restore_restart_state(&mut self, state: &[f64]) -> bool;

    /// Shift statistics, for shifting schemes.
    fn shift_statistics(&self) -> Option<&ShiftStatistics>;

    /// Bytes of work arrays held by the scheme, measured from their capacities.
    fn bytes(&self) -> usize;
}

/// Creates the scheme for `parameters`, monomorphised over its kernel; refuses an integrator
/// the scheme does not step with.
///
/// The schemes of the two dimensions are instantiated once, in this crate ([`build_2d`],
/// [`build_3d`]); this generic entry hands over to them, so that a crate that runs a
/// simulation links the schemes' code instead of compiling its own copy of every scheme,
/// kernel and pass (optimised builds do not share generic instances between crates).
pub fn build<const D: usize>(
    parameters: SchemeParameters,
) -> Result<Box<dyn Scheme<D>>, SchemeError>
where
    Dim<D>: Rotations<D>,
{
    use std::any::Any;
    let built: Box<dyn Any> = match D {
        2 => Box::new(build_2d(parameters)?),
        3 => Box::new(build_3d(parameters)?),
        // `Dim<D>: Rotations<D>` holds for these two alone
        _ => unreachable!("a simulation has 2 or 3 dimensions"),
    };
    Ok(*built
        .downcast::<Box<dyn Scheme<D>>>()
        .expect("the scheme of the dimension asked for"))
}

/// [`build`] in two dimensions, compiled here once.
#[inline(never)]
pub fn build_2d(parameters: SchemeParameters) -> Result<Box<dyn Scheme<2>>, SchemeError> {
    build_in::<2>(parameters)
}

/// [`build`] in three dimensions, compiled here once.
#[inline(never)]
pub fn build_3d(parameters: SchemeParameters) -> Result<Box<dyn Scheme<3>>, SchemeError> {
    build_in::<3>(parameters)
}

fn build_in<const D: usize>(parameters: SchemeParameters) -> Result<Box<dyn Scheme<D>>, SchemeError>
where
    Dim<D>: Rotations<D>,
{
    use crate::kernel::{CubicSpline, KernelKind, QuinticSpline, WendlandC2};
    macro_rules! with_kernel {
        ($ty:ident) => {
            match parameters.kernel {
                KernelKind::WendlandC2 => Box::new($ty::<WendlandC2, D>::new(parameters)),
                KernelKind::QuinticSpline => Box::new($ty::<QuinticSpline, D>::new(parameters)),
                KernelKind::CubicSpline => Box::new($ty::<CubicSpline, D>::new(parameters)),
            }
        };
    }
    use delta::DeltaSph;
    use edac::Edac;
    use tvf::Tvf;
    use wcsph::Wcsph;
    let wrong_integrator = || SchemeError::Integrator {
        scheme: parameters.kind.name(),
        integrator: parameters.integrator.name(),
    };
    let accepted = match parameters.kind.family() {
        SchemeFamily::Delta => matches!(
            parameters.integrator,
            IntegratorKind::RungeKutta4 | IntegratorKind::Euler
        ),
        SchemeFamily::Wcsph => parameters.integrator == IntegratorKind::PredictorCorrector,
        SchemeFamily::Tvf | SchemeFamily::Edac => {
            parameters.integrator == IntegratorKind::KickDriftKick
        }
    };
    if !accepted {
        return Err(wrong_integrator());
    }
    Ok(match parameters.kind.family() {
        SchemeFamily::Delta => with_kernel!(DeltaSph),
        SchemeFamily::Wcsph => with_kernel!(Wcsph),
        SchemeFamily::Tvf => with_kernel!(Tvf),
        SchemeFamily::Edac => with_kernel!(Edac),
    })
}

/// Resolves every body's wall model (its own, or `kind`'s where it names none) and refuses
/// one that `kind` does not implement. Run once per sizing of the arrays, not per evaluation.
pub fn check_wall_models<const D: usize>(
    kind: SchemeKind,
    boundary: &Boundary<D>,
) -> Result<(), SchemeError>
where
    Dim<D>: Rotations<D>,
{
    for body in boundary.bodies() {
        let model: WallModel = body.wall_model.unwrap_or(kind.wall_model());
        if !kind.wall_models().contains(&model) {
            return Err(SchemeError::WallModel {
                scheme: kind.name(),
                body: body.name.clone(),
                model,
                implemented: kind.wall_models(),
            });
        }
    }
    Ok(())
}
