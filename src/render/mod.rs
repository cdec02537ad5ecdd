//! Rendering: solutions to Markdown (askama templates), LaTeX and JSON, figures to SVG; Markdown
//! to HTML with MathML, and pages into the HTML site ([`site`]). What the pages of a book are
//! is decided above this, in [`crate::book`]; practice sets use the same site writer.

pub(crate) mod html;
pub mod json;
pub mod latex;
pub mod markdown;
pub mod picture;
pub mod site;
pub mod svg;
pub mod templates;
pub mod tex;
