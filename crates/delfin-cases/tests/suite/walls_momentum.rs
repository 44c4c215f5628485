//! Momentum across the fluid–body interface: the loads on the bodies are minus the fluid's
//! momentum change, a free body and the fluid conserve their total momentum, and the reference
//! schemes refuse free bodies.

use crate::common;

use common::unit_box_around_disc;
use delfin_cases::numerics::geometry::disc_ghosts;
use delfin_cases::walls::hydrostatic::Hydrostatic;
use delfin_cases::Case;
use delfin_core::boundary::FreeDofs;
use delfin_core::{
    BodyState, Boundary, Domain, RigidMotion, SchemeKind, SchemeParameters, Simulation, Slip,
    ViscousTerm,
};

/// Newton's third law at the interface: over a step, the fluid's momentum change equals the
/// body force's impulse minus the loads' impulse, to round-off (symmetric pair forces, i.e.
/// without tensile-instability control).
#[test]
fn fluid_momentum_change_equals_minus_body_impulse() {
    let h = Hydrostatic {
        nx: 20,
        disc_radius: 0.15,
        ..Default::default()
    };
    let mut setup = h.setup().unwrap();
    setup.parameters.tic = false;
    let mut sim =
        Simulation::with_boundary(setup.parameters, setup.fluid, setup.boundary, setup.domain)
            .unwrap();
    for _ in 0..5 {
        let p0 = sim.fluid.linear_momentum();
        let dt = sim.step(f64::INFINITY).unwrap();
        let p1 = sim.fluid.linear_momentum();
        let mass = sim.fluid.total_mass();
        let g = -h.gravity;
        let loads: f64 = sim.boundary.bodies().iter().map(|b| b.loads.force[1]).sum();
        let loads_x: f64 = sim.boundary.bodies().iter().map(|b| b.loads.force[0]).sum();
        let scale = mass * h.gravity * dt;
        let residual_y = (p1[1] - p0[1]) - dt * (mass * g - loads);
        let residual_x = (p1[0] - p0[0]) + dt * loads_x;
        assert!(
            residual_y.abs() < 1e-10 * scale,
            "y residual {residual_y} of {scale}"
        );
        assert!(
            residual_x.abs() < 1e-10 * scale,
            "x residual {residual_x} of {scale}"
        );
    }
}

/// A free disc moving through fluid in a periodic box without gravity: the momentum of fluid
/// plus body is conserved to round-off, since the body integrates the same stage loads the
/// fluid feels, with the same weights.
#[test]
fn free_body_and_fluid_conserve_momentum() {
    // with either pair form of the viscous term: both are antisymmetric pair by pair
    for term in ViscousTerm::ALL {
        free_disc_conserves_momentum(term);
    }
}

fn free_disc_conserves_momentum(term: ViscousTerm) {
    let dx = 1.0 / 32.0;
    let mut prm = SchemeParameters::preset(SchemeKind::DeltaSph, dx, 1.0, 10.0, 0.01, 1.0);
    prm.tic = false;
    prm.viscosity.term = term;
    let (c, r) = ([0.5, 0.5], 0.15);
    let fluid = unit_box_around_disc(dx, prm.h(), c, r);
    let mut boundary = Boundary::new();
    let mass = std::f64::consts::PI * r * r;
    let mut state = BodyState::at_rest(c);
    state.velocity = [0.2, 0.1];
    state.angular_velocity = 0.5;
    boundary.add_body(
        "disc",
        RigidMotion::Free {
            mass,
            inertia: 0.5 * mass * r * r,
            dofs: FreeDofs {
                translation: [true, true],
                rotation: true,
            },
        },
        Slip::NoSlip,
        state,
        &disc_ghosts(c, r, dx, prm.h(), usize::MAX),
        fluid.len() as u64,
    );
    let domain = Domain::periodic([0.0, 0.0], [1.0, 1.0]);
    let mut sim = Simulation::with_boundary(prm, fluid, boundary, domain).unwrap();
    let total = |sim: &Simulation<2>| {
        let p = sim.fluid.linear_momentum();
        let v = sim.boundary.bodies()[0].state.velocity;
        [p[0] + mass * v[0], p[1] + mass * v[1]]
    };
    let p0 = total(&sim);
    for _ in 0..20 {
        sim.step(f64::INFINITY).unwrap();
    }
    let p1 = total(&sim);
    let v = sim.boundary.bodies()[0].state.velocity;
    // the fluid has taken up momentum from the body, and the sum is unchanged
    assert!(v[0] < 0.2 - 1e-4, "body speed {v:?}");
    for k in 0..2 {
        assert!(
            (p1[k] - p0[k]).abs() < 1e-12 * mass * 0.2,
            "{term:?}, axis {k}: {p0:?} → {p1:?}"
        );
    }
}

/// Free bodies need the δ family's stage coupling; the reference schemes refuse them.
#[test]
fn reference_schemes_refuse_free_bodies() {
    for kind in [SchemeKind::Wcsph, SchemeKind::Tvf, SchemeKind::Edac] {
        let dx = 1.0 / 16.0;
        let prm = SchemeParameters::preset(kind, dx, 1.0, 10.0, 0.01, 1.0);
        let (c, r) = ([0.5, 0.5], 0.15);
        let fluid = unit_box_around_disc(dx, prm.h(), c, r);
        let mut boundary = Boundary::new();
        boundary.add_body(
            "disc",
            RigidMotion::Free {
                mass: 1.0,
                inertia: 1.0,
                dofs: FreeDofs {
                    translation: [true, true],
                    rotation: false,
                },
            },
            Slip::NoSlip,
            BodyState::at_rest(c),
            &disc_ghosts(c, r, dx, prm.h(), usize::MAX),
            fluid.len() as u64,
        );
        let domain = Domain::periodic([0.0, 0.0], [1.0, 1.0]);
        let e = match Simulation::with_boundary(prm, fluid, boundary, domain) {
            Ok(_) => panic!("{} accepted a free body", kind.name()),
            Err(e) => e.to_string(),
        };
        assert!(
            e.contains("cannot move free bodies"),
            "{}: {e}",
            kind.name()
        );
    }
}
