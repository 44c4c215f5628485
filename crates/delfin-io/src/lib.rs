//! File output for the delfin SPH solver.
//!
//! Everything here is pure Rust and writes files so that a reader (ParaView, a
//! plotting script, a person) never sees a half-written file:
//!
//! * [`atomic_write`] — write to a temporary file in the same directory, then rename.
//! * [`vtk`] — ParaView XML point clouds (`.vtu`, raw appended binary) and
//!   time-series collections (`.pvd`).
//! * [`table`] — CSV tables, written at once ([`table::write_csv`]) or grown row by
//!   row during a run ([`table::CsvAppender`]).
//! * [`checkpoint`] — checksummed binary checkpoint files for exact restart
//!   (named `f64`/`u64`/`u32`/text sections, bit-exact round trip).
#![warn(missing_docs)]

mod atomic;
pub mod checkpoint;
mod num;
pub mod table;
pub mod vtk;

pub use atomic::atomic_write;
