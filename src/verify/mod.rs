//! Every derived result is checked twice: exactly (its canonical form equals the canonical form
//! of the product) and numerically, by computing the same quantity independently with nalgebra
//! from the numeric inputs at sampled values, to [`TOLERANCE`] relative.
//!
//! The numeric check scales with the evaluation's condition: the nalgebra chain carries a
//! running bound on its rounding error (norm-wise, linear in the chain's length), which is added
//! to the tolerance; and where the closed form evaluated in f64 disagrees (cancellation in
//! cos(10θ) written in powers of cos θ, or the rounding of a 500-term angle sum), it is
//! evaluated again exactly at the same sampled values (`eval_exactly`) before a verdict.
//! Values beyond the f64 range are refused ([`VerifyError::OutOfRange`]), not compared.
//!
//! The checks every kind uses live here: the exact comparisons and their `Tally`, the
//! sampling, the nalgebra [`models`], the forward-kinematics checks of a DH chain
//! ([`verify_forward`]), of inverse-kinematics solutions (`verify_ik`), of a Jacobian
//! (`finite_differences`) and of a shared form ([`share_proven`]). Each tolerance is a
//! constant here, and a page states it with [`tolerance_tex`], never as typed text.

pub(crate) mod answer;
mod compare;
pub mod dynamics;
mod exact;
mod finite_difference;
mod forward;
mod identity;
mod ik;
pub mod models;
pub(crate) mod numeric;
mod report;
pub(crate) mod rounding;
mod sample;
mod shared;
mod tally;

pub(crate) use compare::matrix_difference;
pub(crate) use exact::exact;
pub(crate) use finite_difference::{determinant, finite_differences};
pub use forward::{verify_forward, verify_shown, verify_world};
pub(crate) use identity::identities;
pub(crate) use ik::{Target, verify_ik, verify_pose};
pub use sample::{Sampler, chain_symbols, lookup, sample_values, symbols_of};
pub use shared::share_proven;
pub(crate) use shared::share_proven_in;
pub(crate) use tally::Tally;

pub use report::{
    FD_TOLERANCE, FK_TOLERANCE, SAMPLES, TOLERANCE, Values, Verification, VerifyError,
    tolerance_tex,
};
