//! The topics of the questions, as the kinds declare them ([`TopicDef`]): their names, their
//! templates and what a student writes down for each (the value a choice shows).

use serde_json::Value;

use crate::grade::mistake::{self, Mistake};
use crate::kinds::TopicDef;
use crate::kinds::common::practice::Draft;
use crate::kinds::common::rng::Rng;
use crate::kinds::kind::Shown;
use crate::kinds::{Problem, Solved};
use crate::problem::diag::Diagnostic;
use crate::solution::{Msg, SolveError};

/// A topic of questions: one template, declared by its kind ([`TopicDef`]).
#[derive(Clone, Copy, Debug)]
pub struct Topic(&'static TopicDef);

impl PartialEq for Topic {
    fn eq(&self, other: &Topic) -> bool {
        self.0.name == other.0.name
    }
}

impl Eq for Topic {}

impl Topic {
    /// Every topic, in the order of the book's practice chapter.
    pub fn all() -> Vec<Topic> {
        crate::kinds::all_topics()
            .iter()
            .copied()
            .map(Topic)
            .collect()
    }

    /// The topic's name, as `--topic` takes it.
    pub fn name(self) -> &'static str {
        self.0.name
    }

    /// The topic's title on the pages.
    pub(crate) fn msg(self) -> Msg {
        self.0.title
    }

    /// What the choices of the topic's questions show.
    pub(crate) fn subject(self) -> Msg {
        self.0.subject
    }

    /// How its key values are written on a page.
    pub(crate) fn shown(self) -> Shown {
        self.0.shown
    }

    /// The key of the answer file `grade` takes for a question of the topic.
    pub(crate) fn answer_key(self) -> &'static str {
        self.0.answer
    }

    /// The most bytes one question of the topic adds to the HTML page of a set.
    pub(crate) fn html_bytes(self) -> usize {
        self.0.html_bytes
    }

    /// The topic of a name, or an error that lists the topics and the nearest one.
    pub fn parse(name: &str) -> Result<Topic, UnknownTopic> {
        Topic::all()
            .into_iter()
            .find(|t| t.name() == name)
            .ok_or_else(|| UnknownTopic {
                given: name.to_string(),
                nearest: crate::problem::diag::nearest(name, &Topic::names()),
            })
    }

    /// The names of every topic.
    pub fn names() -> Vec<&'static str> {
        Topic::all().iter().map(|t| t.name()).collect()
    }

    /// Writes a question's problem file.
    pub(crate) fn draft(self, r: &mut Rng) -> Draft {
        (self.0.draw)(r)
    }

    /// Whether the topic's questions may be multiple-choice: their key values are exact
    /// (expressions compared by their canonical forms). The inverse-kinematics answers are
    /// floating-point angles, so those questions are numerical-answer.
    pub fn multiple_choice(self) -> bool {
        self.0.multiple_choice
    }

    /// What a student writes down for this topic, taken from a derived result: the value a
    /// choice shows and the choices are compared by (`null` for a result of another kind).
    pub(crate) fn key(self, s: &Solved) -> Value {
        s.topic_key(self.0.name).unwrap_or(Value::Null)
    }

    /// What a student who makes mistake `m` on problem `p` writes down for this topic, from
    /// the mistake's result form or its mistaken file ([`mistake::mistaken`]); `None` where the
    /// mistake does not apply or gives the right answer.
    pub fn mistaken_key(self, p: &Problem, m: Mistake) -> Option<Value> {
        let right = mistake::solved(p)?;
        Some(self.key(&mistake::mistaken_from(p, &right, m)?))
    }

    /// What a student who makes mistake `m` writes down for this topic, from the mistaken
    /// problem `file` ([`mistake::mistaken_problem`]) solved as `kinematex solve` solves it
    /// (derived, verified, written up, its printed text proven), in the student's order of
    /// the joints; the error where it does not solve.
    pub fn file_key(self, m: Mistake, file: &Problem) -> Result<Value, SolveError> {
        let (_, s) = crate::kinds::solve_typed(file)?;
        Ok(self.key(&mistake::in_student_order(m, s)))
    }
}

/// A `--topic` that names no topic.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnknownTopic {
    /// The name given.
    pub given: String,
    /// The nearest topic's name, if one is near.
    pub nearest: Option<&'static str>,
}

impl std::fmt::Display for UnknownTopic {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let d = Diagnostic::general(format!(
            "there is no practice topic `{}`",
            shown(&self.given)
        ))
        .expected(format!("one of {}", Topic::names().join(", ")))
        .maybe_hint(self.nearest.map(|n| format!("did you mean `{n}`?")));
        write!(f, "{d}")
    }
}

/// A name as a message shows it: control characters escaped (`\u{1b}`), at most 100
/// characters, so that an argument never passes a terminal escape through.
fn shown(s: &str) -> String {
    let mut out: String = s
        .chars()
        .take(100)
        .map(|c| {
            if c.is_control() {
                format!("\\u{{{:x}}}", c as u32)
            } else {
                c.to_string()
            }
        })
        .collect();
    if s.chars().count() > 100 {
        out.push('…');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn topics_by_name_with_a_near_miss() {
        for t in Topic::all() {
            assert_eq!(Topic::parse(t.name()), Ok(t));
        }
        let e = Topic::parse("forward2r").unwrap_err();
        assert_eq!(e.nearest, Some("forward-2r"));
        assert!(e.to_string().contains("did you mean `forward-2r`?"));
        assert_eq!(Topic::parse("zzzzzzzzzzzz").unwrap_err().nearest, None);
    }
}
