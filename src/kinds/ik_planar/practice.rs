//! Practice: the `ik-2r` topic (inverse kinematics of the 2R arm).

use serde_json::Value;

use super::IkPlanar;
use crate::kinds::kind::Kind;
use super::derive::PlanarResult;
use crate::kinds::kind::{KindTopic, Practised, Shown, TopicDef};
use crate::kinds::common::practice::*;
use crate::kinds::common::rng::Rng;
use crate::solution::Msg;

impl Practised for IkPlanar {
    const TOPICS: &'static [KindTopic<Self>] = &[KindTopic {
        key: ik_2r_key,
        topic: TopicDef {
            name: "ik-2r",
            rank: 6,
            title: Msg::PracticeTopicIk2r,
            subject: Msg::PracticeSubjectIk2r,
            draw: ik_2r,
            shown: Shown::Joints,
            answer: "angles",
            multiple_choice: false,
            html_bytes: 47_000,
        },
    }];
}

/// What a student writes down for `ik-2r`.
fn ik_2r_key(r: &PlanarResult) -> Value {
    printed(&r.reach.solutions)
}

pub(crate) fn ik_2r(r: &mut Rng) -> Draft {
    let l1 = r.pick(&[1, 2, 3]);
    let mut l2 = r.pick(&[1, 2]);
    if l2 == l1 && l1 > 1 {
        l2 = 1;
    }
    let t1 = r.pick(&[0, 30, 60, 90]);
    let t2 = r.pick(&[-120, -90, -60, -30, 30, 60, 90, 120]);
    // The target is where the arm is at (t1, t2): reachable, with clean numbers.
    let x = exact(&format!(
        "{l1}*cos({}) + {l2}*cos({})",
        deg(t1),
        deg(t1 + t2)
    ));
    let y = exact(&format!(
        "{l1}*sin({}) + {l2}*sin({})",
        deg(t1),
        deg(t1 + t2)
    ));
    let statement = format!(
        "A planar 2R arm with $L_1 = {l1}$ m and $L_2 = {l2}$ m must put its end point at \
         $x = {}$, $y = {}$. Find the joint angles $\\theta_1$, $\\theta_2$ of both solutions \
         (elbow up and elbow down).",
        tex(&x),
        tex(&y)
    );
    let body = format!(
        "[arm]\nlinks = [\"{l1}\", \"{l2}\"]\n\n[target]\nx = {}\ny = {}\n",
        toml_str(&x),
        toml_str(&y)
    );
    Draft {
        title: "Practice: inverse kinematics of a 2R arm".into(),
        kind: <IkPlanar as Kind>::NAME,
        statement,
        body,
    }
}
