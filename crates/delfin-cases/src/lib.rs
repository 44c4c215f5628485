//! # delfin-cases
//!
//! The cases delfin runs: presets with typed, validated parameters (each default names its
//! source), their exact solutions and error metrics, and the drivers that run them and write
//! run directories (metrics, snapshots, run records) through `delfin-io`.

#![warn(missing_docs)]
// Index loops over the dimension mirror the papers' component notation (r_ij[k], L_i[a][b]).
#![allow(clippy::needless_range_loop)]

pub mod analysis;
pub mod bench;
pub mod case_file;
pub mod channel_flow;
pub mod checkpoint;
pub mod compare;
mod error;
pub mod ghia;
pub mod mersenne;
pub mod run;
pub mod sampling;
pub mod signal;
pub mod snapshot;
pub mod taylor_green;
pub mod validate;
pub mod walls;

pub use error::{CaseError, ParameterError};
