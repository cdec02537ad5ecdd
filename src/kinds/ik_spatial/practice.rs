//! Practice: the `ik-6r` topic (inverse kinematics of a six-joint arm with a spherical wrist).
//!
//! The arm is PUMA-like in the standard convention: a shoulder offset d2, an upper arm a2, a
//! forearm d4 to the wrist centre, a spherical wrist and a tool offset d6 along the approach
//! axis. A joint vector is drawn from multiples of 30° (none that stretches the elbow or lines
//! the wrist up, and lengths for which no drawn vector puts the wrist centre over the
//! shoulder), and the target is its forward kinematics worked out exactly here, so it is
//! always reachable with eight solutions; the question asks for the joints of one branch.
//! The engine solves the file; nothing here computes the answer.

use serde_json::Value;

use super::IkSpatial;
use crate::algebra::expr::Expr;
use crate::algebra::number::Number;
use crate::algebra::poly::exact_fifteens;
use crate::kinds::common::practice::*;
use crate::kinds::common::rng::Rng;
use crate::kinds::kind::Kind;
use super::derive::SpatialResult;
use crate::kinds::kind::{KindTopic, Practised, Shown, TopicDef};
use crate::print::sympy::sympy;
use crate::solution::Msg;

impl Practised for IkSpatial {
    const TOPICS: &'static [KindTopic<Self>] = &[KindTopic {
        key: ik_6r_key,
        topic: TopicDef {
            name: "ik-6r",
            rank: 11,
            title: Msg::PracticeTopicIk6r,
            subject: Msg::PracticeSubjectIk6r,
            draw: ik_6r,
            shown: Shown::Joints,
            answer: "angles",
            multiple_choice: true,
            html_bytes: 116_000,
        },
    }];
}

/// What a student writes down for `ik-6r`: the joints of the branch asked for (its first
/// solution).
fn ik_6r_key(r: &SpatialResult) -> Value {
    match r.solutions.first() {
        Some(first) => Value::Array(vec![printed(first)]),
        None => Value::Null,
    }
}

/// A number of a length list as an exact number and as the file writes it.
fn length(text: &str) -> Number {
    match text.split_once('.') {
        Some((whole, "5")) => {
            Number::ratio(2 * whole.parse::<i64>().expect("a length") + 1, 2)
        }
        _ => Number::from_int(text.parse().expect("a length")),
    }
}

/// The standard DH link transform Rz(θ)·Tz(d)·Tx(a)·Rx(α), its top three rows, exactly, for
/// θ and α in degrees (multiples of 15°).
fn link(theta: i32, d: &Number, a: &Number, alpha: i32) -> [[Number; 4]; 3] {
    let (ct, st) = exact_fifteens(i64::from(theta / 15));
    let (ca, sa) = exact_fifteens(i64::from(alpha / 15));
    let z = Number::zero;
    [
        [ct.clone(), -&(&st * &ca), &st * &sa, a * &ct],
        [st.clone(), &ct * &ca, -&(&ct * &sa), a * &st],
        [z(), sa, ca, d.clone()],
    ]
}

/// The product of rigid transforms given by their top three rows.
fn times(x: &[[Number; 4]; 3], y: &[[Number; 4]; 3]) -> [[Number; 4]; 3] {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let mut s = if j == 3 {
                x[i][3].clone()
            } else {
                Number::zero()
            };
            for (k, row) in y.iter().enumerate() {
                s = &s + &(&x[i][k] * &row[j]);
            }
            s
        })
    })
}

const BRANCHES: [[&str; 2]; 3] = [
    ["shoulder-left", "shoulder-right"],
    ["elbow-up", "elbow-down"],
    ["no-flip", "flip"],
];

pub(crate) fn ik_6r(r: &mut Rng) -> Draft {
    let d1 = r.pick(&["0", "1"]);
    let d2 = r.pick(&["0.5", "1"]);
    // a2·cos θ2 = −d4·sin(θ2 + θ3) has no solution in the drawn angles but cos θ2 = 0 with
    // θ3 = ±90°, which is not drawn: the wrist centre is never over the shoulder.
    let (a2, d4) = r.pick(&[("3", "2"), ("2", "3"), ("1.5", "1"), ("1", "1.5")]);
    let d6 = r.pick(&["0.5", "1"]);
    let any = [-150, -120, -90, -60, -30, 0, 30, 60, 90, 120, 150, 180];
    let t1 = r.pick(&any);
    let t2 = r.pick(&[-60, -30, 0, 30, 60, 90, 120]);
    let t3 = r.pick(&[-150, -120, -60, -30, 0, 30, 60, 120, 150]);
    let t4 = r.pick(&any);
    let t5 = r.pick(&[-150, -120, -90, -60, -30, 30, 60, 90, 120, 150]);
    let t6 = r.pick(&any);
    let branch: Vec<&str> = BRANCHES.iter().map(|b| b[r.below(2)]).collect();
    let branch = branch.join("/");
    // (θ, d, a, α) of each link.
    let table: [(i32, &str, &str, i32); 6] = [
        (t1, d1, "0", 90),
        (t2, d2, a2, 0),
        (t3, "0", "0", 90),
        (t4, d4, "0", -90),
        (t5, "0", "0", 90),
        (t6, d6, "0", 0),
    ];
    let mut t = link(0, &Number::zero(), &Number::zero(), 0);
    for (theta, d, a, alpha) in table {
        t = times(&t, &link(theta, &length(d), &length(a), alpha));
    }
    let rows: Vec<Vec<String>> = t
        .iter()
        .map(|row| row.iter().map(|n| sympy(&Expr::Num(n.clone()))).collect())
        .collect();
    let mut links = String::new();
    for (i, (_, d, a, alpha)) in table.iter().enumerate() {
        links.push_str(&format!(
            "\n[[robot.links]]\njoint = \"revolute\"\na = {}\nalpha = {}\nd = {}\ntheta = \"theta{}\"\n",
            toml_str(a),
            toml_str(&deg(*alpha)),
            toml_str(d),
            i + 1
        ));
    }
    let matrix: Vec<String> = rows.iter().map(|r| toml_list(r)).collect();
    let body = format!(
        "[robot]\nconvention = \"standard\"\n{links}\n[target]\nmatrix = [{}]\nbranch = {}\n",
        matrix.join(", "),
        toml_str(&branch)
    );
    let statement = format!(
        "A six-joint arm with a spherical wrist has the standard DH table of the file below \
         (lengths in metres: $d_1 = {}$, $d_2 = {}$, $a_2 = {}$, $d_4 = {}$ to the wrist \
         centre, and the tool offset $d_6 = {}$ along the approach axis). Its tool frame must \
         reach the pose\n\n{}\n\nFind the wrist centre, then the joint values \
         $\\theta_1, \\ldots, \\theta_6$ of the solution on the branch `{branch}`.",
        tex(d1),
        tex(d2),
        tex(a2),
        tex(d4),
        tex(d6),
        matrix_tex(Some("T"), &rows)
    );
    Draft {
        title: "Practice: inverse kinematics of a six-joint arm".into(),
        kind: <IkSpatial as Kind>::NAME,
        statement,
        body,
    }
}
