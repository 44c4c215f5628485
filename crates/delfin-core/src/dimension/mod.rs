//! What rigid motion needs and 2D and 3D do differently: the orientation (an angle about z; a
//! rotation), the angular velocity, acceleration and torque (a scalar; a vector), the moment of
//! inertia (a scalar; a tensor) and which rotations a free body may take. Everything else in
//! delfin is written once for any `D`; these sit behind [`Rotations`], implemented for
//! [`Dim<2>`] and [`Dim<3>`].

mod three;
mod two;

pub use three::Quaternion;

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
    /// Component `k` (below [`ANGULAR`](Self::ANGULAR)) of an angular quantity.
    fn angular_component(a: &Self::Angular, k: usize) -> f64;
    /// The angular quantity with component `k` 1 and the others 0.
    fn angular_unit(k: usize) -> Self::Angular;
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
