//! Command-line tests of `delfin resume DIR --set tf=…` (`cycles=…` for the swimmers): a run
//! resumed to another end time ends with the same files, bit for bit, as a run started with
//! that end time, and a resume that would change anything else is refused before a file is
//! written.

use crate::common;

use common::{path_arg, results, run, same_files, stderr, tempdir};
use std::fs;
use std::path::{Path, PathBuf};

/// `delfin run CASE` with `sets` (each `key=value`) and checkpoints every `every` into `out`.
fn checkpointed(case: &str, sets: &[String], every: &str, out: &Path) {
    let mut args = vec!["run".to_string(), case.to_string()];
    for s in sets {
        args.extend(["--set".to_string(), s.to_string()]);
    }
    args.extend(["--checkpoint-every", every, "--quiet", "--threads", "2"].map(String::from));
    args.extend(["--out".to_string(), path_arg(out)]);
    let o = run(&args);
    assert!(o.status.success(), "{case}: {}", stderr(&o));
}

/// `delfin resume dir --set set` is refused with exit 2 and a one-line error mentioning every
/// fragment, and no file changes.
fn refused(dir: &Path, set: &str, fragments: &[&str]) {
    let before = results(dir);
    let o = run(&["resume", &path_arg(dir), "--set", set, "--quiet"]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{set}: {err}");
    assert_eq!(err.trim().lines().count(), 1, "one line: {err}");
    for f in fragments {
        assert!(err.contains(f), "`{f}` not in: {err}");
    }
    assert!(
        results(dir) == before,
        "{set}: a refused resume changed a file"
    );
}

/// Runs `case` with `base` to the end `short` and to `long` (each `key=value`), with
/// checkpoints every `every`, resumes the short run on one thread with `--set long`, and
/// asserts that its directory then holds the long run's files. Returns the temporary folder
/// and the resumed run's directory.
fn resumed_to(
    case: &str,
    base: &[&str],
    short: &str,
    long: &str,
    every: &str,
) -> (tempfile::TempDir, PathBuf) {
    let dir = tempdir();
    let (a, b) = (dir.path().join("short"), dir.path().join("long"));
    let with = |end: &str| {
        let mut v: Vec<String> = base.iter().map(|s| s.to_string()).collect();
        v.push(end.to_string());
        v
    };
    checkpointed(case, &with(short), every, &a);
    checkpointed(case, &with(long), every, &b);
    let o = run(&[
        "resume",
        &path_arg(&a),
        "--set",
        long,
        "--quiet",
        "--threads",
        "1",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    same_files(&a, &b);
    (dir, a)
}

#[test]
fn a_run_resumed_to_a_later_end_time_matches_one_run_to_it() {
    let disc = [
        "nx=12",
        "output_interval=0.02",
        "disc_radius=0.2",
        "disc_free=true",
        "disc_density=2",
    ];
    // snapshots, tables, case.toml and checkpoint alike
    let (_dir, short) = resumed_to("hydrostatic", &disc, "tf=0.06", "tf=0.1", "0.03");
    let case = fs::read_to_string(short.join("case.toml")).unwrap();
    assert!(case.contains("tf = 0.1"), "{case}");
    let record = fs::read_to_string(short.join("run.json")).unwrap();
    assert!(record.contains("\"completed\""), "{record}");

    // anything but the end time is refused, and so is an end before the checkpoint
    refused(&short, "nx=16", &["`nx` cannot change on resume", "`tf`"]);
    refused(&short, "tf=0.05", &["not within the run"]);
    refused(&short, "tf=soon", &["tf"]);
    refused(&short, "tff=1", &["tff"]);
    refused(&short, "tf", &["tf"]);
}

#[test]
fn a_swimmer_resumed_to_more_cycles_matches_one_run_to_them() {
    let small = [
        "nx=30",
        "length=2.5",
        "width=1",
        "start=1.3",
        "output_interval=0.01",
    ];
    // series, bodies, summary.json, pictures, frames and case.toml alike
    let (_dir, short) = resumed_to("swimmer", &small, "cycles=0.04", "cycles=0.06", "0.02");
    refused(
        &short,
        "re=2000",
        &["`re` cannot change on resume", "`cycles`"],
    );
    refused(&short, "tf=1", &["tf"]);
}
