//! Diagnostics that point at the input: the file, the line and column, the field, what was
//! expected and a hint, printed as a rustc-style snippet, cut to [`MAX_SNIPPET`] characters
//! around the mark and with control characters escaped.
//!
//! The snippet is rendered here rather than by annotate-snippets or codespan-reporting: both
//! label the lines under a snippet by level (`= note:`, `= help:`), so `= field:` and
//! `= expected:` would become notes, and the code they would replace is a few dozen lines.

pub mod schema;

use std::fmt;
use std::ops::Range;

pub use schema::{deserialize, toml_error};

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

/// The most characters of a source line a snippet shows; a longer line is cut around the
/// marked part, with `…` where it was cut.
pub const MAX_SNIPPET: usize = 200;
/// The most characters of a message, a field, an expectation or a hint shown.
pub const MAX_TEXT: usize = 400;
/// How much of the line before the marked part a cut snippet keeps.
const CONTEXT_BEFORE: usize = 60;

/// A character as it is shown: control characters, and the invisible ones that reorder or hide
/// text (bidirectional controls, zero-width characters), escaped as `\u{1b}`; a tab stays.
fn shown(c: char) -> String {
    let invisible =
        matches!(c as u32, 0x200B..=0x200F | 0x202A..=0x202E | 0x2060..=0x2069 | 0xFEFF);
    if (c.is_control() && c != '\t') || invisible {
        format!("\\u{{{:x}}}", c as u32)
    } else {
        c.to_string()
    }
}

/// A text safe to print: escaped as [`shown`] and cut to `max` characters.
pub fn safe(text: &str, max: usize) -> String {
    let mut out = String::new();
    let mut n = 0;
    for c in text.chars() {
        let piece = shown(c);
        let len = piece.chars().count();
        if n + len > max {
            out.push('…');
            break;
        }
        n += len;
        out.push_str(&piece);
    }
    out
}

/// A source line for a snippet: escaped, cut to [`MAX_SNIPPET`] characters around the marked
/// part; with the text before the mark (for the caret's lead) and the mark's shown width.
fn snippet(line: &str, column: usize, width: usize) -> (String, String, usize) {
    let pieces: Vec<String> = line.chars().map(shown).collect();
    let len =
        |r: std::ops::Range<usize>| -> usize { pieces[r].iter().map(|p| p.chars().count()).sum() };
    let k = (column - 1).min(pieces.len());
    // Keep some context before the mark, then fill the rest of the budget after it, then
    // before it again if the line ends first.
    let mut a = k;
    while a > 0 && len(a - 1..k) <= CONTEXT_BEFORE {
        a -= 1;
    }
    let mut b = k;
    while b < pieces.len() && len(a..b + 1) <= MAX_SNIPPET {
        b += 1;
    }
    while a > 0 && len(a - 1..b) <= MAX_SNIPPET {
        a -= 1;
    }
    let (head, tail) = (
        if a > 0 { "…" } else { "" },
        if b < pieces.len() { "…" } else { "" },
    );
    let text = format!("{head}{}{tail}", pieces[a..b].concat());
    // The caret lines up under the mark: a space a shown character (`…` is one), tabs kept.
    let mut lead = " ".repeat(head.chars().count());
    for p in &pieces[a..k] {
        if p == "\t" {
            lead.push('\t');
        } else {
            lead.push_str(&" ".repeat(p.chars().count()));
        }
    }
    let mark = len(k..(k + width).min(b)).max(1);
    (text, lead, mark)
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "error: {}", safe(&self.message, MAX_TEXT))?;
        let file = safe(&self.file, MAX_TEXT);
        let notes = [
            ("field", &self.field),
            ("expected", &self.expected),
            ("hint", &self.hint),
        ];
        match &self.at {
            Some(at) => {
                let n = at.line.to_string();
                let pad = " ".repeat(n.len());
                writeln!(f, "{pad}--> {file}:{}:{}", at.line, at.column)?;
                writeln!(f, "{pad} |")?;
                let (text, lead, mark) = snippet(&at.source_line, at.column, at.width);
                writeln!(f, "{n} | {text}")?;
                writeln!(f, "{pad} | {lead}{}", "^".repeat(mark))?;
                for (label, v) in notes {
                    if let Some(v) = v {
                        writeln!(f, "{pad} = {label}: {}", safe(v, MAX_TEXT))?;
                    }
                }
            }
            None => {
                writeln!(f, "  --> {file}")?;
                for (label, v) in notes {
                    if let Some(v) = v {
                        writeln!(f, "   = {label}: {}", safe(v, MAX_TEXT))?;
                    }
                }
            }
        }
        Ok(())
    }
}

/// The closest of `names` to `word` by edit distance (Levenshtein, in characters), if it is
/// close: at most a third of the name's length in bytes, and at least 2; of two as close, the
/// one that sorts first. For the hint "did you mean `…`?".
pub fn nearest<'a>(word: &str, names: &[&'a str]) -> Option<&'a str> {
    names
        .iter()
        .map(|n| (strsim::levenshtein(word, n), *n))
        .filter(|(d, n)| *d <= (n.len() / 3).max(2))
        .min()
        .map(|(_, n)| n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_names_are_close_ones() {
        let kinds = &[
            "dh-forward",
            "ik-planar",
            "ik-scara",
            "jacobian",
            "matrix-product",
            "transform-2d",
            "frames-3d",
            "rotation-sequence",
        ];
        let links = ["joint", "a", "alpha", "d", "theta"];
        // (word, names, the suggestion)
        let cases: &[(&str, &[&str], Option<&str>)] = &[
            ("dh-forwards", kinds, Some("dh-forward")),
            ("dhforward", kinds, Some("dh-forward")),
            ("ik_scara", kinds, Some("ik-scara")),
            ("Jacobian", kinds, Some("jacobian")),
            ("transform-2d-ops", kinds, Some("transform-2d")),
            ("rotation", kinds, None),
            ("", kinds, None),
            ("thetta", &links, Some("theta")),
            ("jiont", &links, Some("joint")),
            ("xd", &links, Some("d")),
            ("delta", &links, None),
            ("craig", &["standard", "modified"], None),
            ("fxd", &["revolute", "prismatic", "fixed"], Some("fixed")),
            ("rotary", &["revolute", "prismatic", "fixed"], None),
            // Of two as close, the one that sorts first; distances count characters.
            ("ac", &["ba", "ab", "aa", "cc"], Some("aa")),
            ("θ", &["θ2", "a", "ae"], Some("a")),
            ("θ1", &["θ2", "ae"], Some("θ2")),
        ];
        for (word, names, want) in cases {
            assert_eq!(nearest(word, names), *want, "{word}");
        }
    }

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

    #[test]
    fn snippets_are_short_and_safe() {
        // (line, column of the mark, its width) => (the shown line, the caret line)
        let long = format!("a = \"{}%\"", "L1+".repeat(1700));
        let cases: Vec<(String, usize, usize, String, String)> = vec![
            ("x = 1".into(), 5, 1, "x = 1".into(), "    ^".into()),
            (
                "a = \"L1 + \u{1b}[31mred\"".into(),
                11,
                1,
                "a = \"L1 + \\u{1b}[31mred\"".into(),
                format!("{}^^^^^^", " ".repeat(10)),
            ),
            (
                "t = \"\u{202e}abc\"".into(),
                6,
                1,
                "t = \"\\u{202e}abc\"".into(),
                format!("{}^^^^^^^^", " ".repeat(5)),
            ),
            (
                long.clone(),
                5106,
                1,
                format!("…{}", &long[long.len() - MAX_SNIPPET..]),
                format!("{}^", " ".repeat(1 + MAX_SNIPPET - 2)),
            ),
            (
                long.clone(),
                1,
                1,
                format!("{}…", &long[..MAX_SNIPPET]),
                "^".into(),
            ),
        ];
        for (line, column, width, text, caret) in cases {
            let (t, lead, mark) = snippet(&line, column, width);
            assert!(t.chars().count() <= MAX_SNIPPET + 2, "{t}");
            assert_eq!(t, text);
            assert_eq!(format!("{lead}{}", "^".repeat(mark)), caret, "{text}");
            assert!(!t.chars().any(|c| c.is_control()), "{t:?}");
        }
        assert_eq!(safe("a\u{7}b", 10), "a\\u{7}b");
        assert_eq!(safe(&"x".repeat(50), 10), format!("{}…", "x".repeat(10)));
    }
}
