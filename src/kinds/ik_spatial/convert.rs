//! Convention conversion of an ik-spatial problem: its DH table, with the base or the tool
//! frame absorbing what is left over, and its `[target]` (the pose of the tool frame in the
//! world, which no convention moves) and `[values]` written back as they are. The converted
//! file reaches the same pose, so it has the same solutions (`tests/it/ik_spatial_convert.rs`).

use super::IkSpatial;
use crate::kinds::kind::{Converted, DhTable};

impl Converted for IkSpatial {
    const KEEPS: &'static [&'static str] = &["target", "values"];

    fn dh_table(&self) -> DhTable<'_> {
        DhTable {
            chain: &self.chain,
            ends: &self.ends,
            bodies: None,
        }
    }
}
