//! Generated inputs for the case-file parser, the checkpoint reader and the command lines of
//! `sweep` and `resume --set` (README.md): whatever a case file, a checkpoint or a command line
//! holds, reading, validating and sizing it (and, for small accepted cases, setting it up; for
//! checkpoints, restoring a simulation from it; for a sweep, planning every run; for a resume,
//! checking the new case against the checkpoint's) returns a result: never a panic or an
//! abort. Every case's keys are drawn, the swimmers' included. Run briefly with every
//! `cargo test`.

use delfin_cases::case::file::CaseInput;
use delfin_cases::case::guard::{check_size, Limits};
use delfin_cases::driver::checkpoint::records::Clock;
use delfin_cases::driver::DriverOptions;
use delfin_cases::registry::{self, names};
use delfin_cases::studies::sweep;
use delfin_core::Simulation;
use delfin_io::checkpoint::Checkpoint;
use proptest::prelude::*;
use std::path::Path;

/// Keys the cases know (the swimmers' too), and some they do not.
const KEYS: [&str; 49] = [
    "nx",
    "re",
    "tf",
    "output_interval",
    "c0",
    "scheme",
    "depth",
    "width",
    "gravity",
    "disc_radius",
    "disc_free",
    "disc_density",
    "length",
    "ramp",
    "perturb",
    "shift_factor",
    "cfl",
    "frozen_diffusion",
    "cycles",
    "lambda",
    "h_max",
    "envelope",
    "envelope_c0",
    "envelope_c1",
    "envelope_c2",
    "period",
    "t0",
    "free_sway",
    "free_yaw",
    "start",
    "picture_interval",
    "ftle_start",
    "ftle_interval",
    "tic",
    "closed",
    "fixed_volume",
    "speed",
    "search_low",
    "search_high",
    "search_tolerance",
    "search_runs",
    "h_max_",
    "viscous_term",
    "case",
    "nope",
    "nx.x",
    "\u{feff}nx",
    "",
    "re re",
];

fn value() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<i64>().prop_map(|v| v.to_string()),
        (0u64..2000).prop_map(|v| v.to_string()),
        any::<f64>().prop_map(|v| format!("{v:e}")),
        prop::sample::select(vec![
            "1e308",
            "-1e308",
            "1e-300",
            "inf",
            "-inf",
            "nan",
            "0",
            "-0.0",
            "0.5",
            "true",
            "\"delta-plus\"",
            "\"edac\"",
            "\"paper\"",
            "\"quadratic\"",
            "0.01",
            "1e-9",
            "1e9",
            "2.5",
            "\"\"\"a\nb\"\"\"",
            "[1, 2]",
            "{ a = 1 }",
            "\"x",
        ])
        .prop_map(String::from),
        "[ -~]{0,12}".prop_map(|s| format!("\"{s}\"")),
    ]
}

fn case_file() -> impl Strategy<Value = String> {
    let case = prop::sample::select(vec![
        "cavity",
        "poiseuille",
        "couette",
        "hydrostatic",
        "cylinder",
        "taylor-green",
        "swimmer",
        "swimmer-fixed",
        "x",
    ]);
    let line = (prop::sample::select(KEYS.to_vec()), value());
    (case, prop::collection::vec(line, 0..6), any::<bool>()).prop_map(|(case, lines, bom)| {
        let mut text = if bom {
            "\u{feff}".to_string()
        } else {
            String::new()
        };
        text.push_str(&format!("case = \"{case}\"\n"));
        for (k, v) in lines {
            text.push_str(&format!("{k} = {v}\n"));
        }
        text
    })
}

/// Reads, validates and sizes `text`; sets up an accepted case that is small.
fn exercise(text: &str, sets: &[String]) {
    let Ok(mut input) = CaseInput::from_text(Path::new("fuzz.toml"), text, &names()) else {
        return;
    };
    if input.apply_sets(sets).is_err() {
        return;
    }
    let Ok(case) = registry::parse(&input) else {
        return;
    };
    let _ = case.resolved();
    if check_size(case.as_ref(), Limits::default()).is_ok() && case.footprint().particles < 3e3 {
        let _ = case.setup();
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, .. ProptestConfig::default() })]

    #[test]
    fn case_files_never_panic(text in case_file()) {
        exercise(&text, &[]);
    }

    #[test]
    fn sets_never_panic(key in prop::sample::select(KEYS.to_vec()), v in value()) {
        exercise("case = \"hydrostatic\"\n", &[format!("{key}={v}")]);
        exercise("case = \"cylinder\"\n", &[format!("{key}={v}")]);
        exercise("case = \"swimmer\"\n", &[format!("{key}={v}")]);
        exercise("case = \"swimmer-fixed\"\n", &[format!("{key}={v}")]);
    }

    #[test]
    fn arbitrary_text_never_panics(text in "\\PC{0,80}") {
        exercise(&text, &[]);
    }
}

/// A small cavity's simulation and the bytes of a valid checkpoint of it.
fn cavity() -> (Box<dyn delfin_cases::Case>, Simulation<2>) {
    let mut input = CaseInput::from_preset("cavity");
    input.apply_sets(&["nx=10".to_string()]).unwrap();
    let case = registry::parse(&input).unwrap();
    let s = case.setup().unwrap();
    let sim = Simulation::with_boundary(s.parameters, s.fluid, s.boundary, s.domain).unwrap();
    (case, sim)
}

const SECTIONS: [&str; 12] = [
    "clock",
    "run",
    "position",
    "velocity",
    "density",
    "pressure",
    "mass",
    "smoothing_length",
    "bodies",
    "id",
    "scheme",
    "nothing",
];

fn values() -> impl Strategy<Value = Vec<f64>> {
    let x = prop_oneof![
        any::<f64>(),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(1e300),
        Just(-1.0),
        Just(0.0),
        -2.0..3.0f64,
    ];
    prop::collection::vec(x, 0..300)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, .. ProptestConfig::default() })]

    /// Checkpoints with valid checksums and any section replaced: restore returns a result.
    #[test]
    fn checkpoints_with_any_content_never_panic(
        section in prop::sample::select(SECTIONS.to_vec()),
        data in values(),
        steps in prop::collection::vec(any::<u64>(), 0..3),
        ids in any::<bool>(),
        flip in any::<Option<(prop::sample::Index, u8)>>(),
    ) {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("checkpoint.bin");
        let (case, sim) = cavity();
        let options = DriverOptions {
            out: dir.path().to_path_buf(),
            threads: 1,
            snapshots: false,
            checkpoint_every: Some(0.1),
            stop_at: None,
        };
        delfin_cases::driver::checkpoint::write(&path, &sim, &case.resolved(), &options).unwrap();
        let program = delfin_cases::driver::checkpoint::program();
        let mut c = Checkpoint::read(&path, &program).unwrap();
        c.put_f64(section, &data);
        if let Some(&s) = steps.first() {
            c.put_typed("clock", &Clock { time: data.first().copied().unwrap_or(0.05), steps: s });
        }
        if ids {
            c.put_u64("id", &steps);
        }
        c.write(&path).unwrap();
        if let Some((at, byte)) = flip {
            let mut bytes = std::fs::read(&path).unwrap();
            let i = at.index(bytes.len());
            bytes[i] ^= byte;
            std::fs::write(&path, bytes).unwrap();
        }
        let _ = delfin_cases::driver::checkpoint::run_settings(&path);
        let (_, mut fresh) = cavity();
        let _ = delfin_cases::driver::checkpoint::restore(&path, &mut fresh);
    }
}

/// A small case of `name` as a resolver of `--set` lists: the case with the sets applied,
/// parsed and validated, refused when it is not small enough to set up in a test.
fn small(
    name: &'static str,
    base: &'static [&'static str],
) -> impl Fn(&[String]) -> Result<Box<dyn delfin_cases::Case>, String> {
    move |sets: &[String]| {
        let mut input = CaseInput::from_preset(name);
        let mut all: Vec<String> = base.iter().map(|s| s.to_string()).collect();
        all.extend_from_slice(sets);
        input.apply_sets(&all).map_err(|e| e.to_string())?;
        let case = registry::parse(&input).map_err(|e| e.to_string())?;
        if case.footprint().particles > 4e3 {
            return Err("too large for the test".into());
        }
        Ok(case)
    }
}

/// The swimmers in their smallest tanks, and a small cavity.
const SMALL: [(&str, &[&str]); 3] = [
    (
        "swimmer",
        &["nx=30", "length=2.5", "width=1", "start=1.3", "cycles=0.05"],
    ),
    (
        "swimmer-fixed",
        &["nx=30", "length=2.5", "width=1", "start=1.5", "cycles=0.05"],
    ),
    ("cavity", &["nx=10", "tf=0.1"]),
];

/// A `--vary KEY=V1,V2,…` as a user might type it.
fn vary() -> impl Strategy<Value = String> {
    (
        prop::sample::select(KEYS.to_vec()),
        prop::collection::vec(value(), 0..4),
        prop::sample::select(vec!["=", "", "==", " = "]),
    )
        .prop_map(|(k, vs, eq)| format!("{k}{eq}{}", vs.join(",")))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, .. ProptestConfig::default() })]

    /// `delfin sweep CASE --vary … --set …`: the plan of any command line is a result, and an
    /// accepted one names a distinct directory of at most 255 bytes for every run.
    #[test]
    fn sweep_command_lines_never_panic(
        case in 0..SMALL.len(),
        varies in prop::collection::vec(vary(), 0..3),
        sets in prop::collection::vec((prop::sample::select(KEYS.to_vec()), value()), 0..3),
        jobs in 0usize..300,
    ) {
        let (name, base) = SMALL[case];
        let sets: Vec<String> = sets.iter().map(|(k, v)| format!("{k}={v}")).collect();
        let resolve = small(name, base);
        if let Ok((_, planned)) = sweep::plan(&varies, &sets, jobs.max(1), Limits::default(), &resolve) {
            let names: std::collections::BTreeSet<&str> = planned.iter().map(|p| p.name.as_str()).collect();
            prop_assert_eq!(names.len(), planned.len());
            prop_assert!(planned.iter().all(|p| p.name.len() <= sweep::MAX_NAME));
        }
    }

    /// `delfin resume DIR --set …`: whatever is set, the check against the checkpoint's case
    /// is a result, and only the end keys may pass it.
    #[test]
    fn resume_sets_never_panic(
        case in 0..2usize,
        sets in prop::collection::vec((prop::sample::select(KEYS.to_vec()), value()), 0..3),
    ) {
        let (name, base) = SMALL[case];
        let resolve = small(name, base);
        let saved = resolve(&[]).unwrap();
        let sets: Vec<String> = sets.iter().map(|(k, v)| format!("{k}={v}")).collect();
        let Ok(mut input) = CaseInput::from_text(Path::new("case.toml"), &saved.resolved(), &names()) else {
            panic!("a resolved case reads back");
        };
        if input.apply_sets(&sets).is_err() {
            return Ok(());
        }
        let Ok(extended) = registry::parse(&input) else {
            return Ok(());
        };
        if extended.footprint().particles > 4e3 {
            return Ok(());
        }
        if delfin_cases::driver::check_extension(saved.as_ref(), extended.as_ref()).is_ok() {
            let table = |c: &dyn delfin_cases::Case| -> toml::Table {
                toml::from_str(&c.resolved()).expect("a resolved case parses")
            };
            let (before, after) = (table(saved.as_ref()), table(extended.as_ref()));
            for (k, v) in &after {
                if before.get(k) != Some(v) {
                    prop_assert!(saved.end_keys().contains(&k.as_str()), "{} changed", k);
                }
            }
        }
    }
}
