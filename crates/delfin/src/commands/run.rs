//! `delfin run CASE`: runs a wall-case preset or a case file into a run directory.

use super::{resolve_preset, run_preset};
use crate::args::RunArgs;
use crate::checks;
use crate::failure::Failure;
use delfin_cases::walls::driver::DriverOptions;
use std::path::PathBuf;

/// Runs the case of `args`.
pub fn run(args: &RunArgs, quiet: bool) -> Result<(), Failure> {
    let preset = resolve_preset(&args.case, &args.sets)?;
    let checkpoint_every = checks::checkpoint_every(args.checkpoint_every)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(preset.name()));
    let options = DriverOptions {
        out,
        threads: checks::threads(args.threads)?,
        snapshots: !args.no_snapshots,
        checkpoint_every,
        stop_at: None,
    };
    run_preset(&preset, &options, false, quiet)
}
