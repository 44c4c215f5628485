//! Rigid motion of walls and bodies: the body state, prescribed kinematics, and what moves a
//! free body (its mass, inertia and free degrees of freedom) under `M dV_c/dt = M f + F`,
//! `d(I ω)/dt = T` (docs/theory.md §13.1–13.2). A body's shape (rigid or deforming) is separate
//! (`deformation.rs`).

use crate::dimension::{Angular, Dim, Inertia, Orientation, RotationLocks, Rotations};
use crate::vector::Vector;

/// Position, orientation and their rates for one body: the body frame's origin (its reference
/// point) and rotation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyState<const D: usize>
where
    Dim<D>: Rotations<D>,
{
    /// Reference point (centre of rotation; the centre of mass of a rigid free body).
    pub centre: Vector<D>,
    /// Rotation from the body frame to the world frame (2D: the angle about z, radians,
    /// counter-clockwise).
    pub orientation: Orientation<D>,
    /// Velocity of the reference point.
    pub velocity: Vector<D>,
    /// Angular velocity.
    pub angular_velocity: Angular<D>,
    /// Acceleration of the reference point.
    pub acceleration: Vector<D>,
    /// Angular acceleration.
    pub angular_acceleration: Angular<D>,
}

impl<const D: usize> BodyState<D>
where
    Dim<D>: Rotations<D>,
{
    /// A body at rest at `centre`, unrotated.
    pub fn at_rest(centre: Vector<D>) -> Self {
        BodyState {
            centre,
            orientation: Dim::<D>::identity(),
            velocity: [0.0; D],
            angular_velocity: Dim::<D>::zero(),
            acceleration: [0.0; D],
            angular_acceleration: Dim::<D>::zero(),
        }
    }

    /// Rotates a body-frame offset into the world frame.
    #[inline]
    pub fn rotate(&self, offset: &Vector<D>) -> Vector<D> {
        Dim::<D>::rotate(&self.orientation, offset)
    }

    /// Velocity and acceleration of the body point at lever arm `arm` (world frame) from the
    /// reference point: `V + ω × r` and `A + α × r + ω × (ω × r)`.
    #[inline]
    pub fn point_motion(&self, arm: &Vector<D>) -> (Vector<D>, Vector<D>) {
        Dim::<D>::point_motion(
            &self.velocity,
            &self.angular_velocity,
            &self.acceleration,
            &self.angular_acceleration,
            arm,
        )
    }
}

/// A prescribed rigid motion: the body state at time t.
pub trait Kinematics<const D: usize>: Send + Sync
where
    Dim<D>: Rotations<D>,
{
    /// State (position, orientation, velocities, accelerations) at time `t`.
    fn state(&self, t: f64) -> BodyState<D>;
}

/// Translation at a constant velocity from `start`, reached after a smooth ramp of duration
/// `ramp` (velocity `V (t/T_r − sin(2π t/T_r)/(2π))`, so the acceleration starts and ends at zero).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Towed<const D: usize> {
    /// Position at t = 0.
    pub start: Vector<D>,
    /// Final velocity.
    pub velocity: Vector<D>,
    /// Ramp duration (0: impulsive start).
    pub ramp: f64,
}

impl<const D: usize> Kinematics<D> for Towed<D>
where
    Dim<D>: Rotations<D>,
{
    fn state(&self, t: f64) -> BodyState<D> {
        let two_pi = 2.0 * std::f64::consts::PI;
        // s(t): fraction of the final speed; d(t): distance in units of the final speed.
        let (s, ds, d) = if self.ramp > 0.0 && t < self.ramp {
            let tr = self.ramp;
            let x = t / tr;
            let s = x - (two_pi * x).sin() / two_pi;
            let ds = (1.0 - (two_pi * x).cos()) / tr;
            let d = tr * (0.5 * x * x + ((two_pi * x).cos() - 1.0) / (two_pi * two_pi));
            (s, ds, d)
        } else if self.ramp > 0.0 {
            let tr = self.ramp;
            (1.0, 0.0, 0.5 * tr + (t - tr))
        } else {
            (1.0, 0.0, t)
        };
        let mut state = BodyState::at_rest(self.start);
        for k in 0..D {
            state.centre[k] = self.start[k] + self.velocity[k] * d;
            state.velocity[k] = self.velocity[k] * s;
            state.acceleration[k] = self.velocity[k] * ds;
        }
        state
    }
}

/// Which rigid degrees of freedom of a free body move; the locked ones keep their rates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeDofs<const D: usize>
where
    Dim<D>: Rotations<D>,
{
    /// Translation per axis (surge, sway, heave).
    pub translation: [bool; D],
    /// Rotation (2D: yaw; 3D: about each axis).
    pub rotation: RotationLocks<D>,
}

/// The largest number of rigid degrees of freedom (3D: three translations, three rotations).
pub(super) const MAX_DOFS: usize = 6;

/// A square matrix over the generalised accelerations (the first `D + ANGULAR` rows and
/// columns are used).
pub(super) type DofMatrix = [[f64; MAX_DOFS]; MAX_DOFS];

/// How a wall or body moves as a rigid frame (its shape may deform within that frame).
pub enum RigidMotion<const D: usize>
where
    Dim<D>: Rotations<D>,
{
    /// Does not move (its surface may still slide, see [`super::Body::surface_velocity`]).
    Fixed,
    /// Moves as prescribed.
    Prescribed(Box<dyn Kinematics<D>>),
    /// Moves under the fluid loads and the body force.
    Free {
        /// Mass M.
        mass: f64,
        /// Moment of inertia about the reference point of a rigid shape. A deforming shape
        /// takes its centre of mass and inertia from its mass points at every instant
        /// ([`super::Shape::Deforming`]); this is their value in the reference configuration.
        inertia: Inertia<D>,
        /// The free degrees of freedom.
        dofs: FreeDofs<D>,
    },
}

impl<const D: usize> std::fmt::Debug for RigidMotion<D>
where
    Dim<D>: Rotations<D>,
{
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RigidMotion::Fixed => write!(f, "Fixed"),
            RigidMotion::Prescribed(_) => write!(f, "Prescribed"),
            RigidMotion::Free {
                mass,
                inertia,
                dofs,
            } => write!(
                f,
                "Free {{ mass: {mass}, inertia: {inertia:?}, dofs: {dofs:?} }}"
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn towed_ramp_is_consistent() {
        let k = Towed {
            start: [1.0, 2.0],
            velocity: [2.0, 0.0],
            ramp: 1.0,
        };
        // velocity is the derivative of the position, acceleration that of the velocity
        for &t in &[0.1, 0.5, 0.9, 1.5] {
            let e = 1e-6;
            let (a, b) = (k.state(t - e), k.state(t + e));
            let s = k.state(t);
            let v = (b.centre[0] - a.centre[0]) / (2.0 * e);
            let acc = (b.velocity[0] - a.velocity[0]) / (2.0 * e);
            assert!(
                (v - s.velocity[0]).abs() < 1e-7,
                "t {t}: {v} {}",
                s.velocity[0]
            );
            assert!((acc - s.acceleration[0]).abs() < 1e-6);
        }
        assert_eq!(k.state(0.0).centre, [1.0, 2.0]);
        assert!((k.state(2.0).velocity[0] - 2.0).abs() < 1e-15);
        // continuity of the position at the end of the ramp
        assert!((k.state(1.0 - 1e-12).centre[0] - k.state(1.0 + 1e-12).centre[0]).abs() < 1e-9);
    }

    #[test]
    fn rotation_and_point_motion() {
        let mut s = BodyState::<2>::at_rest([0.0, 0.0]);
        s.orientation = std::f64::consts::FRAC_PI_2;
        let r = s.rotate(&[1.0, 0.0]);
        assert!(r[0].abs() < 1e-15 && (r[1] - 1.0).abs() < 1e-15);
        s.angular_velocity = 2.0;
        let (u, a) = s.point_motion(&[1.0, 0.0]);
        assert_eq!(u, [0.0, 2.0]);
        assert_eq!(a, [-4.0, 0.0]);
    }
}
