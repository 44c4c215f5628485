//! Struct-of-arrays particle sets with a per-particle smoothing length.

use crate::vector::Vector;

/// A set of particles stored field by field (struct of arrays).
///
/// This is the persistent state of a fluid (or, later, of wall and body particles): position,
/// velocity, density, pressure, mass, smoothing length and a stable identifier. Scheme-specific
/// work arrays live in the scheme, not here.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ParticleSet<const D: usize> {
    /// Positions r.
    pub position: Vec<Vector<D>>,
    /// Velocities u.
    pub velocity: Vec<Vector<D>>,
    /// Densities ρ.
    pub density: Vec<f64>,
    /// Pressures p.
    pub pressure: Vec<f64>,
    /// Masses m.
    pub mass: Vec<f64>,
    /// Smoothing lengths h (per particle, for adaptive refinement).
    pub smoothing_length: Vec<f64>,
    /// Stable identifiers, kept through re-ordering.
    pub id: Vec<u64>,
    /// The displacement particle shifting has added to each position since tracking began
    /// ([`track_shifts`](Self::track_shifts)), so that `r − S` moves with the fluid velocity
    /// alone (the material trajectories an FTLE field needs). `None` (the default): not
    /// tracked, no array and no work. The δ family's schemes add to it; the others never shift
    /// a particle off its velocity in this sense and leave it at zero.
    pub accumulated_shift: Option<Vec<Vector<D>>>,
}

impl<const D: usize> ParticleSet<D> {
    /// An empty set with room for `n` particles.
    pub fn with_capacity(n: usize) -> Self {
        ParticleSet {
            position: Vec::with_capacity(n),
            velocity: Vec::with_capacity(n),
            density: Vec::with_capacity(n),
            pressure: Vec::with_capacity(n),
            mass: Vec::with_capacity(n),
            smoothing_length: Vec::with_capacity(n),
            id: Vec::with_capacity(n),
            accumulated_shift: None,
        }
    }

    /// Starts accumulating the shift displacement of every particle, from zero.
    pub fn track_shifts(&mut self) {
        self.accumulated_shift = Some(vec![[0.0; D]; self.len()]);
    }

    /// Number of particles.
    pub fn len(&self) -> usize {
        self.position.len()
    }

    /// True when the set holds no particles.
    pub fn is_empty(&self) -> bool {
        self.position.is_empty()
    }

    /// Appends one particle; returns its index.
    #[allow(clippy::too_many_arguments)]
    pub fn push(
        &mut self,
        position: Vector<D>,
        velocity: Vector<D>,
        density: f64,
        pressure: f64,
        mass: f64,
        smoothing_length: f64,
        id: u64,
    ) -> usize {
        self.position.push(position);
        self.velocity.push(velocity);
        self.density.push(density);
        self.pressure.push(pressure);
        self.mass.push(mass);
        self.smoothing_length.push(smoothing_length);
        self.id.push(id);
        if let Some(s) = self.accumulated_shift.as_mut() {
            s.push([0.0; D]);
        }
        self.len() - 1
    }

    /// Removes particle `i` by swapping the last particle into its place.
    pub fn swap_remove(&mut self, i: usize) {
        self.position.swap_remove(i);
        self.velocity.swap_remove(i);
        self.density.swap_remove(i);
        self.pressure.swap_remove(i);
        self.mass.swap_remove(i);
        self.smoothing_length.swap_remove(i);
        self.id.swap_remove(i);
        if let Some(s) = self.accumulated_shift.as_mut() {
            s.swap_remove(i);
        }
    }

    /// Re-orders every field so that new index `k` holds old particle `order[k]`, through
    /// reusable scratch buffers (no allocation once they have grown to the set's size).
    pub fn reorder(&mut self, order: &[u32], scratch: &mut ReorderScratch<D>) {
        gather(&mut self.position, order, &mut scratch.vectors);
        gather(&mut self.velocity, order, &mut scratch.vectors);
        gather(&mut self.density, order, &mut scratch.scalars);
        gather(&mut self.pressure, order, &mut scratch.scalars);
        gather(&mut self.mass, order, &mut scratch.scalars);
        gather(&mut self.smoothing_length, order, &mut scratch.scalars);
        gather(&mut self.id, order, &mut scratch.ids);
        if let Some(s) = self.accumulated_shift.as_mut() {
            gather(s, order, &mut scratch.vectors);
        }
    }

    /// Bytes held by the fields of the set, measured from their capacities.
    pub fn bytes(&self) -> usize {
        use crate::footprint::bytes;
        bytes(&self.position)
            + bytes(&self.velocity)
            + bytes(&self.density)
            + bytes(&self.pressure)
            + bytes(&self.mass)
            + bytes(&self.smoothing_length)
            + bytes(&self.id)
            + self.accumulated_shift.as_ref().map_or(0, bytes)
    }

    /// Total mass.
    pub fn total_mass(&self) -> f64 {
        self.mass.iter().sum()
    }

    /// Total linear momentum Σ m u, summed in index order.
    pub fn linear_momentum(&self) -> Vector<D> {
        let mut p = [0.0; D];
        for (m, u) in self.mass.iter().zip(&self.velocity) {
            for k in 0..D {
                p[k] += m * u[k];
            }
        }
        p
    }

    /// Kinetic energy ½ Σ m |u|², summed in index order.
    pub fn kinetic_energy(&self) -> f64 {
        0.5 * self
            .mass
            .iter()
            .zip(&self.velocity)
            .map(|(m, u)| m * crate::vector::norm2(u))
            .sum::<f64>()
    }
}

/// Scratch buffers for [`ParticleSet::reorder`].
#[derive(Debug, Clone, Default)]
pub struct ReorderScratch<const D: usize> {
    vectors: Vec<Vector<D>>,
    scalars: Vec<f64>,
    ids: Vec<u64>,
}

/// `v[k] = v[order[k]]` through a reusable scratch buffer (no allocation once warmed up).
pub fn gather<T: Copy>(v: &mut Vec<T>, order: &[u32], scratch: &mut Vec<T>) {
    scratch.clear();
    scratch.extend(order.iter().map(|&o| v[o as usize]));
    std::mem::swap(v, scratch);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn push_remove_reorder() {
        let mut s = ParticleSet::<2>::with_capacity(3);
        for k in 0..3 {
            s.push([k as f64, 0.0], [0.0, 1.0], 1.0, 0.0, 2.0, 0.1, k as u64);
        }
        s.reorder(&[2, 0, 1], &mut ReorderScratch::default());
        assert_eq!(s.id, vec![2, 0, 1]);
        assert_eq!(s.position[0], [2.0, 0.0]);
        s.swap_remove(0);
        assert_eq!(s.id, vec![1, 0]);
        assert_eq!(s.total_mass(), 4.0);
        assert_eq!(s.linear_momentum(), [0.0, 4.0]);
    }

    #[test]
    fn tracked_shifts_follow_their_particles() {
        let mut s = ParticleSet::<2>::with_capacity(3);
        for k in 0..2 {
            s.push([k as f64, 0.0], [0.0; 2], 1.0, 0.0, 1.0, 0.1, k as u64);
        }
        s.track_shifts();
        s.push([2.0, 0.0], [0.0; 2], 1.0, 0.0, 1.0, 0.1, 2);
        let shifts = s.accumulated_shift.as_mut().expect("tracked");
        for (k, v) in shifts.iter_mut().enumerate() {
            *v = [k as f64, -(k as f64)];
        }
        s.reorder(&[2, 0, 1], &mut ReorderScratch::default());
        assert_eq!(s.accumulated_shift.as_ref().unwrap()[0], [2.0, -2.0]);
        s.swap_remove(0);
        assert_eq!(s.id, vec![1, 0]);
        assert_eq!(s.accumulated_shift.as_ref().unwrap()[0], [1.0, -1.0]);
    }
}
