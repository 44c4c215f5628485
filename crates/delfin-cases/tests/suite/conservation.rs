//! Conservation on the periodic Taylor–Green vortex: mass exactly; total linear momentum to
//! round-off for the symmetric (momentum-conserving) formulations; kinetic energy decaying at
//! the exact rate.

use delfin_cases::taylor_green::TaylorGreen;
use delfin_core::schemes::SchemeKind;
use delfin_core::{SchemeParameters, Simulation};

fn momentum_drift(prm: SchemeParameters, case: &TaylorGreen, steps: usize) -> (f64, f64) {
    let fluid = case.build_fluid(&prm);
    let mass0 = fluid.total_mass();
    let p0 = fluid.linear_momentum();
    let scale: f64 = fluid
        .mass
        .iter()
        .zip(&fluid.velocity)
        .map(|(m, u)| m * u[0].abs().max(u[1].abs()))
        .sum();
    let mut sim = Simulation::new(prm, fluid, case.domain()).unwrap();
    for _ in 0..steps {
        sim.step(f64::INFINITY).unwrap();
    }
    assert_eq!(sim.fluid.total_mass(), mass0, "mass changed");
    let p = sim.fluid.linear_momentum();
    (
        ((p[0] - p0[0]).powi(2) + (p[1] - p0[1]).powi(2)).sqrt(),
        scale,
    )
}

#[test]
fn symmetric_schemes_conserve_momentum_to_round_off() {
    let case = TaylorGreen {
        nx: 24,
        perturb: 0.3,
        ..Default::default()
    };
    let mut symmetric = vec![
        case.scheme_parameters(SchemeKind::Wcsph),
        case.scheme_parameters(SchemeKind::Tvf),
        case.scheme_parameters(SchemeKind::Iteration1),
        case.scheme_parameters(SchemeKind::Iteration2),
    ];
    let mut delta = case.scheme_parameters(SchemeKind::DeltaSph);
    delta.tic = false;
    symmetric.push(delta);
    for prm in symmetric {
        let (drift, scale) = momentum_drift(prm, &case, 40);
        // round-off: a few ulps per pair per step, far below any physical drift
        assert!(
            drift < 1e-12 * scale,
            "{} momentum drift {drift:e} (scale {scale:e})",
            prm.kind.name()
        );
    }
    // the same check does detect a non-conservative formulation: TIC switches to p_j − p_i
    // where p_i < 0, which is not antisymmetric
    let (drift, scale) = momentum_drift(case.scheme_parameters(SchemeKind::DeltaSph), &case, 40);
    assert!(
        drift > 1e-12 * scale,
        "TIC unexpectedly conserved momentum: {drift:e}"
    );
}

#[test]
fn kinetic_energy_decays_at_the_exact_rate() {
    // KE ∝ e^{2bt}; at t = 0.5 and nx = 32, δ⁺-SPH and EDAC follow it to a few per cent (the
    // 2020 report's decay figures, docs/cases.md §9.4, show both within a few per cent of the exact decay). WCSPH
    // and TVF are left out: on the unperturbed lattice they go unstable in PySPH as in delfin
    // (tests/suite/pysph_agreement.rs checks them against PySPH instead).
    let case = TaylorGreen {
        nx: 32,
        tf: 0.5,
        ..Default::default()
    };
    for kind in [SchemeKind::DeltaPlus, SchemeKind::Edac] {
        let prm = case.scheme_parameters(kind);
        let fluid = case.build_fluid(&prm);
        let ke0 = fluid.kinetic_energy();
        let mut sim = Simulation::new(prm, fluid, case.domain()).unwrap();
        sim.advance_to(case.tf, |_| {}).unwrap();
        let ratio = sim.fluid.kinetic_energy() / ke0;
        let exact = (2.0 * case.decay_rate() * case.tf).exp();
        assert!(
            (ratio / exact - 1.0).abs() < 0.05,
            "{}: KE ratio {ratio} vs exact {exact}",
            kind.name()
        );
    }
}
