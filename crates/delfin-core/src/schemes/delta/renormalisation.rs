//! Renormalisation tensor and renormalised density gradient.
//!
//! Sun, Colagrossi, Marrone & Zhang (2017), CMAME 315:25, Eq. 6–7 (after Randles & Libersky
//! 1996; Antuono et al. 2010): `L_i = [Σ_j (r_j − r_i) ⊗ ∇_i W_ij V_j]⁻¹` and
//! `⟨∇ρ⟩_i = Σ_j (ρ_j − ρ_i) L_i ∇_i W_ij V_j`. A particle whose tensor is singular (too few
//! neighbours) falls back to L_i = I.

use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::lanes::F64x2;
use crate::neighbours::NeighbourList;
use crate::schemes::{for_each_neighbour_pair, pair_geometry_x2, Image};
use crate::vector::{identity, inverse, mat_vec, Vector};
use rayon::prelude::*;

/// Fills `grad_rho` with ⟨∇ρ⟩_i, accumulating the tensor sum and the raw gradient in one pass
/// over the pairs (both share the pair's geometry; `L_i` is only ever needed by particle `i`
/// itself, so it is inverted in registers and never stored).
pub fn renormalised_density_gradient<K: Kernel<D>, const D: usize>(
    domain: &Domain<D>,
    list: &NeighbourList,
    h: f64,
    x: &[Vector<D>],
    volume: &[f64],
    rho: &[f64],
    grad_rho: &mut [Vector<D>],
) {
    let image = Image::of(domain);
    let far = 2.0 * K::SUPPORT * h;
    grad_rho.par_iter_mut().enumerate().for_each(|(i, g_i)| {
        let xi = &x[i];
        let rho_i = F64x2::splat(rho[i]);
        let z = F64x2::splat(0.0);
        let mut b = [[z; D]; D];
        let mut g = [z; D];
        for_each_neighbour_pair(list.of(i), |ja, jb, pad| {
            let (r_ij, _r2, _w, f) =
                pair_geometry_x2::<K, D>(&image, xi, &x[ja], &x[jb], h, pad.then_some(far));
            let fv = f * F64x2::new(volume[ja], volume[jb]);
            // (r_j − r_i) ⊗ ∇_i W_ij V_j = −r_ij ⊗ (f r_ij) V_j
            let s = -fv;
            for a in 0..D {
                for c in 0..D {
                    b[a][c] = b[a][c] + s * r_ij[a] * r_ij[c];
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
        *g_i = mat_vec(&l, &g);
    });
}
