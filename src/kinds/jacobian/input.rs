//! The strict input of a jacobian file (the `[robot]` table of dh-forward) and its checks.

use serde::Deserialize;

use crate::kinds::common::robot::{Robot, robot_chain, robot_ends};
use crate::problem::diag::{Diagnostic, Source};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Input {
    robot: Robot,
    at: Option<toml::Spanned<std::collections::BTreeMap<String, toml::Spanned<String>>>>,
    values: Option<std::collections::BTreeMap<String, toml::Spanned<String>>>,
    joint_rates: Option<toml::Spanned<super::motion::RatesIn>>,
    twist: Option<toml::Spanned<super::motion::TwistIn>>,
    wrench: Option<toml::Spanned<super::motion::WrenchIn>>,
}

pub(crate) use super::problem::Jacobian;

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
    let motion = super::motion::load(
        src,
        &chain,
        super::motion::MotionIn {
            at: f.at,
            values: f.values,
            joint_rates: f.joint_rates,
            twist: f.twist,
            wrench: f.wrench,
        },
    )?;
    let p = Jacobian {
        robot: f.robot.name,
        chain,
        ends,
        motion,
    };
    super::velocity::check_twist(&p, src)?;
    Ok(p)
}
