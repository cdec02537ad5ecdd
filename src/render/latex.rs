//! A solution as a LaTeX fragment (a `\section*` with its steps), for notes written in LaTeX.

use askama::Template;

use crate::solution::{Block, Cell, Lang, Solution};

#[derive(Template)]
#[template(path = "fragment.tex", escape = "none")]
struct FragmentView<'a> {
    title: String,
    statement: Option<String>,
    steps: Vec<StepView>,
    #[allow(dead_code)]
    kind: &'a str,
}

struct StepView {
    heading: String,
    blocks: Vec<String>,
}

/// The LaTeX fragment of a solution.
pub fn latex(s: &Solution, lang: Lang) -> String {
    let view = FragmentView {
        title: text(&s.title),
        statement: s.statement.as_deref().map(|t| text(t.trim())),
        kind: s.kind,
        steps: s
            .steps
            .iter()
            .map(|st| StepView {
                heading: text(&st.heading.say(lang)),
                blocks: st.blocks.iter().map(|b| block(b, lang)).collect(),
            })
            .collect(),
    };
    let mut out = view.render().expect("the fragment template renders");
    while out.contains("\n\n\n") {
        out = out.replace("\n\n\n", "\n\n");
    }
    format!("{}\n", out.trim())
}

/// Prose with inline math: LaTeX specials outside `$…$` escaped, `**bold**` as \textbf and
/// `*emphasis*` as \emph.
pub(crate) fn text(s: &str) -> String {
    let mut out = String::new();
    let mut in_math = false;
    let mut bold = false;
    let mut emph = false;
    let mut chars = s.chars().peekable();
    while let Some(c) = chars.next() {
        if c == '$' {
            in_math = !in_math;
            out.push(c);
        } else if in_math {
            out.push(c);
        } else if c == '*' && chars.peek() == Some(&'*') {
            chars.next();
            out.push_str(if bold { "}" } else { "\\textbf{" });
            bold = !bold;
        } else if c == '*' {
            out.push_str(if emph { "}" } else { "\\emph{" });
            emph = !emph;
        } else {
            match c {
                '&' | '%' | '#' | '_' | '{' | '}' => {
                    out.push('\\');
                    out.push(c);
                }
                '\\' => out.push_str("\\textbackslash{}"),
                '~' => out.push_str("\\textasciitilde{}"),
                '^' => out.push_str("\\textasciicircum{}"),
                c => out.push(c),
            }
        }
    }
    for open in [bold, emph] {
        if open {
            out.push('}');
        }
    }
    out
}

fn cell(c: &Cell, lang: Lang) -> String {
    match c {
        Cell::Words(w) => text(&w.say(lang)),
        Cell::Math(m) => format!("${m}$"),
    }
}

pub(crate) fn block(b: &Block, lang: Lang) -> String {
    match b {
        Block::Text(w) => text(&w.say(lang)),
        Block::Math(m) => format!("\\[\n{m}\n\\]"),
        Block::MathWords { tex, words } => {
            format!(
                "\\[\n{}\n\\]",
                crate::solution::math_words(tex, words, lang)
            )
        }
        Block::Table { head, rows } => {
            let mut out = format!("\\begin{{tabular}}{{{}}}\n", "c".repeat(head.len()));
            let line = |cells: Vec<String>| format!("{} \\\\\n", cells.join(" & "));
            out.push_str(&line(head.iter().map(|c| cell(c, lang)).collect()));
            out.push_str("\\hline\n");
            for r in rows {
                out.push_str(&line(r.iter().map(|c| cell(c, lang)).collect()));
            }
            out.push_str("\\end{tabular}");
            out
        }
        Block::Figure { name, .. } => format!("% figure: {name}.svg"),
        Block::Legend(entries) => {
            let items: Vec<String> = entries
                .iter()
                .map(|e| format!("  \\item ${} = {}$", e.latex, e.definition))
                .collect();
            format!("\\begin{{itemize}}\n{}\n\\end{{itemize}}", items.join("\n"))
        }
    }
}
