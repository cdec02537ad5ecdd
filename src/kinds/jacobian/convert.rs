//! Convention conversion of a jacobian problem: its DH table, and its Jacobian, which a
//! conversion keeps.

use super::Jacobian;
use crate::kinds::kind::{Converted, DhTable, Kept};

impl Converted for Jacobian {
    fn dh_table(&self) -> DhTable<'_> {
        DhTable {
            chain: &self.chain,
            ends: &self.ends,
            bodies: None,
        }
    }

    fn kept(&self) -> Result<Vec<Kept>, String> {
        let j = crate::kinematics::jacobian::jacobian_with(&self.chain, &self.ends)
            .map_err(|e| e.to_string())?;
        // In the joint angles: two chains' angle bases may differ.
        let m = j.in_joint_angles().map_err(|e| e.to_string())?;
        Ok(vec![Kept::Matrix("Jacobian", m)])
    }
}
