//! delfin-cases' scenario tests: one module per property, all in one test binary (one link
//! for the crate instead of one per file). `common` holds what they share. The
//! no-allocation test is its own binary (`tests/no_allocation.rs`): its counting allocator
//! counts every thread's allocations, so no other test may run beside it.

mod common;

mod conservation;
mod deformation;
mod determinism;
mod fixed_volume;
mod footprint;
mod ftle;
mod fuzz_inputs;
mod minimal_case;
mod pysph_agreement;
mod restart;
mod smoothing_lengths;
mod swimmer;
mod swimmer_shapes;
mod walls_at_rest;
mod walls_flows;
mod walls_momentum;
