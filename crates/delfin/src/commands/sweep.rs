//! `delfin sweep CASE --vary KEY=V1,V2,… [--vary …] [--set K=V]… [--jobs N]`: a case over the
//! product of parameter values, each combination a `delfin run` of its own process (in
//! sequence, or `--jobs` at a time) into `OUT/KEY=V_…`, then the sweep's table and figures
//! (`delfin_cases::studies::sweep`). Every combination is resolved and checked before any run starts.

use super::resolve_case;
use crate::args::SweepArgs;
use crate::checks;
use crate::failure::Failure;
use delfin_cases::case::guard::check_size;
use delfin_cases::driver::{prepare_output, RunLock};
use delfin_cases::studies::sweep::{self, SweepRun, Vary};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::Duration;

/// The most processes `--jobs` may start at once.
const MAX_JOBS: usize = 256;

/// Runs the sweep of `args`.
pub fn run(args: &SweepArgs, quiet: bool) -> Result<(), Failure> {
    let varies: Vec<Vary> = args
        .vary
        .iter()
        .map(|s| sweep::parse_vary(s))
        .collect::<Result<_, _>>()
        .map_err(Failure::Input)?;
    let set_keys: Vec<String> = args
        .sets
        .iter()
        .filter_map(|s| s.split_once('=').map(|(k, _)| k.trim().to_string()))
        .collect();
    sweep::check_plan(&varies, &set_keys).map_err(Failure::Input)?;
    if args.jobs == 0 || args.jobs > MAX_JOBS {
        return Err(Failure::Input(format!(
            "invalid --jobs = {}: allowed 1 to {MAX_JOBS} processes",
            args.jobs
        )));
    }
    checks::checkpoint_every(args.checkpoint_every)?;
    let combos = sweep::combinations(&varies);
    // every combination resolves, validates and fits before anything runs
    let mut name = String::new();
    let mut quantities: &'static [&'static str] = &[];
    for combo in &combos {
        let mut sets = args.sets.clone();
        sets.extend(sweep::sets(combo));
        let case = resolve_case(&args.case, &sets).map_err(|f| {
            Failure::Input(format!(
                "{} (in the run {})",
                f.message(),
                sweep::run_name(combo)
            ))
        })?;
        check_size(case.as_ref(), args.guards.limits()).map_err(Failure::from_case_keys)?;
        name = case.name().to_string();
        quantities = case.sweep_quantities();
    }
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
        .unwrap_or_else(|| PathBuf::from("out").join(format!("sweep-{name}")));
    prepare_output(&out).map_err(Failure::from_case_keys)?;
    let _lock = RunLock::acquire(&out).map_err(Failure::from_case_keys)?;
    let exe = std::env::current_exe()
        .map_err(|e| Failure::Run(format!("cannot find the delfin executable: {e}")))?;
    let bar = progress(quiet, combos.len());
    let mut runs: Vec<Option<SweepRun>> = vec![None; combos.len()];
    let mut running: Vec<(usize, Child)> = Vec::new();
    let mut next = 0;
    while next < combos.len() || !running.is_empty() {
        while next < combos.len() && running.len() < args.jobs {
            let dir = out.join(sweep::run_name(&combos[next]));
            let child = spawn(&exe, args, &combos[next], &dir, threads)?;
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
                    let combo = combos[index].clone();
                    let dir = out.join(sweep::run_name(&combo));
                    remove_if_empty(&dir.join("stderr.txt"));
                    report(&bar, quiet, &combo, status.code());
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
    let runs: Vec<SweepRun> = runs.into_iter().flatten().collect();
    let md = sweep::write_sweep(&name, &varies, &runs, quantities, &out)
        .map_err(Failure::from_case_keys)?;
    let failed = runs.iter().filter(|r| r.exit_code != Some(0)).count();
    if !quiet {
        println!("{md}");
        println!(
            "{} runs ({failed} failed); table and figures in {}",
            runs.len(),
            out.display()
        );
    }
    if failed > 0 {
        return Err(Failure::Run(format!(
            "{failed} of {} sweep runs failed (their errors are in each run's run.json and stderr.txt); the table in {} lists them",
            runs.len(),
            out.display()
        )));
    }
    Ok(())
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
    prepare_output(dir).map_err(Failure::from_case_keys)?;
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

fn report(bar: &Option<ProgressBar>, quiet: bool, combo: &[(String, String)], code: Option<i32>) {
    let what = match code {
        Some(0) => "done".to_string(),
        Some(c) => format!("exit {c}"),
        None => "killed".to_string(),
    };
    let line = format!("{}: {what}", sweep::run_name(combo));
    match bar {
        Some(b) => {
            b.inc(1);
            b.set_message(line);
        }
        None if !quiet => eprintln!("{line}"),
        None => {}
    }
}
