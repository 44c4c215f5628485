//! Why a command failed, and the exit code that says so: input errors exit with 2, run
//! failures with 1.

use delfin_cases::CaseError;
use std::fmt::Display;
use std::process::ExitCode;

/// A command's failure; `main` prints its message after `error: ` and exits with its code.
#[derive(Debug)]
pub enum Failure {
    /// Bad input: nothing was run or written; exit code 2.
    Input(String),
    /// The run itself failed (an instability, a write error); exit code 1.
    Run(String),
}

impl Failure {
    /// Bad input described by any error's text.
    pub fn input(e: impl Display) -> Self {
        Failure::Input(e.to_string())
    }

    /// The failure for a case error of a wall case, whose parameters are named as case-file
    /// keys (`invalid nx = …`), where [`From<CaseError>`] names them as options (`--nx`).
    pub fn from_case_keys(e: CaseError) -> Self {
        Self::from_case(e, "")
    }

    /// Parameter and output-directory errors are bad input, the rest run failures;
    /// `prefix` goes before a parameter's name.
    fn from_case(e: CaseError, prefix: &str) -> Self {
        match e {
            CaseError::Parameter(p) => Failure::Input(format!(
                "invalid {prefix}{} = {}: allowed {}",
                p.field, p.value, p.allowed
            )),
            CaseError::Output { .. } => Failure::Input(format!("--out: {e}")),
            CaseError::Busy { .. } | CaseError::Refused(_) => Failure::Input(e.to_string()),
            other => Failure::Run(other.to_string()),
        }
    }

    /// The message, printed after `error: `.
    pub fn message(&self) -> &str {
        match self {
            Failure::Input(m) | Failure::Run(m) => m,
        }
    }

    /// The exit code: 2 for bad input, 1 for a failed run.
    pub fn exit_code(&self) -> ExitCode {
        match self {
            Failure::Input(_) => ExitCode::from(2),
            Failure::Run(_) => ExitCode::from(1),
        }
    }
}

/// A case error of a Taylor–Green command: parameters are named as options (`--nx`).
impl From<CaseError> for Failure {
    fn from(e: CaseError) -> Self {
        Self::from_case(e, "--")
    }
}

/// A command-line parse error as a failure of one line (clap's first lines name the option and
/// the problem); a request for help or the version prints it and exits 0.
pub fn from_clap(e: clap::Error) -> Failure {
    use clap::error::ErrorKind;
    if matches!(
        e.kind(),
        ErrorKind::DisplayHelp
            | ErrorKind::DisplayVersion
            | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
    ) {
        e.exit();
    }
    // clap's message up to its first blank line (a list it introduces with a colon, such as
    // the missing arguments, continues on indented lines), joined into one
    let text = e.to_string();
    let line = text
        .lines()
        .take_while(|l| !l.trim().is_empty())
        .map(str::trim)
        .collect::<Vec<_>>()
        .join(" ");
    let line = if line.is_empty() {
        "invalid arguments"
    } else {
        line.strip_prefix("error: ").unwrap_or(&line)
    };
    Failure::Input(line.to_string())
}
