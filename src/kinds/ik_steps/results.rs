//! The results of an inverse-kinematics page in machine form (the JSON): reach, solutions,
//! joint values, and how the problem ended.

use super::work::{ElbowWork, Follows, follow_text};
use crate::algebra::expr::Expr;
use crate::algebra::number::Number;
use crate::algebra::symbol::Symbol;
use crate::kinds::common::values::Values;
use crate::kinematics::ik::{PlanarIk, Reach, Side};
pub(crate) use crate::print::numbers::round12;
use crate::solution::{Annulus, Outcome, Unreachable};
use serde::Serialize;

/// The reach and the solutions of an inverse-kinematics problem, as the results carry them:
/// `reachable`, `reach` (with `side` on or beyond the boundary), `cos_theta2` (exact too when
/// it is known) and `solutions`; `unreachable` with the numbers when there is no solution;
/// with a free shoulder `"infinitely_many": true`.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct ReachResult {
    pub(crate) reachable: bool,
    pub(crate) reach: Reach,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) side: Option<Side>,
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub(crate) infinitely_many: bool,
    pub(crate) cos_theta2: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) cos_theta2_exact: Option<String>,
    pub(crate) solutions: Vec<SolutionResult>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) unreachable: Option<OutOfReach>,
}

/// One solution: its branch, VAL's name for it, and each joint's value by name.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub(crate) struct SolutionResult {
    pub(crate) branch: &'static str,
    pub(crate) val: Option<&'static str>,
    #[serde(serialize_with = "joints")]
    pub(crate) joints: Vec<(String, JointValue)>,
}

/// A joint's value in the results.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum JointValue {
    /// Radians (or a length), rounded to 12 decimals.
    Value(f64),
    /// θ1 when the shoulder is free: `"arbitrary"`.
    Arbitrary,
    /// A joint that follows a free θ1, in SymPy syntax: `"2.617993877991 - theta1"`.
    Follows(String),
}

impl Serialize for JointValue {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            JointValue::Value(v) => s.serialize_f64(*v),
            JointValue::Arbitrary => s.serialize_str("arbitrary"),
            JointValue::Follows(t) => s.serialize_str(t),
        }
    }
}

/// The joints of a solution as a JSON object, in the joints' order.
pub(super) fn joints<S: serde::Serializer>(
    j: &[(String, JointValue)],
    s: S,
) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeMap;
    let mut map = s.serialize_map(Some(j.len()))?;
    for (name, v) in j {
        map.serialize_entry(name, v)?;
    }
    map.end()
}

/// The numbers that show a target out of reach.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct OutOfReach {
    pub(crate) side: Side,
    pub(crate) r: f64,
    pub(crate) r_min: f64,
    pub(crate) r_max: f64,
    pub(crate) cos_theta2: f64,
}

/// The reach and the solutions in machine form; with a free shoulder θ1 is `"arbitrary"` and
/// each joint that follows it a SymPy expression in `theta1`.
pub(crate) fn reach_result(
    ik: &PlanarIk,
    e: &ElbowWork,
    names: &[Symbol],
    follows: &Follows,
) -> ReachResult {
    let solutions = ik
        .solutions
        .iter()
        .map(|(b, q)| {
            let joints = names
                .iter()
                .zip(q)
                .enumerate()
                .map(|(j, (s, v))| {
                    let value = match follows.iter().find(|(c, _)| *c == j) {
                        _ if !e.free_shoulder => JointValue::Value(round12(*v)),
                        _ if j == 0 => JointValue::Arbitrary,
                        Some(&(_, k)) => JointValue::Follows(follow_text(*v, k, names[0].name())),
                        None => JointValue::Value(round12(*v)),
                    };
                    (s.name().to_string(), value)
                })
                .collect();
            SolutionResult {
                branch: b.name(),
                val: b.val(),
                joints,
            }
        })
        .collect();
    ReachResult {
        reachable: ik.reach != Reach::Outside,
        reach: ik.reach,
        side: (ik.reach != Reach::Inside).then_some(e.side),
        infinitely_many: e.free_shoulder,
        cos_theta2: round12(e.c2.1),
        cos_theta2_exact: e.c2.0.as_ref().map(|c| c.to_string()),
        solutions,
        unreachable: (ik.reach == Reach::Outside).then(|| OutOfReach {
            side: e.side,
            r: round12(ik.r),
            r_min: round12(ik.r_min),
            r_max: round12(ik.r_max),
            cos_theta2: round12(e.c2.1),
        }),
    }
}

/// The symbols a derivation uses for an arm's lengths: a length's own symbol, or `name(i)`
/// for any other length (unless a length already uses that name), or the expression itself.
pub(crate) fn derivation_lengths(given: &[Expr], name: impl Fn(usize) -> String) -> Vec<Expr> {
    let taken: Vec<Symbol> = given.iter().flat_map(Expr::symbols).collect();
    given
        .iter()
        .enumerate()
        .map(|(i, e)| match e {
            Expr::Param(_) => e.clone(),
            _ => {
                let s = Symbol::new(&name(i));
                if taken.contains(&s) {
                    e.clone()
                } else {
                    Expr::Param(s)
                }
            }
        })
        .collect()
}

/// The values of a derivation's symbols: the symbol of a length (see [`derivation_lengths`])
/// has the given length's value, any other symbol its value in the file.
pub(crate) struct SymbolValues<'a> {
    pub(super) sym: &'a [Expr],
    pub(super) values: &'a Values,
    /// Each given length, exactly where possible, and in floating point.
    pub(crate) exact: Vec<Option<Number>>,
    pub(crate) float: Vec<f64>,
}

impl<'a> SymbolValues<'a> {
    pub(crate) fn new(sym: &'a [Expr], given: &[Expr], values: &'a Values) -> SymbolValues<'a> {
        SymbolValues {
            sym,
            values,
            exact: given.iter().map(|e| values.exact(e)).collect(),
            float: given.iter().map(|e| values.float(e)).collect(),
        }
    }

    pub(super) fn length(&self, s: &Symbol) -> Option<usize> {
        self.sym
            .iter()
            .position(|e| matches!(e, Expr::Param(t) if t == s))
    }

    /// The exact value of a symbol, if it has one.
    pub(crate) fn exact_of(&self, s: &Symbol) -> Option<Number> {
        self.length(s)
            .and_then(|i| self.exact[i].clone())
            .or_else(|| self.values.get(s))
    }

    /// The value of a symbol in floating point.
    pub(crate) fn float_of(&self, s: &Symbol) -> f64 {
        self.length(s)
            .map_or_else(|| self.values.float_of(s), |i| self.float[i])
    }
}

/// How an inverse-kinematics problem ended: verified, or out of reach with the numbers (the
/// command line refuses such a file with status 2 unless it expects it; see the guide, Exit
/// codes). `wrist`: the point to reach is the wrist point of a three-link arm.
pub(crate) fn outcome(ik: &PlanarIk, e: &ElbowWork, wrist: bool) -> Outcome {
    if ik.reach != Reach::Outside {
        return Outcome::Verified;
    }
    Outcome::Unreachable(Unreachable::Annulus(Annulus {
        wrist,
        side: e.side,
        r: round12(ik.r),
        r_min: round12(ik.r_min),
        r_max: round12(ik.r_max),
        cos_theta2: round12(e.c2.1),
    }))
}
