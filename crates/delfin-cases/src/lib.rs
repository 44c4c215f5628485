//! # delfin-cases
//!
//! The cases delfin runs: each a typed, validated parameter set (every default names its
//! source) with its set-up, exact solution or reference, monitor and validation study
//! ([`Case`]), registered once ([`registry`]); the one driver that runs any of them into a run
//! directory and restarts it from a checkpoint ([`driver`]); and the studies: validation,
//! the Taylor–Green comparison and convergence, benchmarks.

#![warn(missing_docs)]
// Index loops over the dimension mirror the papers' component notation (r_ij[k], L_i[a][b]).
#![allow(clippy::needless_range_loop)]

pub mod analysis;
pub mod bench;
pub mod case;
pub mod case_file;
pub mod channel_flow;
pub mod checkpoint;
pub mod compare;
pub mod driver;
mod error;
pub mod ghia;
pub mod guard;
pub mod mersenne;
pub mod references;
pub mod registry;
pub mod run;
pub mod sampling;
pub mod signal;
pub mod snapshot;
pub mod sweep;
pub mod swimmer;
pub mod taylor_green;
pub mod validate;
pub mod validation;
pub mod walls;

pub use case::{Case, Monitor, Setup};
pub use error::{number, CaseError, ParameterError};
