//! The ghost particles of every wall and body, struct of arrays, and their placing from their
//! body's state and shape before each evaluation (docs/theory.md §11, §13.3).

use super::body::{Body, Shape};
use crate::dimension::{Dim, Rotations};
use crate::domain::Domain;
use crate::vector::Vector;

/// Per-ghost arrays (struct of arrays).
#[derive(Debug, Clone, Default)]
pub struct Ghosts<const D: usize> {
    /// Reference position in the body frame (undeformed, unrotated).
    pub offset: Vec<Vector<D>>,
    /// Reference normal in the body frame.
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
    /// How the extrapolated pressure follows the wall's acceleration: `p_g` falls by
    /// `q_g·δa_w` when `a_w` grows by `δa_w`, `q_g = Σ_f ρ_f (r_g − r_f) W_gf / Σ_f W_gf`
    /// (`extrapolation.rs`).
    pub pressure_per_acceleration: Vec<Vector<D>>,
    /// The change of the ghost's pressure that the free bodies' stage solve makes,
    /// `−q_g·δa_g` (`added_mass.rs`), 0 elsewhere; the fluid's rates take it up pair by pair.
    pub pressure_change: Vec<f64>,
    /// Force on the body from this ghost's pairs: pressure part.
    pub pressure_force: Vec<Vector<D>>,
    /// How the pressure part follows the ghost's pressure: `∂F_g/∂p_g` (`loads.rs`); zero
    /// where the scheme's own wall pass fills the forces.
    pub force_per_pressure: Vec<Vector<D>>,
    /// Force on the body from this ghost's pairs: viscous part.
    pub viscous_force: Vec<Vector<D>>,
    /// With Morris et al.'s viscous term only (empty otherwise): the first moment
    /// `Σ_i (r_i − r_g) ⊗ F_ig` of the ghost's viscous pair forces about the ghost, row a
    /// holding `Σ_i (r_i − r_g)_a F_ig`. That pair force lies along u_ig, not r_ig, so its
    /// moment about the body depends on where it acts: at the fluid particle, so that the
    /// body's torque is minus the torque its ghosts exert on the fluid.
    pub viscous_lever: Vec<[Vector<D>; D]>,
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

    /// Appends a ghost at `position` with `normal` (world frame), whose body-frame reference
    /// position and normal are `offset` and `reference_normal`.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn push(
        &mut self,
        offset: Vector<D>,
        reference_normal: Vector<D>,
        body: u32,
        volume: f64,
        smoothing_length: f64,
        id: u64,
        position: Vector<D>,
        normal: Vector<D>,
    ) {
        let z = [0.0; D];
        self.offset.push(offset);
        self.reference_normal.push(reference_normal);
        self.body.push(body);
        self.volume.push(volume);
        self.smoothing_length.push(smoothing_length);
        self.id.push(id);
        self.position.push(position);
        self.normal.push(normal);
        self.wall_velocity.push(z);
        self.wall_acceleration.push(z);
        self.pressure.push(0.0);
        self.density.push(0.0);
        self.velocity.push(z);
        self.density_gradient.push(z);
        self.pressure_per_acceleration.push(z);
        self.pressure_change.push(0.0);
        self.pressure_force.push(z);
        self.force_per_pressure.push(z);
        self.viscous_force.push(z);
        self.support.push(0.0);
    }

    /// Places `body`'s ghosts at time `t` from its frame's state and its shape: position,
    /// normal, wall velocity and wall acceleration.
    pub(super) fn place_body(&mut self, body: &Body<D>, domain: &Domain<D>, t: f64)
    where
        Dim<D>: Rotations<D>,
    {
        let s = &body.state;
        match &body.shape {
            Shape::Rigid => {
                for i in body.ghost_range() {
                    let arm = s.rotate(&self.offset[i]);
                    let mut x = [0.0; D];
                    for k in 0..D {
                        x[k] = s.centre[k] + arm[k];
                    }
                    domain.wrap(&mut x);
                    self.position[i] = x;
                    self.normal[i] = s.rotate(&self.reference_normal[i]);
                    let (mut u, a) = s.point_motion(&arm);
                    for k in 0..D {
                        u[k] += body.surface_velocity[k];
                    }
                    self.wall_velocity[i] = u;
                    self.wall_acceleration[i] = a;
                }
            }
            Shape::Deforming { deformation, .. } => {
                for i in body.ghost_range() {
                    let p = deformation.point(&self.offset[i], &self.reference_normal[i], t);
                    let arm = s.rotate(&p.position);
                    let v = s.rotate(&p.velocity);
                    let a_rel = s.rotate(&p.acceleration);
                    let mut x = [0.0; D];
                    for k in 0..D {
                        x[k] = s.centre[k] + arm[k];
                    }
                    domain.wrap(&mut x);
                    self.position[i] = x;
                    self.normal[i] = s.rotate(&p.normal);
                    // the frame's motion at the point, then the deformation's own with the
                    // Coriolis term 2 ω × R ṗ
                    let (mut u, mut a) = s.point_motion(&arm);
                    let coriolis = Dim::<D>::cross(&s.angular_velocity, &v);
                    for k in 0..D {
                        u[k] += v[k] + body.surface_velocity[k];
                        a[k] += 2.0 * coriolis[k] + a_rel[k];
                    }
                    self.wall_velocity[i] = u;
                    self.wall_acceleration[i] = a;
                }
            }
        }
    }
}
