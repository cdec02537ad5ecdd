//! The figure of a frames-3d problem: frames {1} and {2}, the vector between their origins,
//! and each point drawn where it is (on the shared drawing of [`crate::kinds::space`]).

use nalgebra::{Matrix4, Vector4};
use crate::algebra::expr::Expr;
use crate::algebra::symbol::Symbol;
use crate::kinematics::frames::Motion;
use crate::kinematics::rotation::Axes;
use crate::solution::Block;
use crate::solution::words::{Msg, Words};
use crate::verify::models;
use crate::solution::figure::{
    Label, Measure, P3, Scene, SpacePoint,
    Turn,
};
use crate::kinds::space::*;
use super::Frames3d;

/// Frames {1} and {2} of a frames-3d problem: both frames' axes, the vector between their
/// origins, and each point (and vector) drawn where it is, with its coordinates in each frame.
pub(crate) fn frames_block(p: &Frames3d) -> Block {
    let angles = angle_symbols(p.motions.iter().filter_map(|m| match m {
        Motion::Rotate(_, f) => Some(f),
        Motion::Translate(_) => None,
    }));
    let values = Values::new(stand_in_rule(&angles));
    let value = |s: &Symbol| values.get(s);
    let t = models::motions(p.axes, &p.motions, &value);
    let eval3 = |c: &[Expr; 3]| [c[0].eval(&value), c[1].eval(&value), c[2].eval(&value)];
    let mut scene = Scene::default();
    let one = Matrix4::identity();
    scene.frames.push(frame("1".into(), &one, true, false));
    scene.frames.push(frame("2".into(), &t, true, false));
    let (o1, o2) = (origin(&one), origin(&t));
    if dist(o1, o2) > TINY {
        scene.measures.push(Measure {
            from: o1,
            to: o2,
            label: Label::new("¹D", "2"),
            arrow: true,
        });
    }
    // Each rotation's sense: an arc about its axis (an axis of frame {1}, or of the frame
    // moved so far), from the axis after it, by its angle.
    let mut so_far: Matrix4<f64> = Matrix4::identity();
    for m in &p.motions {
        let one = models::motions(p.axes, std::slice::from_ref(m), &value);
        if let Motion::Rotate(axis, f) = m {
            let (at, about, start) = match p.axes {
                Axes::Fixed => ([0.0; 3], unit(*axis), unit(next(*axis))),
                Axes::Moving => (
                    origin(&so_far),
                    column(&so_far, axis_index(*axis)),
                    column(&so_far, axis_index(next(*axis))),
                ),
            };
            let own = angle_symbols(std::iter::once(f));
            scene.turns.push(Turn {
                at,
                axis: about,
                start,
                angle: f.eval(&value),
                label: angle_label(f, &own),
            });
        }
        so_far = match p.axes {
            Axes::Fixed => one * so_far,
            Axes::Moving => so_far * one,
        };
    }
    let inverse = t.try_inverse().unwrap_or(Matrix4::identity());
    let map = |m: &Matrix4<f64>, q: P3| {
        let v = m * Vector4::new(q[0], q[1], q[2], 1.0);
        [v[0], v[1], v[2]]
    };
    let mut notes = Vec::new();
    for item in p.points.iter().chain(&p.vectors) {
        let given = eval3(&item.coords);
        let (in1, in2) = if item.given_in == 1 {
            (given, map(&inverse, given))
        } else {
            (map(&t, given), given)
        };
        let from = if item.given_in == 1 { o1 } else { o2 };
        scene.measures.push(Measure {
            from,
            to: in1,
            label: Label::new("", ""),
            arrow: true,
        });
        scene.points.push(SpacePoint {
            at: in1,
            label: Label::new(item.name.clone(), ""),
        });
        notes.push(
            Words::new(Msg::SpacePointIn)
                .with("name", item.name.clone())
                .with("one", coords_text(in1))
                .with("two", coords_text(in2)),
        );
    }
    stand_in_figure(
        vec![scene],
        notes,
        values.list(),
        &angles,
        Words::new(Msg::SpaceFramesAlt),
    )
}
