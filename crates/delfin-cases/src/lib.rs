//! # delfin-cases
//!
//! The cases delfin runs and the one driver that runs them, in layers; each layer imports
//! only from the layers below it (ARCHITECTURE.md, "Cases"; checked by `layers_go_one_way`):
//!
//! 1. [`case`] — the contract: what a case is ([`Case`], its [`Monitor`] and [`Setup`]), the
//!    [`Study`] a case may add, the registry [`case::Entry`], parameter checks, case files, the
//!    resource guards and errors;
//! 2. [`numerics`] — what the cases share: post-processing, sampling, signal analysis, tables,
//!    pictures, snapshots, the reference values;
//! 3. [`driver`] — the one run loop of every case: the run directory, its outputs, run record,
//!    checkpoints, resume and lock;
//! 4. [`cases`] — the cases themselves, one folder a family: [`walls`], [`taylor_green`],
//!    [`swimmer`];
//! 5. [`studies`] — what runs many cases: the resolution study of `delfin validate`, the
//!    Taylor–Green comparison and convergence study, benchmarks, sweeps; and [`registry`],
//!    the one list of cases.

#![warn(missing_docs)]
// Index loops over the dimension mirror the papers' component notation (r_ij[k], L_i[a][b]).
#![allow(clippy::needless_range_loop)]

pub mod case;
pub mod cases;
pub mod driver;
pub mod numerics;
pub mod registry;
pub mod studies;

#[cfg(test)]
mod layers;

pub use case::error::{number, CaseError, ParameterError};
pub use case::{Case, Monitor, Setup, Study};
pub use cases::{swimmer, taylor_green, walls};
