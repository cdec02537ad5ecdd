//! Practice: the `frames-3d` topic (frames in space: a point mapped from one frame to the other).

use serde_json::Value;

use super::Frames3d;
use crate::kinds::kind::Kind;
use super::derive::Framed;
use crate::kinds::kind::{KindTopic, Practised, Shown, TopicDef};
use crate::kinds::common::practice::*;
use crate::kinds::common::rng::Rng;
use crate::solution::Msg;

impl Practised for Frames3d {
    const TOPICS: &'static [KindTopic<Self>] = &[KindTopic {
        key: frames_3d_key,
        topic: TopicDef {
            name: "frames-3d",
            rank: 2,
            title: Msg::PracticeTopicFrames3d,
            subject: Msg::PracticeSubjectFrames3d,
            draw: frames_3d,
            shown: Shown::Point,
            answer: "point",
            multiple_choice: true,
            html_bytes: 45_000,
        },
    }];
}

/// What a student writes down for `frames-3d`.
fn frames_3d_key(r: &Framed) -> Value {
    r.points.first().map_or(Value::Null, |p| coords(&p.mapped))
}

pub(crate) fn frames_3d(r: &mut Rng) -> Draft {
    const ANGLES: &[i32] = &[30, 45, 60, 90, 90, -90, 180];
    const SHIFT: &[i32] = &[-3, -2, -1, 0, 1, 2, 3, 4, 5];
    const COORDS: &[i32] = &[-2, -1, 0, 1, 2, 3, 4, 6];
    let axis = r.pick(&["x", "y", "z"]);
    let angle = r.pick(ANGLES);
    let mut d = [r.pick(SHIFT), r.pick(SHIFT), r.pick(SHIFT)];
    if d == [0, 0, 0] {
        d = [5, 0, 0];
    }
    let rotate_first = r.chance(1, 2);
    let fixed = r.chance(1, 2);
    let inverse = r.chance(1, 2);
    let p = [r.pick(COORDS), r.pick(COORDS), r.pick(COORDS)];
    let ds: Vec<String> = d.iter().map(i32::to_string).collect();
    let ps: Vec<String> = p.iter().map(i32::to_string).collect();
    let rot_phrase = format!("a rotation by ${}$ about ${axis}$", deg_tex(angle));
    let tr_phrase = format!("a translation by ${}$", column_tex(&ds));
    let (m1, m2) = if rotate_first {
        (rot_phrase, tr_phrase)
    } else {
        (tr_phrase, rot_phrase)
    };
    let sense = if fixed {
        "both about the fixed axes of $\\lbrace 1 \\rbrace$"
    } else {
        "both about the moving axes of the frame being turned"
    };
    let (given, find) = if inverse { (1, 2) } else { (2, 1) };
    let mut statement = format!(
        "Frame $\\lbrace 2 \\rbrace$ is obtained from frame $\\lbrace 1 \\rbrace$ by {m1} followed by {m2}, {sense}. \
         A point has the coordinates ${{}}^{{{given}}}P = {}$ in frame $\\lbrace {given} \\rbrace$. \
         Find ${{}}^{{1}}T_{{2}}$",
        column_tex(&ps)
    );
    if inverse {
        statement.push_str(", its inverse ${}^{2}T_{1}$");
    }
    statement.push_str(&format!(
        " and the point's coordinates ${{}}^{{{find}}}P$ in frame $\\lbrace {find} \\rbrace$."
    ));
    let rot_toml = format!(
        "[[frame.motions]]\nrotate = \"{axis}\"\nangle = \"{}\"\n",
        deg(angle)
    );
    let tr_toml = format!("[[frame.motions]]\ntranslate = {}\n", toml_list(&ds));
    let (t1, t2) = if rotate_first {
        (rot_toml, tr_toml)
    } else {
        (tr_toml, rot_toml)
    };
    let body = format!(
        "[frame]\naxes = \"{}\"\n\n{t1}\n{t2}\n[[points]]\nname = \"P\"\ngiven-in = {given}\ncoords = {}\n",
        if fixed { "fixed" } else { "moving" },
        toml_list(&ps)
    );
    Draft {
        title: "Practice: mapping a point between two frames".into(),
        kind: <Frames3d as Kind>::NAME,
        statement,
        body,
    }
}
