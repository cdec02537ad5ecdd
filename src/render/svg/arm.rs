//! The SVG of an arm figure: the reachable annulus, the arm in each inverse-kinematics
//! branch, the target and the end orientation. The text is deterministic: fixed precision,
//! fixed order, no randomness, so pages stay byte-identical.

use std::fmt::Write;

use crate::render::svg::text::escape;
use crate::render::svg::{num, open};
use crate::solution::figure::ArmFigure;
use crate::solution::words::Lang;

const COLOURS: [&str; 3] = ["kx-accent", "kx-accent2", "kx-accent3"];
/// The figure's width and height in CSS pixels.
const SIZE: f64 = 360.0;

/// A number at fixed precision, without a negative zero.
fn n(v: f64) -> String {
    num(v)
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

/// World coordinates (y up, base in the middle) to the figure's pixels (y down).
#[derive(Clone, Copy)]
struct View {
    k: f64,
}

impl View {
    fn at(self, (x, y): (f64, f64)) -> (f64, f64) {
        (SIZE / 2.0 + x * self.k, SIZE / 2.0 - y * self.k)
    }
    fn xy(self, p: (f64, f64)) -> String {
        let (x, y) = self.at(p);
        format!("{},{}", n(x), n(y))
    }
}

fn circle(s: &mut String, class: &str, (cx, cy): (f64, f64), r: f64, extra: &str) {
    let _ = writeln!(
        s,
        "<circle class=\"{class}\" cx=\"{}\" cy=\"{}\" r=\"{}\"{extra}/>",
        n(cx),
        n(cy),
        n(r)
    );
}

/// The figure as an SVG document, its key in `lang`. World y points up; SVG y is flipped.
pub(crate) fn arm_svg(f: &ArmFigure, lang: Lang) -> String {
    let reach: f64 = f.lengths.iter().sum();
    let extent = reach
        .max(f.target.0.hypot(f.target.1))
        .max(f.annulus.1)
        .max(1e-9)
        * 1.2;
    let v = View {
        k: SIZE / 2.0 / extent,
    };
    let mut s = open(SIZE, SIZE, Some(&f.title));
    let centre = v.at((0.0, 0.0));
    // The reachable annulus of the wrist.
    let ring = |r: f64| {
        let r = r * v.k;
        format!(
            "M {} {y} A {r} {r} 0 1 0 {} {y} A {r} {r} 0 1 0 {} {y} Z",
            n(centre.0 + r),
            n(centre.0 - r),
            n(centre.0 + r),
            r = n(r),
            y = n(centre.1)
        )
    };
    let mut d = ring(f.annulus.1);
    if f.annulus.0 > 0.0 {
        d.push(' ');
        d.push_str(&ring(f.annulus.0));
    }
    let _ = writeln!(
        s,
        "<path class=\"kx-accent kx-fill\" d=\"{d}\" fill=\"currentColor\" fill-opacity=\"0.12\" fill-rule=\"evenodd\" stroke=\"currentColor\" stroke-opacity=\"0.55\" stroke-width=\"1\"/>"
    );
    // Axes.
    let _ = writeln!(
        s,
        "<path class=\"kx-faint\" d=\"M 0 {c1} L {w} {c1} M {c0} 0 L {c0} {w}\" stroke=\"currentColor\" stroke-width=\"1\"/>",
        c0 = n(centre.0),
        c1 = n(centre.1),
        w = n(SIZE)
    );
    // Each pose: links as a polyline, joints as small circles.
    for (k, p) in f.poses.iter().enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        let pts = points(&f.lengths, &p.joints);
        let line: Vec<String> = pts.iter().map(|q| v.xy(*q)).collect();
        let dash = if p.dashed {
            " stroke-dasharray=\"8 5\""
        } else {
            ""
        };
        let _ = writeln!(
            s,
            "<g class=\"{colour}\" stroke=\"currentColor\">\n<polyline points=\"{}\" fill=\"none\" stroke-width=\"3\" stroke-linejoin=\"round\" stroke-linecap=\"round\"{dash}/>",
            line.join(" ")
        );
        for q in &pts[..pts.len() - 1] {
            circle(
                &mut s,
                "kx-paper",
                v.at(*q),
                4.0,
                " fill=\"none\" stroke-width=\"2\"",
            );
        }
        s.push_str("</g>\n");
    }
    if let Some(w) = f.wrist {
        circle(&mut s, "kx-ink", v.at(w), 3.0, " fill=\"currentColor\"");
    }
    // The target: a cross in a circle, and the end orientation as an arrow.
    let (tx, ty) = v.at(f.target);
    let c = 7.0;
    let _ = writeln!(
        s,
        "<g class=\"kx-ink\" stroke=\"currentColor\" stroke-width=\"1.4\" fill=\"none\"><circle cx=\"{}\" cy=\"{}\" r=\"{}\"/><path d=\"M {} {} L {} {} M {} {} L {} {}\"/></g>",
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
        let len = SIZE * 0.09;
        // Pixels: y down, so the heading's sine changes sign.
        let (ex, ey) = (tx + len * h.cos(), ty - len * h.sin());
        let (l, r) = (h + 2.6, h - 2.6);
        let head = 9.0;
        let _ = writeln!(
            s,
            "<path class=\"kx-ink\" d=\"M {} {} L {} {} M {} {} L {} {} M {} {} L {} {}\" stroke=\"currentColor\" stroke-width=\"1.4\" fill=\"none\"/>",
            n(tx),
            n(ty),
            n(ex),
            n(ey),
            n(ex),
            n(ey),
            n(ex + head * l.cos()),
            n(ey - head * l.sin()),
            n(ex),
            n(ey),
            n(ex + head * r.cos()),
            n(ey - head * r.sin())
        );
    }
    // The key, upright, in the top left corner.
    let font = 13.0;
    for (k, p) in f.poses.iter().enumerate() {
        let y = font * (1.6 + 1.35 * k as f64);
        let _ = writeln!(
            s,
            "<text class=\"{} kx-halo\" x=\"{}\" y=\"{}\" font-size=\"{}\" fill=\"currentColor\">{}</text>",
            COLOURS[k % COLOURS.len()],
            n(font * 0.7),
            n(y),
            n(font),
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
        assert_eq!(crate::render::svg::lint(&a), Vec::<String>::new());
    }
}
