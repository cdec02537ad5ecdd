//! Practice: the `rotation-sequence` topic (rotation sequences about fixed or moving axes).

use serde_json::Value;

use super::RotationSequence;
use crate::kinds::kind::Kind;
use super::derive::RotationResult;
use crate::kinds::kind::{KindTopic, Practised, Shown, TopicDef};
use crate::kinds::common::practice::*;
use crate::kinds::common::rng::Rng;
use crate::solution::Msg;

impl Practised for RotationSequence {
    const TOPICS: &'static [KindTopic<Self>] = &[KindTopic {
        key: rotation_sequence_key,
        topic: TopicDef {
            name: "rotation-sequence",
            rank: 3,
            title: Msg::PracticeTopicRotationSequence,
            subject: Msg::PracticeSubjectRotationSequence,
            draw: rotation_sequence,
            shown: Shown::Matrix,
            answer: "matrix",
            multiple_choice: true,
            html_bytes: 66_000,
        },
    }];
}

/// What a student writes down for `rotation-sequence`.
fn rotation_sequence_key(r: &RotationResult) -> Value {
    r.rotation.clone()
}

pub(crate) fn rotation_sequence(r: &mut Rng) -> Draft {
    const RIGHT: &[i32] = &[90, -90, 180];
    const ANY: &[i32] = &[30, 45, 60, 90, -90, 120];
    let n = if r.chance(2, 3) { 2 } else { 3 };
    let mut axes: Vec<&str> = Vec::new();
    while axes.len() < n {
        let a = r.pick(&["x", "y", "z"]);
        if axes.last() != Some(&a) {
            axes.push(a);
        }
    }
    // One angle may be any special angle; the others are right angles, so that the product
    // stays a hand calculation.
    let free = r.below(n);
    let angles: Vec<i32> = (0..n)
        .map(|i| {
            if i == free {
                r.pick(ANY)
            } else {
                r.pick(RIGHT)
            }
        })
        .collect();
    let fixed = r.chance(1, 2);
    let steps: Vec<String> = axes
        .iter()
        .zip(&angles)
        .map(|(a, d)| format!("${}$ about ${a}$", deg_tex(*d)))
        .collect();
    let statement = format!(
        "A frame is turned {}, in this order, each about the {} axes. Find the overall rotation matrix.",
        join_then(&steps),
        if fixed {
            "fixed (world)"
        } else {
            "moving (current)"
        }
    );
    let mut body = format!("axes = \"{}\"\n", if fixed { "fixed" } else { "moving" });
    for (a, d) in axes.iter().zip(&angles) {
        body.push_str(&format!(
            "\n[[rotations]]\naxis = \"{a}\"\nangle = \"{}\"\n",
            deg(*d)
        ));
    }
    Draft {
        title: "Practice: a sequence of rotations".into(),
        kind: <RotationSequence as Kind>::NAME,
        statement,
        body,
    }
}

/// "a, then b, then c".
fn join_then(parts: &[String]) -> String {
    parts.join(", then ")
}
