//! Command-line integration tests: run the `delfin` binary on small cases and check its exit
//! codes, messages and the files it writes.
//!

use serde_json::Value;
use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The schemes that shift particles and therefore write `shift.csv`.
const SHIFTING: [&str; 2] = ["delta-plus", "iteration3"];

/// The columns of `metrics.csv`.
const METRICS_HEADER: &str = "t,decay,decay_exact,l1,linf,p_l1,p_l1_global,ke";

fn delfin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_delfin"))
}

/// Runs `delfin` with `args` and returns its output.
fn run<S: AsRef<std::ffi::OsStr>>(args: &[S]) -> Output {
    delfin().args(args).output().expect("spawn delfin")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Asserts that `o` exited with 0 and returns its stdout.
fn assert_success(o: &Output, what: &str) -> String {
    assert!(
        o.status.success(),
        "{what}: exit {:?}\nstdout:\n{}\nstderr:\n{}",
        o.status.code(),
        stdout(o),
        stderr(o)
    );
    stdout(o)
}

fn path_arg(p: &Path) -> String {
    p.to_str().expect("UTF-8 temporary path").to_string()
}

fn tempdir() -> tempfile::TempDir {
    tempfile::tempdir().expect("temporary directory")
}

/// The scheme names `delfin schemes` prints, one a line.
fn schemes() -> Vec<String> {
    let o = run(&["schemes"]);
    let out = assert_success(&o, "delfin schemes");
    out.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .map(String::from)
        .collect()
}

/// Reads a CSV of numbers: the header line and the parsed rows. Every row must have as many
/// fields as the header and every field must parse as a finite number.
fn read_csv(path: &Path) -> (String, Vec<Vec<f64>>) {
    let text =
        fs::read_to_string(path).unwrap_or_else(|e| panic!("reading {}: {e}", path.display()));
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap_or_else(|| panic!("{} is empty", path.display()))
        .to_string();
    let columns = header.split(',').count();
    let rows: Vec<Vec<f64>> = lines
        .enumerate()
        .map(|(i, line)| {
            let row: Vec<f64> = line
                .split(',')
                .map(|field| {
                    let x: f64 = field.trim().parse().unwrap_or_else(|e| {
                        panic!(
                            "{} row {}: {field:?} is not a number: {e}",
                            path.display(),
                            i + 1
                        )
                    });
                    assert!(
                        x.is_finite(),
                        "{} row {}: {field} is not finite",
                        path.display(),
                        i + 1
                    );
                    x
                })
                .collect();
            assert_eq!(
                row.len(),
                columns,
                "{} row {}: {} fields for {} columns",
                path.display(),
                i + 1,
                row.len(),
                columns
            );
            row
        })
        .collect();
    (header, rows)
}

fn read_json(path: &Path) -> Value {
    let text =
        fs::read_to_string(path).unwrap_or_else(|e| panic!("reading {}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("parsing {}: {e}", path.display()))
}

/// Names of the files in `dir` with extension `ext`.
fn files_with_extension(dir: &Path, ext: &str) -> BTreeSet<String> {
    fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("listing {}: {e}", dir.display()))
        .map(|e| e.expect("directory entry").path())
        .filter(|p| p.extension().and_then(|x| x.to_str()) == Some(ext))
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect()
}

/// The value of attribute `name` in an XML start tag `tag` (its text up to `>`).
fn attribute<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    let len = tag[start..].find('"')?;
    Some(&tag[start..start + len])
}

/// Every `<DataSet …/>` of a `.pvd` file as (timestep, file).
fn pvd_datasets(path: &Path) -> Vec<(f64, String)> {
    let text =
        fs::read_to_string(path).unwrap_or_else(|e| panic!("reading {}: {e}", path.display()));
    text.match_indices("<DataSet")
        .map(|(at, _)| {
            let tag = &text[at..at + text[at..].find('>').expect("closed DataSet tag")];
            let t: f64 = attribute(tag, "timestep")
                .expect("timestep attribute")
                .parse()
                .expect("numeric timestep");
            let file = attribute(tag, "file").expect("file attribute").to_string();
            (t, file)
        })
        .collect()
}

/// The `Name`s of the `DataArray`s inside `<PointData>` of a `.vtu` file (the XML head
/// before any appended binary data).
fn vtu_point_data_names(path: &Path) -> BTreeSet<String> {
    let bytes = fs::read(path).unwrap_or_else(|e| panic!("reading {}: {e}", path.display()));
    let head_len = bytes
        .windows(b"<AppendedData".len())
        .position(|w| w == b"<AppendedData")
        .unwrap_or(bytes.len());
    let head = String::from_utf8_lossy(&bytes[..head_len]);
    let start = head
        .find("<PointData")
        .unwrap_or_else(|| panic!("{} has no PointData", path.display()));
    let end = head[start..]
        .find("</PointData>")
        .map(|e| start + e)
        .unwrap_or_else(|| panic!("{} has an unclosed PointData", path.display()));
    let section = &head[start..end];
    section
        .match_indices("<DataArray")
        .map(|(at, _)| {
            let tag = &section[at..at + section[at..].find('>').expect("closed DataArray tag")];
            attribute(tag, "Name").expect("Name attribute").to_string()
        })
        .collect()
}

fn assert_close(a: f64, b: f64, tol: f64, what: &str) {
    assert!(
        (a - b).abs() <= tol,
        "{what}: {a} differs from {b} by more than {tol}"
    );
}

/// Checks `metrics.csv` in `dir` and returns its rows.
fn check_metrics(dir: &Path, tf: f64) -> Vec<Vec<f64>> {
    let (header, rows) = read_csv(&dir.join("metrics.csv"));
    assert_eq!(
        header,
        METRICS_HEADER,
        "metrics.csv header in {}",
        dir.display()
    );
    assert!(
        rows.len() >= 2,
        "metrics.csv in {} has {} data rows, expected at least 2",
        dir.display(),
        rows.len()
    );
    assert_eq!(rows[0][0], 0.0, "first output time in {}", dir.display());
    assert_close(
        rows.last().unwrap()[0],
        tf,
        1e-9,
        &format!("last output time in {}", dir.display()),
    );
    for w in rows.windows(2) {
        assert!(
            w[1][0] > w[0][0],
            "output times not increasing in {}: {} then {}",
            dir.display(),
            w[0][0],
            w[1][0]
        );
    }
    rows
}

/// Checks `fluid.pvd` against the `.vtu` files in `dir` and their point data.
fn check_snapshots(dir: &Path, tf: f64) {
    let pvd = dir.join("fluid.pvd");
    assert!(pvd.is_file(), "{} missing", pvd.display());
    let datasets = pvd_datasets(&pvd);
    let vtus = files_with_extension(dir, "vtu");
    assert!(!vtus.is_empty(), "no .vtu files in {}", dir.display());
    assert_eq!(
        datasets.len(),
        vtus.len(),
        "{} lists {} DataSets but there are {} .vtu files",
        pvd.display(),
        datasets.len(),
        vtus.len()
    );
    let listed: BTreeSet<String> = datasets.iter().map(|(_, f)| f.clone()).collect();
    assert_eq!(listed, vtus, "files listed in {}", pvd.display());
    assert_eq!(
        datasets[0].0,
        0.0,
        "first snapshot time in {}",
        pvd.display()
    );
    assert_close(
        datasets.last().unwrap().0,
        tf,
        1e-9,
        &format!("last snapshot time in {}", pvd.display()),
    );
    for vtu in &vtus {
        let names = vtu_point_data_names(&dir.join(vtu));
        for expected in ["velocity", "pressure", "density", "vorticity", "id"] {
            assert!(
                names.contains(expected),
                "{vtu} in {} lacks PointData array {expected}; has {names:?}",
                dir.display()
            );
        }
    }
}

fn json_u64(v: &Value, key: &str) -> u64 {
    v.get(key)
        .and_then(Value::as_u64)
        .unwrap_or_else(|| panic!("{key} missing or not an unsigned integer in {v}"))
}

fn json_f64(v: &Value, key: &str) -> f64 {
    v.get(key)
        .and_then(Value::as_f64)
        .unwrap_or_else(|| panic!("{key} missing or not a number in {v}"))
}

fn json_str<'a>(v: &'a Value, key: &str) -> &'a str {
    v.get(key)
        .and_then(Value::as_str)
        .unwrap_or_else(|| panic!("{key} missing or not a string in {v}"))
}

#[test]
fn schemes_lists_every_scheme() {
    let list = schemes();
    assert_eq!(
        list,
        [
            "delta-plus",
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

/// Asserts that `args` is refused as bad input: exit code 2, one line on stderr starting
/// with "error:" that contains each of `mentions`, nothing on stdout, and `out` not created.
fn assert_input_error(args: &[String], out: &Path, mentions: &[&str]) {
    let o = run(args);
    let err = stderr(&o);
    assert_eq!(
        o.status.code(),
        Some(2),
        "{args:?}: expected exit code 2\nstderr:\n{err}"
    );
    let text = err.trim_end();
    assert_eq!(
        text.lines().count(),
        1,
        "{args:?}: expected a one-line error, got:\n{err}"
    );
    assert!(text.starts_with("error:"), "{args:?}: error line {text:?}");
    for m in mentions {
        assert!(
            text.contains(m),
            "{args:?}: error {text:?} does not mention {m:?}"
        );
    }
    assert!(
        stdout(&o).is_empty(),
        "{args:?}: printed on stdout: {}",
        stdout(&o)
    );
    assert!(
        !out.exists(),
        "{args:?}: {} was created although the input was refused",
        out.display()
    );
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
fn compare_unknown_scheme_error_names_the_schemes_option() {
    let tmp = tempdir();
    let out = tmp.path().join("cmp");
    assert_input_error(
        &compare_args(&["--nx", "16", "--schemes", "edac,nosuch"], &out),
        &out,
        &["--schemes"],
    );
}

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
