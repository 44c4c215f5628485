//! Rotations in 3D: unit quaternions, angular vectors and inertia tensors.

use super::{Dim, Rotations};
use crate::vector::Vector;

/// A unit quaternion `[w, x, y, z]`.
pub type Quaternion = [f64; 4];

fn quaternion_product(a: &Quaternion, b: &Quaternion) -> Quaternion {
    [
        a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
        a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
        a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
        a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
    ]
}

fn rotation_matrix(q: &Quaternion) -> [[f64; 3]; 3] {
    let [w, x, y, z] = *q;
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

fn cross3(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// In 3D the orientation is a unit quaternion and angular quantities are vectors; the
/// inertia is a tensor in the body frame, and each rotation axis can be locked.
impl Rotations<3> for Dim<3> {
    type Orientation = Quaternion;
    type Angular = [f64; 3];
    type Inertia = [[f64; 3]; 3];
    type Locks = [bool; 3];
    const ANGULAR: usize = 3;
    const ORIENTATION: usize = 4;

    fn identity() -> Quaternion {
        [1.0, 0.0, 0.0, 0.0]
    }

    fn zero() -> [f64; 3] {
        [0.0; 3]
    }

    fn rotate(q: &Quaternion, v: &Vector<3>) -> Vector<3> {
        crate::vector::mat_vec(&rotation_matrix(q), v)
    }

    fn unrotate(q: &Quaternion, v: &Vector<3>) -> Vector<3> {
        Self::rotate(&[q[0], -q[1], -q[2], -q[3]], v)
    }

    fn cross(w: &[f64; 3], r: &Vector<3>) -> Vector<3> {
        cross3(w, r)
    }

    fn moment(r: &Vector<3>, f: &Vector<3>) -> [f64; 3] {
        cross3(r, f)
    }

    fn add_scaled(a: &[f64; 3], s: f64, b: &[f64; 3]) -> [f64; 3] {
        [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]]
    }

    fn point_motion(
        v: &Vector<3>,
        w: &[f64; 3],
        a: &Vector<3>,
        alpha: &[f64; 3],
        r: &Vector<3>,
    ) -> (Vector<3>, Vector<3>) {
        let wr = cross3(w, r);
        let ar = cross3(alpha, r);
        let wwr = cross3(w, &wr);
        let mut u = *v;
        let mut acc = *a;
        for k in 0..3 {
            u[k] += wr[k];
            acc[k] += ar[k] + wwr[k];
        }
        (u, acc)
    }

    fn sub(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
        [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
    }

    fn divide(a: &[f64; 3], d: f64) -> [f64; 3] {
        [a[0] / d, a[1] / d, a[2] / d]
    }

    /// `exp(c ω/2) ⊗ q0`, renormalised.
    fn advance(q0: &Quaternion, c: f64, w: &[f64; 3]) -> Quaternion {
        let theta = c * crate::vector::norm(w);
        if theta == 0.0 {
            return *q0;
        }
        let (s, co) = (0.5 * theta).sin_cos();
        let k = s / crate::vector::norm(w);
        let dq = [co, k * w[0], k * w[1], k * w[2]];
        let q = quaternion_product(&dq, q0);
        let n = q.iter().map(|v| v * v).sum::<f64>().sqrt();
        [q[0] / n, q[1] / n, q[2] / n, q[3] / n]
    }

    fn angular_acceleration(
        inertia: &[[f64; 3]; 3],
        q: &Quaternion,
        torque: &[f64; 3],
        omega: &[f64; 3],
    ) -> [f64; 3] {
        // I_w = R I Rᵀ
        let r = rotation_matrix(q);
        let mut iw = [[0.0; 3]; 3];
        for a in 0..3 {
            for b in 0..3 {
                for k in 0..3 {
                    for l in 0..3 {
                        iw[a][b] += r[a][k] * inertia[k][l] * r[b][l];
                    }
                }
            }
        }
        let l = crate::vector::mat_vec(&iw, omega);
        let gyro = cross3(omega, &l);
        let rhs = [
            torque[0] - gyro[0],
            torque[1] - gyro[1],
            torque[2] - gyro[2],
        ];
        match crate::vector::inverse(&iw) {
            Some(inv) => crate::vector::mat_vec(&inv, &rhs),
            None => [0.0; 3],
        }
    }

    fn point_inertia(r: &Vector<3>) -> [[f64; 3]; 3] {
        let r2 = crate::vector::norm2(r);
        let mut m = [[0.0; 3]; 3];
        for a in 0..3 {
            for b in 0..3 {
                m[a][b] = if a == b { r2 } else { 0.0 } - r[a] * r[b];
            }
        }
        m
    }

    fn point_inertia_rate(r: &Vector<3>, v: &Vector<3>) -> [[f64; 3]; 3] {
        let rv = 2.0 * crate::vector::dot(r, v);
        let mut m = [[0.0; 3]; 3];
        for a in 0..3 {
            for b in 0..3 {
                m[a][b] = if a == b { rv } else { 0.0 } - (v[a] * r[b] + r[a] * v[b]);
            }
        }
        m
    }

    fn inertia_add_scaled(a: &[[f64; 3]; 3], s: f64, b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
        let mut m = *a;
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] += s * b[i][j];
            }
        }
        m
    }

    fn zero_inertia() -> [[f64; 3]; 3] {
        [[0.0; 3]; 3]
    }

    fn deforming_angular_acceleration(
        inertia: &[[f64; 3]; 3],
        inertia_rate: &[[f64; 3]; 3],
        spin: &[f64; 3],
        spin_rate: &[f64; 3],
        q: &Quaternion,
        torque: &[f64; 3],
        omega: &[f64; 3],
    ) -> [f64; 3] {
        use crate::vector::mat_vec;
        let t_b = Self::unrotate(q, torque);
        let w_b = Self::unrotate(q, omega);
        let iw = mat_vec(inertia, &w_b);
        let idot_w = mat_vec(inertia_rate, &w_b);
        let l = [iw[0] + spin[0], iw[1] + spin[1], iw[2] + spin[2]];
        let gyro = cross3(&w_b, &l);
        let mut rhs = [0.0; 3];
        for k in 0..3 {
            rhs[k] = t_b[k] - idot_w[k] - spin_rate[k] - gyro[k];
        }
        let alpha_b = match crate::vector::inverse(inertia) {
            Some(inv) => mat_vec(&inv, &rhs),
            None => [0.0; 3],
        };
        Self::rotate(q, &alpha_b)
    }

    fn lock(a: &[f64; 3], free: &[bool; 3]) -> [f64; 3] {
        let mut r = *a;
        for k in 0..3 {
            if !free[k] {
                r[k] = 0.0;
            }
        }
        r
    }

    fn angular_component(a: &[f64; 3], k: usize) -> f64 {
        a[k]
    }

    fn angular_unit(k: usize) -> [f64; 3] {
        let mut e = [0.0; 3];
        e[k] = 1.0;
        e
    }

    fn angular_values(a: &[f64; 3]) -> Vec<f64> {
        a.to_vec()
    }

    fn angular_from(v: &[f64]) -> Option<[f64; 3]> {
        (v.len() == 3).then(|| [v[0], v[1], v[2]])
    }

    fn orientation_values(q: &Quaternion) -> Vec<f64> {
        q.to_vec()
    }

    fn orientation_from(v: &[f64]) -> Option<Quaternion> {
        (v.len() == 4).then(|| [v[0], v[1], v[2], v[3]])
    }
}
