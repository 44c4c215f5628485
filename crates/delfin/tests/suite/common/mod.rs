//! Helpers shared by the command-line tests: running the `delfin` binary, reading the files it
//! writes (CSV, JSON, ParaView) and checking that bad input is refused.

// Each test file uses only some of the helpers.
#![allow(dead_code)]

use serde_json::Value;
use std::collections::BTreeSet;
use std::fs;
use std::path::Path;
use std::process::{Command, Output};

/// The columns of `metrics.csv`.
pub const METRICS_HEADER: &str = "t,decay,decay_exact,l1,linf,p_l1,p_l1_global,ke";

pub fn delfin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_delfin"))
}

/// Runs `delfin` with `args` and returns its output.
pub fn run<S: AsRef<std::ffi::OsStr>>(args: &[S]) -> Output {
    delfin().args(args).output().expect("spawn delfin")
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Asserts that `o` exited with 0 and returns its stdout.
pub fn assert_success(o: &Output, what: &str) -> String {
    assert!(
        o.status.success(),
        "{what}: exit {:?}\nstdout:\n{}\nstderr:\n{}",
        o.status.code(),
        stdout(o),
        stderr(o)
    );
    stdout(o)
}

pub fn path_arg(p: &Path) -> String {
    p.to_str().expect("UTF-8 temporary path").to_string()
}

pub fn tempdir() -> tempfile::TempDir {
    tempfile::tempdir().expect("temporary directory")
}

/// The scheme names `delfin schemes` prints, one a line.
pub fn schemes() -> Vec<String> {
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
pub fn read_csv(path: &Path) -> (String, Vec<Vec<f64>>) {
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

pub fn read_json(path: &Path) -> Value {
    let text =
        fs::read_to_string(path).unwrap_or_else(|e| panic!("reading {}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("parsing {}: {e}", path.display()))
}

/// Names of the files in `dir` with extension `ext`.
pub fn files_with_extension(dir: &Path, ext: &str) -> BTreeSet<String> {
    fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("listing {}: {e}", dir.display()))
        .map(|e| e.expect("directory entry").path())
        .filter(|p| p.extension().and_then(|x| x.to_str()) == Some(ext))
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect()
}

/// The value of attribute `name` in an XML start tag `tag` (its text up to `>`).
pub fn attribute<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    let len = tag[start..].find('"')?;
    Some(&tag[start..start + len])
}

/// Every `<DataSet …/>` of a `.pvd` file as (timestep, file).
pub fn pvd_datasets(path: &Path) -> Vec<(f64, String)> {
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
pub fn vtu_point_data_names(path: &Path) -> BTreeSet<String> {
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

pub fn assert_close(a: f64, b: f64, tol: f64, what: &str) {
    assert!(
        (a - b).abs() <= tol,
        "{what}: {a} differs from {b} by more than {tol}"
    );
}

/// Checks `metrics.csv` in `dir` and returns its rows.
pub fn check_metrics(dir: &Path, tf: f64) -> Vec<Vec<f64>> {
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
pub fn check_snapshots(dir: &Path, tf: f64) {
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

pub fn json_u64(v: &Value, key: &str) -> u64 {
    v.get(key)
        .and_then(Value::as_u64)
        .unwrap_or_else(|| panic!("{key} missing or not an unsigned integer in {v}"))
}

pub fn json_f64(v: &Value, key: &str) -> f64 {
    v.get(key)
        .and_then(Value::as_f64)
        .unwrap_or_else(|| panic!("{key} missing or not a number in {v}"))
}

pub fn json_str<'a>(v: &'a Value, key: &str) -> &'a str {
    v.get(key)
        .and_then(Value::as_str)
        .unwrap_or_else(|| panic!("{key} missing or not a string in {v}"))
}

/// Asserts that `args` is refused as bad input: exit code 2, one line on stderr starting
/// with "error:" that contains each of `mentions`, nothing on stdout, and `out` not created.
pub fn assert_input_error(args: &[String], out: &Path, mentions: &[&str]) {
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

/// Every file under `dir` (its folders too, such as the swimmer's `frames/`) whose name is not
/// in `skip`, with its bytes, sorted by path.
pub fn tree(dir: &Path, skip: &[&str]) -> Vec<(String, Vec<u8>)> {
    let mut v = Vec::new();
    for e in std::fs::read_dir(dir).unwrap().map(|e| e.unwrap()) {
        let name = e.file_name().to_string_lossy().into_owned();
        if e.file_type().unwrap().is_dir() {
            let inner = tree(&e.path(), skip);
            v.extend(inner.into_iter().map(|(n, b)| (format!("{name}/{n}"), b)));
        } else if !skip.contains(&name.as_str()) {
            v.push((name, std::fs::read(e.path()).unwrap()));
        }
    }
    v.sort();
    v
}

/// The files of a run directory that its results are: all but the lock and `run.json` (which
/// holds wall-clock times).
pub fn results(dir: &Path) -> Vec<(String, Vec<u8>)> {
    tree(dir, &[".delfin.lock", "run.json"])
}

/// Asserts that two run directories hold the same result files ([`results`]) with the same
/// bytes.
pub fn same_files(a: &Path, b: &Path) {
    let (a, b) = (results(a), results(b));
    let names = |c: &[(String, Vec<u8>)]| c.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>();
    assert_eq!(names(&a), names(&b));
    for ((name, x), (_, y)) in a.iter().zip(&b) {
        assert!(x == y, "{name} differs");
    }
}
