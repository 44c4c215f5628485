//! The δ family's auxiliary passes, term by term (docs/theory.md §3.3, §5–6): the renormalisation tensor
//! and renormalised density gradient (`schemes/delta/renormalisation.rs`), the free-surface
//! indicator λ, and the particle shifting technique (`schemes/delta/shifting.rs`), on small 2D
//! lattices with Wendland C2 at h = 2Δx.

// index loops over the dimension mirror the papers' component notation, as in the library
#![allow(clippy::needless_range_loop)]

use crate::common;

use common::{grad_w, lattice, neighbours, open_box, pairs_of, unit_periodic, Rng};
use delfin_core::schemes::delta::{
    renormalised_density_gradient, shifts, shifts_and_lambda, ShiftInputs,
};
use delfin_core::smoothing::Uniform;
use delfin_core::{Domain, Kernel, WendlandC2};

type K = WendlandC2;
const N: usize = 16;
const DX: f64 = 1.0 / N as f64;
const H: f64 = 2.0 * DX;
const SUPPORT: f64 = 2.0 * H;
const LENGTHS: Uniform = Uniform { h: H, dx: DX };
/// δ⁺-SPH's R = 0.2, n = 4 (Monaghan 2000) and the default prefactor φ = 2 (docs/theory.md §5.2).
const R: f64 = 0.2;
const POWER: i32 = 4;
const FACTOR: f64 = 2.0;
/// Δt U_max of a typical step (Δt = 1.5 h/c0 at c0 = 10, U_max = 1).
const DT_U_MAX: f64 = 1.5 * H / 10.0;

struct Cloud {
    domain: Domain<2>,
    x: Vec<[f64; 2]>,
    rho: Vec<f64>,
    mass: Vec<f64>,
    volume: Vec<f64>,
}

/// `x` with random densities ρ0 (1 ± 1 %) and masses (Δx² ± 10 %) when `random`, else ρ0 and
/// Δx².
fn cloud(domain: Domain<2>, x: Vec<[f64; 2]>, rng: &mut Rng, random: bool) -> Cloud {
    let n = x.len();
    let (mut rho, mut mass) = (vec![1.0; n], vec![DX * DX; n]);
    if random {
        for i in 0..n {
            rho[i] = 1.0 + rng.between(-0.01, 0.01);
            mass[i] = DX * DX * (1.0 + rng.between(-0.1, 0.1));
        }
    }
    let volume = mass.iter().zip(&rho).map(|(m, r)| m / r).collect();
    Cloud {
        domain,
        x,
        rho,
        mass,
        volume,
    }
}

/// The scheme's shifts (and λ from the same pairs).
fn shifts_of(c: &Cloud) -> (Vec<[f64; 2]>, Vec<f64>) {
    let list = neighbours(&c.x, &c.domain, SUPPORT);
    let inputs = ShiftInputs {
        domain: &c.domain,
        list: &list,
        lengths: LENGTHS,
        x: &c.x,
        rho: &c.rho,
        mass: &c.mass,
        volume: &c.volume,
        dt_u_max: DT_U_MAX,
        factor: FACTOR,
        r: R,
        n: POWER,
    };
    let mut s = vec![[0.0; 2]; c.x.len()];
    let mut lambda = vec![0.0; c.x.len()];
    shifts_and_lambda::<K, 2, Uniform>(&inputs, &mut s, &mut lambda);
    // the plain pass gives the same shifts
    let mut plain = vec![[0.0; 2]; c.x.len()];
    shifts::<K, 2, Uniform>(&inputs, &mut plain);
    assert_eq!(s, plain);
    (s, lambda)
}

/// `δr_i = −CFL·Ma (2h)² φ Σ_j [1 + R (W_ij/W(Δx))ⁿ] ∇_i W_ij m_j/(ρ_i + ρ_j)`, CFL·Ma = Δt U_max/h,
/// by brute force (docs/theory.md §5.1).
fn reference_shifts(c: &Cloud) -> Vec<[f64; 2]> {
    let w_dx = <K as Kernel<2>>::value(DX, H);
    let prefactor = DT_U_MAX / H * (2.0 * H) * (2.0 * H) * FACTOR;
    (0..c.x.len())
        .map(|i| {
            let mut s = [0.0; 2];
            for (j, r_ij, r) in pairs_of(&c.x, &c.domain, i, SUPPORT) {
                let w = <K as Kernel<2>>::value(r, H);
                let weight = 1.0 + R * (w / w_dx).powi(POWER);
                let dw = grad_w::<K, 2>(&r_ij, H);
                for k in 0..2 {
                    s[k] -= prefactor * weight * dw[k] * c.mass[j] / (c.rho[i] + c.rho[j]);
                }
            }
            s
        })
        .collect()
}

#[test]
fn shifts_match_the_brute_force_sum_and_keep_the_centre_of_mass() {
    let mut rng = Rng::new(11);
    let domain = unit_periodic::<2>();
    let x = lattice(N, DX, 0.0, 0.25, &mut rng, &domain);
    let c = cloud(domain, x, &mut rng, true);
    let (s, _) = shifts_of(&c);
    let want = reference_shifts(&c);
    let scale = common::max_abs(&want);
    // summation order and F = W'/r against W' r/r differ: 1e-12 of the largest is ~5000 ulps
    for i in 0..s.len() {
        for k in 0..2 {
            assert!(
                (s[i][k] - want[i][k]).abs() < 1e-12 * scale,
                "{i}: {:?} {:?}",
                s[i],
                want[i]
            );
        }
    }
    // the pair weight [1 + R(W/W(Δx))ⁿ] m_i m_j/(ρ_i + ρ_j) is symmetric and ∇_i W_ij
    // antisymmetric, so Σ m_i δr_i = 0: shifting does not move the centre of mass (uniform h,
    // one prefactor); round-off of N sums of ~50 terms, 1e-13 of Σ m|δr| is ~500 ulps of it
    let mut total = [0.0; 2];
    let mut magnitude = 0.0;
    for i in 0..s.len() {
        for k in 0..2 {
            total[k] += c.mass[i] * s[i][k];
        }
        magnitude += c.mass[i] * s[i][0].hypot(s[i][1]);
    }
    assert!(magnitude > 0.0);
    assert!(
        total[0].hypot(total[1]) < 1e-13 * magnitude,
        "Σ m δr = {total:?} of {magnitude:e}"
    );
}

#[test]
fn a_regular_lattice_is_not_shifted_and_a_displaced_particle_is_pushed_back() {
    let mut rng = Rng::new(0);
    let domain = unit_periodic::<2>();
    let x = lattice(N, DX, 0.0, 0.0, &mut rng, &domain);
    let c = cloud(domain, x, &mut rng, false);
    let (s, _) = shifts_of(&c);
    // one pair term is ~ prefactor |∇W| m/2ρ ~ 4e-2 here; the ±r pairs cancel to round-off
    // (measured 6.8e-18, a few ulps of one term)
    assert!(common::max_abs(&s) < 1e-16, "{:e}", common::max_abs(&s));
    // particle k moved by d = (0.2, −0.1) Δx: its shift points back (δr·d < 0), it is smaller
    // than the displacement (no overshoot at this Δt U_max), and it is what the brute-force
    // sum gives
    let k = N * (N / 2) + N / 2;
    let d = [0.2 * DX, -0.1 * DX];
    let mut x = c.x.clone();
    x[k] = [x[k][0] + d[0], x[k][1] + d[1]];
    let c = cloud(domain, x, &mut rng, false);
    let (s, _) = shifts_of(&c);
    let want = reference_shifts(&c);
    let dot = s[k][0] * d[0] + s[k][1] * d[1];
    let norm = s[k][0].hypot(s[k][1]);
    assert!(
        dot < -0.9 * norm * d[0].hypot(d[1]),
        "shift {:?} against d {d:?}",
        s[k]
    );
    assert!(norm < d[0].hypot(d[1]), "{norm:e}");
    for a in 0..2 {
        assert!((s[k][a] - want[k][a]).abs() < 1e-12 * norm);
    }
}

#[test]
fn the_renormalised_gradient_is_exact_for_linear_fields_and_zero_for_uniform_ones() {
    let mut rng = Rng::new(12);
    let domain = open_box::<2>();
    // an open, randomly perturbed lattice: every particle, the edges and corners included
    let x = lattice(12, DX, 0.0, 0.3, &mut rng, &domain);
    let c = cloud(domain, x, &mut rng, true);
    let list = neighbours(&c.x, &domain, SUPPORT);
    let g = [0.7, -1.3];
    for (name, field) in [("linear", 1.0), ("uniform", 0.0)] {
        let rho: Vec<f64> =
            c.x.iter()
                .map(|x| 1.0 + field * (g[0] * x[0] + g[1] * x[1]))
                .collect();
        let mut grad = vec![[0.0; 2]; c.x.len()];
        renormalised_density_gradient::<K, 2, Uniform>(
            &domain, &list, LENGTHS, &c.x, &c.volume, &rho, &mut grad, None,
        );
        for (i, gi) in grad.iter().enumerate() {
            for a in 0..2 {
                if field == 0.0 {
                    // ρ_j − ρ_i = 0 in every pair
                    assert_eq!(gi[a], 0.0, "{name} at {i}");
                } else {
                    // L_i is the exact inverse of the tensor the raw gradient carries, so the
                    // linear field's gradient comes back to the conditioning of L_i (corner
                    // particles, λ ~ 0.3) times ~1e-14
                    assert!(
                        (gi[a] - g[a]).abs() < 1e-11,
                        "{name} at {i} ({:?}): {gi:?}",
                        c.x[i]
                    );
                }
            }
        }
    }
}

#[test]
fn lambda_is_the_lattice_moment_inside_and_drops_at_a_free_edge() {
    let mut rng = Rng::new(0);
    let domain = open_box::<2>();
    let n = 16;
    let x = lattice(n, DX, 0.0, 0.0, &mut rng, &domain);
    let c = cloud(domain, x, &mut rng, false);
    let (_, lambda) = shifts_of(&c);
    // the density-gradient pass computes the same λ from the same tensor
    let list = neighbours(&c.x, &domain, SUPPORT);
    let mut grad = vec![[0.0; 2]; c.x.len()];
    let mut lambda2 = vec![0.0; c.x.len()];
    renormalised_density_gradient::<K, 2, Uniform>(
        &domain,
        &list,
        LENGTHS,
        &c.x,
        &c.volume,
        &c.rho,
        &mut grad,
        Some(&mut lambda2),
    );
    // the second moment of the full lattice, −Σ F s_x² V: 1 − 8.0e-4 for Wendland C2 at
    // h = 2Δx (measured in terms_delta_lattice.rs)
    let full = 1.0 - 8.0e-4;
    let side = n as f64 * DX;
    let (mut inside, mut edge) = (0, 0);
    for i in 0..c.x.len() {
        assert!((lambda[i] - lambda2[i]).abs() < 1e-14);
        let x = c.x[i];
        let depth = x[0].min(x[1]).min(side - x[0]).min(side - x[1]);
        if depth > SUPPORT {
            inside += 1;
            // a full support: λ is the moment (to its 4 significant figures, 1e-4)
            assert!((lambda[i] - full).abs() < 1e-4, "λ {} at {x:?}", lambda[i]);
        } else if depth < DX {
            edge += 1;
            // the first row sees about half a support: λ ~ 1/2, below the 0.75 above which
            // docs/theory.md §6.3 calls a particle interior (measured: 0.4996 along an edge, 0.21
            // at a corner)
            assert!(lambda[i] < 0.55, "λ {} at the edge {x:?}", lambda[i]);
        }
    }
    assert!(inside > 20 && edge > 20);
}
