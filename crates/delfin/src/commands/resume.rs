//! `delfin resume DIR`: continues a run from the checkpoint in its directory.

use super::run_case;
use crate::checks;
use crate::failure::Failure;
use delfin_cases::case_file::CaseInput;
use delfin_cases::driver::DriverOptions;
use delfin_cases::guard::Limits;
use delfin_cases::registry::names;
use std::path::Path;

/// Resumes the run in `dir` with `threads` worker threads (default: all cores).
pub fn run(dir: &Path, threads: Option<usize>, quiet: bool) -> Result<(), Failure> {
    let threads = checks::threads(threads)?;
    let path = dir.join(delfin_cases::checkpoint::FILE);
    if !path.is_file() {
        return Err(Failure::Input(format!(
            "{}: no checkpoint to resume from (run with --checkpoint-every T)",
            path.display()
        )));
    }
    let (text, checkpoint_every, snapshots) = delfin_cases::checkpoint::run_settings(&path)
        .map_err(|e| Failure::Input(format!("cannot resume: {e}")))?;
    let input =
        CaseInput::from_text(&dir.join("case.toml"), &text, &names()).map_err(Failure::input)?;
    let case = delfin_cases::registry::parse(&input).map_err(Failure::input)?;
    let options = DriverOptions {
        out: dir.to_path_buf(),
        threads,
        snapshots,
        checkpoint_every,
        stop_at: None,
    };
    // the run was accepted when it started: only the hard bounds apply
    run_case(case.as_ref(), &options, true, Limits::NONE, quiet)
}
