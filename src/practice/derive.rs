//! A question's problem solved: derived and verified for its answer, or solved as `kinematex
//! solve` solves it for its page.

use serde_json::{Map, Value};

use crate::kinds::{Problem, Solved};
use crate::solution::{Solution, SolveError};

/// Loads and solves a problem file's text as `kinematex solve` does (derived, verified,
/// written up, every printed text read back and proven); a target out of reach is refused.
pub fn solve_text(file: &str, text: &str) -> Result<(Problem, Solution), (String, u8)> {
    let p = crate::kinds::parse(file, text).map_err(|d| (d.to_string(), 2))?;
    let s = crate::kinds::solve(&p).map_err(|e: SolveError| {
        let code = if e.is_failed_check() { 1 } else { 2 };
        (e.to_string(), code)
    })?;
    if let Some(why) = s.unreachable() {
        return Err((why, 2));
    }
    Ok((p, s))
}

/// The derived and verified result of a problem (exactly and numerically, as `solve` derives
/// it, without writing the page), typed, and the `results` that `solve --format json` prints.
pub(crate) fn derived(p: &Problem) -> Result<(Solved, Map<String, Value>), (String, u8)> {
    let failed = |e: SolveError| {
        let code = if e.is_failed_check() { 1 } else { 2 };
        (e.to_string(), code)
    };
    let (solved, outcome) = p.derive_solved().map_err(failed)?;
    if let crate::solution::Outcome::Unreachable(u) = &outcome {
        return Err((u.explain(crate::solution::Lang::En), 2));
    }
    let json = solved.json().map_err(failed)?;
    Ok((solved, json))
}
