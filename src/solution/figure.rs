//! Figures of a page as data: what to draw, with no drawing in it. The SVG writers are in
//! the presentation layer ([`crate::render::svg`]); the words of a figure's key come from the
//! catalog when it is written out.

use crate::solution::words::Words;

/// A figure of a page.
#[derive(Clone, Debug, PartialEq)]
pub enum Figure {
    /// A top view of a planar arm (or of the planar part of a SCARA).
    Arm(ArmFigure),
    /// A shape in the plane before and after a transformation.
    Plane(Figure2d),
}

impl Figure {
    /// A figure in the plane (an arm's top view or a 2D transformation), as opposed to one
    /// of frames in space.
    pub fn planar(&self) -> bool {
        matches!(self, Figure::Arm(_) | Figure::Plane(_))
    }
}

/// One configuration of the arm to draw.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Pose {
    /// The label in the figure's key (`ABOVE: θ₂ < 0`).
    pub(crate) label: Words,
    pub(crate) joints: Vec<f64>,
    /// Drawn dashed (a configuration that does not reach, shown for orientation).
    pub(crate) dashed: bool,
}

/// A top view of a planar arm: the reachable annulus, the arm in each pose, the target and
/// the end orientation.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmFigure {
    /// The figure's title; empty until the page's title is known.
    pub(crate) title: String,
    pub(crate) lengths: Vec<f64>,
    pub(crate) poses: Vec<Pose>,
    pub(crate) target: (f64, f64),
    /// The end orientation, drawn as an arrow at the target.
    pub(crate) heading: Option<f64>,
    /// The wrist point (three links), marked when it differs from the target.
    pub(crate) wrist: Option<(f64, f64)>,
    /// The annulus the wrist can reach: inner and outer radius about the base.
    pub(crate) annulus: (f64, f64),
    /// Mark the notes' triangle of a two-link arm on the annotated pose: β, the direction of
    /// the target from the base, and α, between that direction and the first link
    /// (θ₁ = β ∓ α).
    pub(crate) triangle: bool,
}

/// A 2D transformation: the labelled points before and after, and any pivots.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure2d {
    /// Join the points into a closed polygon (else draw separate points).
    pub(crate) polygon: bool,
    pub(crate) before: Vec<(String, (f64, f64))>,
    pub(crate) after: Vec<(String, (f64, f64))>,
    pub(crate) pivots: Vec<(f64, f64)>,
    /// The mirrors of the reflections, in the order of the operations.
    pub(crate) mirrors: Vec<Mirror2d>,
    /// When the figure is one rotation: its centre and signed angle (radians, anticlockwise
    /// positive), drawn as an arc from each point to its image.
    pub(crate) turn: Option<((f64, f64), f64)>,
}

/// The mirror of a reflection, at the figure's numbers.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Mirror2d {
    /// The line a·x + b·y + c = 0, labelled with its equation as the problem gives it.
    Line {
        a: f64,
        b: f64,
        c: f64,
        label: String,
    },
    /// A point mirror (a half turn about the point), labelled.
    Point { at: (f64, f64), label: String },
}
