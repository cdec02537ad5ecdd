//! The choices of a multiple-choice question: the right answer and up to three distractors,
//! each the result of a named mistake ([`crate::grade::mistake`]) made on the question's
//! problem. Where the mistake is one of the input (the order, the sense of the angles, their
//! unit, the convention), the distractor is the result of the mistaken problem file, derived
//! and verified by the engine like any problem; otherwise (an answer transposed where no
//! input does that) it is the mistake's result form. A distractor is as plausible as the
//! answer: of the answer's shape, its angles written as an answer writes them
//! ([`super::value::as_written`]). A mistake that gives the right value, or the value of a
//! mistake before it in [`Mistake::all`]'s order (the one `grade` names for that value), is
//! dropped; values are compared exactly ([`super::same_value`]).

use std::collections::HashMap;

use serde_json::Value;

use crate::grade::mistake::{self, Mistake};
use crate::kinds::{Problem, Solved};

use super::answer::table;
use super::topic::Topic;
use super::value::{
    as_decimals, as_written, has_decimal, has_exact_form, reads_as, same_shape, same_value,
    value_text,
};
use crate::kinds::common::mistakes::DEGREES_AS_RADIANS;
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
    /// What a student who takes this choice writes in the answer file, as a table
    /// (`{"point": ["1", "2"]}`): `grade` reads it from the form's `choices`.
    pub answer: Value,
    /// The exact value, where the choices are written as decimals ([`one_form`]) and this
    /// one's decimal is not it: the answer page gives both.
    pub exact: Option<Value>,
}

/// The derived results of problem files already seen in a set, by their text: a problem file
/// derives to the same results every time, and small parameter ranges repeat problems.
#[derive(Default)]
pub(crate) struct Memo {
    results: HashMap<String, Option<Solved>>,
}

impl Memo {
    /// The derived result of a problem file, or `None` if it does not load or derive.
    pub(crate) fn results(&mut self, text: &str) -> Option<Solved> {
        if let Some(r) = self.results.get(text) {
            return r.clone();
        }
        let r = crate::kinds::parse("mistaken.toml", text)
            .ok()
            .and_then(|q| super::derive::derived(&q).ok())
            .map(|(s, _)| s);
        self.results.insert(text.to_string(), r.clone());
        r
    }
}

/// The most choices a question shows.
pub(crate) const MAX_CHOICES: usize = 4;

/// The choices and the index of the right one, or `None` when fewer than one distractor
/// differs from the answer (the question is then numerical-answer). Each mistake's value is
/// tried in [`Mistake::all`]'s order, so that of two mistakes with one value the one `grade`
/// names keeps it; then the distractors are drawn from them. The answer is the right result.
pub(crate) fn choices(
    topic: Topic,
    text: &str,
    problem: &Problem,
    solved: &Solved,
    r: &mut Rng,
    memo: &mut Memo,
) -> Option<(Vec<Choice>, usize)> {
    let right = topic.key(solved);
    let mut cs = vec![Choice {
        text: value_text(&right),
        answer: table(topic, &right, Some(solved))?,
        value: right.clone(),
        mistake: None,
        exact: None,
    }];
    let mut found: Vec<Choice> = Vec::new();
    for &m in Mistake::all() {
        let Some((wrong, results)) = distractor(topic, text, problem, solved, m, memo) else {
            continue;
        };
        let (value, table) = if m == DEGREES_AS_RADIANS {
            let Some(t) = table(topic, &wrong, Some(&results))
                .as_ref()
                .and_then(as_written)
            else {
                continue;
            };
            let Some(v) = as_written(&wrong) else {
                continue;
            };
            (v, t)
        } else {
            let Some(t) = table(topic, &wrong, Some(&results)) else {
                continue;
            };
            (wrong.clone(), t)
        };
        let taken = |c: &Choice| {
            same_value(&c.value, &value)
                || same_value(&c.value, &wrong)
                || reads_as(&value, &c.value)
                || reads_as(&c.value, &value)
        };
        if wrong.is_null()
            || !same_shape(&wrong, &right)
            || taken(&cs[0])
            || found.iter().any(taken)
        {
            continue;
        }
        found.push(Choice {
            text: value_text(&value),
            value,
            mistake: Some(m.name()),
            answer: table,
            exact: None,
        });
    }
    r.shuffle(&mut found);
    cs.extend(found.into_iter().take(MAX_CHOICES - 1));
    one_form(&mut cs);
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

/// The choices in one form. Where one has a decimal (degrees read as radians leave no exact
/// form: `cos(15 rad)`) and another an exact form a decimal does not write (`sqrt(3)/2`), the
/// form alone would tell the choices apart: every choice is then written in decimals to
/// [`super::value::PLACES`] places, its answer table too (`grade` judges a decimal by its
/// places), and the right answer's page gives its exact value beside. A distractor that then
/// reads as a choice before it is dropped; where the right answer has no decimal form, the
/// decimal distractors are dropped instead. The right answer comes first.
fn one_form(cs: &mut Vec<Choice>) {
    if !(cs.iter().any(|c| has_decimal(&c.value)) && cs.iter().any(|c| has_exact_form(&c.value))) {
        return;
    }
    let converted: Vec<Option<(Value, Value)>> = cs
        .iter()
        .map(|c| Some((as_decimals(&c.value)?, as_decimals(&c.answer)?)))
        .collect();
    if converted[0].is_none() {
        let mut i = 0;
        cs.retain(|c| {
            i += 1;
            i == 1 || !has_decimal(&c.value)
        });
        return;
    }
    let mut kept: Vec<Choice> = Vec::new();
    for (c, conv) in cs.drain(..).zip(converted) {
        let Some((value, answer)) = conv else {
            continue;
        };
        let collides = |k: &Choice| {
            same_value(&k.value, &value) || reads_as(&value, &k.value) || reads_as(&k.value, &value)
        };
        if kept.iter().any(collides) {
            continue;
        }
        let exact = (!same_value(&value, &c.value)).then(|| c.value.clone());
        kept.push(Choice {
            text: value_text(&value),
            value,
            answer,
            exact,
            ..c
        });
    }
    *cs = kept;
}

/// The value a student who makes mistake `m` gives (the topic's key) and the result it is
/// from: from the mistaken problem file where there is one (derived and verified, in the
/// problem's order of the joints), else from the mistake's result form.
fn distractor(
    topic: Topic,
    text: &str,
    problem: &Problem,
    right: &Solved,
    m: Mistake,
    memo: &mut Memo,
) -> Option<(Value, Solved)> {
    if let Some(wrong) = mistake::mistaken_problem(text, problem, m) {
        let solved = mistake::in_student_order(m, memo.results(&wrong)?);
        return Some((topic.key(&solved), solved));
    }
    // The mistakes made on the answer (the answer transposed, the inverse without Rᵀ, the
    // other elbow, atan for atan2) have a result form; for the others, no mistaken problem file
    // means no mistaken value, so they are not derived again.
    if !m.on_answer {
        return None;
    }
    // From the answer already derived: the problem is not derived again.
    let v = mistake::mistaken_from(problem, right, m)?;
    Some((topic.key(&v), v))
}
