//! Command-line tests of `delfin bench`: its JSON results, and the bad input it refuses before
//! measuring.

use crate::common;

use common::*;
use serde_json::Value;

#[test]
fn bench_refuses_bad_parameters_without_writing() {
    let tmp = tempdir();
    let out = tmp.path().join("bench.json");
    let base = |extra: &[&str]| {
        let mut args: Vec<String> = ["bench", "--schemes", "edac", "--nx", "16", "--work", "1000"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        let mut i = 0;
        while i < extra.len() {
            // Replace a base option that `extra` sets.
            if let Some(at) = args.iter().position(|a| a == extra[i]) {
                args.drain(at..at + 2);
            }
            i += 2;
        }
        args.extend(extra.iter().map(|s| s.to_string()));
        args.push("--out".into());
        args.push(path_arg(&out));
        args
    };
    assert_input_error(&base(&["--threads", "0"]), &out, &["--threads"]);
    assert_input_error(&base(&["--nx", "3"]), &out, &["--nx"]);
    assert_input_error(&base(&["--work", "0"]), &out, &["--work"]);
    assert_input_error(&base(&["--schemes", "nosuch"]), &out, &["nosuch"]);
}

#[test]
fn bench_writes_json_results() {
    let tmp = tempdir();
    let out = tmp.path().join("bench.json");
    let o = run(&[
        "bench",
        "--schemes",
        "edac",
        "--nx",
        "16",
        "--threads",
        "1",
        "--work",
        "20000",
        "--out",
        &path_arg(&out),
    ]);
    assert_success(&o, "bench");
    let doc = read_json(&out);
    let results = doc
        .get("results")
        .and_then(Value::as_array)
        .unwrap_or_else(|| panic!("bench.json has no results array: {doc}"));
    assert_eq!(results.len(), 1, "bench.json results: {results:?}");
    let r = &results[0];
    assert_eq!(json_str(r, "scheme"), "edac");
    assert_eq!(json_u64(r, "nx"), 16);
    assert_eq!(json_u64(r, "threads"), 1);
    for key in [
        "particle_steps_per_second",
        "ns_per_pair_per_core",
        "neighbours_per_particle",
        "bytes_per_particle",
    ] {
        let x = json_f64(r, key);
        assert!(x.is_finite() && x > 0.0, "bench.json {key} = {x}");
    }
    // EDAC's step is one summation-density pass and one rates pass, each timed by name
    let passes = r
        .get("passes")
        .and_then(Value::as_array)
        .unwrap_or_else(|| panic!("bench.json has no passes array: {r}"));
    for name in ["density", "rates"] {
        let p = passes
            .iter()
            .find(|p| p.get("name").and_then(Value::as_str) == Some(name))
            .unwrap_or_else(|| panic!("no pass {name} in {passes:?}"));
        assert_eq!(json_f64(p, "calls_per_step"), 1.0, "{name}: {p}");
        let ns = json_f64(p, "ns_per_pair_per_core");
        assert!(ns.is_finite() && ns > 0.0, "{name}: ns per pair {ns}");
        let share = json_f64(p, "share_of_step");
        assert!(share > 0.0 && share <= 1.0, "{name}: share {share}");
    }
}

// ---- Regression tests for defects found and fixed. ----

#[test]
fn bench_checks_its_output_path_before_measuring() {
    let tmp = tempdir();
    let out = tmp.path().join("missing").join("bench.json");
    let o = run(&[
        "bench",
        "--schemes",
        "edac",
        "--nx",
        "16",
        "--threads",
        "1",
        "--work",
        "1000",
        "--out",
        &path_arg(&out),
    ]);
    // Either it creates the directory (as taylor-green does) or refuses up front as bad
    // input, before printing any measurement.
    if o.status.success() {
        assert!(out.is_file(), "bench succeeded without writing {out:?}");
    } else {
        assert_eq!(o.status.code(), Some(2), "stderr:\n{}", stderr(&o));
        assert!(
            stdout(&o).is_empty(),
            "measured before refusing: {}",
            stdout(&o)
        );
    }
}

#[test]
fn bench_measures_a_case_with_its_body_passes_and_rebuild_reasons() {
    let tmp = tempdir();
    let out = tmp.path().join("bench.json");
    // the smallest swimmer the case accepts: 30 particles per chord in a 3 × 1 tank
    let o = run(&[
        "bench",
        "--case",
        "swimmer",
        "--set",
        "length=3",
        "--set",
        "start=2",
        "--set",
        "width=1",
        "--nx",
        "30",
        "--threads",
        "1",
        "--work",
        "1",
        "--out",
        &path_arg(&out),
    ]);
    assert_success(&o, "bench --case swimmer");
    let doc = read_json(&out);
    assert_eq!(json_str(&doc, "case"), "swimmer");
    let results = doc
        .get("results")
        .and_then(Value::as_array)
        .unwrap_or_else(|| panic!("bench.json has no results array: {doc}"));
    assert_eq!(results.len(), 1, "bench.json results: {results:?}");
    let r = &results[0];
    assert_eq!(json_str(r, "case"), "swimmer");
    assert_eq!(json_str(r, "scheme"), "delta-plus");
    assert_eq!(json_u64(r, "nx"), 30);
    assert!(
        json_u64(r, "ghosts") > 0,
        "the foil has boundary particles: {r}"
    );
    // the rebuilds are split by reason, and the parts never exceed the whole
    let builds = json_u64(r, "neighbour_builds");
    let (fluid, ghosts) = (
        json_u64(r, "rebuilds_by_fluid"),
        json_u64(r, "rebuilds_by_ghosts"),
    );
    assert!(fluid + ghosts <= builds, "{fluid} + {ghosts} > {builds}");
    let passes = r
        .get("passes")
        .and_then(Value::as_array)
        .unwrap_or_else(|| panic!("bench.json has no passes array: {r}"));
    let names: Vec<&str> = passes
        .iter()
        .filter_map(|p| p.get("name").and_then(Value::as_str))
        .collect();
    // everything a free deforming body adds to a step, timed by name
    for name in [
        "body motion",
        "ghost placement",
        "separation",
        "ghost extrapolation",
        "loads",
        "body solve",
    ] {
        assert!(names.contains(&name), "no pass {name} in {names:?}");
    }
    // the shares are parts of the timed steps
    let total: f64 = passes.iter().map(|p| json_f64(p, "share_of_step")).sum();
    assert!(total > 0.0 && total <= 1.0 + 1e-9, "shares sum to {total}");
}

#[test]
fn bench_refuses_a_bad_case_without_writing() {
    let tmp = tempdir();
    let out = tmp.path().join("bench.json");
    let args = |extra: &[&str]| {
        let mut a: Vec<String> = ["bench", "--work", "1"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        a.extend(extra.iter().map(|s| s.to_string()));
        a.push("--out".into());
        a.push(path_arg(&out));
        a
    };
    assert_input_error(&args(&["--case", "nosuch"]), &out, &["nosuch", "swimmer"]);
    assert_input_error(
        &args(&["--case", "swimmer", "--set", "nx=abc"]),
        &out,
        &["nx", "integer"],
    );
    assert_input_error(
        &args(&["--case", "swimmer", "--nx", "12"]),
        &out,
        &["nx", "30"],
    );
    assert_input_error(
        &args(&["--case", "swimmer", "--set", "bogus=1"]),
        &out,
        &["bogus"],
    );
    // a scheme list belongs to the vortex's table; --set needs a case to apply to
    assert_input_error(
        &args(&["--case", "swimmer", "--schemes", "edac"]),
        &out,
        &["--case", "--schemes"],
    );
    assert_input_error(&args(&["--set", "nx=40"]), &out, &["--case"]);
}

#[test]
fn bench_measures_from_a_run_directorys_checkpoint() {
    let tmp = tempdir();
    let dir = tmp.path().join("run");
    let o = run(&[
        "--quiet",
        "run",
        "swimmer",
        "--set",
        "nx=30",
        "--set",
        "length=3",
        "--set",
        "start=2",
        "--set",
        "width=1",
        "--set",
        "cycles=0.03",
        "--checkpoint-every",
        "0.02",
        "--no-snapshots",
        "--out",
        &path_arg(&dir),
    ]);
    assert_success(&o, "the run that writes a checkpoint");
    let out = tmp.path().join("bench.json");
    let args = |from: &std::path::Path| -> Vec<String> {
        ["bench", "--threads", "1", "--work", "1", "--out"]
            .iter()
            .map(|s| s.to_string())
            .chain([path_arg(&out), "--from".into(), path_arg(from)])
            .collect()
    };
    // a directory without a checkpoint is refused before anything is measured or written
    assert_input_error(&args(tmp.path()), &out, &["--from", "checkpoint"]);
    let o = run(&args(&dir));
    assert_success(&o, "bench --from");
    let doc = read_json(&out);
    assert!(json_str(&doc, "from").ends_with("checkpoint.bin"), "{doc}");
    let r = &doc["results"][0];
    assert_eq!(json_str(r, "case"), "swimmer");
    // the measurement starts where the checkpoint stands, not at t = 0
    let t = json_f64(r, "t_start");
    assert!(t > 0.0 && t <= 0.03, "t_start = {t}");
}
