//! Property tests: random chains (both conventions, every joint type, twists from multiples of
//! 15° and symbolic, offsets, negated joints): the compacted form equals the canonical product
//! exactly and agrees with nalgebra numerically (`verify_forward` does both).

use kinematex::algebra::lower::{angle, value};
use kinematex::kinematics::dh::{Chain, Convention, Joint, Link};
use kinematex::verify::verify_forward;
use proptest::prelude::*;

#[derive(Debug, Clone)]
struct Row {
    joint: u8,
    twist: i64,
    symbolic_twist: bool,
    offset: i64,
    negate: bool,
    a_zero: bool,
    d_zero: bool,
}

fn row() -> impl Strategy<Value = Row> {
    (
        0u8..3,
        -12i64..12,
        proptest::bool::weighted(0.15),
        -6i64..6,
        any::<bool>(),
        any::<bool>(),
        any::<bool>(),
    )
        .prop_map(
            |(joint, twist, symbolic_twist, offset, negate, a_zero, d_zero)| Row {
                joint,
                twist,
                symbolic_twist,
                offset,
                negate,
                a_zero,
                d_zero,
            },
        )
}

fn build(rows: &[Row], modified: bool) -> Chain {
    let links = rows
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let i = i + 1;
            let joint = [Joint::Revolute, Joint::Prismatic, Joint::Fixed][r.joint as usize];
            let alpha = if r.symbolic_twist {
                format!("alpha{i}")
            } else {
                format!("{}deg", r.twist * 15)
            };
            let a = if r.a_zero {
                "0".to_string()
            } else {
                format!("a{i}")
            };
            let sign = if r.negate { "-" } else { "" };
            let offset = format!("{}deg", r.offset * 15);
            let (d, theta) = match joint {
                Joint::Revolute => (
                    if r.d_zero {
                        "0".into()
                    } else {
                        format!("d{i}")
                    },
                    format!("{sign}q{i} + {offset}"),
                ),
                Joint::Prismatic => (format!("{sign}q{i} + 1/2"), offset),
                Joint::Fixed => (
                    if r.d_zero {
                        "0".into()
                    } else {
                        format!("d{i}")
                    },
                    offset,
                ),
            };
            Link::new(
                joint,
                value(&a).unwrap(),
                angle(&alpha).unwrap(),
                value(&d).unwrap(),
                angle(&theta).unwrap(),
            )
            .unwrap()
        })
        .collect();
    Chain {
        convention: if modified {
            Convention::Modified
        } else {
            Convention::Standard
        },
        links,
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 40, ..ProptestConfig::default() })]

    #[test]
    fn compacted_equals_canonical_and_numeric(rows in proptest::collection::vec(row(), 1..=8), modified in any::<bool>()) {
        let chain = build(&rows, modified);
        match chain.forward() {
            Ok(f) => {
                let v = verify_forward(&chain, &f);
                prop_assert!(v.is_ok(), "{:?}", v);
            }
            // Refused by the documented budget, never by running out of memory.
            Err(e) => prop_assert!(e.to_string().contains("too large"), "{}", e),
        }
    }
}
