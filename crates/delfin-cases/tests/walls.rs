//! Walls, bodies and forces: small versions of the wall cases, conservation across the
//! fluid–body interface, rigid-body coupling, thread independence and exact restart.

use delfin_cases::run::Silent;
use delfin_cases::walls::cavity::Cavity;
use delfin_cases::walls::channel::{Channel, ChannelFlow};
use delfin_cases::walls::cylinder::Cylinder;
use delfin_cases::walls::driver::DriverOptions;
use delfin_cases::walls::geometry::{disc_ghosts, fluid_lattice};
use delfin_cases::walls::hydrostatic::Hydrostatic;
use delfin_cases::walls::presets::Preset;
use delfin_core::boundary::FreeDofs;
use delfin_core::{
    BodyState, Boundary, Domain, RigidMotion, SchemeKind, SchemeParameters, Simulation, Slip,
};
use std::path::PathBuf;

fn out_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("delfin-walls-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn options(name: &str, threads: usize) -> DriverOptions {
    DriverOptions {
        out: out_dir(name),
        threads,
        snapshots: false,
        checkpoint_every: None,
        stop_at: None,
    }
}

/// Fluid at rest on the lattice filling the unit box, outside the disc of centre `c`, radius `r`.
fn unit_box_around_disc(dx: f64, h: f64, c: [f64; 2], r: f64) -> delfin_core::ParticleSet<2> {
    fluid_lattice(
        [0.0, 0.0],
        [1.0, 1.0],
        dx,
        h,
        |_, _| 1.0,
        |x, y| (x - c[0]).hypot(y - c[1]) >= r,
    )
}

fn run(preset: &Preset, o: &DriverOptions) -> delfin_cases::walls::driver::Finished {
    let f = preset.run(o, false, &mut Silent).expect("run");
    assert!(f.failure.is_none(), "{:?}", f.failure);
    f
}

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
    let f = run(&Preset::Hydrostatic(h.clone()), &options("hydrostatic", 2));
    let (p, u) = h.errors(&f.sim);
    assert!(p < 0.01, "pressure RMS {p}");
    assert!(u < 0.01, "speed {u}");
}

/// δ⁺-SPH keeps a free surface: near it the shift runs along the surface only (λ-based
/// detection, equations.md §2). Without that correction, at nx = 20 and t = 2, the top
/// particles rose by 1.2 Δx and the pressure RMS was 1.3 %; with it, 0.06 Δx and 0.30 %.
/// Bounds: the 1 % of `hydrostatic_tank_stays_at_rest`, and a quarter of Δx for the rise.
#[test]
fn delta_plus_keeps_a_free_surface_at_rest() {
    let h = Hydrostatic {
        nx: 20,
        tf: 2.0,
        scheme: "delta-plus".into(),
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
    let f = run(&Preset::Hydrostatic(h.clone()), &options("free-surface", 2));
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
    let f = run(&Preset::Hydrostatic(h.clone()), &options("buoyancy", 2));
    let ratio = h.buoyancy_ratio(&f.sim).unwrap();
    assert!((ratio - 1.0).abs() < 0.02, "buoyancy ratio {ratio}");
}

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
    let dx = 1.0 / 32.0;
    let mut prm = SchemeParameters::preset(SchemeKind::DeltaSph, dx, 1.0, 10.0, 0.01, 1.0);
    prm.tic = false;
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
            "axis {k}: {p0:?} → {p1:?}"
        );
    }
}

/// A heavy free disc released from rest accelerates at most at the unbounded added-mass value
/// g (ρ_b − ρ)/(ρ_b + ρ) (C_a = 1, Lamb 1932 §92; the tank's confinement adds mass and the
/// viscosity drag, both slowing it), and not much less (measured 0.93 of it at t = 0.03).
#[test]
fn heavy_disc_sinks_with_its_added_mass() {
    let h = Hydrostatic {
        nx: 30,
        re: 5000.0,
        tf: 0.03,
        output_interval: 0.03,
        disc_radius: 0.15,
        disc_free: true,
        disc_density: 2.0,
        ..Default::default()
    };
    let f = run(&Preset::Hydrostatic(h.clone()), &options("sinking", 2));
    let disc = &f.sim.boundary.bodies()[1];
    let mean_acceleration = disc.state.velocity[1] / f.sim.time();
    let ratio = mean_acceleration / h.release_acceleration();
    assert!(ratio > 0.8 && ratio < 1.0, "acceleration ratio {ratio}");
    assert!(disc.state.centre[1] < 0.5);
}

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
        let preset = match flow {
            ChannelFlow::Poiseuille => Preset::Poiseuille(c.clone()),
            ChannelFlow::Couette => Preset::Couette(c.clone()),
        };
        let f = run(&preset, &options("channel", 2));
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
    let f = run(&Preset::Cavity(c.clone()), &options("cavity", 2));
    let p = c.profiles(&f.sim).unwrap();
    assert!(p.u_rms < 0.08 && p.v_rms < 0.06, "{} {}", p.u_rms, p.v_rms);
}

/// The towed cylinder feels a drag opposing its motion and no mean lift at Re = 40.
#[test]
fn towed_cylinder_feels_drag() {
    let c = Cylinder {
        nx: 6,
        tf: 4.0,
        length: 14.0,
        width: 6.0,
        ..Default::default()
    };
    let f = run(&Preset::Cylinder(c.clone()), &options("cylinder", 2));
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
        tf: 2.0,
        output_interval: 0.5,
        length: 12.0,
        width: 6.0,
        ..Default::default()
    };
    let o = options("interval-loads", 2);
    run(&Preset::Cylinder(c.clone()), &o);
    let text = std::fs::read_to_string(o.out.join("bodies.csv")).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .filter(|r: &Vec<f64>| r[1] == 1.0)
        .collect();
    assert_eq!(rows.len(), 5, "rows at t = 0, 0.5, ..., 2");
    let setup = Preset::Cylinder(c.clone()).setup().unwrap();
    let mut sim =
        Simulation::with_boundary(setup.parameters, setup.fluid, setup.boundary, setup.domain)
            .unwrap();
    let (mut impulse, mut samples, mut steps) = ([0.0f64; 2], Vec::new(), 0);
    while c.tf - sim.time() > 1e-12 * c.tf {
        let dt = sim.step(c.tf - sim.time()).unwrap();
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

fn fluid_bits(sim: &Simulation<2>) -> Vec<u64> {
    let f = &sim.fluid;
    let mut v: Vec<u64> = Vec::new();
    for i in 0..f.len() {
        v.extend(f.position[i].iter().map(|x| x.to_bits()));
        v.extend(f.velocity[i].iter().map(|x| x.to_bits()));
        v.push(f.density[i].to_bits());
        v.push(f.id[i]);
    }
    for b in sim.boundary.bodies() {
        v.extend(b.state.centre.iter().map(|x| x.to_bits()));
        v.extend(b.state.velocity.iter().map(|x| x.to_bits()));
        v.extend(b.loads.force.iter().map(|x| x.to_bits()));
        v.extend(b.impulse.force.iter().map(|x| x.to_bits()));
        v.push(b.impulse_duration.to_bits());
    }
    v
}

#[test]
fn wall_runs_do_not_depend_on_the_thread_count() {
    let h = Preset::Hydrostatic(Hydrostatic {
        nx: 16,
        tf: 0.1,
        disc_radius: 0.15,
        disc_free: true,
        disc_density: 1.5,
        ..Default::default()
    });
    let a = run(&h, &options("threads1", 1));
    let b = run(&h, &options("threads2", 2));
    assert_eq!(fluid_bits(&a.sim), fluid_bits(&b.sim));
}

/// A run stopped after a checkpoint and resumed ends bitwise identical to one that ran
/// through, fluid, bodies and time series alike, for a fixed-wall case and for a free body.
#[test]
fn resumed_runs_are_bitwise_identical() {
    let cases = [
        (
            Preset::Cavity(Cavity {
                nx: 16,
                tf: 0.6,
                output_interval: 0.1,
                ..Default::default()
            }),
            0.2,
            0.45,
        ),
        (
            Preset::Hydrostatic(Hydrostatic {
                nx: 16,
                tf: 0.2,
                output_interval: 0.02,
                disc_radius: 0.15,
                disc_free: true,
                disc_density: 2.0,
                ..Default::default()
            }),
            0.05,
            0.13,
        ),
    ];
    for (preset, every, stop) in cases {
        let mut through = options("through", 2);
        through.checkpoint_every = Some(every);
        through.snapshots = true;
        let a = run(&preset, &through);
        let mut stopped = options("stopped", 2);
        stopped.checkpoint_every = Some(every);
        stopped.snapshots = true;
        stopped.stop_at = Some(stop);
        let s = run(&preset, &stopped);
        assert!(s.sim.time() < preset_tf(&preset));
        let mut resumed = stopped.clone();
        resumed.stop_at = None;
        let b = preset.run(&resumed, true, &mut Silent).expect("resume");
        assert_eq!(fluid_bits(&a.sim), fluid_bits(&b.sim), "{}", preset.name());
        for file in ["bodies.csv", "series.csv", "fluid.pvd"] {
            let x = std::fs::read_to_string(through.out.join(file)).unwrap();
            let y = std::fs::read_to_string(stopped.out.join(file)).unwrap();
            assert_eq!(x, y, "{} {file}", preset.name());
        }
    }
}

fn preset_tf(p: &Preset) -> f64 {
    match p {
        Preset::Cavity(c) => c.tf,
        Preset::Hydrostatic(h) => h.tf,
        _ => unreachable!(),
    }
}

/// A checkpoint written by another version is refused, with both versions named.
#[test]
fn checkpoint_from_another_version_is_refused() {
    let dir = out_dir("version");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(delfin_cases::checkpoint::FILE);
    let mut c = delfin_io::checkpoint::Checkpoint::new("delfin 0.0.1");
    c.put_f64("time", &[0.5]);
    c.write(&path).unwrap();
    let setup = Preset::Cavity(Cavity {
        nx: 12,
        ..Default::default()
    })
    .setup()
    .unwrap();
    let mut sim =
        Simulation::with_boundary(setup.parameters, setup.fluid, setup.boundary, setup.domain)
            .unwrap();
    let e = delfin_cases::checkpoint::restore(&path, &mut sim)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("delfin 0.0.1") && e.contains("incompatible"),
        "{e}"
    );
    assert!(e.contains(&delfin_cases::checkpoint::program()), "{e}");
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
            scheme: scheme.into(),
            ..Default::default()
        };
        let f = run(&Preset::Cavity(c.clone()), &options(scheme, 2));
        let p = c.profiles(&f.sim).unwrap();
        assert!(
            p.u_rms < 0.1 && p.v_rms < 0.052,
            "{scheme}: {} {}",
            p.u_rms,
            p.v_rms
        );
    }
}

/// WCSPH with dynamic boundary particles keeps a tank at rest. Its pressure error near the walls
/// is larger than with extrapolated ghosts (measured 5.9 % of ρ0 g H and 0.6 % of √(gH) at
/// nx = 20, t = 1); the bounds are 1.5× those, a regression guard.
#[test]
fn wcsph_dynamic_boundaries_hold_a_tank_at_rest() {
    let h = Hydrostatic {
        nx: 20,
        tf: 1.0,
        scheme: "wcsph".into(),
        ..Default::default()
    };
    let f = run(&Preset::Hydrostatic(h.clone()), &options("wcsph-tank", 2));
    let (p, u) = h.errors(&f.sim);
    assert!(p < 0.09 && u < 0.009, "pressure {p}, speed {u}");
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
    let f = run(&Preset::Couette(c.clone()), &options("shear", 2));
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
    let (r1, r2, omega, nu) = (0.25, 0.5, 1.0, 0.1);
    let dx = 1.0 / 40.0;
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
        p.viscous_dt_factor = 0.0625;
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
    );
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
    let ratio = torque / exact;
    assert!(
        (ratio - 1.0).abs() < 0.08,
        "torque {torque}, exact {exact}, ratio {ratio}"
    );
    // the ring takes the opposite torque
    let ring_torque = sim.boundary.bodies()[0].loads.torque;
    assert!(
        (ring_torque / exact + 1.0).abs() < 0.08,
        "ring torque {ring_torque}"
    );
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
