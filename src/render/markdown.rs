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

fn cell(c: &Cell, lang: Lang) -> String {
    match c {
        Cell::Words(w) => w.say(lang),
        Cell::Math(m) => format!("${m}$"),
    }
}

pub(crate) fn block(b: &Block, lang: Lang) -> String {
    match b {
        Block::Text(w) => w.say(lang),
        Block::Math(m) => format!("$$\n{m}\n$$"),
        Block::MathWords { tex, words } => {
            format!("$$\n{}\n$$", crate::solution::math_words(tex, words, lang))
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
