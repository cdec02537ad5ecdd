//! A second reading of LaTeX written by [`super::text`] and [`super::math`], with its own
//! tokenizer: whether it holds a forbidden construct (the property the fuzz target and the
//! tests check).

use super::commands::{CONTROL_SYMBOLS, ENVIRONMENTS, Kind, command};
use super::unicode::{is_devanagari, text_passthrough};

/// What [`audit`] reads: the output of `text`, of `math`, or a whole page of the LaTeX
/// writer (whose structure adds headings, lists, tables, code and display math).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Context {
    /// The output of `text`.
    Text,
    /// The output of `math`.
    Math,
    /// A whole page of the LaTeX writer.
    Page,
}

/// The commands text may hold besides math: what [`text`] writes.
pub(super) const TEXT_COMMANDS: &[&str] =
    &["textbackslash", "textasciitilde", "textasciicircum", "dots"];

/// Commands whose one argument is raw: Devanagari (`\hindi`), a code point, a digit.
pub(super) const RAW_COMMANDS: &[&str] = &["hindi", "uchar", "circled"];

/// The page structure the LaTeX writer adds around text ([`Context::Page`]).
pub(super) const PAGE_COMMANDS: &[&str] = &[
    "chapter",
    "section",
    "subsection",
    "subsubsection",
    "emph",
    "textbf",
    "texttt",
    "item",
    "hline",
    "endhead",
    "ttfamily",
    "raggedright",
    "raggedleft",
    "centering",
    "arraybackslash",
    "linewidth",
    "medskip",
    "hrule",
    "small",
    "par",
    "allowbreak",
    "begingroup",
    "endgroup",
    "dimexpr",
    "tabcolsep",
    "relax",
    "kxfit",
];

/// The page's display-math commands (the preamble's `\kxdisplay{…}` and `\kxwide{…}{…}`),
/// whose first argument is math, read as math.
pub(super) const PAGE_DISPLAY_COMMANDS: &[&str] = &["kxdisplay", "kxwide"];

/// The environments of the page structure.
pub(super) const PAGE_ENVIRONMENTS: &[&str] = &[
    "itemize",
    "enumerate",
    "quote",
    "longtable",
    "flushleft",
    "center",
    "kxcode",
];

#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum Frame {
    /// `{…}` in text or math.
    Brace(bool),
    /// `$…$` in text.
    Dollar,
    /// `\[…\]` in a page.
    Display,
    /// The text argument of `\text{…}` in math.
    TextArgument,
}

/// Whether LaTeX written by `text`, `math` or the LaTeX writer holds a forbidden construct:
/// a command outside the allowlist (in math `COMMANDS`, in text only the escapes `text`
/// writes), an environment outside [`ENVIRONMENTS`], TeX's `^^`, an unescaped special in text
/// (`\ { } $ & # ^ _ % ~`, `&` and `~` but in a page's tables and code), `%` or `#` anywhere, a
/// control character, a brace or `$` unpaired, or `$$`. It reads the LaTeX with a tokenizer of
/// its own, not the writer's. The error names the first construct and its byte offset.
pub fn audit(latex: &str, context: Context) -> Result<(), String> {
    let page = context == Context::Page;
    let base_math = context == Context::Math;
    let mut frames: Vec<Frame> = Vec::new();
    let in_math = |frames: &[Frame]| match frames.last() {
        None => base_math,
        Some(Frame::Brace(m)) => *m,
        Some(Frame::Dollar | Frame::Display) => true,
        Some(Frame::TextArgument) => false,
    };
    let bad = |at: usize, what: &str| Err(format!("{what} at byte {at}"));
    let mut i = 0;
    while let Some(c) = latex[i..].chars().next() {
        let math = in_math(&frames);
        let next = i + c.len_utf8();
        match c {
            '\\' => {
                let rest = &latex[i + 1..];
                let len = rest.bytes().take_while(u8::is_ascii_alphabetic).count();
                if len == 0 {
                    let Some(s) = rest.chars().next() else {
                        return bad(i, "a `\\` at the end");
                    };
                    let ok = if math {
                        CONTROL_SYMBOLS.contains(&s)
                            || (s == ']' && frames.last() == Some(&Frame::Display))
                    } else {
                        "&%#_{}$".contains(s) || (page && (s == '\\' || s == '[' || s == ' '))
                    };
                    if !ok {
                        return bad(i, &format!("the control symbol `\\{s}`"));
                    }
                    match s {
                        '[' if !math => frames.push(Frame::Display),
                        // Allowed only on a `\\[` (see `ok`).
                        ']' if math => {
                            frames.pop();
                        }
                        _ => {}
                    }
                    i += 1 + s.len_utf8();
                    continue;
                }
                let name = &rest[..len];
                let end = i + 1 + len;
                if RAW_COMMANDS.contains(&name) {
                    // `\hindi{…}`: Devanagari and spaces; `\uchar{…}`: hex; `\circled{…}`: a digit.
                    let Some(arg) = latex[end..].strip_prefix('{') else {
                        return bad(i, &format!("`\\{name}` without its argument"));
                    };
                    let Some(close) = arg.find('}') else {
                        return bad(i, &format!("`\\{name}` not closed"));
                    };
                    let arg = &arg[..close];
                    let ok = match name {
                        "hindi" => arg.chars().all(|c| is_devanagari(c) || c == ' '),
                        "uchar" => !arg.is_empty() && arg.bytes().all(|b| b.is_ascii_hexdigit()),
                        _ => arg.len() == 1 && arg.bytes().all(|b| b.is_ascii_digit()),
                    };
                    if !ok || math {
                        return bad(i, &format!("`\\{name}{{{arg}}}`"));
                    }
                    i = end + 1 + close + 1;
                    continue;
                }
                if !math && page && PAGE_DISPLAY_COMMANDS.contains(&name) {
                    if !latex[end..].starts_with('{') {
                        return bad(i, &format!("`\\{name}` without its argument"));
                    }
                    frames.push(Frame::Brace(true));
                    i = end + 1;
                    continue;
                }
                if !math {
                    let structure = page && PAGE_COMMANDS.contains(&name);
                    let env = page && matches!(name, "begin" | "end");
                    if !(TEXT_COMMANDS.contains(&name) || structure || env) {
                        return bad(i, &format!("the command `\\{name}` in text"));
                    }
                    if env {
                        let arg = latex[end..]
                            .strip_prefix('{')
                            .and_then(|a| a.split_once('}'));
                        match arg {
                            Some((e, _)) if PAGE_ENVIRONMENTS.contains(&e) => {
                                i = end + 1 + e.len() + 1;
                                continue;
                            }
                            _ => {
                                return bad(i, &format!("`\\{name}` of an environment of no page"));
                            }
                        }
                    }
                    i = end;
                    continue;
                }
                match command(name) {
                    None => return bad(i, &format!("the command `\\{name}` in math")),
                    Some(Kind::Text) => {
                        if !latex[end..].starts_with('{') {
                            return bad(i, &format!("`\\{name}` without its braces"));
                        }
                        // `\operatorname`'s argument is set in math (letters, or `\text{…}`).
                        frames.push(if name == "operatorname" {
                            Frame::Brace(true)
                        } else {
                            Frame::TextArgument
                        });
                        i = end + 1;
                        continue;
                    }
                    Some(Kind::Begin | Kind::End) => {
                        let arg = latex[end..]
                            .strip_prefix('{')
                            .and_then(|a| a.split_once('}'));
                        match arg {
                            Some((e, _)) if ENVIRONMENTS.contains(&e) => {
                                i = end + 1 + e.len() + 1;
                                continue;
                            }
                            _ => {
                                return bad(
                                    i,
                                    &format!("`\\{name}` of an environment outside the list"),
                                );
                            }
                        }
                    }
                    Some(_) => i = end,
                }
                continue;
            }
            '{' => frames.push(Frame::Brace(math)),
            '}' => match frames.pop() {
                Some(Frame::Brace(_) | Frame::TextArgument) => {}
                _ => return bad(i, "a `}` closing no `{`"),
            },
            '$' => match frames.last() {
                Some(Frame::Dollar) => {
                    frames.pop();
                }
                // `$$` in text opens display math.
                _ if !math && latex[next..].starts_with('$') => return bad(i, "`$$`"),
                _ if !math => frames.push(Frame::Dollar),
                _ => return bad(i, "a `$` in math"),
            },
            '^' if latex[next..].starts_with('^') => return bad(i, "`^^`"),
            '%' | '#' => return bad(i, &format!("an unescaped `{c}`")),
            '^' | '_' if !math => return bad(i, &format!("an unescaped `{c}` in text")),
            '&' | '~' if !math && !page => return bad(i, &format!("an unescaped `{c}` in text")),
            c if c.is_ascii_control() && c != '\n' && c != '\t' => {
                return bad(i, &format!("the control character U+{:04X}", c as u32));
            }
            c if !c.is_ascii() && (math || !text_passthrough(c)) => {
                return bad(i, &format!("the character {c:?} as it is"));
            }
            _ => {}
        }
        i = next;
    }
    if frames.is_empty() {
        Ok(())
    } else {
        bad(latex.len(), "a group left open")
    }
}
