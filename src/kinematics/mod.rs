//! Kinematics: DH chains and their forward kinematics.

pub mod basis;
pub mod dh;
pub mod dh_float;
pub mod euler;
pub mod frames;
pub mod ik;
pub mod jacobian;
pub mod numeric_ik;
pub mod rotation;
pub mod transform2d;
