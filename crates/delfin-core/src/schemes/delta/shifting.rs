//! Particle shifting technique of δ⁺-SPH.
//!
//! Sun, Colagrossi, Marrone & Zhang (2017), CMAME 315:25, Eq. 10 (anti-clustering term after
//! Monaghan 2000): `δr_i = −CFL·Ma·(2h)² Σ_j [1 + R (W_ij/W(Δx))ⁿ] ∇_i W_ij · φ m_j/(ρ_i + ρ_j)`
//! with `CFL·Ma = Δt U_max / h`, R = 0.2, n = 4, and φ the prefactor (1 or 2) whose
//! transcription is ambiguous (docs/theory.md §5.2). Applied after each step to positions only.
//! The kernel takes each pair's `h_ij`; `h` and `Δx` outside the sum are the particle's own
//! (`smoothing.rs`).

use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::lanes::F64x2;
use crate::neighbours::NeighbourList;
use crate::pairs::{for_each_neighbour_pair, padding_distance, pair_geometry_x2, Image};
use crate::smoothing::Lengths;
use crate::vector::{smallest_eigenvalue_symmetric, Matrix, Vector};
use rayon::prelude::*;

/// Inputs of the shifting pass.
pub struct ShiftInputs<'a, const D: usize, L> {
    /// Box.
    pub domain: &'a Domain<D>,
    /// Neighbour lists.
    pub list: &'a NeighbourList,
    /// Smoothing lengths.
    pub lengths: L,
    /// Positions.
    pub x: &'a [Vector<D>],
    /// Densities.
    pub rho: &'a [f64],
    /// Masses.
    pub mass: &'a [f64],
    /// Volumes V = m/ρ (read only by [`shifts_and_lambda`]).
    pub volume: &'a [f64],
    /// `Δt U_max`, so that `CFL·Ma = Δt U_max / h_i`.
    pub dt_u_max: f64,
    /// The prefactor φ.
    pub factor: f64,
    /// R.
    pub r: f64,
    /// n.
    pub n: i32,
}

/// Computes the shifts δr_i.
pub fn shifts<K: Kernel<D>, const D: usize, L: Lengths>(
    inp: &ShiftInputs<D, L>,
    shift: &mut [Vector<D>],
) {
    let image = Image::of(inp.domain);
    shift.par_iter_mut().enumerate().for_each(|(i, s_i)| {
        *s_i = shift_of::<K, D, false, L>(inp, &image, i).0;
    });
}

/// Computes the shifts δr_i and, from the same pairs, the smallest eigenvalue λ_i of
/// `L_i⁻¹ = Σ_j (r_j − r_i) ⊗ ∇_i W_ij V_j` (the free-surface indicator, docs/theory.md §6.1).
pub fn shifts_and_lambda<K: Kernel<D>, const D: usize, L: Lengths>(
    inp: &ShiftInputs<D, L>,
    shift: &mut [Vector<D>],
    lambda: &mut [f64],
) {
    let image = Image::of(inp.domain);
    shift
        .par_iter_mut()
        .zip(lambda.par_iter_mut())
        .enumerate()
        .for_each(|(i, (s_i, l_i))| {
            let (s, m) = shift_of::<K, D, true, L>(inp, &image, i);
            *s_i = s;
            *l_i = smallest_eigenvalue_symmetric(&m);
        });
}

/// The shift of particle `i` and, when `TENSOR`, its tensor `L_i⁻¹` (zero otherwise).
#[inline(always)]
fn shift_of<K: Kernel<D>, const D: usize, const TENSOR: bool, L: Lengths>(
    inp: &ShiftInputs<D, L>,
    image: &Image<D>,
    i: usize,
) -> (Vector<D>, Matrix<D>) {
    let lengths = inp.lengths;
    let far = padding_distance::<K, D>(lengths.largest());
    let h_i = lengths.of(i);
    // CFL·Ma·(2h)²·φ and 1/W(Δx) at the particle's own h and Δx
    let cfl_ma = inp.dt_u_max / h_i;
    let prefactor = cfl_ma * (2.0 * h_i) * (2.0 * h_i) * inp.factor;
    let inverse_w_dx = 1.0 / K::value(lengths.spacing(i), h_i);
    let (inverse_w_dx, r) = (F64x2::splat(inverse_w_dx), F64x2::splat(inp.r));
    let xi = &inp.x[i];
    let rho_i = F64x2::splat(inp.rho[i]);
    let z = F64x2::splat(0.0);
    let mut s = [z; D];
    let mut m = [[z; D]; D];
    for_each_neighbour_pair(inp.list.of(i), |a, b, pad| {
        let h = lengths.pair_lanes(h_i, a, b);
        let (r_ij, _r2, w, f) =
            pair_geometry_x2::<K, D, L>(image, xi, &inp.x[a], &inp.x[b], h, pad.then_some(far));
        let ratio = w * inverse_w_dx;
        // n = 4 (the default) as two squarings, the same operations as integer_power
        let power = if inp.n == 4 {
            let r2 = ratio * ratio;
            r2 * r2
        } else {
            let [p0, p1] = ratio.to_array();
            F64x2::new(integer_power(p0, inp.n), integer_power(p1, inp.n))
        };
        let mass = F64x2::new(inp.mass[a], inp.mass[b]);
        let rho_sum = rho_i + F64x2::new(inp.rho[a], inp.rho[b]);
        let weight = (F64x2::splat(1.0) + r * power) * f * mass / rho_sum;
        for k in 0..D {
            s[k] = s[k] + weight * r_ij[k];
        }
        if TENSOR {
            // (r_j − r_i) ⊗ ∇_i W_ij V_j = −r_ij ⊗ (f r_ij) V_j
            let fv = -(f * F64x2::new(inp.volume[a], inp.volume[b]));
            for p in 0..D {
                for q in 0..D {
                    m[p][q] = m[p][q] + fv * r_ij[p] * r_ij[q];
                }
            }
        }
    });
    let mut out = [0.0; D];
    for k in 0..D {
        out[k] = -prefactor * s[k].sum();
    }
    (out, m.map(|row| row.map(F64x2::sum)))
}

/// `x^n` by repeated squaring, inlined in the pair loop. The same sequence of multiplications as
/// the runtime's `powi` (compiler-rt's `__powidf2`), so results are unchanged, without a call
/// per pair.
#[inline(always)]
fn integer_power(mut x: f64, mut n: i32) -> f64 {
    let reciprocal = n < 0;
    let mut r = 1.0;
    loop {
        if n & 1 != 0 {
            r *= x;
        }
        n /= 2;
        if n == 0 {
            break;
        }
        x *= x;
    }
    if reciprocal {
        1.0 / r
    } else {
        r
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn integer_power_matches_powi() {
        for &x in &[0.0, 0.3, 0.6328, 1.0, 1.7] {
            for n in -3..9 {
                assert_eq!(
                    super::integer_power(x, n).to_bits(),
                    x.powi(n).to_bits(),
                    "{x}^{n}"
                );
            }
        }
    }
}
