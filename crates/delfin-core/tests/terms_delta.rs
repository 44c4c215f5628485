//! The δ-SPH family's rates pass, term by term (equations.md §2; `schemes/delta/rates.rs`):
//! continuity, the δ-term (density diffusion, with and without RDGC), momentum (the pressure
//! term, symmetric and with tensile-instability control) and viscosity, on small 2D lattices.
//!
//! Kinds of check: each output against a brute-force O(N²) sum written from equations.md;
//! conservation where the pair form is antisymmetric (Σ m du = 0, Σ V dρ = 0 to round-off on a
//! randomly perturbed periodic lattice); zero on uniform fields; and the continuum limit on
//! linear and quadratic fields on an unperturbed lattice, within the lattice's quadrature bias
//! (measured, quoted beside each threshold).

mod common;

use common::{grad_w, interior, lattice, neighbours, open_box, pairs_of, unit_periodic, Rng};
use delfin_core::schemes::delta::{
    rates, renormalised_density_gradient, RateInputs, RateOutputs, Viscosity,
};
use delfin_core::smoothing::Uniform;
use delfin_core::vector::inverse;
use delfin_core::{Domain, Kernel, WendlandC2};

type K = WendlandC2;
const N: usize = 16;
const DX: f64 = 1.0 / N as f64;
/// δ⁺-SPH's h = 2Δx (Sun et al. 2017 §2).
const H: f64 = 2.0 * DX;
const SUPPORT: f64 = 2.0 * H;
const RHO0: f64 = 1.0;
const C0: f64 = 10.0;
const NU: f64 = 0.01;

/// A fluid state on a lattice: positions, velocities, densities, pressures, volumes.
struct State {
    domain: Domain<2>,
    x: Vec<[f64; 2]>,
    u: Vec<[f64; 2]>,
    rho: Vec<f64>,
    p: Vec<f64>,
    volume: Vec<f64>,
}

impl State {
    /// The lattice with velocity, density and pressure from the given fields (mass ρ Δx²).
    fn new(
        domain: Domain<2>,
        x: Vec<[f64; 2]>,
        mut u: impl FnMut(usize, &[f64; 2]) -> [f64; 2],
        mut rho: impl FnMut(usize, &[f64; 2]) -> f64,
        mut p: impl FnMut(usize, &[f64; 2]) -> f64,
    ) -> Self {
        let u: Vec<_> = x.iter().enumerate().map(|(i, x)| u(i, x)).collect();
        let rho: Vec<_> = x.iter().enumerate().map(|(i, x)| rho(i, x)).collect();
        let p: Vec<_> = x.iter().enumerate().map(|(i, x)| p(i, x)).collect();
        // m = ρ Δx² with a random spread of masses would be as valid; V = m/ρ = Δx² here
        let volume = vec![DX * DX; x.len()];
        State {
            domain,
            x,
            u,
            rho,
            p,
            volume,
        }
    }

    /// A random perturbed periodic lattice (±`perturb` Δx) with random fields: u in ±1, ρ in
    /// ρ0 (1 ± 1 %), p in ±`p_spread` (around `p_mean`), random volumes (±10 %).
    fn random(seed: u64, perturb: f64, p_mean: f64, p_spread: f64) -> Self {
        let mut rng = Rng::new(seed);
        let domain = unit_periodic::<2>();
        let x = lattice(N, DX, 0.0, perturb, &mut rng, &domain);
        let n = x.len();
        let mut s = State::new(domain, x, |_, _| [0.0; 2], |_, _| RHO0, |_, _| 0.0);
        for i in 0..n {
            s.u[i] = [rng.between(-1.0, 1.0), rng.between(-1.0, 1.0)];
            s.rho[i] = RHO0 * (1.0 + rng.between(-0.01, 0.01));
            s.p[i] = p_mean + rng.between(-p_spread, p_spread);
            s.volume[i] = DX * DX * (1.0 + rng.between(-0.1, 0.1));
        }
        s
    }

    fn mass(&self, i: usize) -> f64 {
        self.rho[i] * self.volume[i]
    }
}

/// The switches and coefficients of one rates evaluation.
#[derive(Clone, Copy)]
struct Switches {
    rdgc: bool,
    tic: bool,
    delta: f64,
    body_force: [f64; 2],
}

const PLAIN: Switches = Switches {
    rdgc: false,
    tic: false,
    delta: 0.1,
    body_force: [0.0, 0.0],
};

/// du (pressure + body force), dρ (continuity), du (viscosity), dρ (δ-term).
struct Rates {
    du: Vec<[f64; 2]>,
    drho: Vec<f64>,
    viscous: Vec<[f64; 2]>,
    diffusion: Vec<f64>,
}

fn viscosity() -> Viscosity {
    // K = 2(d + 2) in 2D (equations.md §2)
    Viscosity::Physical {
        k_nu: 8.0 * NU,
        rho0: RHO0,
    }
}

/// The renormalised density gradient of the state, as the scheme computes it.
fn gradient(s: &State) -> Vec<[f64; 2]> {
    let list = neighbours(&s.x, &s.domain, SUPPORT);
    let mut g = vec![[0.0; 2]; s.x.len()];
    renormalised_density_gradient::<K, 2, Uniform>(
        &s.domain,
        &list,
        Uniform { h: H, dx: DX },
        &s.x,
        &s.volume,
        &s.rho,
        &mut g,
        None,
    );
    g
}

/// The scheme's rates pass on the state.
fn evaluate(s: &State, sw: Switches) -> Rates {
    let n = s.x.len();
    let list = neighbours(&s.x, &s.domain, SUPPORT);
    let grad_rho = if sw.rdgc {
        gradient(s)
    } else {
        vec![[0.0; 2]; n]
    };
    let inputs = RateInputs {
        domain: &s.domain,
        list: &list,
        lengths: Uniform { h: H, dx: DX },
        x: &s.x,
        u: &s.u,
        rho: &s.rho,
        p: &s.p,
        volume: &s.volume,
        grad_rho: &grad_rho,
        rdgc: sw.rdgc,
        tic: sw.tic,
        lambda: None,
        delta: sw.delta,
        c0: C0,
        viscosity: viscosity(),
        body_force: sw.body_force,
    };
    let mut r = Rates {
        du: vec![[0.0; 2]; n],
        drho: vec![0.0; n],
        viscous: vec![[0.0; 2]; n],
        diffusion: vec![0.0; n],
    };
    rates::<K, 2, true, Uniform>(
        &inputs,
        RateOutputs {
            du: &mut r.du,
            drho: &mut r.drho,
            diffusive_du: &mut r.viscous,
            diffusive_drho: &mut r.diffusion,
        },
    );
    r
}

/// The same four rates by brute force over all pairs, written from equations.md §2 (the
/// gradient from its definition with an explicit inverse of L_i⁻¹).
fn reference(s: &State, sw: Switches) -> Rates {
    let n = s.x.len();
    let all: Vec<_> = (0..n)
        .map(|i| pairs_of(&s.x, &s.domain, i, SUPPORT))
        .collect();
    let mut grad = vec![[0.0; 2]; n];
    if sw.rdgc {
        for i in 0..n {
            let mut b = [[0.0; 2]; 2];
            let mut g = [0.0; 2];
            for &(j, r_ij, _) in &all[i] {
                let dw = grad_w::<K, 2>(&r_ij, H);
                for p in 0..2 {
                    for q in 0..2 {
                        b[p][q] += -r_ij[p] * dw[q] * s.volume[j];
                    }
                    g[p] += (s.rho[j] - s.rho[i]) * dw[p] * s.volume[j];
                }
            }
            let l = inverse(&b).unwrap();
            grad[i] = [
                l[0][0] * g[0] + l[0][1] * g[1],
                l[1][0] * g[0] + l[1][1] * g[1],
            ];
        }
    }
    let mut r = Rates {
        du: vec![[0.0; 2]; n],
        drho: vec![0.0; n],
        viscous: vec![[0.0; 2]; n],
        diffusion: vec![0.0; n],
    };
    for i in 0..n {
        let (mut div, mut psi_sum, mut pres, mut visc) = (0.0, 0.0, [0.0; 2], [0.0; 2]);
        for &(j, r_ij, r) in &all[i] {
            let dw = grad_w::<K, 2>(&r_ij, H);
            let v = s.volume[j];
            let r_ji = [-r_ij[0], -r_ij[1]];
            let u_ji = [s.u[j][0] - s.u[i][0], s.u[j][1] - s.u[i][1]];
            div += (u_ji[0] * dw[0] + u_ji[1] * dw[1]) * v;
            let correction =
                (grad[i][0] + grad[j][0]) * r_ji[0] + (grad[i][1] + grad[j][1]) * r_ji[1];
            let psi = 2.0 * (s.rho[j] - s.rho[i]) - correction;
            psi_sum += psi * (r_ji[0] * dw[0] + r_ji[1] * dw[1]) / (r * r) * v;
            let f_ij = if sw.tic && s.p[i] < 0.0 {
                s.p[j] - s.p[i]
            } else {
                s.p[j] + s.p[i]
            };
            let pi_ij = (u_ji[0] * r_ji[0] + u_ji[1] * r_ji[1]) / (r * r);
            for k in 0..2 {
                pres[k] += f_ij * dw[k] * v;
                visc[k] += pi_ij * dw[k] * v;
            }
        }
        r.drho[i] = -s.rho[i] * div;
        r.diffusion[i] = sw.delta * H * C0 * psi_sum;
        for k in 0..2 {
            r.du[i][k] = -pres[k] / s.rho[i] + sw.body_force[k];
            r.viscous[i][k] = 8.0 * NU * (RHO0 / s.rho[i]) * visc[k];
        }
    }
    r
}

/// Largest |a − b| over the particles, against the largest |b|.
fn mismatch(a: &[f64], b: &[f64]) -> (f64, f64) {
    let d = a
        .iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    (d, b.iter().fold(0.0f64, |m, y| m.max(y.abs())))
}

fn components(v: &[[f64; 2]], k: usize) -> Vec<f64> {
    v.iter().map(|a| a[k]).collect()
}

#[test]
fn every_rate_matches_the_brute_force_sums_of_equations_md() {
    // negative and positive pressures, so that TIC takes both branches
    let s = State::random(1, 0.25, 0.0, 2.0);
    for (rdgc, tic) in [(false, false), (true, false), (true, true)] {
        let sw = Switches {
            rdgc,
            tic,
            delta: 0.1,
            body_force: [0.3, -9.81],
        };
        let (a, b) = (evaluate(&s, sw), reference(&s, sw));
        let checks = [
            ("continuity", mismatch(&a.drho, &b.drho)),
            ("δ-term", mismatch(&a.diffusion, &b.diffusion)),
            (
                "pressure x",
                mismatch(&components(&a.du, 0), &components(&b.du, 0)),
            ),
            (
                "pressure y",
                mismatch(&components(&a.du, 1), &components(&b.du, 1)),
            ),
            (
                "viscous x",
                mismatch(&components(&a.viscous, 0), &components(&b.viscous, 0)),
            ),
            (
                "viscous y",
                mismatch(&components(&a.viscous, 1), &components(&b.viscous, 1)),
            ),
        ];
        for (name, (d, scale)) in checks {
            // the two differ only in summation order and in F = W'/r against W' r/r: ~50
            // terms of a few ulps each; 1e-12 of the largest value is ~5000 ulps
            assert!(
                scale > 0.0 && d <= 1e-12 * scale,
                "{name} (rdgc {rdgc}, tic {tic}): {d:e} of {scale:e}"
            );
        }
    }
}

/// Σ over particles of |the terms| that make up `f`, to scale the round-off of a sum that
/// should cancel.
fn magnitude(v: &[[f64; 2]], w: impl Fn(usize) -> f64) -> f64 {
    v.iter()
        .enumerate()
        .map(|(i, a)| w(i) * a[0].hypot(a[1]))
        .sum()
}

#[test]
fn the_symmetric_pressure_and_viscous_terms_conserve_momentum_and_tic_does_not() {
    // pressures of both signs about a mean, random masses, volumes and velocities
    let s = State::random(2, 0.25, 0.5, 2.0);
    let plain = evaluate(&s, PLAIN);
    let tic = evaluate(&s, Switches { tic: true, ..PLAIN });
    let total = |v: &[[f64; 2]]| {
        let mut t = [0.0; 2];
        for (i, a) in v.iter().enumerate() {
            for k in 0..2 {
                t[k] += s.mass(i) * a[k];
            }
        }
        t[0].hypot(t[1])
    };
    for (name, v) in [("pressure", &plain.du), ("viscosity", &plain.viscous)] {
        let scale = magnitude(v, |i| s.mass(i));
        // m_i (p_i + p_j)/ρ_i ∇_i W_ij V_j = V_i V_j (p_i + p_j) ∇_i W_ij is antisymmetric in
        // (i, j), and so is V_i V_j π_ij ∇_i W_ij: the sum cancels pair by pair up to the
        // round-off of N sums of ~50 terms; 1e-13 of Σ|m du| is ~500 ulps of it
        assert!(
            total(v) < 1e-13 * scale,
            "{name}: Σ m du = {:e} of {scale:e}",
            total(v)
        );
    }
    // TIC (p_j − p_i where p_i < 0) breaks the antisymmetry: the same measure is O(1)
    let scale = magnitude(&tic.du, |i| s.mass(i));
    assert!(
        total(&tic.du) > 1e-3 * scale,
        "TIC: Σ m du = {:e}",
        total(&tic.du)
    );
}

#[test]
fn the_delta_term_only_redistributes_mass() {
    let s = State::random(3, 0.25, 0.0, 1.0);
    for rdgc in [false, true] {
        let r = evaluate(&s, Switches { rdgc, ..PLAIN });
        // ψ_ij = −ψ_ji and (r_ji·∇_i W_ij)/r² V_i V_j is symmetric, so Σ_i V_i dρ_i = 0
        let sum: f64 = r.diffusion.iter().zip(&s.volume).map(|(d, v)| d * v).sum();
        let scale: f64 = r
            .diffusion
            .iter()
            .zip(&s.volume)
            .map(|(d, v)| (d * v).abs())
            .sum();
        assert!(
            scale > 0.0 && sum.abs() < 1e-13 * scale,
            "rdgc {rdgc}: {sum:e} of {scale:e}"
        );
    }
}

#[test]
fn uniform_fields_give_zero_rates() {
    // a uniform translation, density and pressure on a perturbed periodic lattice: every
    // difference term vanishes exactly (u_j − u_i = 0, ρ_j − ρ_i = 0, hence ⟨∇ρ⟩ = 0)
    let mut rng = Rng::new(4);
    let domain = unit_periodic::<2>();
    let x = lattice(N, DX, 0.0, 0.25, &mut rng, &domain);
    let s = State::new(domain, x, |_, _| [0.3, -0.7], |_, _| 1.02, |_, _| 2.0);
    let r = evaluate(
        &s,
        Switches {
            rdgc: true,
            tic: true,
            ..PLAIN
        },
    );
    for i in 0..s.x.len() {
        assert_eq!(r.drho[i], 0.0, "continuity at {i}");
        assert_eq!(r.diffusion[i], 0.0, "δ-term at {i}");
        assert_eq!(r.viscous[i], [0.0, 0.0], "viscosity at {i}");
    }
    // the pressure term of a uniform p vanishes only where the lattice is symmetric: on the
    // unperturbed periodic lattice the pairs at ±r cancel to round-off
    let x = lattice(N, DX, 0.0, 0.0, &mut rng, &domain);
    let s = State::new(domain, x, |_, _| [0.0; 2], |_, _| 1.0, |_, _| 2.0);
    let r = evaluate(&s, PLAIN);
    // one pair term is 2p|∇W|V ~ 2·2·(5σ/h²·r)·Δx² ~ 10; 1e-12 is ~1e-13 of it
    assert!(
        common::max_abs(&r.du) < 1e-12,
        "{:e}",
        common::max_abs(&r.du)
    );
}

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

#[test]
fn the_kernel_gradient_of_the_reference_agrees_with_the_factor_form() {
    // guards the reference sums themselves: ∇W from W'(r) r/r equals F r_ij
    for &r in &[0.01, 0.05, 0.1, 0.2] {
        let r_ij = [0.6 * r, 0.8 * r];
        let g = grad_w::<K, 2>(&r_ij, H);
        let (_, f) = <K as Kernel<2>>::value_and_factor(r, H);
        for k in 0..2 {
            assert!(
                (g[k] - f * r_ij[k]).abs() <= 1e-13 * g[k].abs().max(1e-300),
                "{r}"
            );
        }
    }
}
