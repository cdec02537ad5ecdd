//! Figures as SVG documents: the writers of the page model's [`Figure`]s. Deterministic text
//! (fixed precision, fixed order), so the book's figures stay byte-identical.

pub(crate) mod arm;
pub(crate) mod plane;
pub(crate) mod space;
pub mod text;

use crate::solution::figure::Figure;
use crate::solution::words::Lang;

/// A figure as an SVG document, its words in `lang`.
pub fn svg(figure: &Figure, lang: Lang) -> String {
    match figure {
        Figure::Arm(f) => arm::arm_svg(f, lang),
        Figure::Plane(f) => plane::plane_svg(f),
        Figure::Space(f) => space::space_svg(f, lang),
    }
}
