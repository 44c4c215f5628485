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
use crate::neighbours::NeighbourList;
use crate::pairs::{group_lists, padding_distance, pair_geometry_wide, Group, Image};
use crate::smoothing::Lengths;
use crate::vector::{smallest_eigenvalue_symmetric, Matrix, Vector};
use crate::wide::{by_groups, GroupPass, Path, Source, Steps, Wide, MAX_GROUP};
use rayon::prelude::*;
use std::marker::PhantomData;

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
    let pass = ShiftPass::<K, D, false, L> {
        inp,
        n: shift.len(),
        _kernel: PhantomData,
    };
    let g = Path::active().group();
    by_groups(&pass, shift.par_chunks_mut(g), |out, r| {
        for (o, r) in out.iter_mut().zip(r) {
            *o = r.0;
        }
    });
}

/// Computes the shifts δr_i and, from the same pairs, the smallest eigenvalue λ_i of
/// `L_i⁻¹ = Σ_j (r_j − r_i) ⊗ ∇_i W_ij V_j` (the free-surface indicator, docs/theory.md §6.1).
pub fn shifts_and_lambda<K: Kernel<D>, const D: usize, L: Lengths>(
    inp: &ShiftInputs<D, L>,
    shift: &mut [Vector<D>],
    lambda: &mut [f64],
) {
    let pass = ShiftPass::<K, D, true, L> {
        inp,
        n: shift.len(),
        _kernel: PhantomData,
    };
    let g = Path::active().group();
    by_groups(
        &pass,
        shift.par_chunks_mut(g).zip(lambda.par_chunks_mut(g)),
        |(out, l), r| {
            for ((o, l), r) in out.iter_mut().zip(l.iter_mut()).zip(r) {
                *o = r.0;
                *l = smallest_eigenvalue_symmetric(&r.1);
            }
        },
    );
}

/// The shifting pass over `n` destinations; with `TENSOR`, also `L_i⁻¹`.
struct ShiftPass<'a, 'b, K, const D: usize, const TENSOR: bool, L> {
    inp: &'a ShiftInputs<'b, D, L>,
    n: usize,
    _kernel: PhantomData<K>,
}

impl<K: Kernel<D>, const D: usize, const TENSOR: bool, L: Lengths> GroupPass
    for ShiftPass<'_, '_, K, D, TENSOR, L>
{
    type Out = (Vector<D>, Matrix<D>);

    #[inline(always)]
    fn group<V: Wide>(&self, first: usize) -> [Self::Out; MAX_GROUP] {
        shifts_of::<V, K, D, TENSOR, L>(self.inp, &Image::of(self.inp.domain), first, self.n)
    }
}

/// The shifts of destinations `first..first + V::GROUP` (of `n`) and, when `TENSOR`, their
/// tensors `L_i⁻¹` (zero otherwise).
#[inline(always)]
fn shifts_of<V: Wide, K: Kernel<D>, const D: usize, const TENSOR: bool, L: Lengths>(
    inp: &ShiftInputs<D, L>,
    image: &Image<D, V>,
    first: usize,
    n: usize,
) -> [(Vector<D>, Matrix<D>); MAX_GROUP] {
    let lengths = inp.lengths;
    let far = padding_distance::<K, D>(lengths.largest());
    let group = Group::<V, D>::of(first, n, &lengths, inp.x);
    let dest = |d: usize| group.dest(d);
    let (h_i, xi) = (group.h_i, group.xi);
    // 1/W(Δx) at each particle's own h and Δx
    let inverse_w_dx = V::per_destination(|d| 1.0 / K::value(lengths.spacing(dest(d)), h_i[d]));
    let r = V::splat(inp.r);
    let rho_i = V::per_destination(|d| inp.rho[dest(d)]);
    let z = V::splat(0.0);
    let mut s = [z; D];
    let mut m = [[z; D]; D];
    let lists = group_lists::<V>(inp.list, first, n);
    let sources = inp.x.len();
    let (xs, masses, rhos) = (
        Source::new(inp.x, sources),
        Source::new(inp.mass, sources),
        Source::new(inp.rho, sources),
    );
    let vols = TENSOR.then(|| Source::new(inp.volume, sources));
    for (lanes, pad) in Steps::<V, D>::of(&lists, sources) {
        let idx = &lanes;
        let (r_ij, _r2, w, f) =
            pair_geometry_wide::<K, D, L, V>(image, &xi, &xs, idx, &lengths, &h_i, pad, far);
        let ratio = w * inverse_w_dx;
        // n = 4 (the default) as two squarings, the same operations as integer_power
        let power = if inp.n == 4 {
            let r2 = ratio * ratio;
            r2 * r2
        } else {
            let p = ratio.to_array();
            V::from_fn(|l| integer_power(p[l], inp.n))
        };
        let mass = masses.at(idx);
        let rho_sum = rho_i + rhos.at(idx);
        let weight = (V::splat(1.0) + r * power) * f * mass / rho_sum;
        for k in 0..D {
            s[k] = s[k] + weight * r_ij[k];
        }
        if TENSOR {
            // (r_j − r_i) ⊗ ∇_i W_ij V_j = −r_ij ⊗ (f r_ij) V_j
            let fv = -(f * vols.as_ref().expect("volumes").at(idx));
            for p in 0..D {
                for q in 0..D {
                    m[p][q] = m[p][q] + fv * r_ij[p] * r_ij[q];
                }
            }
        }
    }
    let s = s.map(V::sums);
    let m = m.map(|row| row.map(V::sums));
    let mut out = [([0.0; D], [[0.0; D]; D]); MAX_GROUP];
    for (d, o) in out.iter_mut().enumerate().take(V::GROUP) {
        // CFL·Ma·(2h)²·φ at the particle's own h
        let h = h_i[d];
        let cfl_ma = inp.dt_u_max / h;
        let prefactor = cfl_ma * (2.0 * h) * (2.0 * h) * inp.factor;
        *o = (
            std::array::from_fn(|k| -prefactor * s[k][d]),
            std::array::from_fn(|p| std::array::from_fn(|q| m[p][q][d])),
        );
    }
    out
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
