//! A figure's SVG as a LaTeX picture that pdflatex draws, with no package beyond the LaTeX
//! base: the picture environment of the LaTeX kernel places the labels (`\put`), and the
//! strokes and fills are PDF path operators in one `\pdfliteral` (pdfTeX's primitive), in the
//! SVG's own coordinates, flipped (the SVG's y runs down, the PDF's up) and scaled so that the
//! figure is 0.8 of the line wide.
//!
//! The SVG subset is the one of the book's figures and the lessons' drawings: `svg`, `g`
//! (with a `translate` transform), `title`, `desc`, `style` (skipped), `line`, `polyline`,
//! `polygon`, `path` (M, L, H, V, Z, A, C, Q, absolute and relative; an arc as line segments),
//! `circle`, `ellipse`, `rect` (the paper rect, class `kx-paper`, is skipped), `text` and
//! `tspan` (`dy` or `baseline-shift` as subscripts and superscripts, italics). Colours: the
//! ink black, the faint and grid classes grey, the paper white, the three accents blue, red and green; dashes,
//! opacity, line caps and joins. Anything else is refused with the element and its line.

use std::fmt::Write as _;

use crate::render::svg::number::{self, MAX_NUMBER};

mod out;

use out::{COLOURS, MAX_ASPECT, MAX_VIEW, MIN_VIEW, Out, Style, Text, err, num, number, numbers};
pub use out::{FigureError, preamble};

/// The picture of an SVG, or why not. `caption` (LaTeX) is set under it; the labels' text is
/// written by the escaping writer ([`super::tex::text`]).
pub fn picture(svg: &str, caption: &str) -> Result<String, FigureError> {
    let label: &Text = &super::tex::text_string;
    let doc = roxmltree::Document::parse(svg).map_err(|e| FigureError {
        line: e.pos().row,
        column: e.pos().col,
        message: format!("the SVG is not well-formed XML: {e}"),
    })?;
    let root = doc.root_element();
    if root.tag_name().name() != "svg" {
        return Err(err(root, "the figure is not an <svg>".to_string()));
    }
    let view = match root.attribute("viewBox") {
        Some(v) => numbers(v).filter(|n| n.len() == 4),
        None => Some(vec![
            0.0,
            0.0,
            number(root, "width")?,
            number(root, "height")?,
        ]),
    };
    let Some(view) = view.filter(|v| v[2] > 0.0 && v[3] > 0.0) else {
        return Err(err(
            root,
            "the <svg> has no viewBox of a positive size".to_string(),
        ));
    };
    // TeX's dimensions stay below 16384pt: the picture's size and every label's place, in
    // units of 0.8 of the line (at most about 390pt) over the width.
    if !(MIN_VIEW..=MAX_VIEW).contains(&view[2])
        || view[3] > MAX_VIEW
        || view[3] > MAX_ASPECT * view[2]
    {
        return Err(err(
            root,
            format!(
                "the <svg>'s drawing is {} by {}: the print draws a width from {MIN_VIEW} to {MAX_VIEW} and a height up to {MAX_VIEW} and {MAX_ASPECT} times the width",
                num(view[2]),
                num(view[3])
            ),
        ));
    }
    let mut out = Out {
        width: view[2],
        height: view[3],
        min_x: view[0],
        min_y: view[1],
        ops: String::new(),
        labels: String::new(),
        label,
        captioned: !caption.is_empty(),
    };
    let style = inherit(root, &Style::default())?;
    for child in root.children().filter(|c| c.is_element()) {
        element(child, &style, &mut out)?;
    }
    let (w, h) = (num(view[2]), num(view[3]));
    // \kxunit = 0.8\linewidth / width, as e-TeX's scaled product (the width to 1/100).
    let hundredths = (view[2] * 100.0).round() as i64;
    let mut tex = String::from("\\begin{center}\n");
    let _ = writeln!(
        tex,
        "\\setlength{{\\kxunit}}{{\\dimexpr 0.8\\linewidth*100/{hundredths}\\relax}}%"
    );
    let _ = writeln!(tex, "\\setlength{{\\unitlength}}{{\\kxunit}}%");
    let _ = writeln!(tex, "\\begin{{picture}}({w},{h})");
    let _ = writeln!(
        tex,
        "\\put(0,0){{\\pdfliteral{{q \\kxbp\\space 0 0 \\kxbp\\space 0 0 cm\n{}Q}}}}",
        out.ops
    );
    tex.push_str(&out.labels);
    tex.push_str("\\end{picture}\n");
    if !caption.is_empty() {
        let _ = writeln!(tex, "\n{{\\small {caption}}}");
    }
    tex.push_str("\\end{center}");
    Ok(tex)
}

/// Whether an element has a class.
fn has_class(node: roxmltree::Node, class: &str) -> bool {
    (node.attribute("class")).is_some_and(|c| c.split_ascii_whitespace().any(|w| w == class))
}

/// A colour: red, green, blue in 0..1.
type Rgb = (f64, f64, f64);

/// The colour (of strokes and text) and the fill an element's classes set.
fn class_colour(classes: &str) -> (Option<Rgb>, Option<Rgb>) {
    let mut colour = None;
    let mut fill = None;
    for c in classes.split_whitespace() {
        // The paper (a joint's hollow disc) is the page's white.
        if c == "kx-paper" {
            fill = Some((1.0, 1.0, 1.0));
        }
        if let Some(&(_, r, g, b)) = COLOURS.iter().find(|k| k.0 == c) {
            if c == "kx-fill" {
                fill = Some((r, g, b));
            } else {
                colour = Some((r, g, b));
            }
        }
    }
    (colour, fill)
}

/// The style of `node`: its parent's with its own attributes.
fn inherit(node: roxmltree::Node, parent: &Style) -> Result<Style, FigureError> {
    let mut s = parent.clone();
    let name = node.tag_name().name();
    if let Some(classes) = node.attribute("class") {
        let (colour, fill) = class_colour(classes);
        if let Some(c) = colour {
            s.colour = c;
        }
        if fill.is_some() {
            s.class_fill = fill;
        }
    }
    let paint = |v: &str| -> Result<bool, FigureError> {
        match v {
            "none" => Ok(false),
            "currentColor" | "black" | "#000" | "#000000" => Ok(true),
            _ => Err(err(
                node,
                format!("<{name}>: the colour \"{v}\" is not translated"),
            )),
        }
    };
    if let Some(v) = node.attribute("stroke") {
        s.stroke = paint(v)?;
    }
    if let Some(v) = node.attribute("fill") {
        s.fill = Some(paint(v)?);
    }
    if node.has_attribute("stroke-width") {
        s.width = number(node, "stroke-width")?;
    }
    if let Some(v) = node.attribute("stroke-dasharray") {
        s.dash = match v.trim() {
            "none" => None,
            d => match numbers(d) {
                Some(n) => Some(n.iter().map(|&x| num(x)).collect::<Vec<_>>().join(" ")),
                None => {
                    return Err(err(node, format!("<{name}>: stroke-dasharray=\"{v}\"")));
                }
            },
        };
    }
    if let Some(v) = node.attribute("stroke-linecap") {
        s.cap_round = v == "round";
    }
    if let Some(v) = node.attribute("stroke-linejoin") {
        s.join_round = v == "round";
    }
    if node.has_attribute("stroke-opacity") {
        s.stroke_opacity = number(node, "stroke-opacity")?;
    }
    if node.has_attribute("fill-opacity") {
        s.fill_opacity = number(node, "fill-opacity")?;
    }
    if let Some(v) = node.attribute("fill-rule") {
        s.even_odd = v == "evenodd";
    }
    if let Some(v) = node.attribute("text-anchor") {
        s.anchor = v.to_string();
    }
    if let Some(v) = node.attribute("font-style") {
        s.italic = v == "italic";
    }
    if let Some(t) = node.attribute("transform") {
        let args = t
            .trim()
            .strip_prefix("translate(")
            .and_then(|r| r.strip_suffix(')'))
            .and_then(numbers);
        match args.as_deref() {
            Some([x]) => s.dx += x,
            Some([x, y]) => {
                s.dx += x;
                s.dy += y;
            }
            _ => {
                return Err(err(
                    node,
                    format!("<{name}>: transform=\"{t}\" is not translated (only translate)"),
                ));
            }
        }
    }
    Ok(s)
}

/// A colour faded towards the paper by an opacity.
fn rgb((r, g, b): (f64, f64, f64), opacity: f64) -> String {
    let f = |c: f64| num(1.0 - opacity.clamp(0.0, 1.0) * (1.0 - c));
    format!("{} {} {}", f(r), f(g), f(b))
}

fn element(node: roxmltree::Node, parent: &Style, out: &mut Out) -> Result<(), FigureError> {
    let name = node.tag_name().name();
    let s = inherit(node, parent)?;
    match name {
        "title" | "desc" | "style" => Ok(()),
        "g" => {
            for child in node.children().filter(|c| c.is_element()) {
                element(child, &s, out)?;
            }
            Ok(())
        }
        "rect"
            if node
                .attribute("class")
                .is_some_and(|c| c.contains("kx-paper")) =>
        {
            Ok(())
        }
        "line" | "polyline" | "polygon" | "path" | "circle" | "ellipse" | "rect" => {
            let mut body = Out {
                width: out.width,
                height: out.height,
                min_x: out.min_x,
                min_y: out.min_y,
                ops: String::new(),
                labels: String::new(),
                label: out.label,
                captioned: out.captioned,
            };
            let closed = shape(node, &s, &mut body)?;
            let fill = s.class_fill.is_some() || s.fill.unwrap_or(true);
            // An open line is not filled (its fill would close it).
            let fill = fill && (closed || name == "path" && s.fill.is_some());
            paint(out, &s, &body.ops, fill);
            Ok(())
        }
        // The caption says the stand-in values too: printed once, under the picture.
        "text" if out.captioned && has_class(node, "stand-in") => Ok(()),
        "text" => text(node, &s, out),
        other => Err(err(
            node,
            format!("the element <{other}> is not translated"),
        )),
    }
}

fn paint(out: &mut Out, s: &Style, path: &str, fill: bool) {
    let stroke = s.stroke && s.width > 0.0;
    let op = match (fill, stroke, s.even_odd) {
        (true, true, false) => "B",
        (true, true, true) => "B*",
        (true, false, false) => "f",
        (true, false, true) => "f*",
        (false, true, _) => "S",
        (false, false, _) => return,
    };
    let mut o = String::from("q ");
    if stroke {
        let _ = write!(
            o,
            "{} RG {} w {} J {} j [{}] 0 d ",
            rgb(s.colour, s.stroke_opacity),
            num(s.width),
            u8::from(s.cap_round),
            u8::from(s.join_round),
            s.dash.as_deref().unwrap_or("")
        );
    }
    if fill {
        let _ = write!(
            o,
            "{} rg ",
            rgb(s.class_fill.unwrap_or(s.colour), s.fill_opacity)
        );
    }
    // An element a line (a long figure stays within TeX's line buffer).
    let _ = writeln!(o, "{path}{op} Q");
    out.ops.push_str(&o);
}

/// The path of a shape into `out.ops`; whether it is closed.
fn shape(node: roxmltree::Node, s: &Style, out: &mut Out) -> Result<bool, FigureError> {
    let name = node.tag_name().name();
    let n = |a: &str| number(node, a);
    match name {
        "line" => {
            out.pt(s, n("x1")?, n("y1")?, "m");
            out.pt(s, n("x2")?, n("y2")?, "l");
            Ok(false)
        }
        "polyline" | "polygon" => {
            let points = node.attribute("points").unwrap_or("");
            let p = numbers(points)
                .filter(|p| p.len() >= 4 && p.len() % 2 == 0)
                .ok_or_else(|| {
                    err(
                        node,
                        format!("<{name}> points=\"{points}\" is not a list of points"),
                    )
                })?;
            for (i, xy) in p.chunks(2).enumerate() {
                out.pt(s, xy[0], xy[1], if i == 0 { "m" } else { "l" });
            }
            if name == "polygon" {
                out.ops.push_str("h ");
            }
            Ok(name == "polygon")
        }
        "circle" | "ellipse" => {
            let (cx, cy) = (n("cx")?, n("cy")?);
            let (rx, ry) = if name == "circle" {
                (n("r")?, n("r")?)
            } else {
                (n("rx")?, n("ry")?)
            };
            // Four cubic Béziers.
            let k = 0.552_284_75;
            out.pt(s, cx + rx, cy, "m");
            let quarters = [(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0), (1.0, 0.0)];
            for w in quarters.windows(2) {
                let ((ax, ay), (bx, by)) = (w[0], w[1]);
                let c1 = (cx + rx * (ax + k * bx), cy + ry * (ay + k * by));
                let c2 = (cx + rx * (bx + k * ax), cy + ry * (by + k * ay));
                let (x1, y1, x2, y2) = (
                    out.x(s, c1.0),
                    out.y(s, c1.1),
                    out.x(s, c2.0),
                    out.y(s, c2.1),
                );
                let _ = write!(out.ops, "{} {} {} {} ", num(x1), num(y1), num(x2), num(y2));
                out.pt(s, cx + rx * bx, cy + ry * by, "c");
            }
            out.ops.push_str("h ");
            Ok(true)
        }
        "rect" => {
            let (x, y, w, h) = (n("x")?, n("y")?, n("width")?, n("height")?);
            out.pt(s, x, y, "m");
            out.pt(s, x + w, y, "l");
            out.pt(s, x + w, y + h, "l");
            out.pt(s, x, y + h, "l");
            out.ops.push_str("h ");
            Ok(true)
        }
        _ => path(node, s, out),
    }
}

/// The tokens of a path's `d`: commands and numbers.
fn tokens(d: &str) -> Result<Vec<Result<char, f64>>, String> {
    let mut t = Vec::new();
    let b = d.as_bytes();
    let mut i = 0;
    while i < b.len() {
        let c = b[i] as char;
        if !c.is_ascii() {
            return Err(format!(
                "the character {:?} is not path data",
                &d[i..].chars().next().unwrap_or(c)
            ));
        } else if c.is_ascii_whitespace() || c == ',' {
            i += 1;
        } else if c.is_ascii_alphabetic() && c != 'e' && c != 'E' {
            t.push(Ok(c));
            i += 1;
        } else {
            let start = i;
            i += 1;
            while i < b.len() {
                let c = b[i] as char;
                let exp = matches!(b[i - 1], b'e' | b'E');
                if c.is_ascii_digit()
                    || c == '.'
                    || c == 'e'
                    || c == 'E'
                    || ((c == '-' || c == '+') && exp)
                {
                    i += 1;
                } else {
                    break;
                }
            }
            let s = &d[start..i];
            t.push(Err(number::number(s).ok_or_else(|| {
                format!("\"{s}\" is not a number of at most {MAX_NUMBER:e} in size")
            })?));
        }
    }
    Ok(t)
}

fn path(node: roxmltree::Node, s: &Style, out: &mut Out) -> Result<bool, FigureError> {
    let d = node.attribute("d").unwrap_or("");
    let bad = |m: String| err(node, format!("<path> d=\"{d}\": {m}"));
    let toks = tokens(d).map_err(bad)?;
    let (mut x, mut y, mut sx, mut sy) = (0.0, 0.0, 0.0, 0.0);
    let mut closed = false;
    let mut i = 0;
    let mut cmd = ' ';
    while i < toks.len() {
        if let Ok(c) = toks[i] {
            cmd = c;
            i += 1;
            if c == 'Z' || c == 'z' {
                out.ops.push_str("h ");
                (x, y) = (sx, sy);
                closed = true;
                continue;
            }
        } else if cmd == ' ' {
            return Err(bad("it does not start with a command".to_string()));
        }
        let arity = match cmd {
            'M' | 'm' | 'L' | 'l' => 2,
            'H' | 'h' | 'V' | 'v' => 1,
            'A' | 'a' => 7,
            'C' | 'c' => 6,
            'Q' | 'q' => 4,
            other => return Err(bad(format!("the command {other} is not translated"))),
        };
        let mut a = Vec::with_capacity(arity);
        for _ in 0..arity {
            match toks.get(i) {
                Some(Err(v)) => a.push(*v),
                _ => return Err(bad(format!("{cmd} needs {arity} numbers"))),
            }
            i += 1;
        }
        let rel = cmd.is_ascii_lowercase();
        let (ox, oy) = if rel { (x, y) } else { (0.0, 0.0) };
        match cmd.to_ascii_uppercase() {
            'M' => {
                (x, y) = (ox + a[0], oy + a[1]);
                (sx, sy) = (x, y);
                out.pt(s, x, y, "m");
                // Further pairs are lines.
                cmd = if rel { 'l' } else { 'L' };
            }
            'L' => {
                (x, y) = (ox + a[0], oy + a[1]);
                out.pt(s, x, y, "l");
            }
            'H' => {
                x = ox + a[0];
                out.pt(s, x, y, "l");
            }
            'V' => {
                y = oy + a[0];
                out.pt(s, x, y, "l");
            }
            'C' => {
                for k in [0, 2] {
                    let _ = write!(
                        out.ops,
                        "{} {} ",
                        num(out.x(s, ox + a[k])),
                        num(out.y(s, oy + a[k + 1]))
                    );
                }
                (x, y) = (ox + a[4], oy + a[5]);
                out.pt(s, x, y, "c");
            }
            'Q' => {
                // The quadratic as a cubic.
                let (qx, qy) = (ox + a[0], oy + a[1]);
                let (ex, ey) = (ox + a[2], oy + a[3]);
                let c1 = (x + 2.0 / 3.0 * (qx - x), y + 2.0 / 3.0 * (qy - y));
                let c2 = (ex + 2.0 / 3.0 * (qx - ex), ey + 2.0 / 3.0 * (qy - ey));
                for c in [c1, c2] {
                    let _ = write!(out.ops, "{} {} ", num(out.x(s, c.0)), num(out.y(s, c.1)));
                }
                (x, y) = (ex, ey);
                out.pt(s, x, y, "c");
            }
            _ => {
                let (ex, ey) = (ox + a[5], oy + a[6]);
                for (px, py) in arc(
                    (x, y),
                    (a[0], a[1]),
                    a[2],
                    a[3] != 0.0,
                    a[4] != 0.0,
                    (ex, ey),
                ) {
                    out.pt(s, px, py, "l");
                }
                (x, y) = (ex, ey);
            }
        }
    }
    Ok(closed)
}

/// An elliptical arc (SVG's endpoint form) as points along it, the end point last.
fn arc(
    (x1, y1): (f64, f64),
    (rx, ry): (f64, f64),
    rotation_deg: f64,
    large: bool,
    sweep: bool,
    (x2, y2): (f64, f64),
) -> Vec<(f64, f64)> {
    let (mut rx, mut ry) = (rx.abs(), ry.abs());
    if rx == 0.0 || ry == 0.0 || (x1 == x2 && y1 == y2) {
        return vec![(x2, y2)];
    }
    let phi = rotation_deg.to_radians();
    let (cp, sp) = (phi.cos(), phi.sin());
    let (dx, dy) = ((x1 - x2) / 2.0, (y1 - y2) / 2.0);
    let (x1p, y1p) = (cp * dx + sp * dy, -sp * dx + cp * dy);
    let lambda = (x1p / rx).powi(2) + (y1p / ry).powi(2);
    if lambda > 1.0 {
        rx *= lambda.sqrt();
        ry *= lambda.sqrt();
    }
    let num_ = (rx * ry).powi(2) - (rx * y1p).powi(2) - (ry * x1p).powi(2);
    let den = (rx * y1p).powi(2) + (ry * x1p).powi(2);
    let mut coef = (num_ / den).max(0.0).sqrt();
    if large == sweep {
        coef = -coef;
    }
    let (cxp, cyp) = (coef * rx * y1p / ry, -coef * ry * x1p / rx);
    let (cx, cy) = (
        cp * cxp - sp * cyp + (x1 + x2) / 2.0,
        sp * cxp + cp * cyp + (y1 + y2) / 2.0,
    );
    let angle = |ux: f64, uy: f64| uy.atan2(ux);
    let t1 = angle((x1p - cxp) / rx, (y1p - cyp) / ry);
    let mut dt = angle((-x1p - cxp) / rx, (-y1p - cyp) / ry) - t1;
    let tau = std::f64::consts::TAU;
    if sweep && dt < 0.0 {
        dt += tau;
    } else if !sweep && dt > 0.0 {
        dt -= tau;
    }
    let steps = ((dt.abs() / (std::f64::consts::PI / 24.0)).ceil() as usize).max(2);
    let mut pts: Vec<(f64, f64)> = (1..steps)
        .map(|k| {
            let t = t1 + dt * k as f64 / steps as f64;
            let (ex, ey) = (rx * t.cos(), ry * t.sin());
            (cp * ex - sp * ey + cx, sp * ex + cp * ey + cy)
        })
        .collect();
    pts.push((x2, y2));
    pts
}

/// A `<text>` as a label of the picture: its runs (tspans) as LaTeX text, lowered runs as
/// subscripts and raised ones as superscripts.
fn text(node: roxmltree::Node, s: &Style, out: &mut Out) -> Result<(), FigureError> {
    let mut body = String::new();
    let mut shift = 0.0;
    for child in node.children() {
        if child.is_text() {
            run(
                &mut body,
                out.label,
                child.text().unwrap_or(""),
                shift,
                s.italic,
            );
        } else if child.is_element() {
            if child.tag_name().name() != "tspan" {
                return Err(err(
                    child,
                    format!(
                        "the element <{}> in a <text> is not translated",
                        child.tag_name().name()
                    ),
                ));
            }
            if let Some(inner) = child.children().find(|c| c.is_element()) {
                return Err(err(
                    inner,
                    "an element in a <tspan> is not translated".to_string(),
                ));
            }
            let ts = inherit(child, s)?;
            shift += number(child, "dy")?;
            let own = match child.attribute("baseline-shift") {
                Some("sub") => 1.0,
                Some("super") => -1.0,
                None => 0.0,
                Some(v) => {
                    return Err(err(
                        child,
                        format!("<tspan> baseline-shift=\"{v}\" is not translated"),
                    ));
                }
            };
            let mut piece = String::new();
            run(
                &mut piece,
                out.label,
                child.text().unwrap_or(""),
                shift + own,
                ts.italic,
            );
            if ts.colour != s.colour {
                let _ = write!(
                    body,
                    "\\textcolor[rgb]{{{}}}{{{piece}}}",
                    rgb(ts.colour, 1.0).replace(' ', ",")
                );
            } else {
                body.push_str(&piece);
            }
        }
    }
    if body.trim().is_empty() {
        return Ok(());
    }
    let align = match s.anchor.as_str() {
        "middle" => 'c',
        "end" => 'r',
        _ => 'l',
    };
    let (x, y) = (out.x(s, number(node, "x")?), out.y(s, number(node, "y")?));
    // A label far outside the picture would be a TeX dimension too large.
    let (w, h) = (out.width, out.height);
    if !(-w..=2.0 * w).contains(&x) || !(-h..=2.0 * h).contains(&y) {
        return Err(err(
            node,
            format!(
                "the <text> at ({}, {}) lies too far outside the drawing: a label stays within the drawing's size of its edges",
                num(x + out.min_x),
                num(out.height - y + out.min_y)
            ),
        ));
    }
    let colour = rgb(s.colour, 1.0).replace(' ', ",");
    let _ = writeln!(
        out.labels,
        "\\put({},{}){{\\makebox[0pt][{align}]{{\\small\\textcolor[rgb]{{{colour}}}{{{}}}}}}}",
        num(x),
        num(y),
        body.trim()
    );
    Ok(())
}

fn run(out: &mut String, label: &Text, text: &str, shift: f64, italic: bool) {
    if text.is_empty() {
        return;
    }
    let mut t = label(text);
    if italic {
        t = format!("\\textit{{{t}}}");
    }
    if shift > 0.0 {
        t = format!("\\textsubscript{{{t}}}");
    } else if shift < 0.0 {
        t = format!("\\textsuperscript{{{t}}}");
    }
    out.push_str(&t);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn svg(body: &str) -> String {
        format!("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 50\">{body}</svg>")
    }

    /// Each element type and what its picture must contain.
    #[test]
    fn each_element_is_translated() {
        let cases: [(&str, &[&str]); 13] = [
            (
                "<line x1=\"0\" y1=\"0\" x2=\"10\" y2=\"20\" stroke=\"currentColor\"/>",
                &["0 50 m 10 30 l ", " S Q"],
            ),
            (
                "<polyline points=\"0,0 10,10 20,0\" stroke=\"currentColor\" fill=\"none\"/>",
                &["0 50 m 10 40 l 20 50 l S"],
            ),
            (
                "<polygon points=\"0,0 10,10 20,0\" fill=\"currentColor\"/>",
                &["0 50 m 10 40 l 20 50 l h ", " rg ", "f Q"],
            ),
            (
                "<path d=\"M0 0 L10 0 H20 V10 Z\" fill=\"currentColor\" stroke=\"none\"/>",
                &["0 50 m 10 50 l 20 50 l 20 40 l h f Q"],
            ),
            (
                "<path d=\"m1 1 l2 3 h1 v1\" stroke=\"currentColor\" fill=\"none\"/>",
                &["1 49 m 3 46 l 4 46 l 4 45 l S"],
            ),
            (
                "<path d=\"M0 0 Q10 0 10 10 C10 20 20 20 20 10\" stroke=\"currentColor\" fill=\"none\"/>",
                &[" c ", "20 40 c S"],
            ),
            (
                "<path d=\"M10 0 A10 10 0 0 1 0 10\" stroke=\"currentColor\" fill=\"none\"/>",
                &["10 50 m ", "0 40 l S"],
            ),
            (
                "<circle cx=\"50\" cy=\"25\" r=\"5\" fill=\"currentColor\"/>",
                &["55 25 m ", " c ", "h f Q"],
            ),
            (
                "<circle class=\"kx-paper\" cx=\"5\" cy=\"5\" r=\"2\" stroke=\"currentColor\"/>",
                &["1 1 1 rg", " B Q"],
            ),
            (
                "<ellipse cx=\"50\" cy=\"25\" rx=\"5\" ry=\"2\" fill=\"none\" stroke=\"currentColor\"/>",
                &["55 25 m ", "h S"],
            ),
            (
                "<rect x=\"1\" y=\"1\" width=\"2\" height=\"3\" fill=\"currentColor\"/>",
                &["1 49 m 3 49 l 3 46 l 1 46 l h f"],
            ),
            (
                "<line class=\"kx-accent\" x1=\"0\" y1=\"0\" x2=\"1\" y2=\"1\" stroke=\"currentColor\" stroke-width=\"2\" stroke-dasharray=\"5 3\"/>",
                &["0.12 0.37 0.75 RG 2 w 0 J 0 j [5 3] 0 d"],
            ),
            (
                "<text x=\"50\" y=\"10\" text-anchor=\"middle\" class=\"kx-faint\"><tspan font-style=\"italic\">x</tspan><tspan dy=\"4.5\">1</tspan> &amp; θ</text>",
                &[
                    "\\put(50,40){\\makebox[0pt][c]{",
                    "\\textcolor[rgb]{0.42,0.42,0.44}",
                    "\\textit{x}\\textsubscript{1",
                    "\\&",
                    "\\theta",
                ],
            ),
        ];
        for (body, wanted) in cases {
            let tex = picture(&svg(body), "A caption.").unwrap_or_else(|e| panic!("{body}: {e}"));
            for w in wanted {
                assert!(tex.contains(w), "{body}:\n{tex}\nlacks {w}");
            }
            assert!(tex.contains("\\begin{picture}(100,50)"), "{tex}");
            assert!(tex.contains("A caption."), "{tex}");
        }
    }

    #[test]
    fn the_paper_title_and_style_are_skipped() {
        let tex = picture(
            &svg("<title>t</title><desc>d</desc><style>.a{}</style><rect class=\"kx-paper\" width=\"100\" height=\"50\"/>"),
            "",
        )
        .expect("translates");
        assert!(!tex.contains(" m "), "{tex}");
    }

    #[test]
    fn what_is_not_understood_is_refused_with_its_line() {
        let cases = [
            ("<image href=\"a.png\"/>", "<image>"),
            ("<g transform=\"rotate(30)\"><line/></g>", "transform"),
            (
                "<path d=\"M0 0 S1 1 2 2\" stroke=\"currentColor\"/>",
                "command S",
            ),
            ("<path d=\"M0 0 L1\"/>", "needs 2 numbers"),
            ("<line stroke=\"#f00\"/>", "colour"),
            ("<text x=\"1\" y=\"1\"><a>x</a></text>", "<a>"),
            ("<polygon points=\"1,2,3\"/>", "points"),
            // Numbers beyond floating point, or too large for print, never reach the PDF.
            ("<line x1=\"NaN\" stroke=\"currentColor\"/>", "not a number"),
            ("<line x1=\"inf\" stroke=\"currentColor\"/>", "not a number"),
            (
                "<circle r=\"1e999\" fill=\"currentColor\"/>",
                "not a number",
            ),
            (
                "<line stroke-width=\"2e6\" stroke=\"currentColor\"/>",
                "at most 1e6",
            ),
            ("<polygon points=\"0,0 inf,1 1,1\"/>", "points"),
            (
                "<path d=\"M0 0 L1e999 0\" stroke=\"currentColor\"/>",
                "at most 1e6",
            ),
            (
                "<path d=\"M0 0 Lnan 0\" stroke=\"currentColor\"/>",
                "L needs 2 numbers",
            ),
            (
                "<path d=\"M0 0 L1 \u{e9}\" stroke=\"currentColor\"/>",
                "not path data",
            ),
            ("<g transform=\"translate(1e999)\"><line/></g>", "transform"),
            // A label beyond TeX's dimensions.
            ("<text x=\"5\" y=\"0\">far</text>", "too far outside"),
            (
                "<g transform=\"translate(0 -9)\"><text x=\"0\" y=\"0\">far</text></g>",
                "too far outside",
            ),
        ];
        for (body, what) in cases {
            let doc = format!(
                "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 1 1\">\n{body}</svg>"
            );
            let e = picture(&doc, "").expect_err(body);
            assert!(e.message.contains(what), "{body}: {e}");
            assert_eq!(e.line, 2, "{body}: {e}");
        }
        // A drawing too large, too small or too tall for TeX's dimensions.
        for view in ["0 0 20000 10", "0 0 0.01 0.01", "0 0 1 100", "0 0 10 6000"] {
            let doc = format!("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"{view}\"/>");
            let e = picture(&doc, "").expect_err(view);
            assert!(e.message.contains("the print draws a width"), "{view}: {e}");
        }
        assert!(picture("<svg", "").is_err());
        assert!(picture("<svg xmlns=\"http://www.w3.org/2000/svg\"/>", "").is_err());
    }

    /// Every drawing of the lessons translates.
    #[test]
    fn every_lesson_drawing_translates() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("problems");
        let mut seen = 0;
        for chapter in std::fs::read_dir(&root).expect("problems/") {
            let chapter = chapter.expect("entry").path();
            let Ok(files) = std::fs::read_dir(&chapter) else {
                continue;
            };
            for f in files {
                let f = f.expect("entry").path();
                if f.extension().is_some_and(|e| e == "svg") {
                    let svg = std::fs::read_to_string(&f).expect("reads");
                    picture(&svg, "").unwrap_or_else(|e| panic!("{}: {e}", f.display()));
                    seen += 1;
                }
            }
        }
        assert!(seen > 0);
    }
}
