//! A solution or a page as LaTeX that pdflatex compiles: a fragment (a `\section*` with its
//! steps) for notes written in LaTeX, a whole document (`--standalone`), and the whole book as
//! one document (`book/latex/book.tex`).
//!
//! Every piece of a page's text and math is written by the escaping writer, [`super::tex`]:
//! text escaped, math only through its allowlist of commands (what it refuses, it writes
//! neutralised; the book's checks refuse the page first). A title is text.
//!
//! The engine: the book is printed with LuaLaTeX (HarfBuzz shapes the Hindi, in Lohit
//! Devanagari; the text is Latin Modern). A page's own LaTeX (`--standalone`) has the same
//! preamble and stays pdflatex-compatible: the preamble reads the engine (see [`preamble`]), so
//! under pdflatex a Hindi run prints a note and everything else prints the same. The tests
//! compile each page with pdflatex (fast) and the book with LuaLaTeX, where it must have no box
//! more than 20 pt too wide, no character printed as its code point and its Hindi in Devanagari.
//!
//! The prose's notation is mapped (by [`super::tex::text`] and [`super::tex::math`]): ⁰T₄ or θ₁
//! is written as math (`${}^{0}T_{4}$`, `$\theta_{1}$`), q̇ as `$\dot{q}$`, symbols by a table of
//! LaTeX commands (`−` is `$-$`, `§` is `\S`, `①` is `\circled{1}`), a run of Devanagari is
//! `\hindi{…}`, and any other character outside the table as `\uchar{XXXX}` (its code point,
//! printed visibly). The prose's straight double quotes are the opening and closing ones.
//!
//! What does not fit the line is made to: a display formula is set as it is where it fits,
//! else smaller, else a narrower form of it is set (a wide matrix by its columns, a long sum
//! broken at its signs; `\kxwide`), else it is scaled to the line; a table is as wide as the line,
//! its columns as wide as their cells ask, in the small type, a formula of a cell breaking at
//! its commas and spaces; a code block's long line wraps under itself; a paragraph with a long
//! formula or address is set ragged right. Figures are drawn from their SVG as pictures with
//! their captions (see [`super::picture`]); a figure that cannot be drawn is an error naming
//! its file and element.

use askama::Template;
use pulldown_cmark::{Alignment, Event, HeadingLevel, Options, Parser, Tag, TagEnd};

use super::tex;

mod wide;

use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Cell, Lang, Solution};
use wide::*;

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
pub fn latex(s: &Solution, lang: Lang) -> Result<String, String> {
    let mut steps = Vec::new();
    for st in &s.steps {
        let blocks = (st.blocks.iter())
            .map(|b| block(b, lang))
            .collect::<Result<Vec<_>, _>>()?;
        steps.push(StepView {
            heading: text(&st.heading.say(lang)),
            blocks,
        });
    }
    let view = FragmentView {
        title: tex::line_string(&s.title),
        statement: match s.statement.as_deref() {
            Some(t) => Some(statement(t)?),
            None => None,
        },
        kind: s.kind,
        steps,
    };
    let out = view.render().expect("the fragment template renders");
    Ok(tidy(&out))
}

/// A problem's statement (Markdown: paragraphs, lists, inline math) as LaTeX.
pub(crate) fn statement(md: &str) -> Result<String, String> {
    Ok(markdown(md, Headings::Fragment, &|_| None)?
        .trim()
        .to_string())
}

/// One blank line between blocks, one newline at the end.
fn tidy(s: &str) -> String {
    let mut out = s.to_string();
    while out.contains("\n\n\n") {
        out = out.replace("\n\n\n", "\n\n");
    }
    format!("{}\n", out.trim())
}

/// The packages and macros every fragment needs; `--standalone` and the book start with it.
///
/// The engine is read by the document itself (`\directlua` is LuaTeX's): under LuaLaTeX the
/// text is Latin Modern (OpenType) and Devanagari is `Lohit Devanagari`, shaped by HarfBuzz
/// (luaotfload's `mode=harf`); under pdflatex a Hindi run prints a note instead, and
/// everything else prints the same (every other character the writer writes is a LaTeX
/// command of the Type 1 fonts).
pub fn preamble(class: &str, lang: Lang) -> String {
    let hindi = text(&Words::new(Msg::LatexHindi).say(lang));
    format!(
        "\\documentclass[11pt]{{{class}}}\n\
         % LuaLaTeX sets the Hindi in Devanagari; pdflatex prints a note for it.\n\
         \\ifdefined\\directlua\n\
         % pdfTeX's literal (the figures' strokes) as LuaTeX's.\n\
         \\protected\\def\\pdfliteral{{\\pdfextension literal}}\n\
         % Devanagari in Lohit Devanagari, shaped by HarfBuzz; bold made heavier, no italic.\n\
         \\DeclareFontFamily{{TU}}{{kxdeva}}{{}}\n\
         \\DeclareFontShape{{TU}}{{kxdeva}}{{m}}{{n}}{{<-> s*[0.92] {DEVA}}}{{}}\n\
         \\DeclareFontShape{{TU}}{{kxdeva}}{{bx}}{{n}}{{<-> s*[0.92] {DEVA};embolden=1.5}}{{}}\n\
         \\DeclareFontShape{{TU}}{{kxdeva}}{{b}}{{n}}{{<-> ssub * kxdeva/bx/n}}{{}}\n\
         \\DeclareFontShape{{TU}}{{kxdeva}}{{m}}{{it}}{{<-> ssub * kxdeva/m/n}}{{}}\n\
         \\DeclareFontShape{{TU}}{{kxdeva}}{{m}}{{sl}}{{<-> ssub * kxdeva/m/n}}{{}}\n\
         \\DeclareFontShape{{TU}}{{kxdeva}}{{bx}}{{it}}{{<-> ssub * kxdeva/bx/n}}{{}}\n\
         \\DeclareFontShape{{TU}}{{kxdeva}}{{bx}}{{sl}}{{<-> ssub * kxdeva/bx/n}}{{}}\n\
         \\DeclareRobustCommand{{\\hindi}}[1]{{{{\\fontfamily{{kxdeva}}\\selectfont #1}}}}\n\
         \\else\n\
         \\usepackage[utf8]{{inputenc}}\n\
         \\DeclareRobustCommand{{\\hindi}}[1]{{\\textit{{{hindi}}}}}\n\
         \\fi\n\
         \\usepackage{{amsmath}}\n\
         \\usepackage{{amssymb}}\n\
         \\usepackage{{array}}\n\
         \\usepackage{{longtable}}\n\
         \\usepackage{{graphicx}}\n\
         \\usepackage[margin=2cm]{{geometry}}\n\
         \\setlength{{\\parindent}}{{0pt}}\n\
         \\setlength{{\\parskip}}{{0.5em}}\n\
         \\setlength{{\\emergencystretch}}{{2em}}\n\
         % The list bullet from the math fonts (the text one would be a bitmap font).\n\
         \\renewcommand{{\\labelitemi}}{{$\\bullet$}}\n\
         % A digit in a circle (the notes' numbered steps), from Type 1 glyphs.\n\
         \\providecommand{{\\circled}}[1]{{\\mbox{{\\ooalign{{$\\bigcirc$\\cr\\hidewidth\\footnotesize#1\\hidewidth\\cr}}}}}}\n\
         % A character the fonts have no glyph for, by its code point.\n\
         \\providecommand{{\\uchar}}[1]{{\\textsf{{[U+#1]}}}}\n\
         % A code block: a paragraph a line, a long line wrapped under itself, indented.\n\
         \\newenvironment{{kxcode}}{{\\par\\smallskip\\ttfamily\\raggedright\\setlength{{\\parskip}}{{0pt}}\\everypar{{\\hangindent=2em\\hangafter=1\\relax}}}}{{\\par\\smallskip}}\n\
         % Display math: as it is where it fits the line, else the largest of the smaller sizes\n\
         % that fits, else scaled to the line from the smallest.\n\
         \\newsavebox{{\\kxbox}}\n\
         % A formula of a table's cell: scaled to the column if it is wider.\n\
         \\newcommand{{\\kxfit}}[1]{{\\sbox{{\\kxbox}}{{#1}}\\ifdim\\wd\\kxbox>\\linewidth\\resizebox{{\\linewidth}}{{!}}{{\\usebox{{\\kxbox}}}}\\else\\usebox{{\\kxbox}}\\fi}}\n\
         \\newcommand{{\\kxfits}}[2]{{\\sbox{{\\kxbox}}{{#1$\\displaystyle #2$}}\\ifdim\\wd\\kxbox>\\linewidth\\relax}}\n\
         \\newcommand{{\\kxdisplay}}[1]{{%\n\
         \\kxfits{{}}{{#1}}\\else\\[#1\\]\\expandafter\\kxskip\\fi\n\
         \\kxfits{{\\small}}{{#1}}\\else\\[\\usebox{{\\kxbox}}\\]\\expandafter\\kxskip\\fi\n\
         \\kxfits{{\\footnotesize}}{{#1}}\\else\\[\\usebox{{\\kxbox}}\\]\\expandafter\\kxskip\\fi\n\
         \\kxfits{{\\scriptsize}}{{#1}}\\else\\[\\usebox{{\\kxbox}}\\]\\expandafter\\kxskip\\fi\n\
         \\[\\resizebox{{\\linewidth}}{{!}}{{\\usebox{{\\kxbox}}}}\\]\\kxend}}\n\
         \\def\\kxskip#1\\kxend{{}}\\let\\kxend\\relax\n\
         % A long display and a narrower form of it: the narrower where the long one would not\n\
         % fit the line in the footnote size.\n\
         \\newcommand{{\\kxwide}}[2]{{\\kxfits{{\\footnotesize}}{{#1}}#2\\else\\kxdisplay{{#1}}\\fi}}\n\
         {}",
        super::picture::preamble()
    )
}

/// The Devanagari font (luaotfload's file lookup and features), for [`preamble`].
const DEVA: &str = "file:Lohit-Devanagari.ttf:mode=harf;script=deva;language=hin";

/// A whole document around a fragment or a page: `\documentclass{article}` … `\end{document}`.
pub fn standalone(body: &str, lang: Lang) -> String {
    format!(
        "{}\n\\begin{{document}}\n\n{}\n\\end{{document}}\n",
        preamble("article", lang),
        body.trim()
    )
}

/// How a page's Markdown headings become LaTeX.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) enum Headings {
    /// A page alone: `#` is `\section*`, `##` `\subsection*`, deeper `\subsubsection*`.
    Fragment,
    /// A page of the book: `#` is a numbered `\section` (in the table of contents).
    Book,
    /// A page that is a chapter of the book (the verification details): `#` is `\chapter`,
    /// `##` `\section*`, deeper `\subsection*`.
    Chapter,
    /// The introduction, under the book's title page: its `#` (the title) is left out.
    Introduction,
}

/// The SVG of a page's image (its link as written), if there is one.
pub type Figures<'a> = dyn Fn(&str) -> Option<String> + 'a;

/// A lesson's (or any page's) Markdown as a LaTeX fragment; its images are looked up by
/// `figures` and drawn (see [`super::picture`]). An image that is missing or not translated is a
/// located error.
pub fn page(md: &str, figures: &Figures) -> Result<String, String> {
    markdown(md, Headings::Fragment, figures)
}

/// The parts of the book, for [`book`]: Markdown pages, in reading order.
pub struct BookParts<'a> {
    /// The book's title.
    pub title: &'a str,
    /// The title of the introduction.
    pub introduction_title: &'a str,
    /// The introduction, Markdown.
    pub introduction: &'a str,
    /// Each chapter's title and its pages: (its folder, its Markdown).
    pub chapters: Vec<(&'a str, Vec<(&'a str, &'a str)>)>,
    /// Pages after the chapters, each a chapter of its own.
    pub appendix: Vec<&'a str>,
    /// The SVG of a figure by its path in the book (`<folder>/<name>.svg`).
    pub figures: &'a Figures<'a>,
}

/// The whole book as one LaTeX document (`book/latex/book.tex`): a title, the table of
/// contents, the introduction, a `\chapter` a chapter with a `\section` a page, then the
/// appendix pages.
pub fn book(parts: &BookParts, lang: Lang) -> Result<String, String> {
    let mut out = preamble("report", lang);
    out.push_str(&format!(
        "\\title{{{}}}\n\\author{{}}\n\\date{{}}\n\n\\begin{{document}}\n\\maketitle\n\\tableofcontents\n\n",
        tex::line_string(parts.title)
    ));
    let intro = tex::line_string(parts.introduction_title);
    out.push_str(&format!(
        "\\chapter*{{{intro}}}\n\\addcontentsline{{toc}}{{chapter}}{{{intro}}}\n\n"
    ));
    let top = |url: &str| (parts.figures)(url);
    out.push_str(&markdown(parts.introduction, Headings::Introduction, &top)?);
    for (title, pages) in &parts.chapters {
        out.push_str(&format!("\n\\chapter{{{}}}\n\n", tex::line_string(title)));
        for (folder, page) in pages {
            let beside = |url: &str| (parts.figures)(&format!("{folder}/{url}"));
            out.push_str(&markdown(page, Headings::Book, &beside)?);
            out.push('\n');
        }
    }
    for page in &parts.appendix {
        out.push('\n');
        out.push_str(&markdown(page, Headings::Chapter, &top)?);
    }
    out.push_str("\n\\end{document}\n");
    Ok(tidy(&out))
}

/// How the LaTeX writer reads a page's Markdown.
const MARKDOWN: Options = Options::ENABLE_MATH
    .union(Options::ENABLE_TABLES)
    .union(Options::ENABLE_STRIKETHROUGH);

/// The first formula of a page's Markdown that the TeX allowlist refuses (see [`tex`]): the
/// formula as the page writes it (a display formula trimmed) and why. The LaTeX writer would
/// write it neutralised; the book's checks refuse the page instead.
pub(crate) fn refused_math(md: &str) -> Option<(String, tex::Refusal)> {
    Parser::new_ext(md, MARKDOWN).find_map(|event| {
        let m = match &event {
            Event::InlineMath(m) => m.as_ref(),
            Event::DisplayMath(m) => m.trim(),
            _ => return None,
        };
        tex::check_math(m).err().map(|r| (m.to_string(), r))
    })
}

/// A Markdown page (a lesson, the introduction, a problem's page in the book) as LaTeX.
pub(crate) fn markdown(md: &str, headings: Headings, figures: &Figures) -> Result<String, String> {
    let opts = MARKDOWN;
    let mut w = Writer {
        out: String::new(),
        headings,
        lists: Vec::new(),
        table: None,
        image: None,
        code: None,
        figures,
        error: None,
        paragraph: None,
    };
    for event in Parser::new_ext(md, opts) {
        w.event(event);
    }
    match w.error {
        Some(e) => Err(e),
        None => Ok(tidy(&w.out)),
    }
}

struct Table {
    align: Vec<Alignment>,
    /// The rows read, each with whether it is the head.
    rows: Vec<(Vec<String>, bool)>,
    row: Vec<String>,
    cell: String,
    head: bool,
}

struct Writer<'f> {
    out: String,
    headings: Headings,
    /// Ordered (`enumerate`) or not, a list per level.
    lists: Vec<bool>,
    table: Option<Table>,
    /// The alt text of the figure being read.
    image: Option<(String, String)>,
    /// The lines of the code block being read.
    code: Option<String>,
    /// The SVG of an image by its link.
    figures: &'f Figures<'f>,
    /// The first image that could not be drawn.
    error: Option<String>,
    /// The paragraph of the page being read: where it starts in `out`, and whether it holds
    /// what a justified line cannot break well (a long formula, a long word such as an
    /// address), so that it is set ragged right.
    paragraph: Option<(usize, bool)>,
}

impl Writer<'_> {
    /// The paragraph being read is set ragged right (outside tables and captions).
    fn ragged(&mut self) {
        if self.table.is_none()
            && self.image.is_none()
            && let Some((_, ragged)) = &mut self.paragraph
        {
            *ragged = true;
        }
    }

    /// Where inline text goes: the table cell, the figure's alt text, or the page.
    fn sink(&mut self) -> &mut String {
        if let Some((_, alt)) = &mut self.image {
            return alt;
        }
        if let Some(t) = &mut self.table {
            return &mut t.cell;
        }
        &mut self.out
    }

    fn event(&mut self, event: Event<'_>) {
        if let Some(code) = &mut self.code {
            match event {
                Event::Text(t) => code.push_str(&t),
                Event::End(TagEnd::CodeBlock) => {
                    let code = self.code.take().unwrap_or_default();
                    let lines: Vec<String> = code
                        .trim_end()
                        .lines()
                        .map(|l| {
                            // Leading spaces (the indentation) are ties; a space after a word
                            // is one a long line may break at. Words are escaped each alone
                            // (a space inside an escape's argument stays what it was).
                            // A dollar in math: the typewriter's text dollar is a bitmap font's.
                            let body = l.trim_start_matches(' ');
                            let indent = "~".repeat(l.len() - body.len());
                            let words: Vec<String> = (body.split(' '))
                                .map(|w| tex::text_string(w).replace("\\$", "$\\$$"))
                                .collect();
                            // A blank line holds a tie (an empty paragraph would vanish).
                            if l.is_empty() {
                                "~".to_string()
                            } else {
                                format!("{indent}{}", words.join("\\ "))
                            }
                        })
                        .collect();
                    self.out.push_str(&format!(
                        "\n\n\\begin{{kxcode}}\n{}\\par\n\\end{{kxcode}}\n\n",
                        lines.join("\\par\n")
                    ));
                }
                _ => {}
            }
            return;
        }
        match event {
            Event::Start(tag) => self.start(tag),
            Event::End(tag) => self.end(tag),
            Event::Text(t) => {
                let mut s = String::new();
                let before = self.sink().chars().next_back();
                if t.split_whitespace().any(|w| w.chars().count() > LONG_WORD) {
                    self.ragged();
                }
                tex::text(&mut s, &curly_quotes(&t, before));
                self.sink().push_str(&break_after_slashes(&s));
            }
            Event::Code(c) => {
                if c.split_whitespace().any(|w| w.chars().count() > LONG_WORD) {
                    self.ragged();
                }
                let mut s = String::new();
                tex::text(&mut s, &c);
                let s = format!("\\texttt{{{}}}", break_after_slashes(&s));
                self.sink().push_str(&s);
            }
            Event::InlineMath(m) => {
                if self.image.is_some() || (self.table.is_none() && line_len(&m) <= LONG_INLINE) {
                    tex::push_math(self.sink(), &tex::math_string(&m));
                } else {
                    // In a table's narrow column, or long in a line of prose, a formula may
                    // break where it has a space or a comma at its top level: each piece its
                    // own formula. In a table a row vector transposed is set as the column
                    // it is, and a matrix too wide for the column is scaled to it.
                    let table = self.table.is_some();
                    let m = if table {
                        column_vector(&m)
                    } else {
                        m.to_string()
                    };
                    let pieces: Vec<String> = breakable_pieces(&m)
                        .iter()
                        .map(|p| {
                            let mut s = String::new();
                            tex::push_math(&mut s, &tex::math_string(p));
                            if table && p.contains("\\begin") {
                                s = format!("\\kxfit{{{s}}}");
                            }
                            s
                        })
                        .collect();
                    self.sink().push_str(&pieces.join(" "));
                    self.ragged();
                }
            }
            Event::DisplayMath(m) => {
                let s = format!("\n{}\n", display(&tex::math_string(m.trim())));
                self.sink().push_str(&s);
            }
            Event::SoftBreak => self.sink().push('\n'),
            Event::HardBreak => self.sink().push_str("\\\\\n"),
            Event::Rule => self.out.push_str("\n\n\\medskip\\hrule\\medskip\n\n"),
            // Raw HTML, footnotes and task boxes are not in the book's pages.
            _ => {}
        }
    }

    fn start(&mut self, tag: Tag<'_>) {
        match tag {
            Tag::Paragraph => {
                self.sink().push_str("\n\n");
                if self.table.is_none() && self.image.is_none() {
                    self.paragraph = Some((self.out.len(), false));
                }
            }
            Tag::Heading { .. } => self.out.push_str("\n\n"),
            Tag::BlockQuote(_) => self.out.push_str("\n\n\\begin{quote}\n"),
            Tag::CodeBlock(_) => self.code = Some(String::new()),
            Tag::List(first) => {
                self.lists.push(first.is_some());
                let env = if first.is_some() {
                    "enumerate"
                } else {
                    "itemize"
                };
                self.out.push_str(&format!("\n\n\\begin{{{env}}}\n"));
            }
            Tag::Item => self.out.push_str("\n\\item "),
            Tag::Table(align) => {
                self.table = Some(Table {
                    align,
                    rows: Vec::new(),
                    row: Vec::new(),
                    cell: String::new(),
                    head: false,
                });
            }
            Tag::TableHead => {
                if let Some(t) = &mut self.table {
                    t.head = true;
                }
            }
            Tag::Emphasis => self.sink().push_str("\\emph{"),
            Tag::Strong => self.sink().push_str("\\textbf{"),
            Tag::Strikethrough => self.sink().push('{'),
            Tag::Image { dest_url, .. } => self.image = Some((dest_url.to_string(), String::new())),
            _ => {}
        }
    }

    fn end(&mut self, tag: TagEnd) {
        match tag {
            TagEnd::Paragraph => {
                if let Some((start, true)) = self.paragraph.take()
                    && start <= self.out.len()
                {
                    self.out.insert_str(start, "\\begingroup\\raggedright\n");
                    self.out.push_str("\\par\\endgroup");
                }
                self.sink().push_str("\n\n");
            }
            TagEnd::Heading(level) => {
                // The heading's text is what was written since the heading began.
                let start = self.out.rfind("\n\n").map_or(0, |i| i + 2);
                let title = self.out[start..].trim().to_string();
                self.out.truncate(start);
                let command = match (level, self.headings) {
                    (HeadingLevel::H1, Headings::Introduction) => continue_without(),
                    (HeadingLevel::H1, Headings::Book) => "\\section",
                    (HeadingLevel::H1, Headings::Fragment) => "\\section*",
                    (HeadingLevel::H1, Headings::Chapter) => "\\chapter",
                    (HeadingLevel::H2, Headings::Chapter | Headings::Introduction) => "\\section*",
                    (HeadingLevel::H2, _) => "\\subsection*",
                    (_, Headings::Chapter | Headings::Introduction) => "\\subsection*",
                    _ => "\\subsubsection*",
                };
                if !command.is_empty() {
                    self.out.push_str(&format!("{command}{{{title}}}\n\n"));
                }
            }
            TagEnd::BlockQuote(_) => self.out.push_str("\n\\end{quote}\n\n"),
            TagEnd::List(_) => {
                let ordered = self.lists.pop().unwrap_or(false);
                let env = if ordered { "enumerate" } else { "itemize" };
                self.out.push_str(&format!("\n\\end{{{env}}}\n\n"));
            }
            TagEnd::TableCell => {
                if let Some(t) = &mut self.table {
                    let cell = std::mem::take(&mut t.cell);
                    t.row.push(cell.trim().to_string());
                }
            }
            TagEnd::TableHead | TagEnd::TableRow => {
                if let Some(t) = &mut self.table {
                    let mut row = std::mem::take(&mut t.row);
                    row.resize(t.align.len(), String::new());
                    let head = std::mem::replace(&mut t.head, false);
                    t.rows.push((row, head));
                }
            }
            TagEnd::Table => {
                if let Some(t) = self.table.take() {
                    self.out.push_str(&table(&t.align, &t.rows));
                }
            }
            TagEnd::Emphasis | TagEnd::Strong | TagEnd::Strikethrough => self.sink().push('}'),
            TagEnd::Image => {
                if let Some((url, alt)) = self.image.take() {
                    match (self.figures)(&url) {
                        None => {
                            self.error.get_or_insert(format!(
                                "the figure {url} is not found beside the page"
                            ));
                        }
                        Some(svg) => match figure(&url, &svg, alt.trim()) {
                            Ok(tex) => self.sink().push_str(&tex),
                            Err(e) => {
                                self.error.get_or_insert(e);
                            }
                        },
                    }
                }
            }
            _ => {}
        }
    }
}

/// Text (LaTeX) that a line may break in after each slash (a path, an address).
fn break_after_slashes(s: &str) -> String {
    s.replace('/', "/\\allowbreak{}")
}

/// The prose's straight double quotes as the opening and closing ones: opening at the start
/// or after a space or an opening bracket or dash (`before` is the character written before
/// the text), else closing. Code keeps its straight quotes.
fn curly_quotes(s: &str, before: Option<char>) -> String {
    let mut out = String::with_capacity(s.len());
    let mut prev = before;
    for c in s.chars() {
        if c == '"' {
            let opening =
                prev.is_none_or(|p| p.is_whitespace() || "([{\u{2014}\u{2013}/".contains(p));
            out.push(if opening { '\u{201C}' } else { '\u{201D}' });
        } else {
            out.push(c);
        }
        prev = Some(c);
    }
    out
}

/// No heading command: the heading is left out.
fn continue_without() -> &'static str {
    ""
}

/// A figure drawn as a picture with its caption (the alt text, LaTeX) under it; or why not,
/// naming the figure's file, the line and column of the element and what it is.
fn figure(file: &str, svg: &str, alt_latex: &str) -> Result<String, String> {
    super::picture::picture(svg, alt_latex).map_err(|e| format!("{file}:{e}"))
}

/// Prose with inline math (catalog words): LaTeX specials outside `$…$` escaped, the notation
/// and symbols mapped (see the module's text), `**bold**` as \textbf and `*emphasis*` as \emph.
pub(crate) fn text(s: &str) -> String {
    let mut out = String::new();
    let mut bold = false;
    let mut emph = false;
    let mut rest = s;
    while let Some(c) = rest.chars().next() {
        if c == '$' {
            // An inline formula up to the next `$`.
            let body = &rest[1..];
            let end = body.find('$').unwrap_or(body.len());
            tex::push_math(&mut out, &tex::math_string(&body[..end]));
            rest = body.get(end + 1..).unwrap_or("");
            continue;
        }
        if let Some(after) = rest.strip_prefix("**") {
            out.push_str(if bold { "}" } else { "\\textbf{" });
            bold = !bold;
            rest = after;
            continue;
        }
        if c == '*' {
            out.push_str(if emph { "}" } else { "\\emph{" });
            emph = !emph;
            rest = &rest[1..];
            continue;
        }
        // Plain text up to the next `$` or `*`.
        let end = rest.find(['$', '*']).unwrap_or(rest.len());
        let plain = curly_quotes(&rest[..end], out.chars().next_back());
        tex::text(&mut out, &plain);
        rest = &rest[end..];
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
        Cell::Math(m) => {
            let mut s = String::new();
            tex::push_math(&mut s, &tex::math_string(m));
            s
        }
    }
}

pub(crate) fn block(b: &Block, lang: Lang) -> Result<String, String> {
    Ok(match b {
        Block::Text(w) => text(&w.say(lang)),
        Block::Math(m) => display(&tex::math_string(&super::markdown::one_row_a_line(m))),
        Block::MathWords { tex, words } => {
            let tex = crate::solution::math_words(tex, words, lang);
            display(&tex::math_string(&super::markdown::one_row_a_line(&tex)))
        }
        Block::Table { head, rows } => {
            let mut out = format!("\\begin{{longtable}}{{{}}}\n", "l".repeat(head.len()));
            let line = |cells: Vec<String>| format!("{} \\\\\n", cells.join(" & "));
            out.push_str(&line(head.iter().map(|c| cell(c, lang)).collect()));
            out.push_str("\\hline\n\\endhead\n");
            for r in rows {
                out.push_str(&line(r.iter().map(|c| cell(c, lang)).collect()));
            }
            out.push_str("\\end{longtable}");
            out
        }
        Block::Figure { name, alt, figure } => {
            let mut alt_tex = String::new();
            tex::text(&mut alt_tex, &alt.say(lang));
            let svg = super::svg::svg(figure, lang);
            self::figure(&format!("{name}.svg"), &svg, &alt_tex)?
        }
        Block::Legend(entries) => {
            let items: Vec<String> = entries
                .iter()
                .map(|e| {
                    format!(
                        "  \\item ${} = {}$",
                        tex::math_string(&e.latex),
                        tex::math_string(&e.definition)
                    )
                })
                .collect();
            format!("\\begin{{itemize}}\n{}\n\\end{{itemize}}", items.join("\n"))
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_keep_math_and_emphasis() {
        assert_eq!(
            text("**Exact.** Frame $\\lbrace 1 \\rbrace$ at 90° is *moved*"),
            "\\textbf{Exact.} Frame $\\lbrace 1 \\rbrace$ at 90$^{\\circ}$ is \\emph{moved}"
        );
    }

    #[test]
    fn a_page_of_markdown_becomes_latex() {
        let md = "# Title ⁰T₁\n\nSome *text* with $x_1$ and `code`.\n\n$$\nA = \\begin{bmatrix}\n1 & 2\n\\end{bmatrix}\n$$\n\n- one\n- two\n\n| a | b |\n|---|---|\n| $1$ | x |\n\n![A figure](arm.svg)\n";
        let arm = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 10 10\"><line x1=\"0\" y1=\"0\" x2=\"10\" y2=\"10\" stroke=\"currentColor\"/><text x=\"1\" y=\"2\">θ₁ &amp; 50%</text></svg>";
        let figures = |url: &str| (url == "arm.svg").then(|| arm.to_string());
        let tex = markdown(md, Headings::Book, &figures).expect("the figure is drawn");
        assert!(tex.starts_with("\\section{Title ${}^{0}T_{1}$}"), "{tex}");
        assert!(
            tex.contains("Some \\emph{text} with $x_1$ and \\texttt{code}."),
            "{tex}"
        );
        assert!(
            tex.contains("\\kxdisplay{\nA = \\begin{bmatrix}\n1 & 2\n\\end{bmatrix}\n}"),
            "{tex}"
        );
        assert!(
            tex.contains("\\begin{itemize}\n\n\\item one\n\\item two\n\\end{itemize}"),
            "{tex}"
        );
        assert!(
            tex.contains("a & b \\\\\n\\hline\n\\endhead\n$1$ & x \\\\\n\\end{longtable}"),
            "{tex}"
        );
        assert!(tex.contains("\\begin{picture}(10,10)"), "{tex}");
        assert!(tex.contains("0 10 m 10 0 l "), "{tex}");
        // A label's Unicode and specials as the prose's.
        assert!(tex.contains("{$\\theta_{1}$ \\& 50\\%}"), "{tex}");
        assert!(tex.contains("{\\small A figure}\n\\end{center}"), "{tex}");
    }

    #[test]
    fn a_blank_line_of_a_code_block_is_a_line_of_its_own() {
        // `\\` may not end an empty line in LaTeX ("There's no line here to end").
        let tex = markdown(
            "```toml\na = 1\n\n[b]\nc = \"$x$\"\n```\n",
            Headings::Book,
            &|_| None,
        )
        .unwrap();
        // A line a paragraph (a long one wraps, indented), a space between words one a line
        // may break at.
        assert!(tex.contains("a\\ =\\ 1\\par\n~\\par\n[b]\\par"), "{tex}");
        // A dollar of a code block is set in math (the typewriter's is a bitmap font's).
        assert!(tex.contains("c\\ =\\ \"$\\$$x$\\$$\""), "{tex}");
    }

    #[test]
    fn a_wide_matrix_has_its_columns_and_a_long_sum_its_lines() {
        let wide = format!(
            "{{}}^{{0}}T_{{1}} = \\begin{{bmatrix}} {} \\end{{bmatrix}}",
            ["c_{1} + s_{1} + c_{2} + s_{2} + c_{3} + s_{3} + c_{4}"; 3].join(" & ")
        );
        let d = display(&wide);
        assert!(d.starts_with("\\kxwide{"), "{d}");
        assert!(
            d.contains("\\kxdisplay{\n\\text{column 3 of }{}^{0}T_{1} = \\begin{bmatrix}"),
            "{d}"
        );
        let sum = (1..=30)
            .map(|i| format!("a_{{{i}}}"))
            .collect::<Vec<_>>()
            .join(" + ");
        let d = display(&format!("x = {sum}"));
        assert!(d.contains("\\begin{aligned}\nx &= a_{1}"), "{d}");
        assert!(d.contains("\\\\\n&\\quad + a_{"), "{d}");
        // A short formula is set as it is.
        assert_eq!(display("x = 1"), "\\kxdisplay{\nx = 1\n}");
        // In a table a row vector transposed is the column it is.
        assert_eq!(
            column_vector("\\begin{bmatrix} a & b \\end{bmatrix}^{T}"),
            "\\begin{bmatrix} a \\\\ b \\end{bmatrix}"
        );
        assert_eq!(breakable_pieces("a, b\\enspace (c)"), ["a,", "b", "(c)"]);
        assert_eq!(curly_quotes("say \"so\"", None), "say \u{201C}so\u{201D}");
    }

    #[test]
    fn a_figure_missing_or_not_translated_is_a_located_error() {
        let md = "Text.\n\n![A figure](arm.svg)\n";
        let e = markdown(md, Headings::Book, &|_| None).expect_err("no figure");
        assert!(e.contains("arm.svg"), "{e}");
        let bad = |_: &str| {
            Some("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 1 1\">\n<foreignObject/></svg>".to_string())
        };
        let e = markdown(md, Headings::Book, &bad).expect_err("not translated");
        assert!(e.starts_with("arm.svg:2:1: "), "{e}");
        assert!(e.contains("<foreignObject>"), "{e}");
    }
}
