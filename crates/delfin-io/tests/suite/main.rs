//! delfin-io's tests: one module per file format, all in one test binary (one link for the
//! crate instead of one per file). `support` is the independent reader of the files.

mod checkpoint;
mod support;
mod table;
mod vtk;
