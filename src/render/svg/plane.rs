//! The SVG of a 2D transformation: grid, axes with tick labels, the shape before (solid)
//! and after (dashed), labelled points and any pivots. Deterministic text: fixed precision,
//! fixed order, so pages stay byte-identical.

use std::fmt::Write;

use crate::render::svg::label::{Label, Placer, around};
use crate::render::svg::style::{num, open};
use crate::solution::figure::{Figure2d, Mirror2d};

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

/// The part of the line a·x + b·y + c = 0 inside the box `[x0, x1] × [y0, y1]`, if any.
fn clip(a: f64, b: f64, c: f64, (x0, x1, y0, y1): (f64, f64, f64, f64)) -> Option<[(f64, f64); 2]> {
    if !(a.is_finite() && b.is_finite() && c.is_finite()) || a.hypot(b) < 1e-12 {
        return None;
    }
    let mut hits: Vec<(f64, f64)> = Vec::new();
    let mut add = |p: (f64, f64)| {
        let inside = p.0 >= x0 - 1e-9 && p.0 <= x1 + 1e-9 && p.1 >= y0 - 1e-9 && p.1 <= y1 + 1e-9;
        if inside
            && !hits
                .iter()
                .any(|q| (q.0 - p.0).abs() + (q.1 - p.1).abs() < 1e-9)
        {
            hits.push(p);
        }
    };
    if b.abs() > 1e-12 {
        for x in [x0, x1] {
            add((x, -(a * x + c) / b));
        }
    }
    if a.abs() > 1e-12 {
        for y in [y0, y1] {
            add((-(b * y + c) / a, y));
        }
    }
    (hits.len() >= 2).then(|| [hits[0], hits[1]])
}

/// The figure as an SVG document.
pub(crate) fn plane_svg(f: &Figure2d) -> String {
    // What the plot must show: the points, the pivots, the origin, and where each mirror
    // line comes nearest the origin.
    let feet = f.mirrors.iter().filter_map(|m| match m {
        Mirror2d::Line { a, b, c, .. } => {
            let d = a * a + b * b;
            (d > 1e-12).then(|| (-a * c / d, -b * c / d))
        }
        Mirror2d::Point { at, .. } => Some(*at),
    });
    let all = f
        .before
        .iter()
        .chain(&f.after)
        .map(|(_, p)| *p)
        .chain(f.pivots.iter().copied())
        .chain(feet)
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
    let at = |(x, y): (f64, f64)| (px(x), py(y));
    let mut labels = Placer::within((px(x0), py(y1), px(x1), py(y0)));
    let mut s = open(w, h, None);
    s.push_str("<g class=\"grid kx-grid\" stroke=\"currentColor\" stroke-width=\"0.8\">\n");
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
    let tick_w = |t: &str| t.chars().count() as f64 * 12.0 * 0.58;
    // A tick label is left out where it would cover a vertex or a pivot.
    let dots: Vec<(f64, f64)> = f
        .before
        .iter()
        .chain(&f.after)
        .map(|(_, p)| at(*p))
        .chain(f.pivots.iter().map(|p| at(*p)))
        .collect();
    let clear = |r: (f64, f64, f64, f64)| {
        !dots
            .iter()
            .any(|d| d.0 + 6.0 > r.0 && d.0 - 6.0 < r.2 && d.1 + 6.0 > r.1 && d.1 - 6.0 < r.3)
    };
    for x in lines(x0, x1).filter(|x| x.abs() > st / 2.0) {
        let t = tick(x);
        let (cx, base) = (px(x), py(0.0) + 14.0);
        let r = (
            cx - tick_w(&t) / 2.0,
            base - 11.0,
            cx + tick_w(&t) / 2.0,
            base + 2.0,
        );
        if !clear(r) {
            continue;
        }
        labels.taken(r);
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" text-anchor="middle">{t}</text>"#,
            num(cx),
            num(base)
        );
    }
    for y in lines(y0, y1).filter(|y| y.abs() > st / 2.0) {
        let t = tick(y);
        let (right, base) = (px(0.0) - 4.0, py(y) + 4.0);
        let r = (right - tick_w(&t), base - 11.0, right, base + 2.0);
        if !clear(r) {
            continue;
        }
        labels.taken(r);
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" text-anchor="end">{t}</text>"#,
            num(right),
            num(base)
        );
    }
    s.push_str("</g>\n");
    for (name, x, y) in [
        ("x", px(x1) - 12.0, py(0.0) - 6.0),
        ("y", px(0.0) + 6.0, py(y1) + 14.0),
    ] {
        labels.taken((x - 1.0, y - 12.0, x + 10.0, y + 3.0));
        let _ = writeln!(
            s,
            r#"<text class="kx-ink kx-math" x="{}" y="{}" font-size="15">{name}</text>"#,
            num(x),
            num(y)
        );
    }
    // Every vertex is a mark no label covers; the edges are avoided where possible.
    for (_, p) in f.before.iter().chain(&f.after) {
        labels.mark(at(*p), 5.0);
    }
    for pts in [&f.before, &f.after] {
        if f.polygon && pts.len() > 1 {
            for k in 0..pts.len() {
                labels.segment(at(pts[k].1), at(pts[(k + 1) % pts.len()].1));
            }
        }
    }
    for p in &f.pivots {
        labels.mark(at(*p), 6.0);
    }
    // The mirrors, behind the shapes: a line drawn across the plot, or a point mirror.
    let mut mirror_labels = Vec::new();
    if !f.mirrors.is_empty() {
        s.push_str(
            "<g class=\"mirror kx-accent3\" stroke=\"currentColor\" stroke-width=\"1.8\" fill=\"none\">\n",
        );
        for m in &f.mirrors {
            match m {
                Mirror2d::Line { a, b, c, label } => {
                    let Some([p, q]) = clip(*a, *b, *c, (x0, x1, y0, y1)) else {
                        continue;
                    };
                    let (p, q) = (at(p), at(q));
                    labels.segment(p, q);
                    let _ = writeln!(
                        s,
                        r#"<line x1="{}" y1="{}" x2="{}" y2="{}" stroke-dasharray="10 4 2 4"/>"#,
                        num(p.0),
                        num(p.1),
                        num(q.0),
                        num(q.1)
                    );
                    mirror_labels.push((Label::plain(label), Some((p, q)), p));
                }
                Mirror2d::Point { at: o, label } => {
                    let o = at(*o);
                    labels.mark(o, 7.0);
                    let _ = writeln!(s, r#"<circle cx="{}" cy="{}" r="6"/>"#, num(o.0), num(o.1));
                    mirror_labels.push((Label::math(label), None, o));
                }
            }
        }
        s.push_str("</g>\n");
    }
    // One rotation: an arc from each point to its image about the centre, with its sense.
    if let Some((c, angle)) = f.turn {
        s.push_str("<g class=\"turn kx-faint\" stroke=\"currentColor\" fill=\"none\" stroke-width=\"1.2\">\n");
        for (_, p) in &f.before {
            let r = (p.0 - c.0).hypot(p.1 - c.1);
            if r * scale < 4.0 || angle.abs() < 0.03 {
                continue;
            }
            let from = (p.1 - c.1).atan2(p.0 - c.0);
            s.push_str(&turn_arc(at(c), r * scale, from, from + angle));
            // The radius to the point and to its image, when the centre is not the origin.
            if c != (0.0, 0.0) {
                let (pc, pp) = (at(c), at(*p));
                let to = from + angle;
                let img = (pc.0 + r * scale * to.cos(), pc.1 - r * scale * to.sin());
                for q in [pp, img] {
                    labels.segment(pc, q);
                    let _ = writeln!(
                        s,
                        r#"<line x1="{}" y1="{}" x2="{}" y2="{}" stroke-dasharray="2 3"/>"#,
                        num(pc.0),
                        num(pc.1),
                        num(q.0),
                        num(q.1)
                    );
                }
            }
        }
        s.push_str("</g>\n");
    }
    let mut texts = String::new();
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
        for (_, (x, y)) in pts.iter() {
            let _ = writeln!(
                s,
                r#"<circle cx="{}" cy="{}" r="3"/>"#,
                num(px(*x)),
                num(py(*y))
            );
        }
        s.push_str("</g>\n");
    }
    // The labels, placed in order: the points (before, then after), the pivots, the mirrors.
    for (pts, colour) in [(&f.before, "kx-accent"), (&f.after, "kx-accent2")] {
        for (name, p) in pts.iter() {
            let l = Label::math(name);
            let corner = labels.place(at(*p), l.size(), &around(l.size(), 6.0));
            texts.push_str(&l.svg(corner, colour));
        }
    }
    if !f.pivots.is_empty() {
        s.push_str("<g class=\"pivot kx-ink\" stroke=\"currentColor\" stroke-width=\"1.4\">\n");
        for p in &f.pivots {
            let (cx, cy) = at(*p);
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
            let l = Label::plain(&format!("({}, {})", coordinate(p.0), coordinate(p.1)));
            let corner = labels.place((cx, cy), l.size(), &around(l.size(), 7.0));
            texts.push_str(&l.svg(corner, "kx-ink"));
        }
        s.push_str("</g>\n");
    }
    for (l, along, anchor) in mirror_labels {
        let size = l.size();
        let corner = match along {
            // Along the line, near its ends first, on either side of it.
            Some((p, q)) => {
                let (dx, dy) = (q.0 - p.0, q.1 - p.1);
                let len = dx.hypot(dy).max(1e-9);
                let (nx, ny) = (-dy / len, dx / len);
                let off = size.0.max(size.1) / 2.0 + 6.0;
                let off = off.min(size.1 / 2.0 + 6.0 + (nx * size.0 / 2.0).abs());
                let centres: Vec<(f64, f64)> = [0.88, 0.12, 0.75, 0.25, 0.62, 0.38, 0.5]
                    .iter()
                    .flat_map(|t| {
                        let (x, y) = (p.0 + t * dx, p.1 + t * dy);
                        [(x + nx * off, y + ny * off), (x - nx * off, y - ny * off)]
                    })
                    .collect();
                labels.place_centres(size, &centres)
            }
            None => labels.place(anchor, size, &around(size, 8.0)),
        };
        texts.push_str(&l.svg(corner, "kx-accent3"));
    }
    s.push_str(&texts);
    s.push_str("</svg>\n");
    s
}

/// An arc about `c` (pixels) of radius `r` from the angle `from` to `to` (anticlockwise
/// positive, y up), dashed, with an arrowhead at its end.
fn turn_arc(c: (f64, f64), r: f64, from: f64, to: f64) -> String {
    let head = 7.0f64.min(r * (to - from).abs() * 0.4);
    let (arc, head) = super::style::arc_and_head(c, r, from, to, head);
    format!("<path d=\"{arc}\" stroke-dasharray=\"3 3\"/>\n<path d=\"{head}\"/>\n")
}

/// A coordinate for a label: at most three decimals, trailing zeros dropped, a true minus.
fn coordinate(x: f64) -> String {
    let t = crate::solution::present::decimal(x);
    match t.strip_prefix('-') {
        Some(rest) => format!("−{rest}"),
        None => t,
    }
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
            mirrors: vec![],
            turn: None,
        };
        assert_eq!(plane_svg(&f), plane_svg(&f));
        assert!(plane_svg(&f).contains("<polygon"));
        assert_eq!(
            crate::render::svg::style::lint(&plane_svg(&f)),
            Vec::<String>::new()
        );
    }

    /// The centres of the circles of a group of the figure (`before`, `after`, `mirror`).
    fn centres(doc: &roxmltree::Document, class: &str) -> Vec<(f64, f64)> {
        let g = doc
            .descendants()
            .find(|n| {
                n.attribute("class")
                    .is_some_and(|c| c.split(' ').any(|w| w == class))
            })
            .unwrap_or_else(|| panic!("no {class} group"));
        g.children()
            .filter(|n| n.has_tag_name("circle"))
            .map(|n| {
                let v = |a: &str| n.attribute(a).unwrap().parse::<f64>().unwrap();
                (v("cx"), v("cy"))
            })
            .collect()
    }

    fn triangle_and(m: Mirror2d, image: impl Fn((f64, f64)) -> (f64, f64)) -> Figure2d {
        let pts = [(1.0, 1.0), (4.0, 1.0), (1.0, 3.0)];
        Figure2d {
            polygon: true,
            before: ["A", "B", "C"]
                .iter()
                .zip(pts)
                .map(|(l, p)| (l.to_string(), p))
                .collect(),
            after: ["A′", "B′", "C′"]
                .iter()
                .zip(pts)
                .map(|(l, p)| (l.to_string(), image(p)))
                .collect(),
            pivots: vec![],
            mirrors: vec![m],
            turn: None,
        }
    }

    #[test]
    fn every_mirror_is_drawn_and_halves_each_point_and_its_image() {
        let line = |a: f64, b: f64, c: f64, label: &str| Mirror2d::Line {
            a,
            b,
            c,
            label: label.into(),
        };
        // The reflection of a point in a·x + b·y + c = 0.
        let reflect = |a: f64, b: f64, c: f64| {
            move |(x, y): (f64, f64)| {
                let k = 2.0 * (a * x + b * y + c) / (a * a + b * b);
                (x - k * a, y - k * b)
            }
        };
        let cases = [
            (0.0, 1.0, 0.0, "y = 0"),
            (1.0, 0.0, 0.0, "x = 0"),
            (1.0, -1.0, 0.0, "y = x"),
            (1.0, 1.0, 0.0, "y = −x"),
            (1.0, -2.0, 4.0, "x − 2y + 4 = 0"),
        ];
        for (a, b, c, label) in cases {
            let svg = plane_svg(&triangle_and(line(a, b, c, label), reflect(a, b, c)));
            assert_eq!(crate::render::svg::style::lint(&svg), Vec::<String>::new());
            let doc = roxmltree::Document::parse(&svg).unwrap();
            let mirror = doc
                .descendants()
                .find(|n| {
                    n.attribute("class")
                        .is_some_and(|c| c.starts_with("mirror "))
                })
                .unwrap_or_else(|| panic!("{label}: no mirror"));
            let l = mirror.children().find(|n| n.has_tag_name("line")).unwrap();
            let v = |k: &str| l.attribute(k).unwrap().parse::<f64>().unwrap();
            let (p, q) = ((v("x1"), v("y1")), (v("x2"), v("y2")));
            // Drawn across the plot: a long segment.
            assert!((q.0 - p.0).hypot(q.1 - p.1) > 200.0, "{label}: {p:?} {q:?}");
            let (before, after) = (centres(&doc, "before"), centres(&doc, "after"));
            assert_eq!(before.len(), 3);
            for (u, w) in before.iter().zip(&after) {
                let m = ((u.0 + w.0) / 2.0, (u.1 + w.1) / 2.0);
                // The distance of the midpoint from the drawn line, in pixels.
                let d = ((q.0 - p.0) * (m.1 - p.1) - (q.1 - p.1) * (m.0 - p.0)).abs()
                    / (q.0 - p.0).hypot(q.1 - p.1);
                assert!(d < 0.05, "{label}: midpoint {m:?} off the line by {d}");
            }
            let texts: Vec<String> = doc
                .descendants()
                .filter(|n| n.has_tag_name("text"))
                .map(|n| {
                    n.descendants()
                        .filter(|t| t.is_text())
                        .filter_map(|t| t.text())
                        .collect()
                })
                .collect();
            assert!(texts.iter().any(|t| t == label), "{label}: {texts:?}");
        }
        // The origin: a point mirror, at the midpoint of each point and its image.
        let svg = plane_svg(&triangle_and(
            Mirror2d::Point {
                at: (0.0, 0.0),
                label: "O".into(),
            },
            |(x, y)| (-x, -y),
        ));
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let o = centres(&doc, "mirror");
        assert_eq!(o.len(), 1);
        for (u, w) in centres(&doc, "before").iter().zip(&centres(&doc, "after")) {
            let m = ((u.0 + w.0) / 2.0, (u.1 + w.1) / 2.0);
            assert!((m.0 - o[0].0).abs() + (m.1 - o[0].1).abs() < 0.05, "{m:?}");
        }
        assert!(svg.contains(">O</text>"));
    }

    #[test]
    fn lines_are_clipped_to_the_plot() {
        let b = (-4.0, 6.0, -2.0, 14.0);
        let [p, q] = clip(1.0, -2.0, 4.0, b).unwrap();
        for (x, y) in [p, q] {
            assert!((x - 2.0 * y + 4.0).abs() < 1e-9);
        }
        assert_eq!(p, (-4.0, 0.0));
        assert!(clip(1.0, 0.0, -100.0, b).is_none());
        assert!(clip(0.0, 0.0, 1.0, b).is_none());
    }

    #[test]
    fn a_pivot_is_labelled_with_its_coordinates() {
        let f = Figure2d {
            polygon: false,
            before: vec![("Q".into(), (4.0, 5.0))],
            after: vec![("Q′".into(), (4.6, 2.8))],
            pivots: vec![(1.0, 3.0)],
            mirrors: vec![],
            turn: Some(((1.0, 3.0), -(0.6f64).atan2(0.8))),
        };
        let svg = plane_svg(&f);
        assert!(svg.contains(">(1, 3)</text>"), "{svg}");
        assert_eq!(coordinate(-2.5), "−2.5");
        // The turn from Q to Q′ about the pivot is drawn, ending at Q′.
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let turn = doc
            .descendants()
            .find(|n| n.attribute("class").is_some_and(|c| c.starts_with("turn ")))
            .unwrap();
        let d = turn.children().find(|n| n.has_tag_name("path")).unwrap();
        let end: Vec<f64> = d
            .attribute("d")
            .unwrap()
            .split(' ')
            .rev()
            .take(2)
            .map(|t| t.parse().unwrap())
            .collect();
        let image = centres(&doc, "after")[0];
        assert!((end[1] - image.0).abs() < 0.05 && (end[0] - image.1).abs() < 0.05);
    }
}
