//! The input of a frames-3d problem: the frame's motions, the points and the vectors, checked
//! and loaded (the schema is in the kind's module).

use serde::Deserialize;
use toml::Spanned;

use crate::algebra::expr::Expr;
use crate::kinematics::frames::Motion;
use crate::kinematics::rotation::Axes;
use crate::problem::coords::{Entries, MAX_POINTS, MAX_STEPS, label, only, vector};
use crate::problem::diag::{Diagnostic, Source};
use crate::kinds::common::axes::{axes_field, axis_field};
use crate::problem::{angle_field, value_field};

type Coords = Spanned<Vec<Spanned<String>>>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Input {
    frame: FrameRow,
    #[serde(default)]
    points: Vec<PointRow>,
    #[serde(default)]
    vectors: Vec<PointRow>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct FrameRow {
    axes: Option<Spanned<String>>,
    derive_rotation: Option<Spanned<bool>>,
    motions: Spanned<Vec<Spanned<MotionRow>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct MotionRow {
    translate: Option<Coords>,
    rotate: Option<Spanned<String>>,
    angle: Option<Spanned<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct PointRow {
    name: Option<Spanned<String>>,
    given_in: Spanned<i64>,
    coords: Coords,
    notes: Option<Coords>,
    notes_w: Option<Spanned<String>>,
}

/// A point or vector to map, with what the notes say of it.
#[derive(Clone, Debug)]
pub(crate) struct Item {
    pub(crate) name: String,
    /// The frame the coordinates are given in: 1 or 2.
    pub(crate) given_in: u8,
    pub(crate) coords: [Expr; 3],
    /// The notes' answer (the coordinates in the other frame), to check.
    pub(crate) notes: Option<[Expr; 3]>,
    /// The homogeneous coordinate the notes write for the given point.
    pub(crate) notes_w: Option<Expr>,
}

/// A loaded frames-3d problem.
#[derive(Clone, Debug)]
pub struct Frames3d {
    pub(crate) axes: Axes,
    pub(crate) motions: Vec<Motion>,
    pub(crate) derive_rotation: bool,
    pub(crate) points: Vec<Item>,
    pub(crate) vectors: Vec<Item>,
}

pub(crate) fn load(f: Input, src: &Source) -> Result<Frames3d, Diagnostic> {
    let rows = f.frame.motions.get_ref();
    if rows.is_empty() || rows.len() > MAX_STEPS {
        return Err(src
            .error(
                f.frame.motions.span(),
                format!("the frame lists {} motions", rows.len()),
            )
            .field("frame.motions")
            .expected(format!("1 to {MAX_STEPS} [[frame.motions]] tables")));
    }
    let axes = match &f.frame.axes {
        Some(a) => axes_field(src, a, "frame.axes")?,
        None if rows.len() == 1 => Axes::Fixed,
        None => {
            return Err(src
                .error(f.frame.motions.span(), "two or more motions need `axes`")
                .field("frame.axes")
                .expected("axes = \"fixed\" (each motion about the axes of {1}) or \"moving\" (about the axes of the moved frame)")
                .hint("the order of the product depends on it"));
        }
    };
    let mut motions = Vec::with_capacity(rows.len());
    for (i, row) in rows.iter().enumerate() {
        let r = row.get_ref();
        let path = |k: &str| format!("frame.motions[{}].{k}", i + 1);
        motions.push(match (&r.translate, &r.rotate) {
            (Some(t), None) => {
                only(
                    src,
                    "a translation",
                    "translate",
                    [("angle", r.angle.as_ref().map(|a| a.span()))],
                    &path,
                )?;
                let what = Entries::coords("a translation", "dx, dy, dz");
                Motion::Translate(vector::<3>(src, t, &path("translate"), what)?)
            }
            (None, Some(a)) => {
                let axis = axis_field(src, a, &path("rotate"))?;
                let Some(angle) = &r.angle else {
                    return Err(src
                        .error(row.span(), "a rotation needs its angle")
                        .field(path("angle"))
                        .expected("angle = \"30deg\", \"pi/2\" or a symbol"));
                };
                Motion::Rotate(axis, angle_field(src, angle, &path("angle"))?)
            }
            _ => {
                return Err(src
                    .error(row.span(), "a motion is a translation or a rotation")
                    .field(format!("frame.motions[{}]", i + 1))
                    .expected("translate = [\"dx\", \"dy\", \"dz\"], or rotate = \"x\" with angle = \"…\"")
                    .hint("write one motion a [[frame.motions]] table"));
            }
        });
    }
    let derive_rotation = match &f.frame.derive_rotation {
        Some(d) if *d.get_ref() => {
            let turns = motions
                .iter()
                .filter(|m| matches!(m, Motion::Rotate(..)))
                .count();
            if turns > 1 {
                return Err(src
                    .error(d.span(), format!("the derivation from dot products is for one principal rotation, and this frame has {turns}"))
                    .field("frame.derive-rotation")
                    .expected("a frame with at most one rotation")
                    .hint("for a sequence of rotations see the rotation-sequence kind"));
            }
            true
        }
        _ => false,
    };
    let mut items = [Vec::new(), Vec::new()];
    for (k, (list, what)) in [(&f.points, "points"), (&f.vectors, "vectors")]
        .into_iter()
        .enumerate()
    {
        if list.len() > MAX_POINTS {
            return Err(Diagnostic::file(
                src.file,
                format!("the problem lists {} {what}", list.len()),
            )
            .field(what)
            .expected(format!("at most {MAX_POINTS} {what}")));
        }
        for (i, p) in list.iter().enumerate() {
            items[k].push(load_item(src, p, &format!("{what}[{}]", i + 1), i, k == 1)?);
        }
    }
    let [points, vectors] = items;
    Ok(Frames3d {
        axes,
        motions,
        derive_rotation,
        points,
        vectors,
    })
}

fn load_item(
    src: &Source,
    p: &PointRow,
    path: &str,
    i: usize,
    vector_kind: bool,
) -> Result<Item, Diagnostic> {
    let given_in = match *p.given_in.get_ref() {
        1 => 1,
        2 => 2,
        other => {
            return Err(src
                .error(p.given_in.span(), format!("there is no frame {{{other}}}"))
                .field(format!("{path}.given-in"))
                .expected("1 or 2: the frame the coordinates are given in"));
        }
    };
    // The notes' answers are checked for points; a vector's are not, so they are refused
    // rather than silently ignored.
    if vector_kind {
        let spans = [
            p.notes.as_ref().map(|n| (n.span(), "notes")),
            p.notes_w.as_ref().map(|w| (w.span(), "notes-w")),
        ];
        if let Some((span, key)) = spans.into_iter().flatten().next() {
            return Err(src
                .error(
                    span,
                    format!("`{key}` is checked for points only, not for vectors"),
                )
                .field(format!("{path}.{key}"))
                .expected("a [[vectors]] entry with name, given-in and coords only")
                .hint("give the notes' answer for the same coordinates as a [[points]] entry"));
        }
    }
    let name = match &p.name {
        Some(n) => label(
            src,
            n,
            &format!("{path}.name"),
            if vector_kind {
                "vector name"
            } else {
                "point name"
            },
        )?,
        None if vector_kind => format!("v{}", i + 1),
        None => format!("P{}", i + 1),
    };
    Ok(Item {
        name,
        given_in,
        coords: vector::<3>(
            src,
            &p.coords,
            &format!("{path}.coords"),
            if vector_kind {
                Entries::coords("a vector", "x, y, z")
            } else {
                Entries::coords("a point", "x, y, z")
            },
        )?,
        notes: p
            .notes
            .as_ref()
            .map(|n| {
                vector::<3>(
                    src,
                    n,
                    &format!("{path}.notes"),
                    Entries::coords("a point", "x, y, z"),
                )
            })
            .transpose()?,
        notes_w: p
            .notes_w
            .as_ref()
            .map(|w| value_field(src, w, &format!("{path}.notes-w")))
            .transpose()?,
    })
}
