//! Diagnostics that point at the input: the file, the line and column, the field, what was
//! expected and a hint, printed as a rustc-style snippet.

use std::fmt;
use std::ops::Range;

/// A located error in a problem file.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub struct Diagnostic {
    pub file: String,
    /// 1-based line and column (in characters) and the length of the marked part; `None` when
    /// the error is about the file as a whole.
    pub at: Option<Location>,
    /// The field, as a path: `robot.links[3].alpha` (links counted from 1).
    pub field: Option<String>,
    pub message: String,
    pub expected: Option<String>,
    pub hint: Option<String>,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Location {
    pub line: usize,
    pub column: usize,
    pub width: usize,
    pub source_line: String,
}

/// The text of a problem file, for locating byte offsets.
pub struct Source<'a> {
    pub file: &'a str,
    pub text: &'a str,
}

impl Source<'_> {
    /// The location of a byte range (clamped to the text).
    pub fn locate(&self, span: Range<usize>) -> Location {
        let start = floor_char(self.text, span.start.min(self.text.len()));
        let end = floor_char(self.text, span.end.clamp(start, self.text.len()));
        let line_start = self.text[..start].rfind('\n').map_or(0, |i| i + 1);
        let line_end = self.text[start..]
            .find('\n')
            .map_or(self.text.len(), |i| start + i);
        let line = self.text[..start].matches('\n').count() + 1;
        let column = self.text[line_start..start].chars().count() + 1;
        let width = self.text[start..end.min(line_end).max(start)]
            .chars()
            .count()
            .max(1);
        Location {
            line,
            column,
            width,
            source_line: self.text[line_start..line_end]
                .trim_end_matches('\r')
                .to_string(),
        }
    }

    /// A diagnostic at a byte range.
    pub fn error(&self, span: Range<usize>, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            file: self.file.to_string(),
            at: Some(self.locate(span)),
            field: None,
            message: message.into(),
            expected: None,
            hint: None,
        }
    }
}

fn floor_char(s: &str, mut i: usize) -> usize {
    while i > 0 && !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

impl Diagnostic {
    /// A diagnostic about a whole file (unreadable, empty, not UTF-8 at a known line).
    pub fn file(file: &str, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            file: file.to_string(),
            at: None,
            field: None,
            message: message.into(),
            expected: None,
            hint: None,
        }
    }

    pub fn field(mut self, field: impl Into<String>) -> Self {
        self.field = Some(field.into());
        self
    }

    pub fn expected(mut self, e: impl Into<String>) -> Self {
        self.expected = Some(e.into());
        self
    }

    pub fn hint(mut self, h: impl Into<String>) -> Self {
        self.hint = Some(h.into());
        self
    }

    pub fn maybe_hint(mut self, h: Option<String>) -> Self {
        if h.is_some() {
            self.hint = h;
        }
        self
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "error: {}", self.message)?;
        match &self.at {
            Some(at) => {
                let n = at.line.to_string();
                let pad = " ".repeat(n.len());
                writeln!(f, "{pad}--> {}:{}:{}", self.file, at.line, at.column)?;
                writeln!(f, "{pad} |")?;
                writeln!(f, "{n} | {}", at.source_line)?;
                let lead: String = at
                    .source_line
                    .chars()
                    .take(at.column - 1)
                    .map(|c| if c == '\t' { '\t' } else { ' ' })
                    .collect();
                writeln!(f, "{pad} | {lead}{}", "^".repeat(at.width))?;
                for (label, v) in [
                    ("field", &self.field),
                    ("expected", &self.expected),
                    ("hint", &self.hint),
                ] {
                    if let Some(v) = v {
                        writeln!(f, "{pad} = {label}: {v}")?;
                    }
                }
            }
            None => {
                writeln!(f, "  --> {}", self.file)?;
                for (label, v) in [
                    ("field", &self.field),
                    ("expected", &self.expected),
                    ("hint", &self.hint),
                ] {
                    if let Some(v) = v {
                        writeln!(f, "   = {label}: {v}")?;
                    }
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locates_lines_and_columns() {
        let src = Source {
            file: "x.toml",
            text: "a = 1\nalpha = \"90\"\n",
        };
        let at = src.locate(15..17);
        assert_eq!((at.line, at.column, at.width), (2, 10, 2));
        assert_eq!(at.source_line, "alpha = \"90\"");
        let d = src
            .error(15..17, "no unit")
            .field("robot.links[3].alpha")
            .hint("write `90deg`");
        let shown = d.to_string();
        assert!(shown.contains("--> x.toml:2:10"), "{shown}");
        assert!(
            shown.contains("2 | alpha = \"90\"\n  |          ^^"),
            "{shown}"
        );
    }
}
