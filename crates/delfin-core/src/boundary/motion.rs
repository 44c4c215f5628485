//! Rigid motion of walls and bodies: the body state, prescribed kinematics and the free
//! rigid-body equations `M dV_c/dt = M f + F`, `I dω/dt = T` (equations.md §5).
//!
//! Rotation is planar (about the z axis, the yaw of a 2D body); in 3D the same single angle
//! rotates the x–y components.

use crate::vector::Vector;

/// Position, orientation and their rates for one body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyState<const D: usize> {
    /// Reference point (centre of rotation, centre of mass for free bodies).
    pub centre: Vector<D>,
    /// Rotation angle about z, radians, counter-clockwise.
    pub angle: f64,
    /// Velocity of the reference point.
    pub velocity: Vector<D>,
    /// Angular velocity about z.
    pub omega: f64,
    /// Acceleration of the reference point.
    pub acceleration: Vector<D>,
    /// Angular acceleration about z.
    pub angular_acceleration: f64,
}

impl<const D: usize> BodyState<D> {
    /// A body at rest at `centre`.
    pub fn at_rest(centre: Vector<D>) -> Self {
        BodyState {
            centre,
            angle: 0.0,
            velocity: [0.0; D],
            omega: 0.0,
            acceleration: [0.0; D],
            angular_acceleration: 0.0,
        }
    }

    /// Rotates a body-frame offset by the current angle.
    #[inline]
    pub fn rotate(&self, offset: &Vector<D>) -> Vector<D> {
        let mut r = *offset;
        if D >= 2 && self.angle != 0.0 {
            let (s, c) = self.angle.sin_cos();
            r[0] = c * offset[0] - s * offset[1];
            r[1] = s * offset[0] + c * offset[1];
        }
        r
    }

    /// Velocity and acceleration of the body point at lever arm `arm` (world frame) from the
    /// reference point: `V + ω × r` and `A + α × r − ω² r`.
    #[inline]
    pub fn point_motion(&self, arm: &Vector<D>) -> (Vector<D>, Vector<D>) {
        let mut u = self.velocity;
        let mut a = self.acceleration;
        if D >= 2 {
            let (w, alpha) = (self.omega, self.angular_acceleration);
            u[0] -= w * arm[1];
            u[1] += w * arm[0];
            a[0] += -alpha * arm[1] - w * w * arm[0];
            a[1] += alpha * arm[0] - w * w * arm[1];
        }
        (u, a)
    }
}

/// A prescribed rigid motion: the body's state at time t.
pub trait Kinematics<const D: usize>: Send + Sync {
    /// State (position, angle, velocities, accelerations) at time `t`.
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

impl<const D: usize> Kinematics<D> for Towed<D> {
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

/// Which rigid degrees of freedom of a free body move.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeDofs<const D: usize> {
    /// Translation per axis (surge, sway, heave).
    pub translation: [bool; D],
    /// Rotation about z (yaw).
    pub rotation: bool,
}

/// How a wall or body moves.
pub enum Motion<const D: usize> {
    /// Does not move (its surface may still slide, see [`super::Body::surface_velocity`]).
    Fixed,
    /// Moves as prescribed.
    Prescribed(Box<dyn Kinematics<D>>),
    /// Moves under the fluid loads and the body force.
    Free {
        /// Mass M.
        mass: f64,
        /// Moment of inertia about z through the centre, I.
        inertia: f64,
        /// The free degrees of freedom; the others stay at their initial rates.
        dofs: FreeDofs<D>,
    },
}

impl<const D: usize> std::fmt::Debug for Motion<D> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Motion::Fixed => write!(f, "Fixed"),
            Motion::Prescribed(_) => write!(f, "Prescribed"),
            Motion::Free {
                mass,
                inertia,
                dofs,
            } => write!(
                f,
                "Free {{ mass: {mass}, inertia: {inertia}, dofs: {dofs:?} }}"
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
        s.angle = std::f64::consts::FRAC_PI_2;
        let r = s.rotate(&[1.0, 0.0]);
        assert!(r[0].abs() < 1e-15 && (r[1] - 1.0).abs() < 1e-15);
        s.omega = 2.0;
        let (u, a) = s.point_motion(&[1.0, 0.0]);
        assert_eq!(u, [0.0, 2.0]);
        assert_eq!(a, [-4.0, 0.0]);
    }
}
