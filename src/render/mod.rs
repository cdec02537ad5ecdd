//! Rendering: solutions to Markdown (askama templates), LaTeX and JSON; Markdown to HTML with
//! MathML for the book.

pub mod html;
pub mod json;
pub mod latex;
pub mod markdown;
