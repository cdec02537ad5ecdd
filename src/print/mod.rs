//! Printers: LaTeX in the textbook notation (with a legend) or in full, plain SymPy text, and
//! numbers as a person writes them.

pub(crate) mod audit;
pub mod latex;
pub(crate) mod legend;
pub(crate) mod numbers;
pub(crate) mod readback;
pub mod sympy;
