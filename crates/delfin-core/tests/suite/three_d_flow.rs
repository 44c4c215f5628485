//! A 3D flow with a non-zero answer: the periodic shear wave `u = U sin(2πz) e_x` in the unit
//! cube, an exact solution of the Navier–Stokes equations (u·∇u = 0, p uniform) that decays as
//! `exp(−4π²νt)`. The δ family's viscous term (K = 2(d + 2) = 10 in 3D) must give that decay
//! rate; the lattice operator's own rate is measured first, from one rates evaluation, and is
//! the source of the tolerances.
//!
//! (A body-force-driven 3D Poiseuille flow between ghost walls is the other candidate: the
//! wave needs no walls, so it tests the viscous term alone, and the walls have their own
//! tests in `terms_walls.rs`.)

// index loops over the dimension mirror the papers' component notation, as in the library
#![allow(clippy::needless_range_loop)]

use crate::common;

use common::{lattice, neighbours, unit_periodic, Rng};
use delfin_core::schemes::delta::{rates, RateInputs, RateOutputs, Viscosity};
use delfin_core::schemes::SchemeKind;
use delfin_core::smoothing::Uniform;
use delfin_core::{ParticleSet, SchemeParameters, Simulation, WendlandC2};
use std::f64::consts::PI;

const U: f64 = 1.0;
const NU: f64 = 0.05;
const C0: f64 = 10.0;

/// The shear wave on an `n³` lattice.
fn shear_wave(n: usize, h: f64) -> ParticleSet<3> {
    let dx = 1.0 / n as f64;
    let mut rng = Rng::new(0);
    let x = lattice::<3>(n, dx, 0.0, 0.0, &mut rng, &unit_periodic());
    let mut set = ParticleSet::with_capacity(x.len());
    for (i, p) in x.iter().enumerate() {
        set.push(
            *p,
            [U * (2.0 * PI * p[2]).sin(), 0.0, 0.0],
            1.0,
            0.0,
            dx * dx * dx,
            h,
            i as u64,
        );
    }
    set
}

/// The wave's amplitude, by projection on sin(2πz) (exact on the lattice, Σ sin² = N/2).
fn amplitude(f: &ParticleSet<3>) -> f64 {
    let s: f64 = f
        .position
        .iter()
        .zip(&f.velocity)
        .map(|(x, u)| u[0] * (2.0 * PI * x[2]).sin())
        .sum();
    2.0 * s / f.len() as f64
}

/// The decay rate of the lattice's viscous operator on the wave, relative to 4π²ν: the viscous
/// rate at t = 0 divided by −4π²ν u (one value for every particle: the wave is an eigenfunction
/// of the lattice operator).
fn lattice_rate(n: usize) -> f64 {
    let dx = 1.0 / n as f64;
    let h = 2.0 * dx;
    let f = shear_wave(n, h);
    let domain = unit_periodic::<3>();
    let list = neighbours(&f.position, &domain, 2.0 * h);
    let m = f.len();
    let volume = vec![dx * dx * dx; m];
    let (mut du, mut drho, mut ddu, mut ddrho) = (
        vec![[0.0; 3]; m],
        vec![0.0; m],
        vec![[0.0; 3]; m],
        vec![0.0; m],
    );
    rates::<WendlandC2, 3, true, Uniform>(
        &RateInputs {
            domain: &domain,
            list: &list,
            lengths: Uniform { h, dx },
            x: &f.position,
            u: &f.velocity,
            rho: &f.density,
            p: &f.pressure,
            volume: &volume,
            grad_rho: &vec![[0.0; 3]; m],
            rdgc: false,
            tic: false,
            lambda: None,
            delta: 0.1,
            c0: C0,
            viscosity: Viscosity::Physical {
                k_nu: 10.0 * NU,
                rho0: 1.0,
            },
            viscous_correction: &[],
            shift_velocity: None,
            body_force: [0.0; 3],
        },
        RateOutputs {
            du: &mut du,
            drho: &mut drho,
            diffusive_du: &mut ddu,
            diffusive_drho: &mut ddrho,
        },
    );
    let mut ratio = None;
    for i in 0..m {
        // the wave is divergence-free and the lattice symmetric: no density or pressure rate,
        // no cross-stream viscous rate
        assert!(drho[i].abs() < 1e-12 && ddrho[i].abs() < 1e-12);
        assert!(ddu[i][1].abs() < 1e-12 && ddu[i][2].abs() < 1e-12);
        let u = f.velocity[i][0];
        if u.abs() > 0.5 * U {
            let r = ddu[i][0] / (-4.0 * PI * PI * NU * u);
            let first = *ratio.get_or_insert(r);
            assert!(
                (r - first).abs() < 1e-9,
                "not an eigenfunction: {r} {first}"
            );
        }
    }
    ratio.unwrap()
}

/// The amplitude at `t_end` over U, for `kind` at `n³`.
fn run(kind: SchemeKind, n: usize, t_end: f64) -> f64 {
    let dx = 1.0 / n as f64;
    let prm = SchemeParameters::preset(kind, dx, 1.0, C0, NU, U);
    let fluid = shear_wave(n, prm.h());
    let mut sim = Simulation::new(prm, fluid, unit_periodic::<3>()).unwrap();
    sim.advance_to(t_end, |_| {}).unwrap();
    amplitude(&sim.fluid) / U
}

/// The decay rate of the run up to `t_end`, relative to the exact 4π²ν.
fn decay_rate(kind: SchemeKind, n: usize, t_end: f64) -> f64 {
    -run(kind, n, t_end).ln() / (4.0 * PI * PI * NU * t_end)
}

#[test]
fn the_3d_shear_wave_decays_at_the_viscous_rate() {
    // 16³ particles, δ⁺-SPH (RK4, frozen diffusion, RDGC, TIC, shifting), six steps
    let n = 16;
    let rate = lattice_rate(n);
    // the lattice operator's own rate on this wave: measured 0.952 of 4π²ν (the fourth-moment
    // bias of the lattice at h = 2Δx, kh = 0.79; cf. terms_delta_lattice.rs)
    assert!((rate - 0.952).abs() < 1e-3, "lattice rate {rate}");
    let run_rate = decay_rate(SchemeKind::DeltaPlus, n, 0.1);
    // the run decays at the exact rate within that bias (5 %; measured 0.975 to t = 0.1):
    // the lattice's planes slide past each other and the operator moves towards the
    // continuum, so the run sits between the lattice rate and the exact one
    assert!(
        (run_rate - 1.0).abs() < 0.05,
        "decay rate {run_rate} of 4π²ν"
    );
    assert!(
        run_rate > rate - 0.01,
        "decay rate {run_rate} below the lattice's {rate}"
    );
}

/// Slow (about a minute in release): the decay rate converges to the exact one with the
/// resolution. Measured to t = 0.25 (δ⁺ and δ-SPH agree to 1e-5): n = 12, 16, 24 give 0.9596,
/// 0.9761, 0.9868 of 4π²ν (the lattice operator: 0.931, 0.952, 0.968), an error falling about
/// as (Δx)². Run with `cargo test --release -p delfin-core --test three_d_flow -- --ignored`.
#[test]
#[ignore]
fn the_3d_shear_wave_rate_converges_with_resolution() {
    let mut last = f64::INFINITY;
    for n in [12, 16, 24] {
        let lattice = lattice_rate(n);
        let run = decay_rate(SchemeKind::DeltaPlus, n, 0.25);
        let sph = decay_rate(SchemeKind::DeltaSph, n, 0.25);
        eprintln!("n {n}: lattice {lattice} delta-plus {run} delta-sph {sph}");
        let error = (run - 1.0).abs();
        assert!(error < last, "n = {n}: error {error} after {last}");
        last = error;
    }
}
