//! The one style of every figure and the rules a figure follows: see the module above
//! ([`crate::render::svg`]) for the design. The classes and variables are here so that every
//! writer (arms, planes, frames in space) draws with the same ones.

use std::fmt::Write;

use crate::render::svg::text;

/// The smallest font size any figure uses, in CSS pixels at the figure's natural size.
pub const MIN_FONT: f64 = 12.0;

/// The one style of every figure: the colour variables (light, dark, print) and the classes.
pub const STYLE: &str = "\
.kx-fig{--kx-ink:var(--fg,#1d1d1f);--kx-faint:#6b6b70;--kx-grid:#d9d8d3;\
--kx-accent:#1f5fbf;--kx-accent2:#b83227;--kx-accent3:#2b7a4b;--kx-fill:#1f5fbf;\
--kx-paper:var(--bg,#ffffff);color:var(--kx-ink)}
@media (prefers-color-scheme:dark){.kx-fig{--kx-ink:var(--fg,#e4e2dc);--kx-faint:#a3a19b;\
--kx-grid:#3e3f44;--kx-accent:#80b3f5;--kx-accent2:#f28b7d;--kx-accent3:#72d39e;\
--kx-fill:#80b3f5;--kx-paper:var(--bg,#1b1c1e)}}
@media print{.kx-fig{--kx-ink:#000000;--kx-faint:#555555;--kx-grid:#c8c8c8;\
--kx-accent:#1a3f80;--kx-accent2:#8c1c13;--kx-accent3:#1d5c38;--kx-fill:#000000;\
--kx-paper:#ffffff}}
.kx-fig .kx-ink{color:var(--kx-ink);stroke:var(--kx-ink)}
.kx-fig .kx-faint{color:var(--kx-faint);stroke:var(--kx-faint)}
.kx-fig .kx-grid{color:var(--kx-grid);stroke:var(--kx-grid)}
.kx-fig .kx-accent{color:var(--kx-accent);stroke:var(--kx-accent)}
.kx-fig .kx-accent2{color:var(--kx-accent2);stroke:var(--kx-accent2)}
.kx-fig .kx-accent3{color:var(--kx-accent3);stroke:var(--kx-accent3)}
.kx-fig .kx-fill{fill:var(--kx-fill)}
.kx-fig .kx-paper{fill:var(--kx-paper)}
.kx-fig text{fill:currentColor;font-family:system-ui,-apple-system,'Segoe UI',sans-serif}
.kx-fig text:not(.kx-halo){stroke:none}
.kx-fig text.kx-math{font-family:'STIX Two Text','Times New Roman','DejaVu Serif',serif;font-style:italic}
.kx-fig text.kx-halo{paint-order:stroke;stroke:var(--kx-paper);stroke-width:4px;stroke-linejoin:round}
";

/// A number at two decimals, without a negative zero.
pub(crate) fn num(x: f64) -> String {
    let s = format!("{x:.2}");
    if s == "-0.00" { "0.00".into() } else { s }
}

/// An arc about `c` (pixels, y down) of radius `r` from the angle `from` to `to` (radians,
/// anticlockwise positive, as in the world), and its arrowhead at `to` pointing along the
/// sense, of length `head`: the path data of each (`M … A …` and `M … L … L …`).
pub(crate) fn arc_and_head(
    c: (f64, f64),
    r: f64,
    from: f64,
    to: f64,
    head: f64,
) -> (String, String) {
    let d = to - from;
    let p = |a: f64| (c.0 + r * a.cos(), c.1 - r * a.sin());
    let (a, b) = (p(from), p(to));
    // World anticlockwise is anticlockwise on the page too: SVG's sweep flag 0.
    let sweep = if d > 0.0 { 0 } else { 1 };
    let large = if d.abs() > std::f64::consts::PI { 1 } else { 0 };
    // The tangent at the end, in pixels, pointing along the sense, and its normal.
    let sg = d.signum();
    let (tx, ty) = (-to.sin() * sg, -to.cos() * sg);
    let (nx, ny) = (-ty, tx);
    let arc = format!(
        "M {} {} A {r} {r} 0 {large} {sweep} {} {}",
        num(a.0),
        num(a.1),
        num(b.0),
        num(b.1),
        r = num(r)
    );
    let head = format!(
        "M {} {} L {} {} L {} {}",
        num(b.0 - head * tx + head * 0.6 * nx),
        num(b.1 - head * ty + head * 0.6 * ny),
        num(b.0),
        num(b.1),
        num(b.0 - head * tx - head * 0.6 * nx),
        num(b.1 - head * ty - head * 0.6 * ny),
    );
    (arc, head)
}

/// The start of a figure of `w` × `h` CSS pixels (user units are pixels): the root with the
/// figure class, the title, the style and the paper behind the figure. End it with `</svg>`.
pub fn open(w: f64, h: f64, title: Option<&str>) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"kx-fig\" viewBox=\"0 0 {w} {h}\" width=\"{w}\" height=\"{h}\" font-size=\"13\" role=\"img\">",
        w = num(w),
        h = num(h)
    );
    if let Some(t) = title {
        let _ = writeln!(s, "<title>{}</title>", text::escape(t));
    }
    let _ = writeln!(s, "<style>\n{STYLE}</style>");
    let _ = writeln!(
        s,
        "<rect class=\"kx-paper\" width=\"{}\" height=\"{}\" rx=\"6\" fill=\"none\"/>",
        num(w),
        num(h)
    );
    s
}

/// What breaks the figures' rules in an SVG document: a font size below [`MIN_FONT`], a fill
/// or stroke that is a fixed colour (anything but `none` or `currentColor`), a colour written
/// outside the `<style>` block (`#…`, `rgb(`, a `style=` attribute), a root without the
/// figure class or a missing style. Empty when the figure follows them.
pub fn lint(svg: &str) -> Vec<String> {
    let mut out = Vec::new();
    if !svg.contains("class=\"kx-fig\"") {
        out.push("the root has no kx-fig class".to_string());
    }
    let body = match (svg.find("<style>"), svg.find("</style>")) {
        (Some(a), Some(b)) if a < b => format!("{}{}", &svg[..a], &svg[b + "</style>".len()..]),
        _ => {
            out.push("no <style> block".to_string());
            svg.to_string()
        }
    };
    for (name, value) in attributes(&body) {
        match name {
            "font-size" => match value.trim_end_matches("px").parse::<f64>() {
                Ok(v) if v >= MIN_FONT => {}
                _ => out.push(format!("font-size=\"{value}\" (at least {MIN_FONT})")),
            },
            "fill" | "stroke" | "color" | "stop-color" | "flood-color"
                if !matches!(value, "none" | "currentColor") =>
            {
                out.push(format!("{name}=\"{value}\" (use the classes)"));
            }
            "style" => out.push(format!("style=\"{value}\" (use the classes)")),
            _ => {}
        }
    }
    for bad in ["rgb(", "hsl(", "var(--"] {
        if body.contains(bad) {
            out.push(format!("{bad} outside the style block"));
        }
    }
    out
}

/// The `name="value"` attributes of the tags of an SVG text, in order.
fn attributes(svg: &str) -> Vec<(&str, &str)> {
    let mut out = Vec::new();
    let mut rest = svg;
    while let Some(lt) = rest.find('<') {
        let Some(gt) = rest[lt..].find('>') else {
            break;
        };
        let tag = &rest[lt + 1..lt + gt];
        rest = &rest[lt + gt + 1..];
        let mut t = tag;
        while let Some(eq) = t.find("=\"") {
            let name = t[..eq].rsplit([' ', '\n', '\t']).next().unwrap_or("");
            let Some(end) = t[eq + 2..].find('"') else {
                break;
            };
            out.push((name, &t[eq + 2..eq + 2 + end]));
            t = &t[eq + 2 + end + 1..];
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_style_has_light_dark_and_print() {
        assert!(STYLE.contains("@media (prefers-color-scheme:dark)"));
        assert!(STYLE.contains("@media print"));
        for class in [
            "kx-ink",
            "kx-faint",
            "kx-grid",
            "kx-accent",
            "kx-accent2",
            "kx-accent3",
            "kx-fill",
            "kx-paper",
        ] {
            assert!(STYLE.contains(&format!(".kx-fig .{class}{{")), "{class}");
        }
        // Every variable the classes read is defined in the light, dark and print blocks.
        let blocks: Vec<&str> = STYLE.split("@media").collect();
        assert_eq!(blocks.len(), 3);
        for var in [
            "--kx-ink:",
            "--kx-faint:",
            "--kx-grid:",
            "--kx-accent:",
            "--kx-accent2:",
            "--kx-accent3:",
            "--kx-fill:",
            "--kx-paper:",
        ] {
            for b in &blocks {
                assert!(b.contains(var), "{var} in {b}");
            }
        }
        let o = open(100.0, 50.0, Some("a < b"));
        assert!(o.contains("class=\"kx-fig\"") && o.contains("<title>a &lt; b</title>"));
        assert_eq!(num(-0.001), "0.00");
        assert!(lint(&format!("{o}</svg>")).is_empty(), "{:?}", lint(&o));
    }

    #[test]
    fn the_lint_finds_what_breaks_the_rules() {
        let o = open(10.0, 10.0, None);
        for (bad, want) in [
            ("<text font-size=\"9\">a</text>", "font-size=\"9\""),
            ("<path fill=\"#ffffff\"/>", "fill=\"#ffffff\""),
            ("<path stroke=\"black\"/>", "stroke=\"black\""),
            ("<g style=\"fill:red\"/>", "style="),
        ] {
            let found = lint(&format!("{o}{bad}</svg>"));
            assert!(found.iter().any(|f| f.contains(want)), "{bad}: {found:?}");
        }
        assert!(!lint("<svg><circle r=\"1\"/></svg>").is_empty());
    }
}
