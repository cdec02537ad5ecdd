//! The SVG of an arm figure: the reachable annulus, the arm in each inverse-kinematics
//! branch, the target and the end orientation. The text is deterministic: fixed precision,
//! fixed order, no randomness, so pages stay byte-identical.

use std::fmt::Write;

use crate::render::svg::label::{Label, Placer, around, towards};
use crate::render::svg::style::{num, open};
use crate::render::svg::text::escape;
use crate::solution::figure::ArmFigure;
use crate::solution::words::{Lang, Msg, Words};

const COLOURS: [&str; 3] = ["kx-accent", "kx-accent2", "kx-accent3"];
/// The figure's width and height in CSS pixels.
const SIZE: f64 = 440.0;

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
    let mut labels = Placer::new(SIZE, SIZE);
    let font = 13.0;
    for (k, p) in f.poses.iter().enumerate() {
        let y = font * (1.6 + 1.35 * k as f64);
        let text = p.label.say(lang);
        let x = font * 0.7;
        labels.taken((
            x - 2.0,
            y - font,
            x + text.chars().count() as f64 * font * 0.62 + 2.0,
            y + 4.0,
        ));
        let _ = writeln!(
            s,
            "<text class=\"{} kx-halo\" x=\"{}\" y=\"{}\" font-size=\"{}\" fill=\"currentColor\">{}</text>",
            COLOURS[k % COLOURS.len()],
            n(x),
            n(y),
            n(font),
            escape(&text)
        );
    }
    s.push_str(&annotations(f, v, &mut labels, lang));
    s.push_str("</svg>\n");
    s
}

/// An arc about `c` (pixels) of radius `r` from the world angle `from` to `to`, with an
/// arrowhead at `to` for the sense; nothing for an angle too small to see.
fn arc(c: (f64, f64), r: f64, from: f64, to: f64, class: &str) -> String {
    let d = to - from;
    if d.abs() < 0.03 {
        return String::new();
    }
    let head = 6.0f64.min(r * d.abs() * 0.5);
    let (arc, head) = super::style::arc_and_head(c, r, from, to, head);
    format!(
        "<g class=\"{class}\" stroke=\"currentColor\" fill=\"none\" stroke-width=\"1.3\"><path d=\"{arc}\"/><path d=\"{head}\"/></g>\n"
    )
}

/// A dashed guide line between two points (pixels).
fn guide(a: (f64, f64), b: (f64, f64)) -> String {
    format!(
        "<line class=\"kx-faint\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"currentColor\" stroke-width=\"1\" stroke-dasharray=\"4 3\"/>\n",
        n(a.0),
        n(a.1),
        n(b.0),
        n(b.1)
    )
}

/// The pose the angles are marked on: the first with θ₂ > 0 (the notes' figure, where
/// θ₁ = β − α with α > 0), else the first.
fn annotated(f: &ArmFigure) -> usize {
    f.poses
        .iter()
        .position(|p| !p.dashed && p.joints.get(1).is_some_and(|t| *t > 1e-9))
        .unwrap_or(0)
}

/// The annotations: the base labelled, on one pose each joint angle's arc with its name
/// (θ₁ from the x-axis, θᵢ from the previous link produced), the links' names, and on a
/// two-link page the notes' β (the target's direction) and α (from the
/// first link to it). Labels are placed clear of each other and of the joints.
fn annotations(f: &ArmFigure, v: View, labels: &mut Placer, lang: Lang) -> String {
    let mut marks = String::new();
    let mut texts = String::new();
    for p in &f.poses {
        let pts = points(&f.lengths, &p.joints);
        for q in &pts {
            labels.mark(v.at(*q), 6.0);
        }
        for w in pts.windows(2) {
            labels.segment(v.at(w[0]), v.at(w[1]));
        }
    }
    let target = v.at(f.target);
    labels.mark(target, 9.0);
    if let Some(w) = f.wrist {
        labels.mark(v.at(w), 5.0);
    }
    if let Some(h) = f.heading {
        let len = SIZE * 0.09;
        labels.segment(target, (target.0 + len * h.cos(), target.1 - len * h.sin()));
    }
    let Some(pose) = f.poses.get(annotated(f)) else {
        return String::new();
    };
    let colour = COLOURS[annotated(f) % COLOURS.len()];
    let pts = points(&f.lengths, &pose.joints);
    let base = v.at((0.0, 0.0));
    // Angles: θ₁ from the x-axis at the base, each next one from the link before produced.
    let mut dir = 0.0f64;
    let mut pending = Vec::new();
    for (i, (t, l)) in pose.joints.iter().zip(&f.lengths).enumerate() {
        let c = v.at(pts[i]);
        let lp = l * v.k;
        let r = (lp * 0.32).clamp(18.0, 34.0);
        if i > 0 {
            let prev = f.lengths[i - 1] * v.k;
            let ext = (r + 14.0).min(prev);
            marks.push_str(&guide(c, (c.0 + ext * dir.cos(), c.1 - ext * dir.sin())));
        }
        marks.push_str(&arc(c, r, dir, dir + t, colour));
        if t.abs() >= 0.03 {
            pending.push((
                Label::sub("θ", &(i + 1).to_string()),
                c,
                dir + t / 2.0,
                r,
                colour,
            ));
        }
        dir += t;
    }
    // The notes' triangle: β to the target, α from the first link to it (θ₁ = β − α).
    if f.triangle {
        let beta = f.target.1.atan2(f.target.0);
        let t1 = pose.joints.first().copied().unwrap_or(0.0);
        let r1 = (f.lengths[0] * v.k * 0.32).clamp(18.0, 34.0);
        marks.push_str(&guide(base, target));
        labels.segment(base, target);
        marks.push_str(&arc(base, r1 + 22.0, 0.0, beta, "kx-ink"));
        marks.push_str(&arc(base, r1 + 44.0, t1, beta, "kx-ink"));
        if beta.abs() >= 0.03 {
            pending.push((Label::math("β"), base, beta / 2.0, r1 + 22.0, "kx-ink"));
        }
        if (beta - t1).abs() >= 0.03 {
            pending.push((
                Label::math("α"),
                base,
                (t1 + beta) / 2.0,
                r1 + 44.0,
                "kx-ink",
            ));
        }
    }
    for (l, c, mid, r, class) in pending {
        // Pixel angles: y down, so the world angle changes sign.
        let corner = labels.place(c, l.size(), &towards(l.size(), -mid, r + 3.0));
        texts.push_str(&l.svg(corner, class));
    }
    // The links' names beside their middles, on the side away from the base where free.
    for (i, w) in pts.windows(2).enumerate() {
        let (a, b) = (v.at(w[0]), v.at(w[1]));
        let mid = ((a.0 + b.0) / 2.0, (a.1 + b.1) / 2.0);
        let l = Label::sub("L", &(i + 1).to_string());
        let normal = (b.1 - a.1).atan2(b.0 - a.0) - std::f64::consts::FRAC_PI_2;
        let mut offsets = towards(l.size(), normal, 4.0);
        offsets.extend(towards(l.size(), normal + std::f64::consts::PI, 4.0));
        let corner = labels.place(mid, l.size(), &offsets);
        texts.push_str(&l.svg(corner, colour));
    }
    // The base.
    let l = Label::plain(&Words::new(Msg::FigureBase).say(lang));
    let corner = labels.place(base, l.size(), &around(l.size(), 7.0));
    texts.push_str(&l.svg(corner, "kx-ink"));
    marks + &texts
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
            triangle: true,
        };
        let a = arm_svg(&f, Lang::En);
        assert_eq!(a, arm_svg(&f, Lang::En));
        assert!(a.starts_with("<svg") && a.ends_with("</svg>\n"));
        assert!(a.contains(">ABOVE: θ₂ &lt; 0</text>") && !a.contains("-0.000"));
        assert_eq!(a.matches("<circle").count(), 3);
        assert_eq!(crate::render::svg::style::lint(&a), Vec::<String>::new());
        // θ₁ and θ₂ named beside their arcs, the links named, the base labelled, and the
        // notes' β and α.
        for want in [
            "θ<tspan dy=\"4.00\" font-size=\"12.00\">1</tspan>",
            "θ<tspan dy=\"4.00\" font-size=\"12.00\">2</tspan>",
            "L<tspan dy=\"4.00\" font-size=\"12.00\">1</tspan>",
            ">β</text>",
            ">α</text>",
            ">base</text>",
        ] {
            assert_eq!(a.matches(want).count(), 1, "{want}");
        }
        // One arc each for θ₁, θ₂, β and α.
        assert_eq!(
            a.matches("stroke-width=\"1.3\"><path d=\"M ").count(),
            4,
            "{a}"
        );
    }

    #[test]
    fn the_arcs_span_their_angles_in_their_sense() {
        // θ₁ = 90° from the x-axis at the base, anticlockwise; θ₂ = −90°, clockwise.
        let c = (100.0, 100.0);
        let up = arc(c, 20.0, 0.0, std::f64::consts::FRAC_PI_2, "kx-ink");
        assert!(
            up.contains("M 120.00 100.00 A 20.00 20.00 0 0 0 100.00 80.00"),
            "{up}"
        );
        let down = arc(c, 20.0, 0.0, -std::f64::consts::FRAC_PI_2, "kx-ink");
        assert!(
            down.contains("M 120.00 100.00 A 20.00 20.00 0 0 1 100.00 120.00"),
            "{down}"
        );
        let big = arc(c, 20.0, 0.0, 4.0, "kx-ink");
        assert!(big.contains(" 0 1 0 "), "{big}");
        assert!(arc(c, 20.0, 1.0, 1.01, "kx-ink").is_empty());
    }

    #[test]
    fn the_notes_pose_is_marked() {
        let pose = |j: Vec<f64>| Pose {
            label: Words::new(Msg::ArmFigureAbove),
            joints: j,
            dashed: false,
        };
        let mut f = ArmFigure {
            title: String::new(),
            lengths: vec![1.0, 0.8],
            poses: vec![pose(vec![1.06, -1.54]), pose(vec![-0.27, 1.54])],
            target: (1.2, 0.5),
            heading: None,
            wrist: None,
            annulus: (0.2, 1.8),
            triangle: false,
        };
        // θ₂ > 0 where there is one (θ₁ = β − α with α > 0), else the first pose.
        assert_eq!(annotated(&f), 1);
        f.poses.pop();
        assert_eq!(annotated(&f), 0);
    }
}
