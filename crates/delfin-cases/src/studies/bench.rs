//! Benchmarks on the Taylor–Green vortex: particle-steps per second, nanoseconds per
//! neighbour pair per pass per core, neighbours per particle, thread scaling and memory per
//! particle, for each scheme and resolution. Written as a table and as `bench.json`.

use crate::case::error::CaseError;
use crate::cases::taylor_green::TaylorGreen;
use delfin_core::counters::{Counters, PassTiming};
use delfin_core::schemes::SchemeKind;
use delfin_core::Simulation;
use serde_json::json;
use std::path::PathBuf;
use std::time::Instant;

/// What to measure.
#[derive(Debug, Clone)]
pub struct BenchConfig {
    /// Schemes.
    pub schemes: Vec<SchemeKind>,
    /// Resolutions (particles per side).
    pub nx: Vec<usize>,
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
    /// Scheme.
    pub scheme: SchemeKind,
    /// Particles per side.
    pub nx: usize,
    /// Threads.
    pub threads: usize,
    /// Particles.
    pub particles: usize,
    /// Timed steps.
    pub steps: u64,
    /// Wall seconds of the timed steps.
    pub seconds: f64,
    /// Particle-steps per second.
    pub particle_steps_per_second: f64,
    /// Wall time × threads / pair visits, in nanoseconds (cost per pair per pass per core,
    /// all work of the step included).
    pub ns_per_pair: f64,
    /// Listed neighbours per particle (within support + skin).
    pub neighbours_per_particle: f64,
    /// Pair passes per step.
    pub passes_per_step: f64,
    /// Bytes per particle (particle store + scheme work arrays + neighbour lists).
    pub bytes_per_particle: usize,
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

/// Runs one measurement.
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
    let particles = fluid.len();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("thread pool");
    pool.install(|| {
        let mut sim = Simulation::new(prm, fluid, case.domain())?;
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
        Ok(BenchResult {
            scheme,
            nx,
            threads,
            particles,
            steps,
            seconds,
            particle_steps_per_second: particles as f64 * steps as f64 / seconds,
            ns_per_pair: seconds * threads as f64 * 1e9 / pairs,
            neighbours_per_particle: sim.neighbours().pairs() as f64 / particles as f64,
            passes_per_step: passes / steps as f64,
            bytes_per_particle: sim.bytes_per_particle().round() as usize,
            passes: pass_difference(&before, &after),
        })
    })
}

/// Runs every measurement of `config`, printing a table, and writes `bench.json`.
pub fn run_bench(config: &BenchConfig, quiet: bool) -> Result<Vec<BenchResult>, CaseError> {
    let mut results = Vec::new();
    if !quiet {
        println!(
            "{:>11} {:>5} {:>9} {:>3} {:>7} {:>14} {:>9} {:>9} {:>7} {:>7}",
            "scheme",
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
    }
    for &scheme in &config.schemes {
        for &nx in &config.nx {
            for &threads in &config.threads {
                let r = measure(scheme, nx, threads, config.work)?;
                if !quiet {
                    println!(
                        "{:>11} {:>5} {:>9} {:>3} {:>7} {:>14.4e} {:>9.2} {:>9.1} {:>7.1} {:>7}",
                        scheme.name(),
                        nx,
                        r.particles,
                        threads,
                        r.steps,
                        r.particle_steps_per_second,
                        r.ns_per_pair,
                        r.neighbours_per_particle,
                        r.passes_per_step,
                        r.bytes_per_particle
                    );
                }
                results.push(r);
            }
        }
    }
    if !quiet {
        println!();
        println!(
            "{:>11} {:>5} {:>3} {:>22} {:>10} {:>9} {:>7}",
            "scheme", "nx", "thr", "pass", "calls/step", "ns/pair", "share"
        );
        for r in &results {
            for (name, calls, ns, share) in r.pass_rows() {
                let ns = ns.map_or("-".to_string(), |v| format!("{v:.2}"));
                println!(
                    "{:>11} {:>5} {:>3} {:>22} {:>10.2} {:>9} {:>6.1}%",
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
    if let Some(out) = &config.out {
        let rows: Vec<_> = results
            .iter()
            .map(|r| {
                let single = results
                    .iter()
                    .find(|s| s.scheme == r.scheme && s.nx == r.nx && s.threads == 1)
                    .map(|s| r.particle_steps_per_second / s.particle_steps_per_second);
                json!({
                    "scheme": r.scheme.name(), "nx": r.nx, "particles": r.particles, "threads": r.threads,
                    "steps": r.steps, "seconds": r.seconds,
                    "particle_steps_per_second": r.particle_steps_per_second,
                    "ns_per_pair_per_core": r.ns_per_pair,
                    "neighbours_per_particle": r.neighbours_per_particle,
                    "passes_per_step": r.passes_per_step,
                    "bytes_per_particle": r.bytes_per_particle,
                    "speedup_vs_1_thread": single,
                    "passes": r.pass_rows().iter().map(|(name, calls, ns, share)| json!({
                        "name": name, "calls_per_step": calls, "ns_per_pair_per_core": ns,
                        "share_of_step": share,
                    })).collect::<Vec<_>>(),
                })
            })
            .collect();
        let doc = json!({
            "program": "delfin", "version": env!("CARGO_PKG_VERSION"), "case": "taylor-green",
            "cpus": std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1),
            "results": rows,
        });
        let text = serde_json::to_string_pretty(&doc).expect("json");
        delfin_io::atomic_write(out, text.as_bytes()).map_err(CaseError::io(out))?;
    }
    Ok(results)
}
