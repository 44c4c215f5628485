//! Lists made from other lists: a list rebuilt from its rows (a saved list read back) and a
//! filtered copy (pairs across a thin body removed), both keeping the walk order.

use super::NeighbourList;
use rayon::prelude::*;

impl NeighbourList {
    /// A list from its rows, `counts[i]` neighbours of particle `i` taken in order from the
    /// concatenation `neighbours` (the inverse of reading [`NeighbourList::of`] for every
    /// particle; a list saved that way is rebuilt with the same walk order).
    ///
    /// # Panics
    /// If the counts do not add up to the length of `neighbours`.
    pub fn from_rows(counts: &[u32], neighbours: &[u32]) -> NeighbourList {
        let total: usize = counts.iter().map(|&c| c as usize).sum();
        assert_eq!(
            total,
            neighbours.len(),
            "neighbour rows and counts disagree"
        );
        let stride = counts.iter().copied().max().unwrap_or(0) as usize;
        let mut index = vec![0; counts.len() * stride];
        let mut next = 0;
        for (i, &c) in counts.iter().enumerate() {
            let c = c as usize;
            index[i * stride..i * stride + c].copy_from_slice(&neighbours[next..next + c]);
            next += c;
        }
        NeighbourList {
            stride,
            count: counts.to_vec(),
            index,
        }
    }

    /// Writes into `out` the pairs `(i, j)` of these lists for which `keep(i, j)`, in the same
    /// order (the stride is kept, so `out` allocates only when it grows).
    pub fn filter_into(&self, out: &mut NeighbourList, keep: impl Fn(usize, usize) -> bool + Sync) {
        self.filter_rows_into(out, |_| Row::Test, keep);
    }

    /// As [`NeighbourList::filter_into`], row by row as `row(i)` says: a [`Row::Test`] row
    /// keeps the pairs `keep` accepts, a [`Row::Copy`] row is copied whole, and a
    /// [`Row::Unchanged`] row of `out` is left as it is (where it already holds what the row
    /// would be given: these lists and `out` have not changed since it was written).
    pub fn filter_rows_into(
        &self,
        out: &mut NeighbourList,
        row: impl Fn(usize) -> Row + Sync,
        keep: impl Fn(usize, usize) -> bool + Sync,
    ) {
        let n = self.count.len();
        let stride = self.stride;
        out.stride = stride;
        out.count.resize(n, 0);
        if out.index.len() < n * stride {
            out.index.resize(n * stride, 0);
        }
        out.index[..n * stride]
            .par_chunks_mut(stride.max(1))
            .zip(out.count.par_iter_mut())
            .enumerate()
            .for_each(|(i, (slots, count))| {
                let full = self.of(i);
                match row(i) {
                    Row::Unchanged => {}
                    Row::Copy => {
                        slots[..full.len()].copy_from_slice(full);
                        *count = full.len() as u32;
                    }
                    Row::Test => {
                        let mut c = 0;
                        for &j in full {
                            if keep(i, j as usize) {
                                slots[c] = j;
                                c += 1;
                            }
                        }
                        *count = c as u32;
                    }
                }
            });
    }
}

/// How [`NeighbourList::filter_rows_into`] writes one row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Row {
    /// Every pair tested.
    Test,
    /// The row copied whole.
    Copy,
    /// The output's row left as it is.
    Unchanged,
}
