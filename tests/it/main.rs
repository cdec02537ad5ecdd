//! The integration tests, one binary: each module is one feature. See tests/README.md.

mod common;
mod dh_forward;
