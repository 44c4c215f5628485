//! The case registry: every case delfin runs, by name. A case is one file that defines its
//! parameters, implements [`Case`] and exports an [`Entry`]; this list is the one place that
//! names it (`delfin presets`, `run`, `check`, `resume` and `validate` read it).

use crate::case::Case;
use crate::case_file::{CaseFileError, CaseInput};
use crate::ParameterError;
use serde::de::DeserializeOwned;

/// A registered case: its name, a one-line description and how its parameters are read.
#[derive(Clone, Copy)]
pub struct Entry {
    /// The name (`case = "…"` in a case file).
    pub name: &'static str,
    /// One line for `delfin presets`.
    pub description: &'static str,
    /// Reads and validates the case's parameters from a case file and `--set` values.
    pub parse: fn(&CaseInput) -> Result<Box<dyn Case>, CaseFileError>,
}

/// Every case, in the order `delfin presets` lists them.
pub const CASES: [Entry; 8] = [
    crate::walls::cavity::ENTRY,
    crate::walls::channel::POISEUILLE,
    crate::walls::channel::COUETTE,
    crate::walls::hydrostatic::ENTRY,
    crate::walls::cylinder::ENTRY,
    crate::swimmer::fixed::ENTRY,
    crate::swimmer::free::ENTRY,
    crate::taylor_green::ENTRY,
];

/// The names of the cases.
pub fn names() -> Vec<&'static str> {
    CASES.iter().map(|e| e.name).collect()
}

/// The entry named `name`.
pub fn entry(name: &str) -> Option<&'static Entry> {
    CASES.iter().find(|e| e.name == name)
}

/// Reads `input`'s case: its typed parameters, validated.
pub fn parse(input: &CaseInput) -> Result<Box<dyn Case>, CaseFileError> {
    match entry(input.case()) {
        Some(e) => (e.parse)(input),
        None => Err(input.invalid(
            "case",
            format!(
                "unknown case `{}` (allowed: {})",
                input.case(),
                names().join(", ")
            ),
        )),
    }
}

/// Deserialises `input` into the parameter type `C` and validates it, with a validation error
/// located at the key it names.
pub fn typed<C: Case + DeserializeOwned + 'static>(
    input: &CaseInput,
) -> Result<Box<dyn Case>, CaseFileError> {
    let case: C = input.typed()?;
    case.validate().map_err(|e| located(input, e))?;
    Ok(Box::new(case))
}

/// A parameter error at the place in the case file (or the `--set`) that gave the value.
pub fn located(input: &CaseInput, e: ParameterError) -> CaseFileError {
    input.out_of_range(e.field, &e.value, e.allowed)
}
