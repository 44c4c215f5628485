//! A group's walk over its neighbour lists ([`Steps`]) and the source arrays it reads
//! ([`Source`]): every index checked once per group, then gathered without a check per lane.

use super::{Wide, MAX_GROUP, MAX_LANES};

/// The steps of a group of up to `V::GROUP` destinations' neighbour lists, two neighbours of
/// each destination per step, in list order: lane `2d + e` of step `s` is neighbour `2s + e`
/// of destination `d`. A lane beyond its destination's list (an odd last neighbour, a shorter
/// list, or a destination missing from a short last group) is padding: its bit is set in the
/// step's mask and its index is `0`. An iterator rather than a visitor, so that the pair loop's
/// body is compiled in the vector path's own function (a closure would not be, and could not
/// inline the path's instructions). Every index is checked once against the number of sources,
/// so that [`Source`] gathers without a bounds check per lane.
pub(crate) struct Steps<'a, V, const D: usize> {
    lists: &'a [&'a [u32]; MAX_GROUP],
    s: usize,
    full: usize,
    steps: usize,
    idx: [usize; MAX_LANES],
    _path: std::marker::PhantomData<V>,
}

/// One step's source indices, each below the bound its [`Steps`] was checked against.
#[derive(Clone, Copy)]
pub(crate) struct Lanes<V: Wide> {
    /// The indices.
    pub(crate) idx: [usize; MAX_LANES],
    /// For arrays of f64.
    plain: V::Index,
    /// For arrays of `[f64; D]`.
    strided: V::Index,
}

impl<'a, V: Wide, const D: usize> Steps<'a, V, D> {
    /// The steps of `lists` (the first `V::GROUP` of them), whose every entry must be below
    /// `sources` (panics otherwise).
    #[inline(always)]
    pub(crate) fn of(lists: &'a [&'a [u32]; MAX_GROUP], sources: usize) -> Self {
        let mut full = usize::MAX;
        let mut steps = 0;
        // branch-free, so that the compiler vectorises the check
        let bound = u32::try_from(sources).unwrap_or(u32::MAX);
        let mut past = false;
        for list in &lists[..V::GROUP] {
            full = full.min(list.len() / 2);
            steps = steps.max(list.len().div_ceil(2));
            past = list.iter().fold(past, |p, &j| p | (j >= bound));
        }
        assert!(!past, "a neighbour index past the sources");
        Steps {
            lists,
            s: 0,
            full,
            steps,
            idx: [0; MAX_LANES],
            _path: std::marker::PhantomData,
        }
    }

    #[inline(always)]
    fn lanes(&self) -> Lanes<V> {
        Lanes {
            idx: self.idx,
            plain: V::index(&self.idx, 1),
            strided: V::index(&self.idx, D),
        }
    }
}

impl<V: Wide, const D: usize> Iterator for Steps<'_, V, D> {
    type Item = (Lanes<V>, u8);

    #[inline(always)]
    fn next(&mut self) -> Option<Self::Item> {
        let s = self.s;
        if s < self.full {
            for d in 0..V::GROUP {
                let pair = &self.lists[d][2 * s..2 * s + 2];
                self.idx[2 * d] = pair[0] as usize;
                self.idx[2 * d + 1] = pair[1] as usize;
            }
            self.s += 1;
            return Some((self.lanes(), 0));
        }
        if s >= self.steps {
            return None;
        }
        let mut pad = 0u8;
        for d in 0..V::GROUP {
            for e in 0..2 {
                let l = 2 * d + e;
                match self.lists[d].get(2 * s + e) {
                    Some(&j) => self.idx[l] = j as usize,
                    None => {
                        self.idx[l] = 0;
                        pad |= 1 << l;
                    }
                }
            }
        }
        self.s += 1;
        Some((self.lanes(), pad))
    }
}

/// A source array at least as long as the sources a [`Steps`] was checked against, read
/// lane by lane at a step's indices.
#[derive(Clone, Copy)]
pub(crate) struct Source<'a, T>(&'a [T]);

impl<'a, T> Source<'a, T> {
    /// `a`, which must hold at least `sources` entries (panics otherwise).
    #[inline(always)]
    pub(crate) fn new(a: &'a [T], sources: usize) -> Self {
        assert!(
            a.len() >= sources,
            "a source array shorter than the sources"
        );
        Source(a)
    }
}

impl Source<'_, f64> {
    /// Lane `l` is `a[idx[l]]`.
    #[inline(always)]
    pub(crate) fn at<V: Wide>(&self, lanes: &Lanes<V>) -> V {
        // SAFETY: every index is below the sources (Steps::of), which `a` holds (Source::new)
        unsafe { V::gather(self.0.as_ptr(), lanes.plain) }
    }
}

impl<const D: usize> Source<'_, [f64; D]> {
    /// Every component: lane `l` of entry `k` is `a[idx[l]][k]`.
    #[inline(always)]
    pub(crate) fn all<V: Wide>(&self, lanes: &Lanes<V>) -> [V; D] {
        if D == 2 {
            // SAFETY: as `at`, for components 0 and 1 of each entry
            let (a, b) = unsafe { V::gather2(self.0.as_ptr().cast::<f64>(), lanes.strided) };
            std::array::from_fn(|k| if k == 0 { a } else { b })
        } else {
            std::array::from_fn(|k| self.at(lanes, k))
        }
    }

    /// Lane `l` is `a[idx[l]][k]`, for `k < D`.
    #[inline(always)]
    pub(crate) fn at<V: Wide>(&self, lanes: &Lanes<V>, k: usize) -> V {
        assert!(k < D);
        // SAFETY: as above; `[f64; D]` has no padding, so entry j's component k is f64 number
        // j·D + k of the array
        unsafe { V::gather(self.0.as_ptr().cast::<f64>().add(k), lanes.strided) }
    }
}
