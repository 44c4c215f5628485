//! Renormalisation tensor and renormalised density gradient.
//!
//! Sun, Colagrossi, Marrone & Zhang (2017), CMAME 315:25, Eq. 6–7 (after Randles & Libersky
//! 1996; Antuono et al. 2010): `L_i = [Σ_j (r_j − r_i) ⊗ ∇_i W_ij V_j]⁻¹` and
//! `⟨∇ρ⟩_i = Σ_j (ρ_j − ρ_i) L_i ∇_i W_ij V_j`. A particle whose tensor is singular (too few
//! neighbours) falls back to L_i = I. The kernel takes each pair's `h_ij` (`smoothing.rs`).

use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::lanes::F64x2;
use crate::neighbours::NeighbourList;
use crate::pairs::{for_each_neighbour_pair, padding_distance, pair_geometry_x2, Image};
use crate::smoothing::Lengths;
use crate::vector::{identity, inverse, mat_vec, smallest_eigenvalue_symmetric, Matrix, Vector};
use rayon::prelude::*;

/// Fills `grad_rho` with ⟨∇ρ⟩_i, accumulating the tensor sum and the raw gradient in one pass
/// over the pairs (both share the pair's geometry; `L_i` is only ever needed by particle `i`
/// itself, so it is inverted in registers and never stored). With `lambda`, also the smallest
/// eigenvalue λ_i of `L_i⁻¹` (the free-surface indicator of docs/theory.md §6.1; ~1 inside the
/// fluid).
#[allow(clippy::too_many_arguments)]
pub fn renormalised_density_gradient<K: Kernel<D>, const D: usize, L: Lengths>(
    domain: &Domain<D>,
    list: &NeighbourList,
    lengths: L,
    x: &[Vector<D>],
    volume: &[f64],
    rho: &[f64],
    grad_rho: &mut [Vector<D>],
    lambda: Option<&mut [f64]>,
) {
    let image = Image::of(domain);
    let a = PassArrays {
        list,
        lengths,
        x,
        volume,
        rho,
    };
    match lambda {
        None => grad_rho
            .par_iter_mut()
            .enumerate()
            .for_each(|(i, g_i)| *g_i = gradient_of::<K, D, L>(&a, &image, i).0),
        Some(lambda) => grad_rho
            .par_iter_mut()
            .zip(lambda.par_iter_mut())
            .enumerate()
            .for_each(|(i, (g_i, l_i))| {
                let (g, b) = gradient_of::<K, D, L>(&a, &image, i);
                *g_i = g;
                *l_i = smallest_eigenvalue_symmetric(&b);
            }),
    }
}

struct PassArrays<'a, const D: usize, L> {
    list: &'a NeighbourList,
    lengths: L,
    x: &'a [Vector<D>],
    volume: &'a [f64],
    rho: &'a [f64],
}

/// ⟨∇ρ⟩_i and `L_i⁻¹` of particle `i`.
#[inline(always)]
fn gradient_of<K: Kernel<D>, const D: usize, L: Lengths>(
    a: &PassArrays<D, L>,
    image: &Image<D>,
    i: usize,
) -> (Vector<D>, Matrix<D>) {
    let (x, volume, rho, lengths) = (a.x, a.volume, a.rho, a.lengths);
    let far = padding_distance::<K, D>(lengths.largest());
    let h_i = lengths.of(i);
    let xi = &x[i];
    let rho_i = F64x2::splat(rho[i]);
    let z = F64x2::splat(0.0);
    let mut b = [[z; D]; D];
    let mut g = [z; D];
    for_each_neighbour_pair(a.list.of(i), |ja, jb, pad| {
        let h = lengths.pair_lanes(h_i, ja, jb);
        let (r_ij, _r2, _w, f) =
            pair_geometry_x2::<K, D, L>(image, xi, &x[ja], &x[jb], h, pad.then_some(far));
        let fv = f * F64x2::new(volume[ja], volume[jb]);
        // (r_j − r_i) ⊗ ∇_i W_ij V_j = −r_ij ⊗ (f r_ij) V_j
        let s = -fv;
        for p in 0..D {
            for c in 0..D {
                b[p][c] = b[p][c] + s * r_ij[p] * r_ij[c];
            }
        }
        // (ρ_j − ρ_i) ∇_i W_ij V_j
        let t = (F64x2::new(rho[ja], rho[jb]) - rho_i) * fv;
        for k in 0..D {
            g[k] = g[k] + t * r_ij[k];
        }
    });
    let b = b.map(|row| row.map(F64x2::sum));
    let g = g.map(F64x2::sum);
    let l = inverse(&b).unwrap_or_else(identity::<D>);
    (mat_vec(&l, &g), b)
}
