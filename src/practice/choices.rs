//! The choices of a multiple-choice question: the right answer and up to three distractors,
//! each the result of a named mistake ([`crate::grade::mistake`]) made on the question's
//! problem. Where the mistake is one of the input (the order, the sense of the angles, their
//! unit, the convention), the distractor is the result of the mistaken problem file, derived
//! and verified by the engine like any problem; otherwise (an answer transposed where no
//! input does that) it is the mistake's result form. A mistake that gives the right value, or
//! the value of a choice already taken, is dropped; values are compared exactly
//! ([`super::same_value`]).

use std::collections::HashMap;

use serde_json::{Map, Value};

use crate::grade::mistake::{self, Mistake};
use crate::kinds::Problem;

use super::topic::Topic;
use super::value::{same_value, value_text};
use crate::kinds::common::rng::Rng;

/// One choice of a multiple-choice question.
#[derive(Clone, Debug)]
pub struct Choice {
    /// The value as a person writes it: `[[1, 0], [0, 1]]`, `(3, 4)`.
    pub text: String,
    /// The value in the kind's JSON form (the part of `results` the question asks for).
    pub value: Value,
    /// The named mistake that gives this value; `None` for the right answer.
    pub mistake: Option<&'static str>,
}

/// The derived results of problem files already seen in a set, by their text: a problem file
/// derives to the same results every time, and small parameter ranges repeat problems.
#[derive(Default)]
pub(crate) struct Memo {
    results: HashMap<String, Option<Map<String, Value>>>,
}

impl Memo {
    /// The derived results of a problem file, or `None` if it does not load or derive.
    pub(crate) fn results(&mut self, text: &str) -> Option<Map<String, Value>> {
        if let Some(r) = self.results.get(text) {
            return r.clone();
        }
        let r = crate::kinds::parse("mistaken.toml", text)
            .ok()
            .and_then(|q| super::derive::derived(&q).ok());
        self.results.insert(text.to_string(), r.clone());
        r
    }
}

/// The most choices a question shows.
pub(crate) const MAX_CHOICES: usize = 4;

/// The choices and the index of the right one, or `None` when fewer than one distractor
/// differs from the answer (the question is then numerical-answer).
pub(crate) fn choices(
    topic: Topic,
    text: &str,
    problem: &Problem,
    answer: &Map<String, Value>,
    r: &mut Rng,
    memo: &mut Memo,
) -> Option<(Vec<Choice>, usize)> {
    let right = topic.key(answer);
    let mut cs = vec![Choice {
        text: value_text(&right),
        value: right,
        mistake: None,
    }];
    let mut order: Vec<Mistake> = Mistake::all().to_vec();
    r.shuffle(&mut order);
    for m in order {
        if cs.len() == MAX_CHOICES {
            break;
        }
        let Some(wrong) = distractor(topic, text, problem, answer, m, memo) else {
            continue;
        };
        if wrong.is_null() || cs.iter().any(|c| same_value(&c.value, &wrong)) {
            continue;
        }
        cs.push(Choice {
            text: value_text(&wrong),
            value: wrong,
            mistake: Some(m.name()),
        });
    }
    if cs.len() < 2 {
        return None;
    }
    r.shuffle(&mut cs);
    let correct = cs
        .iter()
        .position(|c| c.mistake.is_none())
        .expect("the right answer is one of the choices");
    Some((cs, correct))
}

/// The value a student who makes mistake `m` gives: from the mistaken problem file where
/// there is one (derived and verified), else from the mistake's result form.
fn distractor(
    topic: Topic,
    text: &str,
    problem: &Problem,
    answer: &Map<String, Value>,
    m: Mistake,
    memo: &mut Memo,
) -> Option<Value> {
    if let Some(wrong) = mistake::mistaken_problem(text, problem, m) {
        return Some(topic.key(&memo.results(&wrong)?));
    }
    // The mistakes made on the answer (the answer transposed, the inverse without Rᵀ, the
    // other elbow, atan for atan2) have a result form; for the others, no mistaken problem file
    // means no mistaken value, so they are not derived again.
    if !m.on_answer {
        return None;
    }
    // From the answer already derived: the problem is not derived again.
    let v = mistake::mistaken_from(problem, answer, m)?;
    Some(topic.key(v.as_object()?))
}
