//! The page templates: built into the binary (askama, typed views), or replaced file by file
//! from a `--templates DIR` folder by plain-text templates with `{{ slot }}` placeholders.
//!
//! askama compiles its templates into the binary, so a user's file cannot be an askama template.
//! An override is therefore deliberately simpler: literal text with named slots that are filled
//! with parts rendered by the built-in code (the steps of a page, the sidebar of the site). No
//! loops or conditions; an unknown slot or a `{%` tag is an error that points at the file.

use std::path::Path;

use crate::problem::diag::{Diagnostic, Source};
use crate::render::{latex, markdown};
use crate::solution::{Lang, Solution};

/// The files a templates folder may hold, with the slots each may use.
pub const OVERRIDES: &[(&str, &[&str])] = &[
    ("page.md", &["title", "statement", "steps"]),
    ("fragment.tex", &["title", "statement", "steps"]),
    (
        "layout.html",
        &[
            "lang",
            "title",
            "book_title",
            "root",
            "style",
            "sidebar",
            "content",
            "prevnext",
        ],
    ),
    ("book.css", &[]),
];

/// The stylesheet built into the binary.
pub const BUILTIN_CSS: &str = include_str!("../../assets/book.css");

/// The templates in use: the built-in ones, each possibly replaced.
#[derive(Clone, Debug, Default)]
pub struct Templates {
    page_md: Option<Custom>,
    fragment_tex: Option<Custom>,
    layout_html: Option<Custom>,
    css: Option<String>,
}

/// A user's template: literal text and slots, checked when loaded.
#[derive(Clone, Debug)]
pub struct Custom {
    parts: Vec<Part>,
}

#[derive(Clone, Debug)]
enum Part {
    Text(String),
    Slot(&'static str),
}

impl Templates {
    /// The built-in templates only.
    pub fn builtin() -> Templates {
        Templates::default()
    }

    /// The built-in templates, replaced by the files of `dir` (see [`OVERRIDES`]). Any other
    /// file in the folder is an error, so that a misspelt name is not silently ignored.
    pub fn load(dir: &Path) -> Result<Templates, Diagnostic> {
        let shown = dir.display().to_string();
        let entries = std::fs::read_dir(dir).map_err(|e| {
            Diagnostic::file(&shown, format!("cannot read the templates folder: {e}"))
        })?;
        let mut names = Vec::new();
        for entry in entries {
            let entry = entry
                .map_err(|e| Diagnostic::file(&shown, format!("cannot list the folder: {e}")))?;
            names.push(entry.path());
        }
        names.sort();
        let known: Vec<&str> = OVERRIDES.iter().map(|(n, _)| *n).collect();
        let mut t = Templates::default();
        for path in names {
            let file = path.display().to_string();
            let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
            let Some((name, slots)) = OVERRIDES.iter().find(|(n, _)| *n == name) else {
                return Err(
                    Diagnostic::file(&file, "not a template that kinematex uses")
                        .expected(format!("only these files: {}", known.join(", ")))
                        .hint("rename the file, or move it out of the templates folder"),
                );
            };
            let text = std::fs::read_to_string(&path)
                .map_err(|e| Diagnostic::file(&file, format!("cannot read the template: {e}")))?;
            match *name {
                "page.md" => t.page_md = Some(Custom::parse(&file, &text, slots)?),
                "fragment.tex" => t.fragment_tex = Some(Custom::parse(&file, &text, slots)?),
                "layout.html" => t.layout_html = Some(Custom::parse(&file, &text, slots)?),
                _ => t.css = Some(text),
            }
        }
        Ok(t)
    }

    /// The Markdown page of a solution.
    pub fn markdown(&self, s: &Solution, lang: Lang) -> String {
        match &self.page_md {
            None => markdown::markdown(s, lang),
            Some(c) => {
                let steps: Vec<String> = s
                    .steps
                    .iter()
                    .map(|st| {
                        let mut out = format!("## {}", st.heading.say(lang));
                        for b in &st.blocks {
                            out.push_str("\n\n");
                            out.push_str(&markdown::block(b, lang));
                        }
                        out
                    })
                    .collect();
                tidy(&c.fill(&[
                    ("title", &s.title),
                    ("statement", s.statement.as_deref().unwrap_or("").trim()),
                    ("steps", &steps.join("\n\n")),
                ]))
            }
        }
    }

    /// The LaTeX fragment of a solution.
    pub fn latex(&self, s: &Solution, lang: Lang) -> String {
        match &self.fragment_tex {
            None => latex::latex(s, lang),
            Some(c) => {
                let steps: Vec<String> = s
                    .steps
                    .iter()
                    .map(|st| {
                        let mut out =
                            format!("\\subsection*{{{}}}", latex::text(&st.heading.say(lang)));
                        for b in &st.blocks {
                            out.push_str("\n\n");
                            out.push_str(&latex::block(b, lang));
                        }
                        out
                    })
                    .collect();
                let statement = s.statement.as_deref().map(|t| latex::text(t.trim()));
                tidy(&c.fill(&[
                    ("title", &latex::text(&s.title)),
                    ("statement", statement.as_deref().unwrap_or("")),
                    ("steps", &steps.join("\n\n")),
                ]))
            }
        }
    }

    /// The user's layout, if one replaces the built-in.
    pub fn layout(&self) -> Option<&Custom> {
        self.layout_html.as_ref()
    }

    /// The stylesheet of the site.
    pub fn css(&self) -> &str {
        self.css.as_deref().unwrap_or(BUILTIN_CSS)
    }
}

impl Custom {
    /// Parses a template; `slots` are the placeholder names it may use.
    pub fn parse(file: &str, text: &str, slots: &[&'static str]) -> Result<Custom, Diagnostic> {
        let src = Source { file, text };
        let expected = || {
            if slots.is_empty() {
                "no placeholders in this file".to_string()
            } else {
                format!("one of: {}", slots.join(", "))
            }
        };
        if let Some(at) = text.find("{%") {
            return Err(src
                .error(at..at + 2, "template tags are not supported in an override")
                .expected(format!(
                    "literal text and {{{{ slot }}}} placeholders, {}",
                    expected()
                ))
                .hint(
                    "loops and conditions are built in; use the slots, which hold rendered parts",
                ));
        }
        let mut parts = Vec::new();
        let mut rest = 0;
        while let Some(open) = text[rest..].find("{{").map(|i| rest + i) {
            let Some(close) = text[open..].find("}}").map(|i| open + i) else {
                return Err(src
                    .error(open..open + 2, "this placeholder is not closed")
                    .expected("`}}` after the slot name"));
            };
            let name = text[open + 2..close].trim();
            let Some(slot) = slots.iter().find(|s| **s == name) else {
                let mut d = src
                    .error(open..close + 2, format!("unknown slot `{name}`"))
                    .expected(expected());
                if let Some(near) = crate::problem::nearest(name, slots) {
                    d = d.hint(format!("did you mean `{near}`?"));
                }
                return Err(d);
            };
            if open > rest {
                parts.push(Part::Text(text[rest..open].to_string()));
            }
            parts.push(Part::Slot(slot));
            rest = close + 2;
        }
        if rest < text.len() {
            parts.push(Part::Text(text[rest..].to_string()));
        }
        Ok(Custom { parts })
    }

    /// The text with every slot filled; a slot without a value becomes empty.
    pub fn fill(&self, values: &[(&str, &str)]) -> String {
        let mut out = String::new();
        for p in &self.parts {
            match p {
                Part::Text(t) => out.push_str(t),
                Part::Slot(name) => {
                    if let Some((_, v)) = values.iter().find(|(n, _)| n == name) {
                        out.push_str(v);
                    }
                }
            }
        }
        out
    }
}

/// One blank line at most between blocks, one newline at the end (as the built-in pages).
fn tidy(s: &str) -> String {
    let mut out = s.to_string();
    while out.contains("\n\n\n") {
        out = out.replace("\n\n\n", "\n\n");
    }
    format!("{}\n", out.trim())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slots_fill_and_text_stays() {
        let c = Custom::parse(
            "t.md",
            "A {{ title }} B {{steps}}{{title}}",
            &["title", "steps"],
        )
        .unwrap();
        assert_eq!(c.fill(&[("title", "x"), ("steps", "y")]), "A x B yx");
    }

    #[test]
    fn bad_templates_are_located() {
        let cases: &[(&str, &str, &str)] = &[
            ("# {{ titel }}\n", "t.md:1:3", "did you mean `title`?"),
            ("x\n{{ title\n", "t.md:2:1", "not closed"),
            ("{% for s in steps %}", "t.md:1:1", "not supported"),
        ];
        for (text, at, says) in cases {
            let d = Custom::parse("t.md", text, &["title", "steps"]).unwrap_err();
            let shown = d.to_string();
            assert!(shown.contains(at), "{text:?}: {shown}");
            assert!(shown.contains(says), "{text:?}: {shown}");
        }
    }
}
