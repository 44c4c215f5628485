//! Sampling scattered particle values at arbitrary points by the Shepard-normalised kernel
//! interpolation (Shepard 1968, Proc. 23rd ACM National Conference, pp. 517–524; in SPH the
//! zeroth-order corrected kernel estimate, e.g. Randles & Libersky 1996, Comput. Methods Appl.
//! Mech. Eng. 139:375):
//!
//! `f(x) = Σ_j f_j W(|x − x_j|, h) V_j / Σ_j W(|x − x_j|, h) V_j`,
//!
//! with the Wendland C2 kernel (Wendland 1995, Adv. Comput. Math. 4:389)
//! `W = σ (1 − q/2)⁴ (2q + 1)`, q = r/h, support 2h, σ = 7/(4π h²) in 2D (delfin-core's
//! [`WendlandC2`]). The normalisation cancels; the interpolation reproduces constants exactly
//! and linear fields to the first kernel moment, which is small on a near-uniform particle
//! distribution.
//!
//! Particles are binned once in a uniform grid of 2h cells (a hash map of occupied cells), so a
//! call costs O(N + points · neighbours).

use delfin_core::{Kernel, WendlandC2};
use std::collections::HashMap;

/// Cell index of a position in the grid of cells of side `cell`.
fn cell_of<const D: usize>(x: &[f64; D], cell: f64) -> [i64; D] {
    let mut c = [0i64; D];
    for k in 0..D {
        c[k] = (x[k] / cell).floor() as i64;
    }
    c
}

/// Shepard interpolation at each of `points` of the particle `values` at `positions` with
/// volumes `volumes` and smoothing length `h`, using the Wendland C2 kernel (support 2h).
///
/// Gives `None` at a point with no particle strictly within 2h (more precisely, where the
/// kernel-weighted volume Σ_j W V_j is not positive). Particles with a non-finite coordinate
/// are ignored.
///
/// # Panics
/// If `positions`, `values` and `volumes` differ in length, or `h` is not positive and finite.
pub fn shepard_sample<const D: usize>(
    points: &[[f64; D]],
    positions: &[[f64; D]],
    values: &[f64],
    volumes: &[f64],
    h: f64,
) -> Vec<Option<f64>> {
    assert_eq!(
        positions.len(),
        values.len(),
        "shepard_sample: positions and values differ in length"
    );
    assert_eq!(
        positions.len(),
        volumes.len(),
        "shepard_sample: positions and volumes differ in length"
    );
    assert!(
        h > 0.0 && h.is_finite(),
        "shepard_sample: h = {h} must be positive and finite"
    );
    let support = 2.0 * h;
    let mut grid: HashMap<[i64; D], Vec<usize>> = HashMap::new();
    for (j, x) in positions.iter().enumerate() {
        if x.iter().all(|c| c.is_finite()) {
            grid.entry(cell_of(x, support)).or_default().push(j);
        }
    }
    let neighbour_cells = 3usize.pow(D as u32);
    points
        .iter()
        .map(|x| {
            if !x.iter().all(|c| c.is_finite()) {
                return None;
            }
            let centre = cell_of(x, support);
            let (mut num, mut den) = (0.0, 0.0);
            for offset in 0..neighbour_cells {
                // Offset number in base 3 → cell offsets in {−1, 0, 1}ᴰ.
                let mut key = centre;
                let mut o = offset;
                for k in 0..D {
                    key[k] += (o % 3) as i64 - 1;
                    o /= 3;
                }
                let Some(members) = grid.get(&key) else {
                    continue;
                };
                for &j in members {
                    let r2: f64 = (0..D).map(|k| (x[k] - positions[j][k]).powi(2)).sum();
                    if r2 >= support * support {
                        continue;
                    }
                    let wv = <WendlandC2 as Kernel<D>>::value(r2.sqrt(), h) * volumes[j];
                    num += values[j] * wv;
                    den += wv;
                }
            }
            (den > 0.0).then(|| num / den)
        })
        .collect()
}

/// Root-mean-square difference between `samples` and `reference`, or `None` if any sample is
/// missing or there are none.
///
/// # Panics
/// If the slices differ in length.
pub fn rms_difference(samples: &[Option<f64>], reference: &[f64]) -> Option<f64> {
    assert_eq!(
        samples.len(),
        reference.len(),
        "rms_difference: slices differ in length"
    );
    if samples.is_empty() {
        return None;
    }
    let mut sum_sq = 0.0;
    for (s, r) in samples.iter().zip(reference) {
        sum_sq += (s.as_ref()? - r).powi(2);
    }
    Some((sum_sq / samples.len() as f64).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::mersenne::Mt19937;

    /// An nx × nx lattice on the unit square, each particle moved by up to ±`perturb` Δx/2 in
    /// each direction, with volume Δx².
    fn perturbed_lattice(nx: usize, perturb: f64, seed: u32) -> (Vec<[f64; 2]>, Vec<f64>, f64) {
        let dx = 1.0 / nx as f64;
        let mut rng = Mt19937::new(seed);
        let mut positions = Vec::with_capacity(nx * nx);
        for i in 0..nx {
            for j in 0..nx {
                let px = perturb * dx * (rng.next_f64() - 0.5);
                let py = perturb * dx * (rng.next_f64() - 0.5);
                positions.push([(i as f64 + 0.5) * dx + px, (j as f64 + 0.5) * dx + py]);
            }
        }
        (positions, vec![dx * dx; nx * nx], dx)
    }

    fn interior_points(n: usize, seed: u32) -> Vec<[f64; 2]> {
        let mut rng = Mt19937::new(seed);
        (0..n)
            .map(|_| [0.2 + 0.6 * rng.next_f64(), 0.2 + 0.6 * rng.next_f64()])
            .collect()
    }

    #[test]
    fn reproduces_a_constant_field_exactly() {
        let (positions, mut volumes, dx) = perturbed_lattice(40, 0.5, 3);
        // Unequal volumes do not matter for a constant.
        for (j, v) in volumes.iter_mut().enumerate() {
            *v *= 1.0 + 0.3 * ((j % 7) as f64 / 7.0);
        }
        let values = vec![2.75; positions.len()];
        let mut points = interior_points(50, 4);
        points.push([0.0, 0.0]);
        points.push([1.0, 0.5]);
        for s in shepard_sample(&points, &positions, &values, &volumes, 1.3 * dx) {
            assert!((s.unwrap() - 2.75).abs() < 1e-12);
        }
    }

    #[test]
    fn reproduces_a_linear_field_in_the_interior() {
        let (positions, volumes, dx) = perturbed_lattice(100, 0.2, 1);
        let f = |x: &[f64; 2]| 1.0 + 2.0 * x[0] - 3.0 * x[1];
        let values: Vec<f64> = positions.iter().map(f).collect();
        let points = interior_points(200, 2);
        let samples = shepard_sample(&points, &positions, &values, &volumes, 1.5 * dx);
        let scale = 3.0; // the field's range |f| ≤ 3 on the sampling region
        for (x, s) in points.iter().zip(&samples) {
            let rel = (s.unwrap() - f(x)).abs() / scale;
            assert!(rel < 1e-3, "{x:?}: {rel}");
        }
        let reference: Vec<f64> = points.iter().map(f).collect();
        assert!(rms_difference(&samples, &reference).unwrap() < 1e-3 * scale);
    }

    #[test]
    fn none_without_particles_in_the_support() {
        let (positions, volumes, dx) = perturbed_lattice(10, 0.0, 1);
        let values = vec![1.0; positions.len()];
        let h = dx;
        // Lattice spans [dx/2, 1 − dx/2]; 2h beyond that nothing is found.
        let points = [
            [5.0, 5.0],
            [-0.5, 0.5],
            [0.5, 1.0 - 0.5 * dx + 2.0 * h + 1e-9],
            [0.5, 0.5],
        ];
        let s = shepard_sample(&points, &positions, &values, &volumes, h);
        assert_eq!(&s[..3], &[None, None, None]);
        assert!(s[3].is_some());
        assert_eq!(
            shepard_sample::<2>(&points, &[], &[], &[], h),
            vec![None; 4]
        );
    }

    #[test]
    fn agrees_with_a_direct_sum_in_one_two_and_three_dimensions() {
        fn check<const D: usize>(seed: u32) {
            let mut rng = Mt19937::new(seed);
            let mut point = || -> [f64; D] { std::array::from_fn(|_| 2.0 * rng.next_f64() - 0.5) };
            let positions: Vec<[f64; D]> = (0..400).map(|_| point()).collect();
            let points: Vec<[f64; D]> = (0..40).map(|_| point()).collect();
            let values: Vec<f64> = (0..400).map(|j| (j as f64 * 0.37).sin()).collect();
            let volumes: Vec<f64> = (0..400).map(|j| 1.0 + (j % 5) as f64).collect();
            let h = 0.15;
            let got = shepard_sample(&points, &positions, &values, &volumes, h);
            for (x, g) in points.iter().zip(got) {
                let (mut num, mut den) = (0.0, 0.0);
                for j in 0..positions.len() {
                    let r = (0..D)
                        .map(|k| (x[k] - positions[j][k]).powi(2))
                        .sum::<f64>()
                        .sqrt();
                    let w = <WendlandC2 as Kernel<D>>::value(r, h) * volumes[j];
                    num += values[j] * w;
                    den += w;
                }
                let want = (den > 0.0).then(|| num / den);
                match (g, want) {
                    (Some(a), Some(b)) => assert!((a - b).abs() < 1e-12, "D={D}"),
                    (a, b) => assert_eq!(a, b, "D={D}"),
                }
            }
        }
        check::<1>(11);
        check::<2>(12);
        check::<3>(13);
    }

    #[test]
    fn wendland_c2_normalisation_in_2d() {
        // W(0, h) = 7/(4π h²); zero at the support radius.
        let h = 0.3;
        let w0 = <WendlandC2 as Kernel<2>>::value(0.0, h);
        assert!((w0 - 7.0 / (4.0 * std::f64::consts::PI * h * h)).abs() < 1e-12);
        assert_eq!(<WendlandC2 as Kernel<2>>::value(2.0 * h, h), 0.0);
    }

    #[test]
    fn rms_difference_of_samples() {
        assert_eq!(
            rms_difference(&[Some(1.0), Some(3.0)], &[0.0, 4.0]),
            Some(1.0)
        );
        assert_eq!(rms_difference(&[Some(1.0), None], &[0.0, 4.0]), None);
        assert_eq!(rms_difference(&[], &[]), None);
    }
}
