//! The δ-SPH family's rates pass, term by term (docs/theory.md §3–4; `schemes/delta/rates.rs`):
//! continuity, the δ-term (density diffusion, with and without RDGC), momentum (the pressure
//! term, symmetric and with tensile-instability control) and viscosity, on small 2D lattices.
//!
//! Here: each output against a brute-force O(N²) sum written from docs/theory.md §3–4; conservation
//! where the pair form is antisymmetric (Σ m du = 0, Σ V dρ = 0 to round-off on a randomly
//! perturbed periodic lattice); zero on uniform fields. The continuum limits on linear and
//! quadratic fields are in `terms_delta_lattice.rs`.

// index loops over the dimension mirror the papers' component notation, as in the library
#![allow(clippy::needless_range_loop)]

use crate::common;

use common::delta::*;
use common::{grad_w, lattice, unit_periodic, Rng};
use delfin_core::Kernel;

#[test]
fn every_rate_matches_the_brute_force_sums_of_the_theory() {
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
