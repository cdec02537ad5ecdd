//! Rendering: solutions to Markdown (askama templates), LaTeX and JSON; Markdown to HTML with
//! MathML; and the book, assembled from every problem into Markdown pages and an HTML site.

pub mod book;
pub mod book_config;
pub mod html;
pub mod json;
pub mod latex;
pub mod markdown;
pub mod site;
pub mod templates;
