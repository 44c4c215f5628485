//! Work counters of the evaluations: pair visits, passes, neighbour-list builds, evaluations,
//! and the wall time of every named pass, which `delfin bench` reports per pass.

use crate::neighbours::NeighbourList;

/// Work counters of a simulation's evaluations, for benchmarks.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Counters {
    /// Neighbour-pair visits summed over all passes.
    pub pair_visits: u64,
    /// Pair passes executed.
    pub passes: u64,
    /// Neighbour list builds.
    pub neighbour_builds: u64,
    /// Of those, the builds a fluid particle's motion forced (more than half the skin).
    pub rebuilds_by_fluid: u64,
    /// Of those, the builds the boundary particles alone forced (a moving or deforming body).
    pub rebuilds_by_ghosts: u64,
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
    pub const TIMING_SLOTS: usize = 16;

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

    /// Records one pass over `pairs` of the lists' pairs (the rows it visits) named `name`
    /// that started at `start`.
    pub(crate) fn timed_rows(
        &mut self,
        name: &'static str,
        pairs: usize,
        start: std::time::Instant,
    ) {
        let seconds = start.elapsed().as_secs_f64();
        self.passes += 1;
        self.pair_visits += pairs as u64;
        self.add_time(name, pairs as u64, seconds);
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
