//! Command-line tests across commands: `delfin schemes`, the global `--quiet`, a run that
//! goes unstable (exit code 1, a precise message, consistent files) and a free swimmer that
//! halts before it reaches a tank wall.

use crate::common;

use common::*;
use serde_json::Value;

#[test]
fn schemes_lists_every_scheme() {
    let list = schemes();
    assert_eq!(
        list,
        [
            "delta-plus",
            "delta-plus-consistent",
            "delta-sph",
            "iteration1",
            "iteration2",
            "iteration3",
            "wcsph",
            "tvf",
            "edac"
        ],
        "delfin schemes"
    );
}

#[test]
fn quiet_prints_nothing_on_stdout() {
    let tmp = tempdir();
    let loud_dir = tmp.path().join("loud");
    let loud = run(&[
        "taylor-green",
        "--nx",
        "16",
        "--tf",
        "0.05",
        "--threads",
        "1",
        "--out",
        &path_arg(&loud_dir),
    ]);
    let text = assert_success(&loud, "taylor-green without --quiet");
    assert!(
        text.contains("delta-plus"),
        "without --quiet the run prints a summary; got {text:?}"
    );
    // --quiet is global: before and after the subcommand.
    for (i, before) in [true, false].into_iter().enumerate() {
        let dir = tmp.path().join(format!("quiet{i}"));
        let mut args = vec![
            "taylor-green".to_string(),
            "--nx".into(),
            "16".into(),
            "--tf".into(),
            "0.05".into(),
            "--threads".into(),
            "1".into(),
            "--out".into(),
            path_arg(&dir),
        ];
        if before {
            args.insert(0, "--quiet".into());
        } else {
            args.push("--quiet".into());
        }
        let o = run(&args);
        let text = assert_success(&o, "taylor-green --quiet");
        assert!(text.is_empty(), "{args:?} printed on stdout: {text:?}");
        assert!(
            stderr(&o).is_empty(),
            "{args:?} printed on stderr: {}",
            stderr(&o)
        );
        check_metrics(&dir, 0.05);
    }
}

/// Parses the unsigned integer right after the first `key` in `text`.
fn integer_after(text: &str, key: &str) -> Option<u64> {
    let rest = &text[text.find(key)? + key.len()..];
    let digits: String = rest.chars().take_while(char::is_ascii_digit).collect();
    digits.parse().ok()
}

/// Parses the number right after the first `key` in `text`.
fn number_after(text: &str, key: &str) -> Option<f64> {
    let rest = &text[text.find(key)? + key.len()..];
    let token: String = rest
        .chars()
        .take_while(|c| c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E'))
        .collect();
    token.parse().ok()
}

#[test]
fn unstable_run_stops_with_a_precise_message_and_consistent_files() {
    let tmp = tempdir();
    let dir = tmp.path().join("unstable");
    // An acoustic CFL of 4 is far past the RK4 stability limit: the density leaves its
    // admissible band within a few steps.
    let o = run(&[
        "taylor-green",
        "--scheme",
        "delta-plus",
        "--nx",
        "16",
        "--cfl",
        "4",
        "--tf",
        "2",
        "--threads",
        "1",
        "--no-snapshots",
        "--out",
        &path_arg(&dir),
    ]);
    let err = stderr(&o);
    assert!(
        !o.status.success(),
        "unstable run exited with 0\nstdout:\n{}",
        stdout(&o)
    );
    assert_eq!(o.status.code(), Some(1), "exit code; stderr:\n{err}");
    let message = err.trim_end();
    assert_eq!(message.lines().count(), 1, "one-line error, got:\n{err}");
    let step = integer_after(message, "step ")
        .unwrap_or_else(|| panic!("message names no step: {message}"));
    let time =
        number_after(message, "t = ").unwrap_or_else(|| panic!("message names no time: {message}"));
    integer_after(message, "particle ")
        .unwrap_or_else(|| panic!("message names no particle: {message}"));
    assert!(
        ["density", "velocity", "position", "pressure"]
            .iter()
            .any(|q| message.contains(&format!(" {q} = "))),
        "message names no quantity: {message}"
    );
    assert!(
        step > 0 && time > 0.0 && time < 2.0,
        "step {step}, t {time}"
    );

    let (header, rows) = read_csv(&dir.join("metrics.csv"));
    assert_eq!(header, METRICS_HEADER, "metrics.csv header after failure");
    assert!(!rows.is_empty(), "metrics.csv has no rows after failure");
    assert_eq!(rows[0][0], 0.0, "first output time");
    for row in &rows {
        assert!(
            row[0] <= time,
            "metrics row at t = {} after the failure at t = {time}",
            row[0]
        );
    }
    let record = read_json(&dir.join("run.json"));
    assert_eq!(json_str(&record, "status"), "unstable", "run.json status");
    assert_eq!(json_u64(&record, "steps"), step, "run.json steps");
    assert!(
        record.get("error").and_then(Value::as_str).is_some(),
        "run.json has no error message"
    );
}

/// A fast free swimmer (a quarter-period body wave of tail amplitude 0.2 L, ramped over one
/// period) with the far wall 0.5 L ahead of its head: the run halts once the foil comes within
/// `WALL_CLEARANCE` (0.25 L) of it, exits 1 with a one-line message naming the wall and what to
/// change, and leaves `run.json` (status `halted`), its series and `summary.json` behind.
#[test]
fn a_free_swimmer_nearing_the_far_wall_halts_and_keeps_its_output() {
    let tmp = tempdir();
    let dir = tmp.path().join("halted");
    let o = run(&[
        "run",
        "swimmer",
        "--set",
        "nx=30",
        "--set",
        "period=0.25",
        "--set",
        "t0=0.25",
        "--set",
        "h_max=0.2",
        "--set",
        "cycles=8",
        "--set",
        "length=1.8",
        "--set",
        "width=1.2",
        "--set",
        "start=1.3",
        "--set",
        "picture_interval=0",
        "--threads",
        "2",
        "--no-snapshots",
        "--out",
        &path_arg(&dir),
    ]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "exit code; stderr:\n{err}");
    let message = err.trim_end();
    assert_eq!(message.lines().count(), 1, "one-line error, got:\n{err}");
    for fragment in ["halted at step ", "right wall", "`length`"] {
        assert!(
            message.contains(fragment),
            "`{fragment}` missing: {message}"
        );
    }
    let time = number_after(message, "t = ").expect("a time");
    assert!(time > 0.0 && time < 2.0, "halted at t = {time}");
    let record = read_json(&dir.join("run.json"));
    assert_eq!(json_str(&record, "status"), "halted", "run.json status");
    let (header, rows) = read_csv(&dir.join("series.csv"));
    assert!(header.starts_with("t,x,"), "series header {header}");
    // the head started 0.5 L from the right wall and halts within 0.25 L of it
    let x: Vec<f64> = rows.iter().map(|r| r[1]).collect();
    assert!(
        x[x.len() - 1] - x[0] > 0.25,
        "the foil swam {:?}",
        (x[0], x[x.len() - 1])
    );
    assert!(
        rows.iter().all(|r| r[0] <= time + 1e-12),
        "a row after the halt"
    );
    let summary = read_json(&dir.join("summary.json"));
    assert!(summary["cycle_mean_speed"].is_array(), "summary: {summary}");
}
