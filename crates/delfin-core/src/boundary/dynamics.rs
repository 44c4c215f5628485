//! Free-body dynamics, integrated stage by stage with the fluid's weights so that fluid and
//! bodies advance as one system (docs/theory.md §13.2–13.5): the rates of a body's frame from its stage
//! loads, `M dV_c/dt = M f + F` and `d(I ω + h)/dt = T_c` about the centre of mass.
//!
//! For a rigid shape the reference point is the centre of mass: `dV/dt = f + F/M`,
//! `dω/dt = I⁻¹ (T − ω × I ω)` (`T/I` in 2D). For a deforming shape the centre of mass `c`
//! moves within the frame, and its inertia `I`, the deformation's angular momentum `h` and
//! their rates come from the shape's mass points (`deformation.rs`): the frame turns with
//! `I α = T_c − İ ω − ḣ (− ω × (I ω + h) in 3D)`, `T_c = T − R c × F`, and its reference point
//! accelerates with `f + F/M − [α × R c + ω × (ω × R c) + 2 ω × R ċ + R c̈]`. Locked degrees of
//! freedom keep their rates. The loads' dependence on the body's own acceleration through the
//! ghost pressure is solved for in each stage (`added_mass.rs`).

use super::added_mass;
use super::body::{Body, Loads, Shape};
use super::motion::{RigidMotion, MAX_DOFS};
use super::Boundary;
use crate::dimension::{Angular, Dim, Rotations};
use crate::domain::Domain;
use crate::vector::{dot, Vector};

impl<const D: usize> Boundary<D>
where
    Dim<D>: Rotations<D>,
{
    /// Saves the body states at the start of a step.
    pub(crate) fn begin_step(&mut self) {
        for body in &mut self.bodies {
            let i = &mut body.integration;
            i.saved = body.state;
            i.sum_weights = 0.0;
            i.sum_loads = Loads::zero();
        }
    }

    /// After each evaluation's loads: each free body's stage loads taken at the acceleration
    /// they produce (`added_mass.rs`), and the change this makes to each of its ghosts'
    /// pressure in [`Ghosts::pressure_change`](super::Ghosts), for the fluid's rates.
    pub(crate) fn solve_free_bodies(&mut self, body_force: &Vector<D>, domain: &Domain<D>) {
        let ghosts = &mut self.ghosts;
        for body in &mut self.bodies {
            if let RigidMotion::Free { .. } = body.motion {
                let (loads, change) = implicit_loads(body, body_force);
                body.stage_loads = loads;
                let centre = &body.state.centre;
                let mut translation = [0.0; D];
                translation.copy_from_slice(&change[..D]);
                let rotation = added_mass::unpack_angular::<D>(&change);
                let still = Dim::<D>::zero();
                for g in body.ghost_range() {
                    let arm = domain.displacement(&ghosts.position[g], centre);
                    // the wall's acceleration change δa + δα × r (no velocity terms)
                    let (_, da) =
                        Dim::<D>::point_motion(&[0.0; D], &still, &translation, &rotation, &arm);
                    ghosts.pressure_change[g] = -dot(&ghosts.pressure_per_acceleration[g], &da);
                }
            }
        }
    }

    /// One integrator stage for the bodies, mirroring the fluid's: evaluates each free body's
    /// rates from its stage loads and `body_force` (the loads [`solve_free_bodies`] left),
    /// accumulates `weight × rates`, and sets the state to `saved + c × rates` (prescribed
    /// bodies take their state at `t0 + c` at the next [`place`](Self::place)).
    ///
    /// [`solve_free_bodies`]: Self::solve_free_bodies
    pub(crate) fn stage(&mut self, body_force: &Vector<D>, c: f64, weight: f64, first: bool) {
        for body in &mut self.bodies {
            let (velocity, omega, acceleration, alpha) = rates(body, &body.stage_loads, body_force);
            let i = &mut body.integration;
            i.sum_weights += weight;
            i.sum_loads = i.sum_loads.add_scaled(weight, &body.stage_loads);
            if first {
                i.sum_velocity = [0.0; D];
                i.sum_acceleration = [0.0; D];
                i.sum_angular_velocity = Dim::<D>::zero();
                i.sum_angular_acceleration = Dim::<D>::zero();
            }
            for k in 0..D {
                i.sum_velocity[k] += weight * velocity[k];
                i.sum_acceleration[k] += weight * acceleration[k];
            }
            i.sum_angular_velocity = Dim::<D>::add_scaled(&i.sum_angular_velocity, weight, &omega);
            i.sum_angular_acceleration =
                Dim::<D>::add_scaled(&i.sum_angular_acceleration, weight, &alpha);
            if let RigidMotion::Free { .. } = body.motion {
                let s0 = i.saved;
                let s = &mut body.state;
                for k in 0..D {
                    s.centre[k] = s0.centre[k] + c * velocity[k];
                    s.velocity[k] = s0.velocity[k] + c * acceleration[k];
                }
                s.orientation = Dim::<D>::advance(&s0.orientation, c, &omega);
                s.angular_velocity = Dim::<D>::add_scaled(&s0.angular_velocity, c, &alpha);
                s.acceleration = acceleration;
                s.angular_acceleration = alpha;
            }
        }
    }

    /// Ends a step: free bodies go to `saved + c × Σ weight × rates`, and each body's step
    /// loads become the weighted mean of its stage loads.
    pub(crate) fn finish_step(&mut self, c: f64) {
        for body in &mut self.bodies {
            let i = &body.integration;
            if let RigidMotion::Free { .. } = body.motion {
                let s0 = i.saved;
                let s = &mut body.state;
                for k in 0..D {
                    s.centre[k] = s0.centre[k] + c * i.sum_velocity[k];
                    s.velocity[k] = s0.velocity[k] + c * i.sum_acceleration[k];
                }
                s.orientation = Dim::<D>::advance(&s0.orientation, c, &i.sum_angular_velocity);
                s.angular_velocity =
                    Dim::<D>::add_scaled(&s0.angular_velocity, c, &i.sum_angular_acceleration);
            }
            let w = i.sum_weights.max(f64::MIN_POSITIVE);
            body.loads = i.sum_loads.divided(w);
        }
    }
}

/// The stage loads of a free body at the acceleration they produce: with `A₀` the
/// acceleration its ghosts were placed with and `M_g` their lag mass, the loads
/// `L(A₀) − M_g (A − A₀)` where `(1 + B M_g) A = R(L(A₀) + M_g A₀)` (`added_mass.rs`). The
/// loads as evaluated where `M_g` is zero (the scheme's wall pass does not provide it). Also
/// returns the change `A − A₀` (zero where the loads are kept).
fn implicit_loads<const D: usize>(
    body: &Body<D>,
    body_force: &Vector<D>,
) -> (Loads<D>, [f64; MAX_DOFS])
where
    Dim<D>: Rotations<D>,
{
    let m = &body.integration.ghost_mass;
    let loads = &body.stage_loads;
    let n = added_mass::dofs::<D>();
    let unchanged = (*loads, [0.0; MAX_DOFS]);
    if m.iter().all(|row| row.iter().all(|v| *v == 0.0)) {
        return unchanged;
    }
    let s = &body.state;
    let placed = added_mass::pack(&s.acceleration, &s.angular_acceleration);
    let accel = |l: &Loads<D>| {
        let (_, _, a, alpha) = rates(body, l, body_force);
        added_mass::pack(&a, &alpha)
    };
    // the rates are affine in the loads: A = R₀ + B L, B's columns from unit loads
    let r0 = accel(&Loads::zero());
    let mut b = [[0.0; MAX_DOFS]; MAX_DOFS];
    for j in 0..n {
        let mut unit = [0.0; MAX_DOFS];
        unit[j] = 1.0;
        let r = accel(&added_mass::add_to_loads(&Loads::zero(), 1.0, &unit));
        for i in 0..n {
            b[i][j] = r[i] - r0[i];
        }
    }
    let lagged = added_mass::add_to_loads(loads, 1.0, &added_mass::times(m, &placed, n));
    let rhs = accel(&lagged);
    let mut lhs = [[0.0; MAX_DOFS]; MAX_DOFS];
    for i in 0..n {
        for j in 0..n {
            let mut bm = 0.0;
            for k in 0..n {
                bm += b[i][k] * m[k][j];
            }
            lhs[i][j] = bm + if i == j { 1.0 } else { 0.0 };
        }
    }
    let Some(a) = added_mass::solve(lhs, rhs, n) else {
        return unchanged;
    };
    let mut change = [0.0; MAX_DOFS];
    for k in 0..n {
        change[k] = a[k] - placed[k];
    }
    let solved = added_mass::add_to_loads(loads, -1.0, &added_mass::times(m, &change, n));
    (solved, change)
}

/// Rates of a body's frame under `loads`: `(dx/dt, dθ/dt, dV/dt, dω/dt)`.
fn rates<const D: usize>(
    body: &Body<D>,
    loads: &Loads<D>,
    body_force: &Vector<D>,
) -> (Vector<D>, Angular<D>, Vector<D>, Angular<D>)
where
    Dim<D>: Rotations<D>,
{
    let s = &body.state;
    let mut acceleration = [0.0; D];
    let mut alpha = Dim::<D>::zero();
    if let RigidMotion::Free {
        mass,
        inertia,
        dofs,
    } = &body.motion
    {
        match (&body.shape, &body.mass_properties) {
            (Shape::Deforming { .. }, Some(m)) => {
                // the centre of mass, at R c from the reference point, moving within the frame
                let rc = s.rotate(&m.centre);
                let torque = Dim::<D>::sub(&loads.torque, &Dim::<D>::moment(&rc, &loads.force));
                let free = Dim::<D>::deforming_angular_acceleration(
                    &m.inertia,
                    &m.inertia_rate,
                    &m.spin,
                    &m.spin_rate,
                    &s.orientation,
                    &Dim::<D>::divide(&torque, *mass),
                    &s.angular_velocity,
                );
                alpha = Dim::<D>::lock(&free, &dofs.rotation);
                let (_, turning) =
                    Dim::<D>::point_motion(&[0.0; D], &s.angular_velocity, &[0.0; D], &alpha, &rc);
                let moving = s.rotate(&m.velocity);
                let coriolis = Dim::<D>::cross(&s.angular_velocity, &moving);
                let relative = s.rotate(&m.acceleration);
                for k in 0..D {
                    if dofs.translation[k] {
                        acceleration[k] = body_force[k] + loads.force[k] / mass
                            - (turning[k] + 2.0 * coriolis[k] + relative[k]);
                    }
                }
            }
            _ => {
                for k in 0..D {
                    if dofs.translation[k] {
                        acceleration[k] = body_force[k] + loads.force[k] / mass;
                    }
                }
                let free = Dim::<D>::angular_acceleration(
                    inertia,
                    &s.orientation,
                    &loads.torque,
                    &s.angular_velocity,
                );
                alpha = Dim::<D>::lock(&free, &dofs.rotation);
            }
        }
    }
    (s.velocity, s.angular_velocity, acceleration, alpha)
}
