//! `fixed_volume`: the lid-driven cavity keeps its fluid volume Σ m/ρ with it and drifts
//! without it, and the constraint's global sum leaves a run independent of the thread count.

use crate::common;

use common::{fluid_bits, options, run};
use delfin_cases::walls::cavity::Cavity;

/// Σ m/ρ of the fluid.
fn volume(sim: &delfin_core::Simulation<2>) -> f64 {
    let f = &sim.fluid;
    (0..f.len()).map(|i| f.mass[i] / f.density[i]).sum()
}

/// The cavity at nx = 20, Re = 100 to t = 4, with and without the constraint. Without it the
/// difference-form continuity changes the volume by parts in a thousand (docs/validation.md:
/// −2.8 % by t = 30 at nx = 50); with it the change is the RK4 stages' round-off and
/// truncation of a rate held at zero, below 1e-6.
#[test]
fn the_cavity_keeps_its_volume_only_with_the_constraint() {
    let base = Cavity {
        nx: 20,
        tf: 4.0,
        ..Default::default()
    };
    let held = Cavity {
        fixed_volume: true,
        ..base.clone()
    };
    let v0 = 1.0;
    let free = run(&base, &options("volume-free", 2));
    let kept = run(&held, &options("volume-held", 2));
    let drift = |v: f64| (v - v0) / v0;
    let (free_drift, kept_drift) = (drift(volume(&free.sim)), drift(volume(&kept.sim)));
    assert!(free_drift.abs() > 1e-4, "free drift {free_drift}");
    assert!(kept_drift.abs() < 1e-6, "held drift {kept_drift}");
}

/// The constraint's sum runs over the fluid in index order: one and two threads give the
/// same bits.
#[test]
fn the_held_volume_does_not_depend_on_the_thread_count() {
    let c = Cavity {
        nx: 16,
        tf: 1.0,
        fixed_volume: true,
        ..Default::default()
    };
    let one = run(&c, &options("volume-one", 1));
    let two = run(&c, &options("volume-two", 2));
    assert_eq!(fluid_bits(&one.sim), fluid_bits(&two.sim));
}
