//! Particle shifting near a free surface.
//!
//! Sun, Colagrossi, Marrone & Zhang (2017), CMAME 315:25, §2.3 (after Marrone et al. 2010,
//! CMAME 199:1526, for the detection), as docs/theory.md §6 writes it: with λ_i the smallest
//! eigenvalue of `L_i⁻¹ = Σ_j (r_j − r_i) ⊗ ∇_i W_ij V_j`,
//! - `δr_i = 0` where `λ_i < 0.4` (on the surface),
//! - `δr_i ← (I − n_i ⊗ n_i) δr_i` where `0.4 ≤ λ_i ≤ 0.75` (next to it), with
//!   `n_i = ⟨∇λ⟩_i / |⟨∇λ⟩_i|` and `⟨∇λ⟩_i = Σ_j (λ_j − λ_i) L_i ∇_i W_ij V_j`,
//! - `δr_i` unchanged where `λ_i > 0.75` (inside the fluid).
//!
//! The shift then has no component across the surface, so the surface does not diffuse
//! outwards. Ghost particles count as inside (λ = 1): a wall is a full support. Only particles
//! in the band run the gradient's neighbour loop.

use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::neighbours::NeighbourList;
use crate::pairs::pair_geometry;
use crate::smoothing::Lengths;
use crate::vector::{dot, identity, inverse, mat_vec, norm, Vector};
use rayon::prelude::*;

/// Below this λ a particle is on the free surface and does not shift.
pub const SURFACE_LAMBDA: f64 = 0.4;
/// Up to this λ a particle is next to the free surface: it shifts along it only. Above it, the
/// particle is inside the fluid. The same bound marks the free-surface region in which
/// tensile-instability control is off (docs/theory.md §6.4).
pub const INTERIOR_LAMBDA: f64 = 0.75;

/// Inputs of the free-surface correction: the sources of the shifting pass.
pub struct SurfaceInputs<'a, const D: usize, L> {
    /// Box.
    pub domain: &'a Domain<D>,
    /// Neighbour lists.
    pub list: &'a NeighbourList,
    /// Smoothing lengths.
    pub lengths: L,
    /// Positions (fluid, then ghosts).
    pub x: &'a [Vector<D>],
    /// Volumes V = m/ρ (fluid, then ghosts).
    pub volume: &'a [f64],
    /// λ (fluid, then ghosts at 1).
    pub lambda: &'a [f64],
}

/// Applies the free-surface rules to the fluid's shifts `shift` (one per fluid particle).
pub fn correct_near_surface<K: Kernel<D>, const D: usize, L: Lengths>(
    inp: &SurfaceInputs<D, L>,
    shift: &mut [Vector<D>],
) {
    shift.par_iter_mut().enumerate().for_each(|(i, s)| {
        let l_i = inp.lambda[i];
        if l_i > INTERIOR_LAMBDA {
            return;
        }
        if l_i < SURFACE_LAMBDA {
            *s = [0.0; D];
            return;
        }
        let Some(n) = surface_normal::<K, D, L>(inp, i) else {
            return;
        };
        let along = dot(s, &n);
        for k in 0..D {
            s[k] -= along * n[k];
        }
    });
}

/// `−⟨∇λ⟩_i / |⟨∇λ⟩_i|` (outward: λ falls towards the surface), or `None` where the gradient
/// vanishes.
pub fn surface_normal<K: Kernel<D>, const D: usize, L: Lengths>(
    inp: &SurfaceInputs<D, L>,
    i: usize,
) -> Option<Vector<D>> {
    let xi = &inp.x[i];
    let l_i = inp.lambda[i];
    let mut m = [[0.0; D]; D];
    let mut g = [0.0; D];
    for &j in inp.list.of(i) {
        let j = j as usize;
        let h = inp.lengths.pair(i, j);
        let (r_ij, _r, _w, f) = pair_geometry::<K, D>(inp.domain, xi, &inp.x[j], h);
        let fv = f * inp.volume[j];
        let t = (inp.lambda[j] - l_i) * fv;
        for a in 0..D {
            for c in 0..D {
                m[a][c] -= fv * r_ij[a] * r_ij[c];
            }
            g[a] += t * r_ij[a];
        }
    }
    let l = inverse(&m).unwrap_or_else(identity::<D>);
    let grad = mat_vec(&l, &g);
    let size = norm(&grad);
    if size == 0.0 || !size.is_finite() {
        return None;
    }
    let mut n = grad;
    for v in n.iter_mut() {
        *v /= -size;
    }
    Some(n)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::WendlandC2;
    use crate::neighbours::NeighbourSearch;
    use crate::schemes::delta::renormalised_density_gradient;
    use crate::smoothing::Uniform;

    /// A slab of 12 rows, periodic in x, with free surfaces above and below (h = 2Δx).
    /// Measured on the unperturbed lattice: λ = 0.50 on the top row, 0.70 on the next, 0.94 on
    /// the third and 0.999 inside, so the rows next to each surface shift along it only.
    #[test]
    fn slab_surfaces_are_detected_and_shifts_run_along_them() {
        let (nx, ny, dx) = (16, 12, 1.0 / 16.0);
        let h = 2.0 * dx;
        let mut x = Vec::new();
        for j in 0..ny {
            for i in 0..nx {
                x.push([(i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx]);
            }
        }
        let domain = Domain {
            lower: [0.0, -1.0],
            upper: [1.0, 2.0],
            periodic: [true, false],
        };
        let mut search = NeighbourSearch::new(2.0 * h, 0.15 * 2.0 * h);
        search.update(&x, &domain).expect("box");
        let n = x.len();
        let volume = vec![dx * dx; n];
        let rho = vec![1.0; n];
        let mut grad = vec![[0.0; 2]; n];
        let mut lambda = vec![0.0; n];
        let lengths = Uniform { h, dx };
        renormalised_density_gradient::<WendlandC2, 2, Uniform>(
            &domain,
            &search.list,
            lengths,
            &x,
            &volume,
            &rho,
            &mut grad,
            Some(&mut lambda),
        );
        let row = |j: usize| lambda[j * nx + 3];
        assert!(
            (row(ny - 1) - 0.4996).abs() < 1e-3,
            "top row λ {}",
            row(ny - 1)
        );
        assert!(
            (row(0) - row(ny - 1)).abs() < 1e-12,
            "the slab is symmetric"
        );
        assert!(
            (row(ny - 2) - 0.7001).abs() < 1e-3,
            "second row λ {}",
            row(ny - 2)
        );
        assert!(row(ny - 3) > INTERIOR_LAMBDA, "third row λ {}", row(ny - 3));
        assert!(
            (row(ny / 2) - 0.9992).abs() < 1e-3,
            "interior λ {}",
            row(ny / 2)
        );
        let inp = SurfaceInputs {
            domain: &domain,
            list: &search.list,
            lengths,
            x: &x,
            volume: &volume,
            lambda: &lambda,
        };
        let top = surface_normal::<WendlandC2, 2, Uniform>(&inp, (ny - 1) * nx + 3).unwrap();
        let bottom = surface_normal::<WendlandC2, 2, Uniform>(&inp, 3).unwrap();
        assert!(
            top[0].abs() < 1e-12 && (top[1] - 1.0).abs() < 1e-12,
            "{top:?}"
        );
        assert!(
            bottom[0].abs() < 1e-12 && (bottom[1] + 1.0).abs() < 1e-12,
            "{bottom:?}"
        );
        // a diagonal shift everywhere: along the surface next to it, whole inside
        let mut shift = vec![[0.01, 0.02]; n];
        correct_near_surface::<WendlandC2, 2, Uniform>(&inp, &mut shift);
        for j in 0..ny {
            let s = shift[j * nx + 3];
            if j < 2 || j >= ny - 2 {
                assert_eq!(s[1], 0.0, "row {j}: no shift across the surface");
                assert!(
                    (s[0] - 0.01).abs() < 1e-15,
                    "row {j}: the shift along it stays"
                );
            } else {
                assert_eq!(s, [0.01, 0.02], "row {j}");
            }
        }
        // an exposed particle (λ < 0.4) does not shift
        let mut lonely = lambda.clone();
        lonely[5] = 0.3;
        let inp = SurfaceInputs {
            lambda: &lonely,
            ..inp
        };
        let mut shift = vec![[0.01, 0.02]; n];
        correct_near_surface::<WendlandC2, 2, Uniform>(&inp, &mut shift);
        assert_eq!(shift[5], [0.0, 0.0]);
    }
}
