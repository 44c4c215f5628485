//! Fluid at rest next to walls and bodies: the hydrostatic tank (with δ-SPH, δ⁺-SPH's free
//! surface and WCSPH's dynamic boundaries), the buoyancy of a submerged disc, heavy and light
//! discs released with their added mass, and a closed body in a uniform pressure.

use crate::common;

use common::{options, run, unit_box_around_disc};
use delfin_cases::numerics::geometry::disc_ghosts;
use delfin_cases::walls::hydrostatic::Hydrostatic;
use delfin_cases::Case;
use delfin_core::{
    BodyState, Boundary, Domain, RigidMotion, SchemeKind, SchemeParameters, Simulation, Slip,
};

/// Fluid at rest stays at rest, with the hydrostatic pressure. Bounds: 1 % of ρ0 g H and of
/// √(gH), the weakly compressible model's own error level at Mach 0.1 (density varies by
/// ~1 %); measured 0.55 % and 0.28 % at nx = 20, t = 1.
#[test]
fn hydrostatic_tank_stays_at_rest() {
    let h = Hydrostatic {
        nx: 20,
        tf: 1.0,
        ..Default::default()
    };
    let f = run(&h, &options("hydrostatic", 2));
    let (p, u) = h.errors(&f.sim);
    assert!(p < 0.01, "pressure RMS {p}");
    assert!(u < 0.01, "speed {u}");
}

/// δ⁺-SPH keeps a free surface: near it the shift runs along the surface only (λ-based
/// detection, docs/theory.md §6). Without that correction, at nx = 20 and t = 2, the top
/// particles rose by 1.2 Δx and the pressure RMS was 1.3 %; with it, 0.06 Δx and 0.30 %.
/// Bounds: the 1 % of `hydrostatic_tank_stays_at_rest`, and a quarter of Δx for the rise.
#[test]
fn delta_plus_keeps_a_free_surface_at_rest() {
    let h = Hydrostatic {
        nx: 20,
        tf: 2.0,
        scheme: delfin_core::SchemeKind::DeltaPlus,
        ..Default::default()
    };
    let top = |sim: &Simulation<2>| {
        sim.fluid
            .position
            .iter()
            .map(|x| x[1])
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let setup = h.setup().unwrap();
    let start = setup
        .fluid
        .position
        .iter()
        .map(|x| x[1])
        .fold(f64::NEG_INFINITY, f64::max);
    let dx = h.depth / h.nx as f64;
    let f = run(&h, &options("free-surface", 2));
    let (p, u) = h.errors(&f.sim);
    let rise = (top(&f.sim) - start) / dx;
    assert!(p < 0.01, "pressure RMS {p}");
    assert!(u < 0.01, "speed {u}");
    assert!(rise.abs() < 0.25, "top particle moved {rise} Δx");
}

/// A fixed submerged disc feels the buoyancy ρ0 g A (Archimedes). Measured ratios at t = 2:
/// 1.04, 0.97, 0.997 at nx = 20, 30, 40 (disc radius 3, 4.5, 6 Δx). Bound 2 % at nx = 40, the
/// pressure-error level above.
#[test]
fn buoyancy_of_a_submerged_disc() {
    let h = Hydrostatic {
        nx: 40,
        tf: 1.0,
        disc_radius: 0.15,
        ..Default::default()
    };
    let f = run(&h, &options("buoyancy", 2));
    let ratio = h.buoyancy_ratio(&f.sim).unwrap();
    assert!((ratio - 1.0).abs() < 0.02, "buoyancy ratio {ratio}");
}

/// A heavy free disc released from rest accelerates at most at the unbounded added-mass value
/// g (ρ_b − ρ)/(ρ_b + ρ) (C_a = 1, Lamb 1932 §92; at this resolution the effective added mass
/// is 1.38 ρ A, which slows it, and the buoyancy 5 % short, which speeds it), and not much
/// less (measured 0.93 of it at t = 0.03).
#[test]
fn heavy_disc_sinks_with_its_added_mass() {
    let (ratio, height) = released_disc(2.0, "sinking");
    assert!(ratio > 0.8 && ratio < 1.0, "acceleration ratio {ratio}");
    assert!(height < 0.5);
}

/// The nx = 30 tank of the released-disc tests, run to t = 0.03 with one output at the end:
/// a disc of `density` (in ρ0) at its centre, free in heave or fixed.
fn disc_tank(density: f64, free: bool) -> Hydrostatic {
    Hydrostatic {
        nx: 30,
        re: 5000.0,
        tf: 0.03,
        output_interval: 0.03,
        disc_radius: 0.15,
        disc_free: free,
        disc_density: density,
        ..Default::default()
    }
}

/// A free disc of `density` (in ρ0) released at rest at the centre of the nx = 30 tank, run to
/// t = 0.03: its mean acceleration as a fraction of the unbounded added-mass value, and its
/// height at the end.
fn released_disc(density: f64, name: &str) -> (f64, f64) {
    let h = disc_tank(density, true);
    let f = run(&h, &options(name, 2));
    let disc = &f.sim.boundary.bodies()[1];
    let mean_acceleration = disc.state.velocity[1] / f.sim.time();
    (
        mean_acceleration / h.release_acceleration(),
        disc.state.centre[1],
    )
}

/// With the buoyancy that the disc held fixed feels over the same 0.03 s (β = 0.948 of
/// ρ0 g A at nx = 30, the lattice's discretisation error: 0.983 and 0.993 at nx = 40 and 60),
/// a rising and a sinking disc share one added-mass coefficient `C_a = (β − ρ_b) g / a − ρ_b`:
/// measured 1.433 (density 0.1) and 1.377 (density 2), 4 % apart. Taken with the full
/// buoyancy (β = 1), the same two runs give 1.53 and 1.21, 23 % apart: the buoyancy deficit is
/// why rising discs reach a smaller fraction of the added-mass acceleration (0.68) than
/// sinking ones (0.93). Bound: 8 %, twice the measured spread (docs/validation.md, "Light
/// bodies").
#[test]
fn rising_and_sinking_discs_share_one_added_mass() {
    let fixed = disc_tank(1.0, false);
    let o = options("held-disc", 2);
    run(&fixed, &o);
    let series = std::fs::read_to_string(o.out.join("series.csv")).unwrap();
    let last = series.lines().last().unwrap();
    let beta: f64 = last.rsplit(',').next().unwrap().parse().unwrap();
    assert!(beta > 0.9 && beta < 1.0, "buoyancy ratio {beta}");
    let coefficient = |density: f64, name: &str| {
        let (ratio, _) = released_disc(density, name);
        let a = ratio * disc_tank(density, true).release_acceleration();
        (beta - density) * fixed.gravity / a - density
    };
    let (light, heavy) = (
        coefficient(0.1, "shared-light"),
        coefficient(2.0, "shared-heavy"),
    );
    assert!(light > 1.0 && heavy > 1.0, "C_a {light} and {heavy}");
    assert!(
        (light / heavy - 1.0).abs() < 0.08,
        "C_a {light} rising, {heavy} sinking"
    );
}

/// A disc ten times lighter than the water rises, and reaches the same fraction of the
/// added-mass release acceleration as a disc of half the water's density (measured 0.68 and
/// 0.70 of g(1 − ρ_b/ρ)/(1 + ρ_b/ρ); the check allows 5 %). The light disc's own mass is about
/// a thirteenth of its inertia with the added mass, so a coupling that lost part of the added
/// mass would move it far from the heavier disc's fraction. With the ghost pressure's
/// dependence on the disc's acceleration taken from the previous stage, the light disc's run
/// stopped at step 4 (a density of 0.36 ρ0): the ghosts' share of the added mass is larger
/// than the disc's own mass, and the lag grew stage by stage. The stage solve
/// (`delfin_core::boundary`, `added_mass.rs`) removes it.
#[test]
fn a_light_disc_rises_with_its_added_mass() {
    let (light, light_height) = released_disc(0.1, "rising-light");
    let (half, half_height) = released_disc(0.5, "rising-half");
    assert!(light_height > 0.5 && half_height > 0.5);
    assert!(light > 0.5 && light < 1.0, "light disc {light}");
    assert!(
        (light / half - 1.0).abs() < 0.05,
        "light {light}, half {half}"
    );
}

/// WCSPH with dynamic boundary particles keeps a tank at rest. Its pressure error near the walls
/// is larger than with extrapolated ghosts (measured 5.9 % of ρ0 g H and 0.6 % of √(gH) at
/// nx = 20, t = 1); the bounds are 1.5× those, a regression guard.
#[test]
fn wcsph_dynamic_boundaries_hold_a_tank_at_rest() {
    let h = Hydrostatic {
        nx: 20,
        tf: 1.0,
        scheme: delfin_core::SchemeKind::Wcsph,
        ..Default::default()
    };
    let f = run(&h, &options("wcsph-tank", 2));
    let (p, u) = h.errors(&f.sim);
    assert!(p < 0.09 && u < 0.009, "pressure {p}, speed {u}");
}

/// A closed body in fluid at a uniform negative pressure feels no load, however unevenly the
/// fluid beside it is spaced: with tensile-instability control the loads remove a negative
/// surface pressure from each pair (`boundary/loads.rs`). The fluid on the disc's downstream
/// side is moved a quarter spacing towards it, as at the rear of the towed cylinder; the plain
/// pair sum of the same state (the body not marked closed) is far from zero, so the check can
/// fail. At a positive pressure the closed body keeps the plain sum, bit for bit.
#[test]
fn a_closed_body_in_a_uniform_pressure_feels_no_load() {
    let force = |closed: bool, p: f64| {
        let dx = 1.0 / 32.0;
        let prm = SchemeParameters::preset(SchemeKind::DeltaPlus, dx, 1.0, 10.0, 0.01, 1.0);
        let (c, r) = ([0.5, 0.5], 0.15);
        let mut fluid = unit_box_around_disc(dx, prm.h(), c, r);
        for x in fluid.position.iter_mut() {
            let (ox, oy) = (x[0] - c[0], x[1] - c[1]);
            let d = ox.hypot(oy);
            if ox < 0.0 && d < r + 3.0 * dx {
                x[0] -= 0.25 * dx * ox / d;
                x[1] -= 0.25 * dx * oy / d;
            }
        }
        // p (ρU² with U = 1) everywhere: ρ = ρ0 + p/c0²
        for rho in fluid.density.iter_mut() {
            *rho = 1.0 + p / 100.0;
        }
        let mut boundary = Boundary::new();
        let disc = boundary.add_body(
            "disc",
            RigidMotion::Fixed,
            Slip::NoSlip,
            BodyState::at_rest(c),
            &disc_ghosts(c, r, dx, prm.h(), usize::MAX),
            fluid.len() as u64,
        );
        boundary.set_closed(disc, closed);
        let domain = Domain::periodic([0.0, 0.0], [1.0, 1.0]);
        let mut sim = Simulation::with_boundary(prm, fluid, boundary, domain).unwrap();
        // a step short enough that the pressure stays uniform to round-off
        sim.step(1e-12).unwrap();
        let body = &sim.boundary.bodies()[0];
        assert!(
            (body.surface_pressure - p).abs() < 1e-9,
            "surface pressure {}",
            body.surface_pressure
        );
        body.loads.force
    };
    // scale: the uniform pressure times the diameter
    let scale = 1.0 * 0.3;
    let closed = force(true, -1.0);
    let plain = force(false, -1.0);
    assert!(
        closed[0].abs() < 1e-9 * scale && closed[1].abs() < 1e-9 * scale,
        "closed {closed:?}"
    );
    assert!(plain[0].abs() > 1e-2 * scale, "plain {plain:?}");
    assert_eq!(force(true, 1.0), force(false, 1.0));
}
