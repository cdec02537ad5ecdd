//! The exact symbolic core: numbers, symbols, angle forms, the parser, the canonical form,
//! expression trees, compaction and matrices.

pub mod angle;
pub(crate) mod budget;
pub mod compact;
pub mod cse;
pub(crate) mod dag;
pub(crate) mod diff;
pub mod expr;
pub(crate) mod factor;
pub(crate) mod lex;
pub mod lower;
pub(crate) mod matrix;
pub(crate) mod number;
pub mod parse;
pub mod poly;
pub mod random;
pub mod symbol;
