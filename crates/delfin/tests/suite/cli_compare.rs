//! Command-line tests of `delfin compare taylor-green`: its figures and summaries, and the bad
//! input it refuses.

use crate::common;

use common::*;
use std::fs;
use std::path::Path;

/// Builds `compare taylor-green` arguments: `extra` then `--out out`.
fn compare_args(extra: &[&str], out: &Path) -> Vec<String> {
    let mut args: Vec<String> = ["compare", "taylor-green"]
        .iter()
        .chain(extra)
        .map(|s| s.to_string())
        .collect();
    args.push("--out".into());
    args.push(path_arg(out));
    args
}

#[test]
fn compare_refuses_bad_parameters_without_writing() {
    let tmp = tempdir();
    let out = tmp.path().join("cmp");
    assert_input_error(&compare_args(&["--nx", "0"], &out), &out, &["--nx"]);
    assert_input_error(
        &compare_args(&["--nx", "16", "--tf", "0"], &out),
        &out,
        &["--tf"],
    );
    assert_input_error(
        &compare_args(&["--nx", "16", "--tf", "0.05", "--threads", "0"], &out),
        &out,
        &["--threads"],
    );
    let all = schemes();
    let mut mentions: Vec<&str> = vec!["nosuch"];
    mentions.extend(all.iter().map(String::as_str));
    assert_input_error(
        &compare_args(
            &["--nx", "16", "--tf", "0.05", "--schemes", "edac,nosuch"],
            &out,
        ),
        &out,
        &mentions,
    );
    let file = tmp.path().join("FILE");
    fs::write(&file, b"x").unwrap();
    let inside_file = file.join("sub");
    assert_input_error(
        &compare_args(&["--nx", "16", "--tf", "0.05"], &inside_file),
        &inside_file,
        &["--out"],
    );
}

#[test]
fn compare_writes_figures_and_summaries() {
    let tmp = tempdir();
    let dir = tmp.path().join("cmp");
    let o = run(&[
        "compare",
        "taylor-green",
        "--nx",
        "16",
        "--tf",
        "0.05",
        "--schemes",
        "delta-plus,edac",
        "--out",
        &path_arg(&dir),
    ]);
    assert_success(&o, "compare taylor-green");
    const PNG_SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', b'\r', b'\n', 0x1a, b'\n'];
    for figure in ["decay.png", "l1.png", "linf.png", "p_l1.png", "runtime.png"] {
        let path = dir.join(figure);
        let bytes = fs::read(&path).unwrap_or_else(|e| panic!("reading {figure}: {e}"));
        assert!(
            bytes.starts_with(&PNG_SIGNATURE),
            "{figure} does not start with the PNG signature"
        );
        assert!(
            bytes.len() > 5 * 1024,
            "{figure} is only {} bytes",
            bytes.len()
        );
        assert_eq!(&bytes[12..16], b"IHDR", "{figure}: first chunk is not IHDR");
    }
    let summary = fs::read_to_string(dir.join("summary.csv")).expect("summary.csv");
    let lines: Vec<&str> = summary.lines().collect();
    assert_eq!(
        lines.len(),
        3,
        "summary.csv: expected a header and 2 rows, got\n{summary}"
    );
    assert!(
        lines[0].starts_with("scheme,"),
        "summary.csv header {:?}",
        lines[0]
    );
    let columns = lines[0].split(',').count();
    let names: Vec<&str> = lines[1..]
        .iter()
        .map(|l| {
            assert_eq!(l.split(',').count(), columns, "summary.csv row {l:?}");
            l.split(',').next().unwrap()
        })
        .collect();
    assert_eq!(names, ["delta-plus", "edac"], "summary.csv schemes");
    let md = fs::read_to_string(dir.join("summary.md")).expect("summary.md");
    assert!(
        md.contains("delta-plus") && md.contains("edac"),
        "summary.md does not name both schemes:\n{md}"
    );
    for scheme in ["delta-plus", "edac"] {
        let sub = dir.join(scheme);
        check_metrics(&sub, 0.05);
        assert_eq!(
            json_str(&read_json(&sub.join("run.json")), "status"),
            "completed",
            "{scheme} status"
        );
    }
}

#[test]
fn compare_is_the_sweep_over_scheme_with_the_same_runs() {
    let tmp = tempdir();
    let cmp = tmp.path().join("cmp");
    let swp = tmp.path().join("swp");
    let o = run(&[
        "compare",
        "taylor-green",
        "--nx",
        "16",
        "--tf",
        "0.05",
        "--perturb",
        "0.1",
        "--schemes",
        "wcsph,delta-plus",
        "--threads",
        "1",
        "--out",
        &path_arg(&cmp),
    ]);
    assert_success(&o, "compare taylor-green");
    let o = run(&[
        "sweep",
        "taylor-green",
        "--vary",
        "scheme=wcsph,delta-plus",
        "--set",
        "nx=16",
        "--set",
        "tf=0.05",
        "--set",
        "perturb=0.1",
        "--threads",
        "1",
        "--out",
        &path_arg(&swp),
    ]);
    assert_success(&o, "sweep taylor-green");
    for scheme in ["wcsph", "delta-plus"] {
        let a = fs::read(cmp.join(scheme).join("metrics.csv")).expect("compare's metrics");
        let b = fs::read(swp.join(format!("scheme={scheme}")).join("metrics.csv"))
            .expect("sweep's metrics");
        assert_eq!(a, b, "{scheme}: compare and sweep ran different runs");
    }
    // the sweep's table beside the comparison's, in the scheme order given
    let table = fs::read_to_string(cmp.join("sweep.csv")).expect("sweep.csv");
    let rows: Vec<&str> = table.lines().skip(1).collect();
    assert_eq!(rows.len(), 2, "sweep.csv:\n{table}");
    assert!(rows[0].starts_with("wcsph,") && rows[1].starts_with("delta-plus,"));
    let study = read_json(&cmp.join("study.json"));
    assert_eq!(json_str(&study, "command"), "compare taylor-green");
    assert_eq!(json_str(&study, "status"), "completed");
}

#[test]
fn compare_refuses_a_scheme_given_twice() {
    let tmp = tempdir();
    let out = tmp.path().join("cmp");
    assert_input_error(
        &compare_args(&["--nx", "16", "--schemes", "edac,edac"], &out),
        &out,
        &["--schemes", "edac", "twice"],
    );
}

// ---- Regression tests for defects found and fixed. ----

#[test]
fn compare_unknown_scheme_error_names_the_schemes_option() {
    let tmp = tempdir();
    let out = tmp.path().join("cmp");
    assert_input_error(
        &compare_args(&["--nx", "16", "--schemes", "edac,nosuch"], &out),
        &out,
        &["--schemes"],
    );
}
