//! Grading a matrix, vector or value answer: each entry proven equal to the result's exactly,
//! or confirmed numerically, or as a decimal, the result rounded to the places it gives.

use super::half::HalfAngles;
use super::mistake::Mistake;
use super::read::Valued;
use super::result::{planar, read_printed, target_of};
use super::verdict::Entry;
use super::verdict::{GradeError, Verdict};
use super::{angles, mistake};
use crate::kinds::{Problem, Solved};
use crate::verify::answer::{SAMPLES, numerically_equal};

/// How an entry compares with the result.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(super) enum Match {
    Exact,
    Rounded,
    Differs,
}

/// Compares a student's entry (its text and value) with a right one.
pub(super) fn compare(text: &str, student: &Valued, right: &Valued) -> Match {
    if let (Some(a), Some(b)) = (&student.exact, &right.exact)
        && a == b
    {
        return Match::Exact;
    }
    let (student, right) = (&student.value, &right.value);
    // A decimal is judged by the places it gives: right where it is the result rounded to
    // them (an angle in degrees by its places in degrees).
    if let Some((places, degrees)) = angles::decimal_places(text)
        && right.symbols().is_empty()
    {
        let (a, b) = (student.eval(&|_| 0.0), right.eval(&|_| 0.0));
        let unit = if degrees {
            180.0 / std::f64::consts::PI
        } else {
            1.0
        };
        if ((a - b) * unit).abs() <= angles::places_tolerance(places) {
            return Match::Rounded;
        }
    }
    Match::Differs
}

pub(super) fn grade_matrix(
    p: &Problem,
    solved: &Solved,
    key: &str,
    right: &[Vec<Valued>],
    student: &[(&Entry, Valued)],
    half: &HalfAngles,
) -> Result<Verdict, GradeError> {
    let mut wrong = Vec::new();
    let mut rounded = false;
    for (e, v) in student {
        let r = &right[e.at[0] - 1][e.at[1] - 1];
        match compare(&e.text, v, r) {
            Match::Exact => {
                if !numerically_equal(&v.value, &r.value) {
                    wrong.push(e.at);
                }
            }
            Match::Rounded => rounded = true,
            Match::Differs => wrong.push(e.at),
        }
    }
    let what = match key {
        "inverse" => "the inverse",
        "value" => "the value",
        "point" => "the point",
        "torque" => "the torque vector",
        "gravity" => "the gravity vector",
        "coefficients" => "the list of coefficients",
        "position" => "q(t)",
        _ => "the matrix",
    };
    if wrong.is_empty() {
        let explanation = if rounded {
            format!(
                "{what} agrees with the result: the exact entries proven equal, each decimal one the result rounded to the places it gives (a rounded value is judged by its places, not proven)."
            )
        } else {
            format!(
                "{what} is proven equal to the result exactly (canonical forms) and checked numerically at {SAMPLES} sampled values."
            )
        };
        return Ok(Verdict {
            correct: true,
            exact: !rounded,
            wrong_entries: vec![],
            mistake: None,
            explanation,
            branch: None,
        });
    }
    let square = right.iter().all(|r| r.len() == right.len());
    let mistakes = p.grader().map_or(&[][..], |g| g.mistakes);
    let mistake = Mistake::all().iter().copied().find(|&m| {
        // A homogeneous transform's mistaken form keeps its last row (Rᵀ with p); the whole
        // matrix transposed is the same slip.
        if m == crate::kinds::common::mistakes::TRANSPOSED
            && square
            && mistakes.contains(&m)
            && student.iter().all(|(e, s)| {
                compare(&e.text, s, &right[e.at[1] - 1][e.at[0] - 1]) != Match::Differs
            })
        {
            return true;
        }
        let Some(v) = mistake::mistaken_from(p, solved, m) else {
            return false;
        };
        let Ok(t) = target_of(key, &v).map(|t| planar(t, key, right.len())) else {
            return false;
        };
        if t.len() != right.len() || t.first().map(Vec::len) != right.first().map(Vec::len) {
            return false;
        }
        student.iter().all(|(e, s)| {
            read_printed(&t[e.at[0] - 1][e.at[1] - 1])
                .and_then(|r| Valued::for_answer(&r, half))
                .is_some_and(|r| compare(&e.text, s, &r) != Match::Differs)
        })
    });
    let list: Vec<String> = wrong.iter().map(|[i, j]| format!("[{i}, {j}]")).collect();
    let mut explanation = format!(
        "{} of {what} differ{} from the result ([row, column] from 1): {}.",
        if wrong.len() == 1 {
            "one entry"
        } else {
            "entries"
        },
        if wrong.len() == 1 { "s" } else { "" },
        list.join(", ")
    );
    // A decimal that is near but not the result rounded to its places: the rounding said.
    for (e, _) in student.iter().filter(|(e, _)| wrong.contains(&e.at)) {
        let r = &right[e.at[0] - 1][e.at[1] - 1].value;
        if let Some((places, _)) = angles::decimal_places(&e.text)
            && r.symbols().is_empty()
        {
            let b = r.eval(&|_| 0.0);
            explanation.push_str(&format!(
                " [{}, {}]: {} is not the result rounded to the {places} place{} it gives ({b:.p$}).",
                e.at[0],
                e.at[1],
                e.text.trim(),
                if places == 1 { "" } else { "s" },
                p = places.min(17) as usize
            ));
        }
    }
    Ok(Verdict::wrong(wrong, mistake, explanation, None))
}
