//! Practice: the `jacobian-2r` topic (the Jacobian of the 2R arm and its singularity).

use serde_json::{Value, json};

use super::Jacobian;
use crate::kinds::kind::Kind;
use crate::kinds::kind::{Practised, Results, Shown, TopicDef};
use crate::kinds::common::practice::*;
use crate::kinds::common::rng::Rng;
use crate::solution::Msg;

impl Practised for Jacobian {
    const TOPICS: &'static [TopicDef] = &[
        TopicDef {
            name: "jacobian-2r",
            rank: 9,
            title: Msg::PracticeTopicJacobian2r,
            subject: Msg::PracticeSubjectJacobian2r,
            draw: jacobian_2r,
            key: jacobian_2r_key,
            shown: Shown::WithDeterminant {
                matrix: "jacobian",
                symbol: "J",
            },
            answer: "matrix",
            multiple_choice: true,
            html_bytes: 45_000,
        },
    ];
}

/// What a student writes down for `jacobian-2r`.
fn jacobian_2r_key(results: &Results) -> Value {
    json!({
        "jacobian": at(results, "jacobian"),
        "determinant": at(results, "determinant"),
    })
}

pub(crate) fn jacobian_2r(r: &mut Rng) -> Draft {
    let l1 = r.pick(LENGTHS);
    let l2 = r.pick(LENGTHS);
    let statement = format!(
        "A planar 2R arm has $L_1 = {}$ m and $L_2 = {}$ m. Find its Jacobian $J(\\theta_1, \\theta_2)$, \
         the determinant of its planar part (the rows $v_x$, $v_y$) and the configurations where the \
         arm is singular.",
        tex(l1),
        tex(l2)
    );
    let link = |a: &str, t: &str| {
        format!(
            "\n[[robot.links]]\njoint = \"revolute\"\na = {}\nalpha = \"0\"\nd = \"0\"\ntheta = \"{t}\"\n",
            toml_str(a)
        )
    };
    let body = format!(
        "[robot]\nname = \"planar RR arm\"\nconvention = \"standard\"\n{}{}",
        link(l1, "theta1"),
        link(l2, "theta2")
    );
    Draft {
        title: "Practice: the Jacobian of a 2R arm".into(),
        kind: <Jacobian as Kind>::NAME,
        statement,
        body,
    }
}
