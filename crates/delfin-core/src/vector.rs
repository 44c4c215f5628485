//! Small fixed-size vector helpers on `[f64; D]`, and the few operations that differ between
//! dimensions (the D×D inverse) behind the [`Dimension`] trait.

/// A point or vector in `D` dimensions.
pub type Vector<const D: usize> = [f64; D];

/// A D×D matrix, row-major.
pub type Matrix<const D: usize> = [[f64; D]; D];

/// The zero vector.
#[inline(always)]
pub fn zero<const D: usize>() -> Vector<D> {
    [0.0; D]
}

/// Dot product.
#[inline(always)]
pub fn dot<const D: usize>(a: &Vector<D>, b: &Vector<D>) -> f64 {
    let mut s = 0.0;
    for k in 0..D {
        s += a[k] * b[k];
    }
    s
}

/// Squared Euclidean norm.
#[inline(always)]
pub fn norm2<const D: usize>(a: &Vector<D>) -> f64 {
    dot(a, a)
}

/// Euclidean norm.
#[inline(always)]
pub fn norm<const D: usize>(a: &Vector<D>) -> f64 {
    norm2(a).sqrt()
}

/// `a + s b`.
#[inline(always)]
pub fn axpy<const D: usize>(a: &Vector<D>, s: f64, b: &Vector<D>) -> Vector<D> {
    let mut out = *a;
    for k in 0..D {
        out[k] += s * b[k];
    }
    out
}

/// `a - b`.
#[inline(always)]
pub fn sub<const D: usize>(a: &Vector<D>, b: &Vector<D>) -> Vector<D> {
    let mut out = *a;
    for k in 0..D {
        out[k] -= b[k];
    }
    out
}

/// `s a`.
#[inline(always)]
pub fn scale<const D: usize>(s: f64, a: &Vector<D>) -> Vector<D> {
    let mut out = *a;
    for v in out.iter_mut() {
        *v *= s;
    }
    out
}

/// Matrix–vector product `m a`.
#[inline(always)]
pub fn mat_vec<const D: usize>(m: &Matrix<D>, a: &Vector<D>) -> Vector<D> {
    let mut out = [0.0; D];
    for r in 0..D {
        out[r] = dot(&m[r], a);
    }
    out
}

/// The D×D identity.
pub fn identity<const D: usize>() -> Matrix<D> {
    let mut m = [[0.0; D]; D];
    for (k, row) in m.iter_mut().enumerate() {
        row[k] = 1.0;
    }
    m
}

/// Smallest eigenvalue of a symmetric D×D matrix (D ≤ 3; only the upper triangle is read).
/// D = 2 by the closed form `(a + d)/2 − √(((a − d)/2)² + b²)`; D = 3 by the trigonometric
/// form of the cubic's roots (Smith 1961, CACM 4:168).
pub fn smallest_eigenvalue_symmetric<const D: usize>(m: &Matrix<D>) -> f64 {
    match D {
        1 => m[0][0],
        2 => {
            let mean = 0.5 * (m[0][0] + m[1][1]);
            let half = 0.5 * (m[0][0] - m[1][1]);
            mean - half.hypot(m[0][1])
        }
        3 => {
            let off = m[0][1] * m[0][1] + m[0][2] * m[0][2] + m[1][2] * m[1][2];
            let q = (m[0][0] + m[1][1] + m[2][2]) / 3.0;
            if off == 0.0 {
                return m[0][0].min(m[1][1]).min(m[2][2]);
            }
            let d = [m[0][0] - q, m[1][1] - q, m[2][2] - q];
            let p = ((d[0] * d[0] + d[1] * d[1] + d[2] * d[2] + 2.0 * off) / 6.0).sqrt();
            // det((m − qI)/p) / 2
            let b = [
                [d[0] / p, m[0][1] / p, m[0][2] / p],
                [m[0][1] / p, d[1] / p, m[1][2] / p],
                [m[0][2] / p, m[1][2] / p, d[2] / p],
            ];
            let det = b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[2][1])
                - b[0][1] * (b[1][0] * b[2][2] - b[1][2] * b[2][0])
                + b[0][2] * (b[1][0] * b[2][1] - b[1][1] * b[2][0]);
            let phi = (0.5 * det).clamp(-1.0, 1.0).acos() / 3.0;
            // the smallest of q + 2p cos(φ + 2πk/3)
            q + 2.0 * p * (phi + 2.0 * std::f64::consts::PI / 3.0).cos()
        }
        _ => panic!("smallest_eigenvalue_symmetric: D = {D} is not supported"),
    }
}

/// Inverse of a small matrix by Gauss–Jordan elimination with partial pivoting.
///
/// Returns `None` when the matrix is singular (a pivot below `1e-300` in magnitude), which
/// happens for particles with too few neighbours to span the space.
pub fn inverse<const D: usize>(m: &Matrix<D>) -> Option<Matrix<D>> {
    if D == 2 {
        let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        if det.abs() < 1e-300 {
            return None;
        }
        let mut out = [[0.0; D]; D];
        out[0][0] = m[1][1] / det;
        out[0][1] = -m[0][1] / det;
        out[1][0] = -m[1][0] / det;
        out[1][1] = m[0][0] / det;
        return Some(out);
    }
    let mut a = *m;
    let mut inv = identity::<D>();
    for col in 0..D {
        let mut pivot = col;
        for row in col + 1..D {
            if a[row][col].abs() > a[pivot][col].abs() {
                pivot = row;
            }
        }
        if a[pivot][col].abs() < 1e-300 {
            return None;
        }
        a.swap(col, pivot);
        inv.swap(col, pivot);
        let p = a[col][col];
        for k in 0..D {
            a[col][k] /= p;
            inv[col][k] /= p;
        }
        for row in 0..D {
            if row != col {
                let f = a[row][col];
                for k in 0..D {
                    a[row][k] -= f * a[col][k];
                    inv[row][k] -= f * inv[col][k];
                }
            }
        }
    }
    Some(inv)
}

/// Smallest eigenvalue of the symmetric part of a matrix (closed form in 2D, power-free
/// Jacobi sweeps in 3D).
pub fn smallest_eigenvalue<const D: usize>(m: &Matrix<D>) -> f64 {
    let mut s = [[0.0; D]; D];
    for r in 0..D {
        for c in 0..D {
            s[r][c] = 0.5 * (m[r][c] + m[c][r]);
        }
    }
    match D {
        1 => s[0][0],
        2 => {
            let tr = s[0][0] + s[1][1];
            let det = s[0][0] * s[1][1] - s[0][1] * s[1][0];
            let disc = (0.25 * tr * tr - det).max(0.0).sqrt();
            0.5 * tr - disc
        }
        _ => {
            // Cyclic Jacobi rotations: converges quadratically for small symmetric matrices.
            for _ in 0..32 {
                let mut off = 0.0;
                for p in 0..D {
                    for q in p + 1..D {
                        off += s[p][q] * s[p][q];
                    }
                }
                if off < 1e-30 {
                    break;
                }
                for p in 0..D {
                    for q in p + 1..D {
                        if s[p][q].abs() < 1e-300 {
                            continue;
                        }
                        let theta = (s[q][q] - s[p][p]) / (2.0 * s[p][q]);
                        let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                        let c = 1.0 / (t * t + 1.0).sqrt();
                        let sn = t * c;
                        for k in 0..D {
                            let skp = s[k][p];
                            let skq = s[k][q];
                            s[k][p] = c * skp - sn * skq;
                            s[k][q] = sn * skp + c * skq;
                        }
                        for k in 0..D {
                            let spk = s[p][k];
                            let sqk = s[q][k];
                            s[p][k] = c * spk - sn * sqk;
                            s[q][k] = sn * spk + c * sqk;
                        }
                    }
                }
            }
            (0..D).map(|k| s[k][k]).fold(f64::INFINITY, f64::min)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn smallest_eigenvalues_of_symmetric_matrices() {
        assert_eq!(smallest_eigenvalue_symmetric(&[[0.7]]), 0.7);
        // [[2, 1], [1, 2]]: eigenvalues 1 and 3
        let m2 = [[2.0, 1.0], [1.0, 2.0]];
        assert!((smallest_eigenvalue_symmetric(&m2) - 1.0).abs() < 1e-14);
        assert!((smallest_eigenvalue_symmetric(&[[0.3, 0.0], [0.0, 0.9]]) - 0.3).abs() < 1e-15);
        // [[2, -1, 0], [-1, 2, -1], [0, -1, 2]]: eigenvalues 2 − √2, 2, 2 + √2
        let m3 = [[2.0, -1.0, 0.0], [-1.0, 2.0, -1.0], [0.0, -1.0, 2.0]];
        let l = smallest_eigenvalue_symmetric(&m3);
        assert!((l - (2.0 - 2f64.sqrt())).abs() < 1e-13, "{l}");
        assert_eq!(
            smallest_eigenvalue_symmetric(&[[1.0, 0.0, 0.0], [0.0, 0.4, 0.0], [0.0, 0.0, 2.0]]),
            0.4
        );
        // a rotated diag(0.5, 1, 1.5): the eigenvalues do not change
        let (c, s) = (0.6f64, 0.8f64);
        let r = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]];
        let d = [0.5, 1.0, 1.5];
        let mut m = [[0.0; 3]; 3];
        for a in 0..3 {
            for b in 0..3 {
                m[a][b] = (0..3).map(|k| r[a][k] * d[k] * r[b][k]).sum();
            }
        }
        assert!((smallest_eigenvalue_symmetric(&m) - 0.5).abs() < 1e-13);
    }

    #[test]
    fn inverse_2d_and_3d() {
        let m2 = [[2.0, 1.0], [0.5, 3.0]];
        let i2 = inverse(&m2).unwrap();
        let p = [
            dot(&m2[0], &[i2[0][0], i2[1][0]]),
            dot(&m2[0], &[i2[0][1], i2[1][1]]),
        ];
        assert!((p[0] - 1.0).abs() < 1e-14 && p[1].abs() < 1e-14);
        let m3 = [[4.0, 1.0, 0.0], [1.0, 3.0, 1.0], [0.0, 1.0, 2.0]];
        let i3 = inverse(&m3).unwrap();
        for r in 0..3 {
            for c in 0..3 {
                let v: f64 = (0..3).map(|k| m3[r][k] * i3[k][c]).sum();
                let e = if r == c { 1.0 } else { 0.0 };
                assert!((v - e).abs() < 1e-13, "{r}{c}: {v}");
            }
        }
        assert!(inverse(&[[1.0, 2.0], [2.0, 4.0]]).is_none());
    }

    #[test]
    fn eigenvalues() {
        assert!((smallest_eigenvalue(&[[2.0, 0.0], [0.0, 0.5]]) - 0.5).abs() < 1e-14);
        // eigenvalues of [[2,1],[1,2]] are 1 and 3
        assert!((smallest_eigenvalue(&[[2.0, 1.0], [1.0, 2.0]]) - 1.0).abs() < 1e-14);
        let m3 = [[2.0, 1.0, 0.0], [1.0, 2.0, 0.0], [0.0, 0.0, 5.0]];
        assert!((smallest_eigenvalue(&m3) - 1.0).abs() < 1e-12);
    }
}
