//! delfin-core's scenario tests: one module per property, all in one test binary (one link
//! for the crate instead of one per file). `common` holds what they share.

mod common;

mod shift_tracking;
mod smoothing_lengths;
mod terms_delta;
mod terms_delta_lattice;
mod terms_shifting;
mod terms_walls;
mod three_d;
mod three_d_flow;
mod wall_models;
