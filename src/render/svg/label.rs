//! Labels of a figure: text with subscripts, and a deterministic placement that keeps labels
//! off each other and off the marks (vertices, joints) — each label tries a few offsets
//! around its anchor and takes the first free one.

use std::fmt::Write;

use crate::render::svg::style::num;
use crate::render::svg::text::escape;

/// The size of a label's main text and of its subscripts, in pixels.
pub(crate) const MAIN: f64 = 15.0;
pub(crate) const SUB: f64 = 12.0;
/// How far a subscript drops below the baseline.
const DROP: f64 = 4.0;

/// A label: runs of text, each plain or a subscript (`θ` then `1` for θ₁).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Label {
    runs: Vec<(String, bool)>,
    /// Set in the math font (italic): names of points, angles, lengths.
    math: bool,
}

impl Label {
    /// A name with a subscript, `θ` and `1` for θ₁.
    pub(crate) fn sub(main: &str, sub: &str) -> Label {
        Label {
            runs: vec![(main.into(), false), (sub.into(), true)],
            math: true,
        }
    }
    /// A name in the math font (`A′`, `O`).
    pub(crate) fn math(text: &str) -> Label {
        Label {
            runs: vec![(text.into(), false)],
            math: true,
        }
    }
    /// Upright text (coordinates, an equation's numbers, words).
    pub(crate) fn plain(text: &str) -> Label {
        Label {
            runs: vec![(text.into(), false)],
            math: false,
        }
    }

    /// The label's size, `(width, height)` in pixels, estimated from its characters.
    pub(crate) fn size(&self) -> (f64, f64) {
        let w: f64 = self
            .runs
            .iter()
            .map(|(t, sub)| t.chars().count() as f64 * if *sub { SUB } else { MAIN } * 0.58)
            .sum();
        let h = if self.runs.iter().any(|(_, s)| *s) {
            MAIN + DROP
        } else {
            MAIN
        };
        (w, h)
    }

    /// The label as a `<text>` whose box has its top left corner at `(x, y)`.
    pub(crate) fn svg(&self, (x, y): (f64, f64), class: &str) -> String {
        let mut s = String::new();
        let math = if self.math { " kx-math" } else { "" };
        let _ = write!(
            s,
            "<text class=\"{class}{math} kx-halo\" x=\"{}\" y=\"{}\" font-size=\"{}\" fill=\"currentColor\">",
            num(x),
            num(y + MAIN * 0.8),
            num(MAIN)
        );
        let mut low = false;
        for (t, sub) in &self.runs {
            match (*sub, low) {
                (true, false) => {
                    let _ = write!(
                        s,
                        "<tspan dy=\"{}\" font-size=\"{}\">{}</tspan>",
                        num(DROP),
                        num(SUB),
                        escape(t)
                    );
                }
                (false, true) => {
                    let _ = write!(s, "<tspan dy=\"{}\">{}</tspan>", num(-DROP), escape(t));
                }
                (true, true) => {
                    let _ = write!(s, "<tspan font-size=\"{}\">{}</tspan>", num(SUB), escape(t));
                }
                (false, false) => s.push_str(&escape(t)),
            }
            low = *sub;
        }
        s.push_str("</text>\n");
        s
    }
}

/// A box, `(left, top, right, bottom)` in pixels.
pub(crate) type Rect = (f64, f64, f64, f64);

fn overlaps(a: Rect, b: Rect) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

/// The boxes already taken in a figure: `hard` ones (labels, vertices, joints) a label never
/// covers, `soft` ones (edges, lines) it avoids when it can; and the figure's bounds.
pub(crate) struct Placer {
    hard: Vec<Rect>,
    soft: Vec<Rect>,
    bounds: Rect,
}

impl Placer {
    pub(crate) fn new(w: f64, h: f64) -> Placer {
        Placer {
            hard: Vec::new(),
            soft: Vec::new(),
            bounds: (2.0, 2.0, w - 2.0, h - 2.0),
        }
    }

    /// A placer whose labels stay inside `bounds` (a plot's frame).
    pub(crate) fn within(bounds: Rect) -> Placer {
        Placer {
            hard: Vec::new(),
            soft: Vec::new(),
            bounds,
        }
    }

    /// A mark a label must not cover: a point with a radius.
    pub(crate) fn mark(&mut self, (x, y): (f64, f64), r: f64) {
        self.hard.push((x - r, y - r, x + r, y + r));
    }

    /// A box a label must not cover (a fixed text such as a tick label).
    pub(crate) fn taken(&mut self, r: Rect) {
        self.hard.push(r);
    }

    /// A segment a label should avoid, sampled every few pixels.
    pub(crate) fn segment(&mut self, a: (f64, f64), b: (f64, f64)) {
        let len = (b.0 - a.0).hypot(b.1 - a.1);
        let n = (len / 4.0).ceil().max(1.0) as usize;
        for k in 0..=n {
            let t = k as f64 / n as f64;
            let (x, y) = (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
            self.soft.push((x - 1.5, y - 1.5, x + 1.5, y + 1.5));
        }
    }

    /// Whether a label box is free: inside the figure, off every hard box and, when `strict`,
    /// off every soft one.
    fn free(&self, r: Rect, strict: bool) -> bool {
        let b = self.bounds;
        r.0 >= b.0
            && r.1 >= b.1
            && r.2 <= b.2
            && r.3 <= b.3
            && !self.hard.iter().any(|h| overlaps(*h, r))
            && !(strict && self.soft.iter().any(|s| overlaps(*s, r)))
    }

    /// Places a label of `size` near `anchor`: the candidates are the label's centre at
    /// `anchor + offset` for each offset in order, in rings pushed out 1, 1.8 and 2.6 times as
    /// far. The first free of everything in the first two rings wins, else the first free of
    /// the hard boxes in them, else the same in the third ring, else the first candidate. The
    /// box is taken, its top left corner returned.
    pub(crate) fn place(
        &mut self,
        anchor: (f64, f64),
        size: (f64, f64),
        offsets: &[(f64, f64)],
    ) -> (f64, f64) {
        let ring = |ms: &[f64]| -> Vec<(f64, f64)> {
            ms.iter()
                .flat_map(|m| offsets.iter().map(move |(dx, dy)| (dx * m, dy * m)))
                .map(|(dx, dy)| (anchor.0 + dx, anchor.1 + dy))
                .collect()
        };
        let near = ring(&[1.0, 1.8]);
        let far = ring(&[2.6]);
        let (w, h) = size;
        let boxes = |cs: &[(f64, f64)]| -> Vec<Rect> {
            cs.iter()
                .map(|(cx, cy)| (cx - w / 2.0, cy - h / 2.0, cx + w / 2.0, cy + h / 2.0))
                .collect()
        };
        let (near, far) = (boxes(&near), boxes(&far));
        let chosen = near
            .iter()
            .find(|r| self.free(**r, true))
            .or_else(|| near.iter().find(|r| self.free(**r, false)))
            .or_else(|| far.iter().find(|r| self.free(**r, true)))
            .or_else(|| far.iter().find(|r| self.free(**r, false)))
            .copied()
            .unwrap_or(near.first().copied().unwrap_or((
                anchor.0,
                anchor.1,
                anchor.0 + w,
                anchor.1 + h,
            )));
        self.hard.push(chosen);
        (chosen.0, chosen.1)
    }

    /// Places a label of `size` centred at the first free of `centres` (free of everything,
    /// else of the hard boxes, else the first). The box is taken, its top left corner returned.
    pub(crate) fn place_centres(
        &mut self,
        (w, h): (f64, f64),
        centres: &[(f64, f64)],
    ) -> (f64, f64) {
        let boxes: Vec<Rect> = centres
            .iter()
            .map(|(cx, cy)| (cx - w / 2.0, cy - h / 2.0, cx + w / 2.0, cy + h / 2.0))
            .collect();
        let chosen = boxes
            .iter()
            .find(|r| self.free(**r, true))
            .or_else(|| boxes.iter().find(|r| self.free(**r, false)))
            .copied()
            .unwrap_or(boxes.first().copied().unwrap_or((0.0, 0.0, w, h)));
        self.hard.push(chosen);
        (chosen.0, chosen.1)
    }
}

/// Offsets of a label's centre around a point, for a label of `size`, a gap `gap` away: above
/// right first, then the other corners and sides.
pub(crate) fn around((w, h): (f64, f64), gap: f64) -> Vec<(f64, f64)> {
    let (dx, dy) = (w / 2.0 + gap, h / 2.0 + gap);
    vec![
        (dx, -dy),
        (-dx, -dy),
        (dx, dy),
        (-dx, dy),
        (0.0, -dy),
        (0.0, dy),
        (dx, 0.0),
        (-dx, 0.0),
    ]
}

/// Offsets along a direction `angle` (radians, pixel space: y down), `dist` from the anchor
/// with the label's half-size added, then turned a little either way.
pub(crate) fn towards((w, h): (f64, f64), angle: f64, dist: f64) -> Vec<(f64, f64)> {
    [0.0, 0.35, -0.35, 0.7, -0.7, 1.2, -1.2]
        .iter()
        .map(|t| {
            let a = angle + t;
            let (c, s) = (a.cos(), a.sin());
            // The distance from the box's centre to its edge along the direction.
            let reach = (w / 2.0 * c.abs() + h / 2.0 * s.abs()).min(w.max(h) / 2.0);
            ((dist + reach) * c, (dist + reach) * s)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn subscripts_are_tspans_at_twelve_pixels_or_more() {
        let t = Label::sub("θ", "1").svg((10.0, 20.0), "kx-ink");
        assert_eq!(
            t,
            "<text class=\"kx-ink kx-math kx-halo\" x=\"10.00\" y=\"32.00\" font-size=\"15.00\" fill=\"currentColor\">θ<tspan dy=\"4.00\" font-size=\"12.00\">1</tspan></text>\n"
        );
        assert!(Label::plain("x − 2y + 4 = 0").size().0 > Label::math("A").size().0);
    }

    #[test]
    fn a_label_takes_the_first_free_place_and_never_a_taken_one() {
        let mut p = Placer::new(200.0, 200.0);
        p.mark((100.0, 100.0), 5.0);
        let size = Label::math("A").size();
        let offsets = around(size, 6.0);
        let a = p.place((100.0, 100.0), size, &offsets);
        // Above right of the point.
        assert!(a.0 > 100.0 && a.1 + size.1 < 100.0, "{a:?}");
        // A second label at the same point goes elsewhere, clear of the first.
        let b = p.place((100.0, 100.0), size, &offsets);
        assert!(b.0 + size.0 < 100.0, "{b:?}");
        let ra = (a.0, a.1, a.0 + size.0, a.1 + size.1);
        let rb = (b.0, b.1, b.0 + size.0, b.1 + size.1);
        assert!(!overlaps(ra, rb));
        // Near the edge, a label stays inside the figure.
        let c = p.place((198.0, 2.0), size, &offsets);
        assert!(c.0 >= 2.0 && c.0 + size.0 <= 198.0 && c.1 >= 2.0, "{c:?}");
    }
}
