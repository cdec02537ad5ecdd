//! Convention conversion of a dh-forward problem: its DH table.

use super::DhForward;
use crate::kinds::kind::{Converted, DhTable};

impl Converted for DhForward {
    fn dh_table(&self) -> DhTable<'_> {
        DhTable {
            chain: &self.chain,
            ends: &self.ends,
            bodies: None,
        }
    }
}
