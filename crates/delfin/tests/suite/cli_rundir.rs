//! Command-line tests of run directories (README.md, "Run directories"): a resume to a new end
//! leaves a directory that resumes again and holds no tail of the old run, a case's own files
//! are checked before a resume writes, a lock file that is a link is refused, stale temporary
//! files go, and a swimmer's summary survives any output interval.

use crate::common;

use common::{path_arg, read_json, results, run, same_files, stderr, tempdir};
use std::fs;
use std::path::Path;

/// `delfin ARGS…` succeeds.
fn ok(args: &[String]) {
    let o = run(args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
}

/// `delfin ARGS…` is refused with exit 2 and one line mentioning every fragment; returns it.
fn refused(args: &[String], fragments: &[&str]) -> String {
    let o = run(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.trim().lines().count(), 1, "one line: {err}");
    for f in fragments {
        assert!(err.contains(f), "`{f}` not in: {err}");
    }
    err
}

fn strings(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

/// `delfin run CASE --set s…` with checkpoints every `every` (none: no checkpoints) into `out`.
fn run_case(case: &str, sets: &[&str], every: Option<&str>, out: &Path) {
    let mut args = strings(&["run", case, "--quiet", "--threads", "2"]);
    for s in sets {
        args.extend(["--set".to_string(), s.to_string()]);
    }
    if let Some(e) = every {
        args.extend(["--checkpoint-every".to_string(), e.to_string()]);
    }
    args.extend(["--out".to_string(), path_arg(out)]);
    ok(&args);
}

fn resume(dir: &Path, sets: &[&str]) -> Vec<String> {
    let mut args = strings(&["resume", &path_arg(dir), "--quiet", "--threads", "2"]);
    for s in sets {
        args.extend(["--set".to_string(), s.to_string()]);
    }
    args
}

/// A free swimmer in the smallest tank (about 2000 particles).
const SWIMMER: [&str; 5] = [
    "nx=30",
    "length=2.5",
    "width=1",
    "start=1.3",
    "output_interval=0.01",
];

fn swimmer<'a>(extra: &[&'a str]) -> Vec<&'a str> {
    let mut v: Vec<&str> = SWIMMER.to_vec();
    v.extend_from_slice(extra);
    v
}

#[test]
fn a_resume_to_a_new_end_leaves_a_directory_that_resumes_again() {
    let dir = tempdir();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    let disc = [
        "nx=12",
        "output_interval=0.02",
        "disc_radius=0.2",
        "disc_free=true",
    ];
    let with = |tf: &'static str| {
        let mut v = disc.to_vec();
        v.push(tf);
        v
    };
    // checkpoints at 0.04 and 0.08; an earlier end after the last one, then a plain resume
    run_case("hydrostatic", &with("tf=0.1"), Some("0.04"), &a);
    ok(&resume(&a, &["tf=0.09"]));
    ok(&resume(&a, &[]));
    // a later end with no checkpoint between, then a plain resume
    ok(&resume(&a, &["tf=0.11"]));
    ok(&resume(&a, &[]));
    assert_eq!(read_json(&a.join("run.json"))["status"], "completed");
    // the directory is the one a run started with that end leaves, checkpoint included
    run_case("hydrostatic", &with("tf=0.11"), Some("0.04"), &b);
    same_files(&a, &b);
}

#[test]
fn a_resume_to_an_earlier_end_removes_the_old_runs_tail() {
    let dir = tempdir();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    // frames every 0.01 and pictures every 0.02 to t = 0.1; checkpoints at 0.04 and 0.08
    let long = swimmer(&["cycles=0.1", "picture_interval=0.02"]);
    run_case("swimmer", &long, Some("0.04"), &a);
    assert!(a.join("fluid_00010.vtu").is_file() && a.join("frames/vorticity_0005.png").is_file());
    ok(&resume(&a, &["cycles=0.09"]));
    let short = swimmer(&["cycles=0.09", "picture_interval=0.02"]);
    run_case("swimmer", &short, Some("0.04"), &b);
    same_files(&a, &b);
    assert!(!a.join("fluid_00010.vtu").exists() && !a.join("foil_00010.vtu").exists());
    assert!(!a.join("frames/vorticity_0005.png").exists());
    // the animation holds the pictures left, one frame each
    let frames = std::fs::read_dir(a.join("frames")).unwrap().count() as u32;
    assert_eq!(frames, 5);
    assert_eq!(animation_frames(&a.join("vorticity_animation.png")), frames);
    // and it resumes again
    ok(&resume(&a, &[]));
    same_files(&a, &b);
}

/// The frame count of an animated PNG's `acTL` chunk.
fn animation_frames(path: &std::path::Path) -> u32 {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    let at = bytes
        .windows(4)
        .position(|w| w == b"acTL")
        .unwrap_or_else(|| panic!("{path:?} is not animated"));
    u32::from_be_bytes(bytes[at + 4..at + 8].try_into().unwrap())
}

#[test]
fn a_corrupt_ftle_reference_is_refused_before_any_file_changes() {
    let dir = tempdir();
    let a = dir.path().join("a");
    // the window [0.02, 0.04] holds the one checkpoint (0.03)
    let sets = swimmer(&[
        "cycles=0.05",
        "ftle_start=0.02",
        "ftle_interval=0.02",
        "picture_interval=0",
    ]);
    run_case("swimmer", &sets, Some("0.03"), &a);
    let path = a.join("ftle_reference.bin");
    let mut bytes = fs::read(&path).unwrap();
    let k = bytes.len() / 2;
    bytes[k] ^= 0x40;
    fs::write(&path, &bytes).unwrap();
    // every file but the lock, which names the process that checked the directory
    let files = |d: &Path| (results(d), fs::read(d.join("run.json")).unwrap());
    let before = files(&a);
    refused(&resume(&a, &[]), &["ftle_reference.bin"]);
    assert!(files(&a) == before, "a refused resume changed a file");
}

#[test]
fn a_period_out_of_range_is_named() {
    let err = refused(
        &strings(&["check", "swimmer", "--set", "period=1e-9"]),
        &["period"],
    );
    assert!(!err.contains("t0"), "{err}");
}

#[test]
fn a_swimmer_too_large_for_the_machine_is_refused_by_check_and_run() {
    // about 3e8 particles, every value in range: the memory guard refuses before a set-up
    let big = [
        "--set",
        "nx=400",
        "--set",
        "length=100",
        "--set",
        "width=20",
    ];
    for case in ["swimmer", "swimmer-fixed"] {
        let mut args = vec!["check", case];
        args.extend(big);
        refused(&strings(&args), &["memory", "--allow-large"]);
        let dir = tempdir();
        let out = dir.path().join("run");
        let out_arg = path_arg(&out);
        let mut args = vec!["run", case, "--out", out_arg.as_str()];
        args.extend(big);
        refused(&strings(&args), &["memory", "--allow-large"]);
        assert!(
            !out.exists(),
            "a refused {case} run wrote {}",
            out.display()
        );
    }
}

#[cfg(unix)]
#[test]
fn a_lock_file_that_is_a_link_is_refused_and_its_target_kept() {
    let dir = tempdir();
    let out = dir.path().join("run");
    fs::create_dir_all(&out).unwrap();
    let target = dir.path().join("precious.txt");
    fs::write(&target, "mine\n").unwrap();
    std::os::unix::fs::symlink(&target, out.join(".delfin.lock")).unwrap();
    let mut args = strings(&["run", "cavity", "--set", "nx=10", "--set", "tf=0.05"]);
    args.extend(["--out".to_string(), path_arg(&out), "--quiet".to_string()]);
    refused(&args, &[".delfin.lock", "link"]);
    assert_eq!(fs::read_to_string(&target).unwrap(), "mine\n");
    let names: Vec<_> = fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 1, "{names:?}");
}

#[test]
fn stale_temporary_files_of_a_swimmers_own_files_are_removed() {
    let dir = tempdir();
    let a = dir.path().join("a");
    let sets = swimmer(&["cycles=0.03", "picture_interval=0.01"]);
    run_case("swimmer", &sets, Some("0.02"), &a);
    let stale = [
        ".summary.json.999999.0.tmp",
        ".velocity.png.999999.1.tmp",
        "frames/.vorticity_0002.png.999999.2.tmp",
        ".fluid_00002.vtu.999999.3.tmp",
        ".foil_00001.vtu.999999.4.tmp",
    ];
    let plant = || {
        for s in stale {
            fs::write(a.join(s), "x").unwrap();
        }
        fs::write(a.join("notes.txt"), "mine").unwrap();
    };
    plant();
    ok(&resume(&a, &[]));
    for s in stale {
        assert!(!a.join(s).exists(), "resume left {s}");
    }
    plant();
    run_case("swimmer", &sets, None, &a);
    for s in stale {
        assert!(!a.join(s).exists(), "a fresh run left {s}");
    }
    assert_eq!(fs::read_to_string(a.join("notes.txt")).unwrap(), "mine");
}

#[cfg(unix)]
#[test]
fn a_swimmer_whose_output_interval_is_beyond_its_run_completes_with_its_summary() {
    let dir = tempdir();
    for case in ["swimmer", "swimmer-fixed"] {
        let out = dir.path().join(case);
        let start = if case == "swimmer" { "1.3" } else { "1.5" };
        // under a 3 GB address-space limit, as the cycle means once grew past it
        let command = format!(
            "ulimit -v 3000000; exec '{}' run {case} --set nx=30 --set cycles=0.02 --set length=3 \
             --set width=1 --set start={start} --set output_interval=1e10 --no-snapshots \
             --quiet --threads 2 --out '{}'",
            env!("CARGO_BIN_EXE_delfin"),
            path_arg(&out)
        );
        let o = std::process::Command::new("sh")
            .args(["-c", &command])
            .output()
            .unwrap();
        assert!(o.status.success(), "{case}: {:?} {}", o.status, stderr(&o));
        assert_eq!(read_json(&out.join("run.json"))["status"], "completed");
        let summary = read_json(&out.join("summary.json"));
        assert_eq!(summary["cycles"], 0, "{case}: {summary}");
    }
}
