//! Markdown (`CommonMark` + tables) with `$…$` / `$$…$$` LaTeX math to an HTML body fragment,
//! with every formula typeset to `MathML` at build time so the book needs no JavaScript.

use pulldown_cmark::{CowStr, Event, Options, Parser, Tag, TagEnd, html};
use pulldown_latex::config::{DisplayMode, RenderConfig};
use pulldown_latex::{Storage, push_mathml};

/// A formula that pulldown-latex could not typeset. We fail the build instead of shipping
/// raw LaTeX or a red `<merror>` box that nobody would notice.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("cannot typeset LaTeX formula `{latex}`: {message}")]
pub(crate) struct MathError {
    /// The LaTeX source of the offending span, without the `$` delimiters.
    pub(crate) latex: String,
    /// What pulldown-latex said about it.
    pub(crate) message: String,
}

/// Converts a Markdown page to an HTML fragment (body content only).
///
/// Raw HTML in the Markdown is escaped, not passed through: pages are generated from problem
/// files, and a title like `<script>` must show up as text. Display math is wrapped in
/// `<span class="math-display">` (a span, because pulldown-cmark puts it inside a `<p>`, where
/// a `<div>` is not allowed) so the stylesheet can give wide matrices a horizontal scrollbar.
pub(crate) fn markdown_to_html(md: &str) -> Result<String, MathError> {
    // ENABLE_MATH makes pulldown-cmark hand us formulas verbatim, so `_`, `*` and `\\`
    // inside them are never read as emphasis or escapes.
    let options = Options::ENABLE_MATH | Options::ENABLE_TABLES;
    if let Some(stray) = stray_dollar(md) {
        return Err(MathError {
            latex: stray,
            message: "this `$` opens no formula: a missing `$`, or unbalanced braces `{…}` inside the formula".to_string(),
        });
    }
    let events = Parser::new_ext(md, options)
        .map(convert_event)
        .collect::<Result<Vec<_>, _>>()?;
    let mut out = String::with_capacity(md.len() * 4);
    html::push_html(&mut out, events.into_iter());
    Ok(out)
}

fn convert_event(event: Event<'_>) -> Result<Event<'_>, MathError> {
    Ok(match event {
        Event::InlineMath(latex) => {
            Event::InlineHtml(CowStr::from(latex_to_mathml(&latex, false)?))
        }
        Event::DisplayMath(latex) => {
            let mathml = latex_to_mathml(&latex, true)?;
            Event::InlineHtml(CowStr::from(format!(
                "<span class=\"math-display\">{mathml}</span>"
            )))
        }
        // Text events are escaped by push_html; this is what neutralises user HTML.
        Event::Html(raw) | Event::InlineHtml(raw) => Event::Text(raw),
        // An HTML block would otherwise leave its (now escaped) text outside any element.
        Event::Start(Tag::HtmlBlock) => Event::Start(Tag::Paragraph),
        Event::End(TagEnd::HtmlBlock) => Event::End(TagEnd::Paragraph),
        // Escaping HTML is moot if `[x](javascript:...)` still runs script on click.
        Event::Start(mut tag @ (Tag::Link { .. } | Tag::Image { .. })) => {
            if let Tag::Link { dest_url, .. } | Tag::Image { dest_url, .. } = &mut tag
                && is_script_url(dest_url)
            {
                *dest_url = CowStr::Borrowed("#");
            }
            Event::Start(tag)
        }
        other => other,
    })
}

/// The first `$` that pulldown-cmark did not read as the start or end of a formula (an
/// unclosed formula, or one with unbalanced braces, which code hosts also show as raw text),
/// with the text after it up to the next blank. A `$` escaped as `\$` or inside code is text.
pub(crate) fn stray_dollar(md: &str) -> Option<String> {
    let options = Options::ENABLE_MATH | Options::ENABLE_TABLES;
    let mut in_code = false;
    for (event, range) in Parser::new_ext(md, options).into_offset_iter() {
        match event {
            Event::Start(Tag::CodeBlock(_)) => in_code = true,
            Event::End(TagEnd::CodeBlock) => in_code = false,
            Event::Text(_) if !in_code => {
                let text = &md[range.clone()];
                for (i, _) in text.match_indices('$') {
                    let at = range.start + i;
                    if md[..at].ends_with('\\') {
                        continue;
                    }
                    let rest: String = md[at..]
                        .chars()
                        .enumerate()
                        .take_while(|(k, c)| *k == 0 || !c.is_whitespace())
                        .take(60)
                        .map(|(_, c)| c)
                        .collect();
                    return Some(rest);
                }
            }
            _ => {}
        }
    }
    None
}

/// The destinations of the links and images of a Markdown page, in order.
pub(crate) fn link_targets(md: &str) -> Vec<String> {
    let options = Options::ENABLE_MATH | Options::ENABLE_TABLES;
    Parser::new_ext(md, options)
        .filter_map(|e| match e {
            Event::Start(Tag::Link { dest_url, .. } | Tag::Image { dest_url, .. }) => {
                Some(dest_url.to_string())
            }
            _ => None,
        })
        .collect()
}

/// Whether a URL written on a page `depth` folders below the site's top would make the
/// browser leave the site's folder: a scheme (`https:`, `mailto:`, `file:`), an absolute or
/// protocol-relative path, or `..` past the top. Read as browsers read it: blanks and control
/// characters dropped, `\` as `/`, `%2e` as `.`.
pub(crate) fn leaves_site(url: &str, depth: usize) -> bool {
    let url: String = url
        .chars()
        .filter(|c| !c.is_ascii_whitespace() && !c.is_ascii_control())
        .map(|c| if c == '\\' { '/' } else { c })
        .collect();
    let path = url.split(['?', '#']).next().unwrap_or("");
    if path.starts_with('/') || path.contains(':') {
        return true;
    }
    let mut level = depth as isize;
    let segments: Vec<&str> = path.split('/').collect();
    for (i, seg) in segments.iter().enumerate() {
        let seg = seg.to_ascii_lowercase().replace("%2e", ".");
        match seg.as_str() {
            ".." => level -= 1,
            "." | "" => {}
            _ if i + 1 < segments.len() => level += 1,
            _ => {}
        }
        if level < 0 {
            return true;
        }
    }
    false
}

/// The first `src` or `href` value of an HTML page that leaves the site's folder (see
/// [`leaves_site`]), as written.
pub(crate) fn leaving_attribute(html: &str, depth: usize) -> Option<String> {
    let lower = html.to_ascii_lowercase();
    for attr in ["href=", "src="] {
        let mut from = 0;
        while let Some(i) = lower[from..].find(attr).map(|i| from + i) {
            from = i + attr.len();
            // Only an attribute: the name starts after a blank, inside a tag (text has its `<`
            // escaped, so the last `<` or `>` before it tells).
            let in_tag = lower[..i].rfind('<') > lower[..i].rfind('>');
            if !in_tag || !lower[..i].ends_with(|c: char| c.is_ascii_whitespace()) {
                continue;
            }
            let rest = &html[from..];
            let value = match rest.chars().next() {
                Some(q @ ('"' | '\'')) => rest[1..].split(q).next().unwrap_or(""),
                _ => rest
                    .split(|c: char| c.is_ascii_whitespace() || c == '>')
                    .next()
                    .unwrap_or(""),
            };
            let value = value.replace("&amp;", "&").replace("&#x2F;", "/");
            if leaves_site(&value, depth) {
                return Some(value);
            }
        }
    }
    None
}

fn is_script_url(url: &str) -> bool {
    // Browsers ignore case and embedded tabs/newlines in the scheme, so compare the same way.
    let scheme: String = url
        .chars()
        .filter(|c| !c.is_ascii_whitespace() && !c.is_ascii_control())
        .take_while(|&c| c != ':')
        .collect::<String>()
        .to_ascii_lowercase();
    url.contains(':') && ["javascript", "vbscript", "data"].contains(&scheme.as_str())
}

/// Typesets one formula (`block`: display math) to a `<math>` element. Public so that a
/// formula outside Markdown (e.g. built by a template) gets the same error handling.
pub(crate) fn latex_to_mathml(latex: &str, block: bool) -> Result<String, MathError> {
    let error = |message: String| MathError {
        latex: latex.to_owned(),
        message,
    };
    let storage = Storage::new();
    // push_mathml renders parser errors inline as <merror> and carries on, so collect the
    // events first to turn the first error into a hard failure.
    let events = pulldown_latex::Parser::new(latex, &storage)
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| error(e.to_string()))?;
    let config = RenderConfig {
        display_mode: if block {
            DisplayMode::Block
        } else {
            DisplayMode::Inline
        },
        ..RenderConfig::default()
    };
    let mut mathml = String::new();
    push_mathml(
        &mut mathml,
        events.into_iter().map(Ok::<_, pulldown_latex::ParserError>),
        config,
    )
    .map_err(|e| error(e.to_string()))?;
    // Second line of defence: should the renderer flag something the parser let through,
    // it does so with <merror>, which must not reach a page either.
    if mathml.contains("<merror") {
        return Err(error(format!("renderer produced an error: {mathml}")));
    }
    Ok(mathml)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn assert_clean_math(latex: &str, html: &str) {
        assert!(html.contains("<math"), "{latex}: no <math> in {html}");
        assert!(!html.contains('$'), "{latex}: `$` left in {html}");
        assert!(!html.contains("begin"), "{latex}: `begin` left in {html}");
        assert!(!html.contains('\\'), "{latex}: backslash left in {html}");
        assert!(!html.contains("<merror"), "{latex}: merror in {html}");
    }

    #[test]
    fn every_construct_used_by_the_book_typesets() {
        // (LaTeX, whether it must be typeset as a table, i.e. an <mtable>)
        let cases: &[(&str, bool)] = &[
            (
                r"\begin{bmatrix} c_{1} & -s_{1} \\ s_{1} & c_{1} \end{bmatrix}",
                true,
            ),
            (
                r"\begin{bmatrix} C_{124} & S_{12-4} & 0 & L_{11}c_{1} + L_{2}C_{12} \\ 0 & 0 & 1 & 0 \\ 0 & 0 & 0 & 1 \end{bmatrix}",
                true,
            ),
            (r"\frac{a}{b}", false),
            (r"\sqrt{x^{2} + y^{2}}", false),
            (r"\cos\theta_{1} + \sin\theta_{1}", false),
            (r"c_{1} C_{124} S_{12-4} L_{11}", false),
            (r"x^{2} + e^{-i\theta}", false),
            (r"{}^{0}T_{4}", false),
            (r"a \cdot b", false),
            (r"a \quad b", false),
            (r"\text{if } x > 0", false),
            (r"\left( \frac{a}{b} \right)", false),
            (r"\begin{aligned} x &= 1 \\ y &= 2 \end{aligned}", true),
            (r"\theta = \pm \frac{\pi}{2}", false),
            (r"a \le b \ne c", false),
            (r"\hat{x} \times \hat{y}", false),
            (r"\pi \approx 3.14", false),
            (r"\mathrm{atan2}(y, x)", false),
        ];
        for &(latex, is_table) in cases {
            let html = markdown_to_html(&format!("$${latex}$$"))
                .unwrap_or_else(|e| panic!("{latex}: {e}"));
            assert_clean_math(latex, &html);
            assert!(html.contains(r#"display="block""#), "{latex}: {html}");
            assert_eq!(html.contains("<mtable"), is_table, "{latex}: {html}");
        }
    }

    #[test]
    fn inline_math_in_a_paragraph() {
        let html = markdown_to_html("The angle $\\theta_{1}$ is free.").unwrap();
        assert_clean_math("inline", &html);
        assert!(
            html.starts_with("<p>The angle <math display=\"inline\">"),
            "{html}"
        );
        assert!(html.ends_with("</math> is free.</p>\n"), "{html}");
    }

    #[test]
    fn display_math_spanning_lines() {
        let md = "Before\n\n$$\n{}^{0}T_{1} = \\begin{bmatrix}\nc_{1} & -s_{1} \\\\\ns_{1} & c_{1}\n\\end{bmatrix}\n$$\n\nAfter\n";
        let html = markdown_to_html(md).unwrap();
        assert_clean_math("multiline", &html);
        assert!(html.contains("<span class=\"math-display\"><math display=\"block\">"));
        assert!(html.contains("<mtable"), "{html}");
        // Both rows survive, i.e. `\\` reached pulldown-latex intact.
        assert_eq!(html.matches("<mtr").count(), 2, "{html}");
        assert!(html.starts_with("<p>Before</p>") && html.ends_with("<p>After</p>\n"));
    }

    #[test]
    fn underscores_and_stars_in_math_are_not_emphasis() {
        let html = markdown_to_html("$a_{1} b_{2}$ and $x*y*z$ and $c_1 d_2$").unwrap();
        assert_clean_math("underscores", &html);
        assert!(
            !html.contains("<em>") && !html.contains("<strong>"),
            "{html}"
        );
        assert_eq!(html.matches("<msub>").count(), 4, "{html}");
    }

    #[test]
    fn table_with_math_in_cells() {
        let md = "| joint | $\\theta$ | $d$ |\n|---|---|---|\n| 1 | $\\theta_{1}$ | $L_{1}$ |\n";
        let html = markdown_to_html(md).unwrap();
        assert_clean_math("table", &html);
        assert!(
            html.contains("<table>") && html.contains("<td><math"),
            "{html}"
        );
        assert_eq!(html.matches("<math").count(), 4, "{html}");
    }

    #[test]
    fn raw_html_is_escaped() {
        for md in [
            "# <script>alert(1)</script>\n",
            "Text <script>alert(1)</script> here\n",
            "<script>alert(1)</script>\n",
            "<div onclick=\"x()\">\nhi\n</div>\n",
        ] {
            let html = markdown_to_html(md).unwrap();
            assert!(
                !html.contains("<script") && !html.contains("<div"),
                "{html}"
            );
            assert!(html.contains("&lt;"), "{html}");
        }
        let html = markdown_to_html("# <script>alert(1)</script>\n").unwrap();
        assert_eq!(html, "<h1>&lt;script&gt;alert(1)&lt;/script&gt;</h1>\n");
    }

    #[test]
    fn script_urls_are_neutralised() {
        for md in [
            "[x](javascript:alert(1))",
            "[x](JavaScript:alert(1))",
            "![x](data:text/html,hi)",
        ] {
            let html = markdown_to_html(md).unwrap();
            assert!(html.contains("=\"#\""), "{html}");
        }
        let html = markdown_to_html("[a](https://x.org/a:b) [b](ch2/p1.html#eq:3)").unwrap();
        assert!(html.contains("https://x.org/a:b") && html.contains("ch2/p1.html#eq:3"));
    }

    #[test]
    fn a_dollar_that_opens_no_formula_is_an_error() {
        // (Markdown, the stray text found)
        let cases: &[(&str, Option<&str>)] = &[
            ("A $x$ and $$y$$.", None),
            ("It costs \\$5.", None),
            ("Code `$x` and\n\n```\n$y\n```\n", None),
            ("A $\\frac{1}{$ here.", Some("$\\frac{1}{$")),
            ("An open $x formula", Some("$x")),
        ];
        for &(md, stray) in cases {
            assert_eq!(stray_dollar(md).as_deref(), stray, "{md:?}");
        }
        assert!(markdown_to_html("A $\\frac{1}{$ here.").is_err());
    }

    #[test]
    fn urls_that_leave_the_site() {
        // (url, depth of the page, leaves)
        let cases: &[(&str, usize, bool)] = &[
            ("a.svg", 0, false),
            ("../README.md", 1, false),
            ("../other/p.md#eq", 1, false),
            ("#top", 0, false),
            ("", 0, false),
            ("sub/../a.md", 0, false),
            ("https://example.org/a.png", 1, true),
            ("//example.org/a.png", 1, true),
            ("/etc/passwd", 1, true),
            ("../../x.md", 1, true),
            ("../x.md", 0, true),
            ("a/../../x.md", 0, true),
            ("%2e%2e/x", 0, true),
            ("\\\\host/x", 0, true),
            ("mailto:a@b.org", 0, true),
            (" https://x", 0, true),
            ("ht\ttp://x", 0, true),
            ("x.md?a=b:c", 0, false),
        ];
        for &(url, depth, leaves) in cases {
            assert_eq!(leaves_site(url, depth), leaves, "{url:?} at depth {depth}");
        }
        let html = "<a href=\"b.html\">x</a><img class=\"f\" src='https://x.org/a.png'>";
        assert_eq!(
            leaving_attribute(html, 0).as_deref(),
            Some("https://x.org/a.png")
        );
        assert_eq!(leaving_attribute("<a href=\"../a.html\">", 1), None);
        // Text that reads like an attribute is text.
        assert_eq!(leaving_attribute("<p>write href=https://x</p>", 1), None);
        assert_eq!(
            link_targets("![a](x.png) [b](../c.md) <https://d.org>"),
            ["x.png", "../c.md", "https://d.org"]
        );
    }

    #[test]
    fn invalid_latex_is_an_error() {
        for latex in [
            r"\frac{a}",
            r"\nosuchcommand",
            r"\begin{bmatrix} a",
            r"a & b",
        ] {
            let err = markdown_to_html(&format!("x $${latex}$$ y")).unwrap_err();
            assert_eq!(err.latex, latex);
            assert!(err.to_string().contains(latex), "{err}");
        }
    }

    #[test]
    fn output_is_deterministic() {
        let md = "# T\n\n$$\\begin{bmatrix} c_{1} & \\frac{1}{2} \\\\ \\sqrt{2} & 0 \\end{bmatrix}$$\n\n| a | $b_{1}$ |\n|---|---|\n";
        let first = markdown_to_html(md).unwrap();
        for _ in 0..5 {
            assert_eq!(markdown_to_html(md).unwrap(), first);
        }
    }
}
