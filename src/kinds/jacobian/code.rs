//! Code export of a jacobian problem: the transform T = base·⁰Tₙ·tool and the 6×n geometric
//! Jacobian.

use super::Jacobian;
use crate::kinds::kind::{ExportFn, ExportTable, Exported};
use crate::solution::SolveError;

impl Exported for Jacobian {
    const FUNCTIONS: &'static [&'static str] = &["transform", "jacobian"];

    fn table(&self) -> ExportTable<'_> {
        ExportTable {
            chain: &self.chain,
            ends: &self.ends,
            robot: self.robot.as_deref(),
        }
    }

    fn functions(&self) -> Result<Vec<ExportFn>, SolveError> {
        let transform = crate::kinds::common::code::transform(
            crate::kinds::common::code::proven_transform(&self.chain, &self.ends)?,
            &self.chain,
            &self.ends,
        );
        let derived = super::derive::derive(self)?;
        let j = derived.result.jacobian_matrix.compact;
        let n = self.chain.links.len();
        let doc = format!(
            "the 6×{} geometric Jacobian of {}, rows v_x, v_y, v_z, ω_x, ω_y, ω_z",
            j.cols(),
            match (&self.ends.base, &self.ends.tool) {
                (None, None) => format!("frame {{{n}}}'s origin"),
                (Some(_), None) => format!("frame {{{n}}}'s origin in the world frame"),
                (None, Some(_)) => "the tool frame's origin".to_string(),
                (Some(_), Some(_)) => "the tool frame's origin in the world frame".to_string(),
            }
        );
        Ok(vec![
            transform,
            ExportFn {
                what: "jacobian",
                symbol: "J",
                matrix: j,
                doc,
            },
        ])
    }
}
