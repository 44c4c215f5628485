//! The evaluation context: what every right-hand side needs besides its physics, kept once and
//! owned by [`crate::Simulation`].
//!
//! - the neighbour search over fluid and ghosts (Verlet skin, one list for every pass);
//! - the source arrays of the pair passes: the fluid followed by the ghosts of every wall and
//!   body, gathered before each evaluation, so that the pair loops have no wall branches (without
//!   ghosts the passes read the fluid's own arrays and nothing is copied);
//! - the pass counters.
//!
//! The order of work in one evaluation is the same for every scheme and begins here
//! ([`Evaluation::prepare`]): place the walls and bodies at the evaluation time → gather the
//! positions → bring the neighbour lists up to date. The scheme then fills the values and runs
//! its passes (see each scheme's module header).

use crate::boundary::{Boundary, Ghosts, SeparationScratch};
use crate::counters::Counters;
use crate::dimension::{Dim, Rotations};
use crate::domain::Domain;
use crate::neighbours::{GridError, NeighbourList, NeighbourSearch, Rebuild};
use crate::particles::ParticleSet;
use crate::smoothing::{LengthsRef, SmoothingLengths};
use crate::vector::Vector;
use std::time::Instant;

/// Source arrays of the pair passes: the fluid followed by the ghosts.
#[derive(Debug, Default)]
pub struct Sources<const D: usize> {
    /// Positions.
    pub x: Vec<Vector<D>>,
    /// Velocities (the ghosts': as the scheme's wall treatment sets them).
    pub u: Vec<Vector<D>>,
    /// Densities.
    pub rho: Vec<f64>,
    /// Pressures.
    pub p: Vec<f64>,
    /// Masses.
    pub mass: Vec<f64>,
}

/// Borrowed source arrays: the gathered ones with ghosts, the fluid's own without.
#[derive(Clone, Copy)]
pub struct SourceView<'a, const D: usize> {
    /// Positions.
    pub x: &'a [Vector<D>],
    /// Velocities.
    pub u: &'a [Vector<D>],
    /// Densities.
    pub rho: &'a [f64],
    /// Pressures.
    pub p: &'a [f64],
    /// Masses.
    pub mass: &'a [f64],
}

/// The numbers the context takes from a scheme's parameters: the kernel's support, the
/// Verlet skin and the nominal smoothing length and spacing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EvaluationSettings {
    /// The kernel's support in smoothing lengths.
    pub support_factor: f64,
    /// The Verlet skin as a fraction of the support.
    pub skin_fraction: f64,
    /// The nominal smoothing length h.
    pub h: f64,
    /// The nominal particle spacing Δx.
    pub dx: f64,
}

/// The neighbour search, source arrays, smoothing lengths and counters shared by every scheme.
#[derive(Debug)]
pub struct Evaluation<const D: usize> {
    search: NeighbourSearch<D>,
    /// The source arrays (empty without ghosts).
    pub sources: Sources<D>,
    lengths: SmoothingLengths,
    counters: Counters,
    n_fluid: usize,
    n_ghosts: usize,
    /// The kernel's support in smoothing lengths.
    support_factor: f64,
    /// The Verlet skin as a fraction of the support.
    skin_fraction: f64,
    /// The scheme's nominal smoothing length and spacing.
    nominal: (f64, f64),
    /// The lists without the pairs a thin body comes between, where a body separates pairs
    /// (`boundary/separation.rs`); the passes then read these.
    separated: Option<NeighbourList>,
    /// The full lists have changed since `separated` was last filtered from them.
    lists_changed: bool,
    separation_scratch: SeparationScratch<D>,
}

impl<const D: usize> Evaluation<D> {
    /// A context with `settings` (kernel support, Verlet skin, nominal h and Δx; a scheme's
    /// come from `SchemeParameters::evaluation_settings`); it is sized for its particles by
    /// [`resize`](Self::resize).
    pub fn new(settings: EvaluationSettings) -> Self {
        Evaluation {
            search: NeighbourSearch::default(),
            sources: Sources::default(),
            lengths: SmoothingLengths::default(),
            counters: Counters::default(),
            n_fluid: 0,
            n_ghosts: 0,
            support_factor: settings.support_factor,
            skin_fraction: settings.skin_fraction,
            nominal: (settings.h, settings.dx),
            separated: None,
            lists_changed: true,
            separation_scratch: SeparationScratch::default(),
        }
    }

    /// Sizes the source arrays for the fluid and the ghosts, gathers their smoothing lengths
    /// (the neighbour radius covers the largest) and forces a neighbour rebuild. Allocates
    /// nothing when the sizes are those of the last call and the lengths are uniform.
    pub fn resize(&mut self, fluid: &ParticleSet<D>, ghosts: &Ghosts<D>) {
        let (n_fluid, n_ghosts) = (fluid.len(), ghosts.len());
        self.gather_lengths(fluid, ghosts);
        let all = if n_ghosts > 0 { n_fluid + n_ghosts } else { 0 };
        let z = [0.0; D];
        let s = &mut self.sources;
        s.x.resize(all, z);
        s.u.resize(all, z);
        s.rho.resize(all, 0.0);
        s.p.resize(all, 0.0);
        s.mass.resize(all, 0.0);
        self.n_fluid = n_fluid;
        self.n_ghosts = n_ghosts;
        self.search.invalidate();
    }

    /// Gathers the smoothing lengths of the fluid (in its current order) and the ghosts, and
    /// sets the neighbour radius to the support of the largest.
    pub fn gather_lengths(&mut self, fluid: &ParticleSet<D>, ghosts: &Ghosts<D>) {
        let (h, dx) = self.nominal;
        self.lengths
            .gather(&fluid.smoothing_length, &ghosts.smoothing_length, h, dx);
        let support = self.support_factor * self.lengths.largest();
        self.search
            .set_radius(support, self.skin_fraction * support);
    }

    /// The smoothing lengths.
    pub fn lengths(&self) -> &SmoothingLengths {
        &self.lengths
    }

    /// The smoothing lengths, mutable (to choose their storage; gather them again after).
    pub fn lengths_mut(&mut self) -> &mut SmoothingLengths {
        &mut self.lengths
    }

    /// Calls `f` with the context and the lengths the passes read. The lengths are moved out of
    /// the context for the call (without allocating), so that `f` may use the context mutably.
    pub(crate) fn with_lengths<R>(&mut self, f: impl FnOnce(&mut Self, LengthsRef<'_>) -> R) -> R {
        let lengths = std::mem::take(&mut self.lengths);
        let result = f(self, lengths.get());
        self.lengths = lengths;
        result
    }

    /// The neighbour lists' interaction radius (the kernel support of the largest length).
    pub fn support(&self) -> f64 {
        self.search.support()
    }

    /// Number of fluid particles: sources `0..n_fluid` are the fluid, the rest ghosts.
    pub fn n_fluid(&self) -> usize {
        self.n_fluid
    }

    /// True when the run has ghosts (and the passes read the gathered sources).
    pub fn has_ghosts(&self) -> bool {
        self.n_ghosts > 0
    }

    /// The first steps of every evaluation: places the walls and bodies at `time`, gathers the
    /// positions (fluid, then ghosts) and brings the neighbour lists up to date, leaving out the
    /// pairs a thin body comes between.
    pub fn prepare(
        &mut self,
        fluid: &ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        time: f64,
    ) -> Result<(), GridError>
    where
        Dim<D>: Rotations<D>,
    {
        if self.has_ghosts() {
            // `boundary.place`, in its two timed halves
            let start = Instant::now();
            boundary.move_bodies(time);
            self.counters.time("body motion", start);
            let start = Instant::now();
            boundary.place_ghosts(domain, time);
            let n = self.n_fluid;
            self.sources.x[..n].copy_from_slice(&fluid.position);
            self.sources.x[n..].copy_from_slice(&boundary.ghosts.position);
            self.counters.time("ghost placement", start);
        }
        let positions = if self.has_ghosts() {
            &self.sources.x
        } else {
            &fluid.position
        };
        let start = Instant::now();
        if let Some(reason) = self.search.update_split(positions, domain, self.n_fluid)? {
            self.lists_changed = true;
            self.counters.neighbour_builds += 1;
            match reason {
                Rebuild::Fluid => self.counters.rebuilds_by_fluid += 1,
                Rebuild::Ghosts => self.counters.rebuilds_by_ghosts += 1,
                Rebuild::Fresh => {}
            }
            self.counters.time("neighbour lists", start);
        }
        if self.has_ghosts() && boundary.has_separations() {
            let start = Instant::now();
            let fresh = self.lists_changed || self.separated.is_none();
            let out = self.separated.get_or_insert_with(NeighbourList::default);
            boundary.separate(
                &mut self.separation_scratch,
                &self.sources.x,
                self.n_fluid,
                domain,
                time,
                &self.search.list,
                out,
                fresh,
            );
            self.lists_changed = false;
            self.counters.time("separation", start);
        } else {
            self.separated = None;
        }
        Ok(())
    }

    /// Copies the fluid's velocity, density, pressure and mass into the sources (with ghosts).
    pub fn gather_fluid(&mut self, fluid: &ParticleSet<D>) {
        if self.has_ghosts() {
            let n = self.n_fluid;
            let s = &mut self.sources;
            s.u[..n].copy_from_slice(&fluid.velocity);
            s.rho[..n].copy_from_slice(&fluid.density);
            s.p[..n].copy_from_slice(&fluid.pressure);
            s.mass[..n].copy_from_slice(&fluid.mass);
        }
    }

    /// Copies the ghosts' extrapolated velocity, density, pressure and mass `ρ_g V_g` into the
    /// sources.
    pub fn gather_ghosts(&mut self, ghosts: &Ghosts<D>) {
        if self.has_ghosts() {
            let n = self.n_fluid;
            let s = &mut self.sources;
            s.u[n..].copy_from_slice(&ghosts.velocity);
            s.rho[n..].copy_from_slice(&ghosts.density);
            s.p[n..].copy_from_slice(&ghosts.pressure);
            for (k, m) in s.mass[n..].iter_mut().enumerate() {
                *m = ghosts.mass(k);
            }
        }
    }

    /// The sources the passes read: the gathered arrays with ghosts, the fluid's without.
    pub fn view<'a>(&'a self, fluid: &'a ParticleSet<D>) -> SourceView<'a, D> {
        if self.has_ghosts() {
            let s = &self.sources;
            SourceView {
                x: &s.x,
                u: &s.u,
                rho: &s.rho,
                p: &s.p,
                mass: &s.mass,
            }
        } else {
            SourceView {
                x: &fluid.position,
                u: &fluid.velocity,
                rho: &fluid.density,
                p: &fluid.pressure,
                mass: &fluid.mass,
            }
        }
    }

    /// The current neighbour lists (radius `support + skin`), one row per source.
    pub fn list(&self) -> &NeighbourList {
        self.separated.as_ref().unwrap_or(&self.search.list)
    }

    /// Forces the lists to be rebuilt at the next evaluation (the simulation does this after a
    /// re-sort).
    pub fn invalidate(&mut self) {
        self.search.invalidate();
    }

    /// The positions (fluid, then ghosts) the current lists were built from; `None` when the
    /// next evaluation rebuilds them anyway.
    pub fn neighbour_reference(&self) -> Option<&[Vector<D>]> {
        self.search.reference()
    }

    /// Rebuilds the lists from `reference` (see
    /// [`NeighbourSearch::rebuild_from`](crate::neighbours::NeighbourSearch::rebuild_from)).
    pub fn restore_neighbours(
        &mut self,
        reference: &[Vector<D>],
        domain: &Domain<D>,
    ) -> Result<(), GridError> {
        self.lists_changed = true;
        self.search.rebuild_from(reference, domain)
    }

    /// The work counters.
    pub fn counters(&self) -> &Counters {
        &self.counters
    }

    /// Counts one evaluation of a right-hand side.
    pub(crate) fn count_evaluation(&mut self) {
        self.counters.evaluations += 1;
    }

    /// Records one pair pass over the current lists named `name` that started at `start`.
    pub(crate) fn count_pass(&mut self, name: &'static str, start: Instant) {
        let list = self.separated.as_ref().unwrap_or(&self.search.list);
        self.counters.timed_pass(name, list, start);
    }

    /// Records one pass over the ghosts' rows of the current lists named `name` that started
    /// at `start` (the ghost extrapolation and the loads visit only those).
    pub(crate) fn count_ghost_pass(&mut self, name: &'static str, start: Instant) {
        let list = self.separated.as_ref().unwrap_or(&self.search.list);
        let pairs = list.pairs_from(self.n_fluid);
        self.counters.timed_rows(name, pairs, start);
    }

    /// Times work that is not a pair pass, named `name`, that started at `start`.
    pub(crate) fn count_work(&mut self, name: &'static str, start: Instant) {
        self.counters.time(name, start);
    }

    /// Records one pair pass over the current lists without timing it.
    pub(crate) fn count_untimed_pass(&mut self) {
        let list = self.separated.as_ref().unwrap_or(&self.search.list);
        self.counters.pass(list);
    }

    /// Bytes held, measured from the capacities of every array.
    pub fn bytes(&self) -> usize {
        let s = &self.sources;
        crate::footprint::bytes(&s.x)
            + crate::footprint::bytes(&s.u)
            + crate::footprint::bytes(&s.rho)
            + crate::footprint::bytes(&s.p)
            + crate::footprint::bytes(&s.mass)
            + self.search.bytes()
            + self.separated.as_ref().map_or(0, NeighbourList::bytes)
            + self.lengths.bytes()
    }
}
