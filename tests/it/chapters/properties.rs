//! Properties of 2D transforms over random parameters: a composite equals its parts applied in
//! order (exactly, and against nalgebra), and a reflection in a line undoes itself.

use kinematex::Matrix;
use kinematex::Poly;
use kinematex::algebra::expr::Expr;
use kinematex::algebra::lower::{angle, value};
use kinematex::kinematics::transform2d::{Mirror, Op, Sense, Turn, column, composite};
use kinematex::verify::models::op2d;
use proptest::prelude::*;

fn num(n: i64, d: i64) -> Expr {
    value(&format!("{n}/{d}")).unwrap()
}

fn pivot() -> impl Strategy<Value = Option<[Expr; 2]>> {
    prop_oneof![
        Just(None),
        (-5i64..5, -5i64..5).prop_map(|(x, y)| Some([num(x, 1), num(y, 2)]))
    ]
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        (-9i64..9, -9i64..9).prop_map(|(x, y)| Op::Translate {
            dx: num(x, 1),
            dy: num(y, 3)
        }),
        (-24i64..24, any::<bool>(), pivot()).prop_map(|(k, cw, about)| Op::Rotate {
            turn: Turn::Angle(angle(&format!("{}deg", 15 * k)).unwrap()),
            sense: if cw {
                Sense::Clockwise
            } else {
                Sense::Anticlockwise
            },
            about,
        }),
        (1i64..6, 1i64..6, pivot()).prop_map(|(a, b, about)| Op::Scale {
            sx: num(a, 2),
            sy: num(-b, 3),
            about
        }),
        (-4i64..4, -4i64..4).prop_map(|(a, b)| Op::Shear {
            x: Some(num(a, 2)),
            y: (b != 0).then(|| num(b, 1))
        }),
        (0usize..5).prop_map(|k| Op::Reflect(
            [
                Mirror::XAxis,
                Mirror::YAxis,
                Mirror::Origin,
                Mirror::YEqualsX,
                Mirror::YEqualsMinusX
            ][k]
                .clone()
        )),
        (-5i64..5, 1i64..5, -5i64..5).prop_map(|(a, b, c)| Op::Reflect(Mirror::Line {
            a: num(a, 1),
            b: num(b, 1),
            c: num(c, 1)
        })),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn composite_equals_the_parts_applied_in_order(ops in prop::collection::vec(op(), 1..5), x in -9i64..9, y in -9i64..9) {
        let p = column(&[num(x, 1), num(y, 2)]).unwrap();
        let mut stepwise = p.clone();
        let mut numeric = nalgebra::Matrix3::identity();
        for o in &ops {
            stepwise = o.canonical().unwrap().mul(&stepwise).unwrap();
            numeric = op2d(o, &|_| f64::NAN) * numeric;
        }
        let m = composite(&ops).unwrap();
        prop_assert_eq!(m.mul(&p).unwrap(), stepwise);
        for i in 0..3 {
            for j in 0..3 {
                let e = m.get(i, j).eval(&|_| f64::NAN);
                prop_assert!((e - numeric[(i, j)]).abs() <= 1e-12 * numeric.abs().max().max(1.0), "({}, {})", i, j);
            }
        }
    }

    #[test]
    fn reflection_in_a_line_is_an_involution(a in -9i64..9, b in -9i64..9, c in -9i64..9, d in 1i64..4) {
        prop_assume!(a != 0 || b != 0);
        let r = Op::Reflect(Mirror::Line { a: num(a, d), b: num(b, 1), c: num(c, d) });
        let m = r.canonical().unwrap();
        prop_assert_eq!(m.mul(&m).unwrap(), Matrix::<Poly>::identity(3));
    }
}
