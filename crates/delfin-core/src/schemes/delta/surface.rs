//! Particle shifting near a free surface.
//!
//! Sun, Colagrossi, Marrone & Zhang (2017), CMAME 315:25, §2.3 (after Marrone et al. 2010,
//! CMAME 199:1526, for the detection), as equations.md §2 writes it: with λ_i the smallest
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
use crate::schemes::pair_geometry;
use crate::vector::{dot, identity, inverse, mat_vec, norm, Vector};
use rayon::prelude::*;

/// Below this λ a particle is on the free surface and does not shift.
pub const SURFACE_LAMBDA: f64 = 0.4;
/// Up to this λ a particle is next to the free surface: it shifts along it only. Above it, the
/// particle is inside the fluid. The same bound marks the free-surface region in which
/// tensile-instability control is off (equations.md §2).
pub const INTERIOR_LAMBDA: f64 = 0.75;

/// Inputs of the free-surface correction: the sources of the shifting pass.
pub struct SurfaceInputs<'a, const D: usize> {
    /// Box.
    pub domain: &'a Domain<D>,
    /// Neighbour lists.
    pub list: &'a NeighbourList,
    /// Smoothing length.
    pub h: f64,
    /// Positions (fluid, then ghosts).
    pub x: &'a [Vector<D>],
    /// Volumes V = m/ρ (fluid, then ghosts).
    pub volume: &'a [f64],
    /// λ (fluid, then ghosts at 1).
    pub lambda: &'a [f64],
}

/// Applies the free-surface rules to the fluid's shifts `shift` (one per fluid particle).
pub fn correct_near_surface<K: Kernel<D>, const D: usize>(
    inp: &SurfaceInputs<D>,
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
        let Some(n) = surface_normal::<K, D>(inp, i) else {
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
pub fn surface_normal<K: Kernel<D>, const D: usize>(
    inp: &SurfaceInputs<D>,
    i: usize,
) -> Option<Vector<D>> {
    let xi = &inp.x[i];
    let l_i = inp.lambda[i];
    let mut m = [[0.0; D]; D];
    let mut g = [0.0; D];
    for &j in inp.list.of(i) {
        let j = j as usize;
        let (r_ij, _r, _w, f) = pair_geometry::<K, D>(inp.domain, xi, &inp.x[j], inp.h);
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
