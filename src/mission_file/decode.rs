//! Text (or an in-memory value) to schema: TOML and JSON decoding with the path, line and
//! column of an error.

use serde::de::DeserializeOwned;
use serde::Deserialize;

use super::{Format, MissionFile, MissionFileError};

/// The largest mission accepted, in bytes (a mission file, a `--jsonl` line): 1 MiB.
pub const MAX_MISSION_BYTES: usize = 1 << 20;

/// Refuse a text beyond [`MAX_MISSION_BYTES`].
pub fn check_size(text: &str, format: Format) -> Result<(), MissionFileError> {
    if text.len() > MAX_MISSION_BYTES {
        return Err(MissionFileError::Decode {
            format,
            path: String::new(),
            line: None,
            column: None,
            message: format!(
                "the mission is {} bytes, more than the limit of {MAX_MISSION_BYTES} bytes (1 MiB)",
                text.len()
            ),
        });
    }
    Ok(())
}

/// The fields that are tables (objects) in a mission file, and `waypoints`, a list of them.
const TABLES: [&str; 4] = ["vehicle", "start", "goal", "limits"];

/// serde's derived structs also take sequences (`"limits": [0.2]` would set the margin):
/// refuse a list, a number or a string where the schema has a table.
fn check_shapes(v: &serde_json::Value, format: Format) -> Result<(), MissionFileError> {
    let err = |path: &str, found: &serde_json::Value| {
        let what = match found {
            serde_json::Value::Array(_) => "a list",
            serde_json::Value::String(_) => "a string",
            serde_json::Value::Number(_) => "a number",
            serde_json::Value::Bool(_) => "a boolean",
            serde_json::Value::Null => "null",
            serde_json::Value::Object(_) => "a table",
        };
        MissionFileError::Decode {
            format,
            path: path.to_string(),
            line: None,
            column: None,
            message: format!(
                "expected a table ({}), found {what}",
                match format {
                    Format::Json => "a JSON object",
                    _ => "a TOML table",
                }
            ),
        }
    };
    let Some(root) = v.as_object() else {
        return Err(err("mission", v));
    };
    for (k, sub) in root {
        if TABLES.contains(&k.as_str()) && !sub.is_object() {
            return Err(err(k, sub));
        }
        if k == "waypoints" {
            match sub.as_array() {
                Some(items) => {
                    for (i, w) in items.iter().enumerate() {
                        if !w.is_object() {
                            return Err(err(&format!("waypoints[{i}]"), w));
                        }
                    }
                }
                None => {
                    return Err(MissionFileError::Decode {
                        format,
                        path: k.clone(),
                        line: None,
                        column: None,
                        message: "expected a list of tables".to_string(),
                    })
                }
            }
        }
        if let Some(obj) = sub.as_object().filter(|_| k == "objective") {
            let mut keys = obj.keys();
            let first = keys.next();
            if first.map(String::as_str) != Some("weighted") || keys.next().is_some() {
                let bad = obj.keys().find(|k| k.as_str() != "weighted");
                return Err(MissionFileError::Decode {
                    format,
                    path: k.clone(),
                    line: None,
                    column: None,
                    message: match bad {
                        Some(b) => format!(
                            "unknown key `{b}`: the objective is \"time\", \"energy\" or {{ weighted = alpha }}"
                        ),
                        None => "expected { weighted = alpha }".to_string(),
                    },
                });
            }
        }
        if k == "objective" && !(sub.is_object() || sub.is_string()) {
            return Err(MissionFileError::Decode {
                format,
                path: k.clone(),
                line: None,
                column: None,
                message: "expected \"time\", \"energy\" or { weighted = alpha }".to_string(),
            });
        }
    }
    Ok(())
}

/// `true` only if `text` (JSON) has every shape [`check_shapes`] requires, seen on the bytes
/// without building a value: an object at the top whose keys are plain (no escapes), the
/// tables of [`TABLES`] objects, no `waypoints`, and `objective` a string or an object whose
/// first key is `"weighted"` (serde then takes no other key). `false` proves nothing (the
/// caller checks the parsed value); syntax is left to the parser.
fn plain_shapes(text: &[u8]) -> bool {
    /// The bytes that start a string, open or close a list or object, or separate members.
    const STRUCTURAL: [bool; 256] = {
        let mut t = [false; 256];
        let mut k = 0;
        let bytes = *b"\"{}[],";
        while k < bytes.len() {
            t[bytes[k] as usize] = true;
            k += 1;
        }
        t
    };
    let ws = |b: u8| matches!(b, b' ' | b'\t' | b'\n' | b'\r');
    let skip_ws = |mut i: usize| {
        while text.get(i).is_some_and(|&b| ws(b)) {
            i += 1;
        }
        i
    };
    // The end of the string that starts at `i` (after its closing quote), and whether it
    // had an escape.
    let string_end = |mut i: usize| {
        let mut escaped = false;
        i += 1;
        while let Some(&b) = text.get(i) {
            match b {
                b'"' => return Some((i + 1, escaped)),
                b'\\' => {
                    escaped = true;
                    i += 2;
                }
                _ => i += 1,
            }
        }
        None
    };
    let mut i = skip_ws(0);
    if text.get(i) != Some(&b'{') {
        return false;
    }
    // Walk the top object's members: key, colon, value (skipped by depth).
    i += 1;
    loop {
        i = skip_ws(i);
        match text.get(i) {
            Some(b'}') => return true,
            Some(b',') => {
                i = skip_ws(i + 1);
            }
            _ => {}
        }
        if text.get(i) != Some(&b'"') {
            return false;
        }
        let Some((end, escaped)) = string_end(i) else {
            return false;
        };
        if escaped {
            return false;
        }
        let key = &text[i + 1..end - 1];
        i = skip_ws(end);
        if text.get(i) != Some(&b':') {
            return false;
        }
        i = skip_ws(i + 1);
        let first = text.get(i).copied();
        let ok = match key {
            b"vehicle" | b"start" | b"goal" | b"limits" => first == Some(b'{'),
            b"waypoints" => false,
            b"objective" => match first {
                Some(b'"') => true,
                Some(b'{') => text[skip_ws(i + 1)..].starts_with(b"\"weighted\""),
                _ => false,
            },
            _ => true,
        };
        if !ok {
            return false;
        }
        // Skip the value: to the next `,` or `}` at this depth.
        let mut depth = 0usize;
        loop {
            // Straight to the next byte that matters.
            while text.get(i).is_some_and(|&b| !STRUCTURAL[usize::from(b)]) {
                i += 1;
            }
            match text.get(i) {
                None => return false,
                Some(b'"') => match string_end(i) {
                    Some((end, _)) => {
                        i = end;
                        continue;
                    }
                    None => return false,
                },
                Some(b'{' | b'[') => depth += 1,
                Some(b'}' | b']') if depth > 0 => depth -= 1,
                Some(b',' | b'}') if depth == 0 => break,
                _ => {}
            }
            i += 1;
        }
    }
}

/// A leading byte-order mark, which some editors write, is skipped (TOML and JSON alike).
fn strip_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// Decode a TOML mission file without converting it.
pub fn decode_toml(text: &str) -> Result<MissionFile, MissionFileError> {
    let text = strip_bom(text);
    let file = decode_toml_as(text)?;
    // Decoded: the shapes are checked on the generic value (tables where tables belong).
    if let Ok(v) = toml::from_str::<toml::Value>(text) {
        if let Ok(j) = serde_json::to_value(v) {
            check_shapes(&j, Format::Toml)?;
        }
    }
    Ok(file)
}

/// Decode TOML text into any serde schema (a mission file, a scenario), with the errors of
/// [`decode_toml`]: the path of the field, its line and column, the decoder's message.
pub fn decode_toml_as<T: DeserializeOwned>(text: &str) -> Result<T, MissionFileError> {
    check_size(text, Format::Toml)?;
    let text = strip_bom(text);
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
    check_size(text, Format::Json)?;
    let text = strip_bom(text);
    // Three ways, each taking only what it decodes as the next would: the commonest missions
    // straight from the bytes (`fast_json`); then those whose shapes are proved on the text
    // (`plain_shapes`: a list where a table belongs must be refused before serde's derived
    // structs take it as a sequence of fields) by serde from the text; the rest through the
    // parsed value (`decode_json_checked`), which words every error.
    if let Some(file) = super::fast_json::decode(text.as_bytes()) {
        return Ok(file);
    }
    if plain_shapes(text.as_bytes()) {
        if let Ok(file) = serde_json::from_str::<MissionFile>(text) {
            return Ok(file);
        }
    }
    decode_json_checked(text)
}

/// [`decode_json`] through the parsed value: the shapes checked on it, every error.
fn decode_json_checked(text: &str) -> Result<MissionFile, MissionFileError> {
    if let Ok(v) = serde_json::from_str::<serde_json::Value>(text) {
        check_shapes(&v, Format::Json)?;
        if let Ok(file) = MissionFile::deserialize(&v) {
            return Ok(file);
        }
    }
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

/// Decode a mission from any serde deserializer, e.g. a Python dict (the Python package
/// decodes through this, so its dicts follow the file schema exactly). Errors name the path
/// of the failing field as for TOML and JSON, without a line.
pub fn decode<'de, D>(de: D) -> Result<MissionFile, MissionFileError>
where
    D: serde::Deserializer<'de>,
    D::Error: core::fmt::Display,
{
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = path_string(e.path());
        // Inside an unnamed place (a key that is not a string) the path means nothing.
        let path = if path.contains('?') {
            String::new()
        } else {
            path
        };
        MissionFileError::Decode {
            format: Format::Value,
            path,
            line: None,
            column: None,
            message: e.into_inner().to_string(),
        }
    })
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

    /// The fast way through `plain_shapes` answers exactly as the checked way: random missions
    /// (`validate`'s generator) and variants of them that break a shape, a key or the syntax.
    #[test]
    fn the_fast_json_decoding_answers_as_the_checked_one() {
        let mut texts = Vec::new();
        for i in 0..300 {
            let file = crate::mission_file::to_file(&crate::cli::validate::random_mission(3, i));
            texts.push(serde_json::to_string(&file).unwrap());
            texts.push(serde_json::to_string_pretty(&file).unwrap());
        }
        let base = r#"{"goal": {"x": [1.0]}, "limits": {"margin": 0.2}}"#;
        let variants = [
            base,
            r#"[{"goal": {"x": [1.0]}}]"#,
            r#"{"goal": [[1.0]]}"#,
            r#"{"goal": {"x": [1.0]}, "limits": [0.2]}"#,
            r#"{"goal": {"x": [1.0]}, "vehicle": null}"#,
            r#"{"goal": {"x": [1.0]}, "start": "rest"}"#,
            r#"{"goal": {"x": [1.0]}, "objective": "energy"}"#,
            r#"{"goal": {"x": [1.0]}, "objective": {"weighted": 0.5}}"#,
            r#"{"goal": {"x": [1.0]}, "objective": {"weighted": 0.5, "time": null}}"#,
            r#"{"goal": {"x": [1.0]}, "objective": {"time": null}}"#,
            r#"{"goal": {"x": [1.0]}, "objective": {"energy": null}}"#,
            r#"{"goal": {"x": [1.0]}, "objective": {}}"#,
            r#"{"goal": {"x": [1.0]}, "objective": 3}"#,
            r#"{"goal": {"x": [1.0]}, "objective": ["time"]}"#,
            r#"{"goal": {"x": [1.0]}, "\u006fbjective": {"time": null}}"#,
            r#"{"goal": {"x": [1.0]}, "\u006cimits": [0.2]}"#,
            r#"{"goal": {"x": [1.0]}, "waypoints": [{"x": [2.0]}]}"#,
            r#"{"goal": {"x": [1.0]}, "waypoints": [[2.0]]}"#,
            r#"{"goal": {"x": [1.0]}, "goal": {"x": [2.0]}}"#,
            r#"{"goal": {"x": [1.0]}, "horizon": 12345678901234567890123}"#,
            r#"{"goal": {"x": [-0, 1e400]}}"#,
            r#"{"goal": {"x": [1.0]},}"#,
            r#"{"goal": {"x": [1.0]}} x"#,
            r#"{"goal": {"x": [1.0]}, "pad": "a\"b}"}"#,
            r#"{"goal": {"x": [1.0]}"#,
            r#"  {"goal" : { "x" : [ 1.0 ] } , "limits" :{"margin":0.1} }  "#,
            "",
            "{}",
            "null",
            r#"{"goal": {"x": [1.0], "x": [2.0]}}"#,
            r#"{"goal": {"x": null}}"#,
            r#"{"goal": {"x": [1.0]}, "vehicle": {"mass": null}}"#,
            r#"{"goal": {"x": [1.0]}, "limits": {"ignore_upper": [1, 2.0]}}"#,
            r#"{"goal": {"x": [1.0]}, "limits": {"ignore_upper": [1, -0, 3]}}"#,
            r#"{"goal": {"x": [1.0]}, "limits": {"ignore_upper": [1, -4, 9223372036854775808]}}"#,
            r#"{"goal": {"x": [1.0]}, "degrees": "3/7", "model": "small-angle", "vehicle": {}}"#,
            r#"{"goal": {"x": [1.0]}, "degrees": "3/8"}"#,
            r#"{"goal": {"x": [1.0]}, "model": "hover", "model": "hover"}"#,
            r#"{"goal": {"x": [1e5, -0, 1E-3, 0.5e+2, -12]}, "start": {}}"#,
            r#"{"goal": {"x": [1.0,]}}"#,
            r#"{"goal": {"x": [1.0 2.0]}}"#,
            r#"{"goal": {"x": [01.0]}}"#,
            r#"{"goal": {"x": [1.0]}, "objective": "weighted"}"#,
            r#"{"goal": {"x": [1.0]}, "objective": {"weighted": 1}}"#,
            r#"{"goal": {"x": [1.0]}, "objective": "tim\u0065"}"#,
            r#"{"goal": {"x": [1.0]}, "vehicle": {"drag": [0.1, 0.2], "inertia": []}}"#,
            r#"{"goal": {"x": [1.0], "duration": 3}, "horizon": 1e3}"#,
            "{\"goal\": {\"x\": [1.0]}}\n\t ",
            "\t{\r\n\"goal\"\n:\n{\"x\":[1.0]}}",
        ];
        texts.extend(variants.iter().map(|v| v.to_string()));
        // One `Spare` for all texts in turn, as a batch decodes them: a list kept from one
        // mission never shows in the next.
        let mut spare = super::super::fast_json::Spare::default();
        let mut file = super::super::fast_json::empty();
        for t in &texts {
            if super::super::fast_json::decode_into(t.as_bytes(), &mut spare, &mut file).is_some() {
                assert_eq!(Ok(&file), decode_json_checked(t).as_ref(), "{t}");
            }
            // Decoded or not (then partly filled), the next mission starts from nothing.
            spare.recycle(&mut file);
            assert_eq!(file, super::super::fast_json::empty());
        }
        for t in &texts {
            let fast = decode_json(t);
            let checked = decode_json_checked(t);
            assert_eq!(fast, checked, "{t}");
            // The direct decoding takes only what serde decodes alike.
            if let Some(direct) = super::super::fast_json::decode(t.as_bytes()) {
                assert_eq!(Ok(&direct), checked.as_ref(), "{t}");
                assert!(plain_shapes(t.as_bytes()), "{t}");
            }
        }
    }
}
