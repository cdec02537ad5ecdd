//! The strict input of a dh-forward file: the `[robot]` table ([`crate::kinds::common::robot`]).

use serde::Deserialize;

use crate::kinematics::dh::{Chain, Ends};
use crate::kinds::common::robot::{Robot, robot_chain, robot_ends};
use crate::problem::diag::{Diagnostic, Source};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Input {
    robot: Robot,
}

/// A loaded dh-forward problem.
#[derive(Clone, Debug)]
pub struct DhForward {
    pub(crate) robot: Option<String>,
    pub chain: Chain,
    /// The base and tool frames: T = base·⁰T_n·tool.
    pub ends: Ends,
}

pub(crate) fn load(f: Input, src: &Source) -> Result<DhForward, Diagnostic> {
    let chain = robot_chain(src, &f.robot)?;
    let ends = robot_ends(src, &f.robot, &chain)?;
    Ok(DhForward {
        robot: f.robot.name,
        chain,
        ends,
    })
}
