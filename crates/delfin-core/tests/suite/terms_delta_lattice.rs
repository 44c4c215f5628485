//! The δ-SPH family's rates on linear and quadratic fields on an unperturbed lattice, against
//! the continuum operators (divergence, gradient, Laplacian), exactly to the lattice's own
//! moments (computed here) and within their bias from the continuum (measured, quoted beside
//! each threshold). Wendland C2 at h = 2Δx (docs/theory.md §1.1).

// index loops over the dimension mirror the papers' component notation, as in the library
#![allow(clippy::needless_range_loop)]

use crate::common;

use common::delta::*;
use common::{interior, lattice, open_box, Rng};
use delfin_core::Kernel;

/// An unperturbed lattice of `n × n` particles in an open box, with the fields given; the
/// checks read only the particles a full support inside.
fn open_lattice(
    n: usize,
    u: impl FnMut(usize, &[f64; 2]) -> [f64; 2],
    rho: impl FnMut(usize, &[f64; 2]) -> f64,
    p: impl FnMut(usize, &[f64; 2]) -> f64,
) -> State {
    let mut rng = Rng::new(0);
    let domain = open_box::<2>();
    let x = lattice(n, DX, 0.0, 0.0, &mut rng, &domain);
    State::new(domain, x, u, rho, p)
}

fn inner(s: &State, n: usize) -> impl Iterator<Item = usize> + '_ {
    let side = n as f64 * DX;
    (0..s.x.len()).filter(move |&i| interior(&s.x[i], 0.0, side, SUPPORT))
}

/// Moments of the unperturbed lattice about a particle with a full support:
/// `Σ_j F s_a s_b s_c s_d / s² V` for the offsets `s = r_j − r_i` (F = W'(r)/r), indexed by
/// the powers `(p, q)` of `s_x^p s_y^q`, divided by `s²` when `over_r2`.
fn lattice_moment(p: i32, q: i32, over_r2: bool) -> f64 {
    let mut sum = 0.0;
    for a in -8i32..=8 {
        for b in -8i32..=8 {
            let s = [a as f64 * DX, b as f64 * DX];
            let r = s[0].hypot(s[1]);
            if r == 0.0 || r >= SUPPORT {
                continue;
            }
            let (_, f) = <K as Kernel<2>>::value_and_factor(r, H);
            let d = if over_r2 { r * r } else { 1.0 };
            sum += f * s[0].powi(p) * s[1].powi(q) / d * DX * DX;
        }
    }
    sum
}

#[test]
fn linear_fields_on_a_lattice_give_the_continuum_divergence_and_gradient() {
    // the lattice's second moment −Σ_j F s_x² V_j, whose continuum value is 1 (∫ W = 1);
    // measured: 1 − 8.0e-4 for Wendland C2 at h = 2Δx, the bias of every first-order check here
    let m2 = -lattice_moment(2, 0, false);
    assert!((m2 - 1.0).abs() < 1e-3, "second moment {m2}");
    let n = 14;
    // u = A x, p = p0 + g·x
    let a = [[0.3, -0.8], [0.5, 0.2]];
    let g = [1.5, -2.5];
    let s = open_lattice(
        n,
        |_, x| {
            [
                a[0][0] * x[0] + a[0][1] * x[1],
                a[1][0] * x[0] + a[1][1] * x[1],
            ]
        },
        |_, _| RHO0,
        |_, x| 3.0 + g[0] * x[0] + g[1] * x[1],
    );
    let r = evaluate(&s, PLAIN);
    let tic = evaluate(&s, Switches { tic: true, ..PLAIN });
    let mut count = 0;
    for i in inner(&s, n) {
        count += 1;
        // Dρ/Dt = −ρ ∇·u = −ρ tr A in the continuum; on the lattice exactly m2 times that
        // (to round-off, 1e-12), and so within the bias (2e-3 relative) of the continuum
        let div = -RHO0 * (a[0][0] + a[1][1]);
        assert!(
            (r.drho[i] - m2 * div).abs() < 1e-12,
            "continuity {} at {i}",
            r.drho[i]
        );
        assert!(
            (r.drho[i] - div).abs() < 2e-3 * div.abs(),
            "continuity {} at {i}",
            r.drho[i]
        );
        for k in 0..2 {
            // −∇p/ρ, as the divergence: m2 times it on the lattice, a full support inside
            let want = -g[k] / RHO0;
            assert!(
                (r.du[i][k] - m2 * want).abs() < 1e-11,
                "pressure {:?}",
                r.du[i]
            );
            assert!(
                (r.du[i][k] - want).abs() < 2e-3 * want.abs(),
                "pressure {:?}",
                r.du[i]
            );
            // the TIC form p_j − p_i is only active for p_i < 0; p > 0 here, so identical
            assert_eq!(r.du[i][k], tic.du[i][k]);
            // the viscous term of a linear field vanishes on a symmetric lattice (∇²u = 0):
            // one pair term is ~Kν|A|·|∇W|Δx² ~ 1e-2, so 1e-14 is round-off
            assert!(r.viscous[i][k].abs() < 1e-14, "viscous {:?}", r.viscous[i]);
        }
    }
    assert!(count > 20);
}

#[test]
fn quadratic_fields_give_the_continuum_laplacian() {
    // the lattice's fourth moments Σ_j F s_x⁴/s² V_j and Σ_j F s_x² s_y²/s² V_j, whose continuum
    // values are −3/4 and −1/4 (∫ W = 1 and ∫ cos⁴ = 3π/4, ∫ cos² sin² = π/4); measured for
    // Wendland C2 at h = 2Δx: 1.2 % above and 4.1 % below (the lattice bias of the viscous
    // term), and the second moment 8.0e-4 below (that of Brookshaw's Laplacian)
    let m4 = lattice_moment(4, 0, true);
    let m22 = lattice_moment(2, 2, true);
    let m2 = -lattice_moment(2, 0, false);
    assert!(
        (m4 / -0.75 - 1.0).abs() < 0.02 && (m22 / -0.25 - 1.0).abs() < 0.05,
        "{m4} {m22}"
    );
    // a side of 1.5: particles two supports inside (whose neighbours all have full supports)
    let n = 24;
    let a = 2.0;
    let c = 0.8;
    for (field, continuum, lattice) in [
        // shear u = a (y², 0): ∇²u = (2a, 0), ∇·u = 0, so K ν Σ π ∇W V → ν ∇²u = 2aν e_x;
        // on the lattice the sum is exactly −K ν a m22 (the terms odd in s cancel)
        (0usize, 2.0 * a * NU, -8.0 * NU * a * m22),
        // compression u = a (x², 0): ∇²u = ∇(∇·u) = (2a, 0); the K = 2(d + 2) form tends to
        // ν (∇²u + 2 ∇(∇·u)) (Español & Revenga 2003, PRE 67:026705), i.e. 6aν e_x; on the
        // lattice −K ν a m4
        (1, 6.0 * a * NU, -8.0 * NU * a * m4),
    ] {
        let s = open_lattice(
            n,
            |_, x| {
                if field == 0 {
                    [a * x[1] * x[1], 0.0]
                } else {
                    [a * x[0] * x[0], 0.0]
                }
            },
            // ρ = ρ0 (1 + c x²): ∇²ρ = 2 c ρ0
            |_, x| RHO0 * (1.0 + c * x[0] * x[0]),
            |_, _| 0.0,
        );
        let plain = evaluate(&s, PLAIN);
        let rdgc = evaluate(
            &s,
            Switches {
                rdgc: true,
                ..PLAIN
            },
        );
        let (mut count, mut deep) = (0, 0);
        for i in inner(&s, n) {
            count += 1;
            // the viscous rate carries the factor ρ0/ρ_i
            let scale = RHO0 / s.rho[i];
            let v = plain.viscous[i];
            // the lattice value to round-off (1e-10 relative) ...
            assert!(
                (v[0] - lattice * scale).abs() < 1e-10 * continuum,
                "field {field}: {v:?}"
            );
            assert!(v[1].abs() < 1e-12 * continuum, "field {field}: {v:?}");
            // ... and the continuum within the lattice bias (5 %: measured 4.1 % and 1.2 %)
            assert!(
                (v[0] - continuum * scale).abs() < 0.05 * continuum * scale,
                "field {field}: {v:?}"
            );
            // without RDGC the δ-term is δ h c0 times Brookshaw's Laplacian of ρ, ∇²ρ = 2 c ρ0
            // in the continuum, m2 times that on the lattice (the x² field's fourth-order
            // remainder vanishes: ρ is exactly quadratic)
            let laplacian = 0.1 * H * C0 * 2.0 * c * RHO0;
            let d = plain.diffusion[i];
            assert!(
                (d - m2 * laplacian).abs() < 1e-10 * laplacian,
                "δ-term {d} of {laplacian}"
            );
            assert!(
                (d - laplacian).abs() < 2e-3 * laplacian,
                "δ-term {d} of {laplacian}"
            );
            // with RDGC, ψ_ij = 2(ρ_j − ρ_i) − (⟨∇ρ⟩_i + ⟨∇ρ⟩_j)·r_ji vanishes for any
            // quadratic field whose gradient is exact, which the renormalised gradient is
            // where the lattice is symmetric about the particle: for i two supports inside,
            // every neighbour j has a full support; what is left is round-off
            if interior(&s.x[i], 0.0, n as f64 * DX, 2.0 * SUPPORT) {
                deep += 1;
                let d = rdgc.diffusion[i];
                assert!(d.abs() < 1e-9 * laplacian, "RDGC δ-term {d} of {laplacian}");
            }
        }
        assert!(count > 20 && deep > 20, "{count} {deep}");
    }
}

/// A square lattice of spacing `DX` turned by `theta` about (0.75, 0.75), the points within
/// [0, 1.5]².
fn turned_lattice(theta: f64) -> Vec<[f64; 2]> {
    let (s, c) = theta.sin_cos();
    let mut x = Vec::new();
    for a in -40i32..=40 {
        for b in -40i32..=40 {
            let (px, py) = ((a as f64 + 0.5) * DX, (b as f64 + 0.5) * DX);
            let p = [0.75 + c * px - s * py, 0.75 + s * px + c * py];
            if p.iter().all(|&v| (0.0..1.5).contains(&v)) {
                x.push(p);
            }
        }
    }
    x
}

/// The viscous rates of the particles a full support inside the lattice turned by `theta`,
/// for the velocity field `u` and the viscous term given.
fn turned_viscous_rates(
    theta: f64,
    u: impl Fn(&[f64; 2]) -> [f64; 2],
    viscosity: delfin_core::schemes::delta::Viscosity,
) -> Vec<[f64; 2]> {
    let s = State::new(
        open_box::<2>(),
        turned_lattice(theta),
        |_, x| u(x),
        |_, _| RHO0,
        |_, _| 0.0,
    );
    let r = evaluate_with(&s, PLAIN, viscosity);
    (0..s.x.len())
        .filter(|&i| interior(&s.x[i], 0.0, 1.5, SUPPORT))
        .map(|i| r.viscous[i])
        .collect()
}

#[test]
fn the_viscous_terms_lattice_bias_is_the_lattices_anisotropy() {
    // The 4.1 % shear deficit above is the square lattice's fourth-moment anisotropy (its
    // cos 4θ part), not a bias of the operator: the isotropic part of the fourth moment is
    // the second moment, exact to 8.0e-4. Turned by 22.5° (cos 4θ = 0) the lattice gives the
    // continuum shear viscosity; turned by 45° it gives 4.0 % too much (computed from the
    // moments: 1.0401), the opposite of the unturned lattice's 4.0 % too little (0.9599).
    let a = 2.0;
    let continuum = 2.0 * a * NU;
    for (theta, expected) in [
        (0.0, 0.9599),
        (std::f64::consts::PI / 8.0, 1.0),
        (std::f64::consts::PI / 4.0, 1.0401),
    ] {
        let rates = turned_viscous_rates(theta, |x| [a * x[1] * x[1], 0.0], viscosity());
        for &v in &rates {
            let ratio = v[0] / continuum;
            assert!(
                (ratio - expected).abs() < 1e-3,
                "θ = {theta}: ν_eff/ν = {ratio}, expected {expected}"
            );
            // and no lateral rate: at 45° the lattice is symmetric about the shear's axes
            if theta != std::f64::consts::PI / 8.0 {
                assert!(v[1].abs() < 1e-9 * continuum, "θ = {theta}: {v:?}");
            }
        }
        assert!(rates.len() > 100, "{}", rates.len());
    }
}

#[test]
fn the_morris_viscous_term_has_no_lattice_bias() {
    // Morris et al. (1997)'s form takes each velocity component's Brookshaw Laplacian, whose
    // response to a quadratic field is the lattice's second moment (1 − 8.0e-4, above) in
    // every orientation: the shear u = a (y², 0) and the compression u = a (x², 0) both give
    // ∇²u = (2a, 0) to 1e-3 on the unturned, 22.5° and 45° lattices (the Monaghan form: 0.960
    // to 1.040 for the shear, above).
    let a = 2.0;
    let continuum = 2.0 * a * NU;
    let morris = delfin_core::schemes::delta::Viscosity::Morris {
        two_nu: 2.0 * NU,
        rho0: RHO0,
    };
    for theta in [0.0, std::f64::consts::PI / 8.0, std::f64::consts::PI / 4.0] {
        for shear in [true, false] {
            let field = |x: &[f64; 2]| {
                let c = if shear { x[1] } else { x[0] };
                [a * c * c, 0.0]
            };
            let rates = turned_viscous_rates(theta, field, morris);
            for &v in &rates {
                let ratio = v[0] / continuum;
                assert!(
                    (ratio - 1.0).abs() < 1e-3,
                    "θ = {theta}, shear {shear}: ν_eff/ν = {ratio}"
                );
                assert!(v[1].abs() < 1e-9 * continuum, "θ = {theta}: {v:?}");
            }
            assert!(rates.len() > 100, "{}", rates.len());
        }
    }
}

/// The corrected Monaghan form (`viscous_term = "corrected"`, docs/theory.md §4.6).
fn corrected() -> delfin_core::schemes::delta::Viscosity {
    delfin_core::schemes::delta::Viscosity::Corrected {
        k_nu: 8.0 * NU,
        rho0: RHO0,
    }
}

#[test]
fn the_corrected_viscous_term_is_exact_for_quadratic_fields_in_any_orientation() {
    // The per-particle fourth-moment correction makes Σ_j w_ij φ_ij e⊗e⊗e⊗e the continuum's
    // isotropic (δδ + δδ + δδ)/(d + 2), so that the pair sum of any quadratic field is the
    // continuum limit of the K = 2(d + 2) form, ν (∇²u + 2 ∇(∇·u)), to round-off, on the
    // unturned, 22.5° and 45° lattices alike (Monaghan's form: 0.960 to 1.040 of it for the
    // shear, above). The particles read are two supports inside, so that all their
    // neighbours have full supports (the same correction).
    let a = 2.0;
    // (u(x), ν (∇²u + 2 ∇(∇·u)))
    type Field = (fn(&[f64; 2]) -> [f64; 2], [f64; 2]);
    let fields: [Field; 5] = [
        // shear a (y², 0): ∇²u = (2a, 0), ∇·u = 0
        (|x| [2.0 * x[1] * x[1], 0.0], [2.0 * a * NU, 0.0]),
        // compression a (x², 0): ∇²u = ∇(∇·u) = (2a, 0)
        (|x| [2.0 * x[0] * x[0], 0.0], [6.0 * a * NU, 0.0]),
        // a (x y, 0): ∇²u = 0, ∇·u = a y, ∇(∇·u) = (0, a)
        (|x| [2.0 * x[0] * x[1], 0.0], [0.0, 2.0 * a * NU]),
        // a (0, x²): ∇²u = (0, 2a), ∇·u = 0
        (|x| [0.0, 2.0 * x[0] * x[0]], [0.0, 2.0 * a * NU]),
        // a (y², x y): ∇²u = (2a, 0), ∇·u = a x, ∇(∇·u) = (a, 0)
        (
            |x| [2.0 * x[1] * x[1], 2.0 * x[0] * x[1]],
            [4.0 * a * NU, 0.0],
        ),
    ];
    let scale = 2.0 * a * NU;
    for theta in [0.0, std::f64::consts::PI / 8.0, std::f64::consts::PI / 4.0] {
        for (f, (u, want)) in fields.iter().enumerate() {
            let s = State::new(
                open_box::<2>(),
                turned_lattice(theta),
                |_, x| u(x),
                |_, _| RHO0,
                |_, _| 0.0,
            );
            let r = evaluate_with(&s, PLAIN, corrected());
            let mut count = 0;
            for i in (0..s.x.len()).filter(|&i| interior(&s.x[i], 0.0, 1.5, 2.0 * SUPPORT)) {
                count += 1;
                let v = r.viscous[i];
                for k in 0..2 {
                    assert!(
                        (v[k] - want[k]).abs() < 1e-10 * scale,
                        "θ = {theta}, field {f}: {v:?}, want {want:?}"
                    );
                }
            }
            assert!(count > 30, "{count}");
        }
    }
}

#[test]
fn the_corrected_viscous_term_is_rotation_invariant_and_conserves_momentum_pair_by_pair() {
    // On an irregular cloud (a lattice perturbed by ±0.4 Δx, volumes ±10 %) with a random
    // velocity, the pair forces m_i a_i are central with a symmetric coefficient, so their
    // sum and the sum of their torques vanish to round-off; and a rigid motion
    // u = U + ω × (x − x0) gives u_ij·r_ij = 0, so no force at all.
    let mut rng = Rng::new(7);
    let domain = open_box::<2>();
    let x = lattice(N, DX, 0.0, 0.4, &mut rng, &domain);
    let mut s = State::new(domain, x, |_, _| [0.0; 2], |_, _| RHO0, |_, _| 0.0);
    for i in 0..s.x.len() {
        s.u[i] = [rng.between(-1.0, 1.0), rng.between(-1.0, 1.0)];
        s.rho[i] = RHO0 * (1.0 + rng.between(-0.01, 0.01));
        s.volume[i] = DX * DX * (1.0 + rng.between(-0.1, 0.1));
    }
    let r = evaluate_with(&s, PLAIN, corrected());
    let (mut force, mut torque, mut size, mut lever) = ([0.0; 2], 0.0, 0.0, 0.0);
    for i in 0..s.x.len() {
        let m = s.mass(i);
        let f = [m * r.viscous[i][0], m * r.viscous[i][1]];
        force[0] += f[0];
        force[1] += f[1];
        torque += s.x[i][0] * f[1] - s.x[i][1] * f[0];
        size += f[0].hypot(f[1]);
        lever += s.x[i][0].hypot(s.x[i][1]) * f[0].hypot(f[1]);
    }
    assert!(size > 0.0);
    assert!(
        force[0].abs() < 1e-13 * size && force[1].abs() < 1e-13 * size,
        "net force {force:?} of {size}"
    );
    assert!(
        torque.abs() < 1e-13 * lever,
        "net torque {torque} of {lever}"
    );
    // the same cloud turning rigidly: the random shear's forces were `size`; these are
    // round-off
    let (u0, omega, c) = ([0.3, -0.2], 1.7, [0.5, 0.4]);
    for i in 0..s.x.len() {
        let x = s.x[i];
        s.u[i] = [u0[0] - omega * (x[1] - c[1]), u0[1] + omega * (x[0] - c[0])];
    }
    let rigid = evaluate_with(&s, PLAIN, corrected());
    for i in 0..s.x.len() {
        let m = s.mass(i);
        let v = rigid.viscous[i];
        assert!(
            m * v[0].hypot(v[1]) < 1e-12 * size,
            "rigid rotation: {v:?} at {i}"
        );
    }
}
