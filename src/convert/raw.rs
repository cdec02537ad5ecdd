//! The raw text of a file's DH parts, read to keep the author's spellings.

use serde::Deserialize;
use toml::Spanned;

use crate::kinematics::dh::Convention;

/// The raw text of a file's DH parts, to keep the author's spellings in the converted file.
#[derive(Deserialize)]
pub(super) struct RawFile {
    pub(super) title: String,
    pub(super) kind: Spanned<String>,
    pub(super) statement: Option<String>,
    pub(super) robot: Option<Spanned<RawRobot>>,
    pub(super) gravity: Option<RawGravity>,
}

#[derive(Deserialize)]
pub(super) struct RawGravity {
    pub(super) vector: Option<Vec<String>>,
}

#[derive(Deserialize)]
pub(super) struct RawRobot {
    pub(super) name: Option<String>,
    pub(super) convention: Option<Spanned<String>>,
    pub(super) base: Option<RawFrame>,
    pub(super) tool: Option<RawFrame>,
    pub(super) links: Vec<RawLink>,
}

#[derive(Clone, Deserialize)]
pub(super) struct RawFrame {
    pub(super) xyz: Option<Vec<String>>,
    pub(super) rpy: Option<Vec<String>>,
    pub(super) matrix: Option<Vec<Vec<String>>>,
}

#[derive(Clone, Deserialize)]
pub(super) struct RawLink {
    pub(super) joint: String,
    pub(super) a: String,
    pub(super) alpha: String,
    pub(super) d: String,
    pub(super) theta: String,
    /// A dynamics file's inertial data, written back as TOML values (`inertia` is three
    /// entries or three rows).
    pub(super) mass: Option<String>,
    pub(super) com: Option<Vec<String>>,
    pub(super) inertia: Option<toml::Value>,
}

/// A frame to write: its keys as text.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum FrameText {
    XyzRpy([String; 3], [String; 3]),
    Matrix(Vec<Vec<String>>),
}

pub(super) fn word(c: Convention) -> &'static str {
    match c {
        Convention::Standard => "standard",
        Convention::Modified => "modified",
    }
}
