//! The geometry of a 3D scene on the page: the projection candidates, the panel sizes, vector
//! arithmetic, the view and the arrows of a frame.

use crate::solution::figure::P3;

/// Candidate views: (azimuth, elevation) of the eye in degrees, world z up. The first is the
/// usual textbook view (x towards the reader, y to the right).
pub(crate) const CANDIDATES: [(f64, f64); 18] = [
    (30.0, 25.0),
    (55.0, 25.0),
    (15.0, 20.0),
    (40.0, 40.0),
    (120.0, 25.0),
    (145.0, 25.0),
    (-30.0, 25.0),
    (-55.0, 25.0),
    (-120.0, 25.0),
    (-145.0, 25.0),
    (70.0, 20.0),
    (20.0, 40.0),
    (130.0, 40.0),
    (-40.0, 40.0),
    (-130.0, 40.0),
    (60.0, 50.0),
    (-60.0, 50.0),
    (160.0, 15.0),
];

/// Pixels per figure panel (the longer side of the drawing).
pub(super) const PANEL: f64 = 460.0;

pub(super) const SMALL_PANEL: f64 = 170.0;

pub(super) const MARGIN: f64 = 34.0;

pub(super) const FONT: f64 = 15.0;

pub(super) const SUB: f64 = 12.0;

pub(super) const NOTE: f64 = 13.0;

/// The colour class of each axis: x red, y green, z blue, as most textbooks draw them.
pub(super) const AXIS_CLASS: [&str; 3] = ["kx-accent2", "kx-accent3", "kx-accent"];

pub(super) fn dot(a: P3, b: P3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(super) fn cross(a: P3, b: P3) -> P3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub(super) fn sub(a: P3, b: P3) -> P3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub(super) fn add(a: P3, b: P3, k: f64) -> P3 {
    [a[0] + k * b[0], a[1] + k * b[1], a[2] + k * b[2]]
}

pub(super) fn norm(a: P3) -> f64 {
    dot(a, a).sqrt()
}

/// A point or a vector on the screen.
pub(super) type Px = (f64, f64);

/// An orthographic view: the screen's right and up directions in space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct View {
    pub(crate) right: P3,
    pub(crate) up: P3,
}

impl View {
    pub(crate) fn new(azimuth: f64, elevation: f64) -> View {
        let (a, e) = (azimuth.to_radians(), elevation.to_radians());
        let eye = [e.cos() * a.cos(), e.cos() * a.sin(), e.sin()];
        let right = [-a.sin(), a.cos(), 0.0];
        View {
            right,
            up: cross(eye, right),
        }
    }
    /// A point on the screen: (right, up).
    pub(crate) fn at(&self, p: P3) -> (f64, f64) {
        (dot(p, self.right), dot(p, self.up))
    }
}

/// One axis as drawn: where it starts, its unit direction, its length.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Arrow {
    pub(crate) from: P3,
    pub(crate) dir: P3,
    pub(crate) len: f64,
}
