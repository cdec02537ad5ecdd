//! A question set: its questions made from their topics' templates, each answer derived and
//! verified, the choices of the multiple-choice ones from the named mistakes.

use serde_json::{Map, Value, json};

use crate::problem::diag::Diagnostic;
use crate::solution::Solution;

use super::choices::{self, Choice};
use super::derive::{derived, solve_text};
use super::topic::Topic;
use crate::kinds::common::rng::Rng;

/// One question with its proven answer.
#[derive(Clone, Debug)]
pub struct Question {
    /// `q1`, `q2`, … in the order of the set.
    pub id: String,
    /// The topic the question is made from.
    pub topic: Topic,
    /// Markdown with math, as a problem's statement.
    pub statement: String,
    /// The problem file that `kinematex solve` solves to the answer.
    pub problem: String,
    /// The solution's `results`.
    pub answer: Map<String, Value>,
    /// What a student writes down: the topic's key value of the answer.
    pub key: Value,
    /// The choices, with the index of the right one, if the question is multiple-choice.
    pub choices: Option<(Vec<Choice>, usize)>,
}

/// A question set.
#[derive(Clone, Debug)]
pub struct PracticeSet {
    /// The seed the questions are made from.
    pub seed: u64,
    /// The topics used, in turn.
    pub topics: Vec<Topic>,
    /// The questions, in order.
    pub questions: Vec<Question>,
}

/// What a set is made of.
#[derive(Clone, Debug)]
pub struct Options {
    /// The topics, each question taking the next in turn; empty: every topic.
    pub topics: Vec<Topic>,
    /// How many questions (at most [`MAX_COUNT`]).
    pub count: usize,
    /// The seed: the same seed and options give the same set.
    pub seed: u64,
}

/// The most questions a set may have.
pub const MAX_COUNT: usize = 10_000;

/// A question whose problem the engine refused or could not verify: a fault of a template,
/// reported with the problem's text.
#[derive(Debug)]
pub struct PracticeError {
    /// The question's id.
    pub id: String,
    /// The problem's text.
    pub problem: String,
    /// What the engine said.
    pub error: String,
    /// 1 for a failed verification, 2 otherwise (as `solve`).
    pub exit_code: u8,
    /// What was expected, for an error of the command line (`--count`).
    pub expected: Option<String>,
    /// How to fix it, if there is a hint.
    pub hint: Option<String>,
}

impl std::fmt::Display for PracticeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let d = if self.id.is_empty() {
            Diagnostic::general(self.error.as_str())
        } else {
            Diagnostic::general(format!(
                "practice question {} could not be solved: {}",
                self.id, self.error
            ))
            .note("problem", self.problem.as_str())
        };
        let d = match &self.expected {
            Some(e) => d.expected(e.as_str()),
            None => d,
        };
        write!(f, "{}", d.maybe_hint(self.hint.clone()))
    }
}

impl std::error::Error for PracticeError {}

impl PracticeError {
    fn new(id: &str, problem: &str, error: String, exit_code: u8) -> PracticeError {
        PracticeError {
            id: id.to_string(),
            problem: problem.to_string(),
            error,
            exit_code,
            expected: None,
            hint: None,
        }
    }
}

/// Generates a question set. The questions are independent (each has its own stream of the
/// generator), so they are made on the machine's cores in parallel and put back in order: the
/// set is the same whatever the number of cores.
pub fn generate(opts: &Options) -> Result<PracticeSet, PracticeError> {
    let topics = if opts.topics.is_empty() {
        Topic::all()
    } else {
        opts.topics.clone()
    };
    let n = opts.count;
    let workers = std::thread::available_parallelism()
        .map_or(1, |w| w.get())
        .clamp(1, 8)
        .min(n.div_ceil(16).max(1));
    let topics_ref = &topics;
    let make = move |w: usize| {
        let mut memo = choices::Memo::default();
        (w..n)
            .step_by(workers)
            .map(|i| question_with(topics_ref[i % topics_ref.len()], opts.seed, i, &mut memo))
            .collect::<Vec<_>>()
    };
    let parts: Vec<Vec<Result<Question, PracticeError>>> = if workers == 1 {
        vec![make(0)]
    } else {
        std::thread::scope(|s| {
            let handles: Vec<_> = (0..workers).map(|w| s.spawn(move || make(w))).collect();
            handles
                .into_iter()
                .map(|h| h.join().expect("a question does not panic"))
                .collect()
        })
    };
    let mut slots: Vec<Option<Result<Question, PracticeError>>> = (0..n).map(|_| None).collect();
    for (w, part) in parts.into_iter().enumerate() {
        for (k, q) in part.into_iter().enumerate() {
            slots[w + k * workers] = Some(q);
        }
    }
    let questions = slots
        .into_iter()
        .map(|q| q.expect("every question is made"))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(PracticeSet {
        seed: opts.seed,
        topics,
        questions,
    })
}

/// Question `index` (from 0) of a set with `seed`, on `topic`: its problem derived and
/// verified, its answer the results.
pub fn question(topic: Topic, seed: u64, index: usize) -> Result<Question, PracticeError> {
    question_with(topic, seed, index, &mut choices::Memo::default())
}

fn question_with(
    topic: Topic,
    seed: u64,
    index: usize,
    memo: &mut choices::Memo,
) -> Result<Question, PracticeError> {
    let mut r = Rng::for_question(seed, index as u64);
    let id = format!("q{}", index + 1);
    let draft = topic.draft(&mut r);
    let text = draft.toml();
    let file = format!("{id}.toml");
    let fail = |(e, code): (String, u8)| PracticeError::new(&id, &text, e, code);
    let problem = crate::kinds::parse(&file, &text).map_err(|d| fail((d.to_string(), 2)))?;
    let (solved, answer) = derived(&problem).map_err(fail)?;
    let key = topic.key(&solved);
    let choices = if topic.multiple_choice() && r.chance(1, 2) {
        choices::choices(topic, &text, &problem, &solved, &mut r, memo)
    } else {
        None
    };
    Ok(Question {
        id,
        topic,
        statement: draft.statement,
        problem: text,
        answer,
        key,
        choices,
    })
}

impl Question {
    /// The worked solution: the question's problem solved as `kinematex solve` solves it (the
    /// kind's page, every printed text read back and proven). Its results are the answer.
    pub fn worked(&self) -> Result<Solution, PracticeError> {
        let fail = |(e, code): (String, u8)| PracticeError::new(&self.id, &self.problem, e, code);
        let (_, s) = solve_text(&format!("{}.toml", self.id), &self.problem).map_err(fail)?;
        if s.results != self.answer {
            return Err(fail((
                "the solved page's results differ from the derived answer".into(),
                1,
            )));
        }
        Ok(s)
    }
}

/// The JSON document of a set, with the schema of the guide (Practice; `practice --format json`).
pub(crate) fn set_json(set: &PracticeSet) -> Value {
    let questions: Vec<Value> = set
        .questions
        .iter()
        .map(|q| {
            let (choices, correct) = match &q.choices {
                Some((cs, i)) => (
                    Value::Array(
                        cs.iter()
                            .map(|c| {
                                json!({
                                    "text": c.text,
                                    "value": c.value,
                                    "mistake": c.mistake,
                                    "answer": c.answer,
                                })
                            })
                            .collect(),
                    ),
                    json!(i),
                ),
                None => (Value::Null, Value::Null),
            };
            json!({
                "id": q.id,
                "topic": q.topic.name(),
                "statement": q.statement,
                "problem": q.problem,
                "answer": Value::Object(q.answer.clone()),
                "choices": choices,
                "correct": correct,
            })
        })
        .collect();
    json!({ "seed": set.seed, "questions": questions })
}
