//! Solid walls and bodies as fixed ghost particles (equations.md §4–5).
//!
//! Layers of ghost particles fill each wall or body to the kernel's depth and move rigidly with
//! it. Before every evaluation their pressure is a Shepard interpolation of the fluid's that
//! includes the body force and the wall acceleration (Adami, Hu & Adams 2012, JCP 231:7057,
//! Eq. 27), their density follows from the inverse equation of state, and their velocity is
//! extrapolated so that the wall condition holds: no-slip `u_g = 2 u_w − ũ` (Adami et al. 2012,
//! Eq. 22–23), free-slip the same for the normal component only, so the tangential velocity is
//! mirrored (Marrone et al. 2011, CMAME 200:1526, §3). The ghosts are then ordinary sources of
//! the neighbour search: the renormalisation tensor, the density gradient, the rates and the
//! shifting see full supports and have no wall branches.
//!
//! The loads on a body are minus the pair forces its ghosts exert on the fluid (equations.md
//! §5), summed per ghost and then over the body's ghosts in index order, so they are
//! independent of the thread count.

mod extrapolation;
mod loads;
pub mod motion;

pub(crate) use extrapolation::{extrapolate, ExtrapolationInputs};
pub(crate) use loads::{ghost_loads, LoadInputs};
pub use motion::{BodyState, FreeDofs, Kinematics, Motion, Towed};

use crate::domain::Domain;
use crate::vector::Vector;
use std::ops::Range;

/// The wall condition on the velocity.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slip {
    /// The fluid sticks to the wall.
    NoSlip,
    /// The tangential velocity is free; only the normal one is constrained.
    FreeSlip,
}

/// A ghost particle as the case builder places it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GhostPoint<const D: usize> {
    /// Position at t = 0.
    pub position: Vector<D>,
    /// Outward unit normal of the nearest wall surface (into the fluid), used for free slip.
    pub normal: Vector<D>,
    /// Volume the ghost stands for (Δx^D on a lattice).
    pub volume: f64,
    /// Smoothing length (that of the fluid next to the wall).
    pub smoothing_length: f64,
}

/// Force and torque (about the body's reference point, z component) on a body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Loads<const D: usize> {
    /// Force.
    pub force: Vector<D>,
    /// Torque about z.
    pub torque: f64,
}

impl<const D: usize> Loads<D> {
    /// No force, no torque.
    pub fn zero() -> Self {
        Loads {
            force: [0.0; D],
            torque: 0.0,
        }
    }
}

/// One wall or body: its motion, its wall condition and the range of its ghosts.
#[derive(Debug)]
pub struct Body<const D: usize> {
    /// Name (used for output files and the body time series).
    pub name: String,
    /// How it moves.
    pub motion: Motion<D>,
    /// Its wall condition.
    pub slip: Slip,
    /// A tangential surface velocity without displacement (a sliding lid or plate).
    pub surface_velocity: Vector<D>,
    /// The current state.
    pub state: BodyState<D>,
    /// Loads of the last step, averaged with the integrator's stage weights (the loads that
    /// drove a free body through that step).
    pub loads: Loads<D>,
    /// Loads at the latest evaluation.
    pub stage_loads: Loads<D>,
    /// Impulse since the last [`Boundary::reset_impulses`]: the step loads times the step,
    /// summed step by step (angular impulse in `torque`).
    pub impulse: Loads<D>,
    /// Time over which [`Body::impulse`] was summed.
    pub impulse_duration: f64,
    /// The fluid surrounds the body (a cylinder, a disc, a foil), so a uniform pressure exerts
    /// no net force or torque on it: with tensile-instability control, a negative surface
    /// pressure is removed from each of its pairs ([`Body::surface_pressure`], `loads.rs`).
    pub closed: bool,
    /// Mean pressure of the body's ghosts at the latest extrapolation, each weighted by its
    /// fluid support `Σ_f W_gf`: `p̄ = Σ_g w_g p_g / Σ_g w_g`.
    pub surface_pressure: f64,
    ghosts: Range<usize>,
    saved: BodyState<D>,
    /// Weighted sums of dθ/dt and dω/dt over the stages.
    sum_rates: [f64; 2],
    sum_velocity: Vector<D>,
    sum_acceleration: Vector<D>,
    sum_loads: Loads<D>,
    sum_weights: f64,
}

impl<const D: usize> Body<D> {
    /// Indices of this body's ghosts in [`Boundary::ghosts`].
    pub fn ghost_range(&self) -> Range<usize> {
        self.ghosts.clone()
    }
}

/// Per-ghost arrays (struct of arrays).
#[derive(Debug, Clone, Default)]
pub struct Ghosts<const D: usize> {
    /// Offset from the body's reference point at angle 0.
    pub offset: Vec<Vector<D>>,
    /// Normal at angle 0.
    pub reference_normal: Vec<Vector<D>>,
    /// Owning body.
    pub body: Vec<u32>,
    /// Volume.
    pub volume: Vec<f64>,
    /// Smoothing length.
    pub smoothing_length: Vec<f64>,
    /// Stable identifiers (continuing after the fluid's).
    pub id: Vec<u64>,
    /// Current position.
    pub position: Vec<Vector<D>>,
    /// Current unit normal.
    pub normal: Vec<Vector<D>>,
    /// Velocity of the wall material at the ghost, u_w.
    pub wall_velocity: Vec<Vector<D>>,
    /// Acceleration of the wall material at the ghost, a_w.
    pub wall_acceleration: Vec<Vector<D>>,
    /// Extrapolated pressure.
    pub pressure: Vec<f64>,
    /// Density from the inverse equation of state.
    pub density: Vec<f64>,
    /// The ghost velocity the fluid sees (wall condition applied).
    pub velocity: Vec<Vector<D>>,
    /// Density gradient consistent with the extrapolation, ρ (f − a_w)/c0².
    pub density_gradient: Vec<Vector<D>>,
    /// Force on the body from this ghost's pairs: pressure part.
    pub pressure_force: Vec<Vector<D>>,
    /// Force on the body from this ghost's pairs: viscous part.
    pub viscous_force: Vec<Vector<D>>,
    /// Fluid support of the latest extrapolation, `Σ_f W_gf`.
    pub support: Vec<f64>,
}

impl<const D: usize> Ghosts<D> {
    /// Number of ghosts.
    pub fn len(&self) -> usize {
        self.position.len()
    }

    /// True when there are none.
    pub fn is_empty(&self) -> bool {
        self.position.is_empty()
    }

    /// Masses ρ_g V_g (the volume stays that of the lattice).
    pub fn mass(&self, g: usize) -> f64 {
        self.density[g] * self.volume[g]
    }
}

/// All walls and bodies of a run.
#[derive(Debug, Default)]
pub struct Boundary<const D: usize> {
    bodies: Vec<Body<D>>,
    /// The ghost particles of every body, body after body.
    pub ghosts: Ghosts<D>,
    /// Per body, the pressure the loads pass removes from each pair (see
    /// [`Boundary::update_load_references`]).
    pub(crate) load_reference: Vec<f64>,
}

impl<const D: usize> Boundary<D> {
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
            .any(|b| matches!(b.motion, Motion::Free { .. }))
    }

    /// The bodies.
    pub fn bodies(&self) -> &[Body<D>] {
        &self.bodies
    }

    /// The bodies, mutable (to set a motion or a state before the run starts).
    pub fn bodies_mut(&mut self) -> &mut [Body<D>] {
        &mut self.bodies
    }

    /// Adds a body with its ghosts; `state.centre` is its reference point. Ghost identifiers
    /// start at `first_id`. Returns the body's index.
    pub fn add_body(
        &mut self,
        name: &str,
        motion: Motion<D>,
        slip: Slip,
        state: BodyState<D>,
        points: &[GhostPoint<D>],
        first_id: u64,
    ) -> usize {
        let index = self.bodies.len();
        let start = self.ghosts.len();
        let g = &mut self.ghosts;
        let z = [0.0; D];
        for (k, p) in points.iter().enumerate() {
            let mut offset = [0.0; D];
            for a in 0..D {
                offset[a] = p.position[a] - state.centre[a];
            }
            // store the offset in the body frame at angle 0
            let inverse = BodyState {
                angle: -state.angle,
                ..state
            };
            g.offset.push(inverse.rotate(&offset));
            g.reference_normal.push(inverse.rotate(&p.normal));
            g.body.push(index as u32);
            g.volume.push(p.volume);
            g.smoothing_length.push(p.smoothing_length);
            g.id.push(first_id + k as u64);
            g.position.push(p.position);
            g.normal.push(p.normal);
            g.wall_velocity.push(z);
            g.wall_acceleration.push(z);
            g.pressure.push(0.0);
            g.density.push(0.0);
            g.velocity.push(z);
            g.density_gradient.push(z);
            g.pressure_force.push(z);
            g.viscous_force.push(z);
            g.support.push(0.0);
        }
        self.bodies.push(Body {
            name: name.to_string(),
            motion,
            slip,
            surface_velocity: z,
            state,
            loads: Loads::zero(),
            stage_loads: Loads::zero(),
            impulse: Loads::zero(),
            impulse_duration: 0.0,
            closed: false,
            surface_pressure: 0.0,
            ghosts: start..self.ghosts.len(),
            saved: state,
            sum_rates: [0.0; 2],
            sum_velocity: z,
            sum_acceleration: z,
            sum_loads: Loads::zero(),
            sum_weights: 0.0,
        });
        self.load_reference.push(0.0);
        index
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

    /// Sets prescribed states for time `t`, then places every ghost (position, normal, wall
    /// velocity and acceleration) from its body's state.
    pub fn place(&mut self, domain: &Domain<D>, t: f64) {
        for body in &mut self.bodies {
            if let Motion::Prescribed(k) = &body.motion {
                body.state = k.state(t);
            }
        }
        let g = &mut self.ghosts;
        for body in &self.bodies {
            let s = &body.state;
            for i in body.ghosts.clone() {
                let arm = s.rotate(&g.offset[i]);
                let mut x = [0.0; D];
                for k in 0..D {
                    x[k] = s.centre[k] + arm[k];
                }
                domain.wrap(&mut x);
                g.position[i] = x;
                g.normal[i] = s.rotate(&g.reference_normal[i]);
                let (mut u, a) = s.point_motion(&arm);
                for k in 0..D {
                    u[k] += body.surface_velocity[k];
                }
                g.wall_velocity[i] = u;
                g.wall_acceleration[i] = a;
            }
        }
    }

    /// Sums the per-ghost forces into each body's stage loads, in ghost order. The viscous
    /// part per ghost is the one of the last evaluation of the diffusive terms, so it is frozen
    /// with them.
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
                }
                if D >= 2 {
                    loads.torque += arm[0] * f[1] - arm[1] * f[0];
                }
            }
            body.stage_loads = loads;
        }
    }

    /// Saves the body states at the start of a step.
    pub(crate) fn begin_step(&mut self) {
        for body in &mut self.bodies {
            body.saved = body.state;
            body.sum_weights = 0.0;
            body.sum_loads = Loads::zero();
        }
    }

    /// One integrator stage for the bodies, mirroring the fluid's: evaluates each free body's
    /// rates from its stage loads and `body_force`, accumulates `weight × rates`, and sets the
    /// state to `saved + c × rates` (prescribed bodies take their state at `t0 + c` at the next
    /// [`place`](Self::place)).
    pub(crate) fn stage(&mut self, body_force: &Vector<D>, c: f64, weight: f64, first: bool) {
        for body in &mut self.bodies {
            body.sum_weights += weight;
            for k in 0..D {
                body.sum_loads.force[k] += weight * body.stage_loads.force[k];
            }
            body.sum_loads.torque += weight * body.stage_loads.torque;
            let (velocity, omega, acceleration, alpha) = rates(body, body_force);
            if first {
                body.sum_velocity = [0.0; D];
                body.sum_acceleration = [0.0; D];
                body.sum_rates = [0.0; 2];
            }
            for k in 0..D {
                body.sum_velocity[k] += weight * velocity[k];
                body.sum_acceleration[k] += weight * acceleration[k];
            }
            body.sum_rates[0] += weight * omega;
            body.sum_rates[1] += weight * alpha;
            if let Motion::Free { .. } = body.motion {
                let s0 = body.saved;
                let s = &mut body.state;
                for k in 0..D {
                    s.centre[k] = s0.centre[k] + c * velocity[k];
                    s.velocity[k] = s0.velocity[k] + c * acceleration[k];
                }
                s.angle = s0.angle + c * omega;
                s.omega = s0.omega + c * alpha;
                s.acceleration = acceleration;
                s.angular_acceleration = alpha;
            }
        }
    }

    /// Ends a step: free bodies go to `saved + c × Σ weight × rates`, and each body's step
    /// loads become the weighted mean of its stage loads.
    pub(crate) fn finish_step(&mut self, c: f64) {
        for body in &mut self.bodies {
            if let Motion::Free { .. } = body.motion {
                let s0 = body.saved;
                let s = &mut body.state;
                for k in 0..D {
                    s.centre[k] = s0.centre[k] + c * body.sum_velocity[k];
                    s.velocity[k] = s0.velocity[k] + c * body.sum_acceleration[k];
                }
                s.angle = s0.angle + c * body.sum_rates[0];
                s.omega = s0.omega + c * body.sum_rates[1];
            }
            let w = body.sum_weights.max(f64::MIN_POSITIVE);
            let mut loads = body.sum_loads;
            for k in 0..D {
                loads.force[k] /= w;
            }
            loads.torque /= w;
            body.loads = loads;
        }
    }

    /// Adds each body's step loads times `dt` to its impulse (after every step).
    pub(crate) fn accumulate_impulse(&mut self, dt: f64) {
        for body in &mut self.bodies {
            for k in 0..D {
                body.impulse.force[k] += dt * body.loads.force[k];
            }
            body.impulse.torque += dt * body.loads.torque;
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
        let mut loads = b.impulse;
        for k in 0..D {
            loads.force[k] /= b.impulse_duration;
        }
        loads.torque /= b.impulse_duration;
        loads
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
        b.saved = state;
        b.loads = loads;
    }
}

/// Rates of a body's state: `(dx/dt, dθ/dt, dV/dt, dω/dt)`. Free degrees of freedom follow
/// `M dV/dt = M f + F` and `I dω/dt = T`; locked ones keep their velocity.
fn rates<const D: usize>(
    body: &Body<D>,
    body_force: &Vector<D>,
) -> (Vector<D>, f64, Vector<D>, f64) {
    let s = &body.state;
    let mut acceleration = [0.0; D];
    let mut alpha = 0.0;
    if let Motion::Free {
        mass,
        inertia,
        dofs,
    } = &body.motion
    {
        for k in 0..D {
            if dofs.translation[k] {
                acceleration[k] = body_force[k] + body.stage_loads.force[k] / mass;
            }
        }
        if dofs.rotation {
            alpha = body.stage_loads.torque / inertia;
        }
    }
    (s.velocity, s.omega, acceleration, alpha)
}
