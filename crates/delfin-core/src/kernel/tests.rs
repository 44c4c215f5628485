use super::*;
use crate::wide::Wide;

/// ∫W dV by the midpoint rule on a fine lattice covering the support.
fn integral<K: Kernel<D>, const D: usize>(h: f64, n: usize) -> f64 {
    let radius = K::SUPPORT * h;
    let dx = 2.0 * radius / n as f64;
    let mut total = 0.0;
    let cells = n.pow(D as u32);
    for idx in 0..cells {
        let mut rest = idx;
        let mut r2 = 0.0;
        for _ in 0..D {
            let k = rest % n;
            rest /= n;
            let x = -radius + (k as f64 + 0.5) * dx;
            r2 += x * x;
        }
        total += K::value(r2.sqrt(), h);
    }
    total * dx.powi(D as i32)
}

fn check_normalisation<K: Kernel<D>, const D: usize>(n: usize, tol: f64) {
    let v = integral::<K, D>(0.7, n);
    assert!(
        (v - 1.0).abs() < tol,
        "{} in {}D integrates to {}",
        K::NAME,
        D,
        v
    );
}

#[test]
fn normalisation_2d() {
    check_normalisation::<WendlandC2, 2>(800, 1e-5);
    check_normalisation::<QuinticSpline, 2>(800, 1e-5);
    check_normalisation::<CubicSpline, 2>(800, 1e-5);
}

#[test]
fn normalisation_3d() {
    check_normalisation::<WendlandC2, 3>(120, 1e-3);
    check_normalisation::<QuinticSpline, 3>(120, 1e-3);
    check_normalisation::<CubicSpline, 3>(120, 1e-3);
}

fn check_derivative<K: Kernel<D>, const D: usize>() {
    let h = 0.3;
    let eps = 1e-6;
    let mut r = 0.01;
    while r < K::SUPPORT * h - 2.0 * eps {
        let fd = (K::value(r + eps, h) - K::value(r - eps, h)) / (2.0 * eps);
        let an = K::derivative(r, h);
        let scale = K::sigma(h) / h;
        assert!(
            (fd - an).abs() < 1e-6 * scale,
            "{} {}D r={r}: fd {fd} vs {an}",
            K::NAME,
            D
        );
        r += 0.0137;
    }
    assert_eq!(K::value(K::SUPPORT * h * 1.001, h), 0.0);
    assert_eq!(K::derivative(K::SUPPORT * h * 1.001, h), 0.0);
}

#[test]
fn derivative_matches_finite_difference() {
    check_derivative::<WendlandC2, 2>();
    check_derivative::<QuinticSpline, 2>();
    check_derivative::<CubicSpline, 2>();
    check_derivative::<WendlandC2, 3>();
    check_derivative::<QuinticSpline, 3>();
    check_derivative::<CubicSpline, 3>();
}

/// Σ_j V_j W_ij and Σ_j V_j ∇W_ij at a lattice point of an unperturbed lattice.
fn lattice_sums<K: Kernel<D>, const D: usize>(hdx: f64) -> (f64, [f64; D]) {
    let dx = 1.0;
    let h = hdx * dx;
    let reach = (K::SUPPORT * hdx).ceil() as i64 + 1;
    let side = (2 * reach + 1) as usize;
    let mut sum = 0.0;
    let mut grad = [0.0; D];
    // the centre point is at an offset (0.5, 0.5, ...) of a cell-centred lattice
    let centre = [0.5 * dx; D];
    for idx in 0..side.pow(D as u32) {
        let mut rest = idx;
        let mut r_ij = [0.0; D];
        for c in r_ij.iter_mut() {
            let k = (rest % side) as i64 - reach;
            rest /= side;
            *c = centre[0] - (k as f64 + 0.5) * dx;
        }
        let r = crate::vector::norm(&r_ij);
        sum += K::value(r, h) * dx.powi(D as i32);
        let g = K::gradient(&r_ij, r, h);
        for k in 0..D {
            grad[k] += g[k] * dx.powi(D as i32);
        }
    }
    (sum, grad)
}

#[test]
fn lattice_partition_of_unity() {
    // The check value of docs/theory.md §1.5: quintic spline with h = Δx gives 1.0000632.
    let (s, g) = lattice_sums::<QuinticSpline, 2>(1.0);
    assert!((s - 1.0000632).abs() < 5e-7, "quintic lattice sum {s}");
    assert!(g.iter().all(|v| v.abs() < 1e-12));
    // Wendland C2 is not an interpolating partition of unity on a lattice: at h = 2Δx the sum
    // is 1.0012 (a second-order error, Dehnen & Aly 2012, MNRAS 425:1068, §2.3).
    let (s, g) = lattice_sums::<WendlandC2, 2>(2.0);
    assert!((s - 1.0).abs() < 2e-3, "wendland lattice sum {s}");
    assert!(g.iter().all(|v| v.abs() < 1e-12));
    let (s, _) = lattice_sums::<CubicSpline, 2>(1.3);
    assert!((s - 1.0).abs() < 1e-2, "cubic lattice sum {s}");
    let (s, g) = lattice_sums::<WendlandC2, 3>(2.0);
    assert!((s - 1.0).abs() < 1e-3, "wendland 3D lattice sum {s}");
    assert!(g.iter().all(|v| v.abs() < 1e-12));
    let (s, _) = lattice_sums::<QuinticSpline, 3>(1.0);
    assert!((s - 1.0).abs() < 1e-3, "quintic 3D lattice sum {s}");
}

#[test]
fn wendland_check_value() {
    // docs/theory.md §1.5: W(Δx)/W(0) = 0.6328 for h = 2Δx.
    let r = <WendlandC2 as Kernel<2>>::value(1.0, 2.0) / <WendlandC2 as Kernel<2>>::value(0.0, 2.0);
    assert!((r - 0.6328).abs() < 5e-5, "{r}");
}

fn check_factor<K: Kernel<D>, const D: usize>() {
    for h in [0.013, 0.5, 1.0, 2.7] {
        for k in 1..400 {
            let r = k as f64 * 0.006 * h;
            let (w, f) = K::value_and_factor(r, h);
            let (w_ref, dw) = K::value_and_derivative(r, h);
            let f_ref = dw / r;
            // q = r (1/h) instead of r/h: the value agrees to round-off, not bit for bit
            assert!(
                (w - w_ref).abs() <= 1e-14 * K::sigma(h),
                "{} value at r = {r}",
                K::NAME
            );
            let scale = K::sigma(h) / (h * h);
            assert!(
                (f - f_ref).abs() <= 1e-14 * scale,
                "{} D = {D}: F = {f} against W'/r = {f_ref} at r = {r}, h = {h}",
                K::NAME
            );
        }
    }
}

#[test]
fn gradient_factor_matches_derivative_over_r() {
    // the division-free factor of the pair loops against W'(r)/r, to round-off
    check_factor::<WendlandC2, 2>();
    check_factor::<WendlandC2, 3>();
    check_factor::<QuinticSpline, 2>();
    check_factor::<CubicSpline, 3>();
}

fn check_factor_lanes<K: Kernel<D>, const D: usize>() {
    for h in [0.013, 1.0, 2.7] {
        for k in 0..400 {
            let (a, b) = (k as f64 * 0.006 * h, (400 - k) as f64 * 0.0061 * h);
            let r = <crate::lanes::F64x2 as Wide>::from_fn(|l| if l == 0 { a } else { b });
            let (w, f) = K::value_and_factor_wide(r, h);
            for (lane, r) in [(0, a), (1, b)] {
                let (ws, fs) = K::value_and_factor(r, h);
                assert_eq!(
                    Wide::to_array(w)[lane].to_bits(),
                    ws.to_bits(),
                    "{} W at {r}",
                    K::NAME
                );
                assert_eq!(
                    Wide::to_array(f)[lane].to_bits(),
                    fs.to_bits(),
                    "{} F at {r}",
                    K::NAME
                );
            }
        }
    }
}

#[test]
fn gradient_factor_lanes_match_scalar_bits() {
    check_factor_lanes::<WendlandC2, 2>();
    check_factor_lanes::<WendlandC2, 3>();
    check_factor_lanes::<QuinticSpline, 2>();
    check_factor_lanes::<CubicSpline, 2>();
}
