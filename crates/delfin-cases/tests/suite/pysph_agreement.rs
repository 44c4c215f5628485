//! The reference schemes reproduce PySPH 1.0b2's `taylor_green` example: delfin runs the same
//! case (nx = 25, unperturbed, Re = 100, PySPH's time step) and its velocity errors and kinetic
//! energy at PySPH's output times (every 100 steps) are compared with PySPH's own, stored in
//! `data/pysph/`, over the whole run to t = 2. The stored values carry 10 significant digits;
//! the measured agreement is 4e-10 relative in KE and 5e-11 in L1 for all three schemes
//! (docs/validation-taylor-green.md), so the tolerance of 1e-8 is the print precision with a
//! margin, and any change of semantics (an equation, a stage, a default) breaks it.

use delfin_cases::taylor_green::TaylorGreen;
use delfin_core::schemes::SchemeKind;
use delfin_core::Simulation;

fn reference(scheme: &str) -> Vec<Vec<f64>> {
    let path = format!(
        "{}/data/pysph/taylor_green_{scheme}_nx25.csv",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(path).unwrap();
    text.lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect()
}

/// Compares up to `t_max`; returns the largest relative KE difference and L1 difference.
fn agreement(kind: SchemeKind, t_max: f64) -> (f64, f64) {
    let case = TaylorGreen {
        nx: 25,
        ..Default::default()
    };
    let prm = case.scheme_parameters(kind);
    let fluid = case.build_fluid(&prm);
    let mut sim = Simulation::new(prm, fluid, case.domain()).unwrap();
    let rows = reference(kind.name());
    let (mut ke_diff, mut l1_diff) = (0.0f64, 0.0f64);
    for row in rows.iter().skip(1) {
        let t = row[0];
        if t > t_max {
            break;
        }
        while sim.steps() % 100 != 0 || sim.time() < t - 1e-9 {
            sim.step(f64::INFINITY).unwrap();
        }
        assert!((sim.time() - t).abs() < 1e-9, "time {} vs {t}", sim.time());
        sim.refresh_pressure();
        let m = case.metrics(&sim);
        ke_diff = ke_diff.max((m.ke - row[6]).abs() / row[6]);
        l1_diff = l1_diff.max((m.l1 - row[3]).abs());
    }
    eprintln!(
        "{}: up to t = {t_max}: max KE rel. diff {ke_diff:.3e}, max L1 diff {l1_diff:.3e}",
        kind.name()
    );
    (ke_diff, l1_diff)
}

#[test]
fn wcsph_matches_pysph() {
    let (ke, l1) = agreement(SchemeKind::Wcsph, 2.0);
    assert!(
        ke < 1e-8 && l1 < 1e-8,
        "wcsph: KE rel. diff {ke:e}, L1 diff {l1:e}"
    );
}

#[test]
fn tvf_matches_pysph() {
    let (ke, l1) = agreement(SchemeKind::Tvf, 2.0);
    assert!(
        ke < 1e-8 && l1 < 1e-8,
        "tvf: KE rel. diff {ke:e}, L1 diff {l1:e}"
    );
}

#[test]
fn edac_matches_pysph() {
    let (ke, l1) = agreement(SchemeKind::Edac, 2.0);
    assert!(
        ke < 1e-8 && l1 < 1e-8,
        "edac: KE rel. diff {ke:e}, L1 diff {l1:e}"
    );
}
