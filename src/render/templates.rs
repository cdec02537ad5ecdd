//! The page templates: built into the binary (askama, typed views), or replaced file by file
//! from a `--templates DIR` folder by plain-text templates with `{{ slot }}` placeholders.
//!
//! askama compiles its templates into the binary, so a user's file cannot be an askama template.
//! An override is therefore deliberately simpler: literal text with named slots that are filled
//! with parts rendered by the built-in code (the steps of a page, the sidebar of the site). No
//! loops or conditions; an unknown slot or a `{%` tag is an error that points at the file.

use std::path::Path;

use crate::problem::diag::{Diagnostic, Source};
use crate::problem::read_bounded;
use crate::render::html::leaves_site;
use crate::render::{latex, markdown};
use crate::solution::{Lang, Solution};

/// The files a templates folder may hold, with the slots each may use.
pub(crate) const OVERRIDES: &[(&str, &[&str])] = &[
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

/// The largest template file accepted, in bytes.
pub(crate) const MAX_TEMPLATE_BYTES: usize = 256 * 1024;

/// The most `{{ slot }}` placeholders a template may hold: a page is at most this many times
/// as large as its largest part.
pub(crate) const MAX_SLOTS: usize = 64;

/// The stylesheet built into the binary.
pub(crate) const BUILTIN_CSS: &str = include_str!("../../assets/book.css");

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
pub(crate) struct Custom {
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

    /// The built-in templates, replaced by the files of `dir` (see `OVERRIDES`). Any other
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
        let real_dir = dir.canonicalize().map_err(|e| {
            Diagnostic::file(&shown, format!("cannot read the templates folder: {e}"))
        })?;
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
            inside(&path, &real_dir)?;
            let bytes = read_bounded(&path, MAX_TEMPLATE_BYTES, "templates")?;
            let text = String::from_utf8(bytes)
                .map_err(|_| Diagnostic::file(&file, "the template is not valid UTF-8"))?;
            match *name {
                "page.md" => t.page_md = Some(Custom::parse(&file, &text, slots)?),
                "fragment.tex" => t.fragment_tex = Some(Custom::parse(&file, &text, slots)?),
                "layout.html" => t.layout_html = Some(Custom::parse(&file, &text, slots)?),
                _ => {
                    check_css(&file, &text)?;
                    t.css = Some(text);
                }
            }
        }
        Ok(t)
    }

    /// The Markdown page of a solution.
    pub(crate) fn markdown(&self, s: &Solution, lang: Lang) -> String {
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
                    ("title", &markdown::md_text(&s.title)),
                    ("statement", s.statement.as_deref().unwrap_or("").trim()),
                    ("steps", &steps.join("\n\n")),
                ]))
            }
        }
    }

    /// The LaTeX fragment of a solution.
    /// A figure that cannot be drawn is an error naming its file and element.
    pub fn latex(&self, s: &Solution, lang: Lang) -> Result<String, String> {
        match &self.fragment_tex {
            None => latex::latex(s, lang),
            Some(c) => {
                let mut steps = Vec::new();
                for st in &s.steps {
                    let mut out =
                        format!("\\subsection*{{{}}}", latex::text(&st.heading.say(lang)));
                    for b in &st.blocks {
                        out.push_str("\n\n");
                        out.push_str(&latex::block(b, lang)?);
                    }
                    steps.push(out);
                }
                let statement = match s.statement.as_deref() {
                    Some(t) => Some(latex::statement(t)?),
                    None => None,
                };
                Ok(tidy(&c.fill(&[
                    ("title", &super::tex::line_string(&s.title)),
                    ("statement", statement.as_deref().unwrap_or("")),
                    ("steps", &steps.join("\n\n")),
                ])))
            }
        }
    }

    /// The user's layout, if one replaces the built-in.
    pub(crate) fn layout(&self) -> Option<&Custom> {
        self.layout_html.as_ref()
    }

    /// The stylesheet of the site.
    pub(crate) fn css(&self) -> &str {
        self.css.as_deref().unwrap_or(BUILTIN_CSS)
    }
}

impl Custom {
    /// Parses a template; `slots` are the placeholder names it may use.
    pub(crate) fn parse(
        file: &str,
        text: &str,
        slots: &[&'static str],
    ) -> Result<Custom, Diagnostic> {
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
            if parts.iter().filter(|p| matches!(p, Part::Slot(_))).count() == MAX_SLOTS {
                return Err(src
                    .error(open..close + 2, "too many placeholders")
                    .expected(format!("at most {MAX_SLOTS} placeholders in a template")));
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
    pub(crate) fn fill(&self, values: &[(&str, &str)]) -> String {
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

/// A stylesheet may load only files of the site: every `url(…)` and `@import` stays inside
/// the site's folder (the stylesheet is at its top).
fn check_css(file: &str, css: &str) -> Result<(), Diagnostic> {
    let src = Source { file, text: css };
    let lower = css.to_ascii_lowercase();
    for key in ["url(", "@import"] {
        let mut from = 0;
        while let Some(at) = lower[from..].find(key).map(|i| from + i) {
            from = at + key.len();
            let rest = css[from..].trim_start();
            let rest = rest.strip_prefix("url(").unwrap_or(rest);
            let value: String = match rest.chars().next() {
                Some(q @ ('"' | '\'')) => rest[1..].split(q).next().unwrap_or("").to_string(),
                _ => rest
                    .split(|c: char| c == ')' || c == ';' || c.is_ascii_whitespace())
                    .next()
                    .unwrap_or("")
                    .to_string(),
            };
            if leaves_site(&value, 0) {
                return Err(src
                    .error(at..from, format!("the stylesheet loads `{value}`, outside the site"))
                    .expected("url(…) of files inside the site, such as url(\"fonts/latinmodern-math.otf\")")
                    .hint("the site makes no request outside its folder"));
            }
        }
    }
    Ok(())
}

/// Refuses a path that resolves (through symbolic links) outside the folder `real_dir`
/// (itself resolved), so that an input file is always one of the folder's own.
pub(crate) fn inside(path: &Path, real_dir: &Path) -> Result<(), Diagnostic> {
    let file = path.display().to_string();
    let real = path
        .canonicalize()
        .map_err(|e| Diagnostic::file(&file, format!("cannot read the file: {e}")))?;
    if real.starts_with(real_dir) {
        Ok(())
    } else {
        Err(Diagnostic::file(
            &file,
            format!(
                "this path resolves through a symbolic link to {}, outside its folder {}",
                real.display(),
                real_dir.display()
            ),
        )
        .expected("a file inside the folder")
        .hint("copy the file into the folder instead of linking to it"))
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
    fn stylesheets_stay_inside_the_site() {
        // (stylesheet, refused)
        let cases: &[(&str, bool)] = &[
            ("a { b: url(fonts/x.otf) }", false),
            ("a { b: url('fonts/x.otf') }", false),
            ("@import \"print.css\";", false),
            ("a { b: url(https://x.org/f.otf) }", true),
            ("a { b: URL( \"//x.org/f.otf\") }", true),
            ("@import url(http://x.org/a.css);", true),
            ("@import 'https://x.org/a.css';", true),
            ("a { b: url(../../x.otf) }", true),
        ];
        for &(css, refused) in cases {
            assert_eq!(check_css("b.css", css).is_err(), refused, "{css}");
        }
    }

    #[test]
    fn too_many_slots_are_refused() {
        let text = "{{ title }}".repeat(MAX_SLOTS);
        assert!(Custom::parse("t.md", &text, &["title"]).is_ok());
        let d = Custom::parse("t.md", &format!("{text}\n{{{{ title }}}}"), &["title"]).unwrap_err();
        assert!(d.to_string().contains("t.md:2:1"), "{d}");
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
