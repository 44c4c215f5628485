//! Deforming shapes: a body whose boundary particles move within its rigid frame, as a
//! swimmer's body wave does (docs/theory.md §13.3–13.4, §14.4).
//!
//! A [`Deformation`] maps each boundary particle's reference position (body frame, undeformed)
//! and time t to its body-frame position, with the exact velocity and acceleration (the time
//! derivatives of that map) and the rotated normal. The rigid motion of the body frame is applied
//! on top (`ghosts.rs`): world position `x_c + R p`, velocity `V + ω × R p + R ṗ`, acceleration
//! `A + α × R p + ω × (ω × R p) + 2 ω × R ṗ + R p̈`.
//!
//! A free deforming body moves its frame by the loads through its current mass distribution:
//! its mass points (the reference lattice filling the body, each with a volume) are mapped by
//! the same deformation, which gives the centre of mass, its motion relative to the frame, the
//! inertia and the internal angular momentum of the deformation ([`MassProperties`]); the
//! frame's rates follow in `dynamics.rs`.

use crate::dimension::{Angular, Dim, Inertia, Rotations};
use crate::vector::Vector;

/// A material point of a deforming body at one instant, in the body frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeformedPoint<const D: usize> {
    /// Position.
    pub position: Vector<D>,
    /// Velocity relative to the body frame: the time derivative of the position.
    pub velocity: Vector<D>,
    /// Acceleration relative to the body frame.
    pub acceleration: Vector<D>,
    /// The unit normal of the surface through the point (into the fluid).
    pub normal: Vector<D>,
}

impl<const D: usize> DeformedPoint<D> {
    /// All zero (a placeholder in a work array).
    pub const ZERO: DeformedPoint<D> = DeformedPoint {
        position: [0.0; D],
        velocity: [0.0; D],
        acceleration: [0.0; D],
        normal: [0.0; D],
    };
}

/// A prescribed deformation of a body within its frame.
pub trait Deformation<const D: usize>: Send + Sync {
    /// The point whose reference position is `reference` (with reference normal `normal`), at
    /// time `t`.
    fn point(&self, reference: &Vector<D>, normal: &Vector<D>, t: f64) -> DeformedPoint<D>;
}

/// The mass distribution of a deforming body at one instant, per unit mass, in the body frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties<const D: usize>
where
    Dim<D>: Rotations<D>,
{
    /// Centre of mass.
    pub centre: Vector<D>,
    /// Its velocity relative to the frame.
    pub velocity: Vector<D>,
    /// Its acceleration relative to the frame.
    pub acceleration: Vector<D>,
    /// Inertia about the centre of mass.
    pub inertia: Inertia<D>,
    /// Its rate.
    pub inertia_rate: Inertia<D>,
    /// The deformation's own angular momentum about the centre of mass, `Σ w (x − c) × (v − ċ)`.
    pub spin: Angular<D>,
    /// Its rate, `Σ w (x − c) × (a − c̈)`.
    pub spin_rate: Angular<D>,
}

impl<const D: usize> MassProperties<D>
where
    Dim<D>: Rotations<D>,
{
    /// The mass properties of the points `(reference position, volume)` mapped by
    /// `deformation` at time `t` (uniform density: the weights are the volume fractions).
    /// Allocates its work array; a time step calls [`compute`](Self::compute) with one it
    /// keeps.
    pub fn of(
        deformation: &dyn Deformation<D>,
        points: &[(Vector<D>, f64)],
        t: f64,
    ) -> MassProperties<D> {
        let mut mapped = vec![DeformedPoint::ZERO; points.len()];
        Self::compute(deformation, points, t, &mut mapped)
    }

    /// As [`of`](Self::of), with the mapped points written into `mapped` (one per point), so
    /// that nothing is allocated.
    pub fn compute(
        deformation: &dyn Deformation<D>,
        points: &[(Vector<D>, f64)],
        t: f64,
        mapped: &mut [DeformedPoint<D>],
    ) -> MassProperties<D> {
        assert_eq!(
            mapped.len(),
            points.len(),
            "one mapped point per mass point"
        );
        let total: f64 = points.iter().map(|p| p.1).sum();
        let zero_normal = [0.0; D];
        for (m, (x, _)) in mapped.iter_mut().zip(points) {
            *m = deformation.point(x, &zero_normal, t);
        }
        let weighted = || mapped.iter().zip(points).map(|(p, (_, v))| (p, v / total));
        let (mut c, mut cv, mut ca) = ([0.0; D], [0.0; D], [0.0; D]);
        for (p, w) in weighted() {
            for k in 0..D {
                c[k] += w * p.position[k];
                cv[k] += w * p.velocity[k];
                ca[k] += w * p.acceleration[k];
            }
        }
        let mut inertia = Dim::<D>::zero_inertia();
        let mut inertia_rate = Dim::<D>::zero_inertia();
        let mut spin = Dim::<D>::zero();
        let mut spin_rate = Dim::<D>::zero();
        for (p, w) in weighted() {
            let (mut r, mut v, mut a) = ([0.0; D], [0.0; D], [0.0; D]);
            for k in 0..D {
                r[k] = p.position[k] - c[k];
                v[k] = p.velocity[k] - cv[k];
                a[k] = p.acceleration[k] - ca[k];
            }
            inertia = Dim::<D>::inertia_add_scaled(&inertia, w, &Dim::<D>::point_inertia(&r));
            inertia_rate = Dim::<D>::inertia_add_scaled(
                &inertia_rate,
                w,
                &Dim::<D>::point_inertia_rate(&r, &v),
            );
            spin = Dim::<D>::add_scaled(&spin, w, &Dim::<D>::moment(&r, &v));
            spin_rate = Dim::<D>::add_scaled(&spin_rate, w, &Dim::<D>::moment(&r, &a));
        }
        MassProperties {
            centre: c,
            velocity: cv,
            acceleration: ca,
            inertia,
            inertia_rate,
            spin,
            spin_rate,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A rigid rotation by θ(t) = Ω t about the frame's origin, written as a deformation.
    struct Spin(f64);

    impl Deformation<2> for Spin {
        fn point(&self, x: &Vector<2>, n: &Vector<2>, t: f64) -> DeformedPoint<2> {
            let angle = self.0 * t;
            let p = Dim::<2>::rotate(&angle, x);
            let v = Dim::<2>::cross(&self.0, &p);
            let a = Dim::<2>::cross(&self.0, &v);
            DeformedPoint {
                position: p,
                velocity: v,
                acceleration: a,
                normal: Dim::<2>::rotate(&angle, n),
            }
        }
    }

    #[test]
    fn a_spinning_square_keeps_its_centre_and_inertia_and_carries_its_spin() {
        // four unit masses at the corners of a square of half-side 1 about (1, 0)
        let points = [
            ([0.0, -1.0], 1.0),
            ([2.0, -1.0], 1.0),
            ([2.0, 1.0], 1.0),
            ([0.0, 1.0], 1.0),
        ];
        let omega = 0.7;
        let m = MassProperties::of(&Spin(omega), &points, 0.0);
        assert_eq!(m.centre, [1.0, 0.0]);
        // per unit mass: |r|² = 2 for every corner
        assert!((m.inertia - 2.0).abs() < 1e-15);
        assert!(m.inertia_rate.abs() < 1e-15);
        // the spin about the centre of mass is I ω, and constant
        assert!((m.spin - 2.0 * omega).abs() < 1e-15, "{}", m.spin);
        assert!(m.spin_rate.abs() < 1e-15);
        // the centre turns about the origin: ċ = ω × c, c̈ = −ω² c
        assert!((m.velocity[1] - omega).abs() < 1e-15);
        assert!((m.acceleration[0] + omega * omega).abs() < 1e-15);
    }
}
