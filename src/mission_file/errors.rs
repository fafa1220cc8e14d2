//! Why a mission file does not describe a mission: one-line messages naming the field, the
//! value and the bound.

use core::fmt;

use planner::Degrees;

/// The text format a mission came in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// A `.toml` mission file.
    Toml,
    /// One JSON object (a line of a `--jsonl` batch).
    Json,
}

impl Format {
    pub(super) fn name(self) -> &'static str {
        match self {
            Format::Toml => "TOML",
            Format::Json => "JSON",
        }
    }
}

/// Why a mission file does not describe a mission. `Display` is one line naming the field,
/// the value and the bound.
#[derive(Clone, Debug, PartialEq)]
pub enum MissionFileError {
    /// The text does not decode: malformed TOML/JSON, an unknown or missing field, a value of
    /// the wrong type or an unknown name (`degrees = "5/8"`).
    Decode {
        /// TOML or JSON.
        format: Format,
        /// Where in the mission the error is (`"limits.margin"`); empty at the top level.
        path: String,
        /// 1-based line of the text, when known.
        line: Option<usize>,
        /// 1-based column of the text, when known.
        column: Option<usize>,
        /// The decoder's message (`unknown field `foo`, expected one of ...`).
        message: String,
    },
    /// A flat output's list is longer than the degrees can carry.
    TooManyEntries {
        /// `"start.x"`, `"goal.z"` ...
        field: String,
        /// The number of entries given.
        len: usize,
        /// The mission's degrees.
        degrees: Degrees,
        /// The highest derivative the file accepts for that output.
        max_order: usize,
    },
    /// A fixed-length list (`vehicle.inertia`, `limits.loss`) has the wrong length.
    WrongLength {
        /// The field.
        field: &'static str,
        /// Entries required.
        expected: usize,
        /// Entries given.
        len: usize,
    },
    /// A field that this kind of file does not take (`start.duration`, a mission's
    /// `vehicle.drag` ...).
    NotAllowed {
        /// The field.
        field: String,
        /// Why, and what to do instead.
        reason: &'static str,
    },
    /// `limits.ignore_upper` names a rotor that does not exist.
    RotorNumber {
        /// The number given.
        value: i64,
    },
}

impl fmt::Display for MissionFileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MissionFileError::Decode {
                format,
                path,
                line,
                column,
                message,
            } => {
                // One line: the decoders' messages may span several.
                let message = one_line(message);
                if path.is_empty() && message.starts_with("missing field") {
                    return write!(f, "mission: {message}");
                }
                if path.is_empty() {
                    write!(f, "malformed {}", format.name())?;
                    match (line, column) {
                        (Some(l), Some(c)) => write!(f, " at line {l}, column {c}")?,
                        (Some(l), None) => write!(f, " at line {l}")?,
                        _ => {}
                    }
                    return write!(f, ": {message}");
                }
                write!(f, "{path}")?;
                match (line, column) {
                    (Some(l), Some(c)) => write!(f, " (line {l}, column {c})")?,
                    (Some(l), None) => write!(f, " (line {l})")?,
                    _ => {}
                }
                write!(f, ": {message}")
            }
            MissionFileError::TooManyEntries {
                field,
                len,
                degrees,
                max_order,
            } => {
                let output = field.rsplit('.').next().unwrap_or(field);
                write!(
                    f,
                    "{field} has {len} entries, but degrees {} carry {output} up to derivative {max_order} ({} entries)",
                    degrees.name(),
                    max_order + 1
                )
            }
            MissionFileError::WrongLength {
                field,
                expected,
                len,
            } => write!(f, "{field} must have {expected} entries, got {len}"),
            MissionFileError::NotAllowed { field, reason } => {
                write!(f, "{field} is not allowed: {reason}")
            }
            MissionFileError::RotorNumber { value } => write!(
                f,
                "limits.ignore_upper contains {value}, but the rotors are numbered 1 to 4"
            ),
        }
    }
}

impl std::error::Error for MissionFileError {}

/// The lines of a decoder's message joined with "; ".
fn one_line(message: &str) -> String {
    let parts: Vec<&str> = message
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect();
    parts.join("; ")
}
