//! The HTML site: each Markdown page of the book through pulldown-cmark and MathML into the
//! layout (askama), with the sidebar, previous/next, figures inlined as SVG and the stylesheet
//! and fonts bundled, so that the site makes no request outside its folder.
//!
//! On a phone (390 px wide, a 349 px column):
//! - **Figures** are shown at their own size, or scaled down only as far as their smallest label
//!   stays at [`MIN_LABEL_PX`]; a figure wider than the column at that scale scrolls sideways in
//!   its own box, with the shadow cue of every wide box (`.scroll`). We chose this over a phone
//!   layout of each figure (a second drawing of every figure to keep true) and over a link to
//!   the figure alone (a student would leave the page to read it): the page shows the figure
//!   whole, every label readable, and a swipe shows the rest.
//! - **Tables** of three columns or more whose texts would not fit the column are stacked
//!   (`.stack`, see `render::html`): each row a card, each cell beside its column's header.
//! - **Formulas side by side** (`R_x = …, \quad R_y = …`) are typeset apart and wrap.
//! - **Devanagari** (the Hindi of the notes, marked `lang="hi"`) is set in the bundled subset of
//!   Lohit Devanagari (OFL), which holds the characters the book uses with the font's shaping
//!   tables; `assets/fonts/subset-devanagari.py` makes it from the committed book.

use askama::Template;

use crate::render::html::{MathError, SCROLL_CLASS, leaving_attribute, markdown_to_html};
use crate::render::svg;
use crate::render::templates::Templates;
use crate::solution::{Block, Lang, Msg, Solution, Words};

/// The largest page (Markdown or HTML) a book or `solve` writes, in bytes.
pub const MAX_PAGE_BYTES: usize = 8 << 20;

/// The files shipped with every site besides the stylesheet: the fonts and the licenses.
pub(crate) const ASSETS: &[(&str, &[u8])] = &[
    (
        "fonts/latinmodern-math.otf",
        include_bytes!("../../assets/fonts/latinmodern-math.otf"),
    ),
    (
        "fonts/LICENSE-latinmodern-math.txt",
        include_bytes!("../../assets/fonts/LICENSE-latinmodern-math.txt"),
    ),
    (
        "fonts/devanagari-subset.ttf",
        include_bytes!("../../assets/fonts/devanagari-subset.ttf"),
    ),
    (
        "fonts/LICENSE-devanagari.txt",
        include_bytes!("../../assets/fonts/LICENSE-devanagari.txt"),
    ),
    (
        "LICENSE-pulldown-latex-css.txt",
        include_bytes!("../../assets/LICENSE-pulldown-latex-css.txt"),
    ),
];

/// One page of the book, as Markdown, with the figures its Markdown refers to.
#[derive(Clone, Debug)]
pub(crate) struct SitePage {
    /// Its path in the Markdown book, with `/`: `README.md`, `dh/scara.md`.
    pub(crate) md_path: String,
    /// The file it was made from (a problem, the introduction), for errors.
    pub(crate) source: String,
    pub(crate) title: String,
    pub(crate) markdown: String,
    /// `(name, svg)`: an image `name.svg` of the page is replaced by the SVG itself.
    pub(crate) figures: Vec<(String, String)>,
    /// The Markdown already typeset to HTML (by the checks of the page), if it was.
    pub(crate) typeset: Option<String>,
}

/// The pages of the site in reading order: the introduction, then each chapter's pages.
pub(crate) struct Outline<'a> {
    pub(crate) book_title: &'a str,
    pub(crate) intro: &'a SitePage,
    pub(crate) chapters: Vec<(&'a str, &'a [SitePage])>,
    /// Pages after the chapters (the verification page).
    pub(crate) appendix: &'a [SitePage],
}

/// A page of the site that could not be written: its math could not be typeset, it would
/// be larger than [`MAX_PAGE_BYTES`], or it would make a request outside the site's folder.
#[derive(Debug, thiserror::Error)]
#[error("{}", crate::problem::diag::Diagnostic::file(.file, .message.as_str()))]
pub struct PageError {
    /// The file the page was made from.
    pub(crate) file: String,
    /// What is wrong with the page.
    pub message: String,
}

impl PageError {
    fn math(file: &str, e: MathError) -> PageError {
        PageError {
            file: file.to_string(),
            message: e.to_string(),
        }
    }
}

/// The final checks of a written HTML page: its size, and no `src` or `href` that leaves the
/// site (from the page, or from a layout template). `depth`: folders below the site's top.
fn check_html(
    html: &str,
    file: &str,
    depth: usize,
    templates: &Templates,
) -> Result<(), PageError> {
    let from = if templates.layout().is_some() {
        " (the page, or the layout template)"
    } else {
        ""
    };
    if html.len() > MAX_PAGE_BYTES {
        return Err(PageError {
            file: file.to_string(),
            message: format!(
                "the HTML page{from} is {} bytes; pages are at most {MAX_PAGE_BYTES}",
                html.len()
            ),
        });
    }
    if let Some(url) = leaving_attribute(html, depth) {
        return Err(PageError {
            file: file.to_string(),
            message: format!(
                "the HTML page{from} links to `{url}`, outside the site: the site makes no request outside its folder"
            ),
        });
    }
    Ok(())
}

/// The site's path of a Markdown page: `README.md` is the folder's `index.html`.
pub fn html_path(md_path: &str) -> String {
    let (dir, name) = md_path.rsplit_once('/').unwrap_or(("", md_path));
    let stem = name.strip_suffix(".md").unwrap_or(name);
    let file = if stem == "README" {
        "index.html".to_string()
    } else {
        format!("{stem}.html")
    };
    if dir.is_empty() {
        file
    } else {
        format!("{dir}/{file}")
    }
}

/// Every file of the site, `(path, bytes)`, paths relative to the site's folder.
pub(crate) fn site(
    outline: &Outline,
    templates: &Templates,
    lang: Lang,
) -> Result<Vec<(String, Vec<u8>)>, PageError> {
    let order: Vec<&SitePage> = std::iter::once(outline.intro)
        .chain(outline.chapters.iter().flat_map(|(_, pages)| pages.iter()))
        .chain(outline.appendix)
        .collect();
    let mut files = Vec::new();
    for (i, page) in order.iter().enumerate() {
        let path = html_path(&page.md_path);
        let root = "../".repeat(path.matches('/').count());
        let sidebar = sidebar(outline, &path, &root, lang);
        let prevnext = PrevNextView {
            root: &root,
            previous: Words::new(Msg::BookPrevious).say(lang),
            next: Words::new(Msg::BookNext).say(lang),
            prev: i.checked_sub(1).map(|j| link(order[j], false)),
            following: order.get(i + 1).map(|p| link(p, false)),
        }
        .render()
        .expect("the previous/next template renders");
        let content = content(page).map_err(|e| PageError::math(&page.source, e))?;
        let html = layout(
            templates,
            Parts {
                lang,
                title: &page.title,
                book_title: Some(outline.book_title),
                root: &root,
                style: Style::Link(format!("{root}book.css")),
                sidebar: &sidebar,
                content: &content,
                prevnext: &prevnext,
            },
        );
        check_html(&html, &page.source, path.matches('/').count(), templates)?;
        files.push((path, html.into_bytes()));
    }
    files.push(("book.css".to_string(), templates.css().as_bytes().to_vec()));
    for (name, bytes) in ASSETS {
        files.push((name.to_string(), bytes.to_vec()));
    }
    files.sort();
    Ok(files)
}

/// The figures of a solution's Markdown page, `(name, svg)`: each is linked as `name.svg`.
pub fn page_figures(s: &Solution, lang: Lang) -> Vec<(String, String)> {
    figures(s, lang)
}

/// The figures of a solution, `(name, svg)`, in the order of the page, written in `lang`.
pub(crate) fn figures(s: &Solution, lang: Lang) -> Vec<(String, String)> {
    s.steps
        .iter()
        .flat_map(|st| &st.blocks)
        .filter_map(|b| match b {
            Block::Figure { name, figure, .. } => Some((name.clone(), svg::svg(figure, lang))),
            _ => None,
        })
        .collect()
}

/// A solution as one standalone HTML page (for `solve --format html`): the same layout
/// without a sidebar, the stylesheet inline (its font is the reader's own, if installed).
pub fn solution_page(s: &Solution, templates: &Templates, lang: Lang) -> Result<String, PageError> {
    let page = SitePage {
        md_path: "page.md".to_string(),
        source: String::new(),
        title: s.title.clone(),
        markdown: templates.markdown(s, lang),
        figures: figures(s, lang),
        typeset: None,
    };
    let html = standalone(&page, templates, lang).map_err(|e| PageError::math("", e))?;
    // Checked as a page of a chapter, as `check` and the book check it.
    check_html(&html, "", 1, templates)?;
    Ok(html)
}

/// Any Markdown page as one standalone HTML page, its figures inline (for `practice --format
/// html`), checked as a page of a chapter.
pub fn markdown_page(
    title: &str,
    markdown: String,
    figures: Vec<(String, String)>,
    templates: &Templates,
    lang: Lang,
) -> Result<String, PageError> {
    let page = SitePage {
        md_path: "page.md".to_string(),
        source: String::new(),
        title: title.to_string(),
        markdown,
        figures,
        typeset: None,
    };
    let html = standalone(&page, templates, lang).map_err(|e| PageError::math("", e))?;
    check_html(&html, "", 1, templates)?;
    Ok(html)
}

/// One standalone page: no sidebar, the stylesheet inline.
pub(crate) fn standalone(
    page: &SitePage,
    templates: &Templates,
    lang: Lang,
) -> Result<String, MathError> {
    let content = content(page)?;
    Ok(layout(
        templates,
        Parts {
            lang,
            title: &page.title,
            book_title: None,
            root: "",
            style: Style::Inline(templates.css()),
            sidebar: "",
            content: &content,
            prevnext: "",
        },
    ))
}

/// The page's body: its Markdown as HTML with MathML, `.md` links as `.html`, figures inline.
fn content(page: &SitePage) -> Result<String, MathError> {
    let html = match &page.typeset {
        Some(html) => html.clone(),
        None => markdown_to_html(&page.markdown)?,
    };
    Ok(inline_figures(&rewrite_links(&html), &page.figures))
}

fn link(p: &SitePage, active: bool) -> PageLink {
    PageLink {
        title: p.title.clone(),
        href: html_path(&p.md_path),
        active,
    }
}

fn sidebar(outline: &Outline, current: &str, root: &str, lang: Lang) -> String {
    let entry = |p: &SitePage| {
        let href = html_path(&p.md_path);
        link(p, href == current)
    };
    let mut items = vec![Item::Page(entry(outline.intro))];
    for (title, pages) in &outline.chapters {
        items.push(Item::Chapter(ChapterView {
            title,
            pages: pages.iter().map(entry).collect(),
        }));
    }
    items.extend(outline.appendix.iter().map(|p| Item::Page(entry(p))));
    SidebarView {
        root,
        book_title: outline.book_title,
        contents: Words::new(Msg::BookContents).say(lang),
        items,
    }
    .render()
    .expect("the sidebar template renders")
}

/// Relative links to Markdown pages, as pulldown-cmark writes them (`href="…"`, the value
/// escaped, so page text can never contain the pattern), become links to the HTML pages.
fn rewrite_links(html: &str) -> String {
    const HREF: &str = "href=\"";
    let mut out = String::with_capacity(html.len());
    let mut rest = html;
    while let Some(at) = rest.find(HREF) {
        let (head, tail) = rest.split_at(at + HREF.len());
        out.push_str(head);
        let end = tail.find('"').unwrap_or(tail.len());
        let url = &tail[..end];
        let (path, anchor) = url
            .split_once('#')
            .map_or((url, None), |(p, a)| (p, Some(a)));
        let relative = !path.contains(':') && !path.starts_with('/');
        if relative && path.ends_with(".md") {
            out.push_str(&html_path(path));
            if let Some(a) = anchor {
                out.push('#');
                out.push_str(a);
            }
        } else {
            out.push_str(url);
        }
        rest = &tail[end..];
    }
    out.push_str(rest);
    out
}

/// `<img src="NAME.svg" alt="…" />` of a figure becomes the SVG inside a labelled span: one
/// pass over the page (a page of a thousand figures is one walk, not a search a figure).
fn inline_figures(html: &str, figures: &[(String, String)]) -> String {
    const OPEN: &str = "<img src=\"";
    let mut by_name: std::collections::HashMap<&str, &str> = std::collections::HashMap::new();
    for (name, svg) in figures {
        by_name.entry(name.as_str()).or_insert(svg.as_str());
    }
    let extra: usize = figures.iter().map(|(_, svg)| svg.len() + 64).sum();
    let mut out = String::with_capacity(html.len() + extra);
    let mut rest = html;
    while let Some(at) = rest.find(OPEN) {
        let tail = &rest[at + OPEN.len()..];
        // The image's name, its alt text and the end of the tag, if it is a figure's.
        let found = tail.find('"').and_then(|q| {
            let svg = by_name.get(tail[..q].strip_suffix(".svg")?)?;
            let after = tail[q..].strip_prefix("\" alt=\"")?;
            let alt_len = after.find('"')?;
            // The tag ends at its `>`, which closes it as `/>`.
            let end = after[alt_len..].find('>')? + alt_len;
            after[..end].ends_with('/').then_some(())?;
            Some((svg, &after[..alt_len], after.len() - end - 1))
        });
        match found {
            Some((svg, alt, left)) => {
                out.push_str(&rest[..at]);
                let floor = figure_floor(svg)
                    .map(|px| format!(" style=\"--figure-min: {px}px\""))
                    .unwrap_or_default();
                out.push_str(&format!(
                    "<span class=\"figure {SCROLL_CLASS}\" role=\"img\" aria-label=\"{alt}\"{floor}>{}</span>",
                    svg_element(svg)
                ));
                rest = &tail[tail.len() - left..];
            }
            None => {
                out.push_str(&rest[..at + OPEN.len()]);
                rest = tail;
            }
        }
    }
    out.push_str(rest);
    out
}

/// The smallest size, in CSS pixels, a figure's label is shown at: a figure is never scaled
/// down further (it scrolls in its box instead).
pub const MIN_LABEL_PX: f64 = 11.0;

/// The narrowest a figure may be shown, in whole pixels: its width scaled so that its smallest
/// `font-size` (the figures' least, [`svg::MIN_FONT`], if it names none) is [`MIN_LABEL_PX`].
/// `None` when the root has no width in pixels.
fn figure_floor(svg: &str) -> Option<u64> {
    let element = svg_element(svg);
    let root = &element[..element.find('>')?];
    let width: f64 = attribute(root, "width")?
        .trim_end_matches("px")
        .parse()
        .ok()?;
    let smallest = element
        .match_indices(" font-size=\"")
        .filter_map(|(i, m)| {
            let v = &element[i + m.len()..];
            v[..v.find('"')?].trim_end_matches("px").parse::<f64>().ok()
        })
        .filter(|&v| v > 0.0)
        .fold(svg::MIN_FONT, f64::min);
    let floor = (width * MIN_LABEL_PX / smallest).ceil();
    (floor.is_finite() && floor > 0.0 && floor < 1e6).then_some(floor as u64)
}

/// The value of `name="…"` in a tag's text.
fn attribute<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let pat = format!(" {name}=\"");
    let v = &tag[tag.find(&pat)? + pat.len()..];
    Some(&v[..v.find('"')?])
}

/// The `<svg>` element of an SVG document, without an XML declaration or doctype.
fn svg_element(svg: &str) -> &str {
    svg.find("<svg").map_or(svg, |i| &svg[i..]).trim_end()
}

/// The parts every layout is given.
struct Parts<'a> {
    lang: Lang,
    title: &'a str,
    book_title: Option<&'a str>,
    root: &'a str,
    style: Style<'a>,
    sidebar: &'a str,
    content: &'a str,
    prevnext: &'a str,
}

/// How a page gets its stylesheet.
enum Style<'a> {
    Link(String),
    Inline(&'a str),
}

fn lang_code(lang: Lang) -> &'static str {
    match lang {
        Lang::En => "en",
    }
}

/// The Content-Security-Policy of every page (defence in depth behind the figures' allowlist
/// and the escaped Markdown): no script, no frame, no form, no request outside the site. The
/// stylesheet and the math font are the site's files; inline styles are the figures' style
/// blocks and a standalone page's stylesheet; images are the site's own.
pub const CSP: &str = "default-src 'none'; style-src 'self' 'unsafe-inline'; font-src 'self'; img-src 'self'; base-uri 'none'; form-action 'none'";

fn layout(templates: &Templates, p: Parts) -> String {
    let Some(custom) = templates.layout() else {
        return LayoutView {
            csp: CSP,
            lang: lang_code(p.lang),
            skip: Words::new(Msg::BookSkip).say(p.lang),
            contents: Words::new(Msg::BookContents).say(p.lang),
            title: p.title,
            book_title: p.book_title,
            style: &p.style,
            sidebar: p.sidebar,
            content: p.content,
            prevnext: p.prevnext,
        }
        .render()
        .expect("the layout template renders");
    };
    // A layout of the author's gets the policy with its stylesheet, which it puts in <head>.
    let csp = format!(
        "<meta http-equiv=\"Content-Security-Policy\" content=\"{}\">\n",
        escape(CSP)
    );
    let style = match &p.style {
        Style::Link(href) => format!("{csp}<link rel=\"stylesheet\" href=\"{}\">", escape(href)),
        Style::Inline(css) => format!("{csp}<style>\n{css}\n</style>"),
    };
    custom.fill(&[
        ("lang", lang_code(p.lang)),
        ("title", &escape(p.title)),
        ("book_title", &escape(p.book_title.unwrap_or(""))),
        ("root", p.root),
        ("style", &style),
        ("sidebar", p.sidebar),
        ("content", p.content),
        ("prevnext", p.prevnext),
    ])
}

/// Text for HTML, escaped exactly as the built-in (askama) templates escape it.
fn escape(s: &str) -> String {
    match askama::filters::escape(s, askama::filters::Html) {
        Ok(safe) => safe.to_string(),
        Err(never) => match never {},
    }
}

#[derive(Template)]
#[template(path = "layout.html")]
struct LayoutView<'a> {
    /// The Content-Security-Policy ([`CSP`]).
    csp: &'a str,
    lang: &'a str,
    /// The skip link's words: the first thing a keyboard reaches.
    skip: String,
    /// The top bar's link to the contents, which follow the page.
    contents: String,
    title: &'a str,
    book_title: Option<&'a str>,
    style: &'a Style<'a>,
    sidebar: &'a str,
    content: &'a str,
    prevnext: &'a str,
}

#[derive(Template)]
#[template(path = "sidebar.html")]
struct SidebarView<'a> {
    root: &'a str,
    book_title: &'a str,
    contents: String,
    items: Vec<Item<'a>>,
}

enum Item<'a> {
    Page(PageLink),
    Chapter(ChapterView<'a>),
}

struct ChapterView<'a> {
    title: &'a str,
    pages: Vec<PageLink>,
}

struct PageLink {
    title: String,
    href: String,
    active: bool,
}

#[derive(Template)]
#[template(path = "prevnext.html")]
struct PrevNextView<'a> {
    root: &'a str,
    previous: String,
    next: String,
    prev: Option<PageLink>,
    following: Option<PageLink>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_and_links() {
        let cases: &[(&str, &str)] = &[
            ("README.md", "index.html"),
            ("dh/scara.md", "dh/scara.html"),
            ("dh/README.md", "dh/index.html"),
        ];
        for (md, html) in cases {
            assert_eq!(html_path(md), *html);
        }
        let html = "<a href=\"dh/x.md#y\">a</a> <a href=\"https://e.org/x.md\">b</a> <a href=\"../README.md\">c</a>";
        assert_eq!(
            rewrite_links(html),
            "<a href=\"dh/x.html#y\">a</a> <a href=\"https://e.org/x.md\">b</a> <a href=\"../index.html\">c</a>"
        );
    }

    #[test]
    fn figures_become_inline_svg() {
        let svg = "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"><circle r=\"1\"/></svg>\n";
        let html = "<p><img src=\"frames.svg\" alt=\"The frames\" /></p>";
        let out = inline_figures(html, &[("frames".into(), svg.into())]);
        assert_eq!(
            out,
            "<p><span class=\"figure scroll\" role=\"img\" aria-label=\"The frames\"><svg xmlns=\"http://www.w3.org/2000/svg\"><circle r=\"1\"/></svg></span></p>"
        );
    }

    #[test]
    fn a_figure_shrinks_only_as_far_as_its_smallest_label_stays_readable() {
        // (the SVG, the narrowest it may be shown)
        let cases: &[(&str, Option<u64>)] = &[
            // 12 px labels, the figures' least: 11/12 of the width.
            (
                "<svg width=\"480.00\" height=\"9\"><text font-size=\"13\">a</text><tspan font-size=\"12.00\">1</tspan></svg>",
                Some(440),
            ),
            (
                "<?xml version=\"1.0\"?>\n<svg width=\"900px\" font-size=\"15\"><text>a</text></svg>",
                Some(825),
            ),
            // A lesson's drawing of 8 px labels is shown larger than its own size.
            (
                "<svg width=\"400\"><text font-size=\"8\">a</text></svg>",
                Some(550),
            ),
            ("<svg viewBox=\"0 0 4 4\"><text>a</text></svg>", None),
            ("<svg width=\"50%\"><text>a</text></svg>", None),
        ];
        for &(svg, floor) in cases {
            assert_eq!(figure_floor(svg), floor, "{svg}");
        }
        let svg = "<svg width=\"480\"><text font-size=\"12\">a</text></svg>";
        let out = inline_figures(
            "<img src=\"f.svg\" alt=\"F\" />",
            &[("f".into(), svg.into())],
        );
        assert_eq!(
            out,
            format!(
                "<span class=\"figure scroll\" role=\"img\" aria-label=\"F\" style=\"--figure-min: 440px\">{svg}</span>"
            )
        );
    }

    #[test]
    fn every_use_of_every_figure_is_inlined_and_nothing_else() {
        let figures = [
            ("a".to_string(), "<svg>A</svg>".to_string()),
            ("b".into(), "<svg>B</svg>".into()),
        ];
        let html = "<img src=\"b.svg\" alt=\"1\" /><img src=\"c.svg\" alt=\"2\" />\
                    <img src=\"a.svg\" alt=\"3\" /><img src=\"a.svg\" alt=\"4\"><img src=\"b.svg\" alt=\"5\" />";
        let span = |alt: &str, svg: &str| {
            format!("<span class=\"figure scroll\" role=\"img\" aria-label=\"{alt}\">{svg}</span>")
        };
        assert_eq!(
            inline_figures(html, &figures),
            format!(
                "{}<img src=\"c.svg\" alt=\"2\" />{}<img src=\"a.svg\" alt=\"4\">{}",
                span("1", "<svg>B</svg>"),
                span("3", "<svg>A</svg>"),
                span("5", "<svg>B</svg>")
            )
        );
    }
}
