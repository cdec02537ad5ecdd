//! Printers: LaTeX in the textbook notation (with a legend) or in full, and plain SymPy text.

pub(crate) mod audit;
pub mod latex;
pub(crate) mod legend;
pub(crate) mod readback;
pub mod sympy;
