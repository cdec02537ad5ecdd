//! Every SVG the book ships, checked by one allowlist and written again from the parsed tree.
//!
//! A lesson's drawing is someone else's file: it is parsed as XML (no DTD, so no entities but
//! XML's five and character references), every element, attribute and value is checked
//! against what a figure needs and what [`crate::render::picture`] draws in print, and the
//! drawing is written anew from the parsed tree, so that nothing the parser read differently
//! from a browser survives: only allowed names, values that match their grammar, and text
//! escaped. The drawing is then given the figures' shared style (the class `kx-fig`, the
//! style block and the paper behind it) and translated to a LaTeX picture once, so that a
//! drawing the PDF cannot draw is refused here too: one verdict for `check`, `solve` (every
//! format) and `build`. Anything else is refused with the place in the author's own file, the
//! element or attribute, what is allowed and a hint.
//!
//! The allowlist (`ELEMENTS`, [`PRESENTATION`] and each element's geometry):
//! - elements: `svg` (the root only), `g`, `title`, `desc`, `line`, `polyline`, `polygon`,
//!   `path`, `circle`, `ellipse`, `rect`, `text`, `tspan` (in a `text`), and `style` only as
//!   the shared style block of a figure the book wrote (dropped and written again);
//! - attributes: the geometry of each element, and on every drawing element the presentation
//!   attributes (the CSS properties a figure sets, as attributes: paint, stroke, opacity,
//!   font, anchor) with `class` and `transform` (`translate` only);
//! - no CSS of the author's: no `style` attribute, no `<style>` of their own, so no `url()`,
//!   no `@import`, no escapes; no link of any kind (`href`, `xlink:href`), no `id`, no event
//!   attribute, no attribute in a namespace, no animation, no foreign content, no processing
//!   instruction. Numbers are finite and at most [`MAX_NUMBER`] in size.

use std::fmt::Write as _;
use std::ops::Range;

pub use crate::render::svg::number::MAX_NUMBER;
use crate::render::svg::number::number;
use crate::render::svg::style::STYLE;

mod allowlist;

use allowlist::{Element, element, value_of};
pub use allowlist::{PRESENTATION, Value, attributes_of, element_names};

/// The SVG namespace: the only one an element may be in.
pub const SVG_NS: &str = "http://www.w3.org/2000/svg";

/// The deepest nesting of elements a figure may have.
pub const MAX_DEPTH: usize = 32;

/// Why a drawing is refused: where in the author's text (a byte range), what, what is
/// allowed, and a hint.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SvgError {
    /// The bytes of the author's text in error.
    pub range: Range<usize>,
    /// What is refused.
    pub message: String,
    /// What is allowed.
    pub expected: String,
    /// How to fix it.
    pub hint: String,
}

impl std::fmt::Display for SvgError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} (expected {})", self.message, self.expected)
    }
}

/// A drawing checked against the allowlist and written again in the figures' shared style,
/// ready to be inlined in a page, copied beside the Markdown and drawn in print; or why not,
/// located in `svg` (the author's text).
pub fn sanitise(svg: &str) -> Result<String, SvgError> {
    checked(svg).map_err(|mut e| {
        let end = e.range.end.min(svg.len());
        e.range = e.range.start.min(end)..end;
        e
    })
}

fn checked(svg: &str) -> Result<String, SvgError> {
    let doc = parse(svg)?;
    check(&doc)?;
    let (out, map) = write(&doc);
    // The print draws it (the labels' text is the LaTeX writer's business, not a verdict).
    if let Err(e) = crate::render::picture::picture(&out, "") {
        let at = offset_of(&out, e.line as usize, e.column as usize);
        let range = map
            .iter()
            .rev()
            .find(|(o, _)| *o <= at)
            .map_or(0..0, |(_, r)| r.clone());
        return Err(SvgError {
            range,
            message: format!("the print cannot draw this: {}", e.message),
            expected: "what a figure is drawn with in the site and in print: lines, polylines, polygons, paths (M, L, H, V, Z, C, Q, A), circles, ellipses, rects and text, in currentColor, moved only by translate".to_string(),
            hint: "simplify the drawing: write the shape with the allowed path commands, and colours with currentColor or the shared classes (kx-accent, …)".to_string(),
        });
    }
    Ok(out)
}

fn parse(svg: &str) -> Result<roxmltree::Document<'_>, SvgError> {
    let options = roxmltree::ParsingOptions {
        allow_dtd: false,
        ..roxmltree::ParsingOptions::default()
    };
    roxmltree::Document::parse_with_options(svg, options).map_err(|e| {
        use roxmltree::Error as E;
        match &e {
            E::DtdDetected => {
                let at = svg.find("<!DOCTYPE").unwrap_or(0);
                SvgError {
                    range: at..at + "<!DOCTYPE".len().min(svg.len() - at),
                    message: "a figure has no <!DOCTYPE>: its DTD could define entities".to_string(),
                    expected: "an SVG file that starts with <svg xmlns=\"http://www.w3.org/2000/svg\" …> (an <?xml …?> declaration before it is fine)".to_string(),
                    hint: "remove the <!DOCTYPE …> and write characters as themselves or as character references (&#x3B8;)".to_string(),
                }
            }
            E::UnknownEntityReference(name, pos) => {
                let at = offset_of(svg, pos.row as usize, pos.col as usize);
                SvgError {
                    range: at..at + name.len() + 2,
                    message: format!("the entity &{name}; is not defined"),
                    expected: "XML's five entities (&amp; &lt; &gt; &quot; &apos;) or a character reference (&#x3B8;)".to_string(),
                    hint: "write the character itself, in UTF-8".to_string(),
                }
            }
            _ => {
                let pos = e.pos();
                let at = offset_of(svg, pos.row as usize, pos.col as usize);
                SvgError {
                    range: at..at + 1,
                    message: format!("the SVG is not well-formed XML: {e}"),
                    expected: "an SVG file: well-formed XML with one <svg> root".to_string(),
                    hint: "open the file in a browser or an XML checker to see the error, or export it again as plain SVG".to_string(),
                }
            }
        }
    })
}

/// The byte offset of a 1-based line and column (in characters) of `text`.
fn offset_of(text: &str, line: usize, column: usize) -> usize {
    let mut start = 0;
    for _ in 1..line {
        match text[start..].find('\n') {
            Some(i) => start += i + 1,
            None => return text.len(),
        }
    }
    text[start..]
        .char_indices()
        .nth(column.saturating_sub(1))
        .map_or(text.len(), |(i, _)| start + i)
}

/// The range of an element's name in its start tag (`<name`).
fn tag_range(node: roxmltree::Node) -> Range<usize> {
    let start = node.range().start;
    let input = node.document().input_text();
    let len = input[start..]
        .find(|c: char| c.is_whitespace() || c == '>' || c == '/')
        .unwrap_or(1);
    start..start + len
}

/// How an element is named in a message: `<svg:rect>` as written, with its prefix.
fn written_name(node: roxmltree::Node) -> String {
    let r = tag_range(node);
    node.document().input_text()[r.start + 1..r.end].to_string()
}

fn allowed_elements(holds: &[&str]) -> String {
    holds
        .iter()
        .map(|h| format!("<{h}>"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Why an element is refused: what it is for, and what to do instead.
fn element_hint(name: &str) -> &'static str {
    match name.to_ascii_lowercase().as_str() {
        "script" | "handler" | "listener" => "a figure runs no script: remove it",
        "foreignobject" | "iframe" | "embed" | "object" | "video" | "audio" | "canvas" => {
            "a figure holds nothing but its drawing: draw the content with shapes and <text>"
        }
        "a" | "use" | "image" | "feimage" | "pattern" | "lineargradient" | "radialgradient"
        | "mask" | "clippath" | "marker" | "symbol" | "filter" | "defs" | "switch" | "cursor"
        | "font" | "font-face" => {
            "a figure refers to nothing, inside or outside the file: draw each shape where it is seen"
        }
        "animate" | "set" | "animatemotion" | "animatetransform" | "animatecolor" | "discard"
        | "mpath" => "a figure is still: draw the state to show, or several figures",
        "style" => {
            "a figure has no stylesheet of its own: the build gives it the shared one; set colours with currentColor or the classes kx-ink, kx-faint, kx-grid, kx-accent, kx-accent2, kx-accent3, kx-fill, kx-paper"
        }
        "svg" => "a figure is one <svg>: put its parts in a <g> instead of a nested <svg>",
        "metadata" | "namedview" => {
            "an editor's metadata is not part of a figure: save the drawing as plain SVG"
        }
        _ => "draw with the allowed elements; an editor's extras go when it saves plain SVG",
    }
}

fn attribute_hint(name: &str) -> &'static str {
    let lower = name.to_ascii_lowercase();
    if lower.starts_with("on") {
        return "a figure runs no script: remove the event attribute";
    }
    match lower.as_str() {
        "href" | "src" | "xlink:href" => {
            "a figure links to nothing: draw the shape here, and put links in the lesson's text"
        }
        "style" => {
            "write the presentation attributes instead (fill=\"none\", stroke=\"currentColor\", font-size=\"14\"), or the shared classes"
        }
        "id" => "a figure refers to nothing, so it needs no ids: remove it",
        _ => "remove it, or draw the effect with the allowed attributes",
    }
}

/// The value of an attribute as a message shows it: cut to 60 characters.
fn shown(v: &str) -> String {
    let cut: String = v.chars().take(60).collect();
    if cut.len() < v.len() {
        format!("{cut}…")
    } else {
        cut
    }
}

/// The allowlist, over the whole tree, without recursion (a deep file cannot overflow the
/// stack): the root, then each node with its depth.
fn check(doc: &roxmltree::Document) -> Result<(), SvgError> {
    let root = doc.root_element();
    let input = doc.input_text();
    for node in doc.root().children() {
        if let Some(pi) = node.pi() {
            let r = node.range();
            return Err(SvgError {
                range: r.start..r.start + 2 + pi.target.len(),
                message: format!(
                    "a processing instruction <?{}?> is not part of a figure",
                    pi.target
                ),
                expected:
                    "the <svg> element, optionally after an <?xml …?> declaration and comments"
                        .to_string(),
                hint: "remove it: a figure is styled by the book, not by a stylesheet it names"
                    .to_string(),
            });
        }
    }
    if root.tag_name().name() != "svg" || root.tag_name().namespace() != Some(SVG_NS) {
        return Err(SvgError {
            range: tag_range(root),
            message: format!(
                "the root is <{}>{}, not an SVG drawing",
                written_name(root),
                match root.tag_name().namespace() {
                    Some(SVG_NS) => String::new(),
                    Some(ns) => format!(" in the namespace {}", shown(ns)),
                    None => " without the SVG namespace".to_string(),
                }
            ),
            expected: "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"…\">".to_string(),
            hint: "a figure is an SVG file whose root is <svg> with xmlns=\"http://www.w3.org/2000/svg\"".to_string(),
        });
    }
    let mut stack: Vec<(roxmltree::Node, usize)> = vec![(root, 1)];
    while let Some((node, depth)) = stack.pop() {
        if depth > MAX_DEPTH {
            return Err(SvgError {
                range: tag_range(node),
                message: format!("the elements nest more than {MAX_DEPTH} deep here"),
                expected: format!("at most {MAX_DEPTH} levels of elements"),
                hint: "flatten the groups: a figure needs few levels of <g>".to_string(),
            });
        }
        let spec = element(node.tag_name().name()).expect("checked before it was pushed");
        attributes(node, spec)?;
        // The shared style block of a figure the book wrote is the one style a figure has.
        let mut children: Vec<roxmltree::Node> = Vec::new();
        for child in node.children() {
            match child.node_type() {
                roxmltree::NodeType::Element => {
                    let name = child.tag_name().name();
                    let in_svg = child.tag_name().namespace() == Some(SVG_NS);
                    if in_svg && name == "style" && node == root && shared_style(child) {
                        continue;
                    }
                    if !in_svg || !spec.holds.contains(&name) {
                        let written = written_name(child);
                        let what = if !in_svg {
                            format!("<{written}> is not an SVG element")
                        } else if element(name).is_some() {
                            format!("<{written}> is not allowed inside <{}>", spec.name)
                        } else {
                            format!("<{written}> is not an element a figure may use")
                        };
                        return Err(SvgError {
                            range: tag_range(child),
                            message: what,
                            expected: if spec.holds.is_empty() {
                                format!("only text inside <{}>", spec.name)
                            } else {
                                format!("inside <{}>: {}", spec.name, allowed_elements(spec.holds))
                            },
                            hint: element_hint(name).to_string(),
                        });
                    }
                    children.push(child);
                }
                roxmltree::NodeType::Text => {
                    let t = child.text().unwrap_or("");
                    if !spec.text && !t.trim().is_empty() {
                        let r = child.range();
                        let lead = t.len() - t.trim_start().len();
                        return Err(SvgError {
                            range: r.start + lead..r.end,
                            message: format!("text directly inside <{}> is not drawn", spec.name),
                            expected: "text only in <text>, <tspan>, <title> and <desc>".to_string(),
                            hint: "put a label in <text x=\"…\" y=\"…\">, or remove the stray text (a CDATA section is text too)".to_string(),
                        });
                    }
                }
                roxmltree::NodeType::PI => {
                    let r = child.range();
                    return Err(SvgError {
                        range: r.start..(r.start + 2).min(input.len()),
                        message: "a processing instruction is not part of a figure".to_string(),
                        expected: "elements, text and comments".to_string(),
                        hint: "remove the <?…?>".to_string(),
                    });
                }
                // Comments are dropped when the figure is written again.
                _ => {}
            }
        }
        for child in children.into_iter().rev() {
            stack.push((child, depth + 1));
        }
    }
    Ok(())
}

/// Whether a `<style>` holds exactly the shared style (a figure the book wrote, or one
/// written by [`sanitise`] before).
fn shared_style(node: roxmltree::Node) -> bool {
    node.children().all(|c| c.is_text()) && node.text().is_some_and(|t| t.trim() == STYLE.trim())
}

fn attributes(node: roxmltree::Node, spec: &Element) -> Result<(), SvgError> {
    for a in node.attributes() {
        let input = node.document().input_text();
        let written = &input[a.range_qname()];
        let allowed = || {
            format!(
                "on <{}>: {}",
                spec.name,
                if attributes_of(spec.name).is_empty() {
                    "no attributes".to_string()
                } else {
                    attributes_of(spec.name).join(", ")
                }
            )
        };
        let value = match (a.namespace(), value_of(spec, a.name())) {
            (None, Some(v)) => v,
            _ => {
                return Err(SvgError {
                    range: a.range_qname(),
                    message: format!("<{}> may not have the attribute {written}", spec.name),
                    expected: allowed(),
                    hint: attribute_hint(written).to_string(),
                });
            }
        };
        if let Err(expected) = valid(value, a.value()) {
            return Err(SvgError {
                range: a.range_value(),
                message: format!(
                    "<{}> {written}=\"{}\" is not a value a figure may use",
                    spec.name,
                    shown(a.value())
                ),
                expected,
                hint: match value {
                    Value::Paint => "draw with currentColor (the page's ink) or the shared classes (class=\"kx-accent\"), and none for no paint".to_string(),
                    _ => format!("write {written} as the expected value"),
                },
            });
        }
    }
    Ok(())
}

/// The numbers of a list separated by commas or blanks.
fn number_list(s: &str) -> Option<Vec<f64>> {
    s.split(|c: char| c == ',' || c.is_ascii_whitespace())
        .filter(|t| !t.is_empty())
        .map(number)
        .collect()
}

/// Whether `v` matches the grammar, or what it should be.
fn valid(kind: Value, v: &str) -> Result<(), String> {
    let range = format!("at most {MAX_NUMBER:e} in size");
    let length = |v: &str| {
        let t = v.trim();
        number(t.strip_suffix("px").unwrap_or(t))
    };
    match kind {
        Value::Length { min } => match length(v) {
            Some(x) if x >= min => Ok(()),
            _ if min == 0.0 => Err(format!("a number of at least 0, optionally in px, {range}")),
            _ => Err(format!(
                "a number such as 12.5 or -3, optionally in px, {range}"
            )),
        },
        Value::FontSize => match length(v) {
            Some(x) if x > 0.0 => Ok(()),
            _ => Err(format!(
                "a size above 0 such as 14, optionally in px, {range}"
            )),
        },
        Value::Opacity => match number(v.trim()) {
            Some(x) if (0.0..=1.0).contains(&x) => Ok(()),
            _ => Err("a number from 0 to 1".to_string()),
        },
        Value::Paint => match v.trim() {
            "none" | "currentColor" | "black" | "#000" | "#000000" => Ok(()),
            _ => Err("none, currentColor or black (#000)".to_string()),
        },
        Value::Dashes => {
            let t = v.trim();
            let ok = t == "none"
                || number_list(t).is_some_and(|n| !n.is_empty() && n.iter().all(|x| *x >= 0.0));
            ok.then_some(())
                .ok_or_else(|| format!("none, or lengths of at least 0 such as \"5 3\", {range}"))
        }
        Value::Keyword(words) => {
            if words.contains(&v.trim()) {
                Ok(())
            } else {
                Err(format!("one of: {}", words.join(", ")))
            }
        }
        Value::Classes => {
            let ok = v.split_ascii_whitespace().all(|c| {
                c.bytes()
                    .all(|b| b.is_ascii_alphanumeric() || b == b'-' || b == b'_')
            });
            ok.then_some(())
                .ok_or_else(|| "class names of letters, digits, - and _".to_string())
        }
        Value::FontFamily => {
            let name_ok = |n: &str| {
                let n = n.trim();
                let inner = n
                    .strip_prefix('\'')
                    .and_then(|n| n.strip_suffix('\''))
                    .or_else(|| n.strip_prefix('"').and_then(|n| n.strip_suffix('"')))
                    .unwrap_or(n);
                !inner.trim().is_empty()
                    && inner
                        .bytes()
                        .all(|b| b.is_ascii_alphanumeric() || b == b' ' || b == b'-')
            };
            if v.split(',').all(name_ok) {
                Ok(())
            } else {
                Err("font family names of letters, digits, blanks and -, such as sans-serif or 'DejaVu Sans', separated by commas".to_string())
            }
        }
        Value::Numbers => number_list(v)
            .filter(|n| !n.is_empty())
            .map(|_| ())
            .ok_or_else(|| format!("numbers separated by commas or blanks, {range}")),
        Value::PathData => {
            let ok = v.bytes().all(|b| {
                b"MmLlHhVvZzCcQqAa0123456789.eE+-, ".contains(&b) || b.is_ascii_whitespace()
            });
            ok.then_some(()).ok_or_else(|| {
                "path data of the commands M, L, H, V, Z, C, Q, A (either case) and numbers"
                    .to_string()
            })
        }
        Value::Translate => {
            let args = v
                .trim()
                .strip_prefix("translate(")
                .and_then(|r| r.strip_suffix(')'))
                .and_then(number_list);
            match args.as_deref() {
                Some([_]) | Some([_, _]) => Ok(()),
                _ => Err(format!("translate(x) or translate(x y), {range}")),
            }
        }
    }
}

/// The paper behind a drawing: the page's background, so that a drawing in `currentColor`
/// reads on a light or a dark page of a code host.
const PAPER: &str = "<rect class=\"kx-paper\" x=\"-100000\" y=\"-100000\" width=\"200000\" height=\"200000\" fill=\"none\"/>";

/// The checked tree written again: the root with the class `kx-fig`, the shared style, the
/// paper (unless the root had the class: a figure in the shared style already has its
/// paper), and every element, attribute and text as parsed, escaped; comments and the shared
/// style block left out. With it, for each element written, its offset in the output and its
/// tag in the author's text.
fn write(doc: &roxmltree::Document) -> (String, Vec<(usize, Range<usize>)>) {
    let root = doc.root_element();
    let mut out = String::new();
    let mut map = vec![(0, tag_range(root))];
    out.push_str("<svg xmlns=\"http://www.w3.org/2000/svg\"");
    let styled = root
        .attribute("class")
        .is_some_and(|c| c.split_ascii_whitespace().any(|c| c == "kx-fig"));
    let mut classed = false;
    for a in root.attributes() {
        if a.name() == "class" && !styled {
            let _ = write!(out, " class=\"kx-fig {}\"", escape(a.value(), true).trim());
            classed = true;
        } else {
            let _ = write!(out, " {}=\"{}\"", a.name(), escape(a.value(), true));
        }
    }
    if !styled && !classed {
        out.push_str(" class=\"kx-fig\"");
    }
    out.push_str(">\n<style>\n");
    out.push_str(STYLE);
    out.push_str("</style>\n");
    if !styled {
        out.push_str(PAPER);
    }
    children(root, styled, &mut out, &mut map);
    out.push_str("</svg>\n");
    (out, map)
}

/// The children of `node`, written; the shared style block (and the blanks around it) left
/// out, as it is written once by [`write`], and in a figure already in the shared style the
/// blanks before its first element (the style block went there). Recursive: [`check`] bounds
/// the depth.
fn children(
    node: roxmltree::Node,
    styled: bool,
    out: &mut String,
    map: &mut Vec<(usize, Range<usize>)>,
) {
    let is_style = |n: Option<roxmltree::Node>| {
        n.is_some_and(|n| n.is_element() && n.tag_name().name() == "style")
    };
    for (i, child) in node.children().enumerate() {
        match child.node_type() {
            roxmltree::NodeType::Element if child.tag_name().name() == "style" => {}
            roxmltree::NodeType::Element => {
                map.push((out.len(), tag_range(child)));
                let name = child.tag_name().name();
                out.push('<');
                out.push_str(name);
                for a in child.attributes() {
                    let _ = write!(out, " {}=\"{}\"", a.name(), escape(a.value(), true));
                }
                if child.has_children() {
                    out.push('>');
                    children(child, false, out, map);
                    let _ = write!(out, "</{name}>");
                } else {
                    out.push_str("/>");
                }
            }
            roxmltree::NodeType::Text => {
                let t = child.text().unwrap_or("");
                let blank = t.trim().is_empty();
                if blank
                    && ((styled && i == 0)
                        || is_style(child.prev_sibling())
                        || is_style(child.next_sibling()))
                {
                    continue;
                }
                out.push_str(&escape(t, false));
            }
            _ => {}
        }
    }
}

/// Text or an attribute's value for XML and HTML alike: `&`, `<`, `>` (and in an attribute
/// `"` and the blanks that attribute parsing would fold) as references.
fn escape(s: &str, attribute: bool) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' if attribute => out.push_str("&quot;"),
            '\n' if attribute => out.push_str("&#10;"),
            '\t' if attribute => out.push_str("&#9;"),
            '\r' => out.push_str("&#13;"),
            c => out.push(c),
        }
    }
    out
}

/// What a written figure holds that the allowlist forbids, if anything, checked afresh on its
/// parsed tree and on its text, apart from the checks [`sanitise`] makes: an element or an
/// attribute outside the lists, an event attribute, a link, an attribute value with `url(`, a
/// scheme, `//`, `@`, a backslash or `script`, a style block other than the shared one, a
/// `<!`, a `<?` or a `<script` anywhere. The property the tests and the fuzz target check on
/// everything [`sanitise`] writes.
pub fn forbidden(out: &str) -> Option<String> {
    let doc = match roxmltree::Document::parse(out) {
        Ok(d) => d,
        Err(e) => return Some(format!("does not parse again: {e}")),
    };
    for n in doc.descendants() {
        if n.is_pi() {
            return Some("a processing instruction".into());
        }
        if !n.is_element() {
            continue;
        }
        let name = n.tag_name().name();
        if n.tag_name().namespace() != Some(SVG_NS) {
            return Some(format!("<{name}> outside the SVG namespace"));
        }
        if name == "style" {
            if n.text().map(str::trim) != Some(STYLE.trim()) {
                return Some("a style block that is not the shared one".into());
            }
            continue;
        }
        if !element_names().contains(&name) {
            return Some(format!("the element <{name}>"));
        }
        for a in n.attributes() {
            let value = a.value().to_ascii_lowercase();
            if a.namespace().is_some()
                || !attributes_of(name).contains(&a.name())
                || a.name().to_ascii_lowercase().starts_with("on")
                || a.name().contains("href")
                || (a.name() == "class"
                    && !value
                        .bytes()
                        .all(|b| b.is_ascii_alphanumeric() || b" -_".contains(&b)))
                || (a.name() != "class"
                    && ["url(", "script", ":", "//", "@", "\\", "expression"]
                        .iter()
                        .any(|b| value.contains(b)))
            {
                return Some(format!("<{name}> {}=\"{}\"", a.name(), a.value()));
            }
        }
    }
    // In the text: no markup but elements (text has its `<` escaped).
    for bad in ["<!", "<?", "<script"] {
        if out.to_ascii_lowercase().contains(bad) {
            return Some(format!("the text {bad}"));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn svg(body: &str) -> String {
        format!("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 50\">\n{body}</svg>")
    }

    /// The line and column (1-based, in characters) of a byte offset.
    fn place(text: &str, at: usize) -> (usize, usize) {
        let line = text[..at].matches('\n').count() + 1;
        let start = text[..at].rfind('\n').map_or(0, |i| i + 1);
        (line, text[start..at].chars().count() + 1)
    }

    /// Every drawing the book ships passes: the lessons' (in the bundled chapters and the
    /// fixture book) and the book's own figures; a lesson's drawing keeps its body byte for
    /// byte, and writing a figure again changes nothing.
    #[test]
    fn every_figure_of_the_book_passes_and_is_kept() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut files = Vec::new();
        for top in ["problems", "tests/fixtures/lessons", "book"] {
            for chapter in std::fs::read_dir(root.join(top))
                .expect("a folder")
                .flatten()
            {
                let Ok(entries) = std::fs::read_dir(chapter.path()) else {
                    continue;
                };
                for f in entries.flatten() {
                    if f.path().extension().is_some_and(|e| e == "svg") {
                        files.push(f.path());
                    }
                }
            }
        }
        assert!(files.len() > 50, "{}", files.len());
        for f in &files {
            let text = std::fs::read_to_string(f).expect("reads");
            let out = sanitise(&text).unwrap_or_else(|e| panic!("{}: {e:?}", f.display()));
            assert_eq!(forbidden(&out), None, "{}", f.display());
            assert_eq!(
                sanitise(&out).as_deref(),
                Ok(out.as_str()),
                "{}",
                f.display()
            );
            if !text.contains("kx-fig") {
                let end = text.rfind("</svg>").unwrap() + "</svg>".len();
                let body = &text[text.find('>').unwrap() + 1..end];
                assert!(
                    out.ends_with(&format!("{body}\n")),
                    "{}:\n{out}",
                    f.display()
                );
            }
        }
    }

    #[test]
    fn a_drawing_is_given_the_figures_style_once() {
        let text = "<?xml version=\"1.0\"?>\n<!-- a comment -->\n<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 10 10\"><line stroke=\"currentColor\"/></svg>";
        let styled = sanitise(text).expect("passes");
        assert!(
            styled.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 10 10\" class=\"kx-fig\">\n<style>\n"),
            "{styled}"
        );
        assert!(styled.contains("prefers-color-scheme:dark"));
        assert!(
            styled.contains(&format!("</style>\n{PAPER}<line")),
            "{styled}"
        );
        assert!(styled.ends_with("<line stroke=\"currentColor\"/></svg>\n"));
        assert!(!styled.contains("comment"));
        assert!(
            crate::render::svg::style::lint(&styled).is_empty(),
            "{:?}",
            crate::render::svg::style::lint(&styled)
        );
        assert_eq!(sanitise(&styled).as_deref(), Ok(styled.as_str()));
        let classed = sanitise(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"wide\" viewBox=\"0 0 1 1\"><g/></svg>",
        )
        .expect("passes");
        assert!(
            classed.starts_with(
                "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"kx-fig wide\" viewBox"
            ),
            "{classed}"
        );
    }

    /// What is written again is what was parsed: entities and references resolved once and
    /// escaped, attributes in double quotes, blanks kept.
    #[test]
    fn text_and_values_are_escaped_as_parsed() {
        let cases = [
            (
                "<text x=\"1\" y=\"2\">a &lt;script&gt; &amp; <![CDATA[<b>&]]> &#x3B8;</text>",
                "<text x=\"1\" y=\"2\">a &lt;script&gt; &amp; &lt;b&gt;&amp; θ</text>",
            ),
            (
                "<text x='1' y=\"2\" font-family=\"'DejaVu Sans', serif\">\"q\" > p</text>",
                "<text x=\"1\" y=\"2\" font-family=\"'DejaVu Sans', serif\">\"q\" &gt; p</text>",
            ),
            (
                "<g class=\"&#x6b;x-accent\n a\"><circle r=\"&#49;\"/></g>",
                "<g class=\"kx-accent  a\"><circle r=\"1\"/></g>",
            ),
            (
                "<line x1=\"0&#10;\" stroke=\"currentColor\"/>",
                "<line x1=\"0&#10;\" stroke=\"currentColor\"/>",
            ),
        ];
        for (body, written) in cases {
            let out = sanitise(&svg(body)).unwrap_or_else(|e| panic!("{body}: {e:?}"));
            assert!(
                out.ends_with(&format!("{written}</svg>\n")),
                "{body}:\n{out}"
            );
            assert_eq!(forbidden(&out), None, "{body}");
        }
    }

    /// Each refusal: the drawing's body, what the message says, and the line and column it
    /// points at in the author's text.
    #[test]
    fn what_a_figure_may_not_hold_is_refused_where_it_is_written() {
        let cases: &[(&str, &str, (usize, usize))] = &[
            (
                "<script>alert(1)</script>",
                "<script> is not an element",
                (2, 1),
            ),
            (
                "<g><foreignObject/></g>",
                "<foreignObject> is not an element",
                (2, 4),
            ),
            (
                "<a href=\"#x\"><text>a</text></a>",
                "<a> is not an element",
                (2, 1),
            ),
            ("<use href=\"#p\"/>", "<use>", (2, 1)),
            ("<animate attributeName=\"href\"/>", "<animate>", (2, 1)),
            (
                "<set attributeName=\"href\" to=\"javascript:x\"/>",
                "<set>",
                (2, 1),
            ),
            ("<image href=\"a.png\"/>", "<image>", (2, 1)),
            ("<style>rect{}</style>", "<style>", (2, 1)),
            ("<svg/>", "<svg> is not allowed inside <svg>", (2, 1)),
            (
                "<tspan>a</tspan>",
                "<tspan> is not allowed inside <svg>",
                (2, 1),
            ),
            (
                "<text x=\"1\" y=\"1\"><tspan><tspan/></tspan></text>",
                "<tspan> is not allowed inside <tspan>",
                (2, 26),
            ),
            (
                "<h:p xmlns:h=\"http://www.w3.org/1999/xhtml\"/>",
                "<h:p> is not an SVG element",
                (2, 1),
            ),
            (
                "<line onload=\"x()\"/>",
                "may not have the attribute onload",
                (2, 7),
            ),
            (
                "<line\nOnLoad=\"x()\"/>",
                "may not have the attribute OnLoad",
                (3, 1),
            ),
            (
                "<line x1=\"1\"onclick=\"x()\"/>",
                "not well-formed",
                (2, 13),
            ),
            ("<line style=\"stroke:red\"/>", "attribute style", (2, 7)),
            ("<line id=\"page\"/>", "attribute id", (2, 7)),
            (
                "<line xlink:href=\"#a\" xmlns:xlink=\"http://www.w3.org/1999/xlink\"/>",
                "attribute xlink:href",
                (2, 7),
            ),
            (
                "<line xml:space=\"preserve\"/>",
                "attribute xml:space",
                (2, 7),
            ),
            ("<line x1=\"NaN\"/>", "x1=\"NaN\" is not a value", (2, 11)),
            ("<line x1=\"inf\"/>", "x1=\"inf\"", (2, 11)),
            ("<line x1=\"1e999\"/>", "x1=\"1e999\"", (2, 11)),
            ("<line x1=\"2e6\"/>", "x1=\"2e6\"", (2, 11)),
            ("<circle r=\"-1\"/>", "r=\"-1\"", (2, 12)),
            ("<line stroke=\"#f00\"/>", "stroke=\"#f00\"", (2, 15)),
            ("<line stroke=\"url(#g)\"/>", "stroke=\"url(#g)\"", (2, 15)),
            ("<line stroke-opacity=\"2\"/>", "stroke-opacity", (2, 23)),
            (
                "<g transform=\"rotate(30)\"/>",
                "transform=\"rotate(30)\"",
                (2, 15),
            ),
            ("<g class=\"a;b\"/>", "class", (2, 11)),
            ("<text font-family=\"a;b\">x</text>", "font-family", (2, 20)),
            (
                "<path d=\"M0 0 L1 1 url(x)\"/>",
                "d=\"M0 0 L1 1 url(x)\"",
                (2, 10),
            ),
            (
                "<path d=\"M0 0 S1 1 2 2\" stroke=\"currentColor\"/>",
                "d=\"M0 0 S1 1 2 2\"",
                (2, 10),
            ),
            (
                "<path d=\"M0 0 L1\" stroke=\"currentColor\"/>",
                "needs 2 numbers",
                (2, 1),
            ),
            (
                "<path d=\"M0 0 L1e999 0\" stroke=\"currentColor\"/>",
                "at most",
                (2, 1),
            ),
            ("<polygon points=\"1,2,3\"/>", "points", (2, 1)),
            (
                "<text x=\"100000\" y=\"0\">far</text>",
                "too far outside",
                (2, 1),
            ),
            ("stray", "text directly inside <svg>", (2, 1)),
            (
                "<![CDATA[<script>x</script>]]>",
                "text directly inside <svg>",
                (2, 1),
            ),
            (
                "<?xml-stylesheet href=\"https://x/a.css\"?>",
                "processing instruction",
                (2, 1),
            ),
        ];
        for (body, message, at) in cases {
            let text = svg(body);
            let e = sanitise(&text).expect_err(body);
            assert!(e.message.contains(message), "{body}: {e:?}");
            assert!(
                !e.expected.is_empty() && !e.hint.is_empty(),
                "{body}: {e:?}"
            );
            assert_eq!(place(&text, e.range.start), *at, "{body}: {e:?}");
        }
        // The document itself.
        let whole: &[(&str, &str, (usize, usize))] = &[
            (
                "<!DOCTYPE svg [<!ENTITY x \"y\">]>\n<svg xmlns=\"http://www.w3.org/2000/svg\">&x;</svg>",
                "<!DOCTYPE>",
                (1, 1),
            ),
            (
                "<svg xmlns=\"http://www.w3.org/2000/svg\">\n<text>&nbsp;</text></svg>",
                "the entity &nbsp; is not defined",
                (2, 7),
            ),
            (
                "<?xml-stylesheet href=\"a.css\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"/>",
                "processing instruction <?xml-stylesheet?>",
                (1, 1),
            ),
            (
                "<svg viewBox=\"0 0 1 1\"/>",
                "without the SVG namespace",
                (1, 1),
            ),
            (
                "<html xmlns=\"http://www.w3.org/2000/svg\"/>",
                "the root is <html>",
                (1, 1),
            ),
            (
                "<svg xmlns=\"http://www.w3.org/2000/svg\"><line></svg>",
                "not well-formed",
                (1, 1),
            ),
            (
                "<svg xmlns=\"http://www.w3.org/2000/svg\"/>",
                "viewBox of a positive size",
                (1, 1),
            ),
            (
                "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 20000 10\"/>",
                "the print draws a width",
                (1, 1),
            ),
            (
                "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 1 100\"/>",
                "times the width",
                (1, 1),
            ),
        ];
        for (text, message, at) in whole {
            let e = sanitise(text).expect_err(text);
            assert!(e.message.contains(message), "{text}: {e:?}");
            if *message != "not well-formed" {
                assert_eq!(place(text, e.range.start), *at, "{text}: {e:?}");
            }
        }
        // Nesting is bounded, without recursion, before anything is written.
        let deep = format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 1 1\">{}{}</svg>",
            "<g>".repeat(100_000),
            "</g>".repeat(100_000)
        );
        let e = sanitise(&deep).expect_err("too deep");
        assert!(e.message.contains("nest more than"), "{e:?}");
    }

    #[test]
    fn numbers_are_finite_and_bounded() {
        for ok in [
            "0", "-1.5", "+2", ".5", "5.", "1e3", "1E-3", "1000000", "-1e6",
        ] {
            assert!(number(ok).is_some(), "{ok}");
        }
        for bad in [
            "", "-", ".", "e3", "1e", "1e+", "NaN", "nan", "inf", "-inf", "infinity", "1e999",
            "1000001", "0x10", "1 2", " 1", "1,5", "١",
        ] {
            assert_eq!(number(bad), None, "{bad}");
        }
    }

    /// The hostile corpus (`tests/fixtures/hostile/svg`, one attack a file): each refused.
    #[test]
    fn every_hostile_drawing_is_refused() {
        let dir =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/hostile/svg");
        let mut n = 0;
        for f in std::fs::read_dir(&dir).expect("the corpus").flatten() {
            let text = std::fs::read_to_string(f.path()).expect("reads");
            if let Ok(out) = sanitise(&text) {
                panic!("{} passed:\n{out}", f.path().display());
            }
            n += 1;
        }
        assert!(n >= 60, "{n} cases");
    }

    /// The near misses (`tests/fixtures/hostile/near-miss`): drawings that look like attacks
    /// and are not; each passes, with nothing forbidden in what is written.
    #[test]
    fn every_near_miss_passes_and_is_inert() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/fixtures/hostile/near-miss");
        let mut n = 0;
        for f in std::fs::read_dir(&dir).expect("the corpus").flatten() {
            let text = std::fs::read_to_string(f.path()).expect("reads");
            let out = sanitise(&text).unwrap_or_else(|e| panic!("{}: {e:?}", f.path().display()));
            assert_eq!(forbidden(&out), None, "{}:\n{out}", f.path().display());
            n += 1;
        }
        assert!(n >= 15, "{n} cases");
    }

    /// Random drawings assembled from pieces of figures and of attacks: whatever passes holds
    /// nothing forbidden, parses again and passes unchanged.
    #[test]
    fn whatever_passes_holds_nothing_forbidden() {
        use proptest::prelude::*;
        const PIECES: &[&str] = &[
            "<g>",
            "</g>",
            "<text x=\"1\" y=\"2\">",
            "</text>",
            "<tspan dy=\"2\">",
            "</tspan>",
            "a",
            " ",
            "\n",
            "&amp;",
            "&lt;",
            "&#x3C;script&#x3E;",
            "<![CDATA[<script>]]>",
            "<line x1=\"0\" y1=\"0\" x2=\"5\" y2=\"5\" stroke=\"currentColor\"/>",
            "<circle cx=\"5\" cy=\"5\" r=\"2\"/>",
            "<rect width=\"1\" height=\"1\"/>",
            "<path d=\"M0 0 L1 1 Z\"/>",
            "<polygon points=\"0,0 1,1 2,0\"/>",
            "<title>t</title>",
            "<desc>d</desc>",
            "<!-- c -->",
            "<script>x()</script>",
            "<g onload=\"x()\">",
            "<g onload=x()>",
            "<g/onload=\"x()\">",
            "<g class=\"kx-ink\">",
            "<g transform=\"translate(1 2)\">",
            "<g style=\"fill:url(https://x)\">",
            "<a href=\"javascript:x()\">",
            "</a>",
            "<use href=\"#a\"/>",
            "<image href=\"x\"/>",
            "<animate onbegin=\"x()\" attributeName=\"href\"/>",
            "<set attributeName=\"href\"/>",
            "<style>@import url(https://x);</style>",
            "<foreignObject>",
            "</foreignObject>",
            "<?pi x?>",
            "<svg>",
            "</svg>",
            "\"",
            "'",
            ">",
            "<",
            "&",
            "=",
            "on",
            "href=",
            "<text x=\"1\" y=\"1\" onclick=\"x\">",
            "<g fill=\"url(#a)\">",
            "<g id=\"a\">",
            "<line x1=\"NaN\"/>",
            "<line x1=\"1e999\"/>",
            "<text x=\"1\" y=\"1\">on=\"x\"</text>",
        ];
        let head = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 10 10\">";
        let mut runner = proptest::test_runner::TestRunner::new(ProptestConfig {
            cases: 4000,
            ..ProptestConfig::default()
        });
        let passed = std::cell::Cell::new(0);
        runner
            .run(
                &proptest::collection::vec(0..PIECES.len(), 0..12),
                |picks| {
                    let body: String = picks.iter().map(|&i| PIECES[i]).collect();
                    let text = format!("{head}{body}</svg>");
                    if let Ok(out) = sanitise(&text) {
                        passed.set(passed.get() + 1);
                        prop_assert_eq!(forbidden(&out), None, "{}\n{}", text, out);
                        let again = sanitise(&out);
                        prop_assert_eq!(again.as_deref(), Ok(out.as_str()));
                    }
                    Ok(())
                },
            )
            .unwrap();
        // The property is not vacuous: many drawings pass.
        assert!(passed.get() > 200, "{}", passed.get());
    }
}
