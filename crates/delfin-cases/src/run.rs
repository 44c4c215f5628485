//! Runs the Taylor–Green case into a run directory: `metrics.csv`, `shift.csv` (shifting
//! schemes), ParaView snapshots (`fluid.pvd` + one `.vtu` per output) and `run.json`.
//!
//! Files are written so that a run that stops early (instability, interruption) leaves them
//! consistent: CSV rows are flushed whole, snapshots and the `.pvd` index are replaced
//! atomically, and `run.json` is written at the start (status "running") and rewritten at the end.

use crate::error::CaseError;
use crate::taylor_green::{Metrics, TaylorGreen};
use delfin_core::{SchemeParameters, Simulation};
use delfin_io::table::CsvAppender;
use delfin_io::vtk::Collection;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// How to run and where to write.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Output directory (created if missing).
    pub out: PathBuf,
    /// Write ParaView snapshots.
    pub snapshots: bool,
    /// Worker threads (≥ 1).
    pub threads: usize,
}

/// Receives progress reports from a run.
pub trait Progress {
    /// Called once before the first step with the end time.
    fn start(&mut self, _label: &str, _t_end: f64) {}
    /// Called after every step.
    fn advance(&mut self, _t: f64, _step: u64) {}
    /// Called once at the end.
    fn finish(&mut self) {}
}

/// A progress sink that reports nothing.
pub struct Silent;
impl Progress for Silent {}

/// What a finished run reports.
#[derive(Debug, Clone)]
pub struct RunSummary {
    /// Scheme name.
    pub scheme: String,
    /// Particles.
    pub particles: usize,
    /// Steps taken.
    pub steps: u64,
    /// Wall-clock seconds of the time loop.
    pub wall_seconds: f64,
    /// Metrics at every output time.
    pub metrics: Vec<Metrics>,
    /// The run record written to `run.json`.
    pub record: Value,
    /// The error that stopped the run early, if any.
    pub failure: Option<String>,
}

/// Creates `dir` if needed and checks that it can be written (by creating and removing a probe
/// file). A directory that cannot be created is not written at all.
pub fn prepare_output(dir: &Path) -> Result<(), CaseError> {
    let err = |source| CaseError::Output {
        path: dir.to_path_buf(),
        source,
    };
    std::fs::create_dir_all(dir).map_err(err)?;
    let probe = dir.join(".delfin-write-test");
    std::fs::write(&probe, b"").map_err(err)?;
    std::fs::remove_file(&probe).map_err(err)?;
    Ok(())
}

/// Runs `case` with `parameters` into `options.out`.
pub fn run_taylor_green(
    case: &TaylorGreen,
    parameters: SchemeParameters,
    options: &RunOptions,
    progress: &mut (dyn Progress + Send),
) -> Result<RunSummary, CaseError> {
    case.validate()?;
    prepare_output(&options.out)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(options.threads.max(1))
        .build()
        .expect("thread pool");
    pool.install(|| run_inner(case, parameters, options, progress))
}

fn run_inner(
    case: &TaylorGreen,
    parameters: SchemeParameters,
    options: &RunOptions,
    progress: &mut (dyn Progress + Send),
) -> Result<RunSummary, CaseError> {
    let out = &options.out;
    clear_previous_run(out)?;
    let fluid = case.build_fluid(&parameters);
    let particles = fluid.len();
    let momentum_initial = fluid.linear_momentum();
    let mut record = json!({
        "program": "delfin",
        "version": env!("CARGO_PKG_VERSION"),
        "case": "taylor-green",
        "status": "running",
        "scheme": parameters.kind.name(),
        "nx": case.nx,
        "particles": particles,
        "threads": options.threads,
        "case_parameters": {
            "nx": case.nx, "perturb": case.perturb, "re": case.re, "tf": case.tf,
            "output_interval": case.output_interval, "seed": case.seed,
            "u": crate::taylor_green::U, "rho0": crate::taylor_green::RHO0, "c0": crate::taylor_green::C0,
        },
        "scheme_parameters": describe(&parameters),
    });
    write_record(out, &record)?;
    let metrics_path = out.join("metrics.csv");
    let mut metrics_csv = CsvAppender::create(&metrics_path, &Metrics::HEADER)
        .map_err(CaseError::io(&metrics_path))?;
    let shift_path = out.join("shift.csv");
    let mut shift_csv = if parameters.shifting && parameters.kind.is_delta_family() {
        Some(
            CsvAppender::create(&shift_path, &["t", "max", "mean"])
                .map_err(CaseError::io(&shift_path))?,
        )
    } else {
        None
    };
    let mut collection = if options.snapshots {
        Some(Collection::new(out.join("fluid.pvd")))
    } else {
        None
    };

    let started = Instant::now();
    let mut sim = Simulation::new(parameters, fluid, case.domain())?;
    let mut all_metrics = Vec::new();
    let mut output_index = 0usize;
    let mut observe = |sim: &mut Simulation<2>| -> Result<(), CaseError> {
        sim.refresh_pressure();
        let m = case.metrics(sim);
        metrics_csv
            .append_row(&m.row())
            .map_err(CaseError::io(&metrics_path))?;
        if let (Some(csv), Some(stats)) = (shift_csv.as_mut(), sim.scheme().shift_statistics()) {
            csv.append_row(&[sim.time(), stats.last_max, stats.last_mean])
                .map_err(CaseError::io(&shift_path))?;
        }
        if let Some(c) = collection.as_mut() {
            let name = format!("fluid_{output_index:05}.vtu");
            crate::snapshot::write_fluid(&out.join(&name), sim)?;
            c.add(sim.time(), &name)
                .map_err(CaseError::io(out.join("fluid.pvd")))?;
        }
        output_index += 1;
        all_metrics.push(m);
        Ok(())
    };
    observe(&mut sim)?;
    progress.start(parameters.kind.name(), case.tf);
    let mut next_output = case.output_interval;
    let mut failure = None;
    let tolerance = 1e-12 * case.tf;
    let mut first_dt = None;
    while case.tf - sim.time() > tolerance {
        match sim.step(case.tf - sim.time()) {
            Ok(dt) => {
                first_dt.get_or_insert(dt);
            }
            Err(e) => {
                failure = Some(e.to_string());
                break;
            }
        }
        progress.advance(sim.time(), sim.steps());
        let last = case.tf - sim.time() <= tolerance;
        if sim.time() >= next_output - tolerance || last {
            observe(&mut sim)?;
            while next_output <= sim.time() + tolerance {
                next_output += case.output_interval;
            }
        }
    }
    progress.finish();
    let wall = started.elapsed().as_secs_f64();
    let counters = *sim.counters();
    let obj = record.as_object_mut().expect("object");
    obj.insert(
        "status".into(),
        json!(if failure.is_some() {
            "unstable"
        } else {
            "completed"
        }),
    );
    obj.insert("steps".into(), json!(sim.steps()));
    obj.insert("dt".into(), json!(first_dt.unwrap_or(0.0)));
    obj.insert("t_end".into(), json!(sim.time()));
    obj.insert("wall_seconds".into(), json!(wall));
    obj.insert(
        "particle_steps_per_second".into(),
        json!(particles as f64 * sim.steps() as f64 / wall),
    );
    obj.insert(
        "counters".into(),
        json!({
            "pair_visits": counters.pair_visits, "passes": counters.passes,
            "neighbour_builds": counters.neighbour_builds, "evaluations": counters.evaluations,
        }),
    );
    obj.insert("mass_total".into(), json!(sim.fluid.total_mass()));
    obj.insert("momentum_initial".into(), json!(momentum_initial));
    obj.insert("momentum".into(), json!(sim.fluid.linear_momentum()));
    if let Some(s) = sim.scheme().shift_statistics() {
        obj.insert(
            "shift_statistics".into(),
            json!({
                "max_over_dx": s.max, "mean_over_dx": s.mean(), "clamped": s.clamped,
                "histogram_bin_edges_over_dx": delfin_core::schemes::ShiftStatistics::BIN_EDGES,
                "histogram_counts": s.histogram,
            }),
        );
    }
    if let Some(m) = all_metrics.last() {
        obj.insert("final_metrics".into(), metrics_json(m));
    }
    if let Some(f) = &failure {
        obj.insert("error".into(), json!(f));
    }
    write_record(out, &record)?;
    Ok(RunSummary {
        scheme: parameters.kind.name().to_string(),
        particles,
        steps: sim.steps(),
        wall_seconds: wall,
        metrics: all_metrics,
        record,
        failure,
    })
}

/// Removes the files a previous run wrote into `out` (metrics, shifts, record, snapshots), so
/// that a directory never mixes two runs. Other files are left alone.
fn clear_previous_run(out: &Path) -> Result<(), CaseError> {
    let entries = std::fs::read_dir(out).map_err(CaseError::io(out))?;
    for entry in entries.flatten() {
        let name = entry.file_name();
        let name = name.to_string_lossy();
        let owned = matches!(
            name.as_ref(),
            "metrics.csv" | "shift.csv" | "run.json" | "fluid.pvd"
        ) || (name.starts_with("fluid_") && name.ends_with(".vtu"));
        if owned {
            std::fs::remove_file(entry.path()).map_err(CaseError::io(entry.path()))?;
        }
    }
    Ok(())
}

fn describe(p: &SchemeParameters) -> Value {
    let mut map = serde_json::Map::new();
    for (k, v) in p.describe() {
        let value = v
            .parse::<f64>()
            .map(|x| json!(x))
            .or_else(|_| v.parse::<bool>().map(|b| json!(b)));
        map.insert(k.to_string(), value.unwrap_or(json!(v)));
    }
    Value::Object(map)
}

fn metrics_json(m: &Metrics) -> Value {
    let mut map = serde_json::Map::new();
    for (k, v) in Metrics::HEADER.iter().zip(m.row()) {
        map.insert(k.to_string(), json!(v));
    }
    Value::Object(map)
}

fn write_record(out: &Path, record: &Value) -> Result<(), CaseError> {
    let path = out.join("run.json");
    let text = serde_json::to_string_pretty(record).expect("json");
    delfin_io::atomic_write(&path, text.as_bytes()).map_err(CaseError::io(&path))
}
