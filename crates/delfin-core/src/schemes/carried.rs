//! The per-particle state a scheme carries from one step to the next (the previous step's
//! rates that a predictor or a kick uses), flattened into a checkpoint's scheme section and
//! read back into arrays already sized for the checkpoint's particles.

use crate::vector::Vector;

/// Appends `v`, component by component.
pub(crate) fn push_vectors<const D: usize>(out: &mut Vec<f64>, v: &[Vector<D>]) {
    out.extend(v.iter().flatten());
}

/// Reads arrays back in the order they were pushed.
pub(crate) struct Reader<'a> {
    data: &'a [f64],
    at: usize,
}

impl<'a> Reader<'a> {
    /// A reader of `data`.
    pub(crate) fn new(data: &'a [f64]) -> Self {
        Reader { data, at: 0 }
    }

    /// Fills `into`; false when too few values are left.
    pub(crate) fn vectors<const D: usize>(&mut self, into: &mut [Vector<D>]) -> bool {
        let n = into.len() * D;
        let Some(values) = self.data.get(self.at..self.at + n) else {
            return false;
        };
        for (x, c) in into.iter_mut().zip(values.chunks_exact(D)) {
            x.copy_from_slice(c);
        }
        self.at += n;
        true
    }

    /// Fills `into`; false when too few values are left.
    pub(crate) fn scalars(&mut self, into: &mut [f64]) -> bool {
        let Some(values) = self.data.get(self.at..self.at + into.len()) else {
            return false;
        };
        into.copy_from_slice(values);
        self.at += into.len();
        true
    }

    /// True when every value was read.
    pub(crate) fn finished(&self) -> bool {
        self.at == self.data.len()
    }
}
