//! `delfin check FILE [--set K=V]…`: validates a case file and sets it up, without running it.

use super::resolve_case;
use crate::failure::Failure;
use std::path::Path;

/// Checks `file` with `sets` applied and prints what it would run.
pub fn run(file: &Path, sets: &[String]) -> Result<(), Failure> {
    let case = resolve_case(&file.to_string_lossy(), sets)?;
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
