//! Practice: the `jacobian-2r` topic (the Jacobian of the 2R arm and its singularity) and the
//! `statics-2r` topic (the joint torques τ = Jᵀ F that hold a force and a moment at the tool of
//! a 2R arm in a drawn configuration).

use serde_json::{Value, json};

use super::Jacobian;
use crate::kinds::kind::Kind;
use super::derive::JacobianResult;
use crate::kinds::kind::{KindTopic, Practised, Shown, TopicDef};
use crate::kinds::common::practice::*;
use crate::kinds::common::rng::Rng;
use crate::solution::Msg;

impl Practised for Jacobian {
    const TOPICS: &'static [KindTopic<Self>] = &[
        KindTopic {
            key: jacobian_2r_key,
            topic: TopicDef {
                name: "jacobian-2r",
                rank: 9,
                title: Msg::PracticeTopicJacobian2r,
                subject: Msg::PracticeSubjectJacobian2r,
                draw: jacobian_2r,
                shown: Shown::WithDeterminant {
                    matrix: "jacobian",
                    symbol: "J",
                },
                answer: "matrix",
                multiple_choice: true,
                html_bytes: 60_000,
            },
        },
        KindTopic {
            key: torques_key,
            topic: TopicDef {
                name: "statics-2r",
                rank: 12,
                title: Msg::PracticeTopicStatics2r,
                subject: Msg::PracticeSubjectStatics2r,
                draw: statics_2r,
                shown: Shown::Point,
                answer: "point",
                multiple_choice: true,
                html_bytes: 66_000,
            },
        },
    ];
}

/// What a student writes down for `jacobian-2r`.
fn jacobian_2r_key(r: &JacobianResult) -> Value {
    json!({
        "jacobian": printed(&r.jacobian),
        "determinant": printed(&r.determinant),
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

/// What a student writes down for `statics-2r`: the joint torques.
fn torques_key(r: &JacobianResult) -> Value {
    printed(&r.torques)
}

/// The joint angles of `statics-2r`, in degrees (θ2 never 0, where the arm is stretched out).
const SHOULDERS: &[i32] = &[0, 30, 45, 60, 90];
const ELBOWS: &[i32] = &[30, 45, 60, 90, 120, -90];
/// The force's components (N) and the moment about z (N·m).
const FORCES: &[&str] = &["1", "2", "-1", "-2", "0", "3"];
const MOMENTS: &[&str] = &["1", "-1", "0.5", "2"];

/// The 2R arm of `jacobian-2r` at a drawn configuration, holding a force in its plane and a
/// moment about z at its end: a moment, so that leaving out J's angular rows shows.
pub(crate) fn statics_2r(r: &mut Rng) -> Draft {
    let l1 = r.pick(LENGTHS);
    let l2 = r.pick(LENGTHS);
    let (t1, t2) = (r.pick(SHOULDERS), r.pick(ELBOWS));
    let (fx, fy) = (r.pick(FORCES), r.pick(FORCES));
    let mz = r.pick(MOMENTS);
    let statement = format!(
        "A planar 2R arm has $L_1 = {}$ m and $L_2 = {}$ m. At $\\theta_1 = {}$, $\\theta_2 = {}$ \
         its end pushes with the force $F = ({}, {})$ N in the plane and the moment $M_z = {}$ N·m \
         about $z_0$. Find the joint torques $\\tau = J^T w$ (N·m) that hold it, \
         $w = (F, M)$ the wrench at the end.",
        tex(l1),
        tex(l2),
        deg_tex(t1),
        deg_tex(t2),
        tex(fx),
        tex(fy),
        tex(mz)
    );
    let link = |a: &str, t: &str| {
        format!(
            "\n[[robot.links]]\njoint = \"revolute\"\na = {}\nalpha = \"0\"\nd = \"0\"\ntheta = \"{t}\"\n",
            toml_str(a)
        )
    };
    let body = format!(
        "[robot]\nname = \"planar RR arm\"\nconvention = \"standard\"\n{}{}\n[at]\ntheta1 = {}\ntheta2 = {}\n\n[wrench]\nforce = {}\nmoment = {}\n",
        link(l1, "theta1"),
        link(l2, "theta2"),
        toml_str(&deg(t1)),
        toml_str(&deg(t2)),
        toml_list(&[fx, fy, "0"]),
        toml_list(&["0", "0", mz])
    );
    Draft {
        title: "Practice: the joint torques of a 2R arm".into(),
        kind: <Jacobian as Kind>::NAME,
        statement,
        body,
    }
}
