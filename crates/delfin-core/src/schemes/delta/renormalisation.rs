//! Renormalisation tensor and renormalised density gradient.
//!
//! Sun, Colagrossi, Marrone & Zhang (2017), CMAME 315:25, Eq. 6–7 (after Randles & Libersky
//! 1996; Antuono et al. 2010): `L_i = [Σ_j (r_j − r_i) ⊗ ∇_i W_ij V_j]⁻¹` and
//! `⟨∇ρ⟩_i = Σ_j (ρ_j − ρ_i) L_i ∇_i W_ij V_j`. A particle whose tensor is singular (too few
//! neighbours) falls back to L_i = I. The kernel takes each pair's `h_ij` (`smoothing.rs`).

use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::neighbours::NeighbourList;
use crate::pairs::{group_lists, padding_distance, pair_geometry_wide, Group, Image};
use crate::smoothing::Lengths;
use crate::vector::{identity, inverse, mat_vec, smallest_eigenvalue_symmetric, Matrix, Vector};
use crate::wide::{by_groups, GroupPass, Path, Source, Steps, Wide, MAX_GROUP};
use rayon::prelude::*;
use std::marker::PhantomData;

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
    let a = PassArrays {
        domain,
        list,
        lengths,
        x,
        volume,
        rho,
        n: grad_rho.len(),
        _kernel: PhantomData::<K>,
    };
    let g = Path::active().group();
    match lambda {
        None => by_groups(&a, grad_rho.par_chunks_mut(g), |out, r| {
            for (o, r) in out.iter_mut().zip(r) {
                *o = r.0;
            }
        }),
        Some(lambda) => by_groups(
            &a,
            grad_rho.par_chunks_mut(g).zip(lambda.par_chunks_mut(g)),
            |(out, l), r| {
                for ((o, l), r) in out.iter_mut().zip(l.iter_mut()).zip(r) {
                    *o = r.0;
                    *l = smallest_eigenvalue_symmetric(&r.1);
                }
            },
        ),
    }
}

struct PassArrays<'a, K, const D: usize, L> {
    domain: &'a Domain<D>,
    list: &'a NeighbourList,
    lengths: L,
    x: &'a [Vector<D>],
    volume: &'a [f64],
    rho: &'a [f64],
    /// Destinations.
    n: usize,
    _kernel: PhantomData<K>,
}

impl<K: Kernel<D>, const D: usize, L: Lengths> GroupPass for PassArrays<'_, K, D, L> {
    type Out = (Vector<D>, Matrix<D>);

    #[inline(always)]
    fn group<V: Wide>(&self, first: usize) -> [Self::Out; MAX_GROUP] {
        gradients_of::<V, K, D, L>(self, &Image::of(self.domain), first)
    }
}

/// ⟨∇ρ⟩_i and `L_i⁻¹` of the destinations `first..first + V::GROUP`.
#[inline(always)]
fn gradients_of<V: Wide, K: Kernel<D>, const D: usize, L: Lengths>(
    a: &PassArrays<K, D, L>,
    image: &Image<D, V>,
    first: usize,
) -> [(Vector<D>, Matrix<D>); MAX_GROUP] {
    let (x, volume, rho, lengths) = (a.x, a.volume, a.rho, a.lengths);
    let far = padding_distance::<K, D>(lengths.largest());
    let group = Group::<V, D>::of(first, a.n, &lengths, x);
    let dest = |d: usize| group.dest(d);
    let (h_i, xi) = (group.h_i, group.xi);
    let rho_i = V::per_destination(|d| rho[dest(d)]);
    let z = V::splat(0.0);
    let mut b = [[z; D]; D];
    let mut g = [z; D];
    let lists = group_lists::<V>(a.list, first, a.n);
    let sources = x.len();
    let (xs, vols, rhos) = (
        Source::new(x, sources),
        Source::new(volume, sources),
        Source::new(rho, sources),
    );
    for (lanes, pad) in Steps::<V, D>::of(&lists, sources) {
        let idx = &lanes;
        let (r_ij, _r2, _w, f) =
            pair_geometry_wide::<K, D, L, V>(image, &xi, &xs, idx, &lengths, &h_i, pad, far);
        let fv = f * vols.at(idx);
        // (r_j − r_i) ⊗ ∇_i W_ij V_j = −r_ij ⊗ (f r_ij) V_j
        let s = -fv;
        for p in 0..D {
            for c in 0..D {
                b[p][c] = b[p][c] + s * r_ij[p] * r_ij[c];
            }
        }
        // (ρ_j − ρ_i) ∇_i W_ij V_j
        let t = (rhos.at(idx) - rho_i) * fv;
        for k in 0..D {
            g[k] = g[k] + t * r_ij[k];
        }
    }
    let b = b.map(|row| row.map(V::sums));
    let g = g.map(V::sums);
    let mut out = [([0.0; D], [[0.0; D]; D]); MAX_GROUP];
    for (d, o) in out.iter_mut().enumerate().take(V::GROUP) {
        let bd: Matrix<D> = std::array::from_fn(|p| std::array::from_fn(|c| b[p][c][d]));
        let gd: Vector<D> = std::array::from_fn(|k| g[k][d]);
        let l = inverse(&bd).unwrap_or_else(identity::<D>);
        *o = (mat_vec(&l, &gd), bd);
    }
    out
}
