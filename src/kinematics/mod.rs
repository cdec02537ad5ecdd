//! Kinematics: DH chains and their forward kinematics.

pub mod dh;
