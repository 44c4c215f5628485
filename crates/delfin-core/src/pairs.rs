//! Pair geometry shared by every pass over the neighbours (the schemes' and the walls'):
//! the separation `r_ij` under the box's minimum image, the kernel value `W_ij` and the
//! gradient factor `F` with `∇_i W_ij = F r_ij`, one pair at a time or a group's step in lanes
//! ([`crate::wide`]).

use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::neighbours::NeighbourList;
use crate::smoothing::Lengths;
use crate::vector::Vector;
use crate::wide::{Lanes, Source, Wide, MAX_GROUP};

/// Geometry of one pair: `r_ij`, `r`, `W_ij` and `W'(r)/r` (so that `∇_i W_ij = f r_ij`).
#[inline(always)]
pub(crate) fn pair_geometry<K: Kernel<D>, const D: usize>(
    domain: &Domain<D>,
    xi: &Vector<D>,
    xj: &Vector<D>,
    h: f64,
) -> (Vector<D>, f64, f64, f64) {
    let r_ij = domain.displacement(xi, xj);
    let r = crate::vector::norm2(&r_ij).sqrt();
    let (w, f) = K::value_and_factor(r, h);
    (r_ij, r, w, f)
}

/// The box's minimum-image constants in lanes, by value so the pair loops keep them in
/// registers.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Image<const D: usize, V> {
    periodic: [bool; D],
    length: [V; D],
    half: [V; D],
    minus_half: [V; D],
}

impl<const D: usize, V: Wide> Image<D, V> {
    pub(crate) fn of(domain: &Domain<D>) -> Self {
        let z = V::splat(0.0);
        let mut image = Image {
            periodic: domain.periodic,
            length: [z; D],
            half: [z; D],
            minus_half: [z; D],
        };
        for k in 0..D {
            let l = domain.upper[k] - domain.lower[k];
            let half = 0.5 * l;
            image.length[k] = V::splat(l);
            image.half[k] = V::splat(half);
            image.minus_half[k] = V::splat(-half);
        }
        image
    }
}

/// Geometry of one step of a group of destinations ([`crate::wide::for_each_step`]): lane
/// `l` is the pair of destination `l / 2` (at `xi`, both lanes of each destination) and
/// source `lanes.idx[l]`, each lane the bits [`pair_geometry`] gives. A lane whose bit is set in
/// `pad` is padding: its `r_ij` is `far` along axis 0 (beyond the support, so `W = F = 0`).
/// `h_i` is each destination's own length.
#[inline(always)]
#[allow(clippy::type_complexity, clippy::too_many_arguments)]
pub(crate) fn pair_geometry_wide<K: Kernel<D>, const D: usize, L: Lengths, V: Wide>(
    image: &Image<D, V>,
    xi: &[V; D],
    x: &Source<Vector<D>>,
    lanes: &Lanes<V>,
    lengths: &L,
    h_i: &[f64; MAX_GROUP],
    pad: u8,
    far: f64,
) -> ([V; D], V, V, V) {
    let mut r_ij = [V::splat(0.0); D];
    let mut r2 = V::splat(0.0);
    let xj = x.all(lanes);
    for k in 0..D {
        let mut v = xi[k] - xj[k];
        if image.periodic[k] {
            v = v - v.where_greater(image.half[k], image.length[k]);
            v = v + v.where_less(image.minus_half[k], image.length[k]);
        }
        if pad != 0 {
            v = v.replaced(pad, if k == 0 { far } else { 0.0 });
        }
        r_ij[k] = v;
        r2 = r2 + v * v;
    }
    let (w, f) = lengths.kernel_wide::<K, D, V>(r2.sqrt(), h_i, &lanes.idx);
    (r_ij, r2, w, f)
}

/// The padding lane's distance for lengths up to `largest`: beyond the support, inside any
/// periodic box the neighbour search accepts.
#[inline(always)]
pub(crate) fn padding_distance<K: Kernel<D>, const D: usize>(largest: f64) -> f64 {
    2.0 * K::SUPPORT * largest
}

/// The neighbour lists of destinations `first..first + V::GROUP` (empty past `n`).
#[inline(always)]
pub(crate) fn group_lists<V: Wide>(
    list: &NeighbourList,
    first: usize,
    n: usize,
) -> [&[u32]; MAX_GROUP] {
    let mut lists: [&[u32]; MAX_GROUP] = [&[]; MAX_GROUP];
    for (d, l) in lists.iter_mut().enumerate().take(V::GROUP) {
        if first + d < n {
            *l = list.of(first + d);
        }
    }
    lists
}

/// The destinations `first..first + V::GROUP` of a pass over `n`: each one's index (past `n`
/// the last destination again, whose results are dropped), its own `h_i` and its position in
/// lanes (both lanes of each destination).
pub(crate) struct Group<V, const D: usize> {
    first: usize,
    last: usize,
    /// Each destination's `h_i`.
    pub(crate) h_i: [f64; MAX_GROUP],
    /// Each destination's position.
    pub(crate) xi: [V; D],
}

impl<V: Wide, const D: usize> Group<V, D> {
    /// The group from `first` of a pass over `n ≥ 1` destinations at `x`.
    #[inline(always)]
    pub(crate) fn of<L: Lengths>(first: usize, n: usize, lengths: &L, x: &[Vector<D>]) -> Self {
        let last = n - 1;
        let dest = |d: usize| (first + d).min(last);
        let mut h_i = [0.0; MAX_GROUP];
        for (d, h) in h_i.iter_mut().enumerate().take(V::GROUP) {
            *h = lengths.of(dest(d));
        }
        let xi = std::array::from_fn(|k| V::per_destination(|d| x[dest(d)][k]));
        Group {
            first,
            last,
            h_i,
            xi,
        }
    }

    /// Destination `d`'s particle.
    #[inline(always)]
    pub(crate) fn dest(&self, d: usize) -> usize {
        (self.first + d).min(self.last)
    }
}
