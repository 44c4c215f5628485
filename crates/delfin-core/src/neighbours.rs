//! Cell-linked-list neighbour search with periodic minimum-image distances.
//!
//! Particles are binned into cells at least half a search radius wide by a stable counting sort
//! (O(N)); each destination particle then walks its 5^D surrounding cells in a fixed order and
//! records the neighbours within the radius into a fixed-stride list. The walk order depends only
//! on positions, never on the thread count, so sums over the list are bitwise reproducible.
//!
//! A Verlet skin lets one list serve several evaluations: the list is built with radius
//! `support + skin` and rebuilt only once some particle has moved more than `skin / 2` since the
//! last build. Pairs between the support and the list radius contribute exact zeros.

use crate::domain::Domain;
use crate::vector::Vector;
use rayon::prelude::*;

mod error;
mod rows;
mod scan;
mod verlet;
pub use rows::Row;
pub use verlet::Rebuild;

use error::max_cells;
pub use error::{BoxTooSmall, GridError};
use scan::{scan, scan_2d, wide_scan, Period, WideScan};

/// Uniform cell grid with the particles binned by a stable counting sort.
#[derive(Debug, Clone)]
pub struct CellGrid<const D: usize> {
    origin: Vector<D>,
    cell_size: Vector<D>,
    cells: [usize; D],
    periodic: [bool; D],
    /// `cell_start[c]..cell_start[c+1]` indexes `sorted` for cell `c`.
    cell_start: Vec<u32>,
    /// Particle indices ordered by cell (row-major, axis 0 fastest), stable within a cell.
    sorted: Vec<u32>,
    cell_of: Vec<u32>,
    fill: Vec<u32>,
}

impl<const D: usize> Default for CellGrid<D> {
    fn default() -> Self {
        CellGrid {
            origin: [0.0; D],
            cell_size: [1.0; D],
            cells: [1; D],
            periodic: [false; D],
            cell_start: Vec::new(),
            sorted: Vec::new(),
            cell_of: Vec::new(),
            fill: Vec::new(),
        }
    }
}

impl<const D: usize> CellGrid<D> {
    /// Cells per search radius along each axis: a particle's candidates lie in the
    /// (2 SPLIT + 1)^D cells around its own, which cover (2 + 1/SPLIT)^D radii^D (9 r² in 2D
    /// for SPLIT = 1, 6.25 r² for 2: a third fewer distance checks, measured faster).
    pub const SPLIT: usize = 2;

    /// Bins `positions` into cells at least `radius / SPLIT` wide.
    pub fn build(
        &mut self,
        positions: &[Vector<D>],
        domain: &Domain<D>,
        radius: f64,
    ) -> Result<(), GridError> {
        let mut lo = [f64::INFINITY; D];
        let mut hi = [f64::NEG_INFINITY; D];
        for x in positions {
            for k in 0..D {
                lo[k] = lo[k].min(x[k]);
                hi[k] = hi[k].max(x[k]);
            }
        }
        let mut total = 1usize;
        let mut total_f = 1.0f64;
        for k in 0..D {
            self.periodic[k] = domain.periodic[k];
            if domain.periodic[k] {
                let l = domain.upper[k] - domain.lower[k];
                if l < 2.0 * radius {
                    return Err(BoxTooSmall {
                        axis: k,
                        length: l,
                        radius,
                    }
                    .into());
                }
                let span = (Self::SPLIT as f64 * l / radius).floor().max(1.0);
                total_f *= span;
                if total_f.is_nan() || total_f > max_cells(positions.len()) {
                    return Err(GridError::TooManyCells {
                        cells: total_f,
                        particles: positions.len(),
                    });
                }
                let n = span as usize;
                self.origin[k] = domain.lower[k];
                self.cells[k] = n;
                self.cell_size[k] = l / n as f64;
            } else {
                if positions.is_empty() {
                    lo[k] = 0.0;
                    hi[k] = 0.0;
                }
                let size = radius / Self::SPLIT as f64;
                let span = ((hi[k] - lo[k]) / size).floor() + 1.0;
                total_f *= span;
                if total_f.is_nan() || total_f > max_cells(positions.len()) {
                    return Err(GridError::TooManyCells {
                        cells: total_f,
                        particles: positions.len(),
                    });
                }
                let n = span as usize;
                self.origin[k] = lo[k];
                self.cells[k] = n;
                self.cell_size[k] = size;
            }
            total *= self.cells[k];
        }
        self.cell_start.clear();
        self.cell_start.resize(total + 1, 0);
        self.cell_of.resize(positions.len(), 0);
        for (i, x) in positions.iter().enumerate() {
            let c = self.cell_index(&self.cell_coords(x));
            self.cell_of[i] = c as u32;
            self.cell_start[c + 1] += 1;
        }
        for c in 0..total {
            self.cell_start[c + 1] += self.cell_start[c];
        }
        self.sorted.resize(positions.len(), 0);
        self.fill.clear();
        self.fill.extend_from_slice(&self.cell_start[..total]);
        for (i, &c) in self.cell_of.iter().enumerate() {
            let slot = &mut self.fill[c as usize];
            self.sorted[*slot as usize] = i as u32;
            *slot += 1;
        }
        Ok(())
    }

    #[inline(always)]
    fn cell_coords(&self, x: &Vector<D>) -> [usize; D] {
        let mut c = [0usize; D];
        for k in 0..D {
            // the cast truncates, which is floor for v ≥ 0; below 0 (and NaN) max gives 0, so
            // no floor (a libm call on generic x86-64) is needed for the same cell
            let v = (x[k] - self.origin[k]) / self.cell_size[k];
            c[k] = (v.max(0.0) as usize).min(self.cells[k] - 1);
        }
        c
    }

    #[inline(always)]
    fn cell_index(&self, c: &[usize; D]) -> usize {
        let mut idx = 0;
        for k in (0..D).rev() {
            idx = idx * self.cells[k] + c[k];
        }
        idx
    }

    /// Particle indices ordered cell by cell: a spatially coherent ordering for re-sorting.
    pub fn ordering(&self) -> &[u32] {
        &self.sorted
    }

    /// Number of cells along each axis.
    pub fn cells(&self) -> [usize; D] {
        self.cells
    }

    /// Bytes held, measured from the capacities of the arrays.
    pub fn bytes(&self) -> usize {
        use crate::footprint::bytes;
        bytes(&self.cell_start) + bytes(&self.sorted) + bytes(&self.cell_of) + bytes(&self.fill)
    }

    /// Calls `visit(run)` for every run of `sorted` covering the cells around `x`, in a fixed
    /// order (axis 0 fastest). Cells adjacent along axis 0 are contiguous in `sorted`, so a row
    /// of cells that does not wrap is one run.
    #[inline(always)]
    fn for_each_candidate_run(&self, x: &Vector<D>, mut visit: impl FnMut(&[u32])) {
        let centre = self.cell_coords(x);
        // per-axis distinct neighbour cell coordinates
        const WIDTH: usize = 2 * CellGrid::<1>::SPLIT + 1;
        let reach = Self::SPLIT as i64;
        let mut axis_cells = [[0usize; WIDTH]; D];
        let mut axis_count = [0usize; D];
        for k in 0..D {
            let n = self.cells[k];
            let mut m = 0;
            for o in -reach..=reach {
                let c = centre[k] as i64 + o;
                let c = if self.periodic[k] {
                    c.rem_euclid(n as i64) as usize
                } else if c < 0 || c >= n as i64 {
                    continue;
                } else {
                    c as usize
                };
                if !axis_cells[k][..m].contains(&c) {
                    axis_cells[k][m] = c;
                    m += 1;
                }
            }
            axis_count[k] = m;
        }
        // along axis 0 the cells are consecutive unless the row wraps
        let row = &axis_cells[0][..axis_count[0]];
        let consecutive = row.windows(2).all(|w| w[1] == w[0] + 1);
        let (runs, run_cells) = if consecutive {
            (1, axis_count[0])
        } else {
            (axis_count[0], 1)
        };
        let outer: usize = axis_count[1..].iter().product();
        for combo in 0..outer {
            let mut rest = combo;
            let mut c = [0usize; D];
            for k in 1..D {
                c[k] = axis_cells[k][rest % axis_count[k]];
                rest /= axis_count[k];
            }
            for r in 0..runs {
                c[0] = axis_cells[0][r];
                let first = self.cell_index(&c);
                let (a, b) = (
                    self.cell_start[first] as usize,
                    self.cell_start[first + run_cells] as usize,
                );
                visit(&self.sorted[a..b]);
            }
        }
    }
}

/// Fixed-stride neighbour lists: particle `i`'s neighbours are
/// `index[i * stride .. i * stride + count[i]]`, excluding `i` itself.
#[derive(Debug, Clone, Default)]
pub struct NeighbourList {
    stride: usize,
    count: Vec<u32>,
    index: Vec<u32>,
}

impl NeighbourList {
    /// Neighbours of particle `i` (self excluded), in the fixed walk order.
    #[inline(always)]
    pub fn of(&self, i: usize) -> &[u32] {
        let start = i * self.stride;
        &self.index[start..start + self.count[i] as usize]
    }

    /// Number of particles the list covers.
    pub fn len(&self) -> usize {
        self.count.len()
    }

    /// True when the list covers no particle.
    pub fn is_empty(&self) -> bool {
        self.count.is_empty()
    }

    /// Total number of (directed) pairs in the list.
    pub fn pairs(&self) -> usize {
        self.count.iter().map(|&c| c as usize).sum()
    }

    /// Number of (directed) pairs in the rows from `first` on (the ghosts' rows, for the
    /// passes that visit only those).
    pub fn pairs_from(&self, first: usize) -> usize {
        self.count
            .get(first..)
            .map_or(0, |c| c.iter().map(|&c| c as usize).sum())
    }

    /// Bytes held, measured from the capacities of the arrays.
    pub fn bytes(&self) -> usize {
        crate::footprint::bytes(&self.count) + crate::footprint::bytes(&self.index)
    }

    /// Fills the lists of `destinations` with the `sources` within `radius`, using `grid` (built
    /// over `sources`). When `same_set`, a particle is not its own neighbour.
    pub fn build<const D: usize>(
        &mut self,
        destinations: &[Vector<D>],
        sources: &[Vector<D>],
        grid: &CellGrid<D>,
        domain: &Domain<D>,
        radius: f64,
        same_set: bool,
    ) {
        let n = destinations.len();
        self.count.resize(n, 0);
        if self.stride == 0 {
            self.stride = 16;
        }
        let r2 = radius * radius;
        loop {
            if self.index.len() < n * self.stride {
                self.index.resize(n * self.stride, 0);
            }
            let stride = self.stride;
            let period = Period::of(domain);
            let wide_scan = if D == 2 { wide_scan() } else { WideScan::None };
            let max_count = self.index[..n * stride]
                .par_chunks_mut(stride)
                .zip(self.count.par_iter_mut())
                .enumerate()
                .map(|(i, (slots, count))| {
                    let xi = destinations[i];
                    let me = if same_set { i as u32 } else { u32::MAX };
                    let mut c = 0usize;
                    grid.for_each_candidate_run(&xi, |run| {
                        c = match wide_scan {
                            WideScan::None => scan(run, xi, sources, period, r2, me, slots, c),
                            w => scan_2d(w, run, &xi, sources, &period, r2, me, slots, c),
                        };
                    });
                    *count = c.min(stride) as u32;
                    c
                })
                .max()
                .unwrap_or(0);
            // a list that filled its last slot may have had it overwritten by a rejected
            // candidate, so success needs a free slot left
            if max_count < self.stride {
                return;
            }
            // grow with an eighth of headroom, so that a slowly compressing flow does not
            // overflow often (each overflow repeats one build), while the list, the largest
            // per-particle array, stays close to its fill
            self.stride = max_count + max_count / 8 + 2;
        }
    }
}

/// A neighbour search over one particle set, with a Verlet skin to reuse lists.
#[derive(Debug, Clone, Default)]
pub struct NeighbourSearch<const D: usize> {
    /// The cell grid of the last build.
    pub grid: CellGrid<D>,
    /// The neighbour lists of the last build.
    pub list: NeighbourList,
    reference: Vec<Vector<D>>,
    support: f64,
    skin: f64,
    builds: u64,
    built: bool,
}

impl<const D: usize> NeighbourSearch<D> {
    /// A search for interaction radius `support` with a Verlet `skin` (0 rebuilds every time).
    pub fn new(support: f64, skin: f64) -> Self {
        NeighbourSearch {
            support,
            skin,
            ..Default::default()
        }
    }

    /// Radius the lists are built with.
    pub fn list_radius(&self) -> f64 {
        self.support + self.skin
    }

    /// The interaction radius.
    pub fn support(&self) -> f64 {
        self.support
    }

    /// Sets the interaction radius and the skin; a change forces a rebuild.
    pub fn set_radius(&mut self, support: f64, skin: f64) {
        if support.to_bits() != self.support.to_bits() || skin.to_bits() != self.skin.to_bits() {
            self.support = support;
            self.skin = skin;
            self.built = false;
        }
    }

    /// Number of list builds so far.
    pub fn builds(&self) -> u64 {
        self.builds
    }

    /// Bytes held by the grid, the lists and the reference positions (from capacities).
    pub fn bytes(&self) -> usize {
        self.grid.bytes() + self.list.bytes() + crate::footprint::bytes(&self.reference)
    }

    /// Forces a rebuild at the next [`update`](Self::update).
    pub fn invalidate(&mut self) {
        self.built = false;
    }

    /// The positions the current lists were built from (`None` before a build and after an
    /// invalidation). With them a restart rebuilds the very same lists
    /// ([`rebuild_from`](Self::rebuild_from)), so a checkpoint need not force a rebuild.
    pub fn reference(&self) -> Option<&[Vector<D>]> {
        self.built.then_some(&self.reference[..])
    }

    /// Builds the lists from `reference` and keeps it as the reference of the next
    /// [`update`](Self::update). [`update`](Self::update) builds from the current positions
    /// this way; a restart passes the positions a previous build used (saved by
    /// [`reference`](Self::reference)), so that the rebuilds that follow are those of the run
    /// that saved them.
    pub fn rebuild_from(
        &mut self,
        reference: &[Vector<D>],
        domain: &Domain<D>,
    ) -> Result<(), GridError> {
        let radius = self.list_radius();
        self.grid.build(reference, domain, radius)?;
        self.list
            .build(reference, reference, &self.grid, domain, radius, true);
        self.reference.clear();
        self.reference.extend_from_slice(reference);
        self.builds += 1;
        self.built = true;
        Ok(())
    }
}

#[cfg(test)]
mod tests;
