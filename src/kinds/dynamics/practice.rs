//! Practice: the `dynamics-2r` topic (the equations of motion of a planar 2R arm with point
//! masses, Craig's example 6.60, its lengths and masses drawn).

use serde_json::{Value, json};

use super::Dynamics;
use crate::kinds::common::practice::*;
use crate::kinds::common::rng::Rng;
use crate::kinds::kind::Kind;
use super::derive::DynamicsResult;
use crate::kinds::kind::{KindTopic, Practised, Shown, TopicDef};
use crate::solution::Msg;

impl Practised for Dynamics {
    const TOPICS: &'static [KindTopic<Self>] = &[KindTopic {
        key: torque_key,
        topic: TopicDef {
            name: "dynamics-2r",
            rank: 10,
            title: Msg::PracticeTopicDynamics2r,
            subject: Msg::PracticeSubjectDynamics2r,
            draw: dynamics_2r,
            shown: Shown::Matrix,
            answer: "torque",
            multiple_choice: true,
            html_bytes: 110_000,
        },
    }];
}

/// The masses of the arms' questions, in kg.
const MASSES: &[&str] = &["1", "2", "3", "0.5"];

/// What a student writes down for `dynamics-2r`: the joint torques, as a column.
fn torque_key(r: &DynamicsResult) -> Value {
    Value::Array(r.torque.iter().map(|t| json!([t])).collect())
}

pub(crate) fn dynamics_2r(r: &mut Rng) -> Draft {
    let l1 = r.pick(LENGTHS);
    let l2 = r.pick(LENGTHS);
    let m1 = r.pick(MASSES);
    let m2 = r.pick(MASSES);
    let statement = format!(
        "A planar 2R arm moves in a vertical plane, gravity $g$ acting along $-y_0$. Its links have \
         lengths $l_1 = {}$ m and $l_2 = {}$ m, and each link's mass is a point mass at its distal end, \
         $m_1 = {}$ kg and $m_2 = {}$ kg. Find the joint torques $\\tau_1$, $\\tau_2$ as functions of \
         $\\theta$, $\\dot\\theta$ and $\\ddot\\theta$ (Euler–Lagrange: $\\tau = M(\\theta)\\ddot\\theta \
         + C(\\theta, \\dot\\theta)\\dot\\theta + G(\\theta)$).",
        tex(l1),
        tex(l2),
        tex(m1),
        tex(m2)
    );
    let link = |a: &str, m: &str, t: &str| {
        format!(
            "\n[[robot.links]]\njoint = \"revolute\"\na = {}\nalpha = \"0\"\nd = \"0\"\ntheta = \"{t}\"\nmass = {}\ncom = [\"0\", \"0\", \"0\"]\ninertia = [\"0\", \"0\", \"0\"]\n",
            toml_str(a),
            toml_str(m)
        )
    };
    let body = format!(
        "[robot]\nname = \"planar 2R arm\"\nconvention = \"standard\"\n{}{}\n[gravity]\nvector = [\"0\", \"-g\", \"0\"]\n",
        link(l1, m1, "theta1"),
        link(l2, m2, "theta2")
    );
    Draft {
        title: "Practice: the equations of motion of a 2R arm".into(),
        kind: <Dynamics as Kind>::NAME,
        statement,
        body,
    }
}
