//! Solid walls and bodies as fixed ghost particles (docs/theory.md §11–13).
//!
//! Layers of ghost particles fill each wall or body to the kernel's depth and move with it: a
//! body's frame has a rigid motion (fixed, prescribed, or free with locks: `motion.rs`), and
//! within the frame its shape is rigid or deforms (`deformation.rs`). Before every evaluation
//! their pressure is a Shepard interpolation of the fluid's that includes the body force and the
//! wall acceleration (Adami, Hu & Adams 2012, JCP 231:7057, Eq. 27), their density follows from
//! the inverse equation of state, and their velocity is extrapolated so that the wall condition
//! holds: no-slip `u_g = 2 u_w − ũ` (Adami et al. 2012, Eq. 22–23), free-slip the same for the
//! normal component only, so the tangential velocity is mirrored (Marrone et al. 2011, CMAME
//! 200:1526, §3). The ghosts are then ordinary sources of the neighbour search: the
//! renormalisation tensor, the density gradient, the rates and the shifting see full supports
//! and have no wall branches.
//!
//! The loads on a body are minus the pair forces its ghosts exert on the fluid (docs/theory.md
//! §12.1), summed per ghost and then over the body's ghosts in index order, so they are
//! independent of the thread count. Files: `body.rs` (a body), `ghosts.rs` (the ghosts and
//! their placing), `dynamics.rs` (free bodies), `extrapolation.rs` and `loads.rs` (the passes),
//! `separation.rs` (pairs left out across a thin body), `wall_model.rs` (the wall model a body
//! takes: this extrapolation is the δ family's, the reference schemes have their own).

mod added_mass;
mod body;
pub mod deformation;
mod dynamics;
mod extrapolation;
mod ghosts;
mod loads;
pub mod motion;
mod separation;
mod wall_model;

pub use body::{Body, GhostPoint, Loads, Shape, Slip};
pub use deformation::{Deformation, DeformedPoint, MassProperties};
pub(crate) use extrapolation::{extrapolate, ExtrapolationInputs};
pub use ghosts::Ghosts;
pub(crate) use loads::{finish_loads, ghost_loads, take_up_pressure_changes, LoadInputs};
pub use motion::{BodyState, FreeDofs, Kinematics, RigidMotion, Towed};
pub use separation::Separation;
pub(crate) use separation::SeparationScratch;
pub use wall_model::WallModel;

use crate::dimension::{Dim, Rotations};
use crate::domain::Domain;
use body::Integration;

/// All walls and bodies of a run.
#[derive(Debug, Default)]
pub struct Boundary<const D: usize>
where
    Dim<D>: Rotations<D>,
{
    bodies: Vec<Body<D>>,
    /// The ghost particles of every body, body after body.
    pub ghosts: Ghosts<D>,
    /// Per body, the pressure the loads pass removes from each pair (see
    /// [`Boundary::update_load_references`]).
    pub(crate) load_reference: Vec<f64>,
}

impl<const D: usize> Boundary<D>
where
    Dim<D>: Rotations<D>,
{
    /// No walls.
    pub fn new() -> Self {
        Boundary {
            bodies: Vec::new(),
            ghosts: Ghosts::default(),
            load_reference: Vec::new(),
        }
    }

    /// True when there are no ghosts.
    pub fn is_empty(&self) -> bool {
        self.ghosts.is_empty()
    }

    /// True when some body moves freely under the loads.
    pub fn has_free_bodies(&self) -> bool {
        self.bodies
            .iter()
            .any(|b| matches!(b.motion, RigidMotion::Free { .. }))
    }

    /// The bodies.
    pub fn bodies(&self) -> &[Body<D>] {
        &self.bodies
    }

    /// The bodies, mutable (to set a motion or a state before the run starts).
    pub fn bodies_mut(&mut self) -> &mut [Body<D>] {
        &mut self.bodies
    }

    /// Adds a body with a rigid shape and its ghosts; `state.centre` is its reference point.
    /// Ghost identifiers start at `first_id`. Returns the body's index.
    pub fn add_body(
        &mut self,
        name: &str,
        motion: RigidMotion<D>,
        slip: Slip,
        state: BodyState<D>,
        points: &[GhostPoint<D>],
        first_id: u64,
    ) -> usize {
        let index = self.bodies.len();
        let start = self.ghosts.len();
        for (k, p) in points.iter().enumerate() {
            let mut offset = [0.0; D];
            for a in 0..D {
                offset[a] = p.position[a] - state.centre[a];
            }
            // the offset and the normal in the body frame
            self.ghosts.push(
                Dim::<D>::unrotate(&state.orientation, &offset),
                Dim::<D>::unrotate(&state.orientation, &p.normal),
                index as u32,
                p.volume,
                p.smoothing_length,
                first_id + k as u64,
                p.position,
                p.normal,
            );
        }
        self.bodies.push(Body {
            name: name.to_string(),
            motion,
            shape: Shape::Rigid,
            slip,
            wall_model: None,
            surface_velocity: [0.0; D],
            state,
            loads: Loads::zero(),
            stage_loads: Loads::zero(),
            impulse: Loads::zero(),
            impulse_duration: 0.0,
            closed: false,
            surface_pressure: 0.0,
            mass_properties: None,
            mapped: Vec::new(),
            separation: None,
            ghosts: start..self.ghosts.len(),
            integration: Integration::new(state),
        });
        self.load_reference.push(0.0);
        index
    }

    /// Gives body `b` a shape. A free body with a deforming shape takes its inertia in the
    /// reference configuration from the shape's mass points (and its work array for their
    /// mapped positions is sized here, once).
    pub fn set_shape(&mut self, b: usize, shape: Shape<D>) {
        let body = &mut self.bodies[b];
        if let (RigidMotion::Free { mass, inertia, .. }, Shape::Deforming { mass_points, .. }) =
            (&mut body.motion, &shape)
        {
            *inertia = reference_inertia(mass_points, *mass);
            body.mapped = vec![DeformedPoint::ZERO; mass_points.len()];
        }
        body.shape = shape;
    }

    /// Gives body `b` a wall model in place of its scheme's (`wall_model.rs`); a scheme that
    /// does not implement it refuses the run when it is built.
    pub fn set_wall_model(&mut self, b: usize, model: WallModel) {
        self.bodies[b].wall_model = Some(model);
    }

    /// Gives body `b` a [`Separation`]: pairs it comes between are left out of every pass.
    pub fn set_separation(&mut self, b: usize, separation: Box<dyn Separation<D>>) {
        self.bodies[b].separation = Some(separation);
    }

    /// Marks body `b` as closed ([`Body::closed`]).
    pub fn set_closed(&mut self, b: usize, closed: bool) {
        self.bodies[b].closed = closed;
    }

    /// Sets each body's [`Body::surface_pressure`] from the latest extrapolation, summed in
    /// ghost order, and the pressure the loads pass removes from each pair: for closed bodies
    /// when `remove`, the surface pressure where it is negative; 0 otherwise.
    pub(crate) fn update_load_references(&mut self, remove: bool) {
        let g = &self.ghosts;
        for (body, reference) in self.bodies.iter_mut().zip(&mut self.load_reference) {
            let (mut sum_wp, mut sum_w) = (0.0, 0.0);
            for i in body.ghosts.clone() {
                sum_wp += g.support[i] * g.pressure[i];
                sum_w += g.support[i];
            }
            body.surface_pressure = if sum_w > 0.0 { sum_wp / sum_w } else { 0.0 };
            *reference = if remove && body.closed {
                body.surface_pressure.min(0.0)
            } else {
                0.0
            };
        }
    }

    /// Sets prescribed states for time `t` and the mass distributions of free deforming
    /// bodies, then places every ghost (position, normal, wall velocity and acceleration) from
    /// its body's state and shape.
    pub fn place(&mut self, domain: &Domain<D>, t: f64) {
        self.move_bodies(t);
        self.place_ghosts(domain, t);
    }

    /// The first half of [`Boundary::place`]: each prescribed body's state at `t`, and each
    /// free deforming body's mass properties (its shape at `t`).
    pub fn move_bodies(&mut self, t: f64) {
        for body in &mut self.bodies {
            if let RigidMotion::Prescribed(k) = &body.motion {
                body.state = k.state(t);
            }
            if let (
                RigidMotion::Free { .. },
                Shape::Deforming {
                    deformation,
                    mass_points,
                },
            ) = (&body.motion, &body.shape)
            {
                // sized with the shape; here only where the shape was set without `set_shape`
                body.mapped.resize(mass_points.len(), DeformedPoint::ZERO);
                body.mass_properties = Some(MassProperties::compute(
                    deformation.as_ref(),
                    mass_points,
                    t,
                    &mut body.mapped,
                ));
            }
        }
    }

    /// The second half of [`Boundary::place`]: the boundary particles of every body where its
    /// state (and shape) at `t` puts them.
    pub fn place_ghosts(&mut self, domain: &Domain<D>, t: f64) {
        for body in &self.bodies {
            self.ghosts.place_body(body, domain, t);
        }
    }

    /// Sums the per-ghost forces into each body's stage loads, in ghost order, with the
    /// torques about the body's reference point and the power `−Σ F_g·u_g`. The viscous part per ghost is the one of the
    /// last evaluation of the diffusive terms, so it is frozen with them.
    pub(crate) fn sum_stage_loads(&mut self, domain: &Domain<D>) {
        let g = &self.ghosts;
        for body in &mut self.bodies {
            let mut loads = Loads::zero();
            for i in body.ghosts.clone() {
                let arm = domain.displacement(&g.position[i], &body.state.centre);
                let mut f = [0.0; D];
                for k in 0..D {
                    f[k] = g.pressure_force[i][k] + g.viscous_force[i][k];
                    loads.force[k] += f[k];
                    loads.pressure[k] += g.pressure_force[i][k];
                    loads.power -= f[k] * g.wall_velocity[i][k];
                }
                loads.torque =
                    Dim::<D>::add_scaled(&loads.torque, 1.0, &Dim::<D>::moment(&arm, &f));
                if let Some(lever) = g.viscous_lever.get(i) {
                    // Σ_pairs (r_i − r_g) × F = Σ_a e_a × (row a of the first moment)
                    for (a, row) in lever.iter().enumerate() {
                        let mut e = [0.0; D];
                        e[a] = 1.0;
                        loads.torque =
                            Dim::<D>::add_scaled(&loads.torque, 1.0, &Dim::<D>::moment(&e, row));
                    }
                }
            }
            body.stage_loads = loads;
            if let RigidMotion::Free { .. } = body.motion {
                body.integration.ghost_mass = added_mass::ghost_mass(body, g, domain);
            }
        }
    }

    /// Adds each body's step loads times `dt` to its impulse (after every step).
    pub(crate) fn accumulate_impulse(&mut self, dt: f64) {
        for body in &mut self.bodies {
            body.impulse = body.impulse.add_scaled(dt, &body.loads);
            body.impulse_duration += dt;
        }
    }

    /// The mean loads on `body` since the last [`Boundary::reset_impulses`]: its impulse over
    /// the time it was summed, or the step loads where no step was taken since.
    pub fn interval_loads(&self, body: usize) -> Loads<D> {
        let b = &self.bodies[body];
        if b.impulse_duration <= 0.0 {
            return b.loads;
        }
        b.impulse.divided(b.impulse_duration)
    }

    /// Starts a new averaging interval for every body.
    pub fn reset_impulses(&mut self) {
        for body in &mut self.bodies {
            body.impulse = Loads::zero();
            body.impulse_duration = 0.0;
        }
    }

    /// Sets a body's impulse and its duration (for restarts).
    pub fn restore_impulse(&mut self, body: usize, impulse: Loads<D>, duration: f64) {
        let b = &mut self.bodies[body];
        b.impulse = impulse;
        b.impulse_duration = duration;
    }

    /// Sets a body's saved and current state (for restarts).
    pub fn restore_state(&mut self, body: usize, state: BodyState<D>, loads: Loads<D>) {
        let b = &mut self.bodies[body];
        b.state = state;
        b.integration.saved = state;
        b.loads = loads;
    }
}

/// `M Σ w |x − c|²`-type inertia of mass points about their centre (volume fractions `w`).
fn reference_inertia<const D: usize>(
    points: &[(crate::vector::Vector<D>, f64)],
    mass: f64,
) -> crate::dimension::Inertia<D>
where
    Dim<D>: Rotations<D>,
{
    let total: f64 = points.iter().map(|p| p.1).sum();
    let mut c = [0.0; D];
    for (x, v) in points {
        for k in 0..D {
            c[k] += v / total * x[k];
        }
    }
    let mut inertia = Dim::<D>::zero_inertia();
    for (x, v) in points {
        let mut r = [0.0; D];
        for k in 0..D {
            r[k] = x[k] - c[k];
        }
        inertia =
            Dim::<D>::inertia_add_scaled(&inertia, mass * v / total, &Dim::<D>::point_inertia(&r));
    }
    inertia
}
