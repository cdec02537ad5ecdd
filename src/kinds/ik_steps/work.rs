//! The numbers of an inverse-kinematics page's elbow step, and the joints that follow θ1 when
//! the shoulder is free.

use crate::algebra::number::Number;
use crate::kinematics::ik::{Reach, Side};
pub(crate) use crate::print::numbers::round12;

/// The numbers of the elbow step: r² = x² + y², the identity's two sides, cos θ2, the verdict.
#[derive(Clone, Debug)]
pub(crate) struct ElbowWork {
    pub(crate) r2: (Option<Number>, f64),
    pub(crate) constant: (Option<Number>, f64),
    pub(crate) coefficient: (Option<Number>, f64),
    pub(crate) c2: (Option<Number>, f64),
    pub(crate) reach: Reach,
    /// The circle of the annulus a target on or beyond the boundary belongs to.
    pub(crate) side: Side,
    /// The wrist is at the base and L1 = L2: θ1 is arbitrary.
    pub(crate) free_shoulder: bool,
    /// Whether the verdict was decided in exact arithmetic.
    pub(crate) exact: bool,
}

/// The joints that follow θ1 when the shoulder is free: (column, k) for a joint whose value is
/// its tabulated value (at θ1 = 0) plus k·θ1.
pub(crate) type Follows = [(usize, i64)];

/// A joint that follows θ1, in SymPy syntax: `2.617993877991 - theta1`.
pub(super) fn follow_text(v: f64, k: i64, theta1: &str) -> String {
    let v = round12(v);
    let term = match k {
        1 => theta1.to_string(),
        -1 => format!("-{theta1}"),
        k => format!("{k}*{theta1}"),
    };
    if v == 0.0 {
        return term;
    }
    match term.strip_prefix('-') {
        Some(t) => format!("{v} - {t}"),
        None => format!("{v} + {term}"),
    }
}
