//! Printers: LaTeX in the textbook notation (with a legend) or in full, and plain SymPy text.

pub mod audit;
pub mod latex;
pub mod legend;
pub mod readback;
pub mod sympy;
