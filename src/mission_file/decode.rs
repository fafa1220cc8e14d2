//! Text to schema: TOML and JSON decoding with the path, line and column of an error.

use serde::de::DeserializeOwned;

use super::{Format, MissionFile, MissionFileError};

/// Decode a TOML mission file without converting it.
pub fn decode_toml(text: &str) -> Result<MissionFile, MissionFileError> {
    decode_toml_as(text)
}

/// Decode TOML text into any serde schema (a mission file, a scenario), with the errors of
/// [`decode_toml`]: the path of the field, its line and column, the decoder's message.
pub fn decode_toml_as<T: DeserializeOwned>(text: &str) -> Result<T, MissionFileError> {
    let de = toml::Deserializer::new(text);
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = path_string(e.path());
        let inner = e.into_inner();
        let (line, column) = match inner.span() {
            Some(span) => {
                let (l, c) = line_column(text, span.start);
                (Some(l), Some(c))
            }
            None => (None, None),
        };
        MissionFileError::Decode {
            format: Format::Toml,
            path,
            line,
            column,
            message: inner.message().to_string(),
        }
    })
}

/// Decode one JSON mission without converting it.
pub fn decode_json(text: &str) -> Result<MissionFile, MissionFileError> {
    let mut de = serde_json::Deserializer::from_str(text);
    let file: MissionFile = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = path_string(e.path());
        let inner = e.into_inner();
        // At the end of the text, or inside an unnamed place, the path means nothing.
        let path = if inner.is_eof() || path.contains('?') {
            String::new()
        } else {
            path
        };
        json_error(path, inner)
    })?;
    de.end().map_err(|e| json_error(String::new(), e))?;
    Ok(file)
}

fn json_error(path: String, e: serde_json::Error) -> MissionFileError {
    // serde_json's Display appends " at line L column C"; keep the bare message.
    let full = e.to_string();
    let message = match full.rfind(" at line ") {
        Some(i) if e.line() > 0 => full[..i].to_string(),
        _ => full,
    };
    let known = e.line() > 0;
    MissionFileError::Decode {
        format: Format::Json,
        path,
        line: known.then_some(e.line()),
        column: known.then_some(e.column()),
        message,
    }
}

/// `a.b[2].c` without the leading `.` serde_path_to_error gives the root.
fn path_string(path: &serde_path_to_error::Path) -> String {
    let s = path.to_string();
    if s == "." {
        String::new()
    } else {
        s
    }
}

/// 1-based line and column (in characters) of byte offset `at` of `text`.
fn line_column(text: &str, at: usize) -> (usize, usize) {
    let at = at.min(text.len());
    let before = text.get(..at).unwrap_or(text);
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_column_counts_from_one() {
        assert_eq!(line_column("ab\ncd", 0), (1, 1));
        assert_eq!(line_column("ab\ncd", 4), (2, 2));
        assert_eq!(line_column("ab", 99), (1, 3));
    }
}
