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
    /// Frames, chains and rotations in space, in a projection chosen so that no two axes
    /// overlap.
    Space(SpaceFigure),
    /// Curves in panels side by side: a trajectory's q, q̇ and q̈ against t, or a planar arm
    /// with its manipulability ellipses.
    Chart(Chart),
}

/// Panels of curves side by side.
#[derive(Clone, Debug, PartialEq)]
pub struct Chart {
    pub(crate) title: String,
    pub(crate) panels: Vec<Panel>,
}

/// One panel of a chart: its axes' names, its curves, and vertical marks (the times where
/// segments meet).
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    pub(crate) x_label: String,
    pub(crate) y_label: String,
    pub(crate) series: Vec<Series>,
    pub(crate) marks: Vec<f64>,
    /// One unit is as long on both axes (an arm and its ellipses).
    pub(crate) equal: bool,
}

/// A curve of a panel, in data coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    pub(crate) points: Vec<(f64, f64)>,
    /// 0, 1, 2: the three accents; 3: ink.
    pub(crate) colour: usize,
    pub(crate) dashed: bool,
    /// Dots at the points (an arm's joints).
    pub(crate) dots: bool,
    /// Its name in the key, if any.
    pub(crate) label: Option<String>,
}

impl Figure {
    /// A figure in the plane (an arm's top view or a 2D transformation), as opposed to one
    /// of frames in space.
    pub fn planar(&self) -> bool {
        matches!(self, Figure::Arm(_) | Figure::Plane(_) | Figure::Chart(_))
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

/// A point or a direction in space.
pub type P3 = [f64; 3];

/// A label of a figure, as math text: a letter, its subscript (may be empty) and what follows
/// it (`x` `0`, or `d` `3` ` = 0.5`).
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    pub(crate) base: String,
    pub(crate) sub: String,
    pub(crate) tail: String,
}

impl Label {
    pub(crate) fn new(base: impl Into<String>, sub: impl Into<String>) -> Label {
        Label {
            base: base.into(),
            sub: sub.into(),
            tail: String::new(),
        }
    }

    pub(crate) fn with_tail(mut self, tail: impl Into<String>) -> Label {
        self.tail = tail.into();
        self
    }

    /// The label as plain text (`x0`, `d3 = 0.5`), for alt text and tests.
    pub fn plain(&self) -> String {
        format!("{}{}{}", self.base, self.sub, self.tail)
    }
}

/// A coordinate frame to draw: its origin, its unit axes and the name its axes are
/// subscripted with (`x₀`, `z₀`).
#[derive(Clone, Debug, PartialEq)]
pub struct SpaceFrame {
    pub(crate) name: String,
    pub(crate) origin: P3,
    /// The x, y and z axes (unit vectors, in the drawing's space).
    pub(crate) axes: [P3; 3],
    /// The letters of the axes (`x`, `y`, `z`; or `u`, `v`, `w`).
    pub(crate) letters: [&'static str; 3],
    /// Draw the y axis too (a chain shows x and z only).
    pub(crate) show_y: bool,
    /// A frame drawn for reference only (lighter).
    pub(crate) faded: bool,
}

impl SpaceFrame {
    /// The frame's name (`0`, `1`, `A`).
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The frame's origin.
    pub fn origin(&self) -> P3 {
        self.origin
    }
    /// The frame's x, y and z axes.
    pub fn axes(&self) -> [P3; 3] {
        self.axes
    }
}

/// How a joint is drawn: a cylinder about its axis, or a box sliding along it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointShape {
    /// A cylinder about the axis.
    Revolute,
    /// A box sliding along the axis.
    Prismatic,
}

/// A joint at a point, along its axis (a unit vector).
#[derive(Clone, Debug, PartialEq)]
pub struct SpaceJoint {
    pub(crate) at: P3,
    pub(crate) axis: P3,
    pub(crate) shape: JointShape,
}

/// A segment with a label beside it: a DH length (`a₂`, `d₃`) on the link it measures, or a
/// vector between two points (drawn as an arrow).
#[derive(Clone, Debug, PartialEq)]
pub struct Measure {
    pub(crate) from: P3,
    pub(crate) to: P3,
    pub(crate) label: Label,
    /// Drawn as an arrow from `from` to `to` (a vector), else only labelled.
    pub(crate) arrow: bool,
}

/// A labelled point.
#[derive(Clone, Debug, PartialEq)]
pub struct SpacePoint {
    pub(crate) at: P3,
    pub(crate) label: Label,
}

/// The sense of a rotation: an arc arrow about `axis` (a unit vector) through `at`, turning
/// by `angle` radians from the direction `start` (perpendicular to the axis).
#[derive(Clone, Debug, PartialEq)]
pub struct Turn {
    pub(crate) at: P3,
    pub(crate) axis: P3,
    pub(crate) start: P3,
    pub(crate) angle: f64,
    pub(crate) label: Label,
}

/// One drawing in space: frames, links, joints, measured lengths, points and turns.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Scene {
    /// A caption under the drawing (math text), for small multiples.
    pub(crate) caption: Option<Label>,
    pub(crate) frames: Vec<SpaceFrame>,
    /// Links as polylines through frame origins (and common-normal feet).
    pub(crate) links: Vec<Vec<P3>>,
    pub(crate) joints: Vec<SpaceJoint>,
    pub(crate) measures: Vec<Measure>,
    pub(crate) points: Vec<SpacePoint>,
    pub(crate) turns: Vec<Turn>,
    /// A line through a point along a direction, dashed: a rotation's axis.
    pub(crate) axis_lines: Vec<(P3, P3)>,
}

impl Scene {
    /// The frames drawn, in order.
    pub fn frames(&self) -> &[SpaceFrame] {
        &self.frames
    }
}

/// A figure in space: one or more scenes side by side, drawn in one projection chosen for
/// them all, with lines of text under them.
#[derive(Clone, Debug, PartialEq)]
pub struct SpaceFigure {
    /// The figure's title; empty until the page's title is known.
    pub(crate) title: String,
    pub(crate) scenes: Vec<Scene>,
    /// Lines of text under the drawing.
    pub(crate) notes: Vec<Words>,
    /// The values the symbols are drawn at (joint variables, stand-in lengths and angles),
    /// by name.
    pub(crate) values: Vec<(String, f64)>,
}

impl SpaceFigure {
    /// The scenes, in order.
    pub fn scenes(&self) -> &[Scene] {
        &self.scenes
    }
    /// The values the figure's symbols are drawn at, by name.
    pub fn values(&self) -> &[(String, f64)] {
        &self.values
    }
}
