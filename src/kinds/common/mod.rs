//! What the kinds share, one level below their folders: a kind folder uses these, never a
//! sibling's folder.

pub(crate) mod code;
pub(crate) mod mistakes;
pub(crate) mod practice;
pub(crate) mod rng;
