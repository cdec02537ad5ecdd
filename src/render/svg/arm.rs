//! The SVG of an arm figure: the reachable annulus, the arm in each inverse-kinematics
//! branch, the target and the end orientation. The text is deterministic: fixed precision,
//! fixed order, no randomness, so pages stay byte-identical.

use std::fmt::Write;

use crate::render::svg::text::escape;
use crate::solution::figure::ArmFigure;
use crate::solution::words::Lang;

const COLOURS: [&str; 3] = ["#1f5fa8", "#c0392b", "#2e8b57"];
const SIZE: f64 = 360.0;

/// A number at fixed precision, without a negative zero.
fn n(v: f64) -> String {
    let s = format!("{v:.3}");
    if s == "-0.000" { "0.000".into() } else { s }
}

fn circle_path(r: f64) -> String {
    format!(
        "M {} 0 A {r} {r} 0 1 0 {} 0 A {r} {r} 0 1 0 {} 0 Z",
        n(r),
        n(-r),
        n(r),
        r = n(r)
    )
}

/// The joints of the arm at `q`: base, each joint, and the end (y pointing up).
fn points(lengths: &[f64], q: &[f64]) -> Vec<(f64, f64)> {
    let (mut x, mut y, mut a) = (0.0, 0.0, 0.0);
    let mut out = vec![(0.0, 0.0)];
    for (l, t) in lengths.iter().zip(q) {
        a += t;
        x += l * a.cos();
        y += l * a.sin();
        out.push((x, y));
    }
    out
}

/// The figure as an SVG document, its key in `lang`. World y points up; SVG y is flipped.
pub(crate) fn arm_svg(f: &ArmFigure, lang: Lang) -> String {
    let reach: f64 = f.lengths.iter().sum();
    let extent = reach
        .max(f.target.0.hypot(f.target.1))
        .max(f.annulus.1)
        .max(1e-9)
        * 1.2;
    let unit = extent / 60.0;
    let mut s = String::new();
    let _ = write!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{w}\" viewBox=\"{} {} {} {}\" role=\"img\">\n<title>{}</title>\n",
        n(-extent),
        n(-extent),
        n(2.0 * extent),
        n(2.0 * extent),
        escape(&f.title),
        w = SIZE
    );
    let _ = writeln!(s, "<g transform=\"scale(1,-1)\">");
    // The reachable annulus of the wrist.
    let mut d = circle_path(f.annulus.1);
    if f.annulus.0 > 0.0 {
        d.push(' ');
        d.push_str(&circle_path(f.annulus.0));
    }
    let _ = writeln!(
        s,
        "<path d=\"{d}\" fill=\"#e8f0fa\" fill-rule=\"evenodd\" stroke=\"#9db7d5\" stroke-width=\"{}\"/>",
        n(unit * 0.3)
    );
    // Axes.
    let _ = writeln!(
        s,
        "<path d=\"M {a} 0 L {b} 0 M 0 {a} L 0 {b}\" stroke=\"#b0b0b0\" stroke-width=\"{}\"/>",
        n(unit * 0.25),
        a = n(-extent),
        b = n(extent)
    );
    // Each pose: links as a polyline, joints as small circles.
    for (k, p) in f.poses.iter().enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        let pts = points(&f.lengths, &p.joints);
        let line: Vec<String> = pts
            .iter()
            .map(|(x, y)| format!("{},{}", n(*x), n(*y)))
            .collect();
        let dash = if p.dashed {
            format!(" stroke-dasharray=\"{} {}\"", n(unit * 1.5), n(unit))
        } else {
            String::new()
        };
        let _ = writeln!(
            s,
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"{}\" stroke-linejoin=\"round\"{dash}/>",
            line.join(" "),
            n(unit * 0.9)
        );
        for (x, y) in &pts[..pts.len() - 1] {
            let _ = writeln!(
                s,
                "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"#ffffff\" stroke=\"{colour}\" stroke-width=\"{}\"/>",
                n(*x),
                n(*y),
                n(unit * 1.1),
                n(unit * 0.5)
            );
        }
    }
    if let Some((x, y)) = f.wrist {
        let _ = writeln!(
            s,
            "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"#555555\"/>",
            n(x),
            n(y),
            n(unit * 0.8)
        );
    }
    // The target: a cross in a circle, and the end orientation as an arrow.
    let (tx, ty) = f.target;
    let c = unit * 2.0;
    let _ = writeln!(
        s,
        "<g stroke=\"#000000\" stroke-width=\"{}\" fill=\"none\"><circle cx=\"{}\" cy=\"{}\" r=\"{}\"/><path d=\"M {} {} L {} {} M {} {} L {} {}\"/></g>",
        n(unit * 0.4),
        n(tx),
        n(ty),
        n(c),
        n(tx - c),
        n(ty),
        n(tx + c),
        n(ty),
        n(tx),
        n(ty - c),
        n(tx),
        n(ty + c)
    );
    if let Some(h) = f.heading {
        let len = extent * 0.18;
        let (ex, ey) = (tx + len * h.cos(), ty + len * h.sin());
        let (l, r) = (h + 2.6, h - 2.6);
        let head = unit * 2.5;
        let _ = writeln!(
            s,
            "<path d=\"M {} {} L {} {} M {} {} L {} {} M {} {} L {} {}\" stroke=\"#000000\" stroke-width=\"{}\" fill=\"none\"/>",
            n(tx),
            n(ty),
            n(ex),
            n(ey),
            n(ex),
            n(ey),
            n(ex + head * l.cos()),
            n(ey + head * l.sin()),
            n(ex),
            n(ey),
            n(ex + head * r.cos()),
            n(ey + head * r.sin()),
            n(unit * 0.4)
        );
    }
    let _ = writeln!(s, "</g>");
    // The key, upright, in the top left corner.
    let font = unit * 3.2;
    for (k, p) in f.poses.iter().enumerate() {
        let y = -extent + font * (1.4 + 1.3 * k as f64);
        let _ = writeln!(
            s,
            "<text x=\"{}\" y=\"{}\" font-family=\"sans-serif\" font-size=\"{}\" fill=\"{}\">{}</text>",
            n(-extent + font * 0.6),
            n(y),
            n(font),
            COLOURS[k % COLOURS.len()],
            escape(&p.label.say(lang))
        );
    }
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solution::figure::Pose;
    use crate::solution::words::{Msg, Words};

    #[test]
    fn deterministic_and_well_formed() {
        let f = ArmFigure {
            title: "two-link arm".into(),
            lengths: vec![1.0, 0.8],
            poses: vec![Pose {
                label: Words::new(Msg::ArmFigureAbove),
                joints: vec![0.9, -0.5],
                dashed: false,
            }],
            target: (1.2, 0.5),
            heading: Some(0.3),
            wrist: None,
            annulus: (0.2, 1.8),
        };
        let a = arm_svg(&f, Lang::En);
        assert_eq!(a, arm_svg(&f, Lang::En));
        assert!(a.starts_with("<svg") && a.ends_with("</svg>\n"));
        assert!(a.contains(">ABOVE: θ₂ &lt; 0</text>") && !a.contains("-0.000"));
        assert_eq!(a.matches("<circle").count(), 3);
    }
}
