//! The vector paths of the pair loops (`DELFIN_LANES`): every path this CPU runs writes the same
//! files, to the byte, for a Taylor–Green vortex, a cavity and a short free swimmer; an unknown
//! path is refused before anything runs.

use crate::common;

use common::*;
use delfin_core::wide::Path as Lanes;
use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

/// Every file under `dir` but `run.json` (wall time, the path's name) and the lock, by
/// relative name.
fn files(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in fs::read_dir(&d).expect("read run directory") {
            let p = e.expect("entry").path();
            if p.is_dir() {
                stack.push(p);
            } else if p
                .file_name()
                .is_some_and(|n| n != "run.json" && n != ".delfin.lock")
            {
                let rel = p.strip_prefix(dir).expect("inside").to_path_buf();
                out.insert(rel, fs::read(&p).expect("read file"));
            }
        }
    }
    out
}

/// Runs `args` into a new directory of `tmp` on `path` and returns its files.
fn run_on(path: Lanes, args: &[&str], tmp: &Path, name: &str) -> BTreeMap<PathBuf, Vec<u8>> {
    let out = tmp.join(format!("{name}-{}", path.name()));
    let o = delfin()
        .args(args)
        .args(["--threads", "2", "--quiet", "--out", &path_arg(&out)])
        .env("DELFIN_LANES", path.name())
        .output()
        .expect("spawn delfin");
    assert_success(&o, &format!("{name} on {}", path.name()));
    let record: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("run.json")).expect("run.json"))
            .expect("run.json parses");
    assert_eq!(
        record["vector_path"],
        path.name(),
        "{name}: run.json names the path"
    );
    files(&out)
}

#[test]
fn every_vector_path_writes_the_same_bytes() {
    let tmp = tempdir();
    let cases: [(&str, &[&str]); 3] = [
        (
            "taylor-green",
            &[
                "taylor-green",
                "--nx",
                "20",
                "--tf",
                "0.2",
                "--perturb",
                "0.2",
            ],
        ),
        (
            "cavity",
            &["run", "cavity", "--set", "nx=16", "--set", "tf=0.5"],
        ),
        (
            "swimmer",
            &[
                "run",
                "swimmer",
                "--set",
                "nx=30",
                "--set",
                "length=3",
                "--set",
                "width=1",
                "--set",
                "cycles=0.1",
                "--set",
                "start=1.3",
            ],
        ),
    ];
    let paths: Vec<Lanes> = Lanes::ALL.into_iter().filter(|p| p.available()).collect();
    assert!(
        paths.len() >= 2,
        "at least the portable and one vector path"
    );
    for (name, args) in cases {
        let reference = run_on(Lanes::Portable, args, tmp.path(), name);
        assert!(reference.len() > 3, "{name} wrote its files");
        for &path in &paths[1..] {
            let got = run_on(path, args, tmp.path(), name);
            assert_eq!(
                got.keys().collect::<Vec<_>>(),
                reference.keys().collect::<Vec<_>>(),
                "{name}: the same files on {}",
                path.name()
            );
            for (file, bytes) in &reference {
                assert!(
                    got[file] == *bytes,
                    "{name}: {} differs between portable and {}",
                    file.display(),
                    path.name()
                );
            }
        }
    }
}

#[test]
fn an_unknown_vector_path_is_refused() {
    let tmp = tempdir();
    let out = tmp.path().join("tg");
    let o = delfin()
        .args(["taylor-green", "--nx", "16", "--tf", "0.01", "--out"])
        .arg(&out)
        .env("DELFIN_LANES", "avx1024")
        .output()
        .expect("spawn delfin");
    assert_eq!(o.status.code(), Some(2), "bad input exits with 2");
    let err = stderr(&o);
    assert!(
        err.contains("DELFIN_LANES") && err.contains("portable"),
        "names the variable and what is allowed: {err}"
    );
    assert_eq!(err.trim().lines().count(), 1, "one line: {err}");
    assert!(!out.exists(), "nothing written");
}
