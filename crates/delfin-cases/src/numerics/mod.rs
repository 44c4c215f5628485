//! What the cases share: post-processing of particle fields, sampling at points, time-series
//! analysis, the numbers of the Taylor–Green perturbation, tables and pictures, ParaView
//! snapshots and the published reference values. Imports only [`crate::case`] below it.

pub mod analysis;
pub mod geometry;
pub mod mersenne;
pub mod plots;
pub mod references;
pub mod sampling;
pub mod signal;
pub mod snapshot;
pub mod tables;
