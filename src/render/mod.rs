//! Rendering: solutions to Markdown (askama templates), LaTeX and JSON, figures to SVG; Markdown to HTML with
//! MathML. The book, which assembles pages into a site, is above this, in [`crate::book`].

pub(crate) mod html;
pub mod json;
pub mod latex;
pub mod markdown;
pub mod picture;
pub mod svg;
pub mod templates;
pub mod tex;
