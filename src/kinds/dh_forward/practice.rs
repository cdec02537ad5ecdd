//! Practice: the `forward-2r`, `forward-3r`, `scara-forward`, `dh-forward` topics (arms: forward kinematics by a DH table with every joint held at its value).

use serde_json::{Value, json};

use super::DhForward;
use crate::kinds::kind::Kind;
use super::derive::ForwardResult;
use crate::kinds::kind::{KindTopic, Practised, Shown, TopicDef};
use crate::kinds::common::practice::*;
use crate::kinds::common::rng::Rng;
use crate::solution::Msg;

impl Practised for DhForward {
    const TOPICS: &'static [KindTopic<Self>] = &[
        KindTopic {
            key: forward_2r_key,
            topic: TopicDef {
                name: "forward-2r",
                rank: 4,
                title: Msg::PracticeTopicForward2r,
                subject: Msg::PracticeSubjectForwardPlanar,
                draw: forward_2r,
                shown: Shown::Point,
                answer: "point",
                multiple_choice: true,
                html_bytes: 47_000,
            },
        },
        KindTopic {
            key: forward_2r_key,
            topic: TopicDef {
                name: "forward-3r",
                rank: 5,
                title: Msg::PracticeTopicForward3r,
                subject: Msg::PracticeSubjectForwardPlanar,
                draw: forward_3r,
                shown: Shown::Point,
                answer: "point",
                multiple_choice: true,
                html_bytes: 79_000,
            },
        },
        KindTopic {
            key: scara_forward_key,
            topic: TopicDef {
                name: "scara-forward",
                rank: 7,
                title: Msg::PracticeTopicScaraForward,
                subject: Msg::PracticeSubjectTransform,
                draw: scara_forward,
                shown: Shown::Matrix,
                answer: "matrix",
                multiple_choice: true,
                html_bytes: 105_000,
            },
        },
        KindTopic {
            key: scara_forward_key,
            topic: TopicDef {
                name: "dh-forward",
                rank: 8,
                title: Msg::PracticeTopicDhForward,
                subject: Msg::PracticeSubjectTransform,
                draw: dh_forward,
                shown: Shown::Matrix,
                answer: "matrix",
                multiple_choice: true,
                html_bytes: 102_000,
            },
        },
    ];
}

/// What a student writes down for `forward-2r` and `forward-3r`: the end point.
fn forward_2r_key(r: &ForwardResult) -> Value {
    let t = &r.transform;
    json!([t[0][3], t[1][3]])
}

/// What a student writes down for `scara-forward` and `dh-forward`: the transform.
fn scara_forward_key(r: &ForwardResult) -> Value {
    printed(&r.transform)
}

/// One row of a DH table: a, alpha (degrees), d, theta (degrees); every joint is held, so the
/// rows are fixed and the transform is a matrix of numbers.
struct Row {
    a: String,
    alpha: i32,
    d: String,
    theta: i32,
}

fn dh_body(name: &str, rows: &[Row]) -> String {
    let mut body = format!(
        "[robot]\nname = {}\nconvention = \"standard\"\n",
        toml_str(name)
    );
    for row in rows {
        body.push_str(&format!(
            "\n[[robot.links]]\njoint = \"fixed\"\na = {}\nalpha = \"{}\"\nd = {}\ntheta = \"{}\"\n",
            toml_str(&row.a),
            if row.alpha == 0 {
                "0".to_string()
            } else {
                deg(row.alpha)
            },
            toml_str(&row.d),
            if row.theta == 0 {
                "0".to_string()
            } else {
                deg(row.theta)
            },
        ));
    }
    body
}

const THETA1: &[i32] = &[0, 30, 45, 60, 90, 120];
const THETA2: &[i32] = &[-90, -60, -45, -30, 30, 45, 60, 90];

fn planar(r: &mut Rng, n: usize) -> Draft {
    let lengths: Vec<&str> = (0..n).map(|_| r.pick(LENGTHS)).collect();
    let angles: Vec<i32> = (0..n)
        .map(|i| {
            if i == 0 {
                r.pick(THETA1)
            } else {
                r.pick(THETA2)
            }
        })
        .collect();
    let rows: Vec<Row> = lengths
        .iter()
        .zip(&angles)
        .map(|(l, t)| Row {
            a: l.to_string(),
            alpha: 0,
            d: "0".into(),
            theta: *t,
        })
        .collect();
    let ls: Vec<String> = lengths
        .iter()
        .enumerate()
        .map(|(i, l)| format!("$L_{} = {}$ m", i + 1, tex(l)))
        .collect();
    let ts: Vec<String> = angles
        .iter()
        .enumerate()
        .map(|(i, t)| format!("$\\theta_{} = {}$", i + 1, deg_tex(*t)))
        .collect();
    let statement = format!(
        "A planar {n}R arm has the links {}. Find ${{}}^{{0}}T_{{{n}}}$ and the position $(x, y)$ \
         of its end point for {}. The joints are held at these angles, so each row of the DH \
         table is a fixed one.",
        ls.join(", "),
        ts.join(", ")
    );
    Draft {
        title: format!("Practice: forward kinematics of a {n}R arm"),
        kind: <DhForward as Kind>::NAME,
        statement,
        body: dh_body(&format!("planar {n}R arm"), &rows),
    }
}

pub(crate) fn forward_2r(r: &mut Rng) -> Draft {
    planar(r, 2)
}

pub(crate) fn forward_3r(r: &mut Rng) -> Draft {
    planar(r, 3)
}

pub(crate) fn scara_forward(r: &mut Rng) -> Draft {
    let l11 = r.pick(&["0.3", "0.4", "0.5"]);
    let l12 = r.pick(&["0.4", "0.5", "0.6"]);
    let l2 = r.pick(&["0.2", "0.3", "0.4"]);
    let l4 = r.pick(&["0.1", "0.2"]);
    let t1 = r.pick(&[0, 30, 45, 60, 90]);
    let t2 = r.pick(&[-90, -60, -30, 30, 45, 60, 90]);
    let d3 = r.pick(&["0.1", "0.2", "0.3"]);
    let t4 = r.pick(&[0, 30, 45, 90, -90]);
    let rows = [
        Row {
            a: l11.into(),
            alpha: 0,
            d: l12.into(),
            theta: t1,
        },
        Row {
            a: l2.into(),
            alpha: 0,
            d: "0".into(),
            theta: t2,
        },
        Row {
            a: "0".into(),
            alpha: 180,
            d: d3.into(),
            theta: 0,
        },
        Row {
            a: "0".into(),
            alpha: 0,
            d: l4.into(),
            theta: t4,
        },
    ];
    let statement = format!(
        "The SCARA of the notes (DH rows $(L_{{11}}, 0, L_{{12}}, \\theta_1)$, $(L_2, 0, 0, \\theta_2)$, \
         $(0, 180^{{\\circ}}, d_3, 0)$, $(0, 0, L_4, \\theta_4)$), with lengths chosen for this question: $L_{{11}} = {}$ m, $L_{{12}} = {}$ m, \
         $L_2 = {}$ m and $L_4 = {}$ m. Find ${{}}^{{0}}T_{{4}}$ for $\\theta_1 = {}$, $\\theta_2 = {}$, \
         $d_3 = {}$ m and $\\theta_4 = {}$ (the joints held there, so each row is a fixed one).",
        tex(l11),
        tex(l12),
        tex(l2),
        tex(l4),
        deg_tex(t1),
        deg_tex(t2),
        tex(d3),
        deg_tex(t4)
    );
    Draft {
        title: "Practice: forward kinematics of the SCARA".into(),
        kind: <DhForward as Kind>::NAME,
        statement,
        body: dh_body("SCARA", &rows),
    }
}

pub(crate) fn dh_forward(r: &mut Rng) -> Draft {
    let n = if r.chance(1, 2) { 2 } else { 3 };
    let rows: Vec<Row> = (0..n)
        .map(|_| Row {
            a: r.pick(&["0", "1", "2", "0.5"]).into(),
            alpha: r.pick(&[0, 0, 90, -90]),
            d: r.pick(&["0", "0", "1", "0.5", "2"]).into(),
            theta: r.pick(&[0, 30, 45, 60, 90, -90]),
        })
        .collect();
    let mut table = String::from(
        "| Link | $a_i$ | $\\alpha_i$ | $d_i$ | $\\theta_i$ |\n| --- | --- | --- | --- | --- |\n",
    );
    for (i, row) in rows.iter().enumerate() {
        table.push_str(&format!(
            "| ${}$ | ${}$ | ${}$ | ${}$ | ${}$ |\n",
            i + 1,
            tex(&row.a),
            deg_tex(row.alpha),
            tex(&row.d),
            deg_tex(row.theta)
        ));
    }
    let statement = format!(
        "A chain of {n} links has the DH table below (standard convention; every joint held at \
         the value shown, so every row is a fixed one). Find ${{}}^{{0}}T_{{{n}}}$.\n\n{table}"
    );
    Draft {
        title: format!("Practice: a {n}-link DH chain"),
        kind: <DhForward as Kind>::NAME,
        statement,
        body: dh_body(&format!("{n}-link chain"), &rows),
    }
}
