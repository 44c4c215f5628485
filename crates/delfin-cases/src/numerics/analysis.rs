//! Post-processing: neighbourhood means and SPH vorticity on particle fields, and the observed
//! order of convergence between two resolutions.

use delfin_core::neighbours::{CellGrid, NeighbourList};
use delfin_core::{CubicSpline, Domain, Kernel, KernelKind, QuinticSpline, WendlandC2};

/// Observed order of convergence between errors `coarse` at `n_coarse` and `fine` at `n_fine`.
pub fn observed_order(coarse: f64, fine: f64, n_coarse: usize, n_fine: usize) -> f64 {
    (coarse / fine).ln() / (n_fine as f64 / n_coarse as f64).ln()
}

/// Plain mean of `values` over each particle's neighbourhood `r < radius`, itself included
/// (PySPH's `ComputeAveragePressure`).
pub fn neighbourhood_mean<const D: usize>(
    domain: &Domain<D>,
    x: &[[f64; D]],
    values: &[f64],
    radius: f64,
) -> Vec<f64> {
    let mut grid = CellGrid::default();
    if grid.build(x, domain, radius).is_err() {
        let mean = values.iter().sum::<f64>() / values.len() as f64;
        return vec![mean; values.len()];
    }
    let mut list = NeighbourList::default();
    list.build(x, x, &grid, domain, radius, true);
    (0..x.len())
        .map(|i| {
            let nb = list.of(i);
            (values[i] + nb.iter().map(|&j| values[j as usize]).sum::<f64>())
                / (nb.len() + 1) as f64
        })
        .collect()
}

/// SPH vorticity ω_i = Σ_j (u_j − u_i) × ∇_i W_ij V_j in 2D (a scalar per particle).
pub fn vorticity_2d(
    domain: &Domain<2>,
    x: &[[f64; 2]],
    u: &[[f64; 2]],
    volume: &[f64],
    kernel: KernelKind,
    h: f64,
) -> Vec<f64> {
    match kernel {
        KernelKind::QuinticSpline => vorticity_with::<QuinticSpline>(domain, x, u, volume, h),
        KernelKind::WendlandC2 => vorticity_with::<WendlandC2>(domain, x, u, volume, h),
        KernelKind::CubicSpline => vorticity_with::<CubicSpline>(domain, x, u, volume, h),
    }
}

fn vorticity_with<K: Kernel<2>>(
    domain: &Domain<2>,
    x: &[[f64; 2]],
    u: &[[f64; 2]],
    volume: &[f64],
    h: f64,
) -> Vec<f64> {
    let radius = K::SUPPORT * h;
    let mut grid = CellGrid::default();
    if grid.build(x, domain, radius).is_err() {
        return vec![0.0; x.len()];
    }
    let mut list = NeighbourList::default();
    list.build(x, x, &grid, domain, radius, true);
    (0..x.len())
        .map(|i| {
            let mut w = 0.0;
            for &j in list.of(i) {
                let j = j as usize;
                let r_ij = domain.displacement(&x[i], &x[j]);
                let g = K::gradient(&r_ij, (r_ij[0] * r_ij[0] + r_ij[1] * r_ij[1]).sqrt(), h);
                let du = [u[j][0] - u[i][0], u[j][1] - u[i][1]];
                w += (du[1] * g[0] - du[0] * g[1]) * volume[j];
            }
            w
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vorticity_of_solid_rotation_is_twice_the_rate() {
        // u = Ω (−y, x) about the box centre has ω = 2Ω; checked away from the (non-periodic) edges
        let n = 40;
        let dx = 1.0 / n as f64;
        let mut x = Vec::new();
        for j in 0..n {
            for i in 0..n {
                x.push([(i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx]);
            }
        }
        let omega = 0.7;
        let u: Vec<[f64; 2]> = x
            .iter()
            .map(|p| [-omega * (p[1] - 0.5), omega * (p[0] - 0.5)])
            .collect();
        let v = vec![dx * dx; x.len()];
        let d = Domain {
            lower: [0.0, 0.0],
            upper: [1.0, 1.0],
            periodic: [false, false],
        };
        let w = vorticity_2d(&d, &x, &u, &v, KernelKind::WendlandC2, 2.0 * dx);
        let centre = (n / 2) * n + n / 2;
        assert!(
            (w[centre] - 2.0 * omega).abs() < 1e-2 * omega,
            "{}",
            w[centre]
        );
    }

    #[test]
    fn mean_includes_self() {
        let x = vec![[0.1, 0.1], [0.15, 0.1], [0.9, 0.9]];
        let d = Domain {
            lower: [0.0, 0.0],
            upper: [1.0, 1.0],
            periodic: [false, false],
        };
        let m = neighbourhood_mean(&d, &x, &[1.0, 3.0, 10.0], 0.1);
        assert_eq!(m, vec![2.0, 2.0, 10.0]);
    }
}
