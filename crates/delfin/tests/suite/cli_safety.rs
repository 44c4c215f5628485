//! Command-line tests of the run directory's safety (README.md): a directory is locked while a
//! run writes into it, a fresh run never mixes with the files of an earlier one, and a resume
//! checks everything before it writes anything.

use crate::common;

use common::{delfin, path_arg, pvd_datasets, read_json, run, stderr, tempdir};
use std::fs;
use std::path::Path;
use std::time::{Duration, Instant};

/// Runs `delfin args…` and returns its exit code and stderr.
fn exit(args: &[&str]) -> (Option<i32>, String) {
    let o = run(args);
    (o.status.code(), stderr(&o))
}

/// Every file name in `dir`, sorted.
fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// The bytes of every file in `dir` but the lock, by name.
fn contents(dir: &Path) -> Vec<(String, Vec<u8>)> {
    names(dir)
        .into_iter()
        .filter(|n| n != ".delfin.lock")
        .map(|n| {
            let bytes = fs::read(dir.join(&n)).unwrap();
            (n, bytes)
        })
        .collect()
}

/// A short cavity run with checkpoints into `out`.
fn cavity(out: &Path, extra: &[&str]) {
    let out = path_arg(out);
    let mut args = vec![
        "run",
        "cavity",
        "--set",
        "nx=10",
        "--set",
        "tf=0.4",
        "--set",
        "output_interval=0.1",
        "--checkpoint-every",
        "0.2",
        "--out",
        &out,
        "--quiet",
    ];
    args.extend_from_slice(extra);
    let (code, err) = exit(&args);
    assert_eq!(code, Some(0), "cavity run: {err}");
}

#[test]
fn a_busy_directory_is_refused_and_a_killed_runs_lock_is_taken_over() {
    let dir = tempdir();
    let out = dir.path().join("C");
    let out_arg = path_arg(&out);
    let mut first = delfin()
        .args([
            "run",
            "cavity",
            "--set",
            "nx=20",
            "--set",
            "tf=500",
            "--checkpoint-every",
            "0.01",
            "--out",
            &out_arg,
            "--quiet",
        ])
        .spawn()
        .unwrap();
    let pid = first.id().to_string();
    let started = Instant::now();
    while !out.join("checkpoint.bin").is_file() {
        assert!(
            started.elapsed() < Duration::from_secs(60),
            "first run never started"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    let lock = fs::read_to_string(out.join(".delfin.lock")).unwrap();
    assert!(
        lock.contains(&pid),
        "lock file names {lock:?}, not pid {pid}"
    );
    let before = fs::read(out.join("case.toml")).unwrap();
    for second in [
        vec![
            "run", "cavity", "--set", "re=1000", "--set", "nx=10", "--out", &out_arg,
        ],
        vec!["resume", &out_arg],
    ] {
        let (code, err) = exit(&second);
        assert_eq!(code, Some(2), "{second:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(err.contains("busy") && err.contains(&pid), "{err}");
    }
    assert_eq!(fs::read(out.join("case.toml")).unwrap(), before);
    first.kill().unwrap();
    first.wait().unwrap();
    // the killed run's lock file stays behind, unlocked: the next run takes it over
    assert!(out.join(".delfin.lock").is_file());
    cavity(&out, &[]);
    assert_eq!(read_json(&out.join("run.json"))["status"], "completed");
    assert!(fs::read_to_string(out.join(".delfin.lock"))
        .unwrap()
        .contains("pid"));
}

#[test]
fn a_fresh_run_removes_every_file_of_the_previous_run_and_keeps_the_users() {
    let dir = tempdir();
    let out = dir.path().join("D");
    cavity(&out, &[]);
    // what a killed atomic write leaves, and files delfin never writes
    fs::write(out.join(".fluid_00002.vtu.99999.3.tmp"), "half").unwrap();
    fs::write(out.join(".run.json.99999.4.tmp"), "half").unwrap();
    fs::write(out.join("notes.txt"), "mine").unwrap();
    fs::write(out.join("fluid_mine.vtu"), "mine").unwrap();
    fs::write(out.join(".notes.txt.1.2.tmp"), "mine").unwrap();
    let o = run(&[
        "taylor-green",
        "--nx",
        "16",
        "--tf",
        "0.02",
        "--output-interval",
        "0.01",
        "--out",
        &path_arg(&out),
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let left = names(&out);
    for gone in [
        "walls",
        "lid",
        "bodies.csv",
        "series.csv",
        "checkpoint.bin",
        ".run.json",
    ] {
        assert!(
            !left.iter().any(|n| n.starts_with(gone)),
            "{gone}… left: {left:?}"
        );
    }
    assert!(!left
        .iter()
        .any(|n| n.ends_with(".tmp") && !n.starts_with(".notes")));
    for mine in ["notes.txt", "fluid_mine.vtu", ".notes.txt.1.2.tmp"] {
        assert!(left.iter().any(|n| n == mine), "{mine} removed: {left:?}");
    }
    let frames = pvd_datasets(&out.join("fluid.pvd"));
    assert_eq!(frames.len(), 3, "{frames:?}");
    // the Taylor–Green run wrote no checkpoint: there is nothing to resume, and nothing changes
    let before = contents(&out);
    let (code, err) = exit(&["resume", &path_arg(&out)]);
    assert_eq!(code, Some(2), "{err}");
    assert_eq!(contents(&out), before);
}

#[test]
fn values_that_would_crash_exhaust_memory_or_never_end_are_refused_up_front() {
    let dir = tempdir();
    let out = dir.path().join("never");
    let o = path_arg(&out);
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (
            vec![
                "run",
                "hydrostatic",
                "--set",
                "nx=8",
                "--set",
                "tf=0.01",
                "--set",
                "depth=1e308",
                "--out",
                &o,
            ],
            vec!["depth", "1e308"],
        ),
        (
            vec!["check", "hydrostatic", "--set", "width=1e308"],
            vec!["width", "1e308"],
        ),
        (
            vec!["check", "hydrostatic", "--set", "depth=1e-300"],
            vec!["depth"],
        ),
        (
            vec!["check", "hydrostatic", "--set", "width=1e9"],
            vec!["width"],
        ),
        (
            vec![
                "check",
                "hydrostatic",
                "--set",
                "width=1e4",
                "--set",
                "depth=1e-3",
            ],
            vec!["width"],
        ),
        (
            vec![
                "check",
                "cylinder",
                "--set",
                "nx=200",
                "--set",
                "length=2000",
                "--set",
                "width=100",
            ],
            vec!["nx, length and width", "particles"],
        ),
        (
            vec!["taylor-green", "--nx", "20000", "--out", &o],
            vec!["nx", "memory", "--allow-large"],
        ),
        (
            vec!["taylor-green", "--tf", "1e308", "--out", &o],
            vec!["steps", "1e308", "--allow-long"],
        ),
        (
            vec!["taylor-green", "--re", "1e-300", "--out", &o],
            vec!["steps", "--allow-long"],
        ),
        (
            vec!["taylor-green", "--tf", "-inf", "--out", &o],
            vec!["--tf", "-inf"],
        ),
        (
            vec![
                "run",
                "cavity",
                "--set",
                "output_interval=1e-300",
                "--out",
                &o,
            ],
            vec!["outputs", "1e-300", "--allow-long"],
        ),
        (
            vec!["bench", "--work", "inf", "--out", &o],
            vec!["--work", "inf"],
        ),
        (
            vec!["taylor-green", "--threads", "5000", "--out", &o],
            vec!["--threads", "1024"],
        ),
        (
            vec!["run", "cavity", "--threads", "1025", "--out", &o],
            vec!["--threads", "1024"],
        ),
    ];
    for (args, mentions) in cases {
        let args: Vec<String> = args.iter().map(|s| s.to_string()).collect();
        common::assert_input_error(&args, &out, &mentions);
    }
}

#[test]
fn case_file_errors_are_one_short_line() {
    let dir = tempdir();
    let bom = dir.path().join("bom.toml");
    fs::write(&bom, "\u{feff}case = \"cavity\"\nnx = 5\n").unwrap();
    let multi = dir.path().join("multi.toml");
    fs::write(&multi, "case = \"cavity\"\nscheme = \"\"\"a\nb\nc\"\"\"\n").unwrap();
    let long = dir.path().join("long.toml");
    fs::write(
        &long,
        format!(
            "case = \"cavity\"\nscheme = \"{}\"\n",
            "x".repeat(5_000_000)
        ),
    )
    .unwrap();
    let long_key = format!("{}=1", "k".repeat(100_000));
    let nowhere = dir.path().join("nowhere");
    for (args, mention, limit) in [
        (
            vec!["check".to_string(), path_arg(&bom)],
            "bom.toml:2:",
            200,
        ),
        (
            vec!["check".to_string(), path_arg(&multi)],
            "a\\nb\\nc",
            400,
        ),
        (
            vec!["check".to_string(), path_arg(&long)],
            "5000000 characters",
            400,
        ),
        (
            vec!["check".into(), "cavity".into(), "--set".into(), long_key],
            "100000 characters",
            400,
        ),
    ] {
        let o = run(&args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(
            err.len() < limit,
            "{} bytes: {}",
            err.len(),
            &err[..200.min(err.len())]
        );
        assert!(err.contains(mention), "`{mention}` not in {err}");
        assert!(!nowhere.exists());
    }
}
