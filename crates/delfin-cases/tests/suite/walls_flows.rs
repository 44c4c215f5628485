//! Small versions of the wall flows against their references: the channel start-up flows,
//! the cavity (δ⁺-SPH and the reference schemes), the towed cylinder and its interval-averaged
//! loads, the wall shear stress of Couette flow and the torque of circular Couette flow.

use crate::common;

use common::{options, run};
use delfin_cases::numerics::geometry::{disc_ghosts, fluid_lattice};
use delfin_cases::walls::cavity::Cavity;
use delfin_cases::walls::channel::{Channel, ChannelCase, ChannelFlow};
use delfin_cases::walls::cylinder::Cylinder;
use delfin_cases::Case;
use delfin_core::{
    BodyState, Boundary, Domain, RigidMotion, SchemeKind, SchemeParameters, Simulation, Slip,
    ViscousTerm,
};

/// Start-up channel flows against the series solutions (Morris et al. 1997). Bounds: the
/// measured RMS errors at nx = 10 with a margin of ~1.5× (docs/validation.md gives the
/// convergence study).
#[test]
fn channel_flows_follow_the_series_solutions() {
    for (flow, bound) in [
        (ChannelFlow::Poiseuille, 0.05),
        (ChannelFlow::Couette, 0.02),
    ] {
        let c = Channel {
            nx: 10,
            tf: 0.3,
            ..Default::default()
        };
        let case = ChannelCase {
            flow,
            channel: c.clone(),
        };
        let f = run(&case, &options("channel", 2));
        let (rms, _) = c.errors(flow, &f.sim);
        assert!(rms < bound, "{flow:?}: RMS error {rms}");
    }
}

/// The cavity develops its primary vortex: the centre-line profiles approach Ghia's. Bound:
/// measured RMS at nx = 20, t = 10, with margin.
#[test]
fn cavity_approaches_ghia() {
    let c = Cavity {
        nx: 20,
        tf: 10.0,
        ..Default::default()
    };
    let f = run(&c, &options("cavity", 2));
    let p = c.profiles(&f.sim).unwrap();
    assert!(p.u_rms < 0.08 && p.v_rms < 0.06, "{} {}", p.u_rms, p.v_rms);
}

/// The towed cylinder feels a drag opposing its motion and no mean lift at Re = 40.
#[test]
fn towed_cylinder_feels_drag() {
    let c = Cylinder {
        nx: 6,
        tf: Some(4.0),
        length: Some(14.0),
        width: 6.0,
        ..Default::default()
    };
    let f = run(&c, &options("cylinder", 2));
    let (cd, cl) = Cylinder::coefficients(&f.sim);
    assert!(cd > 0.8 && cd < 4.0, "Cd {cd}");
    assert!(cl.abs() < 0.1, "Cl {cl}");
}

/// `bodies.csv` carries each body's mean loads over the output interval, not a sample: the
/// rows' loads times their intervals add up to the impulse of every step's loads, summed by
/// hand over the same steps (to round-off; the CSV holds shortest round-trip decimals).
#[test]
fn bodies_csv_holds_the_loads_averaged_over_each_interval() {
    let c = Cylinder {
        nx: 6,
        tf: Some(2.0),
        output_interval: 0.5,
        length: Some(12.0),
        width: 6.0,
        ..Default::default()
    };
    let o = options("interval-loads", 2);
    run(&c, &o);
    let text = std::fs::read_to_string(o.out.join("bodies.csv")).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .filter(|r: &Vec<f64>| r[1] == 1.0)
        .collect();
    assert_eq!(rows.len(), 5, "rows at t = 0, 0.5, ..., 2");
    let setup = c.setup().unwrap();
    let mut sim =
        Simulation::with_boundary(setup.parameters, setup.fluid, setup.boundary, setup.domain)
            .unwrap();
    let (mut impulse, mut samples, mut steps) = ([0.0f64; 2], Vec::new(), 0);
    while c.tf() - sim.time() > 1e-12 * c.tf() {
        let dt = sim.step(c.tf() - sim.time()).unwrap();
        let loads = sim.boundary.bodies()[1].loads;
        for (i, f) in impulse.iter_mut().zip(loads.force) {
            *i += dt * f;
        }
        samples.push(loads.force[0]);
        steps += 1;
    }
    assert!(
        steps > 3 * rows.len(),
        "{steps} steps: intervals must span several"
    );
    let mut from_csv = [0.0f64; 2];
    for w in rows.windows(2) {
        for k in 0..2 {
            from_csv[k] += (w[1][0] - w[0][0]) * w[1][8 + k];
        }
    }
    let scale = impulse[0].abs();
    for k in 0..2 {
        assert!(
            (from_csv[k] - impulse[k]).abs() < 1e-9 * scale,
            "component {k}: {} from bodies.csv, {} summed",
            from_csv[k],
            impulse[k]
        );
    }
    // and it is not the last step's sample
    assert_ne!(rows.last().unwrap()[8], *samples.last().unwrap());
}

/// The reference schemes with PySPH's wall treatments run the cavity and approach Ghia's
/// profiles as δ⁺-SPH does. Bound: δ⁺-SPH's own RMS at the same size (measured 0.079 / 0.040
/// for u / v at nx = 20, t = 5; TVF 0.072 / 0.041, EDAC 0.043 / 0.022), with a margin of 1.3.
#[test]
fn reference_schemes_with_walls_run_the_cavity() {
    for scheme in ["tvf", "edac"] {
        let c = Cavity {
            nx: 20,
            tf: 5.0,
            scheme: scheme.parse().unwrap(),
            ..Default::default()
        };
        let f = run(&c, &options(scheme, 2));
        let p = c.profiles(&f.sim).unwrap();
        assert!(
            p.u_rms < 0.1 && p.v_rms < 0.052,
            "{scheme}: {} {}",
            p.u_rms,
            p.v_rms
        );
    }
}

/// The viscous load: in steady Couette flow each plate feels the shear stress ρ ν U/L over its
/// length. Measured −2.9 %, −3.5 %, −3.8 % at nx = 10, 20, 40: the viscous operator's lattice
/// sum at h = 2Δx is 4.1 % below ∇²u (computed for Wendland C2, docs/validation.md), so the
/// bound is 5 %.
#[test]
fn couette_plates_feel_the_wall_shear_stress() {
    let c = Channel {
        nx: 10,
        tf: 1.0,
        output_interval: 0.5,
        ..Default::default()
    };
    let couette = ChannelCase {
        flow: ChannelFlow::Couette,
        channel: c.clone(),
    };
    let f = run(&couette, &options("shear", 2));
    let lx = f.sim.domain.length()[0];
    let tau = Channel::RHO0 * c.nu() * Channel::U_MAX / Channel::LENGTH;
    let bodies = f.sim.boundary.bodies();
    let (bottom, top) = (bodies[0].loads.force[0], bodies[1].loads.force[0]);
    for (name, force) in [("bottom", bottom), ("top", -top)] {
        let ratio = force / (tau * lx);
        assert!((ratio - 1.0).abs() < 0.05, "{name}: ratio {ratio}");
    }
}

/// Steady rotation about a fixed centre.
struct Spinning {
    centre: [f64; 2],
    omega: f64,
}

impl delfin_core::boundary::Kinematics<2> for Spinning {
    fn state(&self, t: f64) -> BodyState<2> {
        let mut s = BodyState::at_rest(self.centre);
        s.orientation = self.omega * t;
        s.angular_velocity = self.omega;
        s
    }
}

/// The torque: circular Couette flow between a disc of radius R1 spinning at ω and a fixed
/// ring of radius R2 gives the disc the torque `−4π μ ω R1² R2²/(R2² − R1²)` (Batchelor 1967,
/// §4.5). Measured 0.939 of it on the disc and 0.937 on the ring (R1 = 10 Δx): the viscous
/// operator's 4.1 % lattice bias plus the staircase of the lattice fluid against the ring
/// ghosts. Bound 8 %.
#[test]
fn spinning_disc_feels_the_circular_couette_torque() {
    let (disc, ring) = circular_couette_torques(ViscousTerm::Monaghan);
    assert!((disc - 1.0).abs() < 0.08, "disc torque ratio {disc}");
    // the ring takes the opposite torque
    assert!((ring + 1.0).abs() < 0.08, "ring torque ratio {ring}");
}

/// The disc's and the ring's torque over the circular-Couette value, with the viscous term
/// in the form given.
fn circular_couette_torques(term: ViscousTerm) -> (f64, f64) {
    circular_couette_torques_at(term, 1.0 / 40.0)
}

/// [`circular_couette_torques`] at the spacing `dx` (R1 = 0.25, R2 = 0.5).
fn circular_couette_torques_at(term: ViscousTerm, dx: f64) -> (f64, f64) {
    let (r1, r2, omega, nu) = (0.25, 0.5, 1.0, 0.1);
    let c = [0.0, 0.0];
    let prm = {
        let mut p = SchemeParameters::preset(
            SchemeKind::DeltaPlus,
            dx,
            1.0,
            10.0 * omega * r1,
            nu,
            omega * r1,
        );
        p.time_step.viscous_factor = 0.0625;
        p.viscosity.term = term;
        p
    };
    let layers = (prm.support() / dx).ceil() as usize;
    let fluid = fluid_lattice(
        [-r2, -r2],
        [r2, r2],
        dx,
        prm.h(),
        |_, _| 1.0,
        |x, y| {
            let r = x.hypot(y);
            r >= r1 && r < r2
        },
    )
    .expect("lattice");
    let mut ring = Vec::new();
    for k in 0..layers {
        let r = r2 + (k as f64 + 0.5) * dx;
        let n = (2.0 * std::f64::consts::PI * r / dx).round() as usize;
        for m in 0..n {
            let a = 2.0 * std::f64::consts::PI * m as f64 / n as f64;
            ring.push(delfin_core::GhostPoint {
                position: [r * a.cos(), r * a.sin()],
                normal: [-a.cos(), -a.sin()],
                volume: 2.0 * std::f64::consts::PI * r * dx / n as f64,
                smoothing_length: prm.h(),
            });
        }
    }
    let disc = disc_ghosts(c, r1, dx, prm.h(), layers);
    let mut boundary = Boundary::new();
    let n = fluid.len() as u64;
    boundary.add_body(
        "ring",
        RigidMotion::Fixed,
        Slip::NoSlip,
        BodyState::at_rest(c),
        &ring,
        n,
    );
    boundary.add_body(
        "disc",
        RigidMotion::Prescribed(Box::new(Spinning { centre: c, omega })),
        Slip::NoSlip,
        BodyState::at_rest(c),
        &disc,
        n + ring.len() as u64,
    );
    let domain = Domain {
        lower: [-1.0, -1.0],
        upper: [1.0, 1.0],
        periodic: [false, false],
    };
    let mut sim = Simulation::with_boundary(prm, fluid, boundary, domain).unwrap();
    sim.advance_to(2.0, |_| {}).unwrap();
    let torque = sim.boundary.bodies()[1].loads.torque;
    let exact = -4.0 * std::f64::consts::PI * nu * omega * r1 * r1 * r2 * r2 / (r2 * r2 - r1 * r1);
    let ring_torque = sim.boundary.bodies()[0].loads.torque;
    (torque / exact, ring_torque / exact)
}

/// Morris et al.'s viscous term (`viscous_term = "morris"`) has no lattice bias: the steady
/// Poiseuille flow at nx = 20 is within 1 % of the series (measured RMS 0.56 % against the
/// Monaghan form's 2.53 %, docs/validation.md), and the Couette plates feel the wall shear to
/// 1 % (measured 1.0019 and 1.0021 at nx = 10, against 0.971). But its pair force lies along
/// u_ij, so it is not invariant under a rigid rotation: a wall's load is μ ∂u/∂n, not the
/// traction μ (∇u + ∇uᵀ)·n, and the two differ on a turning wall. On the spinning disc of
/// circular Couette flow that is `(R1² + R2²)/(2 R2²) = 0.625` of the exact torque (measured
/// 0.623); at the fixed ring the two agree in the continuum (measured 0.895: the staircase of
/// the lattice fluid and the lever of the pair forces, taken at the fluid particles). Bounds:
/// 0.03 and 0.15 about those values.
#[test]
fn the_morris_viscous_term_removes_the_wall_flows_lattice_bias() {
    let steady = |flow, term: &str, nx| {
        let c = Channel {
            nx,
            tf: 1.0,
            output_interval: 0.5,
            viscous_term: delfin_core::ViscousTerm::parse(term).unwrap(),
            ..Default::default()
        };
        let case = ChannelCase {
            flow,
            channel: c.clone(),
        };
        let f = run(&case, &options("morris", 2));
        (c.errors(flow, &f.sim).0, f, c)
    };
    let (morris, _, _) = steady(ChannelFlow::Poiseuille, "morris", 20);
    let (monaghan, _, _) = steady(ChannelFlow::Poiseuille, "monaghan", 20);
    assert!(morris < 0.01, "Morris: Poiseuille RMS {morris}");
    assert!(monaghan > 0.02, "Monaghan: Poiseuille RMS {monaghan}");
    let (_, f, c) = steady(ChannelFlow::Couette, "morris", 10);
    let lx = f.sim.domain.length()[0];
    let tau = Channel::RHO0 * c.nu() * Channel::U_MAX / Channel::LENGTH;
    let bodies = f.sim.boundary.bodies();
    let (bottom, top) = (bodies[0].loads.force[0], -bodies[1].loads.force[0]);
    for (name, force) in [("bottom", bottom), ("top", top)] {
        let ratio = force / (tau * lx);
        assert!((ratio - 1.0).abs() < 0.01, "{name}: ratio {ratio}");
    }
    let (disc, ring) = circular_couette_torques(ViscousTerm::Morris);
    let (r1, r2) = (0.25f64, 0.5f64);
    let laplacian_traction = (r1 * r1 + r2 * r2) / (2.0 * r2 * r2);
    assert!(
        (disc - laplacian_traction).abs() < 0.03,
        "disc torque ratio {disc}, μ ∂u/∂n gives {laplacian_traction}"
    );
    assert!((ring + 1.0).abs() < 0.15, "ring torque ratio {ring}");
}

/// The corrected Monaghan form (`viscous_term = "corrected"`, docs/theory.md §4.6) has
/// neither the lattice bias nor Morris's error on turning walls: its pair force lies along
/// r_ij with a coefficient corrected per particle for the support's fourth moment. Measured:
/// Poiseuille RMS 0.59 % at nx = 20 (Monaghan 2.5 %), Couette plates 1.0060 and 1.0062 at
/// nx = 20 (Monaghan 0.965); the spinning disc 0.947 and the ring 0.948 of the exact torque at
/// R1 = 10 Δx (Monaghan 0.939, 0.937; Morris 0.623 on the disc), 0.960 at 15 Δx and 0.970 at
/// 20 Δx (`circular_couette_study`): what is left shrinks at about first order with Δx; the
/// walls (the staircase of the lattice fluid against the polar ghosts) are the likely cause,
/// not shown separately. Bounds: 1 % for the channels (the Poiseuille target of
/// docs/cases.md §3.3, applied to the plates too); 7 % for the torques, the measured 5.3 % with
/// a margin (the Monaghan test's 8 % over its 6.1 %): the validation target of 2 % is not met
/// at R1 = 10 Δx (docs/validation.md).
#[test]
fn the_corrected_viscous_term_removes_the_lattice_bias_and_turns_bodies_right() {
    let steady = |flow, nx| {
        let c = Channel {
            nx,
            tf: 1.0,
            output_interval: 0.5,
            viscous_term: ViscousTerm::Corrected,
            ..Default::default()
        };
        let case = ChannelCase {
            flow,
            channel: c.clone(),
        };
        let f = run(&case, &options("corrected", 2));
        (c.errors(flow, &f.sim).0, f, c)
    };
    let (poiseuille, _, _) = steady(ChannelFlow::Poiseuille, 20);
    let (_, f, c) = steady(ChannelFlow::Couette, 20);
    let lx = f.sim.domain.length()[0];
    let tau = Channel::RHO0 * c.nu() * Channel::U_MAX / Channel::LENGTH;
    let bodies = f.sim.boundary.bodies();
    let (bottom, top) = (bodies[0].loads.force[0], -bodies[1].loads.force[0]);
    let (disc, ring) = circular_couette_torques(ViscousTerm::Corrected);
    eprintln!(
        "corrected: Poiseuille RMS {poiseuille}, Couette plates {} {}, disc {disc}, ring {ring}",
        bottom / (tau * lx),
        top / (tau * lx)
    );
    assert!(poiseuille < 0.01, "Poiseuille RMS {poiseuille}");
    for (name, force) in [("bottom", bottom), ("top", top)] {
        let ratio = force / (tau * lx);
        assert!((ratio - 1.0).abs() < 0.01, "{name}: ratio {ratio}");
    }
    assert!((disc - 1.0).abs() < 0.07, "disc torque ratio {disc}");
    assert!((ring + 1.0).abs() < 0.07, "ring torque ratio {ring}");
}

/// The circular Couette torques of every form at R1/Δx = 10, 15 and 20, printed (a study, not
/// a check: `cargo test --release -p delfin-cases --test suite circular_couette_study --
/// --ignored --nocapture`; docs/validation.md, "The viscous term's pair form").
#[test]
#[ignore]
fn circular_couette_study() {
    let terms: Vec<ViscousTerm> = std::env::var("TERMS")
        .map(|v| {
            v.split(',')
                .map(|t| ViscousTerm::parse(t).unwrap())
                .collect()
        })
        .unwrap_or_else(|_| ViscousTerm::ALL.to_vec());
    let per_r1: Vec<f64> = std::env::var("R1_DX")
        .map(|v| v.split(',').map(|t| t.parse().unwrap()).collect())
        .unwrap_or_else(|_| vec![10.0, 15.0, 20.0]);
    for term in terms {
        for &n in &per_r1 {
            let (disc, ring) = circular_couette_torques_at(term, 0.25 / n);
            eprintln!(
                "{} R1/dx = {n}: disc {disc:.4}, ring {ring:.4}",
                term.name()
            );
        }
    }
}
