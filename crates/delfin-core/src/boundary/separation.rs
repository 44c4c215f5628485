//! Pair exclusion for thin bodies: no particle interacts through a body with a particle on its
//! other side.
//!
//! Fixed ghost particles (docs/theory.md §11.4; Adami, Hu & Adams 2012, JCP 231:7057) assume a body
//! at least as thick as the kernel support. A thin body (a foil's trailing edge; the whole
//! NACA0012 foil below about 70 particles per chord, where its thickness 0.12 L is under the
//! support 4Δx) lets a fluid particle see fluid and ghosts on the other side. A body with a
//! [`Separation`] removes those pairs from the neighbour lists before each evaluation: every
//! pass (renormalisation, density gradient, rates, loads, extrapolation, shifting) then reads
//! the filtered lists, so the exclusion is the same for all of them, and symmetric.
//!
//! The test runs on body-frame points (`R⁻¹ (x − x_c)`, minimum image): a fluid particle is
//! tested at its position, a ghost of the separating body at its anchor
//! ([`Separation::anchor`]; per-side ghost layers anchor each ghost on its own side), any other
//! ghost at its position. The filtered lists are a function of the full lists and the current
//! positions only, so they are thread-count independent and a resumed run (whose lists are
//! rebuilt at the checkpoint) filters as the uninterrupted one does.

use super::Boundary;
use crate::dimension::{Dim, Rotations};
use crate::domain::Domain;
use crate::neighbours::NeighbourList;
use crate::vector::Vector;
use rayon::prelude::*;

/// What keeps particles on the two sides of a thin body apart.
pub trait Separation<const D: usize>: Send + Sync + std::fmt::Debug {
    /// A cheap bound: false where no segment of neighbour length from `p` (body frame, time
    /// `t`) can pass through the body.
    fn near(&self, p: &Vector<D>, t: f64) -> bool;

    /// The point that stands for the body's own ghost `k` (its index among the body's ghosts),
    /// now at body-frame `position`: by default the position itself.
    fn anchor(&self, _k: usize, position: &Vector<D>, _t: f64) -> Vector<D> {
        *position
    }

    /// True when the body lies between the body-frame points `a` and `b` at time `t`.
    fn separates(&self, a: &Vector<D>, b: &Vector<D>, t: f64) -> bool;
}

/// Per separating body, the body-frame test point of every source and whether it is near.
#[derive(Debug, Default)]
pub(crate) struct SeparationScratch<const D: usize> {
    points: Vec<Vec<Vector<D>>>,
    near: Vec<Vec<bool>>,
    bodies: Vec<usize>,
}

impl<const D: usize> Boundary<D>
where
    Dim<D>: Rotations<D>,
{
    /// True when some body separates pairs.
    pub fn has_separations(&self) -> bool {
        self.bodies.iter().any(|b| b.separation.is_some())
    }

    /// Writes into `out` the pairs of `full` that no separating body comes between, at time
    /// `t`; `x` holds the sources (fluid below `n_fluid`, then the ghosts, already placed).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn separate(
        &self,
        scratch: &mut SeparationScratch<D>,
        x: &[Vector<D>],
        n_fluid: usize,
        domain: &Domain<D>,
        t: f64,
        full: &NeighbourList,
        out: &mut NeighbourList,
    ) {
        scratch.bodies.clear();
        scratch
            .bodies
            .extend((0..self.bodies.len()).filter(|&b| self.bodies[b].separation.is_some()));
        let m = scratch.bodies.len();
        scratch.points.resize_with(m, Vec::new);
        scratch.near.resize_with(m, Vec::new);
        for (slot, &b) in scratch.bodies.iter().enumerate() {
            let body = &self.bodies[b];
            let sep = body.separation.as_deref().expect("separating body");
            let state = &body.state;
            let own = body.ghosts.clone();
            let points = &mut scratch.points[slot];
            let near = &mut scratch.near[slot];
            points.resize(x.len(), [0.0; D]);
            near.resize(x.len(), false);
            points
                .par_iter_mut()
                .zip(near.par_iter_mut())
                .enumerate()
                .for_each(|(i, (p, n))| {
                    let local = Dim::<D>::unrotate(
                        &state.orientation,
                        &domain.displacement(&x[i], &state.centre),
                    );
                    *p = match i.checked_sub(n_fluid) {
                        Some(g) if own.contains(&g) => sep.anchor(g - own.start, &local, t),
                        _ => local,
                    };
                    *n = sep.near(p, t);
                });
        }
        let bodies = &scratch.bodies;
        let (points, near) = (&scratch.points, &scratch.near);
        full.filter_into(out, |i, j| {
            !bodies.iter().enumerate().any(|(slot, &b)| {
                let (pts, nr) = (&points[slot], &near[slot]);
                nr[i]
                    && nr[j]
                    && self.bodies[b]
                        .separation
                        .as_deref()
                        .expect("separating body")
                        .separates(&pts[i], &pts[j], t)
            })
        });
    }
}
