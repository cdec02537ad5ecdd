//! The strict input of a jacobian file (the `[robot]` table of dh-forward) and its checks.

use serde::Deserialize;

use crate::kinematics::dh::{Chain, Ends};
use crate::kinds::common::robot::{Robot, robot_chain, robot_ends};
use crate::problem::diag::{Diagnostic, Source};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Input {
    robot: Robot,
}

/// A loaded jacobian problem.
#[derive(Clone, Debug)]
pub struct Jacobian {
    pub(crate) robot: Option<String>,
    pub chain: Chain,
    /// The base and tool frames: J is the tool frame origin's, in the world frame.
    pub ends: Ends,
}

pub(crate) fn load(f: Input, src: &Source) -> Result<Jacobian, Diagnostic> {
    let chain = robot_chain(src, &f.robot)?;
    if chain.variables().is_empty() {
        return Err(src
            .error(
                0..0,
                "the robot has no joint variable: its Jacobian has no column",
            )
            .field("robot.links")
            .expected("at least one revolute or prismatic joint"));
    }
    let ends = robot_ends(src, &f.robot, &chain)?;
    Ok(Jacobian {
        robot: f.robot.name,
        chain,
        ends,
    })
}
