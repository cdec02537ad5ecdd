//! What the kinds share, one level below their folders: a kind folder uses these, never a
//! sibling's folder.

pub(crate) mod axes;
pub(crate) mod code;
pub(crate) mod legend;
pub(crate) mod mistakes;
pub(crate) mod page;
pub(crate) mod practice;
pub(crate) mod rng;
pub(crate) mod robot;
pub(crate) mod solver;
pub(crate) mod values;
