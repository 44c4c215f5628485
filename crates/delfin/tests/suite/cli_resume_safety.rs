//! Command-line tests of `delfin resume` on damaged run directories (README.md, resume): every check
//! comes before anything is written, so a refused resume (exit 2) leaves every file as it was;
//! a deleted ParaView index is rebuilt from the frames on disk and a deleted `case.toml` from
//! the checkpoint's copy.

use crate::common;

use common::{path_arg, pvd_datasets, run, stderr, tempdir};
use delfin_cases::driver::checkpoint::records::{BodyRecord, Clock, RunSettings};
use delfin_io::checkpoint::Checkpoint;
use std::fs;
use std::path::Path;

/// The program string of this build's checkpoints.
fn program() -> String {
    format!("delfin {}", env!("CARGO_PKG_VERSION"))
}

/// Every file in `dir` but the lock, with its bytes, sorted by name.
fn contents(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap())
        .filter(|e| e.file_name() != ".delfin.lock")
        .map(|e| {
            let bytes = fs::read(e.path()).unwrap();
            (e.file_name().to_string_lossy().into_owned(), bytes)
        })
        .collect();
    v.sort();
    v
}

/// Copies the files of `from` into a new directory `to`.
fn copy(from: &Path, to: &Path) {
    fs::create_dir_all(to).unwrap();
    for e in fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        fs::copy(e.path(), to.join(e.file_name())).unwrap();
    }
}

/// Runs `delfin run CASE … --checkpoint-every 0.5` to `tf` into `out`; `stop` runs only to
/// the second checkpoint's time (the run is then resumable where a finished one is too).
fn checkpointed(case: &str, tf: &str, out: &Path) {
    let out = path_arg(out);
    let tf = format!("tf={tf}");
    let o = run(&[
        "run",
        case,
        "--set",
        "nx=10",
        "--set",
        &tf,
        "--checkpoint-every",
        "0.5",
        "--out",
        &out,
        "--quiet",
    ]);
    assert!(o.status.success(), "{case}: {}", stderr(&o));
}

/// Asserts that `delfin resume dir` is refused with exit 2 and a one-line error mentioning
/// `mention`, and that it changed no file.
fn refused(dir: &Path, mention: &str) {
    let before = contents(dir);
    let o = run(&["resume", &path_arg(dir), "--quiet"]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{}: {err}", dir.display());
    assert_eq!(err.trim().lines().count(), 1, "one line: {err}");
    assert!(err.contains(mention), "`{mention}` not in: {err}");
    let after = contents(dir);
    let names = |c: &[(String, Vec<u8>)]| c.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>();
    assert_eq!(
        names(&after),
        names(&before),
        "{mention}: files added or removed"
    );
    for ((name, a), (_, b)) in after.iter().zip(&before) {
        assert!(a == b, "{mention}: {name} changed by a refused resume");
    }
}

/// Rewrites the checkpoint in `dir` with `edit` applied (the checksum stays valid).
fn edit_checkpoint(dir: &Path, edit: impl FnOnce(&mut Checkpoint)) {
    let path = dir.join("checkpoint.bin");
    let mut c = Checkpoint::read(&path, &program()).unwrap();
    edit(&mut c);
    c.write(&path).unwrap();
}

#[test]
fn a_damaged_directory_or_checkpoint_is_refused_before_anything_is_written() {
    let dir = tempdir();
    let base = dir.path().join("base");
    checkpointed("cavity", "2", &base);
    let other = dir.path().join("other");
    checkpointed("poiseuille", "1", &other);
    let mut k = 0;
    let mut case = |mention: &str, damage: &dyn Fn(&Path)| {
        k += 1;
        let d = dir.path().join(format!("d{k}"));
        copy(&base, &d);
        damage(&d);
        refused(&d, mention);
    };
    case("fluid.pvd", &|d| {
        fs::write(d.join("fluid.pvd"), "garbage<<<\n").unwrap()
    });
    case("case.toml", &|d| {
        fs::copy(other.join("checkpoint.bin"), d.join("checkpoint.bin")).unwrap();
    });
    case("`re`", &|d| {
        let text = fs::read_to_string(d.join("case.toml")).unwrap();
        let edited: String = text
            .lines()
            .map(|l| {
                if l.starts_with("re ") {
                    "re = 1000.0"
                } else {
                    l
                }
            })
            .map(|l| format!("{l}\n"))
            .collect();
        fs::write(d.join("case.toml"), edited).unwrap();
    });
    case("series.csv", &|d| {
        fs::remove_file(d.join("series.csv")).unwrap()
    });
    case("fluid_00001.vtu", &|d| {
        fs::remove_file(d.join("fluid_00001.vtu")).unwrap()
    });
    case("bodies.csv", &|d| {
        let text = fs::read_to_string(d.join("bodies.csv")).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        fs::write(
            d.join("bodies.csv"),
            lines[..lines.len() - 4].join("\n") + "\n",
        )
        .unwrap();
    });
    case("checkpoint", &|d| {
        let mut bytes = fs::read(d.join("checkpoint.bin")).unwrap();
        let middle = bytes.len() / 2;
        bytes[middle] ^= 0xff;
        fs::write(d.join("checkpoint.bin"), bytes).unwrap();
    });
    // valid checksums, malformed content
    case("`clock`", &|d| {
        edit_checkpoint(d, |c| c.put_f64("clock", &[]))
    });
    case("`clock`", &|d| {
        edit_checkpoint(d, |c| c.put_typed("clock", &[0.5]))
    });
    case("NaN", &|d| {
        edit_checkpoint(d, |c| c.put_typed("clock", &clock(f64::NAN, 10)))
    });
    case("-1", &|d| {
        edit_checkpoint(d, |c| c.put_typed("clock", &clock(-1.0, 10)))
    });
    case("within the run", &|d| {
        edit_checkpoint(d, |c| c.put_typed("clock", &clock(5.0, 10)))
    });
    case("position", &|d| {
        edit_checkpoint(d, |c| {
            let mut p = c.f64s("position").unwrap().to_vec();
            p[7] = 1e300;
            c.put_f64("position", &p);
        })
    });
    case("density", &|d| {
        edit_checkpoint(d, |c| {
            let mut p = c.f64s("density").unwrap().to_vec();
            p[3] = -1.0;
            c.put_f64("density", &p);
        })
    });
    case("unequal", &|d| {
        edit_checkpoint(d, |c| {
            let p = c.f64s("mass").unwrap().to_vec();
            c.put_f64("mass", &p[1..]);
        })
    });
    case("checkpoint interval", &|d| {
        edit_checkpoint(d, |c| c.put_typed("run", &settings(Some(-1.0))))
    });
}

#[test]
fn a_deleted_index_is_rebuilt_from_the_frames_and_a_deleted_case_file_restored() {
    let dir = tempdir();
    let base = dir.path().join("base");
    checkpointed("cavity", "2", &base);
    let d = dir.path().join("d");
    copy(&base, &d);
    for f in ["fluid.pvd", "lid.pvd", "case.toml"] {
        fs::remove_file(d.join(f)).unwrap();
    }
    let o = run(&["resume", &path_arg(&d), "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
    // the resumed run ends as the uninterrupted one did, every frame and index included
    for (name, bytes) in contents(&base) {
        if name != "run.json" {
            assert!(fs::read(d.join(&name)).unwrap() == bytes, "{name} differs");
        }
    }
    let lid = pvd_datasets(&d.join("lid.pvd"));
    let mut files: Vec<&String> = lid.iter().map(|(_, f)| f).collect();
    files.dedup();
    assert_eq!(
        files.len(),
        lid.len(),
        "lid.pvd lists a frame twice: {lid:?}"
    );
}

#[test]
fn an_error_that_ends_a_run_leaves_run_json_failed_with_the_error() {
    let dir = tempdir();
    let out = dir.path().join("f");
    fs::create_dir_all(out.join("fluid_00002.vtu")).unwrap();
    let o = run(&[
        "run",
        "cavity",
        "--set",
        "nx=10",
        "--set",
        "tf=0.4",
        "--set",
        "output_interval=0.1",
        "--out",
        &path_arg(&out),
        "--quiet",
    ]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("fluid_00002.vtu"), "{err}");
    let record = common::read_json(&out.join("run.json"));
    assert_eq!(record["status"], "failed", "{record}");
    assert!(record["error"]
        .as_str()
        .unwrap()
        .contains("fluid_00002.vtu"));
}

#[test]
fn every_scheme_checkpoints_and_resumes() {
    let dir = tempdir();
    for scheme in ["wcsph", "tvf", "edac"] {
        let out = dir.path().join(scheme);
        let s = format!("scheme={scheme}");
        let o = run(&[
            "run",
            "cavity",
            "--set",
            "nx=10",
            "--set",
            "tf=0.3",
            "--set",
            &s,
            "--checkpoint-every",
            "0.1",
            "--out",
            &path_arg(&out),
            "--quiet",
        ]);
        assert!(o.status.success(), "{scheme}: {}", stderr(&o));
        let o = run(&["resume", &path_arg(&out), "--quiet"]);
        assert!(o.status.success(), "{scheme} resume: {}", stderr(&o));
        assert_eq!(
            common::read_json(&out.join("run.json"))["status"],
            "completed"
        );
    }
}

/// A checkpoint's clock at `time` after `steps` steps.
fn clock(time: f64, steps: u64) -> Clock {
    Clock { time, steps }
}

/// A checkpoint's run settings, with snapshots.
fn settings(checkpoint_every: Option<f64>) -> RunSettings {
    RunSettings {
        checkpoint_every,
        snapshots: true,
    }
}

#[test]
fn forged_checkpoints_are_refused_before_anything_is_written() {
    let dir = tempdir();
    let base = dir.path().join("base");
    checkpointed("cavity", "2", &base);
    let mut k = 0;
    let mut case = |mention: &str, forge: &dyn Fn(&mut Checkpoint)| {
        k += 1;
        let d = dir.path().join(format!("f{k}"));
        copy(&base, &d);
        edit_checkpoint(&d, forge);
        refused(&d, mention);
    };
    // a step count that would wrap (and move the re-sorts every 50 steps)
    case("step count", &|c| {
        let t: Clock = c.typed("clock").unwrap();
        c.put_typed("clock", &clock(t.time, u64::MAX));
    });
    case("id", &|c| {
        let mut ids = c.u64s("id").unwrap().to_vec();
        ids[1] = ids[0];
        c.put_u64("id", &ids);
    });
    case("checkpoint interval", &|c| {
        c.put_typed("run", &settings(Some(f64::NAN)))
    });
    // a body without its power (as the checkpoints before the power was kept)
    case("power", &|c| {
        let bodies: Vec<BodyRecord> = c.typed("bodies").unwrap();
        let json: Vec<serde_json::Value> = bodies
            .iter()
            .map(|b| {
                let mut v = serde_json::to_value(b).unwrap();
                v["loads"].as_object_mut().unwrap().remove("power");
                v
            })
            .collect();
        c.put_typed("bodies", &json);
    });
    case("`bodies`", &|c| {
        let mut bodies: Vec<BodyRecord> = c.typed("bodies").unwrap();
        bodies.pop();
        c.put_typed("bodies", &bodies);
    });
}

#[test]
fn a_checkpoint_of_the_earlier_format_is_refused_saying_why() {
    let dir = tempdir();
    let base = dir.path().join("base");
    checkpointed("cavity", "2", &base);
    // the same bytes under format version 1 (the header checksum made good)
    let path = base.join("checkpoint.bin");
    let mut bytes = fs::read(&path).unwrap();
    bytes[8..12].copy_from_slice(&1u32.to_le_bytes());
    let sum = delfin_io::checkpoint::fnv1a64(&bytes[..20]);
    bytes[20..28].copy_from_slice(&sum.to_le_bytes());
    fs::write(&path, bytes).unwrap();
    refused(&base, "format version 1");
}
