//! The figures in space of the 3D kinds, as page-model data: a DH chain at its home position
//! (dh-forward, jacobian), two frames and the points between them (frames-3d), and the frame
//! after each rotation of a sequence (rotation-sequence). Every origin and axis comes from the
//! floating-point models the verifier checks the exact results against
//! ([`numeric_link`](crate::kinematics::dh_float::numeric_link), [`models`]), evaluated at
//! the values the figure records.
//!
//! Symbols need numbers to be drawn. The rule: a revolute joint variable is 0 (the home
//! position); a prismatic joint variable is drawn extended to ¾ of the chain's length scale, so
//! that the length it measures can be seen; every other symbolic length is the chain's length
//! scale (the largest numeric length of the chain, else 1); a symbolic angle is 30°. The
//! figure's alt text and its note say so when a stand-in is used.

use std::cell::RefCell;
use std::collections::BTreeMap;

use nalgebra::{Matrix3, Matrix4};

use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::{Chain, Convention, Ends, Joint};
use crate::kinematics::dh_float::{numeric_frame, numeric_link};
use crate::kinematics::rotation::{Axes, Axis, Sequence};
pub(crate) use crate::print::numbers::figure as number;
pub(crate) use crate::print::numbers::figure_at as number_at;
use crate::solution::Block;
use crate::solution::figure::{
    Figure, JointShape, Label, Measure, P3, Scene, SpaceFigure, SpaceFrame, SpaceJoint, Turn,
};
use crate::solution::words::{Msg, Words};
use crate::verify::models;

/// The stand-in of a symbolic angle, in degrees.
pub(crate) const STAND_IN_DEG: f64 = 30.0;
/// Lengths shorter than this (relative to the scale) are not drawn or marked.
pub(crate) const TINY: f64 = 1e-9;

/// The values the symbols of a figure are drawn at, recorded as they are asked for.
pub(crate) struct Values<F: Fn(&Symbol) -> f64> {
    rule: F,
    used: RefCell<BTreeMap<String, f64>>,
}

impl<F: Fn(&Symbol) -> f64> Values<F> {
    pub(crate) fn new(rule: F) -> Self {
        Values {
            rule,
            used: RefCell::new(BTreeMap::new()),
        }
    }
    pub(crate) fn get(&self, s: &Symbol) -> f64 {
        let v = (self.rule)(s);
        self.used.borrow_mut().insert(s.name().to_string(), v);
        v
    }
    pub(crate) fn list(&self) -> Vec<(String, f64)> {
        self.used
            .borrow()
            .iter()
            .map(|(k, v)| (k.clone(), *v))
            .collect()
    }
}

pub(crate) fn origin(t: &Matrix4<f64>) -> P3 {
    [t[(0, 3)], t[(1, 3)], t[(2, 3)]]
}

pub(crate) fn column(t: &Matrix4<f64>, j: usize) -> P3 {
    [t[(0, j)], t[(1, j)], t[(2, j)]]
}

pub(crate) fn add(p: P3, q: P3, k: f64) -> P3 {
    [p[0] + k * q[0], p[1] + k * q[1], p[2] + k * q[2]]
}

pub(crate) fn dist(p: P3, q: P3) -> f64 {
    ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
}

pub(crate) fn frame(name: String, t: &Matrix4<f64>, show_y: bool, faded: bool) -> SpaceFrame {
    SpaceFrame {
        name,
        origin: origin(t),
        axes: [column(t, 0), column(t, 1), column(t, 2)],
        letters: ["x", "y", "z"],
        show_y,
        faded,
    }
}

/// The values a figure is drawn at, written out (`L11 = 1, d3 = 0.75`, `θ = 30°`), but for
/// those in `skip` (the home position's zero angles, said in the alt text).
pub(crate) fn values_text(values: &[(String, f64)], angles: &[String], skip: &[String]) -> String {
    values
        .iter()
        .filter(|(k, _)| !skip.contains(k))
        .map(|(k, v)| {
            let k = symbol_label(k).plain();
            if angles.contains(&k) || angles.iter().any(|a| symbol_label(a).plain() == k) {
                format!("{k} = {}°", number(v.to_degrees()))
            } else {
                format!("{k} = {}", number(*v))
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// The largest numeric length of a chain (its a and d that hold no symbol), else 1.
pub(crate) fn length_scale(chain: &Chain) -> f64 {
    let numeric = |e: &Expr| e.symbols().is_empty().then(|| e.eval(&|_| 0.0).abs());
    let s = chain
        .links
        .iter()
        .flat_map(|l| [numeric(&l.a), numeric(&l.d)])
        .flatten()
        .fold(0.0, f64::max);
    if s > 0.0 && s.is_finite() { s } else { 1.0 }
}

/// A chain drawn at its home position, with the values its symbols are drawn at and whether
/// any of them is a stand-in.
pub(crate) struct ChainDrawing {
    pub(crate) figure: SpaceFigure,
    /// The stand-in values, written out.
    pub(crate) text: String,
    pub(crate) stand_in: bool,
}

/// The chain at its home position: frame {0} … {n}, each link from origin to origin (through
/// the common normal's foot where it has both a and d), each joint on its axis, and each
/// non-zero a_i and d_i beside the segment it measures.
///
/// With base and tool frames: the world frame {W} (faded) and the base frame {0} it carries,
/// the chain, and the tool frame {t} after {n}, each end joined to its frame by a segment (a
/// symbolic angle of a frame at 30°, any other symbol at the length scale).
pub(crate) fn chain(chain: &Chain, ends: &Ends) -> ChainDrawing {
    chain_at(chain, ends, &BTreeMap::new())
}

/// The chain as [`chain`] draws it, with the joint variables named in `at` at those values
/// (radians, or lengths for prismatic joints) instead of the home position.
pub(crate) fn chain_at(chain: &Chain, ends: &Ends, at: &BTreeMap<String, f64>) -> ChainDrawing {
    let scale = length_scale(chain);
    let (_, end_angles) = ends.symbols();
    let joints: BTreeMap<String, Joint> = chain
        .links
        .iter()
        .filter_map(|l| l.variable.as_ref().map(|v| (v.name().to_string(), l.joint)))
        .collect();
    let values = Values::new(|s: &Symbol| match joints.get(s.name()) {
        Some(_) if at.contains_key(s.name()) => at[s.name()],
        Some(Joint::Prismatic) => 0.75 * scale,
        Some(_) => 0.0,
        None if end_angles.contains(s) => STAND_IN_DEG.to_radians(),
        None => scale,
    });
    let value = |s: &Symbol| values.get(s);
    let mut scene = Scene::default();
    let mut t = Matrix4::identity();
    if let Some(b) = &ends.base {
        scene.frames.push(frame("W".into(), &t, false, true));
        t = numeric_frame(b, &value);
        if dist(origin(&t), [0.0; 3]) > TINY * scale {
            scene.links.push(vec![[0.0; 3], origin(&t)]);
        }
    }
    scene.frames.push(frame("0".into(), &t, false, false));
    for (k, l) in chain.links.iter().enumerate() {
        let i = (k + 1).to_string();
        let (a, d) = (l.a.eval(&value), l.d.eval(&value));
        let before = t;
        let step = numeric_link(l, chain.convention, &value);
        t = before * step;
        let (o0, o1) = (origin(&before), origin(&t));
        let (foot, axis_at, axis, a_seg, d_seg) = match chain.convention {
            // Rz(θ) Tz(d) Tx(a) Rx(α): d along z_{i−1}, then a along x_i.
            Convention::Standard => {
                let foot = add(o0, column(&before, 2), d);
                (foot, o0, column(&before, 2), (foot, o1), (o0, foot))
            }
            // Rx(α) Tx(a) Rz(θ) Tz(d): a along x_{i−1}, then d along z_i.
            Convention::Modified => {
                let foot = add(o0, column(&before, 0), a);
                (foot, o1, column(&t, 2), (o0, foot), (foot, o1))
            }
        };
        let mut line = vec![o0];
        for p in [foot, o1] {
            if dist(p, *line.last().unwrap_or(&o0)) > TINY * scale {
                line.push(p);
            }
        }
        if line.len() > 1 {
            scene.links.push(line);
        }
        let shape = match l.joint {
            Joint::Revolute => Some(JointShape::Revolute),
            Joint::Prismatic => Some(JointShape::Prismatic),
            Joint::Fixed => None,
        };
        if let Some(shape) = shape {
            scene.joints.push(SpaceJoint {
                at: axis_at,
                axis,
                shape,
            });
        }
        // A length is named as the table gives it (a symbol), else by its place in the
        // convention (a_i, d_i; Craig's a_{i−1}) with its value.
        let a_index = match chain.convention {
            Convention::Standard => k + 1,
            Convention::Modified => k,
        };
        for (len, seg, letter, expr, index) in
            [(d, d_seg, "d", &l.d, k + 1), (a, a_seg, "a", &l.a, a_index)]
        {
            if len.abs() > TINY * scale {
                let label = match expr {
                    Expr::Param(sym) => symbol_label(sym.name()),
                    _ => Label::new(letter, index.to_string())
                        .with_tail(format!(" = {}", number_at(len, 4))),
                };
                scene.measures.push(Measure {
                    from: seg.0,
                    to: seg.1,
                    label,
                    arrow: false,
                });
            }
        }
        scene.frames.push(frame(i, &t, false, false));
    }
    if let Some(f) = &ends.tool {
        let end = t * numeric_frame(f, &value);
        if dist(origin(&end), origin(&t)) > TINY * scale {
            scene.links.push(vec![origin(&t), origin(&end)]);
        }
        scene.frames.push(frame("t".into(), &end, false, false));
    }
    let list = values.list();
    // The joints at home (zero) and those given in `at` are said by the caller, not stand-ins.
    let home: Vec<String> = list
        .iter()
        .filter(|(k, v)| joints.contains_key(k) && (*v == 0.0 || at.contains_key(k)))
        .map(|(k, _)| k.clone())
        .collect();
    let stand_in = list.len() > home.len();
    let text = values_text(&list, &[], &home);
    let mut notes = Vec::new();
    if stand_in {
        notes.push(Words::new(Msg::SpaceStandIn).with("values", text.clone()));
    }
    ChainDrawing {
        text,
        figure: SpaceFigure {
            title: String::new(),
            scenes: vec![scene],
            notes,
            values: list,
        },
        stand_in,
    }
}

/// The figure block of a chain's page: the chain at its home position, its alt text naming
/// the robot and saying when lengths are drawn to a stand-in scale.
pub(crate) fn chain_block(c: &Chain, ends: &Ends, robot: Option<&str>) -> Block {
    let drawn = chain(c, ends);
    let mut figure = drawn.figure;
    figure.title = robot.unwrap_or_default().to_string();
    let robot = match robot {
        Some(r) => Words::new(Msg::SpaceChainAlt).with("robot", r),
        None => Words::new(Msg::SpaceChainAlt).with_words("robot", Words::new(Msg::RobotUnnamed)),
    };
    let robot = match &ends.base {
        Some(_) => Words::new(Msg::SpaceChainBaseAlt).with_words("alt", robot),
        None => robot,
    };
    let robot = match &ends.tool {
        Some(_) => Words::new(Msg::SpaceChainToolAlt).with_words("alt", robot),
        None => robot,
    };
    Block::Figure {
        name: "3d".into(),
        figure: Figure::Space(figure),
        alt: with_stand_ins(robot, drawn.stand_in, drawn.text),
    }
}

/// The symbols of the angles of some angle forms, recorded by evaluating them.
pub(crate) fn angle_symbols<'a>(forms: impl Iterator<Item = &'a AngleForm>) -> Vec<String> {
    let seen = Values::new(|_: &Symbol| 0.0);
    for f in forms {
        f.eval(&|s| seen.get(s));
    }
    seen.list().into_iter().map(|(k, _)| k).collect()
}

/// The stand-in rule of the frames and rotations: a symbolic angle is 30°, any other symbol 1.
pub(crate) fn stand_in_rule(angles: &[String]) -> impl Fn(&Symbol) -> f64 + '_ {
    move |s: &Symbol| {
        if angles.iter().any(|a| a == s.name()) {
            STAND_IN_DEG.to_radians()
        } else {
            1.0
        }
    }
}

pub(crate) fn coords_text(p: P3) -> String {
    format!("({}, {}, {})", number(p[0]), number(p[1]), number(p[2]))
}

/// The figure block of the frames and rotations, with the values its symbols were drawn at:
/// where a symbol is drawn at a stand-in value, a note under the figure and the alt text give
/// every such value.
pub(crate) fn stand_in_figure(
    scenes: Vec<Scene>,
    mut notes: Vec<Words>,
    list: Vec<(String, f64)>,
    angles: &[String],
    alt: Words,
) -> Block {
    let stand_in = !list.is_empty();
    let text = values_text(&list, angles, &[]);
    if stand_in {
        notes.push(Words::new(Msg::SpaceStandIn).with("values", text.clone()));
    }
    Block::Figure {
        name: "3d".into(),
        figure: Figure::Space(SpaceFigure {
            title: String::new(),
            scenes,
            notes,
            values: list,
        }),
        alt: with_stand_ins(alt, stand_in, text),
    }
}

/// An alt text, with the stand-in values said after it where there are any.
pub(crate) fn with_stand_ins(alt: Words, stand_in: bool, values: String) -> Words {
    if stand_in {
        Words::new(Msg::SpaceAltStandIn)
            .with_words("alt", alt)
            .with("values", values)
    } else {
        alt
    }
}

pub(crate) fn unit(axis: Axis) -> P3 {
    match axis {
        Axis::X => [1.0, 0.0, 0.0],
        Axis::Y => [0.0, 1.0, 0.0],
        Axis::Z => [0.0, 0.0, 1.0],
    }
}

pub(crate) fn axis_index(axis: Axis) -> usize {
    match axis {
        Axis::X => 0,
        Axis::Y => 1,
        Axis::Z => 2,
    }
}

pub(crate) fn next(axis: Axis) -> Axis {
    match axis {
        Axis::X => Axis::Y,
        Axis::Y => Axis::Z,
        Axis::Z => Axis::X,
    }
}

pub(crate) fn times(r: &Matrix3<f64>, v: P3) -> P3 {
    let w = r * nalgebra::Vector3::new(v[0], v[1], v[2]);
    [w[0], w[1], w[2]]
}

pub(crate) fn lift(r: &Matrix3<f64>) -> Matrix4<f64> {
    r.to_homogeneous()
}

/// A symbol's name as math text: `theta1` is θ with subscript 1.
pub(crate) fn symbol_label(name: &str) -> Label {
    const GREEK: [(&str, &str); 8] = [
        ("theta", "θ"),
        ("alpha", "α"),
        ("beta", "β"),
        ("gamma", "γ"),
        ("phi", "φ"),
        ("psi", "ψ"),
        ("omega", "ω"),
        ("delta", "δ"),
    ];
    let (base, rest) = GREEK
        .iter()
        .find_map(|(w, g)| name.strip_prefix(w).map(|r| (g.to_string(), r)))
        .unwrap_or_else(|| {
            let split = name
                .find(|c: char| c.is_ascii_digit())
                .unwrap_or(name.len());
            (name[..split].to_string(), &name[split..])
        });
    Label::new(base, rest)
}

/// A label inside other text: its subscript in subscript digits (`θ₁`).
pub(crate) fn inline(label: &Label) -> String {
    let sub: String = label
        .sub
        .chars()
        .map(|c| match c.to_digit(10) {
            Some(d) => char::from_u32(0x2080 + d).unwrap_or(c),
            None => c,
        })
        .collect();
    format!("{}{sub}{}", label.base, label.tail)
}

/// An angle as math text: `30°`, or its symbol (`θ₁`) when it has one.
pub(crate) fn angle_label(f: &AngleForm, angles: &[String]) -> Label {
    match angles {
        [one] if f.eval(&|_| 0.0) == 0.0 => symbol_label(one),
        _ => Label::new(format!("{}°", number(f.eval(&|_| 0.0).to_degrees())), ""),
    }
}

/// The frame after each rotation of a sequence, side by side: the frame before (lighter),
/// the axis of the rotation (dashed) and an arc arrow for the sense of its angle.
pub(crate) fn rotations_block(seq: &Sequence) -> Block {
    let angles = angle_symbols(seq.rotations.iter().map(|(_, f)| f));
    let values = Values::new(stand_in_rule(&angles));
    let value = |s: &Symbol| values.get(s);
    // The frame after k rotations is primed k times (x, x′, x″, x‴), as textbooks write
    // successive frames, so that its names do not clash with the page's {1} and {2}.
    let primed = |k: usize| match k {
        0..=3 => ["", "′", "″", "‴"][k].to_string(),
        _ => format!("({k})"),
    };
    let mut r = Matrix3::identity();
    let mut scenes = vec![Scene {
        frames: vec![frame(primed(0), &Matrix4::identity(), true, false)],
        ..Scene::default()
    }];
    for (k, (axis, f)) in seq.rotations.iter().enumerate() {
        let theta = f.eval(&value);
        let m = models::rotation(*axis, theta);
        let before = r;
        r = match seq.axes {
            Axes::Fixed => m * r,
            Axes::Moving => r * m,
        };
        let (about, start) = match seq.axes {
            Axes::Fixed => (unit(*axis), unit(next(*axis))),
            Axes::Moving => (
                times(&before, unit(*axis)),
                times(&before, unit(next(*axis))),
            ),
        };
        let own = angle_symbols(std::iter::once(f));
        let label = angle_label(f, &own);
        scenes.push(Scene {
            caption: Some(Label::new("R", axis.name()).with_tail(format!("({})", inline(&label)))),
            frames: vec![
                frame(primed(k), &lift(&before), true, true),
                frame(primed(k + 1), &lift(&r), true, false),
            ],
            turns: vec![Turn {
                at: [0.0; 3],
                axis: about,
                start,
                angle: theta,
                label,
            }],
            axis_lines: vec![([0.0; 3], about)],
            ..Scene::default()
        });
    }
    let alt = Words::new(match seq.axes {
        Axes::Fixed => Msg::SpaceRotationsFixedAlt,
        Axes::Moving => Msg::SpaceRotationsMovingAlt,
    });
    stand_in_figure(scenes, Vec::new(), values.list(), &angles, alt)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_and_symbols_as_text() {
        assert_eq!(number(0.5), "0.5");
        assert_eq!(number(-0.0001), "0");
        assert_eq!(number(-2.0), "−2");
        assert_eq!(number(0.4318), "0.432");
        assert_eq!(number_at(0.4318, 4), "0.4318");
        assert_eq!(number_at(0.0203, 4), "0.0203");
        assert_eq!(symbol_label("theta1").plain(), "θ1");
        assert_eq!(symbol_label("L11").plain(), "L11");
        assert_eq!(symbol_label("L11").sub, "11");
        assert_eq!(inline(&symbol_label("theta12")), "θ₁₂");
    }
}
