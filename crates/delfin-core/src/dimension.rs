//! What rigid motion needs and 2D and 3D do differently: the orientation (an angle about z; a
//! rotation), the angular velocity, acceleration and torque (a scalar; a vector), the moment of
//! inertia (a scalar; a tensor) and which rotations a free body may take. Everything else in
//! delfin is written once for any `D`; these sit behind [`Rotations`], implemented for
//! [`Dim<2>`] and [`Dim<3>`].

use crate::vector::Vector;
use std::fmt::Debug;

/// The dimension `D` as a type, for [`Rotations`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Dim<const D: usize>;

/// Rotations in `D` dimensions.
pub trait Rotations<const D: usize> {
    /// An orientation: the rotation from the body frame to the world frame.
    type Orientation: Copy + Debug + PartialEq + Send + Sync;
    /// An angular velocity, angular acceleration, torque or angular momentum.
    type Angular: Copy + Debug + PartialEq + Send + Sync;
    /// A moment of inertia (about the centre of mass, in the body frame).
    type Inertia: Copy + Debug + PartialEq + Send + Sync;
    /// Which rotations of a free body move (true: free).
    type Locks: Copy + Debug + PartialEq + Send + Sync;
    /// Components of an angular quantity (1 in 2D, 3 in 3D).
    const ANGULAR: usize;
    /// Components of an orientation (1 in 2D, 4 in 3D: a unit quaternion).
    const ORIENTATION: usize;

    /// No rotation.
    fn identity() -> Self::Orientation;
    /// The zero angular quantity.
    fn zero() -> Self::Angular;
    /// `R v`.
    fn rotate(o: &Self::Orientation, v: &Vector<D>) -> Vector<D>;
    /// `Rᵀ v`.
    fn unrotate(o: &Self::Orientation, v: &Vector<D>) -> Vector<D>;
    /// `ω × r`.
    fn cross(w: &Self::Angular, r: &Vector<D>) -> Vector<D>;
    /// `r × f`.
    fn moment(r: &Vector<D>, f: &Vector<D>) -> Self::Angular;
    /// `a + s b`.
    fn add_scaled(a: &Self::Angular, s: f64, b: &Self::Angular) -> Self::Angular;
    /// `a − b`.
    fn sub(a: &Self::Angular, b: &Self::Angular) -> Self::Angular;
    /// `a / d`, component by component.
    fn divide(a: &Self::Angular, d: f64) -> Self::Angular;
    /// Velocity and acceleration of the body point at lever arm `r` (world frame) from a
    /// reference point moving with `v` and `a` while the body turns at `w` and `alpha`:
    /// `v + ω × r` and `a + α × r + ω × (ω × r)`.
    fn point_motion(
        v: &Vector<D>,
        w: &Self::Angular,
        a: &Vector<D>,
        alpha: &Self::Angular,
        r: &Vector<D>,
    ) -> (Vector<D>, Vector<D>);
    /// The orientation `o0` advanced by `c w` (`w` an angular velocity in the world frame).
    fn advance(o0: &Self::Orientation, c: f64, w: &Self::Angular) -> Self::Orientation;
    /// The inertia of a unit mass at `r` from the centre.
    fn point_inertia(r: &Vector<D>) -> Self::Inertia;
    /// The rate of [`point_inertia`](Self::point_inertia) for a point moving at `v`.
    fn point_inertia_rate(r: &Vector<D>, v: &Vector<D>) -> Self::Inertia;
    /// `a + s b` for inertias.
    fn inertia_add_scaled(a: &Self::Inertia, s: f64, b: &Self::Inertia) -> Self::Inertia;
    /// The zero inertia.
    fn zero_inertia() -> Self::Inertia;
    /// The angular acceleration (world frame) of a deforming body, per unit mass: its inertia
    /// `I` about the centre of mass and rate `İ`, its internal angular momentum `h` (the
    /// deformation's, about the centre of mass) and rate `ḣ`, all in the body frame, under the
    /// torque `T` about the centre of mass (world frame): `I α = Rᵀ T − İ ω − ḣ − ω × (I ω + h)`
    /// in the body frame (the last term vanishes in 2D).
    #[allow(clippy::too_many_arguments)]
    fn deforming_angular_acceleration(
        inertia: &Self::Inertia,
        inertia_rate: &Self::Inertia,
        spin: &Self::Angular,
        spin_rate: &Self::Angular,
        o: &Self::Orientation,
        torque: &Self::Angular,
        omega: &Self::Angular,
    ) -> Self::Angular;
    /// `I⁻¹ (T − ω × I ω)` with `I` rotated to the world frame by `o`.
    fn angular_acceleration(
        inertia: &Self::Inertia,
        o: &Self::Orientation,
        torque: &Self::Angular,
        omega: &Self::Angular,
    ) -> Self::Angular;
    /// `a` with its locked components zeroed.
    fn lock(a: &Self::Angular, locks: &Self::Locks) -> Self::Angular;
    /// The components, for files.
    fn angular_values(a: &Self::Angular) -> Vec<f64>;
    /// From [`angular_values`](Self::angular_values); `None` for the wrong count.
    fn angular_from(v: &[f64]) -> Option<Self::Angular>;
    /// The components of an orientation, for files.
    fn orientation_values(o: &Self::Orientation) -> Vec<f64>;
    /// From [`orientation_values`](Self::orientation_values); `None` for the wrong count.
    fn orientation_from(v: &[f64]) -> Option<Self::Orientation>;
}

/// The orientation type in `D` dimensions.
pub type Orientation<const D: usize> = <Dim<D> as Rotations<D>>::Orientation;
/// The angular-quantity type in `D` dimensions.
pub type Angular<const D: usize> = <Dim<D> as Rotations<D>>::Angular;
/// The moment-of-inertia type in `D` dimensions.
pub type Inertia<const D: usize> = <Dim<D> as Rotations<D>>::Inertia;
/// The rotation-locks type in `D` dimensions.
pub type RotationLocks<const D: usize> = <Dim<D> as Rotations<D>>::Locks;

/// In 2D a body turns about z: the orientation is the counter-clockwise angle, and angular
/// quantities and the inertia are scalars.
impl Rotations<2> for Dim<2> {
    type Orientation = f64;
    type Angular = f64;
    type Inertia = f64;
    type Locks = bool;
    const ANGULAR: usize = 1;
    const ORIENTATION: usize = 1;

    fn identity() -> f64 {
        0.0
    }

    fn zero() -> f64 {
        0.0
    }

    #[inline]
    fn rotate(angle: &f64, v: &Vector<2>) -> Vector<2> {
        let mut r = *v;
        if *angle != 0.0 {
            let (s, c) = angle.sin_cos();
            r[0] = c * v[0] - s * v[1];
            r[1] = s * v[0] + c * v[1];
        }
        r
    }

    #[inline]
    fn unrotate(angle: &f64, v: &Vector<2>) -> Vector<2> {
        Self::rotate(&-angle, v)
    }

    #[inline]
    fn cross(w: &f64, r: &Vector<2>) -> Vector<2> {
        [-w * r[1], w * r[0]]
    }

    #[inline]
    fn moment(r: &Vector<2>, f: &Vector<2>) -> f64 {
        r[0] * f[1] - r[1] * f[0]
    }

    fn add_scaled(a: &f64, s: f64, b: &f64) -> f64 {
        a + s * b
    }

    #[inline]
    fn point_motion(
        v: &Vector<2>,
        w: &f64,
        a: &Vector<2>,
        alpha: &f64,
        arm: &Vector<2>,
    ) -> (Vector<2>, Vector<2>) {
        let (w, alpha) = (*w, *alpha);
        let mut u = *v;
        let mut acc = *a;
        u[0] -= w * arm[1];
        u[1] += w * arm[0];
        acc[0] += -alpha * arm[1] - w * w * arm[0];
        acc[1] += alpha * arm[0] - w * w * arm[1];
        (u, acc)
    }

    fn sub(a: &f64, b: &f64) -> f64 {
        a - b
    }

    fn divide(a: &f64, d: f64) -> f64 {
        a / d
    }

    fn advance(angle: &f64, c: f64, w: &f64) -> f64 {
        angle + c * w
    }

    fn angular_acceleration(inertia: &f64, _o: &f64, torque: &f64, _omega: &f64) -> f64 {
        torque / inertia
    }

    fn point_inertia(r: &Vector<2>) -> f64 {
        r[0] * r[0] + r[1] * r[1]
    }

    fn point_inertia_rate(r: &Vector<2>, v: &Vector<2>) -> f64 {
        2.0 * (r[0] * v[0] + r[1] * v[1])
    }

    fn inertia_add_scaled(a: &f64, s: f64, b: &f64) -> f64 {
        a + s * b
    }

    fn zero_inertia() -> f64 {
        0.0
    }

    fn deforming_angular_acceleration(
        inertia: &f64,
        inertia_rate: &f64,
        _spin: &f64,
        spin_rate: &f64,
        _o: &f64,
        torque: &f64,
        omega: &f64,
    ) -> f64 {
        (torque - inertia_rate * omega - spin_rate) / inertia
    }

    fn lock(a: &f64, free: &bool) -> f64 {
        if *free {
            *a
        } else {
            0.0
        }
    }

    fn angular_values(a: &f64) -> Vec<f64> {
        vec![*a]
    }

    fn angular_from(v: &[f64]) -> Option<f64> {
        (v.len() == 1).then(|| v[0])
    }

    fn orientation_values(o: &f64) -> Vec<f64> {
        vec![*o]
    }

    fn orientation_from(v: &[f64]) -> Option<f64> {
        (v.len() == 1).then(|| v[0])
    }
}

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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quarter_turn_about_z_agrees_in_2d_and_3d() {
        let half = std::f64::consts::FRAC_PI_2;
        let q = <Dim<3> as Rotations<3>>::advance(&Dim::<3>::identity(), half, &[0.0, 0.0, 1.0]);
        let r3 = Dim::<3>::rotate(&q, &[1.0, 2.0, 3.0]);
        let r2 = Dim::<2>::rotate(&half, &[1.0, 2.0]);
        for k in 0..2 {
            assert!((r3[k] - r2[k]).abs() < 1e-15, "{r3:?} {r2:?}");
        }
        assert!((r3[2] - 3.0).abs() < 1e-15);
        let back = Dim::<3>::unrotate(&q, &r3);
        assert!((back[0] - 1.0).abs() < 1e-15 && (back[1] - 2.0).abs() < 1e-15);
        // ω × r and r × f
        assert_eq!(Dim::<2>::cross(&2.0, &[1.0, 0.0]), [0.0, 2.0]);
        assert_eq!(
            Dim::<3>::cross(&[0.0, 0.0, 2.0], &[1.0, 0.0, 0.0]),
            [0.0, 2.0, 0.0]
        );
        assert_eq!(Dim::<2>::moment(&[1.0, 0.0], &[0.0, 3.0]), 3.0);
    }

    #[test]
    fn a_symmetric_top_spinning_about_its_axis_feels_no_gyroscopic_torque() {
        let inertia = [[2.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 1.0]];
        let q = Dim::<3>::identity();
        let a = Dim::<3>::angular_acceleration(&inertia, &q, &[0.0; 3], &[0.0, 0.0, 5.0]);
        assert_eq!(a, [0.0; 3]);
        // a torque about x turns it at T/I_xx
        let a = Dim::<3>::angular_acceleration(&inertia, &q, &[4.0, 0.0, 0.0], &[0.0; 3]);
        assert!((a[0] - 2.0).abs() < 1e-15);
        // in 2D, T / I
        assert_eq!(Dim::<2>::angular_acceleration(&4.0, &0.3, &2.0, &1.0), 0.5);
    }
}
