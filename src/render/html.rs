//! Markdown (`CommonMark` + tables) with `$…$` / `$$…$$` LaTeX math to an HTML body fragment,
//! with every formula typeset to `MathML` at build time so the book needs no JavaScript.

use pulldown_cmark::{CowStr, Event, Options, Parser, Tag, TagEnd, html};
use pulldown_latex::config::{DisplayMode, RenderConfig};
use pulldown_latex::{Storage, push_mathml};

mod phone;
use phone::{escape_text, hindi_spans, stacked, visible_length};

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
    let events = scroll_boxes(hindi_spans(keep_punctuation(prose_notation(events)?)));
    let mut out = String::with_capacity(md.len() * 4);
    html::push_html(&mut out, events.into_iter());
    Ok(out)
}

/// The class of a box that scrolls sideways (with a shadow on the side that has more) when its
/// contents are wider than the column: the stylesheet's `.scroll`.
pub(crate) const SCROLL_CLASS: &str = "scroll";

/// An inline formula of more characters than this may be wider than a phone's line.
const LONG_INLINE: usize = 24;

/// The classes of display math.
const DISPLAY_CLASS: &str = "math-display scroll";

/// Wide blocks in boxes of their own that scroll: a paragraph that is only display math becomes
/// the display box itself (a block, no longer held to the prose width of a paragraph), and
/// tables and code blocks are wrapped in one.
fn scroll_boxes(events: Vec<Event<'_>>) -> Vec<Event<'_>> {
    let open_display = format!("<span class=\"{DISPLAY_CLASS}\">");
    let mut out: Vec<Event<'_>> = Vec::with_capacity(events.len());
    let mut it = events.into_iter().peekable();
    while let Some(e) = it.next() {
        match e {
            Event::Start(Tag::Paragraph) => {
                let lone_display =
                    matches!(it.peek(), Some(Event::InlineHtml(h)) if h.starts_with(&open_display));
                if !lone_display {
                    out.push(e);
                    continue;
                }
                let Some(Event::InlineHtml(h)) = it.next() else {
                    unreachable!("peeked display math")
                };
                if matches!(it.peek(), Some(Event::End(TagEnd::Paragraph))) {
                    it.next();
                    let inner = &h[open_display.len()..h.len() - "</span>".len()];
                    out.push(Event::InlineHtml(CowStr::from(format!(
                        "<div class=\"{DISPLAY_CLASS}\">{inner}</div>\n"
                    ))));
                } else {
                    out.push(e);
                    out.push(Event::InlineHtml(h));
                }
            }
            Event::Start(Tag::Table(_)) => {
                let mut table = vec![e];
                for e in it.by_ref() {
                    let end = matches!(e, Event::End(TagEnd::Table));
                    table.push(e);
                    if end {
                        break;
                    }
                }
                let (stack, table) = stacked(table);
                let class = if stack { " stack" } else { "" };
                out.push(Event::InlineHtml(CowStr::from(format!(
                    "<div class=\"table {SCROLL_CLASS}{class}\">"
                ))));
                out.extend(table);
                out.push(Event::InlineHtml(CowStr::from("</div>\n")));
            }
            Event::Start(Tag::CodeBlock(_)) => {
                out.push(Event::InlineHtml(CowStr::from(format!(
                    "<div class=\"code {SCROLL_CLASS}\">"
                ))));
                out.push(e);
            }
            Event::End(TagEnd::CodeBlock) => {
                out.push(e);
                out.push(Event::InlineHtml(CowStr::from("</div>\n")));
            }
            e => out.push(e),
        }
    }
    out
}

/// The characters a formula keeps on its line when they follow it.
const TRAILING_PUNCTUATION: &[char] = &[',', '.', ';', ':', '!', '?', ')'];

/// An inline formula and the punctuation right after it (`$x$,`) in one unbreakable span, so
/// that a line never starts with the comma of the formula before it.
fn keep_punctuation(events: Vec<Event<'_>>) -> Vec<Event<'_>> {
    let mut out = Vec::with_capacity(events.len());
    let mut it = events.into_iter().peekable();
    while let Some(e) = it.next() {
        let is_inline_math = matches!(&e, Event::InlineHtml(h)
            if h.starts_with("<math display=\"inline\"") || h.starts_with("<span class=\"math-inline "));
        // (prose notation is inline math too: `<math display="inline" class="notation">`)
        let punct = match (&e, it.peek()) {
            (Event::InlineHtml(_), Some(Event::Text(t))) if is_inline_math => t
                .find(|c: char| !TRAILING_PUNCTUATION.contains(&c))
                .unwrap_or(t.len()),
            _ => 0,
        };
        if punct == 0 {
            out.push(e);
            continue;
        }
        let Some(Event::Text(text)) = it.next() else {
            unreachable!("peeked a text")
        };
        let Event::InlineHtml(math) = e else {
            unreachable!("matched inline math")
        };
        let punctuation = escape_text(&text[..punct]);
        out.push(Event::InlineHtml(CowStr::from(
            match math.strip_suffix("</span>") {
                // A long formula's own box scrolls: the punctuation goes in it, at its end.
                Some(boxed) => format!("{boxed}{punctuation}</span>"),
                None => format!("<span class=\"nowrap\">{math}{punctuation}</span>"),
            },
        )));
        if punct < text.len() {
            out.push(Event::Text(CowStr::from(text[punct..].to_string())));
        }
    }
    out
}

const SUPERSCRIPT_DIGITS: &str = "⁰¹²³⁴⁵⁶⁷⁸⁹";
const SUBSCRIPT_DIGITS: &str = "₀₁₂₃₄₅₆₇₈₉";

/// The digit a Unicode superscript or subscript digit stands for.
fn script_digit(c: char, digits: &str) -> Option<char> {
    digits
        .chars()
        .position(|d| d == c)
        .map(|i| char::from(b'0' + i as u8))
}

/// Notation written in prose with Unicode scripts (`⁰T₄`, `¹D₂`, `⁰T₁·¹T₂`) as the LaTeX of
/// the same formula (`{}^{0}T_{4}`), or `None` when the word is not such notation: single
/// letters with at least one script digit, joined by `·`.
fn notation_latex(word: &str) -> Option<String> {
    let mut out = String::new();
    let mut scripts = 0;
    let mut chars = word.chars().peekable();
    while chars.peek().is_some() {
        let mut sup = String::new();
        while let Some(d) = chars
            .peek()
            .and_then(|&c| script_digit(c, SUPERSCRIPT_DIGITS))
        {
            sup.push(d);
            chars.next();
        }
        let letter = chars.next().filter(|c| c.is_alphabetic())?;
        let mut sub = String::new();
        while let Some(d) = chars
            .peek()
            .and_then(|&c| script_digit(c, SUBSCRIPT_DIGITS))
        {
            sub.push(d);
            chars.next();
        }
        scripts += sup.len() + sub.len();
        if !sup.is_empty() {
            out.push_str(&format!("{{}}^{{{sup}}}"));
        }
        out.push(letter);
        if !sub.is_empty() {
            out.push_str(&format!("_{{{sub}}}"));
        }
        match chars.next() {
            None => break,
            Some('·') if chars.peek().is_some() => out.push_str(" \\cdot "),
            Some(_) => return None,
        }
    }
    (scripts > 0).then_some(out)
}

/// Prose notation (`⁰T₄` in a sentence or a heading) typeset as the inline formula it is, so
/// that it reads in the math font like the same symbol in the formulas. Image descriptions are
/// left as written (they are attribute text).
fn prose_notation(events: Vec<Event<'_>>) -> Result<Vec<Event<'_>>, MathError> {
    let mut out = Vec::with_capacity(events.len());
    let mut in_image = 0usize;
    for e in events {
        match &e {
            Event::Start(Tag::Image { .. }) => in_image += 1,
            Event::End(TagEnd::Image) => in_image -= 1,
            _ => {}
        }
        let text = match &e {
            Event::Text(t) if in_image == 0 => t,
            _ => {
                out.push(e);
                continue;
            }
        };
        let is_word = |c: char| {
            c.is_alphabetic()
                || c == '·'
                || script_digit(c, SUPERSCRIPT_DIGITS).is_some()
                || script_digit(c, SUBSCRIPT_DIGITS).is_some()
        };
        let mut pieces = Vec::new();
        let mut plain = String::new();
        let mut rest = text.as_ref();
        while !rest.is_empty() {
            let start = rest.find(is_word).unwrap_or(rest.len());
            plain.push_str(&rest[..start]);
            rest = &rest[start..];
            let end = rest.find(|c: char| !is_word(c)).unwrap_or(rest.len());
            let word = &rest[..end];
            rest = &rest[end..];
            match notation_latex(word) {
                Some(latex) => {
                    if !plain.is_empty() {
                        pieces.push(Event::Text(CowStr::from(std::mem::take(&mut plain))));
                    }
                    let mathml = latex_to_mathml(&latex, false)?.replacen(
                        "<math display=\"inline\"",
                        "<math display=\"inline\" class=\"notation\"",
                        1,
                    );
                    pieces.push(Event::InlineHtml(CowStr::from(mathml)));
                }
                None => plain.push_str(word),
            }
        }
        if pieces.is_empty() {
            out.push(e);
            continue;
        }
        if !plain.is_empty() {
            pieces.push(Event::Text(CowStr::from(plain)));
        }
        out.extend(pieces);
    }
    Ok(out)
}

fn convert_event(event: Event<'_>) -> Result<Event<'_>, MathError> {
    Ok(match event {
        Event::InlineMath(latex) => {
            let mathml = latex_to_mathml(&latex, false)?;
            if visible_length(&mathml) > LONG_INLINE {
                // Too long for a phone's line, maybe: it scrolls in a box of its own rather
                // than widening the paragraph (math does not break across lines).
                Event::InlineHtml(CowStr::from(format!(
                    "<span class=\"math-inline {SCROLL_CLASS}\">{mathml}</span>"
                )))
            } else {
                Event::InlineHtml(CowStr::from(mathml))
            }
        }
        Event::DisplayMath(latex) => {
            let pieces = side_by_side(&latex);
            let mathml = if pieces.len() > 1 {
                // Formulas side by side wrap onto the next line where the column is too
                // narrow for them, rather than one scrolling the other out of sight.
                let row = pieces
                    .iter()
                    .map(|p| latex_to_mathml(p, true))
                    .collect::<Result<String, _>>()?;
                format!("<span class=\"math-row\">{row}</span>")
            } else {
                latex_to_mathml(&latex, true)?
            };
            Event::InlineHtml(CowStr::from(format!(
                "<span class=\"{DISPLAY_CLASS}\">{mathml}</span>"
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

/// The formulas of a display set side by side with `\quad` or `\qquad` at its top level (not
/// inside braces, an environment or a `\left…\right` pair), each with the punctuation before
/// its gap: `R_x = …, \quad R_y = …` is `R_x = …,` and `R_y = …`. One piece when there is no
/// such gap.
fn side_by_side(latex: &str) -> Vec<&str> {
    let bytes = latex.as_bytes();
    let (mut depth, mut pieces, mut from, mut i) = (0i32, Vec::new(), 0, 0);
    while i < bytes.len() {
        match bytes[i] {
            b'{' => depth += 1,
            b'}' => depth -= 1,
            b'\\' => {
                let name_len = latex[i + 1..]
                    .find(|c: char| !c.is_ascii_alphabetic())
                    .unwrap_or(latex.len() - i - 1);
                let name = &latex[i + 1..i + 1 + name_len];
                match name {
                    // `\{`, `\\` …: a one-character command.
                    "" => i += 1,
                    "begin" | "left" => depth += 1,
                    "end" | "right" => depth -= 1,
                    "quad" | "qquad" if depth == 0 => {
                        pieces.push(latex[from..i].trim());
                        from = i + 1 + name_len;
                    }
                    _ => {}
                }
                i += name_len;
            }
            _ => {}
        }
        i += 1;
    }
    pieces.push(latex[from..].trim());
    pieces.retain(|p| !p.is_empty());
    if pieces.len() < 2 || depth != 0 {
        return vec![latex];
    }
    pieces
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
    let source = plain_parentheses(latex);
    // push_mathml renders parser errors inline as <merror> and carries on, so collect the
    // events first to turn the first error into a hard failure.
    let events = pulldown_latex::Parser::new(&source, &storage)
        .map(|e| e.map(space_as_space))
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
    Ok(signs_as_operators(&mathml.replace("&nbsp;", "\u{a0}")))
}

/// The width of LaTeX's interword space `\ ` (and of `~`): a third of a quad.
const INTERWORD_SPACE_EM: f32 = 0.3333;

/// `\ ` and `~`, which pulldown-latex reads as the text `&nbsp;` (and then escapes, so the page
/// would show the entity), become a space of the interword width.
fn space_as_space(event: pulldown_latex::Event<'_>) -> pulldown_latex::Event<'_> {
    use pulldown_latex::event::{Content, Dimension, DimensionUnit, Event};
    match event {
        Event::Content(Content::Text("&nbsp;")) => Event::Space {
            width: Some(Dimension::new(INTERWORD_SPACE_EM, DimensionUnit::Em)),
            height: None,
            depth: None,
        },
        other => other,
    }
}

/// A sign with nothing on its left (`-s_{1}` in a matrix cell, `= -2`), which pulldown-latex
/// writes as an identifier `<mi>−</mi>`, written as the operator it is, in prefix form (no space
/// between it and its operand).
fn signs_as_operators(mathml: &str) -> String {
    let mut out = mathml.to_string();
    for sign in ['−', '+', '±', '∓'] {
        out = out.replace(
            &format!("<mi>{sign}</mi>"),
            &format!("<mo form=\"prefix\">{sign}</mo>"),
        );
    }
    out
}

/// Commands that make a formula taller than a line: parentheses around them may stretch.
const TALL: &[&str] = &[
    "frac", "dfrac", "tfrac", "cfrac", "binom", "begin", "sum", "prod", "int", "oint", "over",
];

/// `\left(` … `\right)` around contents no taller than a line (`\cos\left(\theta_{1}+\theta_{2}\right)`)
/// become plain parentheses: stretchy fences are for fractions and matrices, and around a line
/// of text they only add space. Pairs that hold a fraction, a matrix or a kept pair stay.
pub(crate) fn plain_parentheses(latex: &str) -> std::borrow::Cow<'_, str> {
    if !latex.contains("\\left") {
        return std::borrow::Cow::Borrowed(latex);
    }
    let bytes = latex.as_bytes();
    let command_at = |i: usize| -> &str {
        let end = latex[i + 1..]
            .find(|c: char| !c.is_ascii_alphabetic())
            .map_or(latex.len(), |k| i + 1 + k);
        &latex[i + 1..end]
    };
    // (position of `\left`, whether a tall command is inside so far)
    let mut open: Vec<(usize, bool)> = Vec::new();
    // (start of `\left(`, start of `\right)`) of the pairs to write plain.
    let mut plain = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] != b'\\' {
            i += 1;
            continue;
        }
        let name = command_at(i);
        match name {
            "" => {
                // `\\`, `\,`, `\{` …: a one-character command.
                i += 2;
                continue;
            }
            "left" => open.push((i, false)),
            "right" => {
                let Some((start, tall)) = open.pop() else {
                    // Unbalanced: leave it to the parser to report.
                    return std::borrow::Cow::Borrowed(latex);
                };
                let round = latex[start + 5..].starts_with('(') && latex[i + 6..].starts_with(')');
                if round && !tall {
                    plain.push((start, i));
                } else if let Some(outer) = open.last_mut() {
                    // A kept pair makes the pair around it tall too.
                    outer.1 = true;
                }
            }
            name if TALL.contains(&name) => {
                if let Some(outer) = open.last_mut() {
                    outer.1 = true;
                }
                // Every enclosing pair holds it.
                for o in &mut open {
                    o.1 = true;
                }
            }
            _ => {}
        }
        i += 1 + name.len();
    }
    if !open.is_empty() {
        return std::borrow::Cow::Borrowed(latex);
    }
    let mut out = latex.to_string();
    let mut cuts: Vec<(usize, usize)> = plain
        .iter()
        .flat_map(|&(l, r)| [(l, l + 5), (r, r + 6)])
        .collect();
    cuts.sort_unstable();
    for (from, to) in cuts.into_iter().rev() {
        out.replace_range(from..to, "");
    }
    std::borrow::Cow::Owned(out)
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
        // A paragraph of display math alone is the display box itself, not held in a <p>.
        assert!(
            html.contains(
                "<p>Before</p>\n<div class=\"math-display scroll\"><math display=\"block\">"
            ),
            "{html}"
        );
        assert!(html.contains("<mtable"), "{html}");
        // Both rows survive, i.e. `\\` reached pulldown-latex intact.
        assert_eq!(html.matches("<mtr").count(), 2, "{html}");
        assert!(html.ends_with("</math></div>\n<p>After</p>\n"), "{html}");
        // Display math sharing a paragraph with text stays a (block) span inside it.
        let html = markdown_to_html("See\n$$x = 1$$\nhere.").unwrap();
        assert!(
            html.starts_with("<p>See\n<span class=\"math-display scroll\"><math"),
            "{html}"
        );
    }

    #[test]
    fn wide_tables_are_stacked_with_their_labels_and_narrow_ones_are_not() {
        // (Markdown, stacked)
        let cases: &[(&str, bool)] = &[
            (
                "| a | b |\n|---|---|\n| a long cell of text, longer than a phone's line | 2 |\n",
                false,
            ),
            ("| i | a | d |\n|---|---|---|\n| 1 | 0 | 0 |\n", false),
            (
                "| Robot | Joints | Source |\n|---|---|---|\n| SCARA | 4: RRPR | Spong, ch. 3 |\n",
                true,
            ),
        ];
        for &(md, stack) in cases {
            let html = markdown_to_html(md).unwrap();
            let class = if stack {
                "table scroll stack"
            } else {
                "table scroll"
            };
            assert!(
                html.starts_with(&format!("<div class=\"{class}\"><table>")),
                "{html}"
            );
            assert_eq!(html.contains("cell-label"), stack, "{html}");
        }
        let html = markdown_to_html(
            "| Joint | $z$ | Source |\n|---|---|---|\n| 1 | $[0, 0, 1]^T$ | the course notes |\n",
        )
        .unwrap();
        assert!(
            html.contains("<td><span class=\"cell-label\">Joint</span><span class=\"cell-value\">1</span></td>"),
            "{html}"
        );
        // A header of math is the label as math.
        assert!(
            html.contains("<td><span class=\"cell-label\"><math display=\"inline\"><mi>z</mi></math></span><span class=\"cell-value\"><math"),
            "{html}"
        );
        assert_eq!(html.matches("<th>").count(), 3, "{html}");
    }

    #[test]
    fn devanagari_is_marked_as_hindi_outside_images_and_code() {
        let html = markdown_to_html(
            "> \"बीच में घूमने से sin का sign change होगा\" — the sine\n\n![पहले](x.svg)\n\n```\nपहले\n```\n",
        )
        .unwrap();
        assert!(
            html.contains("\"<span lang=\"hi\">बीच में घूमने से</span> sin <span lang=\"hi\">का</span> sign change <span lang=\"hi\">होगा</span>\" — the sine"),
            "{html}"
        );
        assert!(html.contains("alt=\"पहले\""), "{html}");
        assert!(html.contains("<code>पहले\n</code>"), "{html}");
        assert_eq!(html.matches("lang=\"hi\"").count(), 3, "{html}");
    }

    #[test]
    fn formulas_side_by_side_are_typeset_apart() {
        // (LaTeX, its pieces)
        let cases: &[(&str, &[&str])] = &[
            (
                "R_x = \\begin{bmatrix} a \\quad b \\end{bmatrix}, \\quad R_y = y",
                &[
                    "R_x = \\begin{bmatrix} a \\quad b \\end{bmatrix},",
                    "R_y = y",
                ],
            ),
            (
                "A c_1 = C, \\qquad A = 1, \\quad B = 2",
                &["A c_1 = C,", "A = 1,", "B = 2"],
            ),
            (
                "\\left( a \\quad b \\right) = \\text{x \\quad y}",
                &["\\left( a \\quad b \\right) = \\text{x \\quad y}"],
            ),
            ("\\{ a \\quad b", &["\\{ a", "b"]),
            ("x \\quadrant", &["x \\quadrant"]),
            ("\\quad x", &["\\quad x"]),
        ];
        for &(latex, pieces) in cases {
            assert_eq!(side_by_side(latex), pieces, "{latex}");
        }
        let html = markdown_to_html("$$\nR_x = 1, \\quad R_y = 2\n$$\n").unwrap();
        assert!(
            html.starts_with("<div class=\"math-display scroll\"><span class=\"math-row\"><math display=\"block\">"),
            "{html}"
        );
        assert_eq!(html.matches("<math").count(), 2, "{html}");
    }

    #[test]
    fn tables_and_code_scroll_in_their_own_box() {
        let html = markdown_to_html("| a |\n|---|\n| 1 |\n\n```\ncode\n```\n").unwrap();
        assert!(
            html.starts_with("<div class=\"table scroll\"><table>"),
            "{html}"
        );
        assert!(html.contains("</table>\n</div>\n"), "{html}");
        assert!(
            html.contains("<div class=\"code scroll\">\n<pre><code>code\n</code></pre>\n</div>"),
            "{html}"
        );
    }

    #[test]
    fn control_space_and_tie_are_spaces_not_entities() {
        for latex in [r"a\ b", r"a~b", r"\text{if } x", r"x \ \text{(revolute)}"] {
            let mathml = latex_to_mathml(latex, false).unwrap();
            assert!(
                !mathml.contains("&amp;") && !mathml.contains("&nbsp;"),
                "{latex}: {mathml}"
            );
            assert!(!mathml.contains('\\'), "{latex}: {mathml}");
        }
        assert!(
            latex_to_mathml(r"a\ b", false)
                .unwrap()
                .contains("<mspace width=\"0.3333em\""),
        );
        // A row break followed by a blank is not a control space.
        let rows =
            latex_to_mathml(r"\begin{aligned} a &= 1 \\ b &= 2 \end{aligned}", true).unwrap();
        assert_eq!(rows.matches("<mtr").count(), 2, "{rows}");
        assert!(!rows.contains("<mspace"), "{rows}");
        // The trailing blank of `\text{if }` is a no-break space character.
        assert!(
            latex_to_mathml(r"\text{if } x", false)
                .unwrap()
                .contains("if\u{a0}")
        );
    }

    #[test]
    fn a_leading_minus_is_a_prefix_operator() {
        let mathml = latex_to_mathml(
            r"\begin{bmatrix} -s_{1} & c_{1} \end{bmatrix} = -2 + x",
            true,
        )
        .unwrap();
        assert!(!mathml.contains("<mi>−</mi>"), "{mathml}");
        assert_eq!(
            mathml.matches("<mo form=\"prefix\">−</mo>").count(),
            2,
            "{mathml}"
        );
        // A minus between two operands stays the binary operator.
        assert!(mathml.contains("<mo>+</mo>"), "{mathml}");
        let binary = latex_to_mathml("a - b", false).unwrap();
        assert!(binary.contains("<mo>−</mo>"), "{binary}");
    }

    #[test]
    fn parentheses_stretch_only_around_tall_contents() {
        // (LaTeX, what it becomes)
        let cases: &[(&str, &str)] = &[
            (
                r"\cos\left(\theta_{1}+\theta_{2}\right)",
                r"\cos(\theta_{1}+\theta_{2})",
            ),
            (r"\left(a\right)^2 + \left(b\right)", r"(a)^2 + (b)"),
            (r"\left(\frac{1}{2}\right)", r"\left(\frac{1}{2}\right)"),
            // A pair around a kept pair is kept; a flat pair inside a tall one is plain.
            (
                r"\left(x \left(\frac{a}{b}\right)\right) \left(\frac{1}{2} (c)\right)",
                r"\left(x \left(\frac{a}{b}\right)\right) \left(\frac{1}{2} (c)\right)",
            ),
            (
                r"\left(\frac{1}{2} \left(c\right)\right)",
                r"\left(\frac{1}{2} (c)\right)",
            ),
            (
                r"\left(\begin{bmatrix} a \\ b \end{bmatrix}\right)",
                r"\left(\begin{bmatrix} a \\ b \end{bmatrix}\right)",
            ),
            // Other fences, arrows and unbalanced input are left alone.
            (
                r"\left[a\right] \leftarrow \rightarrow",
                r"\left[a\right] \leftarrow \rightarrow",
            ),
            (r"\left(a", r"\left(a"),
        ];
        for &(latex, plain) in cases {
            assert_eq!(plain_parentheses(latex), plain, "{latex}");
        }
        let mathml = latex_to_mathml(r"\cos\left(\theta_{1}+\theta_{2}\right)", false).unwrap();
        assert!(!mathml.contains("stretchy=\"true\""), "{mathml}");
    }

    #[test]
    fn punctuation_stays_with_the_formula_before_it() {
        let html = markdown_to_html("with $a_{2}$, $a_{3}$. Then $x$ and $y$).").unwrap();
        assert_eq!(html.matches("<span class=\"nowrap\">").count(), 3, "{html}");
        assert!(
            html.contains("</math>,</span> <span class=\"nowrap\"><math"),
            "{html}"
        );
        assert!(html.contains("</math>.</span> Then <math"), "{html}");
        assert!(html.contains("</math>).</span></p>"), "{html}");
    }

    #[test]
    fn a_long_inline_formula_scrolls_in_its_own_box() {
        let html = markdown_to_html(
            "It is $(x, y) \\mapsto (0.6x + 0.8y - 1.6, 0.8x + 3.2 - 0.6y)$. And $x$ is short.",
        )
        .unwrap();
        assert!(
            html.starts_with(
                "<p>It is <span class=\"math-inline scroll\"><math display=\"inline\">"
            ),
            "{html}"
        );
        // Its punctuation scrolls with it, inside the box.
        assert!(html.contains("</math>.</span> And <math"), "{html}");
        assert_eq!(html.matches("math-inline").count(), 1, "{html}");
    }

    #[test]
    fn prose_notation_is_typeset_as_math() {
        let html = markdown_to_html(
            "## The inverse ²T₁\n\nFind ⁰T₄ = ⁰T₁·¹T₂, not T or x₁y.\n\n![the frame ¹D₂](f.svg)\n",
        )
        .unwrap();
        assert!(
            html.starts_with("<h2>The inverse <math display=\"inline\" class=\"notation\"><msup><mrow></mrow><mrow><mn>2</mn></mrow></msup><msub><mi>T</mi><mrow><mn>1</mn></mrow></msub></math></h2>"),
            "{html}"
        );
        assert!(html.contains("<mo>⋅</mo>"), "{html}");
        assert_eq!(html.matches("<math").count(), 3, "{html}");
        // The comma stays with the product; words and image descriptions stay text.
        assert!(html.contains("</math>,</span> not T or x₁y.</p>"), "{html}");
        assert!(html.contains("alt=\"the frame ¹D₂\""), "{html}");
        assert_eq!(notation_latex("¹D₂").as_deref(), Some("{}^{1}D_{2}"));
        assert_eq!(notation_latex("θ₁₂").as_deref(), Some("θ_{12}"));
        for word in ["Find", "T", "x₁y", "₁", "a·"] {
            assert_eq!(notation_latex(word), None, "{word}");
        }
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
