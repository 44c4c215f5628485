//! Errors of case files and `--set` options: one line each, naming the key and what is
//! allowed, prefixed by where the offending input came from.

use std::fmt;
use std::path::PathBuf;

/// Where an input came from, as printed before an error message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Location {
    /// No particular place (a preset's own value, or a check across keys).
    Nowhere,
    /// A case file, without a position in it.
    File(PathBuf),
    /// A position in a case file.
    Position {
        /// The case file.
        path: PathBuf,
        /// Line, from 1.
        line: usize,
        /// Column, from 1, counted in characters.
        column: usize,
    },
    /// A `--set` option: its key, or its whole text when it could not be split.
    Set(String),
    /// A command-line option of its own (`--nx`).
    Option(&'static str),
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Location::Nowhere => Ok(()),
            Location::File(path) => write!(f, "{}", path.display()),
            Location::Position { path, line, column } => {
                write!(f, "{}:{line}:{column}", path.display())
            }
            Location::Set(text) => write!(f, "--set {}", shorten(text)),
            Location::Option(option) => write!(f, "{option}"),
        }
    }
}

/// What is wrong with a case file or a `--set` option.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ErrorKind {
    /// The file could not be read; holds the system's reason.
    Read(String),
    /// The file is not valid TOML; holds the parser's reason.
    Syntax(String),
    /// The file has no `case = "…"`.
    MissingCase {
        /// The known case names.
        allowed: Vec<String>,
    },
    /// The file names a case that does not exist.
    UnknownCase {
        /// The name given.
        name: String,
        /// The known case names.
        allowed: Vec<String>,
    },
    /// A key the case's parameters do not have.
    UnknownKey {
        /// The key (dotted when inside a table).
        key: String,
        /// The keys the case has.
        allowed: Vec<String>,
    },
    /// A value of the wrong type, or one its type cannot hold (a negative count).
    WrongType {
        /// The key.
        key: String,
        /// What the key takes ("an unsigned integer").
        expected: String,
        /// What was given ("a string", or the value).
        found: String,
    },
    /// A value of the right type outside its allowed range.
    OutOfRange {
        /// The key.
        key: String,
        /// The value given.
        value: String,
        /// What is allowed ("8 to 2000").
        allowed: String,
    },
    /// A value that is not one of a fixed set of names.
    NotOneOf {
        /// The key.
        key: String,
        /// The value given.
        value: String,
        /// The allowed names.
        allowed: Vec<String>,
    },
    /// A `--set` that is not `key=value` with a bare key.
    MalformedSet,
    /// A `--set case=…`: the case is chosen by the preset or the file, not by a set.
    SetCase,
    /// Anything else, with the key when one is to blame.
    Invalid {
        /// The key, if one is to blame.
        key: Option<String>,
        /// What is wrong.
        message: String,
    },
}

impl fmt::Display for ErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ErrorKind::Read(reason) => write!(f, "cannot read: {}", one_line(reason)),
            ErrorKind::Syntax(reason) => write!(f, "TOML syntax error: {}", one_line(reason)),
            ErrorKind::MissingCase { allowed } => {
                write!(f, "missing key `case`{}", allowed_list(allowed))
            }
            ErrorKind::UnknownCase { name, allowed } => {
                write!(
                    f,
                    "unknown case `{}`{}",
                    shorten(name),
                    allowed_list(allowed)
                )
            }
            ErrorKind::UnknownKey { key, allowed } if allowed.is_empty() => {
                write!(
                    f,
                    "unknown key `{}` (this case takes no parameters)",
                    shorten(key)
                )
            }
            ErrorKind::UnknownKey { key, allowed } => {
                write!(f, "unknown key `{}`{}", shorten(key), allowed_list(allowed))
            }
            ErrorKind::WrongType {
                key,
                expected,
                found,
            } => write!(
                f,
                "`{}` must be {expected}, found {}",
                shorten(key),
                shorten(found)
            ),
            ErrorKind::OutOfRange {
                key,
                value,
                allowed,
            } => write!(
                f,
                "`{}` = {} is out of range (allowed: {allowed})",
                shorten(key),
                shorten(value)
            ),
            ErrorKind::NotOneOf {
                key,
                value,
                allowed,
            } => write!(
                f,
                "`{}` = {} is not allowed{}",
                shorten(key),
                shorten(value),
                allowed_list(allowed)
            ),
            ErrorKind::MalformedSet => write!(f, "expected key=value (e.g. --set re=100)"),
            ErrorKind::SetCase => write!(
                f,
                "`case` cannot be set (name the preset, or write `case` in the file)"
            ),
            ErrorKind::Invalid {
                key: Some(key),
                message,
            } => write!(f, "`{}`: {}", shorten(key), one_line(message)),
            ErrorKind::Invalid { key: None, message } => write!(f, "{}", one_line(message)),
        }
    }
}

/// " (allowed: a, b)", or nothing for an empty list.
fn allowed_list(allowed: &[String]) -> String {
    if allowed.is_empty() {
        String::new()
    } else {
        format!(" (allowed: {})", allowed.join(", "))
    }
}

/// An error in a case file or a `--set` option. Its `Display` is one line:
/// `cavity.toml:4:6: `nx` must be an unsigned integer, found a string`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CaseFileError {
    /// Where the offending input came from.
    pub location: Location,
    /// What is wrong with it.
    pub kind: ErrorKind,
}

impl fmt::Display for CaseFileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.location {
            Location::Nowhere => write!(f, "{}", self.kind),
            _ => write!(f, "{}: {}", self.location, self.kind),
        }
    }
}

impl std::error::Error for CaseFileError {}

/// A value as an error message quotes it: on one line (line breaks and other control
/// characters escaped) and at most 60 characters (a longer one keeps its first 40 and says how
/// long it was).
pub fn shorten(value: &str) -> String {
    let escaped: String = value
        .chars()
        .map(|c| {
            if c.is_control() {
                c.escape_debug().to_string()
            } else {
                c.to_string()
            }
        })
        .collect();
    let count = escaped.chars().count();
    if count <= 60 {
        escaped
    } else {
        let head: String = escaped.chars().take(40).collect();
        format!("{head}… ({} characters)", value.chars().count())
    }
}

/// Collapses a message onto one line.
pub(crate) fn one_line(message: &str) -> String {
    message.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The names between backticks in a serde message, in order.
fn backticked(message: &str) -> Vec<String> {
    message
        .split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_string)
        .collect()
}

/// Translates a serde message about the value of `key` into an error kind.
pub(super) fn from_serde(key: &str, message: &str) -> ErrorKind {
    let message = one_line(message);
    if let Some(rest) = message.strip_prefix("unknown field ") {
        let names = backticked(rest);
        if let Some((field, allowed)) = names.split_first() {
            let key = if field == key {
                key.to_string()
            } else {
                format!("{key}.{field}")
            };
            return ErrorKind::UnknownKey {
                key,
                allowed: allowed.to_vec(),
            };
        }
    }
    if let Some(rest) = message.strip_prefix("unknown variant ") {
        let names = backticked(rest);
        if let Some((value, allowed)) = names.split_first() {
            return ErrorKind::NotOneOf {
                key: key.to_string(),
                value: format!("\"{value}\""),
                allowed: allowed.to_vec(),
            };
        }
    }
    for (prefix, is_type) in [("invalid type: ", true), ("invalid value: ", false)] {
        if let Some((found, expected)) = message
            .strip_prefix(prefix)
            .and_then(|rest| rest.rsplit_once(", expected "))
        {
            let found = if is_type {
                describe_found(found)
            } else {
                backticked(found).pop().unwrap_or_else(|| found.to_string())
            };
            return ErrorKind::WrongType {
                key: key.to_string(),
                expected: describe_expected(expected),
                found,
            };
        }
    }
    ErrorKind::Invalid {
        key: Some(key.to_string()),
        message,
    }
}

/// serde's name of an expected type, in the words of a case file.
fn describe_expected(expected: &str) -> String {
    let words = match expected.trim() {
        "u8" | "u16" | "u32" | "u64" | "u128" | "usize" => "an unsigned integer",
        "i8" | "i16" | "i32" | "i64" | "i128" | "isize" => "an integer",
        "f32" | "f64" => "a float",
        "a boolean" => "a boolean",
        "a string" => "a string",
        "a character" | "char" => "a single character",
        "a sequence" => "an array",
        other if other.starts_with("struct ") || other == "a map" => "a table",
        other => return other.to_string(),
    };
    words.to_string()
}

/// serde's description of an unexpected value, in the words of a case file.
fn describe_found(found: &str) -> String {
    let words = match found.split_whitespace().next().unwrap_or("") {
        "string" => "a string",
        "boolean" => "a boolean",
        "integer" => "an integer",
        "floating" => "a float",
        "sequence" => "an array",
        "map" => "a table",
        "char" => "a character",
        _ => return found.to_string(),
    };
    words.to_string()
}

/// The kind of a TOML value, as in "found a string".
pub(super) fn describe_value(value: &toml::Value) -> &'static str {
    match value {
        toml::Value::String(_) => "a string",
        toml::Value::Integer(_) => "an integer",
        toml::Value::Float(_) => "a float",
        toml::Value::Boolean(_) => "a boolean",
        toml::Value::Datetime(_) => "a date-time",
        toml::Value::Array(_) => "an array",
        toml::Value::Table(_) => "a table",
    }
}
