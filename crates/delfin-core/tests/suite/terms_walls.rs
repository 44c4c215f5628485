//! Walls and bodies, term by term (docs/theory.md §11–12): the ghost extrapolation (Shepard
//! pressure with the body force and the wall acceleration, density from the inverse equation of
//! state, the no-slip and free-slip velocities), the loads of a uniform pressure on a flat
//! wall, and the rigid-body integrator of a free body that no fluid touches (2D and 3D).
//!
//! The fluid's momentum change against the loads (Newton's third law at the interface) is
//! tested in `delfin-cases/tests/suite/walls_momentum.rs`.

// index loops over the dimension mirror the papers' component notation, as in the library
#![allow(clippy::needless_range_loop)]

use delfin_core::boundary::{FreeDofs, Kinematics};
use delfin_core::{
    BodyState, Boundary, Domain, GhostPoint, Kernel, ParticleSet, RigidMotion, SchemeKind,
    SchemeParameters, Simulation, Slip, WendlandC2,
};

const N: usize = 16;
const DX: f64 = 1.0 / N as f64;
const C0: f64 = 10.0;
const RHO0: f64 = 1.0;

/// `layers` rows of ghosts on the lattice below y = 0 (`below`) or above y = 1, across the
/// periodic width.
fn wall(below: bool, layers: usize, h: f64) -> Vec<GhostPoint<2>> {
    let mut v = Vec::new();
    for k in 0..layers {
        for i in 0..N {
            let y = if below {
                -(k as f64 + 0.5) * DX
            } else {
                1.0 + (k as f64 + 0.5) * DX
            };
            v.push(GhostPoint {
                position: [(i as f64 + 0.5) * DX, y],
                normal: [0.0, if below { 1.0 } else { -1.0 }],
                volume: DX * DX,
                smoothing_length: h,
            });
        }
    }
    v
}

/// A constant acceleration from rest.
struct Accelerating([f64; 2]);

impl Kinematics<2> for Accelerating {
    fn state(&self, t: f64) -> BodyState<2> {
        let mut s = BodyState::at_rest([0.5, 0.0]);
        for k in 0..2 {
            s.centre[k] += 0.5 * self.0[k] * t * t;
            s.velocity[k] = self.0[k] * t;
            s.acceleration[k] = self.0[k];
        }
        s
    }
}

/// A periodic channel 0 < y < 1, a no-slip wall below and a free-slip wall above, with fluid of
/// velocity `u` and pressure `p(y)` (ρ from the linear EOS), under `gravity`; the lower wall
/// accelerates at `a` (fixed when zero). The simulation's initial evaluation extrapolates the
/// ghosts and sums the loads.
fn channel(u: [f64; 2], p: impl Fn(f64) -> f64, gravity: f64, a: f64) -> Simulation<2> {
    let mut prm = SchemeParameters::preset(SchemeKind::DeltaSph, DX, RHO0, C0, 0.01, 1.0);
    prm.tic = false;
    prm.body_force = [0.0, -gravity, 0.0];
    let h = prm.h();
    let mut fluid = ParticleSet::with_capacity(N * N);
    for j in 0..N {
        for i in 0..N {
            let x = [(i as f64 + 0.5) * DX, (j as f64 + 0.5) * DX];
            let rho = RHO0 + p(x[1]) / (C0 * C0);
            fluid.push(x, u, rho, 0.0, rho * DX * DX, h, (j * N + i) as u64);
        }
    }
    let mut boundary = Boundary::new();
    let motion = if a == 0.0 {
        RigidMotion::Fixed
    } else {
        RigidMotion::Prescribed(Box::new(Accelerating([0.0, a])))
    };
    let first = (N * N) as u64;
    let state = BodyState::at_rest([0.5, 0.0]);
    boundary.add_body(
        "floor",
        motion,
        Slip::NoSlip,
        state,
        &wall(true, 4, h),
        first,
    );
    let state = BodyState::at_rest([0.5, 1.0]);
    let lid = wall(false, 4, h);
    boundary.add_body(
        "lid",
        RigidMotion::Fixed,
        Slip::FreeSlip,
        state,
        &lid,
        first + 64,
    );
    let domain = Domain {
        lower: [0.0, -0.5],
        upper: [1.0, 1.5],
        periodic: [true, false],
    };
    Simulation::with_boundary(prm, fluid, boundary, domain).unwrap()
}

#[test]
fn ghosts_extrapolate_the_hydrostatic_pressure_and_mirror_the_velocity() {
    let (g, depth) = (2.0, 1.0);
    let hydrostatic = |y: f64| RHO0 * g * (depth - y);
    let u = [0.3, 0.1];
    let sim = channel(u, hydrostatic, g, 0.0);
    let (f, gh) = (&sim.fluid, &sim.boundary.ghosts);
    let h = sim.scheme().parameters().h();
    let floor = sim.boundary.bodies()[0].ghost_range();
    for k in 0..gh.len() {
        let xg = gh.position[k];
        // Shepard of p_f + ρ_f (f − a_w)·(r_g − r_f) over the fluid (docs/theory.md §11.2), by brute
        // force over every fluid particle
        let (mut sw, mut sp, mut su) = (0.0, 0.0, [0.0; 2]);
        for i in 0..f.len() {
            let d = [xg[0] - f.position[i][0], xg[1] - f.position[i][1]];
            let d = [d[0] - d[0].round(), d[1]]; // periodic in x (unit width)
            let w = <WendlandC2 as Kernel<2>>::value(d[0].hypot(d[1]), h);
            sw += w;
            sp += w * (f.pressure[i] + f.density[i] * (-g) * d[1]);
            for c in 0..2 {
                su[c] += w * f.velocity[i][c];
            }
        }
        let scale = RHO0 * g * depth;
        if sw == 0.0 {
            // the last layer lies a full support beyond the first fluid row: no fluid
            // neighbour, so p_g = 0 and u_g = u_w (here 0), as extrapolation.rs does
            assert!(
                xg[1] < -3.0 * DX || xg[1] > 1.0 + 3.0 * DX,
                "ghost {k} at {xg:?} has no fluid neighbour"
            );
            assert_eq!((gh.pressure[k], gh.velocity[k]), (0.0, [0.0; 2]));
            continue;
        }
        let p = sp / sw;
        // the brute-force sum to round-off (1e-12 of ρ0 g H)
        assert!(
            (gh.pressure[k] - p).abs() < 1e-12 * scale,
            "ghost {k}: {} {p}",
            gh.pressure[k]
        );
        // the hydrostatic line continued into the wall: every term is ρ0 g (H − y_g) but for
        // (ρ_f − ρ0) g (y_f − y_g), at most (ρ0 g H/c0²) g 2h = (g 2h/c0²) ρ0 g H = 5e-3 ρ0 g H
        // in magnitude (ρ_f from the EOS; measured: 3.6e-3 at the floor's third row)
        let exact = hydrostatic(xg[1]);
        assert!(
            (gh.pressure[k] - exact).abs() < 5e-3 * scale,
            "ghost {k}: {} {exact}",
            gh.pressure[k]
        );
        // density from the inverse EOS, and the density gradient the extrapolation assumes
        assert!((gh.density[k] - (RHO0 + gh.pressure[k] / (C0 * C0))).abs() < 1e-15);
        assert!((gh.density_gradient[k][1] - gh.density[k] * (-g) / (C0 * C0)).abs() < 1e-15);
        // ũ = u (Shepard of a uniform field), then no-slip 2u_w − ũ = −u below, free slip (the
        // normal component mirrored) above
        let want = if floor.contains(&k) {
            [-u[0], -u[1]]
        } else {
            [u[0], -u[1]]
        };
        for c in 0..2 {
            assert!((su[c] / sw - u[c]).abs() < 1e-15);
            assert!(
                (gh.velocity[k][c] - want[c]).abs() < 1e-14,
                "ghost {k}: {:?}",
                gh.velocity[k]
            );
        }
    }
}

#[test]
fn an_accelerating_wall_is_a_wall_at_rest_under_gravity() {
    // the extrapolation sees f − a_w: gravity g on a fixed wall and a floor accelerating
    // upwards at g without gravity give the same ghost pressures, bit for bit (−g − 0 and
    // 0 − g are the same number); without the a_w term they would differ by ρ g Δy
    let g = 1.5;
    let uniform = |_: f64| 0.7;
    let resting = channel([0.0; 2], uniform, g, 0.0);
    let lifted = channel([0.0; 2], uniform, 0.0, g);
    let floor = resting.boundary.bodies()[0].ghost_range();
    let still = channel([0.0; 2], uniform, 0.0, 0.0);
    for k in floor {
        if resting.boundary.ghosts.support[k] == 0.0 {
            // the last layer, a full support below the fluid: no neighbour, p_g = 0
            continue;
        }
        let (a, b) = (
            resting.boundary.ghosts.pressure[k],
            lifted.boundary.ghosts.pressure[k],
        );
        assert_eq!(a.to_bits(), b.to_bits(), "ghost {k}: {a} {b}");
        // and it is not the uniform pressure of the wall at rest without gravity
        let depth = -resting.boundary.ghosts.position[k][1];
        assert!(
            (a - still.boundary.ghosts.pressure[k]).abs() > 0.5 * g * depth,
            "ghost {k}"
        );
    }
}

#[test]
fn a_uniform_pressure_loads_a_flat_wall_with_p_times_its_length() {
    let p0 = 0.8;
    let sim = channel([0.0; 2], |_| p0, 0.0, 0.0);
    let (floor, lid) = (&sim.boundary.bodies()[0], &sim.boundary.bodies()[1]);
    // F = −∮ p n dS: the fluid pushes the floor down and the lid up with p0 L (L = 1). The
    // pair sum of the symmetric form is 2 p0 Σ_i Σ_g V_i V_g ∇_i W_ig, whose continuum value
    // is p0 L (∫ over the fluid of half the kernel's projection); measured on this lattice,
    // Wendland C2 at h = 2Δx: 0.9992 p0 L (the second-moment bias, 8.0e-4), so 2e-3
    let (f, l) = (floor.stage_loads.force, lid.stage_loads.force);
    assert!((f[1] + p0).abs() < 2e-3 * p0, "floor {f:?}");
    assert!((l[1] - p0).abs() < 2e-3 * p0, "lid {l:?}");
    // no shear from a fluid at rest, and the two walls' loads cancel to round-off
    assert!(f[0].abs() < 1e-14 && l[0].abs() < 1e-14, "{f:?} {l:?}");
    assert!((f[1] + l[1]).abs() < 1e-13, "{f:?} {l:?}");
}

/// A free 2D body that no fluid reaches: eight ghosts on a ring of radius 0.1 about `c`,
/// far (more than a support) from the fluid patch in the corner of a periodic box.
fn lone_body_2d(dofs: FreeDofs<2>, state: BodyState<2>, gravity: [f64; 2]) -> Simulation<2> {
    let dx = 0.05;
    let mut prm = SchemeParameters::preset(SchemeKind::DeltaSph, dx, RHO0, C0, 0.0, 1.0);
    prm.body_force = [gravity[0], gravity[1], 0.0];
    let h = prm.h();
    let mut fluid = ParticleSet::with_capacity(16);
    for j in 0..4 {
        for i in 0..4 {
            let x = [(i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx];
            fluid.push(
                x,
                [0.0; 2],
                RHO0,
                0.0,
                RHO0 * dx * dx,
                h,
                (4 * j + i) as u64,
            );
        }
    }
    let points: Vec<_> = (0..8)
        .map(|k| {
            let a = k as f64 * std::f64::consts::FRAC_PI_4;
            GhostPoint {
                position: [
                    state.centre[0] + 0.1 * a.cos(),
                    state.centre[1] + 0.1 * a.sin(),
                ],
                normal: [a.cos(), a.sin()],
                volume: dx * dx,
                smoothing_length: h,
            }
        })
        .collect();
    let mut boundary = Boundary::new();
    let motion = RigidMotion::Free {
        mass: 2.0,
        inertia: 0.3,
        dofs,
    };
    boundary.add_body("body", motion, Slip::NoSlip, state, &points, 16);
    let domain = Domain::periodic([0.0; 2], [4.0; 2]);
    Simulation::with_boundary(prm, fluid, boundary, domain).unwrap()
}

#[test]
fn a_free_body_alone_falls_and_turns_exactly_and_its_locks_hold() {
    // the body and the fluid patch fall together, so the body stays far from it
    let g = [0.0, -9.81];
    let mut state = BodyState::at_rest([2.0, 2.5]);
    state.velocity = [0.4, 0.3];
    state.angular_velocity = 1.3;
    for locked_y in [false, true] {
        let dofs = FreeDofs {
            translation: [true, !locked_y],
            rotation: true,
        };
        let mut sim = lone_body_2d(dofs, state, g);
        let mut t = 0.0;
        for _ in 0..20 {
            t += sim.step(0.01).unwrap();
        }
        let s = sim.boundary.bodies()[0].state;
        // no fluid neighbour, so no load: M dV/dt = M f, dω/dt = 0, and RK4 integrates the
        // quadratic path exactly; what is left is the round-off of 20 steps (1e-13)
        let gy = if locked_y { 0.0 } else { g[1] };
        let want_c = [
            state.centre[0] + state.velocity[0] * t,
            state.centre[1] + state.velocity[1] * t + 0.5 * gy * t * t,
        ];
        let want_v = [state.velocity[0], state.velocity[1] + gy * t];
        for k in 0..2 {
            assert!(
                (s.centre[k] - want_c[k]).abs() < 1e-13,
                "locked {locked_y}: {:?} {want_c:?}",
                s.centre
            );
            assert!(
                (s.velocity[k] - want_v[k]).abs() < 1e-13,
                "locked {locked_y}: {:?} {want_v:?}",
                s.velocity
            );
        }
        assert!((s.orientation - state.angular_velocity * t).abs() < 1e-13);
        assert!((s.angular_velocity - state.angular_velocity).abs() < 1e-15);
        assert_eq!(sim.boundary.bodies()[0].loads.force, [0.0, 0.0]);
    }
}

/// An asymmetric top (principal moments 1, 2, 3) turning mostly about its axis of least
/// inertia, with no fluid near it, for one time unit in `steps` steps of δ-SPH's RK4: Euler's
/// torque-free equations, which keep the angular momentum L = R I Rᵀ ω (world frame) and the
/// energy ½ ω·L. Returns the relative changes of L and E, and the initial and final states.
fn torque_free_top(steps: usize) -> (f64, f64, BodyState<3>, BodyState<3>) {
    use delfin_core::{Dim, Rotations};
    let dx = 0.05;
    let prm = SchemeParameters::preset(SchemeKind::DeltaSph, dx, RHO0, C0, 0.0, 1.0);
    let h = prm.h();
    let mut fluid = ParticleSet::with_capacity(27);
    for k in 0..27 {
        let x = [(k % 3) as f64, ((k / 3) % 3) as f64, (k / 9) as f64].map(|i| (i + 0.5) * dx);
        fluid.push(x, [0.0; 3], RHO0, 0.0, RHO0 * dx * dx * dx, h, k as u64);
    }
    let c = [1.0; 3];
    let points: Vec<_> = (0..6)
        .map(|k| {
            let mut n = [0.0; 3];
            n[k / 2] = if k % 2 == 0 { 1.0 } else { -1.0 };
            GhostPoint {
                position: [c[0] + 0.1 * n[0], c[1] + 0.1 * n[1], c[2] + 0.1 * n[2]],
                normal: n,
                volume: dx * dx * dx,
                smoothing_length: h,
            }
        })
        .collect();
    let inertia = [[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0]];
    let mut state = BodyState::<3>::at_rest(c);
    state.angular_velocity = [2.0, 0.3, -0.2];
    let mut boundary = Boundary::new();
    let motion = RigidMotion::Free {
        mass: 1.0,
        inertia,
        dofs: FreeDofs {
            translation: [true; 3],
            rotation: [true; 3],
        },
    };
    boundary.add_body("top", motion, Slip::NoSlip, state, &points, 27);
    let domain = Domain::periodic([0.0; 3], [2.0; 3]);
    let mut sim = Simulation::with_boundary(prm, fluid, boundary, domain).unwrap();
    let momentum = |s: &BodyState<3>| {
        let body = Dim::<3>::unrotate(&s.orientation, &s.angular_velocity);
        let mut l = [0.0; 3];
        for a in 0..3 {
            l[a] = inertia[a][a] * body[a];
        }
        let l = Dim::<3>::rotate(&s.orientation, &l);
        let e = 0.5 * (0..3).map(|a| l[a] * s.angular_velocity[a]).sum::<f64>();
        (l, e)
    };
    let (l0, e0) = momentum(&state);
    // the acoustic step 1.5 h/c0 = 0.015 is longer than any step asked for here
    let dt = 1.0 / steps as f64;
    for _ in 0..steps {
        sim.step(dt).unwrap();
    }
    let end = sim.boundary.bodies()[0].state;
    let (l, e) = momentum(&end);
    let norm = |v: [f64; 3]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    let dl = norm([l[0] - l0[0], l[1] - l0[1], l[2] - l0[2]]) / norm(l0);
    (dl, (e - e0).abs() / e0, state, end)
}

#[test]
fn a_lone_free_body_in_3d_keeps_its_angular_momentum_and_energy() {
    let (dl, de, start, end) = torque_free_top(200);
    // measured at Δt = 0.005: |ΔL|/|L| = 2.0e-6 and |ΔE|/E = 3.4e-8, falling as Δt² (see the
    // ignored test below); 1e-5 and 1e-6 leave a factor of 5 and 30
    assert!(dl < 1e-5, "|ΔL|/|L| = {dl:e}");
    assert!(de < 1e-6, "|ΔE|/E = {de:e}");
    // the body has precessed (ω moved off its start: the check is not empty)
    let w = |s: &BodyState<3>| s.angular_velocity;
    let turned: f64 = (0..3).map(|a| (w(&end)[a] - w(&start)[a]).powi(2)).sum();
    assert!(turned.sqrt() > 0.05, "ω {:?} barely changed", w(&end));
    // the quaternion stays a unit one, and the centre (no load, no gravity) stays put
    let q = end.orientation;
    assert!(
        (q.iter().map(|v| v * v).sum::<f64>() - 1.0).abs() < 1e-12,
        "{q:?}"
    );
    assert_eq!(end.centre, start.centre);
}

/// FAILS (a finding, reported, not fixed): the free-body integrator is only second order in Δt
/// for a 3D rotation whose axis moves, although it takes the fluid's RK4 stage weights. The
/// stages set `q = exp(c ω_k) q⁰` and the step ends at `exp((Δt/6) Σ w_k ω_k) q⁰`
/// (`dynamics.rs`, `Rotations::advance`): RK4 in exponential coordinates without the dexp⁻¹
/// correction of Runge–Kutta–Munthe-Kaas (Munthe-Kaas 1998, BIT 38:92), which keeps order 2
/// when successive ω do not commute. Measured |ΔL|/|L| after one time unit: 8.2e-6, 2.0e-6,
/// 5.1e-7, 1.3e-7 at Δt = 0.01, 0.005, 0.0025, 0.00125 (ratio 4 per halving; RK4 would give
/// 16). In 2D rotations commute and the path is exact (the test above). At the fluid's acoustic
/// steps (ω Δt ~ 1e-3) the error is small, so this is an accuracy limit rather than a wrong
/// answer. Run with `cargo test --release -p delfin-core --test terms_walls -- --ignored`.
#[test]
#[ignore]
fn the_3d_free_body_integrator_is_fourth_order_like_the_fluid() {
    let (coarse, _, _, _) = torque_free_top(200);
    let (fine, _, _, _) = torque_free_top(400);
    let order = (coarse / fine).log2();
    assert!(
        order > 3.5,
        "order {order:.2} (errors {coarse:e}, {fine:e})"
    );
}
