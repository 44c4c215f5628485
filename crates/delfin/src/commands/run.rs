//! `delfin run CASE`: runs a registered case or a case file into a run directory.

use super::{report, resolve_case, run_case, Start};
use crate::args::RunArgs;
use crate::checks;
use crate::failure::Failure;
use delfin_cases::driver::DriverOptions;
use std::path::PathBuf;

/// Runs the case of `args`.
pub fn run(args: &RunArgs, quiet: bool) -> Result<(), Failure> {
    let case = resolve_case(&args.case, &args.sets)?;
    let checkpoint_every = checks::checkpoint_every(args.checkpoint_every)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(case.name()));
    let options = DriverOptions {
        out,
        threads: checks::threads(args.threads)?,
        snapshots: !args.no_snapshots,
        checkpoint_every,
        stop_at: None,
    };
    let finished = run_case(
        case.as_ref(),
        &options,
        Start::Fresh,
        args.guards.limits(),
        quiet,
    )?;
    report(case.as_ref(), &finished, &options, quiet);
    Ok(())
}
