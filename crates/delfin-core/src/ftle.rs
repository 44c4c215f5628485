//! Finite-time Lyapunov exponents (FTLE) from particle trajectories.
//!
//! Sources: Haller (2001), "Distinguished material surfaces and coherent structures in
//! three-dimensional fluid flows", Physica D 149:248; Shadden, Lekien & Marsden (2005),
//! "Definition and properties of Lagrangian coherent structures from finite-time Lyapunov
//! exponents in two-dimensional aperiodic flows", Physica D 212:271 (σ = ln √λ_max(C) / |τ|,
//! C = FᵀF the Cauchy–Green tensor of the flow map over τ); Sun, Colagrossi, Marrone & Zhang
//! (2016), "Detection of Lagrangian Coherent Structures in the SPH framework", CMAME 305:849
//! (the flow-map gradient from SPH particle paths with the renormalised gradient in the
//! reference configuration; docs/theory.md §15).
//!
//! The flow map takes each particle from its position `x_i` in the reference configuration
//! to `x_i + d_i`; `d_i` is the displacement of its material trajectory (for the fluid,
//! `Δ(r − S)`, the positions without the shifts, `ParticleSet::accumulated_shift`). With
//! `B_i = Σ_j (x_j − x_i) ⊗ ∇_i W_ij V_j` (symmetric, `∇_i W_ij = F r_ij`) and `L_i = B_i⁻¹`,
//! the renormalised gradient of a field φ is `L_i Σ_j (φ_j − φ_i) ∇_i W_ij V_j`, exact for a
//! linear φ. Applied to the components of `x + d`:
//!
//! `F_i = I + H_i L_i`, `H_i = Σ_j (d_j − d_i) ⊗ ∇_i W_ij V_j`
//!
//! (`F[a][b] = ∂X_a/∂x_b`; `Σ_j (x_j − x_i) ⊗ ∇W V_j L_i = B_i L_i = I`, so the identity map
//! gives F = I to the bit and a linear map gives its own gradient). The backward field at
//! t1 is the same with the configuration at t1 and the displacements reversed. Neighbours and
//! volumes are those of the reference configuration; the sums run in list order, one particle
//! per task, so the field is the same for any thread count. A particle whose `B_i` is singular
//! (too few neighbours) takes `L_i = I`, as the solver's renormalisation does.

use crate::boundary::Boundary;
use crate::dimension::{Dim, Rotations};
use crate::domain::Domain;
use crate::kernel::{CubicSpline, Kernel, KernelKind, QuinticSpline, WendlandC2};
use crate::neighbours::{CellGrid, GridError, NeighbourList};
use crate::vector::{identity, inverse, smallest_eigenvalue_symmetric, Matrix, Vector};
use rayon::prelude::*;

/// The reference configuration of a flow map: the particles' positions, volumes `m/ρ` and
/// smoothing lengths at the reference time, and their neighbours there.
#[derive(Clone, Copy)]
pub struct Configuration<'a, const D: usize> {
    /// The box (minimum-image separations).
    pub domain: &'a Domain<D>,
    /// Neighbours in this configuration (e.g. [`material_neighbours`]).
    pub list: &'a NeighbourList,
    /// Positions.
    pub position: &'a [Vector<D>],
    /// Volumes V = m/ρ.
    pub volume: &'a [f64],
    /// Smoothing lengths (each pair reads `(h_i + h_j)/2`).
    pub smoothing_length: &'a [f64],
}

/// The flow-map gradient `F_i = I + H_i L_i` of particle `i` (module header) for the
/// displacements `d`.
pub fn flow_map_gradient<K: Kernel<D>, const D: usize>(
    c: &Configuration<D>,
    d: &[Vector<D>],
    i: usize,
) -> Matrix<D> {
    let mut b = [[0.0; D]; D];
    let mut h = [[0.0; D]; D];
    let (x, h_i) = (&c.position[i], c.smoothing_length[i]);
    for &j in c.list.of(i) {
        let j = j as usize;
        let r_ij = c.domain.displacement(x, &c.position[j]);
        let r = crate::vector::norm2(&r_ij).sqrt();
        let (_w, f) = K::value_and_factor(r, 0.5 * (h_i + c.smoothing_length[j]));
        let fv = f * c.volume[j];
        for p in 0..D {
            // (x_j − x_i) ⊗ ∇_i W_ij V_j = −r_ij ⊗ (F r_ij) V_j
            let dd = d[j][p] - d[i][p];
            for q in 0..D {
                let g = fv * r_ij[q];
                b[p][q] -= r_ij[p] * g;
                h[p][q] += dd * g;
            }
        }
    }
    let l = inverse(&b).unwrap_or_else(identity::<D>);
    let mut grad = identity::<D>();
    for a in 0..D {
        for q in 0..D {
            for k in 0..D {
                grad[a][q] += h[a][k] * l[k][q];
            }
        }
    }
    grad
}

/// `ln √λ_max(FᵀF) / |τ|` of a flow-map gradient over the interval `tau`.
pub fn exponent<const D: usize>(grad: &Matrix<D>, tau: f64) -> f64 {
    let mut c = [[0.0; D]; D];
    for p in 0..D {
        for q in 0..D {
            for k in 0..D {
                c[p][q] += grad[k][p] * grad[k][q];
            }
        }
    }
    // λ_max(C) = −λ_min(−C)
    let minus = c.map(|row| row.map(|v| -v));
    let largest = -smallest_eigenvalue_symmetric(&minus);
    0.5 * largest.ln() / tau.abs()
}

/// Fills `out` with the FTLE σ_i of every particle of the configuration `c` for the flow-map
/// displacements `d` over the interval `tau` (forward for τ > 0, backward for τ < 0; only |τ|
/// enters).
pub fn ftle_field<K: Kernel<D>, const D: usize>(
    c: &Configuration<D>,
    d: &[Vector<D>],
    tau: f64,
    out: &mut [f64],
) {
    out.par_iter_mut()
        .enumerate()
        .for_each(|(i, s)| *s = exponent(&flow_map_gradient::<K, D>(c, d, i), tau));
}

/// [`ftle_field`] with the kernel chosen at run time.
pub fn ftle_field_with<const D: usize>(
    kernel: KernelKind,
    c: &Configuration<D>,
    d: &[Vector<D>],
    tau: f64,
    out: &mut [f64],
) {
    match kernel {
        KernelKind::WendlandC2 => ftle_field::<WendlandC2, D>(c, d, tau, out),
        KernelKind::QuinticSpline => ftle_field::<QuinticSpline, D>(c, d, tau, out),
        KernelKind::CubicSpline => ftle_field::<CubicSpline, D>(c, d, tau, out),
    }
}

/// The pairs of `position` (the fluid) within `radius` of each other, without the pairs a
/// thin body of `boundary` comes between at time `t` (the ghosts placed at `t`; the
/// solver's own exclusion, `boundary/separation.rs`): the neighbours of a configuration.
pub fn material_neighbours<const D: usize>(
    position: &[Vector<D>],
    boundary: &Boundary<D>,
    domain: &Domain<D>,
    radius: f64,
    t: f64,
) -> Result<NeighbourList, GridError>
where
    Dim<D>: Rotations<D>,
{
    let mut grid = CellGrid::default();
    grid.build(position, domain, radius)?;
    let mut list = NeighbourList::default();
    list.build(position, position, &grid, domain, radius, true);
    if !boundary.has_separations() {
        return Ok(list);
    }
    let mut x = position.to_vec();
    x.extend_from_slice(&boundary.ghosts.position);
    let mut separated = NeighbourList::default();
    let mut scratch = Default::default();
    boundary.separate(
        &mut scratch,
        &x,
        position.len(),
        domain,
        t,
        &list,
        &mut separated,
        true,
    );
    Ok(separated)
}

#[cfg(test)]
#[path = "ftle_tests.rs"]
mod tests;
