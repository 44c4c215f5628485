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
//! The test runs on body-frame points (`R⁻¹ (x − x_c)`, minimum image), each charted once per
//! evaluation by the body ([`Separation::chart`]): a fluid particle is tested at its position, a ghost of the separating body at its anchor
//! ([`Separation::anchor`]; per-side ghost layers anchor each ghost on its own side), any other
//! ghost at its position. The filtered lists are a function of the full lists and the current
//! positions only, so they are thread-count independent and a resumed run (whose lists are
//! rebuilt at the checkpoint) filters as the uninterrupted one does.

use super::Boundary;
use crate::dimension::{Dim, Rotations};
use crate::domain::Domain;
use crate::neighbours::{NeighbourList, Row};
use crate::vector::Vector;
use rayon::prelude::*;

/// What keeps particles on the two sides of a thin body apart.
///
/// The pair test runs on each point's *chart*: whatever the body computes from a body-frame
/// point once per point and evaluation (for a foil, the chordwise coordinate and the offset
/// from its centre line), so that the test of each of the many pairs is a few operations on
/// two charts and never evaluates the body's shape again. A point far from the body has no
/// chart, and no pair of it is tested.
pub trait Separation<const D: usize>: Send + Sync + std::fmt::Debug {
    /// The point that stands for the body's own ghost `k` (its index among the body's ghosts),
    /// now at body-frame `position`: by default the position itself.
    fn anchor(&self, _k: usize, position: &Vector<D>, _t: f64) -> Vector<D> {
        *position
    }

    /// The chart of the body-frame point `p` at time `t`, all that
    /// [`Separation::separates_charts`] reads of it; `None` where a cheap bound shows that no
    /// segment of neighbour length from `p` can pass through the body.
    fn chart(&self, p: &Vector<D>, t: f64) -> Option<Vector<D>>;

    /// True when the body lies between the points charted `a` and `b`.
    fn separates_charts(&self, a: &Vector<D>, b: &Vector<D>) -> bool;

    /// The side of the body the point charted `c` lies on, +1 or −1, where two points on one
    /// side are never separated ([`Separation::separates_charts`] false for them); 0 where
    /// the chart does not tell (the default). The filter skips the pair test of two points
    /// with the same nonzero side.
    fn side(&self, _c: &Vector<D>) -> i8 {
        0
    }

    /// True where the body-frame point `p` is near the body at time `t` (it has a chart).
    fn near(&self, p: &Vector<D>, t: f64) -> bool {
        self.chart(p, t).is_some()
    }

    /// True when the body lies between the body-frame points `a` and `b` at time `t` (never
    /// where one of them is far from it), as the filtered lists decide it.
    fn separates(&self, a: &Vector<D>, b: &Vector<D>, t: f64) -> bool {
        match (self.chart(a, t), self.chart(b, t)) {
            (Some(a), Some(b)) => self.separates_charts(&a, &b),
            _ => false,
        }
    }
}

/// The near code of a point whose side the chart does not tell.
const UNKNOWN_SIDE: i8 = 2;

/// Per separating body, the chart of every source's test point and whether it is near (0:
/// far; near: its side, +1 or −1, or [`UNKNOWN_SIDE`]); per source, whether its row was tested
/// at the last filtering.
#[derive(Debug, Default)]
pub(crate) struct SeparationScratch<const D: usize> {
    points: Vec<Vec<Vector<D>>>,
    near: Vec<Vec<i8>>,
    bodies: Vec<usize>,
    tested: Vec<bool>,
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
    /// Unless `fresh`, `out` holds the filtering of the same `full` by the last call with
    /// `scratch`, and only the rows near a body now or then are written again (a row near
    /// none both times is `full`'s, copied then).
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
        fresh: bool,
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
            near.resize(x.len(), 0);
            points
                .par_iter_mut()
                .zip(near.par_iter_mut())
                .enumerate()
                .for_each(|(i, (p, n))| {
                    let local = Dim::<D>::unrotate(
                        &state.orientation,
                        &domain.displacement(&x[i], &state.centre),
                    );
                    let point = match i.checked_sub(n_fluid) {
                        Some(g) if own.contains(&g) => sep.anchor(g - own.start, &local, t),
                        _ => local,
                    };
                    let chart = sep.chart(&point, t);
                    *n = match chart.as_ref().map(|c| sep.side(c)) {
                        None => 0,
                        Some(side @ (1 | -1)) => side,
                        Some(_) => UNKNOWN_SIDE,
                    };
                    *p = chart.unwrap_or([0.0; D]);
                });
        }
        let fresh = fresh || scratch.tested.len() != x.len();
        scratch.tested.resize(x.len(), false);
        let bodies = &scratch.bodies;
        let (points, near, before) = (&scratch.points, &scratch.near, &scratch.tested);
        // a pair is tested only where both points are near a body: a row near none is copied
        // (or, where it was near none at the last filtering of the same lists, left as it is)
        let row = |i: usize| {
            if near.iter().any(|nr| nr[i] != 0) {
                Row::Test
            } else if fresh || before[i] {
                Row::Copy
            } else {
                Row::Unchanged
            }
        };
        full.filter_rows_into(out, row, |i, j| {
            !bodies.iter().enumerate().any(|(slot, &b)| {
                let (pts, nr) = (&points[slot], &near[slot]);
                let (a, c) = (nr[i], nr[j]);
                // both near, and not known to lie on one side
                a != 0
                    && c != 0
                    && (a != c || a == UNKNOWN_SIDE)
                    && self.bodies[b]
                        .separation
                        .as_deref()
                        .expect("separating body")
                        .separates_charts(&pts[i], &pts[j])
            })
        });
        let near = &scratch.near;
        scratch
            .tested
            .par_iter_mut()
            .enumerate()
            .for_each(|(i, t)| *t = near.iter().any(|nr| nr[i] != 0));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::boundary::{BodyState, RigidMotion, Slip};
    use crate::neighbours::NeighbourSearch;

    /// A flat plate of half-length `half` along the body's x axis.
    #[derive(Debug)]
    struct Plate {
        half: f64,
        reach: f64,
    }

    impl Separation<2> for Plate {
        fn chart(&self, p: &[f64; 2], _t: f64) -> Option<[f64; 2]> {
            (p[0].abs() < self.half + self.reach && p[1].abs() < self.reach).then_some(*p)
        }
        fn side(&self, c: &[f64; 2]) -> i8 {
            c[1].partial_cmp(&0.0).map_or(0, |o| o as i8)
        }
        fn separates_charts(&self, a: &[f64; 2], b: &[f64; 2]) -> bool {
            if a[1] * b[1] >= 0.0 {
                return false;
            }
            let x = a[0] + (b[0] - a[0]) * a[1] / (a[1] - b[1]);
            x.abs() <= self.half
        }
    }

    fn rows(list: &NeighbourList, n: usize) -> Vec<Vec<u32>> {
        (0..n).map(|i| list.of(i).to_vec()).collect()
    }

    #[test]
    fn rows_left_unchanged_between_filterings_are_those_a_fresh_filtering_writes() {
        let domain = Domain {
            lower: [0.0, 0.0],
            upper: [2.0, 1.0],
            periodic: [false, false],
        };
        // scattered points (a fixed linear congruential sequence)
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let x: Vec<[f64; 2]> = (0..3000).map(|_| [2.0 * next(), next()]).collect();
        let mut search = NeighbourSearch::new(0.08, 0.0);
        search.update(&x, &domain).expect("grid");
        let full = &search.list;
        let mut b = Boundary::new();
        let state = BodyState::<2>::at_rest([0.7, 0.5]);
        b.add_body("plate", RigidMotion::Fixed, Slip::NoSlip, state, &[], 0);
        let reach = 0.08;
        b.set_separation(0, Box::new(Plate { half: 0.3, reach }));
        let (mut scratch, mut out) = (SeparationScratch::default(), NeighbourList::default());
        let mut previous: Option<Vec<Vec<u32>>> = None;
        for step in 0..8 {
            // the plate moves by more than the reach over the steps, and turns
            let state = &mut b.bodies_mut()[0].state;
            state.centre = [0.7 + 0.07 * step as f64, 0.5 + 0.01 * step as f64];
            state.orientation = 0.05 * step as f64;
            b.separate(
                &mut scratch,
                &x,
                x.len(),
                &domain,
                0.0,
                full,
                &mut out,
                step == 0,
            );
            let (mut s, mut fresh) = (SeparationScratch::default(), NeighbourList::default());
            b.separate(&mut s, &x, x.len(), &domain, 0.0, full, &mut fresh, true);
            let got = rows(&out, x.len());
            assert_eq!(got, rows(&fresh, x.len()), "step {step}");
            // a pair is left out exactly where the plate separates it (the side test that
            // skips most pairs changes nothing)
            let plate = Plate { half: 0.3, reach };
            let s = &b.bodies()[0].state;
            let local = |p: &[f64; 2]| {
                Dim::<2>::unrotate(&s.orientation, &domain.displacement(p, &s.centre))
            };
            for (i, row) in rows(full, x.len()).iter().enumerate() {
                let kept = fresh.of(i);
                for &j in row {
                    let cut = plate.separates(&local(&x[i]), &local(&x[j as usize]), 0.0);
                    assert_eq!(kept.contains(&j), !cut, "step {step}: pair ({i}, {j})");
                }
            }
            // the filter removes pairs, and which ones changes as the plate moves
            assert!(
                fresh.pairs() < full.pairs(),
                "step {step}: nothing separated"
            );
            if let Some(p) = &previous {
                assert_ne!(p, &got, "step {step}: the same pairs as before");
            }
            previous = Some(got);
        }
    }
}
