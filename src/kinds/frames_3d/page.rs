//! The worked solution of a frames-3d problem: the motions and ¹T₂, the rotation from dot
//! products on request, the inverse ²T₁ = [Rᵀ −Rᵀd; 0 1], points mapped both ways (with the
//! notes' answers compared) and free vectors against position vectors.

use crate::kinds::kind::Presented;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::kinds::frames_3d::input::Frames3d;
use crate::kinds::frames_3d::derive::{Framed, problem_exprs};
use crate::kinds::frames_3d::dot_products;
use crate::kinds::frames_3d::points::{by_hand, ijk, point_blocks};
use crate::kinds::hand;
use crate::kinds::kind::Derivation;
use crate::kinematics::frames::Motion;
use crate::kinematics::rotation::Axes;
use crate::print::latex::Legend;
use crate::solution::present::{
    approx_matrix, column as column_tex, matrix, tex, verification_blocks,
};
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Step, legend_step};

fn motion_name(m: &Motion, lg: &Legend) -> String {
    match m {
        Motion::Translate(d) => format!(
            "\\mathrm{{Trans}}({}, {}, {})",
            tex(&d[0], lg),
            tex(&d[1], lg),
            tex(&d[2], lg)
        ),
        Motion::Rotate(a, f) => format!("\\mathrm{{Rot}}({}, {})", a.name(), f.latex()),
    }
}

/// The sentence that opens the page: how many motions make frame {2}.
fn motions_intro(n: usize) -> Words {
    Words::new(Msg::FrMotionsIntro).count("n", n)
}

/// Writes up a derived frames-3d problem.
pub(crate) fn present(p: &Frames3d, d: &Derivation<Framed>) -> Presented {
    let r = &d.result;
    let n = p.motions.len();
    let motion_mats: Vec<Matrix<Expr>> = p.motions.iter().map(|m| m.matrix()).collect();
    let exprs = problem_exprs(p);
    let mut all: Vec<&Expr> = exprs.iter().collect();
    all.extend(r.transform.entries());
    all.extend(r.inverse.entries());
    let lg = Legend::for_exprs(all);
    let mut steps = Vec::new();

    // 1. The motions and ¹T₂.
    let mut blocks = vec![Block::Text(motions_intro(n))];
    for (k, (m, h)) in p.motions.iter().zip(&motion_mats).enumerate() {
        blocks.push(Block::Math(format!(
            "H_{{{}}} = {} = {}",
            k + 1,
            motion_name(m, &lg),
            matrix(h, &lg)
        )));
        if let Motion::Rotate(_, f) = m {
            blocks.extend(hand::special_values(f, &lg));
        }
    }
    let order: Vec<String> = match p.axes {
        Axes::Fixed => (1..=n).rev().map(|k| format!("H_{{{k}}}")).collect(),
        Axes::Moving => (1..=n).map(|k| format!("H_{{{k}}}")).collect(),
    };
    if n > 1 {
        let msg = match p.axes {
            Axes::Fixed => Msg::FrFixedRule,
            Axes::Moving => Msg::FrMovingRule,
        };
        blocks.push(Block::Text(
            Words::new(msg).with("order", order.join("\\thinspace ")),
        ));
    }
    blocks.push(Block::Text(Words::new(Msg::FrHtm)));
    blocks.push(Block::Math(format!(
        "{{}}^{{1}}T_{{2}} = {} = {}",
        order.join("\\,"),
        matrix(&r.transform, &lg)
    )));
    if let Some(a) = approx_matrix(&r.transform) {
        blocks.push(Block::Math(format!("{{}}^{{1}}T_{{2}} \\approx {a}")));
    }
    blocks.push(super::figure::frames_block(p));
    steps.push(Step {
        heading: Words::new(Msg::FrFrame),
        blocks,
    });

    // 2. The rotation from dot products.
    if let Some(dots) = &r.dot_products {
        steps.push(dot_products::step(dots, &lg));
    }

    // 3. The inverse.
    steps.push(Step {
        heading: Words::new(Msg::FrInverse),
        blocks: vec![
            Block::Text(Words::new(Msg::FrInverseRule)),
            Block::Math(format!(
                "R^{{T}} = {}, \\quad -R^{{T}} d = {}",
                matrix(&r.rotation_t, &lg),
                column_tex(&r.minus_rt_d, &lg)
            )),
            Block::Math(format!(
                "{{}}^{{2}}T_{{1}} = \\left({{}}^{{1}}T_{{2}}\\right)^{{-1}} = {}",
                matrix(&r.inverse, &lg)
            )),
            Block::Text(Words::new(Msg::FrInverseCheck)),
        ],
    });

    // 4. Points.
    if !r.points.is_empty() {
        let mut blocks = vec![Block::Text(Words::new(Msg::FrPointsIntro))];
        for (it, mp) in p.points.iter().zip(&r.points) {
            let m = if it.given_in == 2 {
                &r.transform
            } else {
                &r.inverse
            };
            point_blocks(it, mp, m, &motion_mats, &mut blocks, &lg);
        }
        steps.push(Step {
            heading: Words::new(Msg::FrPoints),
            blocks,
        });
    }

    // 5. Vectors.
    if !r.vectors.is_empty() {
        let mut blocks = vec![Block::Text(Words::new(Msg::FrVectorsRule))];
        for (it, v) in p.vectors.iter().zip(&r.vectors) {
            let (free, pos) = (&v.free.coords, &v.position.coords);
            let (to, from) = if it.given_in == 2 { (1, 2) } else { (2, 1) };
            let tname = format!("{{}}^{{{to}}}T_{{{from}}}");
            let hom = |w: i64| {
                let mut v: Vec<Expr> = it.coords.to_vec();
                v.push(Expr::int(w));
                column_tex(&v, &lg)
            };
            let with_w = |c: &[Expr], w: i64| {
                let mut v = c.to_vec();
                v.push(Expr::int(w));
                column_tex(&v, &lg)
            };
            let name = &it.name;
            blocks.push(Block::Text(
                Words::new(Msg::FrVectorFree).with("v", name.as_str()),
            ));
            blocks.push(Block::Math(format!(
                "{{}}^{{{to}}}{name} = {tname} {} = {}",
                hom(0),
                with_w(free, 0)
            )));
            let m = if it.given_in == 2 {
                &r.transform
            } else {
                &r.inverse
            };
            let given = |w: i64| {
                let mut v: Vec<Expr> = it.coords.to_vec();
                v.push(Expr::int(w));
                v
            };
            let result = |c: &[Expr], w: i64| {
                let mut v = c.to_vec();
                v.push(Expr::int(w));
                v
            };
            if let Some(lines) = by_hand(m, &given(0), &result(free, 0), to, name, &lg) {
                blocks.push(Block::Math(lines));
            }
            blocks.push(Block::Text(
                Words::new(Msg::FrVectorPosition).with("v", name.as_str()),
            ));
            blocks.push(Block::Math(format!(
                "{{}}^{{{to}}}{name} = {tname} {} = {}",
                hom(1),
                with_w(pos, 1)
            )));
            if let Some(lines) = by_hand(m, &given(1), &result(pos, 1), to, name, &lg) {
                blocks.push(Block::Math(lines));
            }
            blocks.push(Block::Text(
                Words::new(Msg::FrVectorComponents)
                    .with("v", name.as_str())
                    .with("free", ijk(free, &lg))
                    .with("pos", ijk(pos, &lg)),
            ));
        }
        steps.push(Step {
            heading: Words::new(Msg::FrVectors),
            blocks,
        });
    }

    let entries = lg.entries();
    steps.extend(legend_step(&entries));

    // 6. The verification.
    Presented {
        steps,
        verification: verification_blocks(
            &d.verification,
            Msg::FrVerifiedExact,
            Msg::FrVerifiedNumeric,
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solution::Lang;

    #[test]
    fn one_motion_is_said_in_the_singular() {
        let one = motions_intro(1).say(Lang::En);
        assert!(one.contains("by one motion, a homogeneous"), "{one}");
        let two = motions_intro(2).say(Lang::En);
        assert!(two.contains("by 2 motions, each a homogeneous"), "{two}");
        assert!(!one.contains("(s)") && !two.contains("(s)"));
    }
}
