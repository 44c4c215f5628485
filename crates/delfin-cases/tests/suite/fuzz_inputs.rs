//! Generated inputs for the case-file parser and the checkpoint reader (README.md): whatever a
//! case file or a checkpoint holds, reading, validating and sizing it (and, for small accepted
//! cases, setting it up; for checkpoints, restoring a simulation from it) returns a result:
//! never a panic or an abort. Run briefly with every `cargo test`.

use delfin_cases::case::file::CaseInput;
use delfin_cases::case::guard::{check_size, Limits};
use delfin_cases::driver::DriverOptions;
use delfin_cases::registry::{self, names};
use delfin_core::Simulation;
use delfin_io::checkpoint::Checkpoint;
use proptest::prelude::*;
use std::path::Path;

/// Keys the cases know, and some they do not.
const KEYS: [&str; 24] = [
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
    "time",
    "run_settings",
    "position",
    "velocity",
    "density",
    "pressure",
    "mass",
    "smoothing_length",
    "bodies",
    "impulses",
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
        c.put_u64("steps", &steps);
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
