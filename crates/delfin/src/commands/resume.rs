//! `delfin resume DIR [--set KEY=VALUE]`: continues a run from the checkpoint in its
//! directory, optionally to another end time.

use super::{report, run_case, Start};
use crate::checks;
use crate::failure::Failure;
use delfin_cases::case::file::CaseInput;
use delfin_cases::case::guard::Limits;
use delfin_cases::driver::DriverOptions;
use delfin_cases::registry::names;
use std::path::Path;

/// Resumes the run in `dir` with `threads` worker threads (default: all cores). `sets`
/// (`key=value`) may change how long the run lasts (the case's end keys: `tf`, or `cycles`
/// for the swimmers), and nothing else.
pub fn run(
    dir: &Path,
    threads: Option<usize>,
    sets: &[String],
    quiet: bool,
) -> Result<(), Failure> {
    let threads = checks::threads(threads)?;
    let path = dir.join(delfin_cases::driver::checkpoint::FILE);
    if !path.is_file() {
        return Err(Failure::Input(format!(
            "{}: no checkpoint to resume from (run with --checkpoint-every T)",
            path.display()
        )));
    }
    let (text, checkpoint_every, snapshots) = delfin_cases::driver::checkpoint::run_settings(&path)
        .map_err(|e| Failure::Input(format!("cannot resume: {e}")))?;
    let mut input =
        CaseInput::from_text(&dir.join("case.toml"), &text, &names()).map_err(Failure::input)?;
    let saved = delfin_cases::registry::parse(&input).map_err(Failure::input)?;
    let extended = if sets.is_empty() {
        None
    } else {
        input.apply_sets(sets).map_err(Failure::input)?;
        Some(delfin_cases::registry::parse(&input).map_err(Failure::input)?)
    };
    let options = DriverOptions {
        out: dir.to_path_buf(),
        threads,
        snapshots,
        checkpoint_every,
        stop_at: None,
    };
    // the run was accepted when it started: only the hard bounds apply
    let (case, start) = match &extended {
        None => (saved.as_ref(), Start::Resume),
        Some(case) => (case.as_ref(), Start::Extend(saved.as_ref())),
    };
    let finished = run_case(case, &options, start, Limits::NONE, quiet)?;
    report(case, &finished, &options, quiet);
    Ok(())
}
