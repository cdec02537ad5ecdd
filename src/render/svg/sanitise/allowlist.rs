//! The allowlist of SVG: the elements a figure may hold, the attributes of each and the grammar
//! of their values.

/// The presentation attributes: the CSS properties a figure sets, written as attributes, each
/// allowed on every drawing element, and the grammar of its value.
pub const PRESENTATION: &[(&str, Value)] = &[
    ("class", Value::Classes),
    ("fill", Value::Paint),
    ("stroke", Value::Paint),
    ("stroke-width", Value::Length { min: 0.0 }),
    ("stroke-dasharray", Value::Dashes),
    (
        "stroke-linecap",
        Value::Keyword(&["butt", "round", "square"]),
    ),
    (
        "stroke-linejoin",
        Value::Keyword(&["miter", "round", "bevel"]),
    ),
    ("stroke-opacity", Value::Opacity),
    ("fill-opacity", Value::Opacity),
    ("fill-rule", Value::Keyword(&["nonzero", "evenodd"])),
    ("font-size", Value::FontSize),
    ("font-family", Value::FontFamily),
    ("font-style", Value::Keyword(&["normal", "italic"])),
    ("font-weight", Value::Keyword(&["normal", "bold"])),
    ("text-anchor", Value::Keyword(&["start", "middle", "end"])),
];

/// The grammar of an attribute's value.
#[derive(Clone, Copy, Debug)]
pub enum Value {
    /// A number, optionally in `px`, at least `min` (`f64::MIN` for any sign).
    Length {
        /// The least value allowed.
        min: f64,
    },
    /// A font size: a number above 0, optionally in `px`.
    FontSize,
    /// A number from 0 to 1.
    Opacity,
    /// `none`, `currentColor`, or black (what the print draws).
    Paint,
    /// `none` or numbers of at least 0.
    Dashes,
    /// One of the words.
    Keyword(&'static [&'static str]),
    /// Class names: letters, digits, `-` and `_`.
    Classes,
    /// Family names: generic or named, unquoted or in quotes, comma-separated.
    FontFamily,
    /// Numbers separated by commas or blanks (a polyline's points, a viewBox).
    Numbers,
    /// Path data: the commands the print draws and numbers.
    PathData,
    /// `translate(x)` or `translate(x y)`.
    Translate,
}

/// Coordinates: any sign.
pub(super) const COORD: Value = Value::Length { min: f64::MIN };

/// Sizes: at least 0.
pub(super) const SIZE: Value = Value::Length { min: 0.0 };

/// Each element: where it may be, its own attributes (beside [`PRESENTATION`] when it draws),
/// and what it may hold.
pub(super) struct Element {
    pub(super) name: &'static str,
    /// Its geometry: `(attribute, value)`.
    pub(super) own: &'static [(&'static str, Value)],
    /// Whether the presentation attributes apply (a drawing element).
    pub(super) presents: bool,
    /// Whether `transform` applies.
    pub(super) transforms: bool,
    /// The elements it may contain.
    pub(super) holds: &'static [&'static str],
    /// Whether it may hold text other than blanks.
    pub(super) text: bool,
}

/// What a group or the root may hold.
pub(super) const DRAWING: &[&str] = &[
    "g", "title", "desc", "line", "polyline", "polygon", "path", "circle", "ellipse", "rect",
    "text",
];

/// What a shape may hold: its own description.
pub(super) const LABELS: &[&str] = &["title", "desc"];

/// The allowed elements.
pub(super) const ELEMENTS: &[Element] = &[
    Element {
        name: "svg",
        own: &[
            ("viewBox", Value::Numbers),
            ("width", SIZE),
            ("height", SIZE),
            ("role", Value::Keyword(&["img"])),
        ],
        presents: true,
        transforms: false,
        holds: DRAWING,
        text: false,
    },
    Element {
        name: "g",
        own: &[],
        presents: true,
        transforms: true,
        holds: DRAWING,
        text: false,
    },
    Element {
        name: "title",
        own: &[],
        presents: false,
        transforms: false,
        holds: &[],
        text: true,
    },
    Element {
        name: "desc",
        own: &[],
        presents: false,
        transforms: false,
        holds: &[],
        text: true,
    },
    Element {
        name: "line",
        own: &[("x1", COORD), ("y1", COORD), ("x2", COORD), ("y2", COORD)],
        presents: true,
        transforms: true,
        holds: LABELS,
        text: false,
    },
    Element {
        name: "polyline",
        own: &[("points", Value::Numbers)],
        presents: true,
        transforms: true,
        holds: LABELS,
        text: false,
    },
    Element {
        name: "polygon",
        own: &[("points", Value::Numbers)],
        presents: true,
        transforms: true,
        holds: LABELS,
        text: false,
    },
    Element {
        name: "path",
        own: &[("d", Value::PathData)],
        presents: true,
        transforms: true,
        holds: LABELS,
        text: false,
    },
    Element {
        name: "circle",
        own: &[("cx", COORD), ("cy", COORD), ("r", SIZE)],
        presents: true,
        transforms: true,
        holds: LABELS,
        text: false,
    },
    Element {
        name: "ellipse",
        own: &[("cx", COORD), ("cy", COORD), ("rx", SIZE), ("ry", SIZE)],
        presents: true,
        transforms: true,
        holds: LABELS,
        text: false,
    },
    Element {
        name: "rect",
        own: &[
            ("x", COORD),
            ("y", COORD),
            ("width", SIZE),
            ("height", SIZE),
            ("rx", SIZE),
            ("ry", SIZE),
        ],
        presents: true,
        transforms: true,
        holds: LABELS,
        text: false,
    },
    Element {
        name: "text",
        own: &[("x", COORD), ("y", COORD)],
        presents: true,
        transforms: true,
        holds: &["tspan"],
        text: true,
    },
    Element {
        name: "tspan",
        own: &[
            ("dy", COORD),
            ("baseline-shift", Value::Keyword(&["sub", "super"])),
        ],
        presents: true,
        transforms: false,
        holds: &[],
        text: true,
    },
];

pub(super) fn element(name: &str) -> Option<&'static Element> {
    ELEMENTS.iter().find(|e| e.name == name)
}

/// The names of the allowed elements, for messages.
pub fn element_names() -> Vec<&'static str> {
    ELEMENTS.iter().map(|e| e.name).collect()
}

/// The attributes allowed on an element (by name), for messages and the fuzz target's check.
pub fn attributes_of(name: &str) -> Vec<&'static str> {
    let Some(e) = element(name) else {
        return Vec::new();
    };
    let mut out: Vec<&str> = e.own.iter().map(|(n, _)| *n).collect();
    if e.presents {
        out.extend(PRESENTATION.iter().map(|(n, _)| *n));
    }
    if e.transforms {
        out.push("transform");
    }
    out
}

pub(super) fn value_of(e: &Element, attr: &str) -> Option<Value> {
    if let Some((_, v)) = e.own.iter().find(|(n, _)| *n == attr) {
        return Some(*v);
    }
    if e.presents
        && let Some((_, v)) = PRESENTATION.iter().find(|(n, _)| *n == attr)
    {
        return Some(*v);
    }
    (e.transforms && attr == "transform").then_some(Value::Translate)
}
