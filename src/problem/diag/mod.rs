//! Diagnostics that point at the input: the file, the line and column, the field, what was
//! expected and a hint. annotate-snippets renders them as a rustc-style snippet in plain text,
//! the line cut to [`MAX_SNIPPET`] columns around the mark, with control and invisible
//! characters made visible. [`schema`] turns the TOML and serde errors of a problem file into
//! such diagnostics; [`nearest`] finds the name a typo meant.

pub(crate) mod schema;

use std::fmt;
use std::ops::Range;

use annotate_snippets::{AnnotationKind, Group, Level, Origin, Renderer, Snippet};
use unicode_width::UnicodeWidthChar;

/// A located error in a problem file.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub struct Diagnostic {
    /// The file, as named to the user.
    pub file: String,
    /// 1-based line and column (in characters) and the length of the marked part; `None` when
    /// the error is about the file as a whole.
    pub at: Option<Location>,
    /// The field, as a path: `robot.links[3].alpha` (links counted from 1).
    pub field: Option<String>,
    /// What is wrong.
    pub message: String,
    /// What was expected, if there is something to say.
    pub expected: Option<String>,
    /// How to fix it, if there is a hint.
    pub hint: Option<String>,
    /// Further notes, each with its name (`problem`), shown before the hint.
    pub notes: Vec<(&'static str, String)>,
}

/// Where in a file: the line, the column and the width of the marked part, and the line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Location {
    /// The line, from 1.
    pub line: usize,
    /// The column, in characters, from 1.
    pub column: usize,
    /// The marked part's width, in characters.
    pub width: usize,
    /// The text of the line.
    pub source_line: String,
}

/// The text of a problem file, for locating byte offsets.
pub struct Source<'a> {
    pub(crate) file: &'a str,
    pub(crate) text: &'a str,
}

impl Source<'_> {
    /// The location of a byte range (clamped to the text).
    pub(crate) fn locate(&self, span: Range<usize>) -> Location {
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
    pub(crate) fn error(&self, span: Range<usize>, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            file: self.file.to_string(),
            at: Some(self.locate(span)),
            field: None,
            message: message.into(),
            expected: None,
            hint: None,
            notes: Vec::new(),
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
            notes: Vec::new(),
        }
    }

    /// A diagnostic about the command line or the run, not about a file (`--count 0`).
    pub fn general(message: impl Into<String>) -> Diagnostic {
        Diagnostic::file("", message)
    }

    /// A further note, shown as `= name: text` before the hint.
    pub(crate) fn note(mut self, name: &'static str, text: impl Into<String>) -> Self {
        self.notes.push((name, text.into()));
        self
    }

    pub(crate) fn field(mut self, field: impl Into<String>) -> Self {
        self.field = Some(field.into());
        self
    }

    /// What was expected.
    pub fn expected(mut self, e: impl Into<String>) -> Self {
        self.expected = Some(e.into());
        self
    }

    /// How to fix it.
    pub fn hint(mut self, h: impl Into<String>) -> Self {
        self.hint = Some(h.into());
        self
    }

    pub(crate) fn maybe_hint(mut self, h: Option<String>) -> Self {
        if h.is_some() {
            self.hint = h;
        }
        self
    }
}

/// The most columns of a source line a snippet shows; a longer line is cut around the marked
/// part, with `...` where it was cut.
pub(crate) const MAX_SNIPPET: usize = 200;
/// The most characters of a message, a field, an expectation or a hint shown.
pub(crate) const MAX_TEXT: usize = 400;
/// The most characters the carets mark: a longer part is marked from its start, so that the cut
/// line shows where it starts.
const MAX_MARK: usize = 60;

/// Characters that reorder or hide text: bidirectional controls, zero-width characters, line
/// and paragraph separators.
fn invisible(c: char) -> bool {
    matches!(c as u32, 0x200B..=0x200F | 0x2028..=0x202E | 0x2060..=0x2069 | 0xFEFF)
}

/// A character of a message as it is shown: control characters and [`invisible`] ones escaped
/// as `\u{1b}`; a tab stays.
fn shown(c: char) -> String {
    if (c.is_control() && c != '\t') || invisible(c) {
        format!("\\u{{{:x}}}", c as u32)
    } else {
        c.to_string()
    }
}

/// A text safe to print: escaped as [`shown`] and cut to `max` characters.
fn safe(text: &str, max: usize) -> String {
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

/// A source line as its snippet shows it, one character for one, so that the columns counted
/// in it are the file's: a control character as its picture (`␛`) or `�`, an [`invisible`] one
/// as `�`, and a character of no width (a combining mark) kept only right after one that takes
/// a column, so that a line cut to [`MAX_SNIPPET`] columns shows at most twice as many
/// characters.
fn source_line(line: &str) -> String {
    let mut out = String::with_capacity(line.len());
    let mut after_column = false;
    for c in line.chars() {
        let c = match c {
            '\t' => '\t',
            '\u{0}'..='\u{1f}' => char::from_u32(0x2400 + c as u32).unwrap_or('\u{fffd}'),
            '\u{7f}' => '\u{2421}',
            c if c.is_control() || invisible(c) => '\u{fffd}',
            c => c,
        };
        let c = if c != '\t' && c.width() == Some(0) && !after_column {
            '\u{fffd}'
        } else {
            c
        };
        after_column = c == '\t' || c.width() != Some(0);
        out.push(c);
    }
    out
}

/// The byte range of a shown line that the carets mark: the location's characters, at most
/// [`MAX_MARK`] of them.
fn mark(line: &str, at: &Location) -> Range<usize> {
    let byte = |chars: usize| {
        line.char_indices()
            .nth(chars)
            .map_or(line.len(), |(i, _)| i)
    };
    let start = at.column.saturating_sub(1);
    byte(start)..byte(start + at.width.min(MAX_MARK))
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let message = safe(&self.message, MAX_TEXT);
        let file = safe(&self.file, MAX_TEXT);
        let notes = [
            (Level::NOTE, "field", &self.field),
            (Level::NOTE, "expected", &self.expected),
            (Level::HELP, "hint", &self.hint),
        ]
        .map(|(level, name, text)| (level, name, text.as_deref().map(|t| safe(t, MAX_TEXT))));
        let line;
        let mut report = Group::with_title(Level::ERROR.primary_title(&message));
        let mut width = MAX_SNIPPET;
        match &self.at {
            Some(at) => {
                line = source_line(&at.source_line);
                let span = mark(&line, at);
                report = report.element(
                    Snippet::source(&line)
                        .line_start(at.line)
                        .path(&file)
                        .annotation(AnnotationKind::Primary.span(span)),
                );
                // The line's number and ` | ` stand before the line.
                width += at.line.to_string().len() + 3;
            }
            None if file.is_empty() => {}
            None => report = report.element(Origin::path(&file)),
        }
        let further: Vec<(&str, String)> = (self.notes.iter())
            .map(|(name, text)| (*name, safe(text, MAX_TEXT)))
            .collect();
        let [field, expected, hint] = &notes;
        for (level, name, text) in [field, expected] {
            if let Some(text) = text {
                report = report.element(level.clone().with_name(*name).message(text));
            }
        }
        for (name, text) in &further {
            report = report.element(Level::NOTE.with_name(*name).message(text));
        }
        let (level, name, text) = hint;
        if let Some(text) = text {
            report = report.element(level.clone().with_name(*name).message(text));
        }
        let renderer = Renderer::plain().term_width(width);
        writeln!(f, "{}", renderer.render(&[report]))
    }
}

/// The closest of `names` to `word` by edit distance (Levenshtein, in characters), if it is
/// close: at most a third of the name's length in bytes, and at least 2; of two as close, the
/// one that sorts first. For the hint "did you mean `…`?".
pub(crate) fn nearest<'a>(word: &str, names: &[&'a str]) -> Option<&'a str> {
    names
        .iter()
        // Optimal string alignment: a swap of two neighbours is one edit (`xzy` is `xyz`).
        .map(|n| (strsim::osa_distance(word, n), *n))
        .filter(|(d, n)| *d <= (n.len() / 3).max(2))
        .min()
        .map(|(_, n)| n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_names_are_close_ones() {
        // The kinds' names: `crate::kinds`' test of the `kind` key.
        let links = ["joint", "a", "alpha", "d", "theta"];
        // (word, names, the suggestion)
        let cases: &[(&str, &[&str], Option<&str>)] = &[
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
        assert_eq!(
            d.to_string(),
            "error: no unit\n --> x.toml:2:10\n  |\n2 | alpha = \"90\"\n  |          ^^\n  |\n  \
             = field: robot.links[3].alpha\n  = hint: write `90deg`\n"
        );
        let whole = Diagnostic::file("x.toml", "the file is empty").expected("a problem");
        assert_eq!(
            whole.to_string(),
            "error: the file is empty\n--> x.toml\n = expected: a problem\n"
        );
    }

    /// A diagnostic on a one-line file, at `column` (in characters) and `width` long.
    fn shown_at(line: &str, column: usize, width: usize) -> String {
        Diagnostic {
            file: "x.toml".into(),
            at: Some(Location {
                line: 1,
                column,
                width,
                source_line: line.into(),
            }),
            field: Some("f".into()),
            message: "m\u{1b}".into(),
            notes: Vec::new(),
            expected: Some("e".into()),
            hint: Some("h".into()),
        }
        .to_string()
    }

    #[test]
    fn snippets_are_short_and_safe() {
        let long = format!("a = \"{}%\"", "L1+".repeat(1700));
        let marks = format!("t = \"a{}\" b", "\u{301}".repeat(5000));
        let wide = format!("t = \"{}\" = 1", "日".repeat(1000));
        // (line, column of the mark, its width) => (the line shown, or how it starts and ends;
        // the character above the first caret; how many carets)
        type Case<'a> = (
            &'a str,
            usize,
            usize,
            (&'a str, &'a str),
            Option<char>,
            usize,
        );
        let cases: Vec<Case> = vec![
            ("x = 1", 5, 1, ("x = 1", ""), Some('1'), 1),
            ("", 1, 1, ("", ""), None, 1),
            (
                "a = \"L1 + \u{1b}[31mred\"",
                11,
                1,
                ("a = \"L1 + \u{241b}[31mred\"", ""),
                Some('\u{241b}'),
                1,
            ),
            (
                "t = \"\u{202e}a\u{200b}c\u{85}\"",
                6,
                3,
                ("t = \"\u{fffd}a\u{fffd}c\u{fffd}\"", ""),
                Some('\u{fffd}'),
                3,
            ),
            (
                "\tx = \"a\tb\"",
                9,
                1,
                ("    x = \"a    b\"", ""),
                Some('b'),
                1,
            ),
            (&long, 5106, 1, ("...", "%\""), Some('%'), 1),
            (&long, 1, 1, ("a = \"L1", "..."), Some('a'), 1),
            (&long, 6, 5100, ("a = \"L1", "..."), Some('L'), MAX_MARK),
            (&marks, 5009, 1, ("...", "\" b"), Some('b'), 1),
            (&wide, 1008, 1, ("...", "\" = 1"), Some('='), 1),
        ];
        for (line, column, width, (starts, ends), above, carets) in cases {
            let shown = shown_at(line, column, width);
            let lines: Vec<&str> = shown.lines().collect();
            assert_eq!(lines[0], "error: m\\u{1b}", "{shown}");
            assert_eq!(lines[1], format!(" --> x.toml:1:{column}"), "{shown}");
            let tail = ["  |", "  = field: f", "  = expected: e", "  = hint: h"];
            assert_eq!(lines[lines.len() - 4..], tail, "{shown}");
            assert!(
                !shown.chars().any(|c| c.is_control() && c != '\n'),
                "{shown:?}"
            );
            let text = lines[3].strip_prefix("1 |").unwrap();
            let text = text.strip_prefix(' ').unwrap_or(text);
            if ends.is_empty() {
                assert_eq!(text, starts, "{shown}");
            } else {
                assert!(text.starts_with(starts) && text.ends_with(ends), "{shown}");
            }
            let columns = |s: &str| s.chars().map(|c| c.width().unwrap_or(1)).sum::<usize>();
            assert!(
                columns(text) <= MAX_SNIPPET,
                "{} columns: {text}",
                columns(text)
            );
            assert!(text.chars().count() <= 2 * MAX_SNIPPET, "{text}");
            // The carets stand under the marked character, in columns.
            let caret = lines[4].strip_prefix("  | ").unwrap();
            let lead = caret.find('^').unwrap();
            assert_eq!(caret[lead..].trim_end(), "^".repeat(carets), "{shown}");
            let mut at = 0;
            let under = text.chars().find(|c| {
                at += c.width().unwrap_or(1);
                at > lead
            });
            assert_eq!(under, above, "{shown}");
        }
        assert_eq!(safe("a\u{7}b", 10), "a\\u{7}b");
        assert_eq!(safe(&"x".repeat(50), 10), format!("{}…", "x".repeat(10)));
    }
}
