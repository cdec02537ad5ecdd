//! Grading a student's answer against a problem's proven result, and the named mistakes that
//! explain a wrong one.
//!
//! The answer is a TOML file in the problem files' expression syntax:
//!
//! ```toml
//! matrix = [["C124", "S124", "0", "L11*c1 + L2*C12"], …]   # or inverse = […] (frames-3d)
//! # value = "L1*L2*sin(theta2)"                           # a scalar (the Jacobian's determinant)
//! # point = ["23/5", "14/5"]                               # a point (an image, a mapped point)
//! # angles = { theta1 = "…", theta2 = "-acos(1/32)" }      # inverse kinematics
//! # branch = "elbow-up"                                    # optional, with angles
//! ```
//!
//! A multiple-choice question is answered by its letter, `choice = "b"`, beside the question's
//! `choices` (each choice's answer table, in letter order) as practice writes them; the choice
//! is graded as its table written out ([`choice`]).
//!
//! Each entry is proven equal to the problem's result exactly (canonical forms), and checked
//! again numerically; the abbreviations of the page (`c1`, `s1`, `C12`, `S124`) stand for
//! what its legend says. A wrong answer is compared with every [`mistake::mistaken`] result.

pub mod angles;
pub mod mistake;

use std::ops::Range;
use std::path::Path;

use crate::algebra::budget::{self, Budget};
use crate::algebra::expr::Expr;
use crate::kinds::Problem;
use crate::problem::diag::{Diagnostic, Source};

mod verdict;

mod choice;

use verdict::{ANSWER_KEYS, AnswerFile, Entry};
pub use verdict::{DECIMAL_TOLERANCE, GradeError, Verdict};

mod read;

mod half;

use half::HalfAngles;

use read::{Names, Valued, read_entry};

mod result;

use result::{planar, read_printed, target_of, wrong_shape};

mod matrix;

use matrix::{Match, compare, grade_matrix};

mod joints;

use joints::grade_angles;

mod series;

/// Grades the answer file `answer` against the problem file `problem`.
pub fn grade_files(problem: &Path, answer: &Path) -> Result<Verdict, GradeError> {
    let p = crate::kinds::load_file(problem)?;
    let text = crate::problem::read_problem(answer)?;
    grade(
        &p,
        &problem.display().to_string(),
        &answer.display().to_string(),
        &text,
    )
}

/// Grades an answer (its file name and text) against a loaded problem.
pub fn grade(
    p: &Problem,
    problem_file: &str,
    answer_file: &str,
    answer_text: &str,
) -> Result<Verdict, GradeError> {
    let src = Source {
        file: answer_file,
        text: answer_text,
    };
    let de =
        toml::Deserializer::parse(answer_text).map_err(|e| crate::problem::toml_error(&src, &e))?;
    let a: AnswerFile = serde_path_to_error::deserialize(de)
        .map_err(|e| crate::problem::diag::schema::schema_from_path(&src, &e))?;
    let a = choice::chosen(&src, a)?;
    let (_, solved) = crate::kinds::solve_typed(p).map_err(|error| GradeError::Problem {
        file: problem_file.to_string(),
        error,
    })?;
    let kind = p.kind();
    let given: Vec<(&str, Range<usize>)> = verdict::given_keys(&a)
        .into_iter()
        .filter(|(k, _)| *k != "branch")
        .collect();
    let ik = p.grader().is_some_and(|g| g.angles);
    let wanted = if ik {
        "`angles = { theta1 = \"…\", … }`"
    } else {
        "`matrix = [[…], …]` (or `value`, `point`, `inverse`, `torque`, `gravity`, `coefficients`, `position` where the problem has one)"
    };
    let Some((key, key_span)) = given.first().cloned() else {
        return Err(src
            .error(0..0, "the answer gives no result")
            .expected(format!("one of {}", ANSWER_KEYS.join(", ")))
            .hint(format!("a {kind} problem's answer is {wanted}"))
            .into());
    };
    if let Some((second, span)) = given.get(1) {
        return Err(src
            .error(
                span.clone(),
                format!("the answer gives both `{key}` and `{second}`"),
            )
            .field(*second)
            .expected("one result a file")
            .hint("grade one result at a time")
            .into());
    }
    if let Some(b) = &a.branch
        && !ik
    {
        return Err(src
            .error(
                b.span(),
                "`branch` is for the angles of an inverse-kinematics answer",
            )
            .field("branch")
            .hint("remove it")
            .into());
    }
    if ik != (key == "angles") {
        return Err(src
            .error(
                key_span,
                format!("a {kind} problem is not answered with `{key}`"),
            )
            .field(key)
            .expected(wanted)
            .into());
    }
    if ik {
        let angles = a.angles.expect("the key is angles");
        return grade_angles(p, &solved, &src, angles, a.branch);
    }
    let entries = match key {
        "matrix" | "inverse" => {
            let rows = if key == "matrix" { a.matrix } else { a.inverse }.expect("given");
            let mut out = Vec::new();
            for (i, r) in rows.get_ref().iter().enumerate() {
                for (j, e) in r.get_ref().iter().enumerate() {
                    out.push(Entry {
                        text: e.get_ref().clone(),
                        span: e.span(),
                        field: format!("{key}[{}][{}]", i + 1, j + 1),
                        at: [i + 1, j + 1],
                    });
                }
            }
            let shape = (
                rows.get_ref().len(),
                rows.get_ref().first().map_or(0, |r| r.get_ref().len()),
            );
            if let Some((i, r)) =
                (rows.get_ref().iter().enumerate()).find(|(_, r)| r.get_ref().len() != shape.1)
            {
                return Err(src
                    .error(
                        r.span(),
                        format!(
                            "row {} has {} entries, row 1 has {}",
                            i + 1,
                            r.get_ref().len(),
                            shape.1
                        ),
                    )
                    .field(format!("{key}[{}]", i + 1))
                    .expected("rows of equal length")
                    .into());
            }
            ((out, shape), rows.span())
        }
        "value" => {
            let v = a.value.expect("given");
            (
                (
                    vec![Entry {
                        text: v.get_ref().clone(),
                        span: v.span(),
                        field: "value".into(),
                        at: [1, 1],
                    }],
                    (1, 1),
                ),
                v.span(),
            )
        }
        "coefficients" => series::coefficients(&src, a.coefficients.expect("given"))?,
        "position" => series::position(a.position.expect("given")),
        _ => {
            let v = match key {
                "torque" => a.torque,
                "gravity" => a.gravity,
                _ => a.point,
            }
            .expect("given");
            let out: Vec<Entry> = (v.get_ref().iter().enumerate())
                .map(|(i, e)| Entry {
                    text: e.get_ref().clone(),
                    span: e.span(),
                    field: format!("{key}[{}]", i + 1),
                    at: [i + 1, 1],
                })
                .collect();
            let n = out.len();
            ((out, (n, 1)), v.span())
        }
    };
    let ((entries, shape), whole) = entries;
    let target = target_of(key, &solved)
        .map(|t| planar(t, key, shape.0))
        .map_err(|why| src.error(key_span.clone(), why).field(key).expected(wanted))?;
    let tshape = (target.len(), target.first().map_or(0, Vec::len));
    // The shape is known from the file: an answer that cannot be the result (nor its
    // transpose) is refused before any entry is read.
    if shape != tshape && shape != (tshape.1, tshape.0) {
        return Err(wrong_shape(&src, whole, key, shape, tshape).into());
    }
    let plain: Vec<Vec<Expr>> = target
        .iter()
        .map(|r| {
            r.iter()
                .map(|s| read_printed(s))
                .collect::<Option<Vec<_>>>()
        })
        .collect::<Option<_>>()
        .ok_or_else(|| {
            Diagnostic::file(
                problem_file,
                "the problem's result cannot be read back to grade against",
            )
        })?;
    let names = Names::new(&solved.page_names(), plain.iter().flatten());
    // Half angles in the answer: the symbols taken as multiples of new ones, in the answer
    // and the result alike.
    let half = HalfAngles::of(entries.iter().map(|e| e.text.as_str()));
    let right: Vec<Vec<Valued>> = plain
        .iter()
        .map(|r| {
            r.iter()
                .map(|v| Valued::for_answer(v, &half))
                .collect::<Option<Vec<_>>>()
        })
        .collect::<Option<_>>()
        .ok_or_else(|| {
            src.error(
                whole.clone(),
                "with its half angles the result is too large to compare exactly",
            )
            .field(key)
            .hint(
                "write the answer in whole angles (cos(theta2) rather than 1 - 2*sin(theta2/2)^2)",
            )
        })?;
    // The entries of one answer file share one budget: many entries, each within the limits
    // of one expression, are refused where the total runs out.
    let (student, _) = budget::with(Budget::new(budget::ANSWER_WORK), || {
        (entries.iter())
            .map(|e| Ok((e, read_entry(&src, e, &names, &half)?)))
            .collect::<Result<Vec<_>, Diagnostic>>()
    });
    let student = student?;
    if shape != tshape {
        // A matrix of the transposed shape that is the transpose: the mistake, not bad input.
        let transposed = student
            .iter()
            .all(|(e, v)| compare(&e.text, v, &right[e.at[1] - 1][e.at[0] - 1]) != Match::Differs);
        if !transposed {
            return Err(wrong_shape(&src, whole, key, shape, tshape).into());
        }
        let wrong: Vec<[usize; 2]> = student
            .iter()
            .filter(|(e, v)| {
                right
                    .get(e.at[0] - 1)
                    .and_then(|r| r.get(e.at[1] - 1))
                    .is_none_or(|r| compare(&e.text, v, r) == Match::Differs)
            })
            .map(|(e, _)| e.at)
            .collect();
        let m = crate::kinds::common::mistakes::TRANSPOSED;
        return Ok(Verdict {
            correct: false,
            exact: false,
            wrong_entries: wrong,
            mistake: Some(m),
            explanation: format!(
                "the answer is {}×{} where the result is {}×{}. {}",
                shape.0,
                shape.1,
                tshape.0,
                tshape.1,
                m.explanation()
            ),
            branch: None,
        });
    }
    grade_matrix(p, &solved, key, &right, &student, &half)
}

#[cfg(test)]
mod tests {
    use super::read::word_at;
    use super::*;

    const TWO_R: &str = r#"
title = "t"
kind = "dh-forward"
[robot]
[[robot.links]]
joint = "revolute"
a = "L1"
alpha = "0"
d = "0"
theta = "theta1"
[[robot.links]]
joint = "revolute"
a = "L2"
alpha = "0"
d = "0"
theta = "theta2"
"#;

    fn run(answer: &str) -> Result<Verdict, GradeError> {
        let p = crate::kinds::parse("p.toml", TWO_R).unwrap();
        grade(&p, "p.toml", "a.toml", answer)
    }

    #[test]
    fn abbreviations_expand() {
        let v = run(r#"point = ["L1*c1 + L2*C12", "L1*s1 + L2*(s1*c2 + c1*s2)", "0"]"#).unwrap();
        assert!(v.correct && v.exact, "{v:?}");
        let v = run(r#"point = ["L1*c1 + L2*c12", "L1*s1 + L2*S12", "0"]"#).unwrap();
        assert!(v.correct, "{v:?}");
    }

    #[test]
    fn a_wrong_entry_is_named() {
        let v = run(r#"point = ["L1*c1 + L2*C12", "L1*s1 + L2*C12", "0"]"#).unwrap();
        assert!(!v.correct);
        assert_eq!(v.wrong_entries, vec![[2, 1]]);
    }

    #[test]
    fn unknown_symbols_are_located() {
        let Err(GradeError::Input(d)) = run("point = [\"L1*c1 + L3*C12\", \"0\", \"0\"]") else {
            panic!()
        };
        assert_eq!(d.at.as_ref().unwrap().column, 19);
        assert_eq!(d.field.as_deref(), Some("point[1]"));
    }

    #[test]
    fn words_and_offsets() {
        assert_eq!(word_at("c12 + c1", "c1"), Some(6..8));
        assert_eq!(word_at("x", "c1"), None);
    }
}
