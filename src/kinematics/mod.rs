//! Kinematics: DH chains and their forward kinematics.

pub(crate) mod basis;
pub mod dh;
pub mod dh_float;
pub mod dynamics;
pub(crate) mod euler;
pub(crate) mod frames;
pub mod ik;
pub(crate) mod ik_spatial;
pub mod jacobian;
pub mod numeric_ik;
pub(crate) mod rotation;
pub(crate) mod singular;
pub(crate) mod trajectory;
pub mod transform2d;
pub(crate) mod velocity;
