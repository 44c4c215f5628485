//! delfin-plot's tests: one module per kind of figure, all in one test binary (one link for
//! the crate instead of one per file).

mod field;
mod plot;
