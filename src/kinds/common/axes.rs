//! The fields of a rotation about principal axes, shared by the kinds that rotate
//! (rotation-sequence, frames-3d).

use strum::VariantNames;
use toml::Spanned;

use crate::kinematics::rotation::{Axes, Axis};
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::nearest;

/// A principal axis field.
pub(crate) fn axis_field(
    src: &Source,
    a: &Spanned<String>,
    field: &str,
) -> Result<Axis, Diagnostic> {
    Axis::parse(a.get_ref()).ok_or_else(|| {
        src.error(a.span(), format!("unknown axis `{}`", a.get_ref()))
            .field(field)
            .expected("a principal axis: \"x\", \"y\" or \"z\"")
            .hint("rotations about other axes are sequences of principal rotations")
    })
}

/// The `axes` field: fixed or moving.
pub(crate) fn axes_field(
    src: &Source,
    a: &Spanned<String>,
    field: &str,
) -> Result<Axes, Diagnostic> {
    match a.get_ref().parse::<Axes>() {
        Ok(axes) => Ok(axes),
        Err(_) => Err(src
            .error(a.span(), format!("unknown axes `{}`", a.get_ref()))
            .field(field)
            .expected("\"fixed\" (about the axes of the first frame) or \"moving\" (about the axes of the rotated frame)")
            .maybe_hint(nearest(a.get_ref(), Axes::VARIANTS).map(|n| format!("did you mean `{n}`?")))),
    }
}
