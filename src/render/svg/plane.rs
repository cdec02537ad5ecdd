//! The SVG of a 2D transformation: grid, axes with tick labels, the shape before (solid)
//! and after (dashed), labelled points and any pivots. Deterministic text: fixed precision,
//! fixed order, so pages stay byte-identical.

use std::fmt::Write;

use crate::render::svg::text::escape;
use crate::render::svg::{num, open};
use crate::solution::figure::Figure2d;

const WIDTH: f64 = 480.0;
const MARGIN: f64 = 28.0;

/// A tick label: at most two decimals, trailing zeros dropped.
fn tick(x: f64) -> String {
    let s = num(x);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_string() }
}

/// A grid step of 1, 2 or 5 times a power of ten, giving about eight lines across.
fn step(range: f64) -> f64 {
    let raw = (range / 8.0).max(1e-9);
    let p = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * p)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * p)
}

/// The figure as an SVG document.
pub(crate) fn plane_svg(f: &Figure2d) -> String {
    let all = f
        .before
        .iter()
        .chain(&f.after)
        .map(|(_, p)| *p)
        .chain(f.pivots.iter().copied())
        .chain([(0.0, 0.0)])
        .filter(|(x, y)| x.is_finite() && y.is_finite());
    let (mut x0, mut x1, mut y0, mut y1) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for (x, y) in all {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    let st = step((x1 - x0).max(y1 - y0).max(1.0));
    let (x0, x1) = ((x0 / st).floor() * st - st, (x1 / st).ceil() * st + st);
    let (y0, y1) = ((y0 / st).floor() * st - st, (y1 / st).ceil() * st + st);
    let scale = (WIDTH - 2.0 * MARGIN) / (x1 - x0).max(y1 - y0);
    let w = (x1 - x0) * scale + 2.0 * MARGIN;
    let h = (y1 - y0) * scale + 2.0 * MARGIN;
    let px = |x: f64| MARGIN + (x - x0) * scale;
    let py = |y: f64| MARGIN + (y1 - y) * scale;
    let mut s = open(w, h, None);
    s.push_str("<g class=\"grid kx-grid\" stroke=\"currentColor\" stroke-opacity=\"0.5\" stroke-width=\"0.8\">\n");
    let lines = |lo: f64, hi: f64| {
        let n = ((hi - lo) / st).round() as i64;
        (0..=n).map(move |k| lo + k as f64 * st)
    };
    for x in lines(x0, x1) {
        let _ = writeln!(
            s,
            r#"<line x1="{}" y1="{}" x2="{}" y2="{}"/>"#,
            num(px(x)),
            num(py(y0)),
            num(px(x)),
            num(py(y1))
        );
    }
    for y in lines(y0, y1) {
        let _ = writeln!(
            s,
            r#"<line x1="{}" y1="{}" x2="{}" y2="{}"/>"#,
            num(px(x0)),
            num(py(y)),
            num(px(x1)),
            num(py(y))
        );
    }
    s.push_str("</g>\n<g class=\"axes kx-ink\" stroke=\"currentColor\" stroke-width=\"1.2\">\n");
    let _ = writeln!(
        s,
        r#"<line x1="{}" y1="{}" x2="{}" y2="{}"/>"#,
        num(px(x0)),
        num(py(0.0)),
        num(px(x1)),
        num(py(0.0))
    );
    let _ = writeln!(
        s,
        r#"<line x1="{}" y1="{}" x2="{}" y2="{}"/>"#,
        num(px(0.0)),
        num(py(y0)),
        num(px(0.0)),
        num(py(y1))
    );
    s.push_str("</g>\n<g class=\"ticks kx-faint\" fill=\"currentColor\" font-size=\"12\">\n");
    for x in lines(x0, x1).filter(|x| x.abs() > st / 2.0) {
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
            num(px(x)),
            num(py(0.0) + 14.0),
            tick(x)
        );
    }
    for y in lines(y0, y1).filter(|y| y.abs() > st / 2.0) {
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" text-anchor="end">{}</text>"#,
            num(px(0.0) - 4.0),
            num(py(y) + 4.0),
            tick(y)
        );
    }
    s.push_str("</g>\n");
    let _ = writeln!(
        s,
        r#"<text class="kx-ink kx-math" x="{}" y="{}" font-size="15">x</text>"#,
        num(px(x1) - 12.0),
        num(py(0.0) - 6.0)
    );
    let _ = writeln!(
        s,
        r#"<text class="kx-ink kx-math" x="{}" y="{}" font-size="15">y</text>"#,
        num(px(0.0) + 6.0),
        num(py(y1) + 14.0)
    );
    for (class, pts, colour, dash) in [
        ("before", &f.before, "kx-accent", ""),
        (
            "after",
            &f.after,
            "kx-accent2",
            r#" stroke-dasharray="6 3""#,
        ),
    ] {
        let _ = writeln!(
            s,
            r#"<g class="{class} {colour}" stroke="currentColor" fill="currentColor">"#
        );
        if f.polygon && pts.len() > 1 {
            let list: Vec<String> = pts
                .iter()
                .map(|(_, (x, y))| format!("{},{}", num(px(*x)), num(py(*y))))
                .collect();
            let _ = writeln!(
                s,
                r#"<polygon points="{}" fill-opacity="0.12" stroke-width="1.6"{dash}/>"#,
                list.join(" ")
            );
        }
        for (label, (x, y)) in pts.iter() {
            let _ = writeln!(
                s,
                r#"<circle cx="{}" cy="{}" r="3"/>"#,
                num(px(*x)),
                num(py(*y))
            );
            let _ = writeln!(
                s,
                r#"<text x="{}" y="{}" stroke="none">{}</text>"#,
                num(px(*x) + 5.0),
                num(py(*y) - 5.0),
                escape(label)
            );
        }
        s.push_str("</g>\n");
    }
    if !f.pivots.is_empty() {
        s.push_str("<g class=\"pivot kx-ink\" stroke=\"currentColor\" stroke-width=\"1.4\">\n");
        for (x, y) in &f.pivots {
            let (cx, cy) = (px(*x), py(*y));
            let _ = writeln!(
                s,
                r#"<line x1="{}" y1="{}" x2="{}" y2="{}"/>"#,
                num(cx - 4.0),
                num(cy - 4.0),
                num(cx + 4.0),
                num(cy + 4.0)
            );
            let _ = writeln!(
                s,
                r#"<line x1="{}" y1="{}" x2="{}" y2="{}"/>"#,
                num(cx - 4.0),
                num(cy + 4.0),
                num(cx + 4.0),
                num(cy - 4.0)
            );
        }
        s.push_str("</g>\n");
    }
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_and_numbers_are_fixed() {
        let cases = [(1.0, 0.2), (7.0, 1.0), (40.0, 5.0), (0.05, 0.01)];
        for (range, want) in cases {
            assert!((step(range) - want).abs() < 1e-12, "{range}");
        }
        assert_eq!(num(-0.0001), "0.00");
        assert_eq!(tick(2.5), "2.5");
        let f = Figure2d {
            polygon: true,
            before: vec![
                ("A".into(), (0.0, 0.0)),
                ("B".into(), (2.0, 0.0)),
                ("C".into(), (0.0, 1.0)),
            ],
            after: vec![
                ("A'".into(), (0.0, 0.0)),
                ("B'".into(), (0.0, 2.0)),
                ("C'".into(), (-1.0, 0.0)),
            ],
            pivots: vec![],
        };
        assert_eq!(plane_svg(&f), plane_svg(&f));
        assert!(plane_svg(&f).contains("<polygon"));
        assert_eq!(
            crate::render::svg::lint(&plane_svg(&f)),
            Vec::<String>::new()
        );
    }
}
