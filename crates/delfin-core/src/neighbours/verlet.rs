//! The Verlet criterion: the lists are rebuilt only once some particle has moved more than
//! half the skin since the last build, and a rebuild is put down to the fluid or to the
//! boundary particles alone.

use super::{GridError, NeighbourSearch};
use crate::domain::Domain;
use crate::vector::Vector;

impl<const D: usize> NeighbourSearch<D> {
    /// Rebuilds the lists if some particle moved more than half the skin since the last build.
    /// Returns whether it rebuilt.
    pub fn update(
        &mut self,
        positions: &[Vector<D>],
        domain: &Domain<D>,
    ) -> Result<bool, GridError> {
        Ok(self
            .update_split(positions, domain, positions.len())?
            .is_some())
    }

    /// As [`NeighbourSearch::update`], and says why the lists were rebuilt: `positions[..split]`
    /// are the fluid's and the rest the ghosts', and a rebuild is put down to the fluid where a
    /// fluid particle has moved more than half the skin (whatever the ghosts did), to the
    /// ghosts where only they have. `None`: the lists still hold.
    pub fn update_split(
        &mut self,
        positions: &[Vector<D>],
        domain: &Domain<D>,
        split: usize,
    ) -> Result<Option<Rebuild>, GridError> {
        let reason = if self.built && self.reference.len() == positions.len() {
            let limit = 0.25 * self.skin * self.skin;
            let moved = |a: &[Vector<D>], b: &[Vector<D>]| {
                a.iter()
                    .zip(b)
                    .any(|(a, b)| crate::vector::norm2(&domain.displacement(a, b)) > limit)
            };
            let split = split.min(positions.len());
            if moved(&positions[..split], &self.reference[..split]) {
                Rebuild::Fluid
            } else if moved(&positions[split..], &self.reference[split..]) {
                Rebuild::Ghosts
            } else {
                return Ok(None);
            }
        } else {
            Rebuild::Fresh
        };
        self.rebuild_from(positions, domain)?;
        Ok(Some(reason))
    }
}

/// Why [`NeighbourSearch::update_split`] rebuilt the lists.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rebuild {
    /// No lists yet, the particle count changed, or they were invalidated.
    Fresh,
    /// A fluid particle moved more than half the skin.
    Fluid,
    /// Only boundary particles did (a moving or deforming body).
    Ghosts,
}
