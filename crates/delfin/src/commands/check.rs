//! `delfin check FILE [--set K=V]…`: validates a case file and sets it up, without running it.

use super::resolve_case;
use crate::failure::Failure;
use std::path::Path;

/// Checks `file` with `sets` applied and prints what it would run. The memory estimate is
/// checked before the particles are built (`allow_large`: accept one above this machine's).
pub fn run(file: &Path, sets: &[String], allow_large: bool) -> Result<(), Failure> {
    let case = resolve_case(&file.to_string_lossy(), sets)?;
    let limits = delfin_cases::case::guard::Limits {
        allow_large,
        allow_long: false,
    };
    delfin_cases::case::guard::check_size(case.as_ref(), limits)
        .map_err(Failure::from_case_keys)?;
    let setup = case.setup().map_err(Failure::input)?;
    println!(
        "{}: ok ({} case, {} particles, {} ghosts, scheme {})",
        file.display(),
        case.name(),
        setup.fluid.len(),
        setup.boundary.ghosts.len(),
        setup.parameters.kind.name()
    );
    Ok(())
}
