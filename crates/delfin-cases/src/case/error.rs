//! Errors of case set-up and runs.

use std::path::PathBuf;

/// A number as a message quotes it: as Rust prints it, or in exponent notation where that
/// would be longer than 16 characters (`1e308`, not 309 digits).
pub fn number(x: f64) -> String {
    let s = x.to_string();
    if s.len() > 16 {
        format!("{x:e}")
    } else {
        s
    }
}

/// [`number`] for a value already printed: a long number printed again in exponent
/// notation, anything else unchanged.
pub fn short_value(s: String) -> String {
    match s.parse::<f64>() {
        Ok(x) if s.len() > 16 => format!("{x:e}"),
        _ => s,
    }
}

/// A parameter outside its allowed range: names the field, its value and what is allowed.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("invalid {field} = {value}: allowed {allowed}")]
pub struct ParameterError {
    /// Parameter name, as on the command line without dashes.
    pub field: &'static str,
    /// The offending value.
    pub value: String,
    /// What is allowed.
    pub allowed: &'static str,
}

/// Why a case run failed.
#[derive(Debug, thiserror::Error)]
pub enum CaseError {
    /// Bad input.
    #[error(transparent)]
    Parameter(#[from] ParameterError),
    /// The output directory cannot be used.
    #[error("cannot write to output directory {path}: {source}")]
    Output {
        /// The directory.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// Another process is running in the output directory (it holds the directory's lock).
    #[error("{dir} is busy: {holder} is running there (its lock is {dir}/.delfin.lock); wait for it to end or choose another --out")]
    Busy {
        /// The directory.
        dir: PathBuf,
        /// Who holds the lock, as its lock file names it.
        holder: String,
    },
    /// The run cannot start as asked (the system refused the worker threads, a resume whose
    /// directory does not match its checkpoint, …); nothing was written.
    #[error("{0}")]
    Refused(String),
    /// Writing a file failed mid-run.
    #[error("writing {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The simulation stopped (instability, bad geometry).
    #[error("{0}")]
    Simulation(#[from] delfin_core::StepError),
    /// A checkpoint could not be written or read.
    #[error("{0}")]
    Checkpoint(String),
    /// A figure could not be drawn.
    #[error("drawing {path}: {message}")]
    Plot {
        /// The figure.
        path: PathBuf,
        /// The cause.
        message: String,
    },
}

impl CaseError {
    /// Wraps an I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>) -> impl FnOnce(std::io::Error) -> CaseError {
        let path = path.into();
        move |source| CaseError::Io { path, source }
    }
}
