//! What the per-term tests share: a seeded generator, lattices (periodic and perturbed, or in
//! an open box), neighbour lists built with no skin, and the brute-force kernel gradient the
//! reference sums use.

#![allow(dead_code)]

pub mod delta;

use delfin_core::neighbours::{NeighbourList, NeighbourSearch};
use delfin_core::{Domain, Kernel, ParticleSet};

/// xorshift64* (Vigna 2016): a fixed, platform-independent sequence, so every test sees the
/// same "random" lattice on every machine.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let v = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (v >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [a, b).
    pub fn between(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.uniform()
    }
}

/// `n^D` particles at the cell centres of the box `[lower, lower + n Δx)^D`, each coordinate
/// moved by a uniform random amount in `±perturb Δx` (and wrapped into the box when it is
/// periodic).
#[allow(clippy::needless_range_loop)] // the axis c also picks the index digit
pub fn lattice<const D: usize>(
    n: usize,
    dx: f64,
    lower: f64,
    perturb: f64,
    rng: &mut Rng,
    domain: &Domain<D>,
) -> Vec<[f64; D]> {
    let total = n.pow(D as u32);
    let mut x = Vec::with_capacity(total);
    for k in 0..total {
        let mut p = [0.0; D];
        let mut rest = k;
        for c in 0..D {
            let idx = rest % n;
            rest /= n;
            p[c] = lower + (idx as f64 + 0.5) * dx + perturb * dx * rng.between(-1.0, 1.0);
        }
        domain.wrap(&mut p);
        x.push(p);
    }
    x
}

/// The unit box, periodic along every axis.
pub fn unit_periodic<const D: usize>() -> Domain<D> {
    Domain::periodic([0.0; D], [1.0; D])
}

/// A box open along every axis, large enough to hold any lattice the tests build.
pub fn open_box<const D: usize>() -> Domain<D> {
    Domain {
        lower: [-2.0; D],
        upper: [3.0; D],
        periodic: [false; D],
    }
}

/// Neighbour lists within `radius` (no Verlet skin: exactly the pairs of the support, plus
/// those at the radius, where every kernel is zero).
pub fn neighbours<const D: usize>(
    x: &[[f64; D]],
    domain: &Domain<D>,
    radius: f64,
) -> NeighbourList {
    let mut search = NeighbourSearch::new(radius, 0.0);
    search.update(x, domain).expect("box large enough");
    search.list
}

/// `∇_i W_ij` from the kernel's radial derivative (not the pair loops' factor form), for the
/// brute-force reference sums.
pub fn grad_w<K: Kernel<D>, const D: usize>(r_ij: &[f64; D], h: f64) -> [f64; D] {
    let r = r_ij.iter().map(|v| v * v).sum::<f64>().sqrt();
    K::gradient(r_ij, r, h)
}

/// Every pair `(i, j ≠ i)` within the support, by brute force over all pairs: `(j, r_ij, r)`.
pub fn pairs_of<const D: usize>(
    x: &[[f64; D]],
    domain: &Domain<D>,
    i: usize,
    support: f64,
) -> Vec<(usize, [f64; D], f64)> {
    let mut v = Vec::new();
    for j in 0..x.len() {
        if j == i {
            continue;
        }
        let r_ij = domain.displacement(&x[i], &x[j]);
        let r = r_ij.iter().map(|v| v * v).sum::<f64>().sqrt();
        if r < support {
            v.push((j, r_ij, r));
        }
    }
    v
}

/// Largest absolute value of a component.
pub fn max_abs<const D: usize>(v: &[[f64; D]]) -> f64 {
    v.iter().flatten().fold(0.0, |m, x| m.max(x.abs()))
}

/// True for a lattice point at least `margin` inside the square `[lower, upper]^D`.
pub fn interior<const D: usize>(x: &[f64; D], lower: f64, upper: f64, margin: f64) -> bool {
    x.iter().all(|&c| c > lower + margin && c < upper - margin)
}

/// A periodic unit box of `nx × nx` particles, perturbed by a fixed irregular fifth of the
/// spacing, carrying the Taylor–Green velocity and pressure field at Re = 100.
pub fn vortex(nx: usize, h: f64) -> ParticleSet<2> {
    let dx = 1.0 / nx as f64;
    let two_pi = 2.0 * std::f64::consts::PI;
    let mut set = ParticleSet::with_capacity(nx * nx);
    for j in 0..nx {
        for i in 0..nx {
            let e = ((i * 7 + j * 13) % 11) as f64 / 11.0 - 0.5;
            let x = [
                (i as f64 + 0.5 + 0.2 * e) * dx,
                (j as f64 + 0.5 - 0.2 * e) * dx,
            ];
            let u = [
                -(two_pi * x[0]).cos() * (two_pi * x[1]).sin(),
                (two_pi * x[0]).sin() * (two_pi * x[1]).cos(),
            ];
            let p = -0.25 * ((2.0 * two_pi * x[0]).cos() + (2.0 * two_pi * x[1]).cos());
            let rho = 1.0 + p / 100.0;
            set.push(x, u, rho, p, rho * dx * dx, h, (j * nx + i) as u64);
        }
    }
    set
}
