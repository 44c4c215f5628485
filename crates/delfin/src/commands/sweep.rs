//! `delfin sweep CASE --vary KEY=V1,V2,… [--vary …] [--set K=V]… [--jobs N]`: a case over the
//! product of parameter values, each combination a `delfin run` of its own process (in
//! sequence, or `--jobs` at a time) into `OUT/KEY=V_…`, then the sweep's table and figures
//! (`delfin_cases::studies::sweep`). Every combination is resolved and checked before any run
//! starts (`sweep::plan`); the sweep's directory is a study directory
//! (`delfin_cases::driver::StudyDir`: locked, replacing the previous study, never a run's). A
//! SIGTERM, SIGINT or SIGHUP is passed on to the running runs, and the sweep stops.

use super::resolve_case;
use crate::args::SweepArgs;
use crate::checks;
use crate::failure::Failure;
use crate::signals;
use delfin_cases::driver::StudyDir;
use delfin_cases::studies::sweep::{self, SweepRun};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::Duration;

/// The most processes `--jobs` may start at once.
const MAX_JOBS: usize = 256;

/// Runs the sweep of `args`.
pub fn run(args: &SweepArgs, quiet: bool) -> Result<(), Failure> {
    let mut done = launch(args, "sweep", &sweep::run_name, quiet)?;
    let md = sweep::write_sweep(
        &done.case,
        &done.varies,
        &done.runs,
        done.quantities,
        &mut done.study,
    )
    .map_err(Failure::from_case_keys)?;
    let failed = done.failed();
    let out = done.study.path().to_path_buf();
    let runs = done.runs.len();
    done.study
        .finish(if failed > 0 { "failed" } else { "completed" })
        .map_err(Failure::from_case_keys)?;
    if !quiet {
        println!("{md}");
        println!(
            "{runs} runs ({failed} failed); table and figures in {}",
            out.display()
        );
    }
    if failed > 0 {
        return Err(Failure::Run(format!(
            "{failed} of {runs} sweep runs failed (their errors are in each run's run.json and stderr.txt); the table in {} lists them",
            out.display()
        )));
    }
    Ok(())
}

/// What names a run's directory after its combination of `(key, value)`.
pub type RunName = dyn Fn(&[(String, String)]) -> String;

/// The runs of a sweep, every one ended, in their still open study directory.
pub struct Launched {
    /// The case's name.
    pub case: String,
    /// The varied parameters.
    pub varies: Vec<sweep::Vary>,
    /// Each combination's run, in the order of the plan.
    pub runs: Vec<SweepRun>,
    /// The quantities the case's sweep table reports.
    pub quantities: &'static [&'static str],
    /// The study directory (`study.json` still says `running`).
    pub study: StudyDir,
}

impl Launched {
    /// How many runs ended with an exit status other than 0.
    pub fn failed(&self) -> usize {
        self.runs.iter().filter(|r| r.exit_code != Some(0)).count()
    }
}

/// Plans the sweep of `args` (every combination checked before any runs), opens its study
/// directory for the command `command` (`sweep`, `compare`), names each run's directory with
/// `name` and runs them all, `--jobs` at a time.
pub fn launch(
    args: &SweepArgs,
    command: &str,
    name: &RunName,
    quiet: bool,
) -> Result<Launched, Failure> {
    if args.jobs == 0 || args.jobs > MAX_JOBS {
        return Err(Failure::Input(format!(
            "invalid --jobs = {}: allowed 1 to {MAX_JOBS} processes",
            args.jobs
        )));
    }
    checks::checkpoint_every(args.checkpoint_every)?;
    // every combination resolves, validates, fits and has a directory name before anything runs
    let resolve =
        |sets: &[String]| resolve_case(&args.case, sets).map_err(|f| f.message().to_string());
    let (varies, mut planned) = sweep::plan(
        &args.vary,
        &args.sets,
        args.jobs,
        args.guards.limits(),
        &resolve,
    )
    .map_err(Failure::Input)?;
    for p in &mut planned {
        p.name = name(&p.combo);
    }
    let first = planned.first().expect("at least one run");
    let case = first.case.name().to_string();
    let quantities = first.case.sweep_quantities();
    let threads = match args.threads {
        Some(t) => checks::threads(Some(t))?,
        None => {
            let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
            (cores / args.jobs).max(1)
        }
    };
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(format!("sweep-{case}")));
    let exe = std::env::current_exe()
        .map_err(|e| Failure::Run(format!("cannot find the delfin executable: {e}")))?;
    let mut study =
        StudyDir::open(&out, &format!("{command} {case}")).map_err(Failure::from_case_keys)?;
    signals::catch();
    let bar = progress(quiet, planned.len());
    let mut runs: Vec<Option<SweepRun>> = vec![None; planned.len()];
    let mut running: Vec<(usize, Child)> = Vec::new();
    let mut next = 0;
    while next < planned.len() || !running.is_empty() {
        if let Some(s) = signals::received() {
            return Err(stop(s, &mut running, study));
        }
        while next < planned.len() && running.len() < args.jobs {
            let dir = study
                .member(&planned[next].name)
                .map_err(Failure::from_case_keys)?;
            let child = spawn(&exe, args, &planned[next].combo, &dir, threads)?;
            running.push((next, child));
            next += 1;
        }
        std::thread::sleep(Duration::from_millis(50));
        let mut k = 0;
        while k < running.len() {
            let done = running[k]
                .1
                .try_wait()
                .map_err(|e| Failure::Run(format!("cannot wait for a sweep run: {e}")))?;
            match done {
                Some(status) => {
                    let (index, _) = running.swap_remove(k);
                    let combo = planned[index].combo.clone();
                    let dir = out.join(&planned[index].name);
                    remove_if_empty(&dir.join("stderr.txt"));
                    report(&bar, quiet, &planned[index].name, status.code());
                    runs[index] = Some(SweepRun {
                        combo,
                        dir,
                        exit_code: status.code(),
                    });
                }
                None => k += 1,
            }
        }
    }
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    Ok(Launched {
        case,
        varies,
        runs: runs.into_iter().flatten().collect(),
        quantities,
        study,
    })
}

/// Passes the signal `s` on to the running runs, waits for them and records the sweep as
/// stopped.
fn stop(s: i32, running: &mut [(usize, Child)], study: StudyDir) -> Failure {
    for (_, child) in running.iter_mut() {
        signals::terminate(child);
    }
    for (_, child) in running.iter_mut() {
        let _ = child.wait();
    }
    let out = study.path().display().to_string();
    let _ = study.finish("stopped");
    Failure::Run(format!(
        "stopped by {}: the {} running runs were stopped with it and no table was written ({out})",
        signals::name(s),
        running.len()
    ))
}

/// Starts `delfin --quiet run CASE --set … --out DIR` for one combination; its standard error
/// goes to `DIR/stderr.txt`.
fn spawn(
    exe: &Path,
    args: &SweepArgs,
    combo: &[(String, String)],
    dir: &Path,
    threads: usize,
) -> Result<Child, Failure> {
    let stderr = std::fs::File::create(dir.join("stderr.txt"))
        .map_err(|e| Failure::Run(format!("cannot write {}: {e}", dir.display())))?;
    let mut command = Command::new(exe);
    command
        .args(["--quiet", "run", &args.case, "--out"])
        .arg(dir)
        .args(["--threads", &threads.to_string()]);
    for s in args.sets.iter().cloned().chain(sweep::sets(combo)) {
        command.args(["--set", &s]);
    }
    if !args.snapshots {
        command.arg("--no-snapshots");
    }
    if let Some(every) = args.checkpoint_every {
        command.args(["--checkpoint-every", &every.to_string()]);
    }
    if args.guards.allow_large {
        command.arg("--allow-large");
    }
    if args.guards.allow_long {
        command.arg("--allow-long");
    }
    command
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(stderr)
        .spawn()
        .map_err(|e| Failure::Run(format!("cannot start {}: {e}", exe.display())))
}

fn remove_if_empty(path: &Path) {
    if std::fs::metadata(path).is_ok_and(|m| m.len() == 0) {
        let _ = std::fs::remove_file(path);
    }
}

/// A bar over the runs, on a terminal and when not quiet.
fn progress(quiet: bool, total: usize) -> Option<ProgressBar> {
    if quiet || !std::io::stderr().is_terminal() {
        return None;
    }
    let bar = ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template(
            "      sweep [{bar:40}] {pos}/{len} runs ({elapsed}, ETA {eta}) {msg}",
        )
        .expect("template")
        .progress_chars("=> "),
    );
    Some(bar)
}

fn report(bar: &Option<ProgressBar>, quiet: bool, name: &str, code: Option<i32>) {
    let what = match code {
        Some(0) => "done".to_string(),
        Some(c) => format!("exit {c}"),
        None => "killed".to_string(),
    };
    let line = format!("{name}: {what}");
    match bar {
        Some(b) => {
            b.inc(1);
            b.set_message(line);
        }
        None if !quiet => eprintln!("{line}"),
        None => {}
    }
}
