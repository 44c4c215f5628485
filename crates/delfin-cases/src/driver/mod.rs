//! The one run driver: any registered case into a run directory.
//! - `case.toml`, the resolved case file (re-runnable with `delfin run DIR/case.toml`);
//! - `run.json`, the program version, the case and scheme parameters, status, sizes,
//!   counters and the case's summary (`record.rs`);
//! - `bodies.csv`, `t,body,x,y,angle,u,v,omega,fx,fy,torque`, one row per body per output time
//!   (`body` is the index into `run.json`'s `bodies`; the loads are the impulse since the
//!   previous output over the time since it, so that the sampled series carries the mean of
//!   every step's loads and does not alias the acoustic band; the first row has the initial
//!   loads), where the case has bodies;
//! - the case's own time series (`series.csv`, or `metrics.csv` for the Taylor–Green vortex),
//!   `shift.csv` (`t,max,mean` of |δr|/Δx) for shifting schemes, and `fluid.csv`
//!   (`t,volume,p_mean`: the fluid volume Σ m/ρ and its volume-weighted mean pressure);
//! - ParaView output for every particle set: `fluid.pvd` and one `<body>.pvd` per wall or body;
//! - `checkpoint.bin` every `checkpoint_every` (written atomically), from which
//!   `delfin resume DIR` continues bitwise identically.
//!
//! The loop: step (the last step shortened to land on the end time), write an output when its
//! time is reached, a checkpoint when its time is reached; a run that goes unstable stops with
//! the files consistent and `run.json` saying so.

pub mod checkpoint;
mod lock;
mod manifest;
mod output;
mod record;
mod resume;
mod study;

pub use lock::{RunLock, LOCK_FILE};
pub use resume::check_extension;
pub use study::{StudyDir, STUDY_FILE};

pub use output::{BODIES_HEADER, FLUID_HEADER, SHIFT_HEADER};

pub use crate::case::{Finished, Progress, Silent};

use crate::case::error::CaseError;
use crate::case::guard::Limits;
use crate::case::Case;
use crate::case::Setup;
use delfin_core::Simulation;
use output::Outputs;
use std::path::{Path, PathBuf};
use std::time::Instant;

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

/// Checks that `case` can start within `limits`, writing nothing: its memory estimate, its
/// set-up, and the steps and outputs its run would take from its first time step
/// ([`crate::case::guard`]), as a fresh run checks them before it writes. `delfin sweep`
/// checks every run so before the first starts.
pub fn check_start(case: &dyn Case, limits: Limits) -> Result<(), CaseError> {
    crate::case::guard::check_size(case, limits)?;
    let Setup {
        parameters,
        fluid,
        boundary,
        domain,
        tf,
        output_interval,
    } = case.setup()?;
    let sim = Simulation::with_boundary(parameters, fluid, boundary, domain)?;
    crate::case::guard::check_length(0.0, tf, sim.time_step(), output_interval, limits)
}

/// Runs `case` from its start, or with `resume` from the checkpoint in `options.out`, into
/// `options.out`, within the default resource limits ([`run_with_limits`]).
pub fn run(
    case: &dyn Case,
    options: &DriverOptions,
    resume: bool,
    progress: &mut (dyn Progress + Send),
) -> Result<Finished, CaseError> {
    run_with_limits(case, options, resume, Limits::default(), progress)
}

/// [`run`] with the resource guards of `limits`: the case's memory estimate is checked before
/// it is built, and the steps and outputs it would take before anything is written
/// ([`crate::case::guard`]); the run directory is locked for as long as the run writes into it.
pub fn run_with_limits(
    case: &dyn Case,
    options: &DriverOptions,
    resume: bool,
    limits: Limits,
    progress: &mut (dyn Progress + Send),
) -> Result<Finished, CaseError> {
    let start = if resume { Start::Resume } else { Start::Fresh };
    launch(case, options, start, limits, progress)
}

/// Resumes the run in `options.out` from its checkpoint with `case` in place of `saved`, the
/// case the checkpoint was written with, where the two differ only in how long the run lasts:
/// in the case's [`Case::end_keys`] and nothing its set-up is built from
/// ([`resume::check_extension`]). The steps do not depend on the end time (only the last one is
/// cut to land on it, and no checkpoint is written at the end), so the run continues exactly as
/// one started with the new end time would have. `case.toml` is rewritten only once every file
/// of the directory has been checked.
pub fn extend_with_limits(
    case: &dyn Case,
    saved: &dyn Case,
    options: &DriverOptions,
    limits: Limits,
    progress: &mut (dyn Progress + Send),
) -> Result<Finished, CaseError> {
    resume::check_extension(saved, case)?;
    launch(
        case,
        options,
        Start::Extend(saved.resolved()),
        limits,
        progress,
    )
}

/// How a run begins.
enum Start {
    /// From the case's initial state.
    Fresh,
    /// From the checkpoint, with the case it was written with.
    Resume,
    /// From the checkpoint, with a later or earlier end time than the case it was written with
    /// (that case's resolved file).
    Extend(String),
}

fn launch(
    case: &dyn Case,
    options: &DriverOptions,
    start: Start,
    limits: Limits,
    progress: &mut (dyn Progress + Send),
) -> Result<Finished, CaseError> {
    crate::case::guard::check_size(case, limits)?;
    let setup = case.setup()?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(options.threads.max(1))
        .build()
        .map_err(|e| {
            CaseError::Refused(format!(
                "the system refused {} worker threads ({e}); ask for fewer with --threads",
                options.threads
            ))
        })?;
    pool.install(|| run_in_pool(case, setup, options, start, limits, progress))
}

fn run_in_pool(
    case: &dyn Case,
    setup: Setup,
    options: &DriverOptions,
    start: Start,
    limits: Limits,
    progress: &mut (dyn Progress + Send),
) -> Result<Finished, CaseError> {
    let resume = !matches!(start, Start::Fresh);
    let out = &options.out;
    let Setup {
        parameters,
        fluid,
        boundary,
        domain,
        tf,
        output_interval,
    } = setup;
    let momentum_initial = fluid.linear_momentum();
    let mut sim = Simulation::with_boundary(parameters, fluid, boundary, domain)?;
    let names: Vec<String> = sim
        .boundary
        .bodies()
        .iter()
        .map(|b| b.name.clone())
        .collect();
    let resolved = case.resolved();
    // the case the checkpoint and the directory's case.toml were written with
    let saved = match &start {
        Start::Extend(text) => text.as_str(),
        _ => resolved.as_str(),
    };
    let mut monitor = case.monitor();
    let files = manifest::of_run(case, monitor.file(), &names);
    let mut record = record::start(
        case,
        &parameters,
        &sim,
        options.threads,
        tf,
        output_interval,
        &files,
    );
    let shifting = sim.scheme().shift_statistics().is_some();
    if !resume {
        crate::case::guard::check_length(0.0, tf, sim.time_step(), output_interval, limits)?;
    }
    std::fs::create_dir_all(out).map_err(|source| CaseError::Output {
        path: out.clone(),
        source,
    })?;
    if !resume {
        // a run never shares a directory with a study (checked again under the lock)
        study::refuse_run_in_study(out)?;
    }
    // held until the run ends: a second run or resume into the directory is refused
    let _lock = RunLock::acquire(out)?;
    let plan = if resume {
        let check = resume::Check {
            saved,
            tf,
            names: &names,
            shifting,
            snapshots: options.snapshots,
        };
        let plan = check.run(out, &mut sim, monitor.as_mut())?;
        // everything is checked: from here on the directory is written
        manifest::remove(out, &files, false)?;
        resume::remove_tail(out, &plan, &names, case, tf)?;
        let extend = matches!(start, Start::Extend(_));
        if extend {
            // the checkpoint takes the new end as case.toml does: the directory resumes again
            checkpoint::set_case(&out.join(checkpoint::FILE), &resolved)?;
        }
        if plan.restore_case || extend {
            let case_path = out.join("case.toml");
            delfin_io::atomic_write(&case_path, resolved.as_bytes())
                .map_err(CaseError::io(&case_path))?;
        }
        Some(plan)
    } else {
        study::refuse_run_in_study(out)?;
        // a directory never mixes two runs: this run's files and the previous run's go
        let mut doomed = files.clone();
        doomed.extend(manifest::previous(out));
        manifest::remove(out, &doomed, true)?;
        let case_path = out.join("case.toml");
        delfin_io::atomic_write(&case_path, resolved.as_bytes())
            .map_err(CaseError::io(&case_path))?;
        None
    };
    // from here on an error that ends the run leaves run.json saying so
    macro_rules! or_fail {
        ($e:expr) => {
            match $e {
                Ok(v) => v,
                Err(e) => return Err(record::fail(out, &mut record, e)),
            }
        };
    }
    let mut outputs = or_fail!(Outputs::open(
        out,
        monitor.as_ref(),
        &names,
        shifting,
        options.snapshots,
        plan,
    ));
    or_fail!(record::write(out, &record));
    if !resume {
        or_fail!(outputs.write(&mut sim, monitor.as_mut()));
    }
    let tolerance = 1e-12 * tf.max(1e-300);
    let next_after =
        |t: f64, interval: f64| ((t + tolerance) / interval).floor() * interval + interval;
    let mut next_output = next_after(sim.time(), output_interval);
    let mut next_checkpoint = options.checkpoint_every.map(|c| next_after(sim.time(), c));
    progress.start(&case.label(), tf);
    let started = Instant::now();
    let start_steps = sim.steps();
    let mut failure = None;
    let mut stopped = false;
    let mut halted = false;
    let mut first_dt = None;
    while tf - sim.time() > tolerance {
        match sim.step(tf - sim.time()) {
            Ok(dt) => {
                first_dt.get_or_insert(dt);
            }
            Err(e) => {
                failure = Some(e.to_string());
                break;
            }
        }
        progress.advance(sim.time(), sim.steps());
        let last = tf - sim.time() <= tolerance;
        if sim.time() >= next_output - tolerance || last {
            or_fail!(outputs.write(&mut sim, monitor.as_mut()));
            next_output = next_after(sim.time(), output_interval);
            if let Some(reason) = monitor.halt(&sim) {
                failure = Some(format!(
                    "halted at step {}, t = {}: {reason}",
                    sim.steps(),
                    sim.time()
                ));
                halted = true;
                break;
            }
        }
        if let (Some(every), Some(next)) = (options.checkpoint_every, next_checkpoint) {
            if sim.time() >= next - tolerance && !last {
                or_fail!(crate::driver::checkpoint::write(
                    &out.join(crate::driver::checkpoint::FILE),
                    &sim,
                    &resolved,
                    options,
                ));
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
    let status = if halted {
        "halted"
    } else if failure.is_some() {
        "unstable"
    } else if stopped {
        "stopped"
    } else {
        "completed"
    };
    let end = record::End {
        status,
        first_dt: first_dt.unwrap_or(0.0),
        wall_seconds: started.elapsed().as_secs_f64(),
        steps_taken: sim.steps() - start_steps,
        momentum_initial,
        failure: failure.as_deref(),
    };
    record::end(&mut record, case, &sim, &outputs.last_row, end);
    record::write(out, &record)?;
    case.finish(out, &sim)?;
    Ok(Finished {
        sim,
        record,
        failure,
    })
}
