//! The SVG of a figure in space: frames, chains and rotations in an orthographic oblique view.
//!
//! The view is chosen per figure from a fixed list of candidate directions by a deterministic
//! score ([`choose`]): the smallest angle between the projected axes that start near each other,
//! the least foreshortened axis, and how well distinct origins stay apart once projected; the
//! first candidate with the best score wins. Axes are drawn over links, labels are placed
//! greedily so that no two overlap (nor an axis, a link or a joint), and colours come only from
//! the shared figure classes of [`open`] (x red, y green, z blue, the frame before a
//! rotation faint) with the marks in `currentColor`, so the figure reads in light, dark and
//! print.

use std::fmt::Write;

use crate::render::svg::style::open;
use crate::render::svg::text::escape;
use crate::solution::figure::{JointShape, Label, P3, Scene, SpaceFigure};
use crate::solution::words::{Lang, Msg};

mod geometry;

use geometry::{
    AXIS_CLASS, FONT, MARGIN, NOTE, PANEL, Px, SMALL_PANEL, SUB, add, cross, dot, norm, sub,
};
pub(crate) use geometry::{Arrow, CANDIDATES, View};

/// The length axes are drawn at in a scene: a third of its extent (1 for a scene of frames at
/// one point).
fn axis_length(scene: &Scene) -> f64 {
    let pts: Vec<P3> = scene
        .frames
        .iter()
        .map(|f| f.origin)
        .chain(scene.links.iter().flatten().copied())
        .chain(scene.points.iter().map(|p| p.at))
        .collect();
    let mut extent: f64 = 0.0;
    for a in &pts {
        for b in &pts {
            extent = extent.max(norm(sub(*a, *b)));
        }
    }
    if extent > 1e-9 {
        (extent / 3.0).min(extent)
    } else {
        1.0
    }
}

/// The axes of a scene as drawn, each with the frame index, the axis index (0 x, 1 y, 2 z).
/// Frames at the same origin draw shorter axes in turn; an axis whose ray passes through
/// another frame's origin stops before it (two collinear axes meet, they do not overlap).
pub(crate) fn arrows(scene: &Scene) -> Vec<(usize, usize, Arrow)> {
    let l = axis_length(scene);
    let close = 1e-6 * l;
    let mut out = Vec::new();
    for (i, f) in scene.frames.iter().enumerate() {
        let before = scene.frames[..i]
            .iter()
            .filter(|g| norm(sub(g.origin, f.origin)) < close)
            .count();
        let base = l * (1.0 - 0.2 * before as f64).max(0.4);
        for k in [0, 2, 1] {
            if k == 1 && !f.show_y {
                continue;
            }
            let dir = f.axes[k];
            let mut len = base;
            for g in &scene.frames {
                let v = sub(g.origin, f.origin);
                let along = dot(v, dir);
                let off = norm(add(v, dir, -along));
                if along > close && off < 1e-6 * l.max(along) {
                    len = len.min(0.4 * along);
                }
            }
            out.push((
                i,
                k,
                Arrow {
                    from: f.origin,
                    dir,
                    len,
                },
            ));
        }
    }
    out
}

/// The score of a view (higher is better), and its parts: the smallest angle (radians) between
/// projected axes whose starts are near each other, the least ratio of projected to true axis
/// length, and the least ratio of projected to true distance between distinct origins.
pub(crate) fn score(view: &View, scenes: &[Scene]) -> (f64, [f64; 3]) {
    let mut angle = std::f64::consts::PI;
    let mut short: f64 = 1.0;
    let mut apart: f64 = 1.0;
    for scene in scenes {
        let l = axis_length(scene);
        let all = arrows(scene);
        let drawn: Vec<(Px, Px, Arrow)> = all
            .iter()
            .map(|(_, _, a)| {
                let o = view.at(a.from);
                let t = view.at(add(a.from, a.dir, a.len));
                (o, (t.0 - o.0, t.1 - o.1), *a)
            })
            .collect();
        for (_, v, a) in &drawn {
            short = short.min(v.0.hypot(v.1) / a.len);
        }
        for (i, (o1, v1, a1)) in drawn.iter().enumerate() {
            for (o2, v2, a2) in &drawn[i + 1..] {
                let same_start = norm(sub(a1.from, a2.from)) < 1e-6 * l;
                if same_start && dot(a1.dir, a2.dir) > 0.999 {
                    continue; // the same direction in space: no view separates them
                }
                if (o1.0 - o2.0).hypot(o1.1 - o2.1) > 0.35 * l {
                    continue;
                }
                let (n1, n2) = (v1.0.hypot(v1.1), v2.0.hypot(v2.1));
                if n1 < 1e-12 || n2 < 1e-12 {
                    angle = 0.0;
                    continue;
                }
                let c = ((v1.0 * v2.0 + v1.1 * v2.1) / (n1 * n2)).clamp(-1.0, 1.0);
                angle = angle.min(c.acos());
            }
        }
        let origins: Vec<P3> = scene
            .frames
            .iter()
            .map(|f| f.origin)
            .chain(scene.points.iter().map(|p| p.at))
            .collect();
        for (i, p) in origins.iter().enumerate() {
            for q in &origins[i + 1..] {
                let d = norm(sub(*p, *q));
                if d > 1e-6 * l {
                    let (a, b) = (view.at(*p), view.at(*q));
                    apart = apart.min((a.0 - b.0).hypot(a.1 - b.1) / d);
                }
            }
        }
    }
    let parts = [angle, short, apart];
    let s = (angle / 25f64.to_radians()).min(1.0) + (short / 0.6).min(1.0) + (apart / 0.5).min(1.0);
    (s, parts)
}

/// The view of a figure: the first candidate with the highest score.
pub(crate) fn choose(scenes: &[Scene]) -> (usize, View) {
    let mut best = (0, View::new(CANDIDATES[0].0, CANDIDATES[0].1), f64::MIN);
    for (i, (az, el)) in CANDIDATES.iter().enumerate() {
        let v = View::new(*az, *el);
        let (s, _) = score(&v, scenes);
        if s > best.2 + 1e-9 {
            best = (i, v, s);
        }
    }
    (best.0, best.1)
}

/// A number at fixed precision, without a negative zero.
fn n(v: f64) -> String {
    let s = format!("{v:.2}");
    if s == "-0.00" { "0.00".into() } else { s }
}

/// A label as SVG text: the base italic (a letter) or upright (a number), the subscript
/// lowered, centred at (x, y).
fn text(x: f64, y: f64, label: &Label, size: f64, extra: &str) -> String {
    let mut s = format!(
        "<text x=\"{}\" y=\"{}\" font-size=\"{}\" text-anchor=\"middle\" class=\"kx-math{extra}\">",
        n(x),
        n(y + size * 0.35),
        n(size)
    );
    let letter = label.base.chars().next().is_some_and(char::is_alphabetic);
    if letter && label.base.chars().count() <= 2 {
        let _ = write!(
            s,
            "<tspan font-style=\"italic\">{}</tspan>",
            escape(&label.base)
        );
    } else {
        s.push_str(&escape(&label.base));
    }
    if !label.sub.is_empty() {
        let _ = write!(
            s,
            "<tspan dy=\"{}\" font-size=\"{}\">{}</tspan>",
            n(size * 0.3),
            n(SUB.max(size * 0.8)),
            escape(&label.sub)
        );
    }
    if !label.tail.is_empty() {
        let dy = if label.sub.is_empty() {
            0.0
        } else {
            -size * 0.3
        };
        let _ = write!(
            s,
            "<tspan dy=\"{}\" font-size=\"{}\">{}</tspan>",
            n(dy),
            n(size),
            escape(&label.tail)
        );
    }
    s.push_str("</text>");
    s
}

/// The box a label takes, centred at (x, y): half width and half height.
fn extent(label: &Label, size: f64) -> (f64, f64) {
    let chars = |s: &str| s.chars().count() as f64;
    let w =
        0.62 * size * (chars(&label.base) + chars(&label.tail)) + 0.62 * SUB * chars(&label.sub);
    (w / 2.0 + 2.0, size * 0.62)
}

/// Labels placed so that none overlaps another: each tries positions around its anchor,
/// starting in its preferred direction.
#[derive(Default)]
struct Placer {
    boxes: Vec<(f64, f64, f64, f64)>,
}

impl Placer {
    /// Whether a box covers no other and stays right of the drawing's origin: the canvas
    /// grows to hold a label further left, but a browser measures a `<text>` that starts left of
    /// its coordinates' origin as cut there.
    fn free(&self, b: (f64, f64, f64, f64)) -> bool {
        b.0 >= 0.0
            && self
                .boxes
                .iter()
                .all(|o| b.2 <= o.0 || o.2 <= b.0 || b.3 <= o.1 || o.3 <= b.1)
    }
    /// The centre for a label of half size `h` near `anchor`, preferring direction `dir`
    /// (screen pixels, y down).
    fn place(&mut self, anchor: (f64, f64), dir: (f64, f64), h: (f64, f64)) -> (f64, f64) {
        let len = dir.0.hypot(dir.1);
        let base = if len > 1e-9 {
            dir.1.atan2(dir.0)
        } else {
            -std::f64::consts::FRAC_PI_4
        };
        // The near positions first, in the preferred directions; then the two directions left
        // out and farther rings, for a crowded spot (a robot's wrist, where several frames meet).
        const NEAR: [f64; 10] = [0.0, 1.0, -1.0, 2.0, -2.0, 3.0, -3.0, 4.0, -4.0, 6.0];
        const ALL: [f64; 12] = [
            0.0, 1.0, -1.0, 2.0, -2.0, 3.0, -3.0, 4.0, -4.0, 5.0, -5.0, 6.0,
        ];
        let candidates = [1.0, 1.6, 2.3]
            .into_iter()
            .flat_map(|r| NEAR.into_iter().map(move |k| (r, k)))
            .chain(
                [1.0, 1.6, 2.3]
                    .into_iter()
                    .flat_map(|r| [5.0, -5.0].into_iter().map(move |k| (r, k))),
            )
            .chain(
                [3.2, 4.4]
                    .into_iter()
                    .flat_map(|r| ALL.into_iter().map(move |k| (r, k))),
            );
        let mut first = None;
        for (r, k) in candidates {
            let a = base + k * std::f64::consts::PI / 6.0;
            // From the anchor to the box's edge in that direction, then a gap.
            let reach = r * (4.0 + (h.0 * a.cos()).abs().max((h.1 * a.sin()).abs()));
            let c = (anchor.0 + reach * a.cos(), anchor.1 + reach * a.sin());
            let b = (c.0 - h.0, c.1 - h.1, c.0 + h.0, c.1 + h.1);
            first.get_or_insert((c, b));
            if self.free(b) {
                self.boxes.push(b);
                return c;
            }
        }
        let (c, b) = first.unwrap_or(((anchor.0, anchor.1), (0.0, 0.0, 0.0, 0.0)));
        self.boxes.push(b);
        c
    }
    /// Reserve the box of a mark (an origin dot) so that no label covers it.
    fn block(&mut self, c: (f64, f64), r: f64) {
        self.boxes.push((c.0 - r, c.1 - r, c.0 + r, c.1 + r));
    }
}

/// The screen position (pixels, y down) of a point of a scene.
struct Screen {
    view: View,
    scale: f64,
    dx: f64,
    dy: f64,
}

impl Screen {
    fn at(&self, p: P3) -> (f64, f64) {
        let (x, y) = self.view.at(p);
        (self.dx + x * self.scale, self.dy - y * self.scale)
    }
}

fn path(pts: &[(f64, f64)], close: bool) -> String {
    let mut d = String::new();
    for (i, (x, y)) in pts.iter().enumerate() {
        let _ = write!(d, "{}{} {} ", if i == 0 { "M" } else { "L" }, n(*x), n(*y));
    }
    if close {
        d.push('Z');
    }
    d.trim_end().to_string()
}

/// An arrowhead at `tip`, pointing from `from` (pixels).
fn head(from: (f64, f64), tip: (f64, f64), size: f64) -> String {
    let (vx, vy) = (tip.0 - from.0, tip.1 - from.1);
    let l = vx.hypot(vy).max(1e-9);
    let (ux, uy) = (vx / l, vy / l);
    let size = size.min(l * 0.6);
    let b = (tip.0 - ux * size, tip.1 - uy * size);
    let w = size * 0.4;
    path(
        &[
            tip,
            (b.0 - uy * w, b.1 + ux * w),
            (b.0 + uy * w, b.1 - ux * w),
        ],
        true,
    )
}

/// Two unit vectors perpendicular to `a` and to each other.
fn perpendiculars(a: P3) -> (P3, P3) {
    let t = if a[2].abs() < 0.9 {
        [0.0, 0.0, 1.0]
    } else {
        [1.0, 0.0, 0.0]
    };
    let u = cross(a, t);
    let u = add([0.0; 3], u, 1.0 / norm(u).max(1e-12));
    (u, cross(a, u))
}

fn circle(c: P3, a: P3, r: f64) -> Vec<P3> {
    let (u, v) = perpendiculars(a);
    (0..24)
        .map(|k| {
            let t = k as f64 * std::f64::consts::PI / 12.0;
            add(add(c, u, r * t.cos()), v, r * t.sin())
        })
        .collect()
}

/// One scene drawn into `out` at `screen`; the labels go through `placer`.
fn scene_svg(out: &mut String, scene: &Scene, screen: &Screen, placer: &mut Placer) {
    let l = axis_length(scene);
    let all = arrows(scene);
    let px = |p: P3| screen.at(p);
    let mut labels: Vec<String> = Vec::new();
    // Origins first reserve their place.
    for f in &scene.frames {
        placer.block(px(f.origin), 4.0);
    }
    // No label over an axis or a link: their lines reserve their place too.
    let mut lines: Vec<((f64, f64), (f64, f64))> = all
        .iter()
        .map(|(_, _, a)| (px(a.from), px(add(a.from, a.dir, a.len))))
        .collect();
    for link in &scene.links {
        lines.extend(link.windows(2).map(|w| (px(w[0]), px(w[1]))));
    }
    lines.extend(
        scene
            .measures
            .iter()
            .filter(|m| m.arrow)
            .map(|m| (px(m.from), px(m.to))),
    );
    for (a, b) in lines {
        let steps = ((b.0 - a.0).hypot(b.1 - a.1) / 6.0).ceil().max(1.0) as usize;
        for k in 0..=steps {
            let t = k as f64 / steps as f64;
            placer.block((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)), 2.0);
        }
    }
    // Links, lighter and wide, under everything.
    for link in &scene.links {
        let pts: Vec<(f64, f64)> = link.iter().map(|p| px(*p)).collect();
        let _ = writeln!(
            out,
            "<path class=\"kx-faint\" d=\"{}\" fill=\"none\" stroke=\"currentColor\" stroke-opacity=\"0.45\" stroke-width=\"7\" stroke-linecap=\"round\" stroke-linejoin=\"round\"/>",
            path(&pts, false)
        );
    }
    // Rotation axes, dashed, through their point.
    for (at, dir) in &scene.axis_lines {
        let (a, b) = (px(add(*at, *dir, -1.25 * l)), px(add(*at, *dir, 1.25 * l)));
        let _ = writeln!(
            out,
            "<path class=\"kx-faint\" d=\"{}\" stroke=\"currentColor\" stroke-width=\"1.2\" stroke-dasharray=\"6 4\"/>",
            path(&[a, b], false)
        );
    }
    // Joints: a cylinder (two ellipses and their two side lines) or a box along the axis;
    // no label over them either.
    for j in &scene.joints {
        for e in [-1.0, 0.0, 1.0] {
            for p in circle(add(j.at, j.axis, e * 0.16 * l), j.axis, 0.09 * l) {
                placer.block(px(p), 2.0);
            }
        }
        let (r, h) = (0.09 * l, 0.16 * l);
        let (top, bottom) = (add(j.at, j.axis, h), add(j.at, j.axis, -h));
        let mut d = String::new();
        match j.shape {
            JointShape::Revolute => {
                let (c1, c2) = (circle(top, j.axis, r), circle(bottom, j.axis, r));
                let (p1, p2): (Vec<_>, Vec<_>) = (
                    c1.iter().map(|p| px(*p)).collect(),
                    c2.iter().map(|p| px(*p)).collect(),
                );
                d.push_str(&path(&p1, true));
                d.push(' ');
                d.push_str(&path(&p2, true));
                // The side lines: the points of the ellipses farthest across the axis.
                let (a, b) = (px(top), px(bottom));
                let (ax, ay) = (a.0 - b.0, a.1 - b.1);
                let across = |p: &(f64, f64)| (p.0 - b.0) * -ay + (p.1 - b.1) * ax;
                let pick = |max: bool| {
                    (0..p2.len())
                        .max_by(|i, k| {
                            let (x, y) = (across(&p2[*i]), across(&p2[*k]));
                            if max {
                                x.total_cmp(&y)
                            } else {
                                y.total_cmp(&x)
                            }
                        })
                        .unwrap_or(0)
                };
                for k in [pick(true), pick(false)] {
                    d.push(' ');
                    d.push_str(&path(&[p1[k], p2[k]], false));
                }
            }
            JointShape::Prismatic => {
                let (u, v) = perpendiculars(j.axis);
                let (s, h) = (0.08 * l, 0.22 * l);
                let corner =
                    |e: f64, a: f64, b: f64| add(add(add(j.at, j.axis, e * h), u, a * s), v, b * s);
                let sq = [(1.0, 1.0), (1.0, -1.0), (-1.0, -1.0), (-1.0, 1.0)];
                for e in [1.0, -1.0] {
                    let ring: Vec<_> = sq.iter().map(|(a, b)| px(corner(e, *a, *b))).collect();
                    d.push_str(&path(&ring, true));
                    d.push(' ');
                }
                for (a, b) in sq {
                    d.push_str(&path(
                        &[px(corner(1.0, a, b)), px(corner(-1.0, a, b))],
                        false,
                    ));
                    d.push(' ');
                }
            }
        }
        let _ = writeln!(
            out,
            "<path class=\"kx-ink\" d=\"{}\" fill=\"none\" stroke=\"currentColor\" stroke-opacity=\"0.75\" stroke-width=\"1.1\"/>",
            d.trim_end()
        );
    }
    // Turns: an arc about the axis with an arrowhead, and the angle beside it.
    for t in &scene.turns {
        let r = 0.42 * l;
        let w = cross(t.axis, t.start);
        let steps = 24;
        let pts: Vec<(f64, f64)> = (0..=steps)
            .map(|k| {
                let a = t.angle * k as f64 / steps as f64;
                px(add(add(t.at, t.start, r * a.cos()), w, r * a.sin()))
            })
            .collect();
        let _ = writeln!(
            out,
            "<path class=\"kx-ink\" d=\"{}\" fill=\"none\" stroke=\"currentColor\" stroke-width=\"1.5\"/>",
            path(&pts, false)
        );
        let _ = writeln!(
            out,
            "<path class=\"kx-ink\" d=\"{}\" fill=\"currentColor\"/>",
            head(pts[steps - 2], pts[steps], 9.0)
        );
        let mid = px(add(
            add(t.at, t.start, r * (t.angle / 2.0).cos()),
            w,
            r * (t.angle / 2.0).sin(),
        ));
        let c = px(t.at);
        let h = extent(&t.label, FONT);
        let at = placer.place(mid, (mid.0 - c.0, mid.1 - c.1), h);
        labels.push(text(at.0, at.1, &t.label, FONT, " kx-ink"));
    }
    // Measured lengths and vectors: the label beside the segment's middle.
    let centre = {
        let o: Vec<(f64, f64)> = scene.frames.iter().map(|f| px(f.origin)).collect();
        let k = o.len().max(1) as f64;
        (
            o.iter().map(|p| p.0).sum::<f64>() / k,
            o.iter().map(|p| p.1).sum::<f64>() / k,
        )
    };
    for m in &scene.measures {
        let (a, b) = (px(m.from), px(m.to));
        if m.arrow {
            let _ = writeln!(
                out,
                "<path class=\"kx-ink\" d=\"{}\" stroke=\"currentColor\" stroke-width=\"1.3\" stroke-dasharray=\"5 3\"/>",
                path(&[a, b], false)
            );
            let _ = writeln!(
                out,
                "<path class=\"kx-ink\" d=\"{}\" fill=\"currentColor\"/>",
                head(a, b, 9.0)
            );
        }
        if m.label.plain().is_empty() {
            continue;
        }
        let mid = ((a.0 + b.0) / 2.0, (a.1 + b.1) / 2.0);
        let (vx, vy) = (b.0 - a.0, b.1 - a.1);
        let mut side = (vy, -vx);
        if side.0 * (mid.0 - centre.0) + side.1 * (mid.1 - centre.1) < 0.0 {
            side = (-side.0, -side.1);
        }
        let h = extent(&m.label, FONT);
        let at = placer.place(mid, side, h);
        labels.push(text(at.0, at.1, &m.label, FONT, " kx-ink"));
    }
    // Axes over the links: a line and a head, the label past the tip.
    for (i, k, a) in &all {
        let f = &scene.frames[*i];
        let (o, t) = (px(a.from), px(add(a.from, a.dir, a.len)));
        let (width, class) = match (k, f.faded) {
            (_, true) => ("1.2", "kx-faint"),
            (2, false) => ("2.2", AXIS_CLASS[2]),
            _ => ("1.6", AXIS_CLASS[*k]),
        };
        let _ = writeln!(
            out,
            "<g class=\"{class}\" stroke=\"currentColor\" fill=\"currentColor\"><path d=\"{}\" stroke-width=\"{width}\"/><path d=\"{}\" stroke=\"none\"/></g>",
            path(&[o, t], false),
            head(o, t, 10.0)
        );
        // Primes follow the letter (x′); any other name is its subscript (x₁).
        let label = if !f.name.is_empty() && f.name.chars().all(|c| "′″‴".contains(c)) {
            Label::new(f.letters[*k], "").with_tail(f.name.clone())
        } else {
            Label::new(f.letters[*k], f.name.clone())
        };
        let h = extent(&label, FONT);
        let at = placer.place(t, (t.0 - o.0, t.1 - o.1), h);
        let extra = if f.faded {
            " kx-faint".to_string()
        } else {
            format!(" {}", AXIS_CLASS[*k])
        };
        labels.push(text(at.0, at.1, &label, FONT, &extra));
    }
    // Origins and points as dots.
    for f in &scene.frames {
        let c = px(f.origin);
        let _ = writeln!(
            out,
            "<circle class=\"kx-ink\" cx=\"{}\" cy=\"{}\" r=\"2.6\" fill=\"currentColor\"/>",
            n(c.0),
            n(c.1)
        );
    }
    for p in &scene.points {
        let c = px(p.at);
        let _ = writeln!(
            out,
            "<circle class=\"kx-ink\" cx=\"{}\" cy=\"{}\" r=\"3.6\" fill=\"none\" stroke=\"currentColor\" stroke-width=\"1.6\"/>",
            n(c.0),
            n(c.1)
        );
        let h = extent(&p.label, FONT);
        let at = placer.place(c, (1.0, -1.0), h);
        labels.push(text(at.0, at.1, &p.label, FONT, " kx-ink"));
    }
    for t in labels {
        out.push_str(&t);
        out.push('\n');
    }
}

/// Words broken into lines of at most `width` characters.
fn wrap(s: &str, width: usize) -> Vec<String> {
    let mut lines = vec![String::new()];
    for w in s.split(' ') {
        let last = lines.last_mut().expect("one line");
        if !last.is_empty() && last.chars().count() + 1 + w.chars().count() > width {
            lines.push(w.to_string());
        } else {
            if !last.is_empty() {
                last.push(' ');
            }
            last.push_str(w);
        }
    }
    lines
}

/// The figure as an SVG document, its notes in `lang`.
pub(crate) fn space_svg(f: &SpaceFigure, lang: Lang) -> String {
    let (_, view) = choose(&f.scenes);
    let panel = if f.scenes.len() > 1 {
        SMALL_PANEL
    } else {
        PANEL
    };
    // The extent of each scene on the screen, in its own units.
    let bounds: Vec<(f64, f64, f64, f64)> = f
        .scenes
        .iter()
        .map(|s| {
            let l = axis_length(s);
            let mut pts: Vec<P3> = s.frames.iter().map(|f| f.origin).collect();
            pts.extend(arrows(s).iter().map(|(_, _, a)| add(a.from, a.dir, a.len)));
            pts.extend(s.links.iter().flatten().copied());
            pts.extend(s.points.iter().map(|p| p.at));
            for (at, dir) in &s.axis_lines {
                pts.push(add(*at, *dir, 1.25 * l));
                pts.push(add(*at, *dir, -1.25 * l));
            }
            let mut b = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
            for p in pts {
                let (x, y) = view.at(p);
                b = (b.0.min(x), b.1.min(y), b.2.max(x), b.3.max(y));
            }
            b
        })
        .collect();
    let size = bounds
        .iter()
        .map(|b| (b.2 - b.0).max(b.3 - b.1))
        .fold(1e-9, f64::max);
    let scale = panel / size;
    let mut out = String::new();
    let mut body = String::new();
    let mut placer = Placer::default();
    let tallest = bounds
        .iter()
        .map(|b| (b.3 - b.1) * scale)
        .fold(0.0, f64::max);
    // Where each scene goes, left to right; the captions take their place first.
    let mut x = MARGIN;
    let mut lefts = Vec::new();
    for (s, b) in f.scenes.iter().zip(&bounds) {
        let w = (b.2 - b.0) * scale;
        if let Some(c) = &s.caption {
            let y = MARGIN + tallest + 30.0;
            let h = extent(c, FONT);
            placer
                .boxes
                .push((x + w / 2.0 - h.0, y - h.1, x + w / 2.0 + h.0, y + h.1));
            body.push_str(&text(x + w / 2.0, y, c, FONT, " kx-ink"));
            body.push('\n');
        }
        lefts.push(x);
        x += w + 2.5 * MARGIN;
    }
    let captions = f.scenes.iter().any(|s| s.caption.is_some());
    let height = tallest + if captions { 42.0 } else { 0.0 };
    for ((s, b), x) in f.scenes.iter().zip(&bounds).zip(lefts) {
        let screen = Screen {
            view,
            scale,
            dx: x - b.0 * scale,
            dy: MARGIN + b.3 * scale,
        };
        scene_svg(&mut body, s, &screen, &mut placer);
    }
    let mut width = x - 1.5 * MARGIN;
    // Labels may reach past the drawing: grow the canvas to hold every one.
    let (mut left, mut top) = (0.0f64, 0.0f64);
    let mut bottom = height + 2.0 * MARGIN;
    for b in &placer.boxes {
        left = left.min(b.0 - 4.0);
        top = top.min(b.1 - 4.0);
        width = width.max(b.2 + 4.0);
        bottom = bottom.max(b.3 + 4.0);
    }
    width = width.max(left + 440.0);
    let chars = ((width - left - 16.0) / (NOTE * 0.55)).max(30.0) as usize;
    let mut y = bottom + 4.0;
    for note in &f.notes {
        // The note of stand-in values is marked: the print leaves it out of a figure whose
        // caption (the alt text) says the values too.
        let class = if note.msg == Msg::SpaceStandIn {
            "kx-ink stand-in"
        } else {
            "kx-ink"
        };
        for line in wrap(&note.say(lang), chars) {
            y += NOTE * 1.45;
            let _ = writeln!(
                body,
                "<text class=\"{class}\" x=\"{}\" y=\"{}\" font-size=\"{}\">{}</text>",
                n(left + 8.0),
                n(y),
                NOTE,
                escape(&line)
            );
        }
    }
    let h = y + 10.0 - top;
    let title = (!f.title.is_empty()).then_some(f.title.as_str());
    out.push_str(&open(width - left, h, title));
    // The drawing was laid out from (left, top); the shared root starts at the origin.
    let _ = writeln!(out, "<g transform=\"translate({} {})\">", n(-left), n(-top));
    out.push_str(&body);
    out.push_str("</g>\n</svg>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solution::figure::SpaceFrame;

    fn frame(name: &str, origin: P3, axes: [P3; 3]) -> SpaceFrame {
        SpaceFrame {
            name: name.into(),
            origin,
            axes,
            letters: ["x", "y", "z"],
            show_y: true,
            faded: false,
        }
    }

    const I: [P3; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

    #[test]
    fn the_view_is_orthonormal_with_z_up() {
        for (az, el) in CANDIDATES {
            let v = View::new(az, el);
            assert!((norm(v.right) - 1.0).abs() < 1e-12 && (norm(v.up) - 1.0).abs() < 1e-12);
            assert!(dot(v.right, v.up).abs() < 1e-12);
            // World z points up the screen, never down.
            assert!(v.at([0.0, 0.0, 1.0]).1 > 0.5, "{az} {el}");
        }
        // The textbook view: y to the right, x towards the reader (to the lower left).
        let v = View::new(CANDIDATES[0].0, CANDIDATES[0].1);
        assert!(v.at([0.0, 1.0, 0.0]).0 > 0.5);
        let x = v.at([1.0, 0.0, 0.0]);
        assert!(x.0 < 0.0 && x.1 < 0.0);
    }

    #[test]
    fn a_single_frame_keeps_the_textbook_view() {
        let scene = Scene {
            frames: vec![frame("0", [0.0; 3], I)],
            ..Scene::default()
        };
        let (k, _) = choose(std::slice::from_ref(&scene));
        assert_eq!(k, 0);
        // Deterministic: the same scene, the same view.
        assert_eq!(choose(std::slice::from_ref(&scene)), choose(&[scene]));
    }

    #[test]
    fn a_view_that_would_overlap_two_axes_is_not_chosen() {
        // A frame turned so that its x axis points at the eye of the first candidate, and its
        // y axis lies where that view draws the other frame's z: the first view scores badly.
        let (az, el) = (CANDIDATES[0].0.to_radians(), CANDIDATES[0].1.to_radians());
        let eye = [el.cos() * az.cos(), el.cos() * az.sin(), el.sin()];
        let v0 = View::new(CANDIDATES[0].0, CANDIDATES[0].1);
        let z = cross(eye, v0.right);
        let turned = [eye, v0.right, cross(eye, v0.right)];
        let scene = Scene {
            frames: vec![frame("0", [0.0; 3], I), frame("1", [0.0; 3], turned)],
            ..Scene::default()
        };
        let (bad, parts) = score(&v0, std::slice::from_ref(&scene));
        assert!(parts[1] < 1e-9, "x1 seen end on: {parts:?}");
        assert!(dot(z, turned[2]) > 0.999);
        let (k, v) = choose(std::slice::from_ref(&scene));
        assert_ne!(k, 0);
        let (good, parts) = score(&v, std::slice::from_ref(&scene));
        assert!(good > bad, "{good} > {bad}");
        assert!(parts[0] > 10f64.to_radians() && parts[1] > 0.3, "{parts:?}");
    }

    #[test]
    fn origins_apart_in_space_stay_apart_on_the_screen() {
        // Two frames one behind the other along the first view's line of sight.
        let (az, el) = (CANDIDATES[0].0.to_radians(), CANDIDATES[0].1.to_radians());
        let eye = [el.cos() * az.cos(), el.cos() * az.sin(), el.sin()];
        let scene = Scene {
            frames: vec![frame("0", [0.0; 3], I), frame("1", eye, I)],
            ..Scene::default()
        };
        let v0 = View::new(CANDIDATES[0].0, CANDIDATES[0].1);
        assert!(score(&v0, std::slice::from_ref(&scene)).1[2] < 1e-9);
        let (k, v) = choose(std::slice::from_ref(&scene));
        assert_ne!(k, 0);
        assert!(score(&v, std::slice::from_ref(&scene)).1[2] > 0.3);
    }

    #[test]
    fn collinear_axes_meet_and_do_not_overlap() {
        // z0 up from the origin, z1 down from a point above it (a twist of 180°).
        let down = [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];
        let scene = Scene {
            frames: vec![frame("0", [0.0; 3], I), frame("1", [0.0, 0.0, 1.0], down)],
            links: vec![vec![[0.0; 3], [0.0, 0.0, 1.0], [3.0, 0.0, 1.0]]],
            ..Scene::default()
        };
        let a = arrows(&scene);
        let z0 = a.iter().find(|(i, k, _)| *i == 0 && *k == 2).unwrap().2;
        let z1 = a.iter().find(|(i, k, _)| *i == 1 && *k == 2).unwrap().2;
        assert!(z0.len + z1.len < 1.0, "{} + {}", z0.len, z1.len);
    }

    #[test]
    fn the_svg_is_deterministic_and_its_text_readable() {
        let scene = Scene {
            frames: vec![frame("0", [0.0; 3], I), frame("1", [1.0, 0.0, 0.5], I)],
            links: vec![vec![[0.0; 3], [0.0, 0.0, 0.5], [1.0, 0.0, 0.5]]],
            ..Scene::default()
        };
        let f = SpaceFigure {
            title: "t".into(),
            scenes: vec![scene],
            notes: vec![],
            values: vec![],
        };
        let a = space_svg(&f, Lang::En);
        assert_eq!(a, space_svg(&f, Lang::En));
        assert!(a.starts_with("<svg") && a.ends_with("</svg>\n"));
        assert_eq!(crate::render::svg::style::lint(&a), Vec::<String>::new());
        assert!(a.contains("<tspan font-style=\"italic\">z</tspan><tspan dy="));
        assert!(!a.contains("-0.00") && !a.contains("NaN"));
        for size in a.split("font-size=\"").skip(1) {
            let px: f64 = size[..size.find('"').unwrap()].parse().unwrap();
            assert!(px >= 12.0);
        }
    }
}
