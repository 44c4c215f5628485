//! Benchmarks: particle-steps per second, nanoseconds per neighbour pair per pass per core,
//! neighbours per particle, thread scaling and memory per particle, for each scheme and
//! resolution of the Taylor–Green vortex, or for any registered case or case file (the
//! swimmer, the towed cylinder: what walls and bodies add, pass by pass, and how often the
//! neighbour lists are rebuilt and why). Written as a table and as `bench.json`.

use crate::case::error::CaseError;
use crate::case::{Case, Setup};
use crate::cases::taylor_green::TaylorGreen;
use delfin_core::counters::{Counters, PassTiming};
use delfin_core::schemes::SchemeKind;
use delfin_core::Simulation;
use serde_json::json;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// What to measure.
pub struct BenchConfig {
    /// Schemes.
    pub schemes: Vec<SchemeKind>,
    /// Resolutions (particles per side).
    pub nx: Vec<usize>,
    /// Cases to measure in place of the Taylor–Green vortex (`schemes` and `nx` are then not
    /// used), each as resolved: one row per case and thread count.
    pub cases: Vec<Box<dyn Case>>,
    /// A checkpoint the cases start from (the one case it was written with), in place of
    /// their initial state.
    pub start: Option<PathBuf>,
    /// Thread counts.
    pub threads: Vec<usize>,
    /// Target particle-steps per measurement (sets the number of steps).
    pub work: f64,
    /// Where to write `bench.json` (none: do not write).
    pub out: Option<PathBuf>,
}

/// One measurement.
#[derive(Debug, Clone)]
pub struct BenchResult {
    /// The case measured (`taylor-green` for the scheme table).
    pub case: &'static str,
    /// Scheme.
    pub scheme: SchemeKind,
    /// Particles per side (a case's `nx`; 0 where it has none).
    pub nx: usize,
    /// Threads.
    pub threads: usize,
    /// Fluid particles (what a particle-step counts).
    pub particles: usize,
    /// Boundary particles (the ghosts of walls and bodies; none for a periodic flow).
    pub ghosts: usize,
    /// The time the measurement started from (0, or a checkpoint's).
    pub t_start: f64,
    /// Timed steps.
    pub steps: u64,
    /// Wall seconds of the timed steps.
    pub seconds: f64,
    /// Fluid particle-steps per second.
    pub particle_steps_per_second: f64,
    /// Wall time × threads / pair visits, in nanoseconds (cost per pair per pass per core,
    /// all work of the step included).
    pub ns_per_pair: f64,
    /// Listed neighbours per fluid particle (within support + skin, ghosts included).
    pub neighbours_per_particle: f64,
    /// Pair passes per step.
    pub passes_per_step: f64,
    /// Bytes per particle (particle store + scheme work arrays + neighbour lists).
    pub bytes_per_particle: usize,
    /// Neighbour-list builds over the timed steps.
    pub rebuilds: u64,
    /// Of those, the builds a fluid particle's motion forced (more than half the skin).
    pub rebuilds_by_fluid: u64,
    /// Of those, the builds only the boundary particles forced (a moving or deforming body).
    pub rebuilds_by_ghosts: u64,
    /// Each named pass over the timed steps (neighbour-list builds included, with no pairs).
    pub passes: [PassTiming; Counters::TIMING_SLOTS],
}

impl BenchResult {
    /// The timed passes: name, calls per step, nanoseconds per pair per core (pair passes
    /// only) and share of the step's wall time.
    pub fn pass_rows(&self) -> Vec<(&'static str, f64, Option<f64>, f64)> {
        self.passes
            .iter()
            .filter(|t| !t.name.is_empty() && t.calls > 0)
            .map(|t| {
                let ns = (t.pair_visits > 0)
                    .then(|| t.seconds * self.threads as f64 * 1e9 / t.pair_visits as f64);
                (
                    t.name,
                    t.calls as f64 / self.steps as f64,
                    ns,
                    t.seconds / self.seconds,
                )
            })
            .collect()
    }

    /// Neighbour-list builds per step.
    pub fn rebuilds_per_step(&self) -> f64 {
        self.rebuilds as f64 / self.steps as f64
    }
}

/// `after − before`, slot by slot by name.
fn pass_difference(before: &Counters, after: &Counters) -> [PassTiming; Counters::TIMING_SLOTS] {
    let mut out = after.timings;
    for t in out.iter_mut().filter(|t| !t.name.is_empty()) {
        if let Some(b) = before.timing(t.name) {
            t.calls -= b.calls;
            t.pair_visits -= b.pair_visits;
            t.seconds -= b.seconds;
        }
    }
    out
}

/// Runs one measurement on the Taylor–Green vortex.
pub fn measure(
    scheme: SchemeKind,
    nx: usize,
    threads: usize,
    work: f64,
) -> Result<BenchResult, CaseError> {
    let case = TaylorGreen {
        nx,
        ..Default::default()
    };
    let prm = case.scheme_parameters(scheme);
    let fluid = case.build_fluid(&prm);
    in_pool(threads, || {
        let sim = Simulation::new(prm, fluid, case.domain())?;
        time_steps(sim, "taylor-green", nx, threads, work)
    })
}

/// Runs one measurement on `case` as resolved, from its initial state or from the checkpoint
/// at `start` (written by a run of the case).
pub fn measure_case(
    case: &dyn Case,
    start: Option<&Path>,
    threads: usize,
    work: f64,
) -> Result<BenchResult, CaseError> {
    let nx = case
        .parameters_json()
        .get("nx")
        .and_then(|v| v.as_u64())
        .unwrap_or(0) as usize;
    in_pool(threads, || {
        let Setup {
            parameters,
            fluid,
            boundary,
            domain,
            ..
        } = case.setup()?;
        let mut sim = Simulation::with_boundary(parameters, fluid, boundary, domain)?;
        if let Some(path) = start {
            crate::driver::checkpoint::restore(path, &mut sim)?;
        }
        time_steps(sim, case.name(), nx, threads, work)
    })
}

/// Runs `f` on a pool of `threads` workers.
fn in_pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("thread pool")
        .install(f)
}

/// Three steps untimed (the first builds the lists), then enough timed steps for `work`
/// particle-steps (at least three).
fn time_steps(
    mut sim: Simulation<2>,
    case: &'static str,
    nx: usize,
    threads: usize,
    work: f64,
) -> Result<BenchResult, CaseError> {
    let particles = sim.fluid.len();
    let t_start = sim.time();
    for _ in 0..3 {
        sim.step(f64::INFINITY)?;
    }
    let steps = ((work / particles as f64).ceil() as u64).max(3);
    let before = *sim.counters();
    let start = Instant::now();
    for _ in 0..steps {
        sim.step(f64::INFINITY)?;
    }
    let seconds = start.elapsed().as_secs_f64();
    let after = *sim.counters();
    let pairs = (after.pair_visits - before.pair_visits) as f64;
    let passes = (after.passes - before.passes) as f64;
    let list = sim.neighbours();
    let fluid_pairs = list.pairs() - list.pairs_from(particles);
    Ok(BenchResult {
        case,
        scheme: sim.scheme().parameters().kind,
        nx,
        threads,
        particles,
        ghosts: sim.boundary.ghosts.len(),
        t_start,
        steps,
        seconds,
        particle_steps_per_second: particles as f64 * steps as f64 / seconds,
        ns_per_pair: seconds * threads as f64 * 1e9 / pairs,
        neighbours_per_particle: fluid_pairs as f64 / particles as f64,
        passes_per_step: passes / steps as f64,
        bytes_per_particle: sim.bytes_per_particle().round() as usize,
        rebuilds: after.neighbour_builds - before.neighbour_builds,
        rebuilds_by_fluid: after.rebuilds_by_fluid - before.rebuilds_by_fluid,
        rebuilds_by_ghosts: after.rebuilds_by_ghosts - before.rebuilds_by_ghosts,
        passes: pass_difference(&before, &after),
    })
}

/// Runs every measurement of `config`, printing a table, and writes `bench.json`.
pub fn run_bench(config: &BenchConfig, quiet: bool) -> Result<Vec<BenchResult>, CaseError> {
    let with_cases = !config.cases.is_empty();
    let mut results = Vec::new();
    if !quiet {
        print_header(with_cases);
    }
    let mut record = |r: BenchResult| {
        if !quiet {
            print_row(&r, with_cases);
        }
        results.push(r);
    };
    if with_cases {
        for case in &config.cases {
            for &threads in &config.threads {
                let start = config.start.as_deref();
                record(measure_case(case.as_ref(), start, threads, config.work)?);
            }
        }
    } else {
        for &scheme in &config.schemes {
            for &nx in &config.nx {
                for &threads in &config.threads {
                    record(measure(scheme, nx, threads, config.work)?);
                }
            }
        }
    }
    if !quiet {
        print_passes(&results);
    }
    if let Some(out) = &config.out {
        let mut doc = json_record(&results);
        if let Some(path) = &config.start {
            doc["from"] = json!(path.display().to_string());
        }
        let text = serde_json::to_string_pretty(&doc).expect("json");
        delfin_io::atomic_write(out, text.as_bytes()).map_err(CaseError::io(out))?;
    }
    Ok(results)
}

/// The first table's header (with the ghosts and rebuild columns where cases are measured).
fn print_header(with_cases: bool) {
    let lead = if with_cases { "case" } else { "scheme" };
    println!(
        "vector path: {} (every scheme's fluid pair passes and the 2D list build; the wall passes are scalar)",
        delfin_core::wide::Path::active().name()
    );
    print!(
        "{lead:>14} {:>5} {:>9} {:>3} {:>7} {:>14} {:>9} {:>9} {:>7} {:>7}",
        "nx",
        "particles",
        "thr",
        "steps",
        "particle-st/s",
        "ns/pair",
        "nbrs/ptcl",
        "passes",
        "B/ptcl"
    );
    if with_cases {
        print!(
            " {:>7} {:>9} {:>8} {:>9}",
            "ghosts", "lists/st", "by fluid", "by ghosts"
        );
    }
    println!();
}

/// One row of the first table.
fn print_row(r: &BenchResult, with_cases: bool) {
    let lead = if with_cases { r.case } else { r.scheme.name() };
    print!(
        "{lead:>14} {:>5} {:>9} {:>3} {:>7} {:>14.4e} {:>9.2} {:>9.1} {:>7.1} {:>7}",
        r.nx,
        r.particles,
        r.threads,
        r.steps,
        r.particle_steps_per_second,
        r.ns_per_pair,
        r.neighbours_per_particle,
        r.passes_per_step,
        r.bytes_per_particle
    );
    if with_cases {
        print!(
            " {:>7} {:>9.3} {:>8} {:>9}",
            r.ghosts,
            r.rebuilds_per_step(),
            r.rebuilds_by_fluid,
            r.rebuilds_by_ghosts
        );
    }
    println!();
}

/// The second table: every timed pass of every measurement.
fn print_passes(results: &[BenchResult]) {
    println!();
    println!(
        "{:>14} {:>11} {:>5} {:>3} {:>22} {:>10} {:>9} {:>7}",
        "case", "scheme", "nx", "thr", "pass", "calls/step", "ns/pair", "share"
    );
    for r in results {
        for (name, calls, ns, share) in r.pass_rows() {
            let ns = ns.map_or("-".to_string(), |v| format!("{v:.2}"));
            println!(
                "{:>14} {:>11} {:>5} {:>3} {:>22} {:>10.2} {:>9} {:>6.1}%",
                r.case,
                r.scheme.name(),
                r.nx,
                r.threads,
                name,
                calls,
                ns,
                100.0 * share
            );
        }
    }
}

/// What `bench.json` holds: the machine's cores and one entry per measurement.
fn json_record(results: &[BenchResult]) -> serde_json::Value {
    let rows: Vec<_> = results
        .iter()
        .map(|r| {
            let single = results
                .iter()
                .find(|s| {
                    s.case == r.case && s.scheme == r.scheme && s.nx == r.nx && s.threads == 1
                })
                .map(|s| r.particle_steps_per_second / s.particle_steps_per_second);
            json!({
                "case": r.case,
                "scheme": r.scheme.name(), "nx": r.nx, "particles": r.particles,
                "ghosts": r.ghosts, "threads": r.threads, "t_start": r.t_start,
                "steps": r.steps, "seconds": r.seconds,
                "particle_steps_per_second": r.particle_steps_per_second,
                "ns_per_pair_per_core": r.ns_per_pair,
                "neighbours_per_particle": r.neighbours_per_particle,
                "passes_per_step": r.passes_per_step,
                "bytes_per_particle": r.bytes_per_particle,
                "speedup_vs_1_thread": single,
                "neighbour_builds": r.rebuilds,
                "rebuilds_by_fluid": r.rebuilds_by_fluid,
                "rebuilds_by_ghosts": r.rebuilds_by_ghosts,
                "passes": r.pass_rows().iter().map(|(name, calls, ns, share)| json!({
                    "name": name, "calls_per_step": calls, "ns_per_pair_per_core": ns,
                    "share_of_step": share,
                })).collect::<Vec<_>>(),
            })
        })
        .collect();
    let cases: Vec<_> = {
        let mut c: Vec<&str> = results.iter().map(|r| r.case).collect();
        c.dedup();
        c
    };
    json!({
        "program": "delfin", "version": env!("CARGO_PKG_VERSION"),
        "case": if cases.len() == 1 { json!(cases[0]) } else { json!(cases) },
        "cpus": std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1),
        "vector_path": delfin_core::wide::Path::active().name(),
        "results": rows,
    })
}
