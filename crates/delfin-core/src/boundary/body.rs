//! One wall or body: its rigid motion, its shape (rigid or deforming), its wall condition,
//! the loads on it and the state of its integration.

use super::deformation::{Deformation, DeformedPoint, MassProperties};
use super::motion::{BodyState, RigidMotion};
use super::separation::Separation;
use super::wall_model::WallModel;
use crate::dimension::{Angular, Dim, Rotations};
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

/// Force and torque (about the body's reference point) on a body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Loads<const D: usize>
where
    Dim<D>: Rotations<D>,
{
    /// Force.
    pub force: Vector<D>,
    /// The pressure part of `force` (the rest is the viscous part): the pressure forces of
    /// the fluid on the body's boundary particles, summed and weighted as `force` is, so that
    /// an interval's mean splits the mean force exactly.
    pub pressure: Vector<D>,
    /// Torque.
    pub torque: Angular<D>,
    /// The power the body's surface spends on the fluid, `−Σ_g F_g·u_g` over its boundary
    /// particles (F_g the fluid's force on particle g, u_g its velocity). Not a load, but
    /// kept with them so that it is weighted over the integrator's stages and summed over the
    /// steps of an output interval as they are: its interval mean is the work done over the
    /// interval, step by step, divided by its length.
    pub power: f64,
}

impl<const D: usize> Loads<D>
where
    Dim<D>: Rotations<D>,
{
    /// No force, no torque, no power.
    pub fn zero() -> Self {
        Loads {
            force: [0.0; D],
            pressure: [0.0; D],
            torque: Dim::<D>::zero(),
            power: 0.0,
        }
    }

    /// `self + s other`.
    pub fn add_scaled(&self, s: f64, other: &Loads<D>) -> Loads<D> {
        let (mut force, mut pressure) = (self.force, self.pressure);
        for k in 0..D {
            force[k] += s * other.force[k];
            pressure[k] += s * other.pressure[k];
        }
        Loads {
            force,
            pressure,
            torque: Dim::<D>::add_scaled(&self.torque, s, &other.torque),
            power: self.power + s * other.power,
        }
    }

    /// `self / d`.
    pub fn divided(&self, d: f64) -> Loads<D> {
        let (mut force, mut pressure) = (self.force, self.pressure);
        for k in 0..D {
            force[k] /= d;
            pressure[k] /= d;
        }
        Loads {
            force,
            pressure,
            torque: Dim::<D>::divide(&self.torque, d),
            power: self.power / d,
        }
    }
}

/// A body's shape within its rigid frame.
pub enum Shape<const D: usize> {
    /// The boundary particles keep their body-frame offsets.
    Rigid,
    /// The boundary particles follow a prescribed deformation.
    Deforming {
        /// The deformation.
        deformation: Box<dyn Deformation<D>>,
        /// The points filling the body in its reference configuration, `(body-frame position,
        /// volume)`, whose mapped positions give the centre of mass and inertia of a free body.
        mass_points: Vec<(Vector<D>, f64)>,
    },
}

impl<const D: usize> std::fmt::Debug for Shape<D> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Shape::Rigid => write!(f, "Rigid"),
            Shape::Deforming { mass_points, .. } => {
                write!(f, "Deforming {{ {} mass points }}", mass_points.len())
            }
        }
    }
}

/// One wall or body.
#[derive(Debug)]
pub struct Body<const D: usize>
where
    Dim<D>: Rotations<D>,
{
    /// Name (used for output files and the body time series).
    pub name: String,
    /// How its frame moves.
    pub motion: RigidMotion<D>,
    /// Its shape within the frame.
    pub shape: Shape<D>,
    /// Its wall condition.
    pub slip: Slip,
    /// Its wall model; `None` (the default): its scheme's (`wall_model.rs`).
    pub wall_model: Option<WallModel>,
    /// A tangential surface velocity without displacement (a sliding lid or plate).
    pub surface_velocity: Vector<D>,
    /// The current state of its frame.
    pub state: BodyState<D>,
    /// Loads of the last step, averaged with the integrator's stage weights (the loads that
    /// drove a free body through that step).
    pub loads: Loads<D>,
    /// Loads at the latest evaluation.
    pub stage_loads: Loads<D>,
    /// Impulse since the last [`super::Boundary::reset_impulses`]: the step loads times the
    /// step, summed step by step (angular impulse in `torque`).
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
    /// A deforming body's mass distribution at the latest placing.
    pub mass_properties: Option<MassProperties<D>>,
    /// A free deforming body's mass points as mapped at the latest placing (a work array,
    /// sized with the shape).
    pub(super) mapped: Vec<DeformedPoint<D>>,
    /// What keeps the fluid on its two sides apart, for a thin body (`separation.rs`).
    pub separation: Option<Box<dyn Separation<D>>>,
    pub(super) ghosts: Range<usize>,
    pub(super) integration: Integration<D>,
}

impl<const D: usize> Body<D>
where
    Dim<D>: Rotations<D>,
{
    /// Indices of this body's ghosts in [`super::Boundary::ghosts`].
    pub fn ghost_range(&self) -> Range<usize> {
        self.ghosts.clone()
    }
}

/// The state of a body's integration over one step: the state at its start and the weighted
/// sums of the stage rates and loads.
#[derive(Debug, Clone, Copy)]
pub(super) struct Integration<const D: usize>
where
    Dim<D>: Rotations<D>,
{
    pub(super) saved: BodyState<D>,
    pub(super) sum_velocity: Vector<D>,
    pub(super) sum_acceleration: Vector<D>,
    pub(super) sum_angular_velocity: Angular<D>,
    pub(super) sum_angular_acceleration: Angular<D>,
    pub(super) sum_loads: Loads<D>,
    pub(super) sum_weights: f64,
    /// The ghosts' lag mass at the latest evaluation (`added_mass.rs`).
    pub(super) ghost_mass: super::motion::DofMatrix,
}

impl<const D: usize> Integration<D>
where
    Dim<D>: Rotations<D>,
{
    pub(super) fn new(state: BodyState<D>) -> Self {
        Integration {
            saved: state,
            sum_velocity: [0.0; D],
            sum_acceleration: [0.0; D],
            sum_angular_velocity: Dim::<D>::zero(),
            sum_angular_acceleration: Dim::<D>::zero(),
            sum_loads: Loads::zero(),
            sum_weights: 0.0,
            ghost_mass: [[0.0; super::motion::MAX_DOFS]; super::motion::MAX_DOFS],
        }
    }
}
