//! # delfin-core
//!
//! The numerical method of delfin, with no input/output: smoothing kernels, the periodic
//! cell-linked neighbour search, struct-of-arrays particle sets, and the SPH schemes
//! (δ⁺-SPH and its relatives, plus WCSPH, TVF and EDAC with PySPH's semantics).
//!
//! Every type is generic over the spatial dimension `D` (2 or 3). Hot loops are monomorphised
//! over the dimension and the kernel; everything else is chosen by plain enums once per step.
//! Evaluation is a parallel *gather*: each destination particle sums over its neighbours, in a
//! fixed order, and writes only its own outputs, so results are bitwise identical for any
//! number of threads.

#![warn(missing_docs)]
// Index loops over the dimension mirror the papers' component notation (r_ij[k], L_i[a][b]).
#![allow(clippy::needless_range_loop)]

pub mod boundary;
pub mod context;
pub mod counters;
pub mod dimension;
pub mod domain;
pub mod eos;
mod footprint;
pub mod ftle;
pub mod integrator;
pub mod kernel;
pub mod lanes;
pub mod neighbours;
pub mod pairs;
pub mod particles;
pub mod schemes;
pub mod simulation;
pub mod smoothing;
pub mod vector;
pub mod viscosity;
pub mod wide;

pub use boundary::{
    Body, BodyState, Boundary, GhostPoint, Loads, RigidMotion, Shape, Slip, WallModel,
};
pub use dimension::{Dim, Rotations};
pub use domain::Domain;
pub use kernel::{CubicSpline, Kernel, KernelKind, QuinticSpline, WendlandC2};
pub use neighbours::NeighbourList;
pub use particles::ParticleSet;
pub use schemes::{SchemeKind, SchemeParameters};
pub use simulation::{Simulation, StepError};
pub use viscosity::ViscousTerm;
