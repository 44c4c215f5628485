//! How a case is registered: its [`Entry`] (name, description, parser), and the parser every
//! case with serde parameters uses ([`typed`]). The list of entries is [`crate::registry`].

use super::error::ParameterError;
use super::file::{CaseFileError, CaseInput};
use super::Case;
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
