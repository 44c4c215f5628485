//! Runs a case with walls into a run directory:
//! - `case.toml`, the resolved case file (re-runnable with `delfin run DIR/case.toml`);
//! - `run.json`, the program version, status, sizes, counters and the case's summary;
//! - `bodies.csv`, `t,body,x,y,angle,u,v,omega,fx,fy,torque`, one row per body per output time
//!   (`body` is the index into `run.json`'s `bodies`; the loads are the impulse since the
//!   previous output over the time since it, so that the sampled series carries the mean of
//!   every step's loads and does not alias the acoustic band; the first row has the initial
//!   loads);
//! - `series.csv`, the case's own monitor (errors against the exact solution, coefficients);
//! - ParaView output for every particle set: `fluid.pvd` and one `<body>.pvd` per wall or body;
//! - `checkpoint.bin` every `checkpoint_every` (written atomically), from which
//!   `delfin resume DIR` continues bitwise identically.

use super::Setup;
use crate::error::CaseError;
use crate::run::{prepare_output, Progress};
use delfin_core::Simulation;
use delfin_io::table::CsvAppender;
use delfin_io::vtk::{Collection, PointData};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// A case's own time series, written to `series.csv` at every output.
pub trait Monitor {
    /// Column names (the first is `t`).
    fn header(&self) -> Vec<String>;
    /// One row for the current state.
    fn row(&mut self, sim: &Simulation<2>) -> Vec<f64>;
}

/// A monitor with no columns beyond time.
pub struct NoMonitor;

impl Monitor for NoMonitor {
    fn header(&self) -> Vec<String> {
        vec!["t".into()]
    }
    fn row(&mut self, sim: &Simulation<2>) -> Vec<f64> {
        vec![sim.time()]
    }
}

/// How to run and where to write.
#[derive(Debug, Clone)]
pub struct DriverOptions {
    /// Output directory.
    pub out: PathBuf,
    /// Worker threads (≥ 1).
    pub threads: usize,
    /// Write ParaView snapshots.
    pub snapshots: bool,
    /// Simulated time between checkpoints (None: no checkpoints).
    pub checkpoint_every: Option<f64>,
    /// Stop (as if killed) once this simulated time is reached, leaving the run resumable.
    /// For tests of restart.
    pub stop_at: Option<f64>,
}

/// The result of a run.
pub struct Finished {
    /// The simulation at the end.
    pub sim: Simulation<2>,
    /// The run record.
    pub record: Value,
    /// Why the run stopped early, if it did.
    pub failure: Option<String>,
}

/// Header of `bodies.csv`.
pub const BODIES_HEADER: [&str; 11] = [
    "t", "body", "x", "y", "angle", "u", "v", "omega", "fx", "fy", "torque",
];

/// Runs `setup` from its start, or from the checkpoint in `resume` (a directory's state), into
/// `options.out`.
pub fn run_setup(
    setup: Setup,
    resolved: &str,
    monitor: &mut (dyn Monitor + Send),
    options: &DriverOptions,
    resume: bool,
    progress: &mut (dyn Progress + Send),
) -> Result<Finished, CaseError> {
    prepare_output(&options.out)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(options.threads.max(1))
        .build()
        .expect("thread pool");
    pool.install(|| run_inner(setup, resolved, monitor, options, resume, progress))
}

fn run_inner(
    setup: Setup,
    resolved: &str,
    monitor: &mut (dyn Monitor + Send),
    options: &DriverOptions,
    resume: bool,
    progress: &mut (dyn Progress + Send),
) -> Result<Finished, CaseError> {
    let out = &options.out;
    let Setup {
        case,
        parameters,
        fluid,
        boundary,
        domain,
        tf,
        output_interval,
    } = setup;
    let mut sim = Simulation::with_boundary(parameters, fluid, boundary, domain)?;
    let names: Vec<String> = sim
        .boundary
        .bodies()
        .iter()
        .map(|b| b.name.clone())
        .collect();
    let mut record = json!({
        "program": "delfin",
        "version": env!("CARGO_PKG_VERSION"),
        "case": case,
        "status": "running",
        "scheme": parameters.kind.name(),
        "particles": sim.fluid.len(),
        "ghosts": sim.boundary.ghosts.len(),
        "bodies": names,
        "threads": options.threads,
        "tf": tf,
        "output_interval": output_interval,
    });
    let series_header = monitor.header();
    let series_refs: Vec<&str> = series_header.iter().map(|s| s.as_str()).collect();
    let bodies_path = out.join("bodies.csv");
    let series_path = out.join("series.csv");
    let (mut bodies_csv, mut series_csv, mut fluid_pvd, mut body_pvds, mut output_index);
    if resume {
        let t = crate::checkpoint::restore(&out.join(crate::checkpoint::FILE), &mut sim)?;
        bodies_csv = CsvAppender::resume(&bodies_path, &BODIES_HEADER, t)
            .map_err(CaseError::io(&bodies_path))?;
        series_csv = CsvAppender::resume(&series_path, &series_refs, t)
            .map_err(CaseError::io(&series_path))?;
        fluid_pvd = resume_collection(&out.join("fluid.pvd"), t)?;
        body_pvds = Vec::new();
        for n in &names {
            body_pvds.push(resume_collection(&out.join(format!("{n}.pvd")), t)?);
        }
        output_index = fluid_pvd.entries().len();
    } else {
        clear_previous_run(out, &names)?;
        let case_path = out.join("case.toml");
        delfin_io::atomic_write(&case_path, resolved.as_bytes())
            .map_err(CaseError::io(&case_path))?;
        bodies_csv = CsvAppender::create(&bodies_path, &BODIES_HEADER)
            .map_err(CaseError::io(&bodies_path))?;
        series_csv =
            CsvAppender::create(&series_path, &series_refs).map_err(CaseError::io(&series_path))?;
        fluid_pvd = Collection::new(out.join("fluid.pvd"));
        body_pvds = names
            .iter()
            .map(|n| Collection::new(out.join(format!("{n}.pvd"))))
            .collect();
        output_index = 0;
    }
    write_record(out, &record)?;
    let mut observe = |sim: &mut Simulation<2>, index: &mut usize| -> Result<(), CaseError> {
        sim.refresh_pressure();
        for (b, body) in sim.boundary.bodies().iter().enumerate() {
            let s = &body.state;
            let l = &sim.boundary.interval_loads(b);
            let row = [
                sim.time(),
                b as f64,
                s.centre[0],
                s.centre[1],
                s.orientation,
                s.velocity[0],
                s.velocity[1],
                s.angular_velocity,
                l.force[0],
                l.force[1],
                l.torque,
            ];
            bodies_csv
                .append_row(&row)
                .map_err(CaseError::io(&bodies_path))?;
        }
        series_csv
            .append_row(&monitor.row(sim))
            .map_err(CaseError::io(&series_path))?;
        sim.boundary.reset_impulses();
        if options.snapshots {
            let name = format!("fluid_{:05}.vtu", *index);
            crate::snapshot::write_fluid(&out.join(&name), sim)?;
            fluid_pvd
                .add(sim.time(), &name)
                .map_err(CaseError::io(out.join("fluid.pvd")))?;
            for (b, body) in sim.boundary.bodies().iter().enumerate() {
                let name = format!("{}_{:05}.vtu", body.name, *index);
                write_ghosts(&out.join(&name), sim, b)?;
                body_pvds[b]
                    .add(sim.time(), &name)
                    .map_err(CaseError::io(out.join(format!("{}.pvd", body.name))))?;
            }
        }
        *index += 1;
        Ok(())
    };
    if !resume {
        observe(&mut sim, &mut output_index)?;
    }
    let tolerance = 1e-12 * tf.max(1e-300);
    let next_after =
        |t: f64, interval: f64| ((t + tolerance) / interval).floor() * interval + interval;
    let mut next_output = next_after(sim.time(), output_interval);
    let mut next_checkpoint = options.checkpoint_every.map(|c| next_after(sim.time(), c));
    progress.start(case, tf);
    let started = Instant::now();
    let start_steps = sim.steps();
    let mut failure = None;
    let mut stopped = false;
    while tf - sim.time() > tolerance {
        if let Err(e) = sim.step(tf - sim.time()) {
            failure = Some(e.to_string());
            break;
        }
        progress.advance(sim.time(), sim.steps());
        let last = tf - sim.time() <= tolerance;
        if sim.time() >= next_output - tolerance || last {
            observe(&mut sim, &mut output_index)?;
            next_output = next_after(sim.time(), output_interval);
        }
        if let (Some(every), Some(next)) = (options.checkpoint_every, next_checkpoint) {
            if sim.time() >= next - tolerance && !last {
                crate::checkpoint::write(
                    &out.join(crate::checkpoint::FILE),
                    &mut sim,
                    resolved,
                    options,
                )?;
                next_checkpoint = Some(next_after(sim.time(), every));
            }
        }
        if let Some(stop) = options.stop_at {
            if sim.time() >= stop - tolerance && !last {
                stopped = true;
                break;
            }
        }
    }
    progress.finish();
    let wall = started.elapsed().as_secs_f64();
    let counters = *sim.counters();
    let status = if failure.is_some() {
        "unstable"
    } else if stopped {
        "stopped"
    } else {
        "completed"
    };
    let obj = record.as_object_mut().expect("object");
    obj.insert("status".into(), json!(status));
    obj.insert("steps".into(), json!(sim.steps()));
    obj.insert("t_end".into(), json!(sim.time()));
    obj.insert("wall_seconds".into(), json!(wall));
    let steps = (sim.steps() - start_steps) as f64;
    obj.insert(
        "particle_steps_per_second".into(),
        json!((sim.fluid.len() + sim.boundary.ghosts.len()) as f64 * steps / wall),
    );
    obj.insert(
        "counters".into(),
        json!({
            "pair_visits": counters.pair_visits, "passes": counters.passes,
            "neighbour_builds": counters.neighbour_builds, "evaluations": counters.evaluations,
        }),
    );
    if let Some(s) = sim.scheme().shift_statistics() {
        obj.insert(
            "shift_statistics".into(),
            json!({"max_over_dx": s.max, "mean_over_dx": s.mean()}),
        );
    }
    if let Some(f) = &failure {
        obj.insert("error".into(), json!(f));
    }
    write_record(out, &record)?;
    Ok(Finished {
        sim,
        record,
        failure,
    })
}

fn resume_collection(path: &Path, t: f64) -> Result<Collection, CaseError> {
    let mut c = Collection::resume(path).map_err(CaseError::io(path))?;
    c.truncate_after(t).map_err(CaseError::io(path))?;
    Ok(c)
}

/// Removes the files a previous run wrote into `out`, so a directory never mixes two runs.
fn clear_previous_run(out: &Path, bodies: &[String]) -> Result<(), CaseError> {
    let entries = std::fs::read_dir(out).map_err(CaseError::io(out))?;
    for entry in entries.flatten() {
        let name = entry.file_name();
        let name = name.to_string_lossy();
        let owned = matches!(
            name.as_ref(),
            "case.toml" | "run.json" | "bodies.csv" | "series.csv" | "fluid.pvd" | "checkpoint.bin"
        ) || (name.starts_with("fluid_") && name.ends_with(".vtu"))
            || bodies.iter().any(|b| {
                name == format!("{b}.pvd").as_str()
                    || (name.starts_with(&format!("{b}_")) && name.ends_with(".vtu"))
            });
        if owned {
            std::fs::remove_file(entry.path()).map_err(CaseError::io(entry.path()))?;
        }
    }
    Ok(())
}

/// Writes `run.json` atomically.
pub(crate) fn write_record(out: &Path, record: &Value) -> Result<(), CaseError> {
    let path = out.join("run.json");
    let text = serde_json::to_string_pretty(record).expect("json");
    delfin_io::atomic_write(&path, text.as_bytes()).map_err(CaseError::io(&path))
}

fn write_ghosts(path: &Path, sim: &Simulation<2>, body: usize) -> Result<(), CaseError> {
    let g = &sim.boundary.ghosts;
    let r = sim.boundary.bodies()[body].ghost_range();
    let mut data = PointData::new()
        .vector("velocity", &g.velocity[r.clone()])
        .vector("wall_velocity", &g.wall_velocity[r.clone()])
        .scalar("pressure", &g.pressure[r.clone()])
        .scalar("density", &g.density[r.clone()]);
    data.ids = Some(("id", &g.id[r.clone()]));
    data.time = Some(sim.time());
    delfin_io::vtk::write_points(path, &g.position[r], &data).map_err(CaseError::io(path))
}
