//! Practice: exam-style question sets whose answers kinematex derives and proves.
//!
//! A question is a problem file of an existing kind, written by a template of its topic (the
//! topics are declared by the kinds, in their `practice.rs`) from a seeded generator; `kinematex solve` of that file gives the
//! question's answer (the solution's `results`), which is derived and verified like every
//! page of the book. A question is numerical-answer, or multiple-choice with distractors that
//! come from named mistakes (`choices`): each wrong choice is the result of a problem
//! with that mistake made, solved the same way.
//!
//! The set is deterministic: the same topics, count and seed give byte-identical output.

pub(crate) mod answer;
pub(crate) mod choices;
pub(crate) mod derive;
pub(crate) mod render;
pub(crate) mod set;
pub(crate) mod topic;
pub(crate) mod value;

pub use choices::Choice;
pub use derive::solve_text;
pub use render::{
    HTML_PAGE_BYTES, html, html_fits, html_question_bytes, json as to_json, markdown,
};
pub use set::{MAX_COUNT, Options, PracticeError, PracticeSet, Question, generate, question};
pub use topic::{Topic, UnknownTopic};
pub use value::same_value;
