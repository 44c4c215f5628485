//! `delfin redraw DIR [--out OUT]`: a finished run's figures (a case's [`Case::redraw`]) or a
//! sweep's (from its `sweep.json`) drawn again from what the directory stored, without running
//! anything. The figures the docs show are redrawn this way from their stored records
//! (`scripts/figures.sh`).
//!
//! [`Case::redraw`]: delfin_cases::Case::redraw

use super::resolve_case;
use crate::failure::Failure;
use delfin_cases::driver::{prepare_output, RunLock};
use delfin_cases::studies::sweep;
use std::path::Path;

/// Redraws the figures of the run or sweep in `dir` into `out` (default `dir`).
pub fn run(dir: &Path, out: Option<&Path>, quiet: bool) -> Result<(), Failure> {
    let out = out.unwrap_or(dir);
    let case_file = dir.join("case.toml");
    let drawn = if dir.join("sweep.json").is_file() {
        let name = sweep::recorded_case(dir).map_err(Failure::from_case_keys)?;
        let case = resolve_case(&name, &[])?;
        prepare_output(out)?;
        let _lock = RunLock::acquire(out)?;
        sweep::redraw(dir, out, case.sweep_quantities()).map_err(Failure::from_case_keys)?
    } else if case_file.is_file() {
        let case = resolve_case(&case_file.to_string_lossy(), &[])?;
        prepare_output(out)?;
        // a run still writing into the directory would change the series under the drawing
        let _lock = RunLock::acquire(dir)?;
        let drawn = case.redraw(dir, out).map_err(Failure::from_case_keys)?;
        if drawn.is_empty() {
            return Err(Failure::Input(format!(
                "the {} case draws no figures from its stored series (its figures need the particles: rerun {})",
                case.name(),
                case_file.display()
            )));
        }
        drawn
    } else {
        return Err(Failure::Input(format!(
            "{} holds neither a run (case.toml) nor a sweep (sweep.json)",
            dir.display()
        )));
    };
    if !quiet {
        for path in drawn {
            println!("{}", path.display());
        }
    }
    Ok(())
}
