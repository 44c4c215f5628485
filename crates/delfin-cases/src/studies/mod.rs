//! What runs many cases: the resolution study of `delfin validate` ([`validation`]), the
//! Taylor–Green scheme comparison ([`compare`]) and convergence study ([`convergence`]) and
//! their runs ([`taylor_green_runs`]), benchmarks ([`bench`]) and the planning and tables of
//! `delfin sweep` ([`sweep`]).

pub mod bench;
pub mod compare;
pub mod convergence;
pub mod sweep;
pub mod taylor_green_runs;
pub mod validation;
