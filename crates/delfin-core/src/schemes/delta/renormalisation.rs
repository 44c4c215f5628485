//! Renormalisation tensor and renormalised density gradient.
//!
//! Sun, Colagrossi, Marrone & Zhang (2017), CMAME 315:25, Eq. 6–7 (after Randles & Libersky
//! 1996; Antuono et al. 2010): `L_i = [Σ_j (r_j − r_i) ⊗ ∇_i W_ij V_j]⁻¹` and
//! `⟨∇ρ⟩_i = Σ_j (ρ_j − ρ_i) L_i ∇_i W_ij V_j`. A particle whose tensor is singular (too few
//! neighbours) falls back to L_i = I.

use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::neighbours::NeighbourList;
use crate::schemes::pair_geometry;
use crate::vector::{identity, inverse, mat_vec, Matrix, Vector};
use rayon::prelude::*;

/// Fills `l` with the renormalisation tensors.
pub fn renormalisation_tensor<K: Kernel<D>, const D: usize>(
    domain: &Domain<D>,
    list: &NeighbourList,
    h: f64,
    x: &[Vector<D>],
    volume: &[f64],
    l: &mut [Matrix<D>],
) {
    l.par_iter_mut().enumerate().for_each(|(i, l_i)| {
        let xi = &x[i];
        let mut b = [[0.0; D]; D];
        for &j in list.of(i) {
            let j = j as usize;
            let (r_ij, _r, _w, f) = pair_geometry::<K, D>(domain, xi, &x[j], h);
            let vj = volume[j];
            // (r_j − r_i) ⊗ ∇_i W_ij V_j = −r_ij ⊗ (f r_ij) V_j
            let s = -f * vj;
            for a in 0..D {
                for c in 0..D {
                    b[a][c] += s * r_ij[a] * r_ij[c];
                }
            }
        }
        *l_i = inverse(&b).unwrap_or_else(identity::<D>);
    });
}

/// Fills `grad_rho` with ⟨∇ρ⟩_i.
#[allow(clippy::too_many_arguments)]
pub fn density_gradient<K: Kernel<D>, const D: usize>(
    domain: &Domain<D>,
    list: &NeighbourList,
    h: f64,
    x: &[Vector<D>],
    mass: &[f64],
    rho: &[f64],
    l: &[Matrix<D>],
    grad_rho: &mut [Vector<D>],
) {
    grad_rho.par_iter_mut().enumerate().for_each(|(i, g_i)| {
        let xi = &x[i];
        let rho_i = rho[i];
        let mut g = [0.0; D];
        for &j in list.of(i) {
            let j = j as usize;
            let (r_ij, _r, _w, f) = pair_geometry::<K, D>(domain, xi, &x[j], h);
            let s = (rho[j] - rho_i) * mass[j] / rho[j] * f;
            for k in 0..D {
                g[k] += s * r_ij[k];
            }
        }
        *g_i = mat_vec(&l[i], &g);
    });
}
