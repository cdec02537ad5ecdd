//! The strict input of a rotation-sequence file and its checks.

use serde::Deserialize;
use toml::Spanned;


use crate::kinds::common::axes::{axes_field, axis_field};
use crate::algebra::angle::AngleForm;
use crate::kinematics::rotation::{Axis, Sequence};
use crate::problem::coords::MAX_STEPS;
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::angle_field;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Input {
    axes: Spanned<String>,
    rotations: Spanned<Vec<RotationRow>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RotationRow {
    axis: Spanned<String>,
    angle: Spanned<String>,
}

/// A loaded rotation-sequence problem.
#[derive(Clone, Debug)]
pub struct RotationSequence {
    pub(crate) sequence: Sequence,
}

pub(crate) fn load(f: Input, src: &Source) -> Result<RotationSequence, Diagnostic> {
    let axes = axes_field(src, &f.axes, "axes")?;
    let rows = f.rotations.get_ref();
    if rows.is_empty() || rows.len() > MAX_STEPS {
        return Err(src
            .error(
                f.rotations.span(),
                format!("the problem lists {} rotations", rows.len()),
            )
            .field("rotations")
            .expected(format!("1 to {MAX_STEPS} [[rotations]] tables")));
    }
    let mut rotations: Vec<(Axis, AngleForm)> = Vec::with_capacity(rows.len());
    for (i, r) in rows.iter().enumerate() {
        let path = |k: &str| format!("rotations[{}].{k}", i + 1);
        rotations.push((
            axis_field(src, &r.axis, &path("axis"))?,
            angle_field(src, &r.angle, &path("angle"))?,
        ));
    }
    Ok(RotationSequence {
        sequence: Sequence { axes, rotations },
    })
}
