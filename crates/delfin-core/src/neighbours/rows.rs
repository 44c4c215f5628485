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
                let mut c = 0;
                for &j in self.of(i) {
                    if keep(i, j as usize) {
                        slots[c] = j;
                        c += 1;
                    }
                }
                *count = c as u32;
            });
    }
}
