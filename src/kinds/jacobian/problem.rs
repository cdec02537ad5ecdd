//! A loaded jacobian problem, apart from its input (so that what derives and checks it need
//! not import the reading of the file).

use crate::kinematics::dh::{Chain, Ends};

/// A loaded jacobian problem.
#[derive(Clone, Debug)]
pub struct Jacobian {
    pub(crate) robot: Option<String>,
    pub chain: Chain,
    /// The base and tool frames: J is the tool frame origin's, in the world frame.
    pub ends: Ends,
    /// The configuration, the lengths' numbers, and the rates, twist and wrench asked for.
    pub(crate) motion: super::motion::Motion,
}
