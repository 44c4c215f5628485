//! The foil's shapes and boundary particles as case keys: the body-fitted boundary
//! (`boundary = "fitted"`) on all three foil cases, and the section (`naca = "00TT"`).

use crate::common;
use crate::swimmer::{small_fixed, small_free};
use delfin_cases::swimmer::fixed::SwimmerFixed;
use delfin_cases::swimmer::free::Swimmer;

/// The body-fitted boundary particles (`boundary = "fitted"`) run stable on all three foil
/// cases: a short rigid tow at 30 particles per chord (0.4 c/U, past the ramp's steepest
/// rise) keeps every fluid particle below 3 U and its drag finite and positive, and a few
/// steps of the towed and the free swimmer, whose body wave moves the fitted particles, stay
/// finite. The unknown name is refused with the key and both names.
#[test]
fn the_fitted_boundary_runs_stable_on_the_foil_and_both_swimmers() {
    use delfin_cases::case::Case;
    use delfin_cases::swimmer::geometry::BoundaryKind;
    use delfin_cases::swimmer::rigid_foil::RigidFoil;
    let foil = RigidFoil {
        nx: 30,
        tf: 0.4,
        average_from: 0.2,
        ramp: 0.2,
        width: 1.0,
        length: Some(2.5),
        start: 1.3,
        output_interval: 0.05,
        boundary: BoundaryKind::Fitted,
        ..Default::default()
    };
    let o = common::options("foil-fitted", 2);
    let f = common::run(&foil, &o);
    let fastest = f
        .sim
        .fluid
        .velocity
        .iter()
        .map(|u| u[0].hypot(u[1]))
        .fold(0.0, f64::max);
    assert!(fastest.is_finite() && fastest < 3.0, "{fastest}");
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(o.out.join("summary.json")).unwrap())
            .unwrap();
    let cd = s["cd"].as_f64().unwrap();
    assert!(cd.is_finite() && cd > 0.0, "{s}");
    let towed = SwimmerFixed {
        boundary: BoundaryKind::Fitted,
        ..small_fixed()
    };
    let f = common::run(&towed, &common::options("swimmer-fixed-fitted", 2));
    assert!(f.sim.boundary.bodies()[1].state.velocity[0] > 0.0);
    let free = Swimmer {
        boundary: BoundaryKind::Fitted,
        ..small_free()
    };
    let f = common::run(&free, &common::options("swimmer-free-fitted", 2));
    assert!(f.sim.boundary.bodies()[1].state.velocity[0].is_finite());
    assert!(f
        .sim
        .fluid
        .velocity
        .iter()
        .all(|u| u[0].is_finite() && u[1].is_finite()));
    let message = refusal("foil", &["boundary=staircase"]);
    assert!(
        message.contains("boundary") && message.contains("lattice") && message.contains("fitted"),
        "{message}"
    );
    assert!(foil.validate().is_ok());
}

/// The section of each swimmer case is a symmetric NACA four-digit name: a number is read as
/// its four digits, anything else outside 0004–0030 is refused naming the key, and a thicker
/// section makes a heavier free body (its mass is the fluid density times its area).
#[test]
fn the_naca_key_sets_the_section_and_refuses_other_names() {
    use delfin_cases::swimmer::geometry::{area, naca_thickness};
    for case in ["foil", "swimmer-fixed", "swimmer"] {
        for bad in ["naca=2412", "naca=0003", "naca=0031", "naca=\"x\""] {
            let e = refusal(case, &[bad]);
            assert!(
                e.contains("naca") && e.contains("00TT"),
                "{case} {bad}: {e}"
            );
        }
        let c = parsed(case, &["naca=12"]).unwrap_or_else(|e| panic!("{case}: {e}"));
        assert!(c.resolved().contains("naca = \"0012\""), "{case}");
    }
    assert_eq!(naca_thickness("0018"), Some(0.18));
    let thick = Swimmer {
        naca: "0018".into(),
        ..Default::default()
    };
    let mass = free_mass(&thick);
    assert!((mass - area(1.0, 0.18)).abs() < 1e-12, "mass {mass}");
}

/// The eel's section (`section = "eel"`) runs with the lattice's boundary particles, its free
/// body's mass the fluid density times its area; with the body-fitted ones it is refused,
/// naming the key.
#[test]
fn the_eel_section_sets_the_body_and_refuses_fitted_layers() {
    use delfin_cases::swimmer::geometry::Section;
    let eel = Swimmer {
        section: delfin_cases::swimmer::geometry::SectionKind::Eel,
        ..Default::default()
    };
    let mass = free_mass(&eel);
    assert!((mass - Section::Eel.area(1.0)).abs() < 1e-12, "mass {mass}");
    for case in ["foil", "swimmer-fixed", "swimmer"] {
        let e = refusal(case, &["section=eel", "boundary=fitted"]);
        assert!(e.contains("boundary") && e.contains("eel"), "{case}: {e}");
    }
}

/// The free swimmer's body mass as `case` sets it up.
fn free_mass(case: &Swimmer) -> f64 {
    let s = delfin_cases::Case::setup(case).expect("set-up");
    let b = s
        .boundary
        .bodies()
        .iter()
        .position(|b| b.name == "foil")
        .expect("a foil");
    match &s.boundary.bodies()[b].motion {
        delfin_core::RigidMotion::Free { mass, .. } => *mass,
        other => panic!("the free swimmer is {other:?}"),
    }
}

/// The preset `case` with `sets` applied and read, or the error that refused it.
fn parsed(case: &str, sets: &[&str]) -> Result<Box<dyn delfin_cases::Case>, String> {
    let mut input = delfin_cases::case::file::CaseInput::from_preset(case);
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    input.apply_sets(&sets).map_err(|e| e.to_string())?;
    delfin_cases::registry::parse(&input).map_err(|e| e.to_string())
}

/// The error that refuses the preset `case` with `sets`: where it is read, or where it is set
/// up (the checks across keys).
fn refusal(case: &str, sets: &[&str]) -> String {
    match parsed(case, sets) {
        Err(e) => e,
        Ok(c) => match c.setup() {
            Err(e) => e.to_string(),
            Ok(_) => panic!("{case} with {sets:?} accepted"),
        },
    }
}
