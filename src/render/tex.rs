//! The one way text and math reach LaTeX: everything the LaTeX writer ([`super::latex`]) and the
//! figures' labels ([`super::picture`]) write of a page goes through [`text`] or [`math`].
//!
//! Text is escaped: every TeX special (`\ { } $ & # ^ _ % ~`) is written as the character it
//! stands for, control characters are spaces, and the prose's Unicode is mapped (notation such
//! as ⁰T₄ or θ₁ as math, symbols by a table, Devanagari as `\hindi{…}`, anything else as
//! `\uchar{XXXX}`). No text can start a command, a comment, a parameter or TeX's `^^` notation.
//!
//! Math is read token by token and written only through an allowlist, [`COMMANDS`]: the commands
//! that the book's math uses (its problems, lessons, introduction and the program's own pages) and
//! their near kin, each one that pulldown-latex (the site's MathML) and pdflatex with amsmath and
//! amssymb both typeset, and the environments of [`ENVIRONMENTS`]. The argument of a text
//! command (`\text{…}`, `\textrm`, `\mbox`, `\operatorname`, …) is text, escaped as above. Braces,
//! `\left`…`\right` and `\begin`…`\end` must pair, `&` and `\\` stand only in an environment, a
//! `^` or `_` needs its argument. Anything else (`\input`, `\csname`, `\catcode`, a control
//! symbol outside the few allowed, `\` before a line break, `%`, `#`, `^^`, an unpaired brace) is
//! refused: [`math`] writes it neutralised (as visible text, or the brace escaped or closed) and
//! returns the first [`Refusal`], which the book's checks turn into a located error (exit 2) in
//! `check`, `solve` and `build` alike. Math that the checks accept is written as it is (its
//! Unicode mapped), so the program's own formulas print unchanged.
//!
//! [`audit`] reads LaTeX written this way with a separate tokenizer and says whether it holds a
//! forbidden construct (the property the fuzz target and the tests check).

use std::ops::Range;

mod audit;
mod commands;
mod unicode;

pub use audit::{Context, audit};
pub use commands::{COMMANDS, CONTROL_SYMBOLS, ENVIRONMENTS, EXPECTED, Kind, example};
use commands::{DELIMITER_CHARS, MAX_NAME, command};
use unicode::{
    greek, is_devanagari, math_symbol, notation, subscript, superscript, text_passthrough,
};

/// Why math was refused: where in the formula (bytes), what, and what to do.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Refusal {
    /// The bytes of the formula refused.
    pub at: Range<usize>,
    /// What is refused.
    pub message: String,
    /// What to do.
    pub hint: String,
}

/// Text as LaTeX, appended to `out`: specials escaped, control characters as spaces, the
/// prose's notation as math, symbols by the table, Devanagari as `\hindi{…}`, any other
/// character outside what pdflatex reads as `\uchar{XXXX}`.
pub fn text(out: &mut String, s: &str) {
    let chars: Vec<char> = s.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        // Prose notation: ⁰T₄, θ₁, Rᵀ, p′, x², a lone θ.
        if let Some((end, tex)) = notation(&chars, i) {
            push_math(out, &tex);
            i = end;
            continue;
        }
        if is_devanagari(c) {
            let mut j = i;
            while j < chars.len() && (is_devanagari(chars[j]) || chars[j] == ' ') {
                j += 1;
            }
            while j > i && chars[j - 1] == ' ' {
                j -= 1;
            }
            let run: String = chars[i..j].iter().collect();
            out.push_str(&format!("\\hindi{{{run}}}"));
            i = j;
            continue;
        }
        match c {
            '&' | '%' | '#' | '_' | '{' | '}' | '$' => {
                out.push('\\');
                out.push(c);
            }
            '\\' => out.push_str("\\textbackslash{}"),
            '~' => out.push_str("\\textasciitilde{}"),
            '^' => out.push_str("\\textasciicircum{}"),
            // OT1 has no glyphs for these: the math ones.
            '<' | '>' | '|' => push_math(out, &c.to_string()),
            '…' => out.push_str("\\dots{}"),
            '°' => push_math(out, "^{\\circ}"),
            '①'..='⑨' => {
                let n = c as u32 - '①' as u32 + 1;
                out.push_str(&format!("\\circled{{{n}}}"));
            }
            // A carriage return ends TeX's line (the rest of it is lost), a form feed is an
            // active character: every control character but the line break is a space.
            '\n' => out.push('\n'),
            c if c.is_ascii_control() => out.push(' '),
            c if c.is_ascii() || text_passthrough(c) => out.push(c),
            c => match math_symbol(c) {
                Some(m) => push_math(out, m),
                None => out.push_str(&format!("\\uchar{{{:04X}}}", c as u32)),
            },
        }
        i += 1;
    }
}

/// [`text`] as a string.
pub fn text_string(s: &str) -> String {
    let mut out = String::new();
    text(&mut out, s);
    out
}

/// A title as LaTeX: [`text`] on one line (a line break is a space, so that a title stays one
/// line in a comment or a heading).
pub fn line_string(s: &str) -> String {
    text_string(&s.replace('\n', " "))
}

/// Inline math after text: a formula that follows another directly joins it (`$a$$b$` would
/// open display math); an empty one is left out (`$$` would too).
pub(crate) fn push_math(out: &mut String, tex: &str) {
    if tex.is_empty() {
        return;
    }
    if out.ends_with('$') && !out.ends_with("\\$") {
        out.pop();
        // A command name before a letter needs a space.
        if out.ends_with(|c: char| c.is_ascii_alphabetic())
            && tex.starts_with(|c: char| c.is_ascii_alphabetic())
        {
            out.push(' ');
        }
    } else {
        out.push('$');
    }
    out.push_str(tex);
    out.push('$');
}

/// Math as LaTeX (the body of `$…$` or `\[…\]`), appended to `out` through the allowlist, with
/// its Unicode written as LaTeX (`θ₁` is `\theta_{1}`, `30°` is `30^{\circ}`, `−` is `-`). What
/// the allowlist refuses is written neutralised; the first refusal is returned.
pub fn math(out: &mut String, src: &str) -> Option<Refusal> {
    let mut w = MathWriter {
        src,
        start: out.len(),
        out,
        groups: Vec::new(),
        script: None,
        refusal: None,
    };
    w.run();
    w.refusal
}

/// [`math`] as a string (what is refused is neutralised).
pub fn math_string(src: &str) -> String {
    let mut out = String::with_capacity(src.len() + 8);
    let _ = math(&mut out, src);
    out
}

/// Whether math passes the allowlist: the first refusal, if not.
pub fn check_math(src: &str) -> Result<(), Refusal> {
    let mut out = String::with_capacity(src.len() + 8);
    match math(&mut out, src) {
        None => Ok(()),
        Some(r) => Err(r),
    }
}

/// A group that must be closed: by `}`, by `\right`, by `\end{…}`; with where it opened.
#[derive(Clone, Copy)]
enum Group {
    Brace(usize),
    Left(usize),
    Env(&'static str, usize),
}

struct MathWriter<'s, 'o> {
    src: &'s str,
    out: &'o mut String,
    /// Where this formula starts in `out`.
    start: usize,
    groups: Vec<Group>,
    /// A `^` or `_` waiting for its argument: where it is and which.
    script: Option<(usize, char)>,
    refusal: Option<Refusal>,
}

impl MathWriter<'_, '_> {
    fn refuse(&mut self, at: Range<usize>, message: String, hint: &str) {
        self.refusal.get_or_insert(Refusal {
            at,
            message,
            hint: hint.to_string(),
        });
    }

    /// An argument comes: a waiting script has it.
    fn argument(&mut self) {
        self.script = None;
    }

    /// What comes at `at` cannot be a script's argument: a waiting script gets an empty one.
    fn no_argument(&mut self, at: usize) {
        if let Some((pos, c)) = self.script.take() {
            if c == '^' && at == pos + 1 && self.src[at..].starts_with('^') {
                self.refuse(
                    pos..pos + 2,
                    "`^^` is TeX's hat notation, which reads the characters after it as another character (`^^5c` is a backslash)".to_string(),
                    "write a superscript in braces: x^{2}",
                );
            } else {
                let what = if c == '^' { "superscript" } else { "subscript" };
                self.refuse(
                    pos..pos + 1,
                    format!("the `{c}` has no {what}"),
                    "write its argument after it, in braces: x^{2}, x_{1}",
                );
            }
            self.out.push_str("{}");
        }
    }

    /// Whether the innermost open group is an environment (where `\\` belongs).
    fn in_environment(&self) -> bool {
        matches!(self.groups.last(), Some(Group::Env(..)))
    }

    /// Whether the innermost open group is an environment of columns (where `&` belongs).
    fn in_columns(&self) -> bool {
        matches!(self.groups.last(), Some(Group::Env(e, _)) if *e != "gathered")
    }

    fn run(&mut self) {
        let src = self.src;
        let mut i = 0;
        while let Some(c) = src[i..].chars().next() {
            let next = i + c.len_utf8();
            i = match c {
                ' ' | '\t' => {
                    self.out.push(c);
                    next
                }
                // A carriage return would end TeX's line: a space.
                '\r' => {
                    self.out.push(' ');
                    next
                }
                '\n' => {
                    // A blank line is a paragraph, which math cannot hold.
                    let tail = &self.out[self.start..];
                    let blank = tail
                        .rfind('\n')
                        .is_some_and(|k| tail[k + 1..].trim().is_empty());
                    if !blank {
                        self.out.push('\n');
                    }
                    next
                }
                '\\' => self.control(i),
                '{' => {
                    self.argument();
                    self.groups.push(Group::Brace(i));
                    self.out.push('{');
                    next
                }
                '}' => {
                    self.no_argument(i);
                    if let Some(Group::Brace(_)) = self.groups.last() {
                        self.groups.pop();
                        self.out.push('}');
                    } else {
                        self.refuse(
                            i..next,
                            "this `}` closes no `{`".to_string(),
                            "pair every `}` with a `{` before it (a brace shown is `\\}`)",
                        );
                        self.out.push_str("\\}");
                    }
                    next
                }
                '^' | '_' => {
                    self.no_argument(i);
                    self.out.push(c);
                    self.script = Some((i, c));
                    next
                }
                '&' => {
                    self.no_argument(i);
                    if self.in_columns() {
                        self.out.push('&');
                    } else {
                        self.refuse(
                            i..next,
                            "`&` separates columns only in a matrix or an aligned environment".to_string(),
                            "inside \\begin{bmatrix}…\\end{bmatrix} or \\begin{aligned}…\\end{aligned}; a sign & is `\\&`",
                        );
                        self.out.push_str("\\&");
                    }
                    next
                }
                '%' | '#' | '$' => {
                    let what = match c {
                        '%' => "`%` starts a TeX comment, which hides the rest of the line",
                        '#' => "`#` is TeX's parameter character",
                        _ => "`$` ends the formula inside it",
                    };
                    self.refuse(
                        i..next,
                        what.to_string(),
                        &format!("a sign {c} in a formula is written `\\{c}`"),
                    );
                    self.argument();
                    self.out.push('\\');
                    self.out.push(c);
                    next
                }
                c if c.is_ascii_control() => {
                    self.refuse(
                        i..next,
                        format!("a control character (U+{:04X}) in a formula", c as u32),
                        "remove it",
                    );
                    self.out.push(' ');
                    next
                }
                c if c.is_ascii() => {
                    self.argument();
                    self.out.push(c);
                    next
                }
                c => {
                    self.unicode(c, i);
                    self.unicode_end(i)
                }
            };
        }
        self.finish();
    }

    /// The end of a run of Unicode written by [`Self::unicode`] at `i` (scripts and
    /// Devanagari are read as runs).
    fn unicode_end(&self, i: usize) -> usize {
        let rest = &self.src[i..];
        let c = rest.chars().next().unwrap_or(' ');
        let same: fn(char) -> bool = if subscript(c).is_some() {
            |c| subscript(c).is_some()
        } else if superscript(c).is_some() {
            |c| superscript(c).is_some()
        } else if is_devanagari(c) {
            |c| is_devanagari(c) || c == ' '
        } else {
            return i + c.len_utf8();
        };
        let len: usize = rest
            .chars()
            .take_while(|&c| same(c))
            .map(char::len_utf8)
            .sum();
        // A Devanagari run ends at its last letter (its spaces after it are the formula's).
        let run = &rest[..len];
        i + if is_devanagari(c) {
            run.trim_end_matches(' ').len()
        } else {
            len
        }
    }

    /// A character outside ASCII at `i` (and the run it starts) as LaTeX.
    fn unicode(&mut self, c: char, i: usize) {
        let end = self.unicode_end(i);
        let run = &self.src[i..end];
        if subscript(c).is_some() || superscript(c).is_some() {
            self.no_argument(i);
            let (mark, map): (char, fn(char) -> Option<char>) = if subscript(c).is_some() {
                ('_', subscript)
            } else {
                ('^', superscript)
            };
            let digits: String = run.chars().filter_map(map).collect();
            self.out.push_str(&format!("{mark}{{{digits}}}"));
            return;
        }
        if let Some(m) = greek(c).or_else(|| math_symbol(c)) {
            if m.starts_with('^') {
                self.no_argument(i);
            } else {
                self.argument();
            }
            self.out.push_str(m);
            // A command name ends at a letter only with a space.
            if m.ends_with(|l: char| l.is_ascii_alphabetic())
                && self.src[end..].starts_with(|n: char| n.is_ascii_alphabetic())
            {
                self.out.push(' ');
            }
            return;
        }
        self.argument();
        if is_devanagari(c) {
            self.out.push_str(&format!("\\text{{\\hindi{{{run}}}}}"));
        } else {
            self.out
                .push_str(&format!("\\text{{\\uchar{{{:04X}}}}}", c as u32));
        }
    }

    /// A `\` at `i`: a command, a control symbol, or a refusal. Returns where it ends.
    fn control(&mut self, i: usize) -> usize {
        let src = self.src;
        let rest = &src[i + 1..];
        let len = rest.bytes().take_while(u8::is_ascii_alphabetic).count();
        if len == 0 {
            return self.control_symbol(i);
        }
        let name = &rest[..len];
        let end = i + 1 + len;
        let Some(kind) = command(name) else {
            if self.refusal.is_none() {
                // A typo of a command (one edit away) is named; `\input` is no typo of `\int`.
                let near = (COMMANDS.iter())
                    .filter(|(n, _)| n.len().abs_diff(name.len()) <= 1)
                    .map(|(n, _)| (strsim::osa_distance(name, n), *n))
                    .filter(|(d, _)| *d <= 1)
                    .min();
                let hint = match near {
                    Some((_, n)) => format!("did you mean `\\{n}`?"),
                    None => "the LaTeX output takes only the math commands listed in the guide (LaTeX); files, definitions and other TeX primitives are never written".to_string(),
                };
                self.refuse(
                    i..end,
                    format!("`\\{name}` is not a command of the book's math"),
                    &hint,
                );
            }
            self.argument();
            self.neutral(&src[i..end]);
            return end;
        };
        match kind {
            Kind::Symbol | Kind::Delimiter | Kind::Args(_) => {
                self.argument();
                self.out.push_str(&src[i..end]);
                end
            }
            Kind::Text => self.text_command(name, i, end),
            Kind::Left => {
                self.argument();
                self.out.push_str("\\left");
                self.groups.push(Group::Left(i));
                self.delimiter("left", i, end)
            }
            Kind::Right => {
                self.no_argument(i);
                if let Some(Group::Left(_)) = self.groups.last() {
                    self.groups.pop();
                    self.out.push_str("\\right");
                    self.delimiter("right", i, end)
                } else {
                    self.refuse(
                        i..end,
                        "this `\\right` closes no `\\left`".to_string(),
                        "pair it with a `\\left` before it, in the same group",
                    );
                    end
                }
            }
            Kind::Begin => self.begin(i, end),
            Kind::End => self.end(i, end),
        }
    }

    /// A `\` at `i` followed by no letter.
    fn control_symbol(&mut self, i: usize) -> usize {
        let Some(c) = self.src[i + 1..].chars().next() else {
            self.refuse(
                i..i + 1,
                "the formula ends in a `\\`".to_string(),
                "a backslash starts a command: remove it, or write \\backslash as text",
            );
            self.argument();
            self.neutral("\\");
            return i + 1;
        };
        let end = i + 1 + c.len_utf8();
        if c == '\\' {
            self.no_argument(i);
            if self.in_environment() {
                self.out.push_str("\\\\");
            } else {
                self.refuse(
                    i..end,
                    "`\\\\` starts a new row only in a matrix or an aligned environment"
                        .to_string(),
                    "inside \\begin{bmatrix}…\\end{bmatrix} or \\begin{aligned}…\\end{aligned}",
                );
                self.neutral("\\\\");
            }
            return end;
        }
        if CONTROL_SYMBOLS.contains(&c) {
            self.argument();
            self.out.push('\\');
            self.out.push(c);
            return end;
        }
        let message = match c {
            '\n' | '\r' => "a `\\` before a line break (TeX reads it as a command)".to_string(),
            c if c.is_control() => format!(
                "a `\\` before a control character (U+{:04X}): TeX reads it as a command",
                c as u32
            ),
            c => format!("`\\{c}` is not a command of the book's math"),
        };
        self.refuse(
            i..end,
            message,
            "the control symbols of the book's math are \\, \\: \\; \\! \\  \\{ \\} \\| \\_ \\& \\% \\# \\$ and \\\\ (a new row)",
        );
        self.argument();
        self.neutral("\\");
        // What follows the backslash is read as math again.
        i + 1
    }

    /// What was refused, as visible text: `\input` is printed, not read.
    fn neutral(&mut self, refused: &str) {
        self.out.push_str("\\text{");
        text(self.out, refused);
        self.out.push('}');
    }

    /// After `\left` or `\right` (ending at `end`): its delimiter. Returns where it ends.
    fn delimiter(&mut self, which: &str, i: usize, end: usize) -> usize {
        let src = self.src;
        let mut j = end;
        while src[j..].starts_with([' ', '\t', '\n']) {
            j += 1;
        }
        let rest = &src[j..];
        let found = if rest.starts_with(DELIMITER_CHARS) {
            Some(1)
        } else if rest.starts_with("\\{") || rest.starts_with("\\}") || rest.starts_with("\\|") {
            Some(2)
        } else if let Some(name) = rest.strip_prefix('\\') {
            let len = name.bytes().take_while(u8::is_ascii_alphabetic).count();
            (command(&name[..len]) == Some(Kind::Delimiter)).then_some(1 + len)
        } else {
            None
        };
        match found {
            Some(len) => {
                self.out.push_str(&src[end..j + len]);
                j + len
            }
            None => {
                self.refuse(
                    i..end,
                    format!("`\\{which}` needs a delimiter after it"),
                    "one of ( ) [ ] | . / \\{ \\} \\| \\langle \\rangle \\lvert \\rvert \\lfloor \\rfloor …",
                );
                self.out.push('.');
                end
            }
        }
    }

    /// `\name` (a text command, `\text`, `\mbox`, `\operatorname`, …) from `i` to `end`: its
    /// argument in braces, escaped as text.
    fn text_command(&mut self, name: &str, i: usize, end: usize) -> usize {
        self.argument();
        let src = self.src;
        let mut j = end;
        while src[j..].starts_with([' ', '\t', '\n']) {
            j += 1;
        }
        if !src[j..].starts_with('{') {
            self.refuse(
                i..end,
                format!("`\\{name}` takes its text in braces"),
                &format!("write \\{name}{{…}}"),
            );
            self.out.push_str(&format!("\\{name}{{}}"));
            return end;
        }
        // The argument: to the matching `}` (a `\` and the character after it are one).
        let open = j;
        let mut depth = 0usize;
        let mut k = open;
        let mut close = None;
        while let Some(c) = src[k..].chars().next() {
            match c {
                '\\' => {
                    // The command (its letters, or the one character after the `\`).
                    let letters = (src[k + 1..].bytes())
                        .take_while(u8::is_ascii_alphabetic)
                        .count();
                    let after = match letters {
                        0 => src[k + 1..].chars().next().map_or(0, char::len_utf8),
                        n => n,
                    };
                    let command = &src[k..k + 1 + after];
                    self.refuse(
                        k..k + 1 + after,
                        format!("`{command}` inside `\\{name}{{…}}`, whose argument is text: printed as written, never read as a command"),
                        &format!("close the \\{name}{{…}} before the command, or write the text without a backslash"),
                    );
                    k += 1 + after;
                    continue;
                }
                '{' => depth += 1,
                '}' => {
                    depth -= 1;
                    if depth == 0 {
                        close = Some(k);
                        break;
                    }
                }
                _ => {}
            }
            k += c.len_utf8();
        }
        let (inner, after) = match close {
            Some(k) => (&src[open + 1..k], k + 1),
            None => {
                self.refuse(
                    open..open + 1,
                    format!("the `{{` of `\\{name}` is not closed"),
                    "close it with `}`",
                );
                (&src[open + 1..], src.len())
            }
        };
        // A line break in the argument is a space (a blank line would end the paragraph).
        let mut escaped = String::new();
        text(&mut escaped, &inner.replace(['\n', '\r'], " "));
        let simple = |s: &str| s.bytes().all(|b| b.is_ascii_alphanumeric() || b == b' ');
        if name == "operatorname" && !simple(inner) {
            // Its argument is set in math: text that is not letters is \text inside it.
            self.out
                .push_str(&format!("\\operatorname{{\\text{{{escaped}}}}}"));
        } else {
            self.out.push_str(&format!("\\{name}{{{escaped}}}"));
        }
        after
    }

    /// The `{…}` after `\begin` or `\end` (ending at `end`), if it is one of at most
    /// [`MAX_NAME`] bytes (a longer one is not looked for, so that the formula is read once):
    /// its name and where its `}` ends.
    fn braced_name(&self, end: usize) -> Option<(&str, usize)> {
        let rest = self.src[end..].strip_prefix('{')?;
        let close = rest.bytes().take(MAX_NAME + 1).position(|b| b == b'}')?;
        Some((&rest[..close], end + 1 + close + 1))
    }

    /// The environment's name after `\begin` or `\end`, if it is one of [`ENVIRONMENTS`].
    fn environment_name(&self, end: usize) -> Option<(&'static str, usize)> {
        let (name, after) = self.braced_name(end)?;
        let name = ENVIRONMENTS.iter().find(|e| **e == name)?;
        Some((name, after))
    }

    /// What follows a refused `\begin` or `\end`: its `{…}` if it has one (it is printed).
    fn refused_name_end(&self, end: usize) -> usize {
        self.braced_name(end).map_or(end, |(_, after)| after)
    }

    fn begin(&mut self, i: usize, end: usize) -> usize {
        self.argument();
        match self.environment_name(end) {
            Some((name, after)) => {
                self.groups.push(Group::Env(name, i));
                self.out.push_str(&self.src[i..after]);
                after
            }
            None => {
                let after = self.refused_name_end(end);
                self.refuse(
                    i..after,
                    format!(
                        "`{}` is not an environment of the book's math",
                        &self.src[i..after]
                    ),
                    &format!("one of: {}", ENVIRONMENTS.join(", ")),
                );
                self.neutral(&self.src[i..after]);
                after
            }
        }
    }

    fn end(&mut self, i: usize, end: usize) -> usize {
        self.no_argument(i);
        match (self.environment_name(end), self.groups.last()) {
            (Some((name, after)), Some(Group::Env(open, _))) if name == *open => {
                self.groups.pop();
                self.out.push_str(&self.src[i..after]);
                after
            }
            _ => {
                let after = self.refused_name_end(end);
                self.refuse(
                    i..after,
                    format!(
                        "`{}` closes no `\\begin` of its environment",
                        &self.src[i..after]
                    ),
                    "pair each \\end{…} with the \\begin{…} of the same name, in the same group",
                );
                self.neutral(&self.src[i..after]);
                after
            }
        }
    }

    /// The end of the formula: a waiting script and every open group are closed.
    fn finish(&mut self) {
        let n = self.src.len();
        self.no_argument(n);
        while let Some(g) = self.groups.pop() {
            match g {
                Group::Brace(at) => {
                    self.refuse(
                        at..at + 1,
                        "this `{` is not closed".to_string(),
                        "close it with `}`",
                    );
                    self.out.push('}');
                }
                Group::Left(at) => {
                    self.refuse(
                        at..at + 5,
                        "this `\\left` has no `\\right`".to_string(),
                        "close it with \\right and a delimiter, in the same group",
                    );
                    self.out.push_str("\\right.");
                }
                Group::Env(name, at) => {
                    self.refuse(
                        at..at + 6,
                        format!("this `\\begin{{{name}}}` has no `\\end{{{name}}}`"),
                        &format!("close it with \\end{{{name}}}"),
                    );
                    self.out.push_str(&format!("\\end{{{name}}}"));
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prose_notation_is_math() {
        let cases = [
            (
                "the pose ⁰T₄ of the tool",
                "the pose ${}^{0}T_{4}$ of the tool",
            ),
            (
                "θ₁ and θ₂ = 30°",
                "$\\theta_{1}$ and $\\theta_{2}$ = 30$^{\\circ}$",
            ),
            ("Rᵀ and p′", "$R^{T}$ and $p'$"),
            ("a − b ≤ c", "a $-$ b $\\le$ c"),
            ("★ ① 50% & x_1", "$\\star$ \\circled{1} 50\\% \\& x\\_1"),
            (
                "⁰T₄ = ⁰T₁·¹T₂",
                "${}^{0}T_{4}$ = ${}^{0}T_{1}\\cdot{}^{1}T_{2}$",
            ),
            ("x² costs", "$x^{2}$ costs"),
            ("plain text — fine", "plain text — fine"),
            (
                "पहले वाला बाद में, the first",
                "\\hindi{पहले वाला बाद में}, the first",
            ),
            ("☃", "\\uchar{2603}"),
        ];
        for (src, want) in cases {
            let mut out = String::new();
            text(&mut out, src);
            assert_eq!(out, want, "{src}");
        }
    }

    #[test]
    fn math_unicode_is_latex() {
        assert_eq!(
            math_string("\\cos 30° = θ₁"),
            "\\cos 30^{\\circ} = \\theta_{1}"
        );
        assert_eq!(math_string("a − b"), "a - b");
        assert_eq!(math_string("θx"), "\\theta x");
        assert_eq!(math_string("x_{1}"), "x_{1}");
    }

    #[test]
    fn every_command_and_environment_typesets_as_mathml() {
        let mut samples: Vec<String> = COMMANDS.iter().map(|&(n, k)| example(n, k)).collect();
        for env in ENVIRONMENTS {
            let cells = if *env == "gathered" {
                "a \\\\ b"
            } else {
                "a & b \\\\ c & d"
            };
            samples.push(format!("\\begin{{{env}}} {cells} \\end{{{env}}}"));
        }
        for c in CONTROL_SYMBOLS.iter().filter(|&&c| c != '\\') {
            samples.push(format!("a \\{c} b"));
        }
        for s in &samples {
            assert_eq!(check_math(s), Ok(()), "{s}");
            assert_eq!(math_string(s), *s, "{s}");
            crate::render::html::latex_to_mathml(s, true)
                .unwrap_or_else(|e| panic!("pulldown-latex does not typeset {s}: {e}"));
        }
    }

    #[test]
    fn the_programs_math_is_written_as_it_is() {
        let cases = [
            "\\begin{bmatrix}\nc_{1} & -s_{1} \\\\\ns_{1} & c_{1}\n\\end{bmatrix}",
            "\\cos\\left(\\theta_{1}+\\theta_{2}\\right)",
            "\\theta_{1} = \\operatorname{atan2}(y, x)",
            "\\mathit{a\\_b}_{1} + \\mathit{Sh}_{x}(2)",
            "{}^{0}T_{4} = {}^{0}T_{1}\\thinspace {}^{1}T_{2}",
            "30^{\\circ} = 0.5236\\,\\mathrm{rad}",
            "R_z(\\text{yaw})\\thinspace R_x(\\text{(revolute)})",
            "\\lbrace 1 \\rbrace",
            "\\tfrac{1}{2} + \\dfrac{\\sqrt{a^{2}+b^{2}}}{2}",
            "\\begin{aligned} a &= 1 \\\\ b &= 2 \\end{aligned}",
            "\\left\\lvert x \\right\\rvert \\quad \\hat{x} \\cdot \\overrightarrow{OP}",
            "\\left\\{ x \\right. \\left[ y \\right] \\left\\langle z \\right\\rangle",
            "q_{4}-90^{\\circ} \\approx 1 \\equiv 2 \\pmod",
        ];
        for tex in &cases[..cases.len() - 1] {
            assert_eq!(check_math(tex), Ok(()), "{tex}");
            assert_eq!(math_string(tex), *tex);
        }
        // The last one holds a command outside the list.
        assert!(check_math(cases[cases.len() - 1]).is_err());
    }

    /// Each hostile formula: the part refused, and what the writer makes of it.
    #[test]
    fn hostile_math_is_refused_and_neutralised() {
        let cases: &[(&str, &str, &str)] = &[
            (
                "\\input{secret.txt}",
                "\\input",
                "\\text{\\textbackslash{}input}{secret.txt}",
            ),
            (
                "\\text{\\input{secret.txt}}",
                "\\input",
                "\\text{\\textbackslash{}input\\{secret.txt\\}}",
            ),
            (
                "\\operatorname{\\input{s}}",
                "\\input",
                "\\operatorname{\\text{\\textbackslash{}input\\{s\\}}}",
            ),
            (
                "\\mathrm{\\openout3=x}",
                "\\openout",
                "\\mathrm{\\text{\\textbackslash{}openout}3=x}",
            ),
            ("^^5cinput{s}", "^^", "^{}^5cinput{s}"),
            ("x^^{}", "^^", "x^{}^{}"),
            (
                "\\csname input\\endcsname{s}",
                "\\csname",
                "\\text{\\textbackslash{}csname} input\\text{\\textbackslash{}endcsname}{s}",
            ),
            (
                "a %}\n\\input{s}",
                "%",
                "a \\%\\}\n\\text{\\textbackslash{}input}{s}",
            ),
            ("a\\\ninput", "\\\n", "a\\text{\\textbackslash{}}\ninput"),
            (
                "\\def\\x{y}",
                "\\def",
                "\\text{\\textbackslash{}def}\\text{\\textbackslash{}x}{y}",
            ),
            (
                "\\catcode`\\^=12",
                "\\catcode",
                "\\text{\\textbackslash{}catcode}`\\text{\\textbackslash{}}^=12",
            ),
            ("#1", "#", "\\#1"),
            (
                "a}\\input{s}{",
                "}",
                "a\\}\\text{\\textbackslash{}input}{s}{}",
            ),
            (
                "\\begin{filecontents}x\\end{filecontents}",
                "\\begin{filecontents}",
                "\\text{\\textbackslash{}begin\\{filecontents\\}}x\\text{\\textbackslash{}end\\{filecontents\\}}",
            ),
            (
                "\\begin{bmatrix} a \\end{pmatrix}",
                "\\end{pmatrix}",
                "\\begin{bmatrix} a \\text{\\textbackslash{}end\\{pmatrix\\}}\\end{bmatrix}",
            ),
            (
                "a & b \\\\ c",
                "&",
                "a \\& b \\text{\\textbackslash{}\\textbackslash{}} c",
            ),
            ("\\left( x", "\\left", "\\left( x\\right."),
            ("x \\right)", "\\right", "x )"),
            (
                "\\left\\input x\\right)",
                "\\left",
                "\\left.\\text{\\textbackslash{}input} x\\right)",
            ),
            (
                "\\text\\input{s}",
                "\\text",
                "\\text{}\\text{\\textbackslash{}input}{s}",
            ),
            ("\\text{a", "{", "\\text{a}"),
            (
                "\\]\\input{s}\\[",
                "\\]",
                "\\text{\\textbackslash{}}]\\text{\\textbackslash{}input}{s}\\text{\\textbackslash{}}[",
            ),
            ("x^", "^", "x^{}"),
            ("x\\", "\\", "x\\text{\\textbackslash{}}"),
            ("a $ b", "$", "a \\$ b"),
            ("a\u{c}b", "\u{c}", "a b"),
            ("\\θ", "\\θ", "\\text{\\textbackslash{}}\\theta"),
            ("x^²", "^", "x^{}^{2}"),
        ];
        for (src, part, want) in cases {
            let r = check_math(src).expect_err(src);
            assert_eq!(&src[r.at.clone()], *part, "{src}: {}", r.message);
            let got = math_string(src);
            assert_eq!(got, *want, "{src}");
            audit(&got, Context::Math).unwrap_or_else(|e| panic!("{src} → {got}: {e}"));
        }
    }

    #[test]
    fn refusals_say_what_and_suggest() {
        let r = check_math("\\thetaa_1").unwrap_err();
        assert_eq!(r.message, "`\\thetaa` is not a command of the book's math");
        assert_eq!(r.hint, "did you mean `\\theta`?");
        let r = check_math("\\input{x}").unwrap_err();
        assert!(r.hint.contains("never written"), "{}", r.hint);
        let r = check_math("^^5c").unwrap_err();
        assert!(r.message.contains("hat notation"), "{}", r.message);
    }

    #[test]
    fn text_is_escaped() {
        let cases = [
            (
                "\\input{secret.txt}",
                "\\textbackslash{}input\\{secret.txt\\}",
            ),
            (
                "$\\input$ 50% #1 a_b ~ ^^5c & x",
                "\\$\\textbackslash{}input\\$ 50\\% \\#1 a\\_b \\textasciitilde{} \\textasciicircum{}\\textasciicircum{}5c \\& x",
            ),
            ("a\rb\u{c}c\u{7f}d\te\nf", "a b c d e\nf"),
        ];
        for (src, want) in cases {
            let got = text_string(src);
            assert_eq!(got, want, "{src}");
            audit(&got, Context::Text).unwrap();
        }
        assert_eq!(text_string(""), "");
        assert_eq!(line_string("a title\n\nsplit"), "a title  split");
        // The argument of a text command is text: accepted, and escaped as text.
        let src = "\\text{^^5c 50% #1 {a} ~}";
        assert_eq!(check_math(src), Ok(()));
        assert_eq!(
            math_string(src),
            "\\text{\\textasciicircum{}\\textasciicircum{}5c 50\\% \\#1 \\{a\\} \\textasciitilde{}}"
        );
        let mut out = "a".to_string();
        push_math(&mut out, "");
        assert_eq!(out, "a", "no empty formula ($$ would open display math)");
    }

    #[test]
    fn the_audit_finds_forbidden_constructs() {
        let cases = [
            ("\\input{x}", Context::Math),
            ("\\text{\\input}", Context::Math),
            ("x^^5c", Context::Math),
            ("a % b", Context::Math),
            ("#1", Context::Math),
            ("{a", Context::Math),
            ("a}", Context::Math),
            ("\\begin{tabular}", Context::Math),
            ("a $ b", Context::Math),
            ("θ", Context::Math),
            ("\\\n", Context::Math),
            ("a_b", Context::Text),
            ("a & b", Context::Text),
            ("a ~ b", Context::Text),
            ("\\section{x}", Context::Text),
            ("$$x$$", Context::Text),
            ("$x", Context::Text),
            ("\\hindi{x}", Context::Text),
            ("\\section{x} \\input{y}", Context::Page),
            ("\\begin{filecontents}", Context::Page),
            ("a\rb", Context::Page),
            ("\\kxdisplay{\\input{y}}", Context::Page),
            ("\\kxdisplay x", Context::Page),
            ("\\kxwide{x}{\\kxdisplay{\\openout}}", Context::Page),
            ("\\kxdisplay{x}", Context::Text),
        ];
        for (latex, context) in cases {
            assert!(audit(latex, context).is_err(), "{latex} ({context:?})");
        }
        for (latex, context) in [
            ("\\frac{a}{b} \\text{$\\theta$ \\& x}", Context::Math),
            (
                "x $\\theta_{1}$ \\hindi{पहले} \\uchar{2603} \\circled{1}",
                Context::Text,
            ),
            (
                "\\section{x}\n\\[\n\\begin{bmatrix} a & b \\end{bmatrix}\n\\]\na & b \\\\",
                Context::Page,
            ),
            (
                "\\kxwide{\nx = a + b\n}{\n\\kxdisplay{\nx = a\n}\n} \\kxfit{$x$}",
                Context::Page,
            ),
        ] {
            assert_eq!(audit(latex, context), Ok(()), "{latex}");
        }
    }

    #[test]
    fn the_guide_lists_the_allowlist() {
        let page = include_str!("../../guide/book/04-latex.md");
        let section = page
            .split("## TeX in the LaTeX output")
            .nth(1)
            .expect("the guide's section on the TeX allowlist");
        // The list: the section's items, from the first `- ` line to the end of the list.
        let list: String = section
            .lines()
            .skip_while(|l| !l.starts_with("- "))
            .take_while(|l| l.starts_with("- ") || l.starts_with("  "))
            .collect::<Vec<_>>()
            .join(" ");
        let mut listed: Vec<&str> = list
            .split(|c: char| c.is_whitespace() || c == '`')
            .filter_map(|w| w.strip_prefix('\\'))
            .filter(|w| !w.is_empty() && w.chars().all(|c| c.is_ascii_alphabetic()))
            .collect();
        let mut ours: Vec<&str> = COMMANDS.iter().map(|(n, _)| *n).collect();
        listed.sort_unstable();
        ours.sort_unstable();
        assert_eq!(
            listed, ours,
            "guide/book/04-latex.md lists the commands of tex::COMMANDS"
        );
        for env in ENVIRONMENTS {
            assert!(
                list.contains(&format!("{{{env}}}")),
                "guide/book/04-latex.md lists {env}"
            );
        }
        for c in CONTROL_SYMBOLS {
            assert!(
                list.contains(&format!("\\{c}")),
                "guide/book/04-latex.md lists \\{c}"
            );
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(2000))]

        /// Any formula, however hostile: the writer's output holds no forbidden construct;
        /// a formula the allowlist accepts is written as it is.
        #[test]
        fn any_math_is_written_safely(pieces in proptest::collection::vec(piece(), 0..24)) {
            let src: String = pieces.concat();
            let out = math_string(&src);
            if let Err(e) = audit(&out, Context::Math) {
                panic!("{src:?} → {out:?}: {e}");
            }
            // What the writer tidies: a carriage return (a space), a blank line (left out), and
            // the arguments of text commands (escaped).
            let lines: Vec<&str> = src.split('\n').collect();
            let blank = lines.len() > 2 && lines[1..lines.len() - 1].iter().any(|l| l.trim().is_empty());
            let text_command = src.contains("\\text") || src.contains("\\operatorname");
            let tidy = src.is_ascii() && !src.contains('\r') && !blank && !text_command;
            if tidy && check_math(&src).is_ok() {
                proptest::prop_assert_eq!(&out, &src);
            }
            let t = text_string(&src);
            if let Err(e) = audit(&t, Context::Text) {
                panic!("{src:?} → {t:?}: {e}");
            }
        }

        /// A page of Markdown made of the same pieces, with `$` between them.
        #[test]
        fn any_page_is_written_safely(pieces in proptest::collection::vec(piece(), 0..24)) {
            let md: String = pieces.join("$");
            if let Ok(out) = crate::render::latex::page(&md, &|_| None)
                && let Err(e) = audit(&out, Context::Page)
            {
                panic!("{md:?} → {out:?}: {e}");
            }
        }
    }

    /// Pieces of hostile TeX and of ordinary math.
    fn piece() -> impl proptest::strategy::Strategy<Value = String> {
        use proptest::prelude::*;
        let fixed: Vec<&'static str> = vec![
            "\\",
            "{",
            "}",
            "^",
            "^^",
            "_",
            "%",
            "$",
            "&",
            "#",
            "~",
            "\n",
            "\r",
            " ",
            "\t",
            "\\\\",
            "\\input",
            "\\csname",
            "\\endcsname",
            "\\def",
            "\\catcode",
            "\\openout",
            "\\write",
            "\\immediate",
            "\\expandafter",
            "\\text",
            "\\text{",
            "\\operatorname{",
            "\\mathrm{",
            "\\frac",
            "\\theta",
            "\\left(",
            "\\right)",
            "\\left",
            "\\right",
            "\\begin{bmatrix}",
            "\\end{bmatrix}",
            "\\begin{aligned}",
            "\\end{",
            "\\begin{",
            "\\{",
            "\\}",
            "\\,",
            "\\ ",
            "\\[",
            "\\]",
            "5c",
            "input",
            "x",
            "1",
            "θ",
            "²",
            "₁",
            "°",
            "−",
            "पहले",
            "☃",
            "\u{c}",
            "*",
            "**",
            "`",
            "|",
            "<",
            "[",
            "]",
            "(",
            ")",
            "'",
            "\\lvert",
            "\\\n",
            "\\θ",
        ];
        prop_oneof![
            4 => proptest::sample::select(fixed).prop_map(str::to_string),
            1 => "[ -~]{0,4}",
        ]
    }
}
