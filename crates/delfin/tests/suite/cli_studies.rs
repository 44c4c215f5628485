//! Command-line tests of study directories (README.md, "Run directories" and the sweep): a
//! sweep checks every combination before anything runs, passes a SIGTERM on to its runs and
//! never shares a directory with a run; `validate` locks its directory and a new study clears
//! what the previous one left.

use crate::common;

use common::{delfin, path_arg, run, stderr, tempdir, tree};
use std::fs;
use std::path::Path;
use std::time::{Duration, Instant};

/// `delfin ARGS…` succeeds.
fn ok(args: &[String]) {
    let o = run(args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
}

/// `delfin ARGS…` is refused with exit 2 and one line mentioning every fragment.
fn refused(args: &[String], fragments: &[&str]) {
    let o = run(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.trim().lines().count(), 1, "one line: {err}");
    for f in fragments {
        assert!(err.contains(f), "`{f}` not in: {err}");
    }
}

fn strings(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

/// `delfin run CASE --set s…` into `out`.
fn run_case(case: &str, sets: &[&str], out: &Path) {
    let mut args = strings(&["run", case, "--quiet", "--threads", "2"]);
    for s in sets {
        args.extend(["--set".to_string(), s.to_string()]);
    }
    args.extend(["--out".to_string(), path_arg(out)]);
    ok(&args);
}

/// A free swimmer in the smallest tank (about 2000 particles).
const SWIMMER: [&str; 4] = ["nx=30", "length=2.5", "width=1", "start=1.3"];

/// Waits up to a minute for `path` to exist.
fn wait_for(path: &Path) {
    let started = Instant::now();
    while !path.exists() {
        assert!(
            started.elapsed() < Duration::from_secs(60),
            "{path:?} never appeared"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Whether the process `pid` still runs (Linux: its /proc entry, not a zombie).
fn alive(pid: &str) -> bool {
    match fs::read_to_string(format!("/proc/{pid}/stat")) {
        Ok(stat) => !stat.split(") ").nth(1).is_some_and(|s| s.starts_with('Z')),
        Err(_) => false,
    }
}

#[test]
fn a_sweep_checks_the_guards_and_names_of_every_combination_before_anything_runs() {
    let dir = tempdir();
    let out = dir.path().join("sweep");
    let base = |vary: &str| {
        let mut args = strings(&["sweep", "swimmer", "--vary", vary, "--quiet"]);
        for s in SWIMMER {
            args.extend(["--set".to_string(), s.to_string()]);
        }
        args.extend(strings(&["--set", "cycles=0.02", "--out", &path_arg(&out)]));
        args
    };
    // the second run would write 2e5 outputs
    refused(
        &base("output_interval=0.01,1e-7"),
        &["outputs", "output_interval=1e-7"],
    );
    assert!(!out.exists(), "a refused sweep wrote {out:?}");
    // a value too long for a directory name
    let long = format!("lambda=1.04,1.{}4", "0".repeat(300));
    refused(&base(&long), &["lambda"]);
    assert!(!out.exists(), "a refused sweep wrote {out:?}");
}

#[test]
fn runs_and_sweeps_keep_to_their_own_directories() {
    let dir = tempdir();
    let (r, s) = (dir.path().join("run"), dir.path().join("sweep"));
    let cavity = ["nx=10", "tf=0.05"];
    run_case("cavity", &cavity, &r);
    let sweep_into = |out: &Path| {
        let mut args = strings(&["sweep", "cavity", "--vary", "re=100,400", "--quiet"]);
        for c in cavity {
            args.extend(["--set".to_string(), c.to_string()]);
        }
        args.extend(["--out".to_string(), path_arg(out)]);
        args
    };
    let before = tree(&r, &[]);
    refused(&sweep_into(&r), &["run.json"]);
    assert!(tree(&r, &[]) == before, "a refused sweep changed the run");
    ok(&sweep_into(&s));
    let before = tree(&s, &[]);
    let mut args = strings(&["run", "cavity", "--set", "nx=10", "--set", "tf=0.05"]);
    args.extend(["--out".to_string(), path_arg(&s), "--quiet".to_string()]);
    refused(&args, &["sweep"]);
    assert!(tree(&s, &[]) == before, "a refused run changed the sweep");
}

#[cfg(target_os = "linux")]
#[test]
fn a_sweep_passes_sigterm_on_to_its_running_member() {
    let dir = tempdir();
    let out = dir.path().join("sweep");
    let mut sweep = delfin()
        .args([
            "--quiet",
            "sweep",
            "cavity",
            "--vary",
            "re=100,400",
            "--jobs",
            "1",
        ])
        .args([
            "--set",
            "nx=20",
            "--set",
            "tf=500",
            "--checkpoint-every",
            "0.01",
        ])
        .arg("--out")
        .arg(&out)
        .spawn()
        .unwrap();
    let member = out.join("re=100");
    wait_for(&member.join("checkpoint.bin"));
    let lock = fs::read_to_string(member.join(".delfin.lock")).unwrap();
    let pid: String = lock.chars().filter(char::is_ascii_digit).collect();
    assert!(alive(&pid), "member {pid} is not running");
    let killed = std::process::Command::new("kill")
        .args(["-TERM", &sweep.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let started = Instant::now();
    let status = loop {
        if let Some(s) = sweep.try_wait().unwrap() {
            break s;
        }
        assert!(
            started.elapsed() < Duration::from_secs(30),
            "the sweep did not stop"
        );
        std::thread::sleep(Duration::from_millis(20));
    };
    assert!(!status.success());
    let started = Instant::now();
    while alive(&pid) && started.elapsed() < Duration::from_secs(10) {
        std::thread::sleep(Duration::from_millis(20));
    }
    let orphan = alive(&pid);
    if orphan {
        let _ = std::process::Command::new("kill")
            .args(["-KILL", &pid])
            .status();
    }
    assert!(
        !orphan,
        "the member {pid} kept running after the sweep was stopped"
    );
    assert!(
        !out.join("re=400").exists(),
        "the sweep started its next run"
    );
}

#[test]
fn validate_locks_its_directory_and_a_new_study_clears_the_previous_one() {
    let dir = tempdir();
    let out = dir.path().join("search");
    // a fast body wave (T = 0.1) gives thrust at low tow speeds
    let study = |low: &str, high: &str| {
        let mut args = strings(&["validate", "swimmer-fixed", "--quiet"]);
        for s in [
            "nx=30",
            "cycles=2.05",
            "length=2.5",
            "width=1",
            "start=1.5",
            "period=0.1",
            "re=10000",
            "t0=0.1",
            "ramp=0.1",
            "output_interval=0.005",
            "search_runs=2",
        ] {
            args.extend(["--set".to_string(), s.to_string()]);
        }
        args.extend(["--set".to_string(), format!("search_low={low}")]);
        args.extend(["--set".to_string(), format!("search_high={high}")]);
        args.extend(["--out".to_string(), path_arg(&out)]);
        args
    };
    ok(&study("0.5", "3.0"));
    let old = out.join("nx30").join("U=0.500000");
    assert!(old.join("series.csv").is_file() && out.join("search.csv").is_file());
    // a second study killed in its first run leaves no table of the first
    let args = study("0.6", "2.9");
    let mut second = delfin().args(&args).spawn().unwrap();
    wait_for(&out.join("nx30").join("U=0.600000").join("run.json"));
    second.kill().unwrap();
    second.wait().unwrap();
    assert!(
        !out.join("search.csv").exists(),
        "the first study's table outlived it"
    );
    assert!(!out.join("validation.json").exists());
    assert!(
        !old.join("series.csv").exists(),
        "the first study's runs outlived it"
    );
    // a study into a busy directory is refused
    let mut holder = delfin()
        .args([
            "--quiet", "run", "cavity", "--set", "nx=20", "--set", "tf=500",
        ])
        .args(["--checkpoint-every", "0.01", "--out"])
        .arg(dir.path().join("busy"))
        .spawn()
        .unwrap();
    wait_for(&dir.path().join("busy").join("checkpoint.bin"));
    let mut busy = study("0.5", "3.0");
    let n = busy.len();
    busy[n - 1] = path_arg(&dir.path().join("busy"));
    refused(&busy, &["busy"]);
    holder.kill().unwrap();
    holder.wait().unwrap();
}
