//! The paper report: what `quadplan` (and `cargo run --release`) prints, the paper's
//! numbers beside ours, section by section.
//!
//! A section is a title and a body of text; most bodies are a [`comparison_table`] of
//! [`Row`]s (case, paper, ours, difference) and a paragraph. This module formats sections and
//! computes the planner's own (§V-B..V-D, §V-C); the command line (`cli::report`) assembles
//! the whole report from these and the simulation's and Table I's sections.
//!
//! ```
//! use quadplan::report::{comparison_table, render, Row, Section};
//! let rows = [Row::new("Table I, 3/7, model (6)", Some(7.52), Ok(7.5253), "s")];
//! let section = Section::new("Example", comparison_table(&rows));
//! let text = render(&[section]);
//! assert!(text.contains("+0.0053"));
//! ```

mod energy;
mod planning;

use std::fmt::Write as _;

pub use energy::{report_section as energy_report_section, section as energy_section};
pub use planning::planning_section;

/// One part of the report.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Section {
    /// A heading, e.g. `"Minimal-time planning (§V-B, §V-D, Table I t_f)"`.
    pub title: String,
    /// The text under it; ends with a newline.
    pub body: String,
}

impl Section {
    /// A section from a title and its body.
    pub fn new(title: impl Into<String>, body: impl Into<String>) -> Self {
        Section {
            title: title.into(),
            body: body.into(),
        }
    }
}

/// Sections as text: each title underlined, its body, a blank line.
pub fn render(sections: &[Section]) -> String {
    let mut s = String::new();
    for section in sections {
        let _ = writeln!(s, "{}", section.title);
        let _ = writeln!(s, "{}", "=".repeat(section.title.chars().count()));
        s.push_str(&section.body);
        if !section.body.ends_with('\n') {
            s.push('\n');
        }
        s.push('\n');
    }
    s
}

/// One line of a comparison: a case, the paper's number, ours.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// What is compared (`"Table I, 5/9, model (6)"`).
    pub case: String,
    /// The paper's value, if it gives one.
    pub paper: Option<f64>,
    /// Our value, or why there is none yet (`"pending: ..."`).
    pub ours: Result<f64, String>,
    /// Unit shown after the numbers (`"s"`, `""`).
    pub unit: &'static str,
    /// Decimals shown for ours and the difference (the paper's value is shown as given).
    pub digits: usize,
}

impl Row {
    /// A row with 4 decimals.
    pub fn new(
        case: impl Into<String>,
        paper: Option<f64>,
        ours: Result<f64, String>,
        unit: &'static str,
    ) -> Self {
        Row {
            case: case.into(),
            paper,
            ours,
            unit,
            digits: 4,
        }
    }

    fn cells(&self) -> [String; 4] {
        let with_unit = |v: String| {
            if self.unit.is_empty() {
                v
            } else {
                format!("{v} {}", self.unit)
            }
        };
        let paper = match self.paper {
            Some(p) => with_unit(format!("{p}")),
            None => "-".to_string(),
        };
        let (ours, diff) = match (&self.ours, self.paper) {
            (Ok(v), Some(p)) => {
                // A difference that rounds to zero is shown as +0, never -0.
                let d = v - p;
                let d = if d.abs() < 0.5 * 10f64.powi(-(self.digits as i32)) {
                    0.0
                } else {
                    d
                };
                (
                    with_unit(format!("{v:.*}", self.digits)),
                    with_unit(format!("{d:+.*}", self.digits)),
                )
            }
            (Ok(v), None) => (with_unit(format!("{v:.*}", self.digits)), "-".to_string()),
            (Err(why), _) => (why.clone(), "-".to_string()),
        };
        [self.case.clone(), paper, ours, diff]
    }
}

/// Rows as an aligned text table with the columns case, paper, ours, difference
/// (ours - paper).
pub fn comparison_table(rows: &[Row]) -> String {
    let header = [
        "case".to_string(),
        "paper".to_string(),
        "ours".to_string(),
        "difference".to_string(),
    ];
    let cells: Vec<[String; 4]> = rows.iter().map(Row::cells).collect();
    let mut width = [0usize; 4];
    for row in core::iter::once(&header).chain(cells.iter()) {
        for (w, c) in width.iter_mut().zip(row) {
            *w = (*w).max(c.chars().count());
        }
    }
    let mut s = String::new();
    let mut line = |row: &[String; 4]| {
        let _ = writeln!(
            s,
            "{:<w0$}  {:>w1$}  {:>w2$}  {:>w3$}",
            row[0],
            row[1],
            row[2],
            row[3],
            w0 = width[0],
            w1 = width[1],
            w2 = width[2],
            w3 = width[3]
        );
    };
    line(&header);
    let rule = width.map(|w| "-".repeat(w));
    line(&rule);
    for row in &cells {
        line(row);
    }
    s
}

/// Wrap `text` at `width` columns (words kept whole), for the report's paragraphs.
pub fn paragraph(text: &str, width: usize) -> String {
    let mut s = String::new();
    let mut len = 0;
    for word in text.split_whitespace() {
        let n = word.chars().count();
        if len > 0 && len + 1 + n > width {
            s.push('\n');
            len = 0;
        } else if len > 0 {
            s.push(' ');
            len += 1;
        }
        s.push_str(word);
        len += n;
    }
    s.push('\n');
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_aligns_and_signs_the_difference() {
        let rows = [
            Row::new("a", Some(6.67), Ok(6.9622), "s"),
            Row::new("longer case", Some(0.3875), Ok(0.3875), ""),
            Row::new("c", Some(7.44), Err("pending".into()), "s"),
        ];
        let t = comparison_table(&rows);
        let lines: Vec<&str> = t.lines().collect();
        assert_eq!(lines.len(), 5);
        assert!(lines[2].contains("6.67 s") && lines[2].contains("6.9622 s"));
        assert!(lines[2].ends_with("+0.2922 s"));
        assert!(lines[3].ends_with("+0.0000"));
        assert!(lines[4].contains("pending") && lines[4].ends_with('-'));
        let widths: Vec<usize> = lines.iter().map(|l| l.chars().count()).collect();
        assert!(widths.iter().all(|&w| w == widths[0]), "{t}");
    }

    #[test]
    fn paragraph_wraps_at_width() {
        let p = paragraph("one two three four five six", 9);
        assert_eq!(p, "one two\nthree\nfour five\nsix\n");
    }

    #[test]
    fn render_underlines_titles() {
        let r = render(&[Section::new("Ab", "x")]);
        assert_eq!(r, "Ab\n==\nx\n\n");
    }
}
