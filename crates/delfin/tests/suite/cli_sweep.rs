//! `delfin sweep` and `delfin validate swimmer-fixed` (the zero-force speed search): small
//! towed-swimmer runs, the table and figures they write, and bad input refused before anything
//! runs.

use crate::common;

use common::*;
use serde_json::Value;
use std::fs;
use std::path::Path;

/// A towed swimmer of one cycle in the smallest tank (about 2000 particles).
const SMALL: [&str; 10] = [
    "--set",
    "nx=30",
    "--set",
    "cycles=1.05",
    "--set",
    "length=2.5",
    "--set",
    "width=1",
    "--set",
    "start=1.5",
];

fn json(path: &Path) -> Value {
    let text = fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).expect("JSON")
}

#[test]
fn a_sweep_runs_every_combination_and_tabulates_each_runs_summary() {
    let dir = tempdir();
    let out = dir.path().join("sweep");
    let mut args: Vec<String> = [
        "sweep",
        "swimmer-fixed",
        "--vary",
        "speed=0.2,0.4",
        "--jobs",
        "2",
        "--checkpoint-every",
        "0.5",
    ]
    .map(String::from)
    .to_vec();
    args.extend(SMALL.map(String::from));
    args.extend(["--out".into(), path_arg(&out)]);
    let o = run(&args);
    let text = assert_success(&o, "delfin sweep");
    assert!(text.contains("2 runs (0 failed)"), "{text}");
    let record = json(&out.join("sweep.json"));
    let runs = record["runs"].as_array().expect("runs");
    assert_eq!(runs.len(), 2);
    for (run, speed) in runs.iter().zip(["0.2", "0.4"]) {
        assert_eq!(run["values"]["speed"], speed);
        assert_eq!(run["exit_code"], 0);
        let figures = &run["figures"];
        assert_eq!(figures["status"], "completed");
        let dir = out.join(format!("speed={speed}"));
        // the run is the case with the sweep's sets and its own value
        let case = fs::read_to_string(dir.join("case.toml")).expect("case.toml");
        assert!(case.contains(&format!("speed = {speed}")), "{case}");
        assert!(case.contains("cycles = 1.05"), "{case}");
        // each run keeps the checkpoint that `resume` continues from
        assert!(dir.join("checkpoint.bin").is_file(), "{dir:?}");
        // the table carries the run's own summary
        let summary = json(&dir.join("summary.json"));
        assert!(summary["mean_fx"].is_number(), "{summary}");
        assert_eq!(figures["mean_fx"], summary["mean_fx"]);
        assert_eq!(figures["mean_power"], summary["mean_power"]);
    }
    let csv = fs::read_to_string(out.join("sweep.csv")).expect("sweep.csv");
    assert_eq!(csv.lines().count(), 3, "{csv}");
    assert!(csv.lines().next().unwrap().starts_with("speed,status,"));
    for q in ["mean_fx", "mean_cx", "mean_power"] {
        let png = out.join(format!("sweep_{q}_vs_speed.png"));
        assert!(fs::metadata(&png).is_ok_and(|m| m.len() > 1000), "{png:?}");
    }
    // a sweep's run goes on to a later end from its checkpoint
    let first = out.join("speed=0.2");
    let o = run(&["resume", &path_arg(&first), "--set", "cycles=1.1"]);
    assert_success(&o, "delfin resume of a sweep's run");
    let case = fs::read_to_string(first.join("case.toml")).expect("case.toml");
    assert!(case.contains("cycles = 1.1"), "{case}");
}

#[test]
fn bad_sweeps_are_refused_before_anything_runs() {
    let dir = tempdir();
    let out = dir.path().join("never");
    let cases: [(&[&str], &str); 7] = [
        (&["--vary", "speed"], "KEY=V1,V2"),
        (&["--vary", "speed=0.2,,0.3"], "empty value"),
        (
            &["--vary", "speed=0.2", "--vary", "speed=0.3"],
            "varied twice",
        ),
        (&["--vary", "speed=0.2", "--set", "speed=0.3"], "--set"),
        (&["--vary", "nx=30,5"], "nx"),
        (&["--vary", "speed=0.2", "--jobs", "0"], "--jobs"),
        (
            &["--vary", "speed=0.2", "--checkpoint-every", "0"],
            "--checkpoint-every",
        ),
    ];
    for (extra, expect) in cases {
        let mut args = vec!["sweep", "swimmer-fixed", "--out", out.to_str().unwrap()];
        args.extend_from_slice(extra);
        let o = run(&args);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {}", stderr(&o));
        let e = stderr(&o);
        assert!(e.contains(expect), "{extra:?}: {e}");
        assert_eq!(e.trim().lines().count(), 1, "{e}");
        assert!(!out.exists(), "{extra:?} wrote {out:?}");
    }
    let o = run(&["sweep", "no-such-case", "--vary", "a=1"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("unknown case"), "{}", stderr(&o));
}

#[test]
fn the_zero_force_search_brackets_the_sign_change_of_the_cycle_mean_force() {
    // a fast body wave (T = 0.1, c_p = 10.4 L/T) gives thrust at low tow speeds
    let dir = tempdir();
    let out = dir.path().join("search");
    let mut args: Vec<String> = ["validate", "swimmer-fixed"].map(String::from).to_vec();
    args.extend(SMALL.map(String::from));
    for s in [
        "period=0.1",
        "cycles=2.05",
        "re=10000",
        "t0=0.1",
        "ramp=0.1",
        "output_interval=0.005",
        "search_low=0.5",
        "search_high=3.0",
        "search_runs=2",
    ] {
        args.extend(["--set".into(), s.into()]);
    }
    args.extend(["--out".into(), path_arg(&out), "--quiet".into()]);
    let o = run(&args);
    assert_success(&o, "delfin validate swimmer-fixed");
    let v = json(&out.join("validation.json"));
    let runs = v["runs"].as_array().expect("runs");
    assert_eq!(runs.len(), 2, "{v}");
    // the search is driven by each run's second-half mean force (here its second cycle)
    let force = |k: usize| {
        runs[k]["settled_mean_fx"]
            .as_f64()
            .expect("a measured force")
    };
    assert_eq!(runs[0]["speed"], 0.5);
    assert_eq!(runs[1]["speed"], 3.0);
    match v["zero_force_speed"].as_f64() {
        Some(z) => {
            // the ends' forces differ in sign and the estimate lies between them
            assert!(force(0) * force(1) < 0.0, "{v}");
            assert!((0.5..=3.0).contains(&z), "{z}");
            let [a, b] = [0, 1].map(|k| v["bracket_nx30"][k].as_f64().unwrap());
            assert!(a <= z && z <= b, "{a} {z} {b}");
            let over = v["zero_force_speed_over_phase_speed"].as_f64().unwrap();
            assert!((over - z * 0.1 / 1.04).abs() < 1e-12);
        }
        None => assert!(
            force(0) * force(1) > 0.0,
            "no zero reported across a sign change: {v}"
        ),
    }
    // the last cycle's figures are reported beside the searched ones
    assert_eq!(
        v["force_basis"].as_str().map(|s| s.contains("second half")),
        Some(true)
    );
    assert!(v.get("zero_force_speed_last_cycle").is_some(), "{v}");
    for r in runs {
        assert!(r["mean_fx"].is_f64(), "{r}");
    }
    assert!(out.join("search.csv").exists());
}

#[test]
fn a_zero_force_search_with_runs_too_short_to_settle_is_refused() {
    let dir = tempdir();
    let out = dir.path().join("never");
    let o = run(&[
        "validate",
        "swimmer-fixed",
        "--set",
        "cycles=1.5",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.contains("cycles") && e.contains("at least 2"), "{e}");
    assert_eq!(e.trim().lines().count(), 1, "{e}");
    assert!(!out.exists(), "wrote {out:?}");
}
