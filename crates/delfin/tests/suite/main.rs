//! The command-line tests: each module runs the `delfin` binary (`CARGO_BIN_EXE_delfin`) on
//! one group of commands, all in one test binary (one link instead of one per file).
//! `common` holds what they share.

mod common;

mod cli_bench;
mod cli_cases;
mod cli_compare;
mod cli_lanes;
mod cli_misc;
mod cli_resume_extend;
mod cli_resume_safety;
mod cli_rundir;
mod cli_safety;
mod cli_studies;
mod cli_sweep;
mod cli_taylor_green;
