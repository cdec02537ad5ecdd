//! The SVG of a chart: panels side by side, each with its axes, the value range at the ends of
//! each axis, its curves and its key. Deterministic text (fixed precision and order).

use std::fmt::Write;

use crate::render::svg::style::{num, open};
use crate::render::svg::text::escape;
use crate::solution::figure::{Chart, Panel};

const COLOURS: [&str; 4] = ["kx-accent", "kx-accent2", "kx-accent3", "kx-ink"];
/// A plot panel's size, and an equal-aspect panel's, in CSS pixels.
const PLOT: (f64, f64) = (300.0, 230.0);
const SQUARE: f64 = 440.0;
/// Margins: left (for the y range), right, top (for the key), bottom (for the x range).
const MARGIN: (f64, f64, f64, f64) = (58.0, 14.0, 30.0, 44.0);

/// A value as the axes write it: at most 3 decimals, trailing zeros dropped, a proper minus.
fn value(v: f64) -> String {
    crate::print::numbers::figure(v)
}

/// The data range of a panel, widened where it is flat: ((x0, x1), (y0, y1)).
fn range(p: &Panel) -> ((f64, f64), (f64, f64)) {
    let pts = p.series.iter().flat_map(|s| s.points.iter());
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in pts {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if x0 > x1 {
        return ((0.0, 1.0), (0.0, 1.0));
    }
    let widen = |a: f64, b: f64| {
        if (b - a).abs() < 1e-12 {
            let m = a.abs().max(1.0) * 0.5;
            (a - m, b + m)
        } else {
            let m = (b - a) * 0.06;
            (a - m, b + m)
        }
    };
    let (x0, x1) = if p.equal || (x1 - x0).abs() < 1e-12 {
        widen(x0, x1)
    } else {
        (x0, x1)
    };
    let (y0, y1) = widen(y0, y1);
    if p.equal {
        let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        let h = (x1 - x0).max(y1 - y0) / 2.0;
        return ((cx - h, cx + h), (cy - h, cy + h));
    }
    ((x0, x1), (y0, y1))
}

/// The chart as an SVG document.
pub(crate) fn chart_svg(c: &Chart) -> String {
    let size = |p: &Panel| if p.equal { (SQUARE, SQUARE) } else { PLOT };
    let w: f64 = c.panels.iter().map(|p| size(p).0).sum::<f64>().max(1.0);
    let h: f64 = c.panels.iter().map(|p| size(p).1).fold(1.0, f64::max);
    let mut s = open(w, h, Some(&c.title));
    let mut left = 0.0;
    for p in &c.panels {
        let (pw, ph) = size(p);
        panel(&mut s, p, left, pw, ph);
        left += pw;
    }
    s.push_str("</svg>\n");
    s
}

fn panel(s: &mut String, p: &Panel, left: f64, pw: f64, ph: f64) {
    let ((x0, x1), (y0, y1)) = range(p);
    let (l, r, t, b) = MARGIN;
    let (ax, ay) = (left + l, t);
    let (aw, ah) = (pw - l - r, ph - t - b);
    let px = |x: f64| ax + (x - x0) / (x1 - x0) * aw;
    let py = |y: f64| ay + ah - (y - y0) / (y1 - y0) * ah;
    // The frame and the zero lines.
    let _ = writeln!(
        s,
        "<rect class=\"kx-grid\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"currentColor\" stroke-width=\"1\"/>",
        num(ax),
        num(ay),
        num(aw),
        num(ah)
    );
    if y0 < 0.0 && y1 > 0.0 {
        let _ = writeln!(
            s,
            "<path class=\"kx-faint\" d=\"M {} {y} L {} {y}\" stroke=\"currentColor\" stroke-width=\"1\"/>",
            num(ax),
            num(ax + aw),
            y = num(py(0.0))
        );
    }
    if p.equal && x0 < 0.0 && x1 > 0.0 {
        let _ = writeln!(
            s,
            "<path class=\"kx-faint\" d=\"M {x} {} L {x} {}\" stroke=\"currentColor\" stroke-width=\"1\"/>",
            num(ay),
            num(ay + ah),
            x = num(px(0.0))
        );
    }
    for m in &p.marks {
        let _ = writeln!(
            s,
            "<path class=\"kx-faint\" d=\"M {x} {} L {x} {}\" stroke=\"currentColor\" stroke-width=\"1\" stroke-dasharray=\"4 4\"/>",
            num(ay),
            num(ay + ah),
            x = num(px(*m))
        );
    }
    // The curves.
    for c in &p.series {
        let colour = COLOURS[c.colour % COLOURS.len()];
        let pts: Vec<String> = c
            .points
            .iter()
            .map(|&(x, y)| format!("{},{}", num(px(x)), num(py(y))))
            .collect();
        let dash = if c.dashed {
            " stroke-dasharray=\"7 4\""
        } else {
            ""
        };
        let _ = writeln!(
            s,
            "<polyline class=\"{colour}\" points=\"{}\" fill=\"none\" stroke=\"currentColor\" stroke-width=\"2.2\" stroke-linejoin=\"round\"{dash}/>",
            pts.join(" ")
        );
        if c.dots {
            for &(x, y) in &c.points {
                let _ = writeln!(
                    s,
                    "<circle class=\"{colour}\" cx=\"{}\" cy=\"{}\" r=\"3.5\" fill=\"currentColor\" stroke=\"currentColor\"/>",
                    num(px(x)),
                    num(py(y))
                );
            }
        }
    }
    // The ranges, the axes' names and the key.
    let text = |s: &mut String, x: f64, y: f64, anchor: &str, class: &str, body: &str| {
        let _ = writeln!(
            s,
            "<text class=\"{class}\" x=\"{}\" y=\"{}\" text-anchor=\"{anchor}\" font-size=\"12\">{}</text>",
            num(x),
            num(y),
            escape(body)
        );
    };
    text(s, ax - 6.0, ay + 10.0, "end", "kx-faint", &value(y1));
    text(s, ax - 6.0, ay + ah, "end", "kx-faint", &value(y0));
    text(s, ax, ay + ah + 16.0, "start", "kx-faint", &value(x0));
    text(s, ax + aw, ay + ah + 16.0, "end", "kx-faint", &value(x1));
    text(
        s,
        ax + aw / 2.0,
        ay + ah + 34.0,
        "middle",
        "kx-ink",
        &p.x_label,
    );
    text(s, left + 6.0, ay - 12.0, "start", "kx-ink", &p.y_label);
    let mut kx = ax + aw;
    for c in p.series.iter().rev() {
        if let Some(label) = &c.label {
            text(
                s,
                kx,
                ay - 12.0,
                "end",
                COLOURS[c.colour % COLOURS.len()],
                label,
            );
            kx -= 9.0 * label.chars().count() as f64 + 16.0;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solution::figure::Series;

    #[test]
    fn a_chart_follows_the_style_rules_and_is_deterministic() {
        let series = |k: usize| Series {
            points: (0..=10)
                .map(|i| (i as f64 / 10.0, (i * k) as f64))
                .collect(),
            colour: k,
            dashed: k == 2,
            dots: k == 1,
            label: Some(format!("s{k}")),
        };
        let c = Chart {
            title: "t".into(),
            panels: vec![
                Panel {
                    x_label: "t".into(),
                    y_label: "q".into(),
                    series: vec![series(0), series(1)],
                    marks: vec![0.5],
                    equal: false,
                },
                Panel {
                    x_label: "x".into(),
                    y_label: "y".into(),
                    series: vec![series(2)],
                    marks: vec![],
                    equal: true,
                },
            ],
        };
        let a = chart_svg(&c);
        assert_eq!(a, chart_svg(&c));
        assert!(
            crate::render::svg::lint(&a).is_empty(),
            "{:?}",
            crate::render::svg::lint(&a)
        );
        assert!(roxmltree::Document::parse(&a).is_ok());
        assert_eq!(a.matches("<polyline").count(), 3);
    }
}
