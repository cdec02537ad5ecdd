//! Code export of a dh-forward problem: the transform T = base·⁰Tₙ·tool.

use super::DhForward;
use crate::kinds::kind::{ExportFn, ExportTable, Exported};
use crate::solution::SolveError;

impl Exported for DhForward {
    const FUNCTIONS: &'static [&'static str] = &["transform"];

    fn table(&self) -> ExportTable<'_> {
        ExportTable {
            chain: &self.chain,
            ends: &self.ends,
            robot: self.robot.as_deref(),
        }
    }

    fn functions(&self) -> Result<Vec<ExportFn>, SolveError> {
        let derived = super::derive::derive(self)?;
        // The result's final matrix: base · ⁰Tₙ · tool (⁰Tₙ where no frames are given).
        Ok(vec![crate::kinds::common::code::transform(
            derived.result.world_transform(),
            &self.chain,
            &self.ends,
        )])
    }
}
