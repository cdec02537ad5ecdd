//! The checks of a DH chain's forward kinematics: ⁰T_n, each link matrix and each partial
//! product shown, exactly in the chain's angle basis and numerically against the nalgebra chain
//! ([`numeric_link`]), with a tolerance grown by the chain's rounding bound.

use nalgebra::Matrix4;

use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::{Chain, Convention, Ends, Forward, Frame, Link, World};
use crate::kinematics::dh_float::{numeric_frame, numeric_link};

use super::exact::exact;
use super::numeric::U;
use super::numeric::{judge, relative_error};
use super::report::{TOLERANCE, Verification, VerifyError};
use super::rounding::{angle_error, eval_bounded};
use super::sample::{Sampler, chain_symbols, lookup, sample_values};

/// The chain's transform computed with nalgebra, with first-order bounds on the rounding error
/// of any rotation entry and of any position entry. The bounds are norm-wise (Frobenius) and
/// grow linearly with the chain's length: R′ = R·R_A adds the error of R_A and the product's
/// rounding; p′ = R·p_A + p adds the rotation error times |p_A| and the rounding.
pub(crate) fn numeric_chain_bounded(
    links: &[Link],
    convention: Convention,
    value: &dyn Fn(&Symbol) -> f64,
) -> (Matrix4<f64>, f64, f64) {
    let gamma = |k: f64| k * U / (1.0 - k * U);
    let mut t: Matrix4<f64> = Matrix4::identity();
    let (mut fr, mut fp) = (0.0f64, 0.0f64);
    for l in links {
        let a = numeric_link(l, convention, value);
        let arg = angle_error(&l.theta, value) + angle_error(&l.alpha, value);
        // A link's entries: products of two or three sines and cosines, times a or d.
        let ea_r = 8.0 * U + 2.0 * arg;
        let pa = (a[(0, 3)].powi(2) + a[(1, 3)].powi(2) + a[(2, 3)].powi(2)).sqrt();
        let ea_p = pa * (ea_r + 8.0 * U);
        let p = (t[(0, 3)].powi(2) + t[(1, 3)].powi(2) + t[(2, 3)].powi(2)).sqrt();
        fp += fr * pa + 3f64.sqrt() * ea_p + gamma(4.0) * (3.0 * pa + 2.0 * p);
        fr += 3.0 * ea_r + 3.0 * gamma(3.0);
        t *= a;
    }
    (t, fr, fp)
}

/// The scale of each entry of a homogeneous transform: 1 for the rotation and the last row,
/// the chain's length (Σ|a| + |d| at the sample) for the position.
fn entry_scale(i: usize, j: usize, length: f64) -> f64 {
    if j == 3 && i < 3 { length } else { 1.0 }
}

/// The tolerance an entry is held to: [`TOLERANCE`] relative, plus twice the rounding bound of
/// the evaluations relative to the entry's size (the denominator of [`relative_error`]).
fn allowed(numeric: f64, scale: f64, bound: f64) -> f64 {
    TOLERANCE + 2.0 * bound / numeric.abs().max(1e-3 * scale).max(f64::MIN_POSITIVE)
}

/// A frame's transform computed with nalgebra, with a bound on the rounding error of its
/// rotation entries and its translation's length.
fn numeric_frame_bounded(f: &Frame, value: &dyn Fn(&Symbol) -> f64) -> (Matrix4<f64>, f64, f64) {
    let m = numeric_frame(f, value);
    let arg = match &f.spec {
        crate::kinematics::dh::FrameSpec::XyzRpy { rpy, .. } => {
            rpy.iter().map(|a| angle_error(a, value)).sum::<f64>()
        }
        crate::kinematics::dh::FrameSpec::Matrix(_) => 0.0,
    };
    let p = (m[(0, 3)].powi(2) + m[(1, 3)].powi(2) + m[(2, 3)].powi(2)).sqrt();
    (m, 16.0 * U + 3.0 * arg, p)
}

/// The whole transform base·(the first links)·tool computed with nalgebra, with the bounds of
/// [`numeric_chain_bounded`] carried through the two ends: T′ = T·E adds E's rotation error and
/// the rotation error times |p_E|; T″ = B·T′ adds B's rotation error times |p′|.
fn numeric_world_bounded(
    links: &[Link],
    convention: Convention,
    ends: &Ends,
    value: &dyn Fn(&Symbol) -> f64,
) -> (Matrix4<f64>, f64, f64) {
    let gamma = |k: f64| k * U / (1.0 - k * U);
    let (mut t, mut fr, mut fp) = numeric_chain_bounded(links, convention, value);
    let norm_p =
        |t: &Matrix4<f64>| (t[(0, 3)].powi(2) + t[(1, 3)].powi(2) + t[(2, 3)].powi(2)).sqrt();
    if let Some(tool) = &ends.tool {
        let (e, er, pe) = numeric_frame_bounded(tool, value);
        let p = norm_p(&t);
        fp += fr * pe + 3f64.sqrt() * er * pe + gamma(4.0) * (3.0 * pe + 2.0 * p);
        fr += 3.0 * er + 3.0 * gamma(3.0);
        t *= e;
    }
    if let Some(base) = &ends.base {
        let (b, br, pb) = numeric_frame_bounded(base, value);
        let p = norm_p(&t);
        fp += br * p + gamma(4.0) * (3.0 * p + 2.0 * pb);
        fr += 3.0 * br + 3.0 * gamma(3.0);
        t = b * t;
    }
    (t, fr, fp)
}

/// Every symbol of a chain and its ends (sorted), and those that are angles.
pub(crate) fn world_symbols(chain: &Chain, ends: &Ends) -> (Vec<Symbol>, Vec<Symbol>) {
    let (mut symbols, mut angles) = chain_symbols(chain);
    if !ends.is_empty() {
        let (s, a) = ends.symbols();
        symbols.extend(s);
        angles.extend(a);
        symbols.sort();
        symbols.dedup();
    }
    (symbols, angles)
}

/// Compares ⁰T (exact, evaluated) with the nalgebra chain of the first `links` links at every
/// sample; returns the largest relative difference and the largest tolerance that was needed
/// beyond [`TOLERANCE`] (or [`TOLERANCE`]).
fn numeric_prefix(
    chain: &Chain,
    links: usize,
    closed: &Matrix<Expr>,
    seed: u64,
) -> Result<(f64, f64), VerifyError> {
    numeric_prefix_world(chain, &Ends::default(), links, closed, seed)
}

/// As [`numeric_prefix`], with the chain between its base and tool frames (built with nalgebra
/// from their xyz and roll–pitch–yaw, see [`numeric_frame`]).
fn numeric_prefix_world(
    chain: &Chain,
    ends: &Ends,
    links: usize,
    closed: &Matrix<Expr>,
    seed: u64,
) -> Result<(f64, f64), VerifyError> {
    let (symbols, angles) = world_symbols(chain, ends);
    let mut rng = Sampler::new(seed);
    let mut max_error: f64 = 0.0;
    let mut tolerance = TOLERANCE;
    for sample in 0..super::sample::sample_count(&symbols) {
        let values = sample_values(&symbols, &angles, &mut rng);
        let value = lookup(&values);
        let (num, fr, fp) =
            numeric_world_bounded(&chain.links[..links], chain.convention, ends, &value);
        let frame_length = |f: &Option<Frame>| {
            f.as_ref().map_or(0.0, |f| {
                let m = numeric_frame(f, &value);
                m[(0, 3)].abs() + m[(1, 3)].abs() + m[(2, 3)].abs()
            })
        };
        let length: f64 = chain.links[..links]
            .iter()
            .map(|l| l.a.eval(&value).abs() + l.d.eval(&value).abs())
            .sum::<f64>()
            + frame_length(&ends.base)
            + frame_length(&ends.tool);
        let out_of_range = |what: String| VerifyError::OutOfRange { what, sample };
        if !length.is_finite() || num.iter().any(|x| !x.is_finite()) {
            return Err(out_of_range("the chain computed with nalgebra".into()));
        }
        for i in 0..4 {
            for j in 0..4 {
                let scale = entry_scale(i, j, length);
                let bound = if j == 3 && i < 3 { fp } else { fr };
                let mut allow = allowed(num[(i, j)], scale, bound);
                let mut exact = closed.get(i, j).eval(&value);
                let mut error = relative_error(exact, num[(i, j)], scale);
                if error > allow {
                    // f64 cannot decide: the closed form again in double-double, with the
                    // bound on its own error added to the allowance.
                    let b = eval_bounded(closed.get(i, j), &value);
                    exact = b.value;
                    (error, allow) = judge(b.value, b.bound, num[(i, j)], bound, scale);
                }
                if !exact.is_finite() {
                    return Err(out_of_range(format!("entry ({}, {})", i + 1, j + 1)));
                }
                if error > allow {
                    return Err(VerifyError::Numeric {
                        row: i + 1,
                        col: j + 1,
                        sample,
                        error,
                    });
                }
                if error > TOLERANCE {
                    tolerance = tolerance.max(allow);
                }
                max_error = max_error.max(error);
            }
        }
    }
    Ok((max_error, tolerance))
}

/// Both checks of a chain's forward kinematics.
pub fn verify_forward(chain: &Chain, fwd: &Forward) -> Result<Verification, VerifyError> {
    let closed = fwd.transform();
    // Compared in the chain's angle basis, where the product is small (see kinematics::basis).
    let in_basis = closed.map(|e| fwd.basis.to_basis(e));
    let (exact_entries, canonical_terms) = exact(&in_basis, &fwd.canonical_basis)?;
    let (max_error, tolerance) =
        numeric_prefix(chain, chain.links.len(), closed, 0x6B69_6E65_6D61_7465)?;
    Ok(Verification {
        exact_entries,
        canonical_terms,
        numeric_samples: super::sample::sample_count(&chain_symbols(chain).0),
        printed: 0,
        tolerance,
        max_error,
    })
}

/// Both checks of the whole transform T = base·⁰T_n·tool and of the base and tool matrices a
/// page shows: exactly (T's textbook form against the product of the canonical factors in the
/// chain's angle basis, each end's textbook form against its expanded matrix) and numerically
/// (against nalgebra's chain between the ends built from xyz and roll–pitch–yaw). Adds to `v`;
/// nothing to do without ends.
pub fn verify_world(
    chain: &Chain,
    ends: &Ends,
    fwd: &Forward,
    world: &World,
    v: &mut Verification,
) -> Result<(), VerifyError> {
    if ends.is_empty() {
        return Ok(());
    }
    let in_basis = world.transform.map(|e| fwd.basis.to_basis(e));
    let (entries, terms) = exact(&in_basis, &world.canonical_basis)?;
    let (e, t) = numeric_prefix_world(
        chain,
        ends,
        chain.links.len(),
        &world.transform,
        0x77_6F72_6C64,
    )?;
    v.exact_entries += entries;
    v.canonical_terms += terms;
    v.max_error = v.max_error.max(e);
    v.tolerance = v.tolerance.max(t);
    let none = Chain {
        convention: chain.convention,
        links: Vec::new(),
    };
    let pairs = [
        (
            &ends.base,
            &world.base,
            Ends {
                base: ends.base.clone(),
                tool: None,
            },
            0x6261_7365u64,
        ),
        (
            &ends.tool,
            &world.tool,
            Ends {
                base: None,
                tool: ends.tool.clone(),
            },
            0x746F_6F6Cu64,
        ),
    ];
    for (frame, shown, alone, seed) in pairs {
        let (Some(f), Some(m)) = (frame, shown) else {
            continue;
        };
        let (entries, terms) = exact(m, &f.matrix().expand().map_err(VerifyError::TooLarge)?)?;
        let (e, t) = numeric_prefix_world(&none, &alone, 0, m, seed)?;
        v.exact_entries += entries;
        v.canonical_terms += terms;
        v.max_error = v.max_error.max(e);
        v.tolerance = v.tolerance.max(t);
    }
    Ok(())
}

/// Both checks of the matrices a page shows besides ⁰T_n: each A_i in textbook form (exactly
/// against the expanded link matrix, numerically against nalgebra's link) and each partial
/// product ⁰T_i shown (in the basis, and against nalgebra's prefix product). Adds to `v`.
pub fn verify_shown(
    chain: &Chain,
    fwd: &Forward,
    partials: &[(usize, Matrix<Expr>)],
    v: &mut Verification,
) -> Result<(), VerifyError> {
    for (k, (a, link)) in fwd.links.iter().zip(&chain.links).enumerate() {
        let (entries, terms) = exact(
            a,
            &link
                .matrix(chain.convention)
                .expand()
                .map_err(VerifyError::TooLarge)?,
        )?;
        let one = Chain {
            convention: chain.convention,
            links: vec![link.clone()],
        };
        let (e, t) = numeric_prefix(&one, 1, a, 0x6C69_6E6B + k as u64)?;
        v.exact_entries += entries;
        v.canonical_terms += terms;
        v.max_error = v.max_error.max(e);
        v.tolerance = v.tolerance.max(t);
    }
    for (i, m) in partials {
        let in_basis = m.map(|e| fwd.basis.to_basis(e));
        let (entries, terms) = exact(&in_basis, &fwd.partials[i - 1])?;
        let (e, t) = numeric_prefix(chain, *i, m, 0x7061_7274 + *i as u64)?;
        v.exact_entries += entries;
        v.canonical_terms += terms;
        v.max_error = v.max_error.max(e);
        v.tolerance = v.tolerance.max(t);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::{angle, value};
    use crate::kinematics::dh::{Joint, Link};

    fn arm(a1: &str) -> Chain {
        let link = |a: &str, alpha: &str, theta: &str| {
            Link::new(
                Joint::Revolute,
                value(a).unwrap(),
                angle(alpha).unwrap(),
                value("0").unwrap(),
                angle(theta).unwrap(),
            )
            .unwrap()
        };
        Chain {
            convention: Convention::Standard,
            links: vec![link(a1, "90deg", "q1"), link("L2", "0", "q2")],
        }
    }

    #[test]
    fn a_wrong_entry_fails_both_checks() {
        let chain = arm("L1");
        let fwd = chain.forward().unwrap();
        let good = fwd.transform().clone();
        // r11 off by a small multiple of a parameter: neither check may let it through.
        let mut rows = good.to_rows();
        rows[0][0] = Expr::add(vec![
            rows[0][0].clone(),
            Expr::mul(vec![
                Expr::Num(crate::algebra::number::Number::ratio(1, 1_000_000)),
                Expr::param("L2"),
            ]),
        ]);
        let bad = Matrix::from_rows(rows);
        let in_basis = bad.map(|e| fwd.basis.to_basis(e));
        assert_eq!(
            exact(&in_basis, &fwd.canonical_basis),
            Err(VerifyError::Exact { row: 1, col: 1 })
        );
        assert!(matches!(
            numeric_prefix(&chain, 2, &bad, 1),
            Err(VerifyError::Numeric { row: 1, col: 1, .. })
        ));
        assert!(numeric_prefix(&chain, 2, &good, 1).is_ok());
    }

    #[test]
    fn high_multiples_in_twists_pass_and_a_wrong_entry_fails() {
        // Twists of 11γ and 17β: the closed form's entries expand in powers of cos γ and
        // cos β; the bound of their evaluation lets the true form through and no more.
        let link = |a: &str, alpha: &str, theta: &str| {
            Link::new(
                Joint::Revolute,
                value(a).unwrap(),
                angle(alpha).unwrap(),
                value("0").unwrap(),
                angle(theta).unwrap(),
            )
            .unwrap()
        };
        let chain = Chain {
            convention: Convention::Standard,
            links: vec![link("L1", "11*gamma", "q1"), link("L2", "17*beta", "q2")],
        };
        let fwd = chain.forward().unwrap();
        let v = verify_forward(&chain, &fwd).unwrap();
        assert!(v.tolerance < 1e-9, "{}", v.tolerance);
        for (i, j, bad) in [(2, 2, "1/1000000000"), (0, 3, "L2/1000000000")] {
            let mut rows = fwd.transform().to_rows();
            rows[i][j] = Expr::add(vec![rows[i][j].clone(), value(bad).unwrap()]);
            assert!(
                matches!(
                    numeric_prefix(&chain, 2, &Matrix::from_rows(rows), 4),
                    Err(VerifyError::Numeric { row, col, .. }) if (row, col) == (i + 1, j + 1)
                ),
                "entry ({i}, {j})"
            );
        }
    }

    fn ends(roll: &str, pitch: &str, yaw: &str) -> Ends {
        Ends {
            base: Some(Frame::xyz_rpy(
                [
                    value("0.2").unwrap(),
                    value("-1").unwrap(),
                    value("h").unwrap(),
                ],
                [
                    angle(roll).unwrap(),
                    angle(pitch).unwrap(),
                    angle(yaw).unwrap(),
                ],
            )),
            tool: Some(Frame::xyz_rpy(
                [
                    value("0").unwrap(),
                    value("0").unwrap(),
                    value("d6").unwrap(),
                ],
                [
                    angle("gamma").unwrap(),
                    angle("0").unwrap(),
                    angle("-30deg").unwrap(),
                ],
            )),
        }
    }

    #[test]
    fn the_whole_transform_is_checked_against_nalgebras_frames() {
        let chain = arm("L1");
        let fwd = chain.forward().unwrap();
        let good = ends("20deg", "-50deg", "110deg");
        let world = fwd.world(&good).unwrap();
        let mut v = verify_forward(&chain, &fwd).unwrap();
        let before = v.exact_entries;
        verify_world(&chain, &good, &fwd, &world, &mut v).unwrap();
        // T, the base and the tool: 16 entries each.
        assert_eq!(v.exact_entries, before + 48);
        // A world built with roll and yaw swapped (Rx·Ry·Rz read for Rz·Ry·Rx) is a different
        // transform: nalgebra's independent frames catch it.
        let swapped = fwd.world(&ends("110deg", "-50deg", "20deg")).unwrap();
        assert!(matches!(
            numeric_prefix_world(&chain, &good, 2, &swapped.transform, 5),
            Err(VerifyError::Numeric { .. })
        ));
        // A small error in one position entry is found at its place.
        let mut rows = world.transform.to_rows();
        rows[2][3] = Expr::add(vec![rows[2][3].clone(), value("d6/1000000").unwrap()]);
        let bad = Matrix::from_rows(rows);
        assert!(matches!(
            numeric_prefix_world(&chain, &good, 2, &bad, 6),
            Err(VerifyError::Numeric { row: 3, col: 4, .. })
        ));
        let in_basis = bad.map(|e| fwd.basis.to_basis(e));
        assert_eq!(
            exact(&in_basis, &world.canonical_basis),
            Err(VerifyError::Exact { row: 3, col: 4 })
        );
    }

    #[test]
    fn a_large_translation_does_not_hide_a_rotation_error() {
        // With a link of 10^40 the old whole-matrix scale would have passed any rotation.
        let chain = arm("1e40");
        let fwd = chain.forward().unwrap();
        let mut rows = fwd.transform().to_rows();
        rows[1][1] = Expr::add(vec![
            rows[1][1].clone(),
            Expr::Num(crate::algebra::number::Number::ratio(1, 1000)),
        ]);
        let bad = Matrix::from_rows(rows);
        assert!(matches!(
            numeric_prefix(&chain, 2, &bad, 2),
            Err(VerifyError::Numeric { row: 2, col: 2, .. })
        ));
        assert!(verify_forward(&chain, &fwd).is_ok());
    }

    fn planar(n: usize) -> Chain {
        let links = (1..=n)
            .map(|k| {
                Link::new(
                    Joint::Revolute,
                    value(&format!("L{k}")).unwrap(),
                    angle("0").unwrap(),
                    value("0").unwrap(),
                    angle(&format!("t{k}")).unwrap(),
                )
                .unwrap()
            })
            .collect();
        Chain {
            convention: Convention::Standard,
            links,
        }
    }

    #[test]
    fn long_chains_verify_and_still_catch_an_error() {
        // A planar 500R: f64 rounding of the 500-term angle sums and of nalgebra's 500
        // products exceeds 1e-12 relative; the grown tolerance and the exact re-evaluation
        // must let the right result through and still stop a wrong one.
        let chain = planar(360);
        let fwd = chain.forward().unwrap();
        let v = verify_forward(&chain, &fwd).unwrap();
        assert!(
            v.tolerance >= TOLERANCE && v.tolerance < 1e-9,
            "{}",
            v.tolerance
        );
        for (i, j, bad) in [(0, 1, "1/1000000000"), (1, 3, "L7/10000000")] {
            let mut rows = fwd.transform().to_rows();
            rows[i][j] = Expr::add(vec![rows[i][j].clone(), value(bad).unwrap()]);
            let bad = Matrix::from_rows(rows);
            assert!(
                matches!(
                    numeric_prefix(&chain, 360, &bad, 3),
                    Err(VerifyError::Numeric { row, col, .. }) if (row, col) == (i + 1, j + 1)
                ),
                "entry ({i}, {j})"
            );
        }
    }

    #[test]
    fn the_bound_grows_linearly_with_the_chain() {
        let value = |_: &Symbol| 0.7;
        let (_, r10, p10) = numeric_chain_bounded(&planar(10).links, Convention::Standard, &value);
        let (_, r500, p500) =
            numeric_chain_bounded(&planar(500).links, Convention::Standard, &value);
        assert!(
            r10 > 0.0 && r500 < 51.0 * r10 && r500 > 49.0 * r10,
            "{r10} {r500}"
        );
        assert!(p500 > p10 && p500 < 1e-9, "{p10} {p500}");
    }

    #[test]
    fn values_beyond_floating_point_are_refused() {
        let chain = arm("1e40^8");
        let fwd = chain.forward().unwrap();
        assert!(matches!(
            verify_forward(&chain, &fwd),
            Err(VerifyError::OutOfRange { .. })
        ));
    }
}
