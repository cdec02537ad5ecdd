//! Practice: the `trajectory-cubic` topic (the coefficients of a cubic from rest to rest, its
//! angles drawn in degrees and the file giving them in radians, as multiples of π).

use serde_json::Value;

use super::Trajectory;
use crate::kinds::common::practice::*;
use crate::kinds::common::rng::Rng;
use crate::kinds::kind::Kind;
use super::derive::TrajectoryResult;
use crate::kinds::kind::{KindTopic, Practised, Shown, TopicDef};
use crate::solution::Msg;

impl Practised for Trajectory {
    const TOPICS: &'static [KindTopic<Self>] = &[KindTopic {
        key: coefficients_key,
        topic: TopicDef {
            name: "trajectory-cubic",
            rank: 13,
            title: Msg::PracticeTopicTrajectoryCubic,
            subject: Msg::PracticeSubjectTrajectoryCubic,
            draw: trajectory_cubic,
            shown: Shown::Point,
            answer: "coefficients",
            multiple_choice: true,
            html_bytes: 30_000,
        },
    }];
}

/// The start angles, in degrees.
const STARTS: &[i32] = &[0, 15, 30, 45, -30];
/// The end angles, in degrees (each differs from every start).
const ENDS: &[i32] = &[60, 75, 90, 120, 135];
/// The durations, in seconds.
const DURATIONS: &[&str] = &["1", "2", "3", "4"];

/// What a student writes down for `trajectory-cubic`: a0, a1, a2, a3.
fn coefficients_key(r: &TrajectoryResult) -> Value {
    printed(&r.coefficients)
}

pub(crate) fn trajectory_cubic(r: &mut Rng) -> Draft {
    let q0 = r.pick(STARTS);
    let qf = r.pick(ENDS);
    let tf = r.pick(DURATIONS);
    let rad = |d: i32| exact(&format!("{d}*pi/180"));
    let statement = format!(
        "Joint 1 of an arm moves from $\\theta_1 = {}$ to ${}$ in $t_f = {}$ s on a cubic \
         polynomial, starting and ending at rest. Find the coefficients of \
         $\\theta_1(t) = a_0 + a_1 t + a_2 t^2 + a_3 t^3$ in radians: $a_0$ in rad, $a_1$ in \
         rad/s, $a_2$ in rad/s$^2$, $a_3$ in rad/s$^3$.",
        deg_tex(q0),
        deg_tex(qf),
        tex(tf)
    );
    let body = format!(
        "profile = \"cubic\"\njoint = \"theta1\"\nq0 = {}\nqf = {}\ntf = {}\nv0 = \"0\"\nvf = \"0\"\n",
        toml_str(&rad(q0)),
        toml_str(&rad(qf)),
        toml_str(tf)
    );
    Draft {
        title: "Practice: a cubic from rest to rest".into(),
        kind: <Trajectory as Kind>::NAME,
        statement,
        body,
    }
}
