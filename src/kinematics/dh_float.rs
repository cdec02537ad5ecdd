//! A DH chain in floating point, built with nalgebra from each link's table row (rotations and
//! translations, not the symbolic link matrix): the independent side of the forward-kinematics
//! checks, and the forward kinematics of the numeric solver
//! ([`numeric_ik`](crate::kinematics::numeric_ik)).

use nalgebra::{Matrix4, Rotation3, Translation3, Vector3};

use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::{Chain, Convention, Link};

/// One link's transform computed numerically with nalgebra from its table row.
pub(crate) fn numeric_link(
    l: &Link,
    convention: Convention,
    value: &dyn Fn(&Symbol) -> f64,
) -> Matrix4<f64> {
    let (a, d) = (l.a.eval(value), l.d.eval(value));
    let (theta, alpha) = (l.theta.eval(value), l.alpha.eval(value));
    let rz = Rotation3::from_axis_angle(&Vector3::z_axis(), theta).to_homogeneous();
    let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), alpha).to_homogeneous();
    let tz = Translation3::new(0.0, 0.0, d).to_homogeneous();
    let tx = Translation3::new(a, 0.0, 0.0).to_homogeneous();
    match convention {
        Convention::Standard => rz * tz * tx * rx,
        Convention::Modified => rx * tx * rz * tz,
    }
}

/// The chain's transform computed numerically with nalgebra, link by link.
pub fn numeric_chain(chain: &Chain, value: &dyn Fn(&Symbol) -> f64) -> Matrix4<f64> {
    let mut t = Matrix4::identity();
    for l in &chain.links {
        t *= numeric_link(l, chain.convention, value);
    }
    t
}
