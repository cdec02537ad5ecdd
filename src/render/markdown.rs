//! A solution as a Markdown page that reads well on a code host: `$…$` and `$$…$$` math,
//! tables, a legend list. Rendering knows nothing of problem kinds.

use askama::Template;

use crate::solution::{Block, Cell, Lang, Solution};

/// The page template's view: every block already written as Markdown.
#[derive(Template)]
#[template(path = "page.md", escape = "none")]
struct PageView<'a> {
    title: &'a str,
    statement: Option<&'a str>,
    steps: Vec<StepView>,
}

struct StepView {
    heading: String,
    blocks: Vec<String>,
}

/// A page for standard output, where no file is written beside it: every image whose link is a
/// file of the page's folder (its figures: `3d.svg`, a lesson's `common-normal.svg`) becomes a
/// line that says what the figure shows and how to get it (`solve FILE -o PAGE.md` writes it),
/// so the page links nothing that does not exist. Links with a scheme (`https:`) or to a page
/// (`.md`) are kept.
pub fn without_figure_files(md: &str, lang: Lang) -> String {
    use pulldown_cmark::{Event, Options, Parser, Tag};
    let mut out = String::with_capacity(md.len());
    let mut last = 0;
    let parser = Parser::new_ext(md, Options::all()).into_offset_iter();
    for (event, range) in parser {
        let Event::Start(Tag::Image { dest_url, .. }) = event else {
            continue;
        };
        let url = dest_url.to_string();
        if url.contains(':') || url.starts_with('/') || url.starts_with('#') || range.start < last {
            continue;
        }
        let whole = &md[range.clone()];
        // `![ALT](URL)`: the alt text as its author wrote it, Markdown kept.
        let alt = whole
            .strip_prefix("![")
            .and_then(|w| w.rfind("](").map(|i| &w[..i]))
            .unwrap_or("");
        out.push_str(&md[last..range.start]);
        out.push_str(
            &crate::solution::Words::new(crate::solution::Msg::SolveFigureNotWritten)
                .with("file", url)
                .with("alt", alt)
                .say(lang),
        );
        last = range.end;
    }
    out.push_str(&md[last..]);
    out
}

/// The Markdown page of a solution.
pub fn markdown(s: &Solution, lang: Lang) -> String {
    let title = md_text(&s.title);
    let view = PageView {
        title: &title,
        statement: s.statement.as_deref().map(str::trim),
        steps: s
            .steps
            .iter()
            .map(|st| StepView {
                heading: st.heading.say(lang),
                blocks: st.blocks.iter().map(|b| block(b, lang)).collect(),
            })
            .collect(),
    };
    let mut out = view.render().expect("the page template renders");
    // One blank line between blocks, one newline at the end.
    while out.contains("\n\n\n") {
        out = out.replace("\n\n\n", "\n\n");
    }
    format!("{}\n", out.trim())
}

/// Plain text in Markdown: every character that could start markup is escaped (titles in a
/// page's heading, in `SUMMARY.md` and in the contents).
pub(crate) fn md_text(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        // A line break would end the heading or the list item.
        if c.is_control() {
            out.push(' ');
            continue;
        }
        if matches!(
            c,
            '\\' | '`' | '*' | '_' | '[' | ']' | '<' | '>' | '|' | '~' | '$' | '&' | '#'
        ) {
            out.push('\\');
        }
        out.push(c);
    }
    out
}

/// Environments whose rows end in `\\`.
const ROW_ENVIRONMENTS: [&str; 7] = [
    "bmatrix", "pmatrix", "vmatrix", "matrix", "aligned", "cases", "gathered",
];

/// Display math laid out one row a line, the way a code host's renderer reads it safely:
/// `\begin{bmatrix}` (and the other row environments) ends its line, every `\\` ends its line,
/// `\end{…}` begins its line. Only spaces at the breaks change; the formula is the same.
pub(crate) fn one_row_a_line(tex: &str) -> String {
    let mut out = String::with_capacity(tex.len() + 16);
    let mut rest = tex;
    let break_line = |out: &mut String| {
        let kept = out.trim_end_matches([' ', '\t']).len();
        out.truncate(kept);
        if !out.is_empty() && !out.ends_with('\n') {
            out.push('\n');
        }
    };
    while let Some(c) = rest.chars().next() {
        if let Some(after) = rest.strip_prefix("\\\\") {
            out.push_str("\\\\");
            rest = after.trim_start_matches([' ', '\t']);
            if !rest.is_empty() && !rest.starts_with('\n') {
                out.push('\n');
            }
        } else if let Some(env) = environment(rest, "\\begin{") {
            let token = format!("\\begin{{{env}}}");
            out.push_str(&token);
            rest = rest[token.len()..].trim_start_matches([' ', '\t']);
            if !rest.starts_with('\n') {
                out.push('\n');
            }
        } else if let Some(env) = environment(rest, "\\end{") {
            let token = format!("\\end{{{env}}}");
            break_line(&mut out);
            out.push_str(&token);
            rest = &rest[token.len()..];
        } else if c == '\\' {
            // Any other command (`\{`, `\,`, `\alpha`): its next character is never a break.
            let len = rest[1..].chars().next().map_or(0, char::len_utf8) + 1;
            out.push_str(&rest[..len]);
            rest = &rest[len..];
        } else {
            out.push(c);
            rest = &rest[c.len_utf8()..];
        }
    }
    out
}

/// The row environment `rest` opens with `prefix` (`\begin{` or `\end{`), if any.
fn environment<'a>(rest: &'a str, prefix: &str) -> Option<&'a str> {
    let name = rest.strip_prefix(prefix)?;
    ROW_ENVIRONMENTS
        .into_iter()
        .find(|env| name.strip_prefix(env).is_some_and(|t| t.starts_with('}')))
        .map(|env| &name[..env.len()])
}

fn cell(c: &Cell, lang: Lang) -> String {
    match c {
        Cell::Words(w) => w.say(lang),
        Cell::Math(m) => format!("${m}$"),
    }
}

pub(crate) fn block(b: &Block, lang: Lang) -> String {
    match b {
        Block::Text(w) => w.say(lang),
        Block::Math(m) => format!("$$\n{}\n$$", one_row_a_line(m)),
        Block::MathWords { tex, words } => {
            let tex = crate::solution::math_words(tex, words, lang);
            format!("$$\n{}\n$$", one_row_a_line(&tex))
        }
        Block::Table { head, rows } => {
            let mut out = String::new();
            let line = |cells: Vec<String>| format!("| {} |\n", cells.join(" | "));
            out.push_str(&line(head.iter().map(|c| cell(c, lang)).collect()));
            out.push_str(&line(head.iter().map(|_| "---".to_string()).collect()));
            for r in rows {
                out.push_str(&line(r.iter().map(|c| cell(c, lang)).collect()));
            }
            out.trim_end().to_string()
        }
        Block::Figure { name, alt, .. } => format!("![{}]({name}.svg)", alt.say(lang)),
        Block::Legend(entries) => entries
            .iter()
            .map(|e| format!("- ${} = {}$", e.latex, e.definition))
            .collect::<Vec<_>>()
            .join("\n"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_math_is_laid_out_one_row_a_line() {
        let one_line = "T = \\begin{bmatrix} a & b \\\\ c & d \\end{bmatrix} = \\begin{aligned} x &= 1 \\\\ y &= 2 \\end{aligned}";
        let want = "T = \\begin{bmatrix}\na & b \\\\\nc & d\n\\end{bmatrix} = \\begin{aligned}\nx &= 1 \\\\\ny &= 2\n\\end{aligned}";
        assert_eq!(one_row_a_line(one_line), want);
        // Already laid out: unchanged; commands such as `\{` or `\,` are left alone.
        assert_eq!(one_row_a_line(want), want);
        let other = "\\lbrace 1 \\rbrace\\,x \\begin{bmatrix} 1 & 2 \\end{bmatrix}^{T}";
        assert_eq!(
            one_row_a_line(other),
            "\\lbrace 1 \\rbrace\\,x \\begin{bmatrix}\n1 & 2\n\\end{bmatrix}^{T}"
        );
    }
}
