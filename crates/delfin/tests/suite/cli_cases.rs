//! Command-line tests of the wall cases: `presets`, `run`, `check`, `resume` and their errors.

use std::fs;
use std::path::Path;
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_delfin"))
        .args(args)
        .output()
        .expect("spawn delfin")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

fn ok(o: &Output, what: &str) -> String {
    assert!(
        o.status.success(),
        "{what}: exit {:?}\n{}\n{}",
        o.status.code(),
        text(&o.stdout),
        text(&o.stderr)
    );
    text(&o.stdout)
}

/// Asserts exit 2 with a one-line error containing every fragment.
fn input_error(o: &Output, fragments: &[&str]) {
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "stderr: {err}");
    assert_eq!(err.trim().lines().count(), 1, "one line: {err}");
    for f in fragments {
        assert!(err.contains(f), "`{f}` missing from: {err}");
    }
}

fn p(path: &Path) -> &str {
    path.to_str().unwrap()
}

#[test]
fn presets_are_listed_with_descriptions() {
    let out = ok(&run(&["presets"]), "presets");
    for name in ["cavity", "poiseuille", "couette", "hydrostatic", "cylinder"] {
        let line = out.lines().find(|l| l.starts_with(name)).expect(name);
        assert!(line.len() > name.len() + 20, "{line}");
    }
}

#[test]
fn a_run_directory_holds_case_version_bodies_and_every_particle_set() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("cavity");
    let args = [
        "run",
        "cavity",
        "--set",
        "nx=12",
        "--set",
        "tf=0.2",
        "--set",
        "output_interval=0.1",
        "--out",
        p(&out),
        "--quiet",
    ];
    ok(&run(&args), "run cavity");
    let record: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert_eq!(record["status"], "completed");
    assert_eq!(record["version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(record["bodies"], serde_json::json!(["walls", "lid"]));
    let bodies = fs::read_to_string(out.join("bodies.csv")).unwrap();
    assert_eq!(
        bodies.lines().next().unwrap(),
        "t,body,x,y,angle,u,v,omega,fx,fy,torque"
    );
    // three outputs (t = 0, 0.1, 0.2), two bodies each
    assert_eq!(bodies.lines().count(), 1 + 3 * 2);
    for f in [
        "fluid.pvd",
        "walls.pvd",
        "lid.pvd",
        "series.csv",
        "case.toml",
    ] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let case = fs::read_to_string(out.join("case.toml")).unwrap();
    assert!(
        case.starts_with("case = \"cavity\"") && case.contains("nx = 12"),
        "{case}"
    );
    // the resolved case file reproduces the run exactly
    let again = dir.path().join("again");
    let case_path = out.join("case.toml");
    ok(
        &run(&[
            "run",
            p(&case_path),
            "--out",
            p(&again),
            "--quiet",
            "--threads",
            "1",
        ]),
        "rerun",
    );
    assert_eq!(
        bodies,
        fs::read_to_string(again.join("bodies.csv")).unwrap()
    );
    assert_eq!(
        fs::read_to_string(out.join("series.csv")).unwrap(),
        fs::read_to_string(again.join("series.csv")).unwrap()
    );
}

#[test]
fn check_accepts_a_good_file_and_names_the_bad_key() {
    let dir = tempfile::tempdir().unwrap();
    let good = dir.path().join("good.toml");
    fs::write(&good, "case = \"couette\"\nnx = 20\ntf = 0.5\n").unwrap();
    let out = ok(&run(&["check", p(&good)]), "check");
    assert!(out.contains("ok") && out.contains("couette"), "{out}");

    let cases: [(&str, &[&str]); 5] = [
        (
            "case = \"cavity\"\nreynolds = 100\n",
            &["bad.toml:2:1", "reynolds", "allowed"],
        ),
        (
            "case = \"cavity\"\nnx = \"fifty\"\n",
            &["bad.toml:2:6", "nx", "integer"],
        ),
        (
            "case = \"cavity\"\nnx = 2\n",
            &["bad.toml:2:6", "nx", "10 to 1000"],
        ),
        ("case = \"cavty\"\n", &["bad.toml:1:8", "cavty", "cavity"]),
        ("nx = 20\n", &["bad.toml", "case"]),
    ];
    for (content, fragments) in cases {
        let bad = dir.path().join("bad.toml");
        fs::write(&bad, content).unwrap();
        input_error(&run(&["check", p(&bad)]), fragments);
    }
    input_error(
        &run(&["check", p(&dir.path().join("missing.toml"))]),
        &["missing.toml", "cannot read"],
    );
    input_error(
        &run(&["check", p(&good), "--set", "re=high"]),
        &["--set re", "re"],
    );
}

/// The swimmer's envelope keys: an unknown envelope, coefficients without `quadratic`, and a
/// shape whose tail value is 0 (it cannot be scaled to h_max) are refused with the field named.
#[test]
fn the_swimmer_envelope_keys_are_checked() {
    for case in ["swimmer", "swimmer-fixed"] {
        let out = ok(
            &run(&[
                "check",
                case,
                "--set",
                "envelope=quadratic",
                "--set",
                "envelope_c0=0.03125",
                "--set",
                "envelope_c1=1",
                "--set",
                "envelope_c2=0",
                "--set",
                "h_max=0.125",
            ]),
            "check quadratic",
        );
        assert!(out.contains("ok"), "{out}");
        let bad: [(&[&str], &[&str]); 3] = [
            (
                &["envelope=eel"],
                &["envelope", "eel", "paper", "quadratic"],
            ),
            (&["envelope_c0=0.1"], &["envelope", "quadratic"]),
            (
                &["envelope=quadratic", "envelope_c1=-1", "envelope_c2=1"],
                &["envelope_c2", "not 0"],
            ),
        ];
        for (sets, fragments) in bad {
            let mut args = vec!["check", case];
            for s in sets {
                args.extend(["--set", s]);
            }
            input_error(&run(&args), fragments);
        }
    }
}

/// The free swimmer's optional `cfl` (the time-step factor) is taken up to the preset's 1.5
/// and refused above it or as text.
#[test]
fn the_swimmer_cfl_key_is_checked() {
    let out = ok(
        &run(&["check", "swimmer", "--set", "cfl=0.75"]),
        "check cfl",
    );
    assert!(out.contains("ok"), "{out}");
    input_error(
        &run(&["check", "swimmer", "--set", "cfl=2"]),
        &["cfl", "0.001 to 1.5"],
    );
    input_error(
        &run(&["check", "swimmer", "--set", "cfl=fast"]),
        &["cfl", "float"],
    );
}

#[test]
fn bad_input_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("never");
    input_error(
        &run(&["run", "cavity", "--set", "nx=5", "--out", p(&out)]),
        &["nx", "10 to 1000"],
    );
    input_error(
        &run(&["run", "cavity", "--set", "nx"]),
        &["--set nx", "key=value"],
    );
    input_error(
        &run(&["run", "tank", "--out", p(&out)]),
        &["unknown case `tank`", "cavity"],
    );
    input_error(
        &run(&["run", "cylinder", "--set", "scheme=sph", "--out", p(&out)]),
        &["scheme", "delta-plus"],
    );
    assert!(!out.exists());
}

#[test]
fn resume_continues_from_the_latest_checkpoint() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let args = [
        "run",
        "hydrostatic",
        "--set",
        "nx=12",
        "--set",
        "tf=0.1",
        "--set",
        "output_interval=0.02",
        "--set",
        "disc_radius=0.2",
        "--set",
        "disc_free=true",
        "--set",
        "disc_density=2",
        "--checkpoint-every",
        "0.03",
        "--out",
        p(&out),
        "--quiet",
    ];
    ok(&run(&args), "run with checkpoints");
    let bodies = fs::read_to_string(out.join("bodies.csv")).unwrap();
    let series = fs::read_to_string(out.join("series.csv")).unwrap();
    // resuming a finished run replays from its last checkpoint to the end: same files, bit for bit
    ok(
        &run(&["resume", p(&out), "--quiet", "--threads", "1"]),
        "resume",
    );
    assert_eq!(bodies, fs::read_to_string(out.join("bodies.csv")).unwrap());
    assert_eq!(series, fs::read_to_string(out.join("series.csv")).unwrap());

    let empty = dir.path().join("empty");
    fs::create_dir_all(&empty).unwrap();
    input_error(&run(&["resume", p(&empty)]), &["no checkpoint"]);
    // a damaged checkpoint is refused (exit 2, as a missing one) with a message naming it
    let ck = out.join("checkpoint.bin");
    let mut bytes = fs::read(&ck).unwrap();
    let k = bytes.len() / 2;
    bytes[k] ^= 0xff;
    fs::write(&ck, bytes).unwrap();
    let o = run(&["resume", p(&out)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("checksum"), "{}", text(&o.stderr));
}

#[test]
fn validate_writes_tables_figures_and_a_flat_validation_json() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("val");
    let args = [
        "validate",
        "couette",
        "--nx",
        "10,12",
        "--set",
        "tf=0.05",
        "--set",
        "output_interval=0.01",
        "--out",
        p(&out),
        "--quiet",
    ];
    ok(&run(&args), "validate couette");
    for f in [
        "summary.md",
        "summary.csv",
        "error.png",
        "profile.png",
        "validation.json",
    ] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let v: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("validation.json")).unwrap()).unwrap();
    let obj = v.as_object().unwrap();
    for key in [
        "u_rms_error_final",
        "u_rms_error_final_nx10",
        "u_rms_error_final_nx12",
        "nu",
        "length",
        "u_max",
    ] {
        assert!(obj.contains_key(key), "{key} missing from {v}");
    }
    assert!(obj.values().all(|x| !x.is_object()), "flat: {v}");
    input_error(
        &run(&["validate", "couette", "--nx", "3"]),
        &["nx", "10 to 400"],
    );
}

#[test]
fn the_rigid_foils_study_reports_its_drag_against_the_dns() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("foil");
    // two coarse, short runs in a short tank: the study's files and figures, not its values
    let args = [
        "validate",
        "foil",
        "--nx",
        "30,32",
        "--set",
        "tf=0.3",
        "--set",
        "average_from=0.1",
        "--set",
        "length=2.5",
        "--set",
        "width=1",
        "--out",
        p(&out),
        "--quiet",
    ];
    ok(&run(&args), "validate foil");
    for f in [
        "summary.md",
        "summary.csv",
        "cd.png",
        "orders.md",
        "validation.json",
    ] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let v: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("validation.json")).unwrap()).unwrap();
    let get = |k: &str| {
        v[k].as_f64()
            .unwrap_or_else(|| panic!("{k} missing from {v}"))
    };
    assert_eq!(get("cd_reference"), 0.1212);
    for n in [30, 32] {
        let cd = get(&format!("cd_nx{n}"));
        // a towed body feels drag: the mean stream-wise force opposes the tow
        assert!(cd > 0.0, "nx = {n}: Cd = {cd}");
        let e = get(&format!("cd_relative_error_nx{n}"));
        assert!((e - (cd / 0.1212 - 1.0)).abs() < 1e-12, "nx = {n}");
        // the member's own summary says the same
        let s: serde_json::Value = serde_json::from_str(
            &fs::read_to_string(out.join(format!("nx{n}")).join("summary.json")).unwrap(),
        )
        .unwrap();
        assert_eq!(s["cd"].as_f64(), Some(cd), "nx = {n}");
    }
    input_error(
        &run(&["check", "foil", "--set", "average_from=5"]),
        &["average_from", "below tf"],
    );
    input_error(
        &run(&["check", "foil", "--set", "viscous_term=laplace"]),
        &["viscous_term", "monaghan, morris"],
    );
}
