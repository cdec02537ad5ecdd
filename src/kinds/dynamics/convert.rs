//! Convention conversion of a dynamics problem: its DH table with the links' inertial data,
//! and its joint torques, which a conversion keeps.

use super::Dynamics;
use crate::kinds::kind::{Converted, DhTable, Kept};

impl Converted for Dynamics {
    fn dh_table(&self) -> DhTable<'_> {
        DhTable {
            chain: &self.arm.chain,
            ends: &self.arm.ends,
            bodies: Some(&self.arm.bodies),
        }
    }

    fn kept(&self) -> Result<Vec<Kept>, String> {
        let ne = crate::kinematics::dynamics::newton_euler::newton_euler(&self.arm)
            .map_err(|e| e.to_string())?;
        Ok(vec![Kept::Torques(ne.torque)])
    }
}
