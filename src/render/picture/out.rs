//! What the translation writes with: its error, the print's limits and colours, the style
//! inherited down the elements, and the output buffer with its number format.

use crate::render::svg::number::{self, MAX_NUMBER};
use std::fmt::Write as _;

/// Why a figure is not translated: the element, where it is, and what about it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FigureError {
    /// The line of the element, from 1.
    pub line: u32,
    /// The column of the element, from 1.
    pub column: u32,
    /// What about it is not translated.
    pub message: String,
}

impl std::fmt::Display for FigureError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}: {}", self.line, self.column, self.message)
    }
}

/// The narrowest and widest drawing the print draws, in the SVG's units.
pub(super) const MIN_VIEW: f64 = 0.1;

pub(super) const MAX_VIEW: f64 = 5000.0;

/// How many times its width a drawing may be tall.
pub(super) const MAX_ASPECT: f64 = 40.0;

/// The colours of the figures' classes, for print: (name, r, g, b).
pub(super) const COLOURS: [(&str, f64, f64, f64); 7] = [
    ("kx-ink", 0.0, 0.0, 0.0),
    ("kx-faint", 0.42, 0.42, 0.44),
    ("kx-grid", 0.78, 0.78, 0.78),
    ("kx-accent", 0.12, 0.37, 0.75),
    ("kx-accent2", 0.72, 0.20, 0.15),
    ("kx-accent3", 0.17, 0.48, 0.29),
    ("kx-fill", 0.12, 0.37, 0.75),
];

/// The preamble lines the pictures need: the colours of the text and the unit of a picture.
pub fn preamble() -> String {
    let mut out = String::from("\\usepackage{color}\n");
    for (name, r, g, b) in COLOURS {
        let _ = writeln!(out, "\\definecolor{{{name}}}{{rgb}}{{{r},{g},{b}}}");
    }
    out.push_str(
        "% A figure: SVG units as \\kxunit, and that unit in PDF points for its strokes.\n\
         \\newlength{\\kxunit}\n\
         \\makeatletter\\newcommand{\\kxbp}{\\strip@pt\\dimexpr0.99626\\kxunit\\relax}\\makeatother\n",
    );
    out
}

#[derive(Clone)]
pub(super) struct Style {
    pub(super) colour: (f64, f64, f64),
    pub(super) class_fill: Option<(f64, f64, f64)>,
    pub(super) stroke: bool,
    pub(super) fill: Option<bool>,
    pub(super) width: f64,
    pub(super) dash: Option<String>,
    pub(super) cap_round: bool,
    pub(super) join_round: bool,
    pub(super) stroke_opacity: f64,
    pub(super) fill_opacity: f64,
    pub(super) even_odd: bool,
    pub(super) anchor: String,
    pub(super) italic: bool,
    pub(super) dx: f64,
    pub(super) dy: f64,
}

impl Default for Style {
    fn default() -> Self {
        Style {
            colour: (0.0, 0.0, 0.0),
            class_fill: None,
            stroke: false,
            fill: None,
            width: 1.0,
            dash: None,
            cap_round: false,
            join_round: false,
            stroke_opacity: 1.0,
            fill_opacity: 1.0,
            even_odd: false,
            anchor: "start".to_string(),
            italic: false,
            dx: 0.0,
            dy: 0.0,
        }
    }
}

pub(super) struct Out<'t> {
    pub(super) label: &'t Text<'t>,
    pub(super) width: f64,
    pub(super) height: f64,
    pub(super) min_x: f64,
    pub(super) min_y: f64,
    pub(super) ops: String,
    pub(super) labels: String,
    /// A caption is set under the picture: the note of stand-in values (a `<text>` of class
    /// `stand-in`), which the caption says too, is left out of the picture.
    pub(super) captioned: bool,
}

impl Out<'_> {
    pub(super) fn x(&self, s: &Style, x: f64) -> f64 {
        x + s.dx - self.min_x
    }
    pub(super) fn y(&self, s: &Style, y: f64) -> f64 {
        self.height - (y + s.dy - self.min_y)
    }
    pub(super) fn pt(&mut self, s: &Style, x: f64, y: f64, op: &str) {
        let (px, py) = (self.x(s, x), self.y(s, y));
        let _ = write!(self.ops, "{} {} {op} ", num(px), num(py));
    }
}

pub(super) fn num(v: f64) -> String {
    let r = (v * 100.0).round() / 100.0;
    let r = if r == 0.0 { 0.0 } else { r };
    format!("{r}")
}

pub(super) fn err(node: roxmltree::Node, message: String) -> FigureError {
    let pos = node.document().text_pos_at(node.range().start);
    FigureError {
        line: pos.row,
        column: pos.col,
        message,
    }
}

/// A number attribute (optionally in `px`): finite and at most [`MAX_NUMBER`] in size, as it
/// reaches the PDF's path operators and TeX's dimensions.
pub(super) fn number(node: roxmltree::Node, attr: &str) -> Result<f64, FigureError> {
    match node.attribute(attr) {
        None => Ok(0.0),
        Some(v) => {
            let t = v.trim();
            number::number(t.strip_suffix("px").unwrap_or(t)).ok_or_else(|| {
                err(
                    node,
                    format!(
                        "<{}> {attr}=\"{v}\" is not a number of at most {MAX_NUMBER:e} in size",
                        node.tag_name().name()
                    ),
                )
            })
        }
    }
}

pub(super) fn numbers(s: &str) -> Option<Vec<f64>> {
    s.split(|c: char| c == ',' || c.is_whitespace())
        .filter(|t| !t.is_empty())
        .map(number::number)
        .collect()
}

/// How a label's text becomes LaTeX (specials escaped, Unicode mapped): the LaTeX writer's.
pub(super) type Text<'a> = dyn Fn(&str) -> String + 'a;
