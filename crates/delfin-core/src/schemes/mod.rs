//! SPH schemes: the δ-SPH family (δ⁺-SPH, δ-SPH, the seed's three iterations) and the reference
//! schemes WCSPH, TVF and EDAC with PySPH 1.0b2's semantics.
//!
//! A scheme owns what one right-hand-side evaluation computes and the stage order of its
//! integrator (RK4 or Euler for the δ family; predictor–corrector for WCSPH; kick–drift–kick for
//! TVF and EDAC). Each is a preset selectable by name through [`SchemeKind`].

pub mod delta;
pub mod edac;
mod parameters;
pub mod tvf;
pub mod wcsph;

pub use parameters::{IntegratorKind, SchemeKind, SchemeParameters, UnknownScheme};

use crate::boundary::Boundary;
use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::lanes::F64x2;
use crate::neighbours::{BoxTooSmall, NeighbourList};
use crate::particles::ParticleSet;
use crate::vector::Vector;

/// Work counters of a scheme, for benchmarks.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Counters {
    /// Neighbour-pair visits summed over all passes.
    pub pair_visits: u64,
    /// Pair passes executed.
    pub passes: u64,
    /// Neighbour list builds.
    pub neighbour_builds: u64,
    /// Right-hand-side evaluations.
    pub evaluations: u64,
    /// Wall time and pair visits of each named pass (and of the neighbour-list builds), in the
    /// order first seen; unused slots have an empty name.
    pub timings: [PassTiming; Counters::TIMING_SLOTS],
}

/// Accumulated wall time of one named pass.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PassTiming {
    /// Pass name (empty: unused slot).
    pub name: &'static str,
    /// Times the pass ran.
    pub calls: u64,
    /// Neighbour-pair visits over those calls (0 for work that is not a pair pass).
    pub pair_visits: u64,
    /// Wall seconds over those calls.
    pub seconds: f64,
}

impl Counters {
    /// Number of distinct pass names a scheme can time.
    pub const TIMING_SLOTS: usize = 8;

    /// Records one pair pass over `list`.
    pub(crate) fn pass(&mut self, list: &NeighbourList) {
        self.passes += 1;
        self.pair_visits += list.pairs() as u64;
    }

    /// Records one pair pass over `list` named `name` that started at `start`.
    pub(crate) fn timed_pass(
        &mut self,
        name: &'static str,
        list: &NeighbourList,
        start: std::time::Instant,
    ) {
        let seconds = start.elapsed().as_secs_f64();
        let pairs = list.pairs() as u64;
        self.passes += 1;
        self.pair_visits += pairs;
        self.add_time(name, pairs, seconds);
    }

    /// Adds the wall time since `start` to the timing named `name` (work that is not a pair
    /// pass).
    pub(crate) fn time(&mut self, name: &'static str, start: std::time::Instant) {
        self.add_time(name, 0, start.elapsed().as_secs_f64());
    }

    fn add_time(&mut self, name: &'static str, pairs: u64, seconds: f64) {
        let slot = self
            .timings
            .iter()
            .position(|t| t.name == name || t.name.is_empty());
        if let Some(k) = slot {
            let t = &mut self.timings[k];
            t.name = name;
            t.calls += 1;
            t.pair_visits += pairs;
            t.seconds += seconds;
        }
    }

    /// The timing named `name`, if any.
    pub fn timing(&self, name: &str) -> Option<&PassTiming> {
        self.timings
            .iter()
            .find(|t| !t.name.is_empty() && t.name == name)
    }
}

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

/// Errors a scheme can raise while stepping.
#[derive(Debug, Clone, PartialEq)]
pub enum SchemeError {
    /// The periodic box is too small for the neighbour radius.
    Box(BoxTooSmall),
    /// The scheme has no wall treatment, but the run has walls or bodies.
    WallsUnsupported(&'static str),
    /// The scheme cannot integrate free bodies.
    FreeBodiesUnsupported(&'static str),
}

impl std::fmt::Display for SchemeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SchemeError::Box(b) => b.fmt(f),
            SchemeError::FreeBodiesUnsupported(name) => write!(
                f,
                "scheme `{name}` cannot move free bodies; use a δ-SPH-family scheme (delta-plus, delta-sph)"
            ),
            SchemeError::WallsUnsupported(name) => write!(
                f,
                "scheme `{name}` has no wall treatment yet; walls and bodies need delta-plus, delta-sph, iteration1-3 or tvf"
            ),
        }
    }
}

impl std::error::Error for SchemeError {}

impl From<BoxTooSmall> for SchemeError {
    fn from(b: BoxTooSmall) -> Self {
        SchemeError::Box(b)
    }
}

/// What a scheme provides to the simulation driver.
pub trait Scheme<const D: usize>: Send {
    /// The resolved parameters.
    fn parameters(&self) -> &SchemeParameters;

    /// Prepares work arrays and performs the initial evaluation at t = 0.
    fn initialise(
        &mut self,
        fluid: &mut ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
    ) -> Result<(), SchemeError>;

    /// Whether the scheme couples to walls and bodies (ghost particles).
    fn supports_walls(&self) -> bool {
        false
    }

    /// The stable time step for the current state.
    fn time_step(&self, fluid: &ParticleSet<D>) -> f64;

    /// Advances the fluid (and the walls and bodies) from `time` by `dt`.
    fn step(
        &mut self,
        fluid: &mut ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        time: f64,
        dt: f64,
    ) -> Result<(), SchemeError>;

    /// Re-orders the scheme's persistent per-particle arrays (`new[k] = old[order[k]]`).
    fn reorder(&mut self, order: &[u32]);

    /// Forces the neighbour lists to be rebuilt at the next evaluation. A run does this at
    /// every checkpoint, so that a resumed run (which starts with fresh lists) visits the
    /// neighbours in the same order as the uninterrupted one.
    fn invalidate_neighbours(&mut self) {}

    /// The state beyond the particles that carries from one step to the next, for an exact
    /// restart; `None` when the scheme cannot be restarted exactly.
    fn restart_state(&self) -> Option<Vec<f64>> {
        None
    }

    /// Restores what [`restart_state`](Self::restart_state) returned; false if it does not fit.
    fn restore_restart_state(&mut self, _state: &[f64]) -> bool {
        false
    }

    /// Shift statistics, for shifting schemes.
    fn shift_statistics(&self) -> Option<&ShiftStatistics> {
        None
    }

    /// Work counters.
    fn counters(&self) -> Counters;

    /// The current neighbour lists (radius `support + skin`).
    fn neighbours(&self) -> &NeighbourList;

    /// Bytes of per-particle storage held by the scheme (work arrays and neighbour lists).
    fn bytes_per_particle(&self) -> usize;
}

/// Geometry of one pair: `r_ij`, `r`, `W_ij` and `W'(r)/r` (so that `∇_i W_ij = f r_ij`).
#[inline(always)]
pub(crate) fn pair_geometry<K: Kernel<D>, const D: usize>(
    domain: &Domain<D>,
    xi: &Vector<D>,
    xj: &Vector<D>,
    h: f64,
) -> (Vector<D>, f64, f64, f64) {
    let r_ij = domain.displacement(xi, xj);
    let r = crate::vector::norm2(&r_ij).sqrt();
    let (w, f) = K::value_and_factor(r, h);
    (r_ij, r, w, f)
}

/// The box's minimum-image constants in lanes, by value so the pair loops keep them in
/// registers.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Image<const D: usize> {
    periodic: [bool; D],
    length: [F64x2; D],
    half: [F64x2; D],
    minus_half: [F64x2; D],
}

impl<const D: usize> Image<D> {
    pub(crate) fn of(domain: &Domain<D>) -> Self {
        let z = F64x2::splat(0.0);
        let mut image = Image {
            periodic: domain.periodic,
            length: [z; D],
            half: [z; D],
            minus_half: [z; D],
        };
        for k in 0..D {
            let l = domain.upper[k] - domain.lower[k];
            let half = 0.5 * l;
            image.length[k] = F64x2::splat(l);
            image.half[k] = F64x2::splat(half);
            image.minus_half[k] = F64x2::splat(-half);
        }
        image
    }
}

/// Geometry of two pairs `(i, a)` and `(i, b)` in lanes: `r_ij` per axis, `r²`, `W` and `F`,
/// each lane the bits [`pair_geometry`] gives. With `pad`, lane 1 is padding: its `r_ij` is
/// set to `far` along axis 0 (beyond the support, so `W = F = 0`) and every term of that lane
/// is an exact zero.
#[inline(always)]
#[allow(clippy::type_complexity)]
pub(crate) fn pair_geometry_x2<K: Kernel<D>, const D: usize>(
    image: &Image<D>,
    xi: &Vector<D>,
    xa: &Vector<D>,
    xb: &Vector<D>,
    h: f64,
    pad: Option<f64>,
) -> ([F64x2; D], F64x2, F64x2, F64x2) {
    let mut r_ij = [F64x2::splat(0.0); D];
    let mut r2 = F64x2::splat(0.0);
    for k in 0..D {
        let mut v = F64x2::splat(xi[k]) - F64x2::new(xa[k], xb[k]);
        if image.periodic[k] {
            // Domain::displacement's two selects, lane by lane
            v = v - v.where_greater(image.half[k], image.length[k]);
            v = v + v.where_less(image.minus_half[k], image.length[k]);
        }
        if let Some(far) = pad {
            v = F64x2::new(v.to_array()[0], if k == 0 { far } else { 0.0 });
        }
        r_ij[k] = v;
        r2 = r2 + v * v;
    }
    let (w, f) = K::value_and_factor_x2(r2.sqrt(), h);
    (r_ij, r2, w, f)
}

/// Calls `visit(a, b, pad)` for the neighbours of one particle two at a time, in list order;
/// an odd last neighbour comes as `(a, a, true)` (lane 1 is padding).
#[inline(always)]
pub(crate) fn for_each_neighbour_pair(list: &[u32], mut visit: impl FnMut(usize, usize, bool)) {
    let mut chunks = list.chunks_exact(2);
    for c in &mut chunks {
        visit(c[0] as usize, c[1] as usize, false);
    }
    if let [a] = chunks.remainder() {
        visit(*a as usize, *a as usize, true);
    }
}

/// Creates the scheme for `parameters`, monomorphised over its kernel.
pub fn build<const D: usize>(parameters: SchemeParameters) -> Box<dyn Scheme<D>> {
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
    match parameters.kind {
        SchemeKind::Wcsph => with_kernel!(Wcsph),
        SchemeKind::Tvf => with_kernel!(Tvf),
        SchemeKind::Edac => with_kernel!(Edac),
        _ => with_kernel!(DeltaSph),
    }
}

pub(crate) use crate::particles::gather;
