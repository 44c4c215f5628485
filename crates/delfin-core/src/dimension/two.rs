//! Rotations in 2D: about z, by an angle.

use super::{Dim, Rotations};
use crate::vector::Vector;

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

    fn angular_component(a: &f64, _k: usize) -> f64 {
        *a
    }

    fn angular_unit(_k: usize) -> f64 {
        1.0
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
