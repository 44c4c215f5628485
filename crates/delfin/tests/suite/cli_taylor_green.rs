//! Command-line tests of `delfin taylor-green`: the run directory it writes for every scheme,
//! snapshots, thread independence, reruns, and the bad input it refuses.

use crate::common;

use common::*;
use serde_json::Value;
use std::fs;
use std::path::{Path, PathBuf};

/// The schemes that shift particles and therefore write `shift.csv`.
const SHIFTING: [&str; 3] = ["delta-plus", "delta-plus-consistent", "iteration3"];

#[test]
fn taylor_green_runs_every_scheme_and_writes_a_consistent_run_directory() {
    let tmp = tempdir();
    let tf = 0.05;
    for scheme in schemes() {
        let dir = tmp.path().join(&scheme);
        let o = run(&[
            "taylor-green",
            "--scheme",
            &scheme,
            "--nx",
            "16",
            "--perturb",
            "0.1",
            "--re",
            "100",
            "--tf",
            "0.05",
            "--out",
            &path_arg(&dir),
            "--threads",
            "1",
        ]);
        assert_success(&o, &format!("taylor-green --scheme {scheme}"));

        let rows = check_metrics(&dir, tf);

        let record = read_json(&dir.join("run.json"));
        assert_eq!(json_str(&record, "scheme"), scheme, "run.json scheme");
        assert_eq!(json_u64(&record, "nx"), 16, "{scheme}: run.json nx");
        assert_eq!(
            json_u64(&record, "particles"),
            256,
            "{scheme}: run.json particles"
        );
        assert!(json_u64(&record, "steps") > 0, "{scheme}: run.json steps");
        assert!(json_f64(&record, "dt") > 0.0, "{scheme}: run.json dt");
        let wall = json_f64(&record, "wall_seconds");
        assert!(
            wall.is_finite() && wall >= 0.0,
            "{scheme}: wall_seconds {wall}"
        );
        assert_eq!(
            json_u64(&record, "threads"),
            1,
            "{scheme}: run.json threads"
        );
        assert_eq!(
            json_str(&record, "version"),
            env!("CARGO_PKG_VERSION"),
            "{scheme}: run.json version"
        );
        assert_eq!(
            json_str(&record, "status"),
            "completed",
            "{scheme}: run.json status"
        );
        let parameters = record
            .get("scheme_parameters")
            .and_then(Value::as_object)
            .unwrap_or_else(|| panic!("{scheme}: scheme_parameters is not an object"));
        assert!(
            !parameters.is_empty(),
            "{scheme}: scheme_parameters is empty"
        );

        let shifting = SHIFTING.contains(&scheme.as_str());
        assert_eq!(
            parameters.get("shifting").and_then(Value::as_bool),
            Some(shifting),
            "{scheme}: scheme_parameters.shifting"
        );
        let shift_csv = dir.join("shift.csv");
        assert_eq!(
            shift_csv.is_file(),
            shifting,
            "{scheme}: shift.csv present = {}",
            shift_csv.is_file()
        );
        assert_eq!(
            record.get("shift_statistics").is_some(),
            shifting,
            "{scheme}: shift_statistics present in run.json"
        );
        if shifting {
            let (header, shift_rows) = read_csv(&shift_csv);
            assert_eq!(header, "t,max,mean", "{scheme}: shift.csv header");
            assert_eq!(
                shift_rows.len(),
                rows.len(),
                "{scheme}: shift.csv rows vs metrics.csv rows"
            );
            assert!(
                record["shift_statistics"].is_object(),
                "{scheme}: shift_statistics is not an object"
            );
        }

        check_snapshots(&dir, tf);
    }
}

#[test]
fn no_snapshots_writes_no_paraview_files() {
    let tmp = tempdir();
    let dir = tmp.path().join("run");
    let o = run(&[
        "taylor-green",
        "--nx",
        "16",
        "--tf",
        "0.05",
        "--threads",
        "1",
        "--no-snapshots",
        "--out",
        &path_arg(&dir),
    ]);
    assert_success(&o, "taylor-green --no-snapshots");
    check_metrics(&dir, 0.05);
    assert!(dir.join("run.json").is_file(), "run.json missing");
    assert!(
        files_with_extension(&dir, "vtu").is_empty(),
        "--no-snapshots wrote .vtu files"
    );
    assert!(
        files_with_extension(&dir, "pvd").is_empty(),
        "--no-snapshots wrote a .pvd file"
    );
}

#[test]
fn metrics_are_bitwise_identical_across_thread_counts() {
    let tmp = tempdir();
    for scheme in ["delta-plus", "edac"] {
        let mut files = Vec::new();
        for threads in ["1", "2"] {
            let dir = tmp.path().join(format!("{scheme}-{threads}"));
            let o = run(&[
                "taylor-green",
                "--scheme",
                scheme,
                "--nx",
                "20",
                "--perturb",
                "0.2",
                "--tf",
                "0.1",
                "--no-snapshots",
                "--threads",
                threads,
                "--out",
                &path_arg(&dir),
            ]);
            assert_success(&o, &format!("{scheme} with {threads} threads"));
            let record = read_json(&dir.join("run.json"));
            assert_eq!(
                json_u64(&record, "threads").to_string(),
                threads,
                "{scheme}: run.json threads"
            );
            check_metrics(&dir, 0.1);
            files.push(fs::read(dir.join("metrics.csv")).unwrap());
        }
        assert!(
            files[0] == files[1],
            "{scheme}: metrics.csv differs between 1 and 2 threads:\n{}\n---\n{}",
            String::from_utf8_lossy(&files[0]),
            String::from_utf8_lossy(&files[1])
        );
    }
}

/// Builds `taylor-green` arguments from `bad` plus valid small-case defaults for every
/// option `bad` does not set, writing to `out`.
fn taylor_green_args(bad: &[&str], out: &Path) -> Vec<String> {
    let mut args = vec!["taylor-green".to_string()];
    args.extend(bad.iter().map(|s| s.to_string()));
    let mentioned = |key: &str| {
        bad.iter()
            .any(|a| *a == key || a.starts_with(&format!("{key}=")))
    };
    for (key, value) in [("--nx", "16"), ("--tf", "0.05"), ("--threads", "1")] {
        if !mentioned(key) {
            args.push(key.into());
            args.push(value.into());
        }
    }
    if !mentioned("--out") {
        args.push("--out".into());
        args.push(path_arg(out));
    }
    args
}

#[test]
fn taylor_green_refuses_bad_parameters_without_writing() {
    let tmp = tempdir();
    let out = tmp.path().join("out");
    let cases: &[(&[&str], &str)] = &[
        (&["--nx", "0"], "--nx"),
        (&["--nx=-3"], "--nx"),
        (&["--nx", "3"], "--nx"),
        (&["--nx", "20001"], "--nx"),
        (&["--tf", "0"], "--tf"),
        (&["--tf=-1"], "--tf"),
        (&["--tf", "nan"], "--tf"),
        (&["--tf", "inf"], "--tf"),
        (&["--perturb", "1.0"], "--perturb"),
        (&["--perturb=-0.1"], "--perturb"),
        (&["--re", "0"], "--re"),
        (&["--output-interval", "0"], "--output-interval"),
        (&["--threads", "0"], "--threads"),
        (&["--cfl", "5"], "--cfl"),
        (&["--cfl", "0"], "--cfl"),
        (&["--shift-factor", "0"], "--shift-factor"),
    ];
    for (bad, option) in cases {
        assert_input_error(&taylor_green_args(bad, &out), &out, &[option]);
    }
}

#[test]
fn taylor_green_refuses_unknown_scheme_and_lists_the_allowed_ones() {
    let tmp = tempdir();
    let out = tmp.path().join("out");
    let all = schemes();
    let mut mentions: Vec<&str> = vec!["--scheme", "nosuch"];
    mentions.extend(all.iter().map(String::as_str));
    assert_input_error(
        &taylor_green_args(&["--scheme", "nosuch"], &out),
        &out,
        &mentions,
    );
}

#[test]
fn taylor_green_refuses_unusable_output_directory() {
    let tmp = tempdir();
    let file = tmp.path().join("FILE");
    fs::write(&file, b"keep me").unwrap();
    let inside_file = file.join("sub");
    assert_input_error(
        &taylor_green_args(&[], &inside_file),
        &inside_file,
        &["--out"],
    );
    assert_eq!(
        fs::read(&file).unwrap(),
        b"keep me",
        "the regular file was changed"
    );

    // A location no process may create a directory in, root included.
    if cfg!(target_os = "linux") && Path::new("/proc/self").exists() {
        let proc_dir = PathBuf::from(format!("/proc/delfin-cli-test-{}/sub", std::process::id()));
        assert_input_error(&taylor_green_args(&[], &proc_dir), &proc_dir, &["--out"]);
    }

    // A read-only parent directory (meaningless when running as root, who may write anyway).
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let locked = tmp.path().join("locked");
        fs::create_dir(&locked).unwrap();
        fs::set_permissions(&locked, fs::Permissions::from_mode(0o555)).unwrap();
        let probe = locked.join("probe");
        let writable = fs::write(&probe, b"").is_ok();
        let _ = fs::remove_file(&probe);
        if !writable {
            let target = locked.join("sub");
            assert_input_error(&taylor_green_args(&[], &target), &target, &["--out"]);
        }
        fs::set_permissions(&locked, fs::Permissions::from_mode(0o755)).unwrap();
    }
}

// ---- Regression tests for defects found and fixed. ----

#[test]
fn negative_values_as_separate_arguments_get_a_one_line_error_naming_the_option() {
    let tmp = tempdir();
    let out = tmp.path().join("out");
    for (bad, option) in [
        (["--nx", "-3"], "--nx"),
        (["--tf", "-1"], "--tf"),
        (["--perturb", "-0.1"], "--perturb"),
    ] {
        assert_input_error(&taylor_green_args(&bad, &out), &out, &[option]);
    }
}

#[test]
fn rerun_into_the_same_directory_leaves_no_stale_files() {
    let tmp = tempdir();
    let dir = tmp.path().join("run");
    let args = |scheme: &str, tf: &str| {
        vec![
            "taylor-green".to_string(),
            "--scheme".into(),
            scheme.into(),
            "--nx".into(),
            "16".into(),
            "--tf".into(),
            tf.into(),
            "--threads".into(),
            "1".into(),
            "--out".into(),
            path_arg(&dir),
        ]
    };
    assert_success(&run(&args("delta-plus", "0.2")), "first run");
    assert_success(&run(&args("edac", "0.05")), "second run");
    check_snapshots(&dir, 0.05);
    assert!(
        !dir.join("shift.csv").exists(),
        "edac run directory keeps delta-plus's shift.csv"
    );
}
