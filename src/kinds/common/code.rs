//! What code export of a DH chain shares between the kinds that have one: the transform
//! function T = base·⁰Tₙ·tool, described by the frames it maps.

use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::kinds::kind::ExportFn;
use crate::kinematics::dh::{Chain, Ends};
use crate::solution::SolveError;
use crate::verify::{verify_forward, verify_world};

/// The transform T = base·⁰Tₙ·tool of a chain (⁰Tₙ where no frames are given), proven
/// exactly and numerically as the kinds' pages prove it.
pub(crate) fn proven_transform(chain: &Chain, ends: &Ends) -> Result<Matrix<Expr>, SolveError> {
    let fwd = chain.forward().map_err(SolveError::Chain)?;
    let mut verification = verify_forward(chain, &fwd)?;
    let world = fwd.world(ends).map_err(SolveError::Chain)?;
    verify_world(chain, ends, &fwd, &world, &mut verification)?;
    Ok(world.transform().clone())
}

/// A subscript number: ₀ … ₉.
pub(crate) fn subscript(n: usize) -> String {
    n.to_string()
        .chars()
        .map(|c| match c {
            '0' => '₀',
            '1' => '₁',
            '2' => '₂',
            '3' => '₃',
            '4' => '₄',
            '5' => '₅',
            '6' => '₆',
            '7' => '₇',
            '8' => '₈',
            _ => '₉',
        })
        .collect()
}

/// The transform function of a chain: its matrix and what it maps.
pub(crate) fn transform(matrix: Matrix<Expr>, chain: &Chain, ends: &Ends) -> ExportFn {
    let n = chain.links.len();
    ExportFn {
        what: "transform",
        symbol: "T",
        matrix,
        doc: match (&ends.base, &ends.tool) {
            (None, None) => format!(
                "the 4×4 homogeneous transform ⁰T{} (frame {{{n}}} in the base frame)",
                subscript(n)
            ),
            (Some(_), None) => format!(
                "the 4×4 homogeneous transform ᵂT{} = base·⁰T{} (frame {{{n}}} in the world frame)",
                subscript(n),
                subscript(n)
            ),
            (None, Some(_)) => format!(
                "the 4×4 homogeneous transform ⁰Tₜ = ⁰T{}·tool (the tool frame in the base frame)",
                subscript(n)
            ),
            (Some(_), Some(_)) => format!(
                "the 4×4 homogeneous transform ᵂTₜ = base·⁰T{}·tool (the tool frame in the world frame)",
                subscript(n)
            ),
        },
    }
}
