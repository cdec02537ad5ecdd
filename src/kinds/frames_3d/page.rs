//! The worked solution of a frames-3d problem: the motions and ¹T₂, the rotation from dot
//! products on request, the inverse ²T₁ = [Rᵀ −Rᵀd; 0 1], points mapped both ways (with the
//! notes' answers checked) and free vectors against position vectors.

use nalgebra::DMatrix;
use serde_json::{Value, json};

use crate::kinds::kind::Worked;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::{Matrix, ProductError};
use crate::algebra::poly::Poly;
use crate::kinematics::frames::{Motion, column, compose, inverse_parts};
use crate::kinematics::rotation::{Axes, homogeneous};
use crate::print::latex::Legend;
use crate::kinds::frames_3d::input::Frames3d;
use crate::kinds::frames_3d::input::Item;
use crate::kinds::frames_3d::dot_products::dot_products;
use crate::kinds::frames_3d::points::{Mapped, ijk, point_blocks};
use crate::solution::present::{
    approx_matrix, column as column_tex, matrix, matrix_json, matrix_values, point_json, tex,
    verification_step,
};
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, SolveError, Step, legend_step};
use crate::verify::models::{dmatrix, motions as numeric_motions};
use crate::verify::{Tally, symbols_of};

fn too_large(e: impl Into<ProductError>) -> SolveError {
    SolveError::TooLarge(e.into().to_string())
}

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

/// The first three entries of a homogeneous column, textbook form.
fn xyz(c: &Matrix<Poly>) -> [Expr; 3] {
    [
        crate::algebra::compact::compact(c.get(0, 0)),
        crate::algebra::compact::compact(c.get(1, 0)),
        crate::algebra::compact::compact(c.get(2, 0)),
    ]
}

/// Derives, verifies and writes up a frames-3d problem.
pub fn solve(p: &Frames3d) -> Result<Worked, SolveError> {
    let n = p.motions.len();
    let mut exprs: Vec<Expr> = Vec::new();
    for m in &p.motions {
        exprs.extend(m.matrix().entries().cloned());
    }
    for it in p.points.iter().chain(&p.vectors) {
        exprs.extend(it.coords.iter().cloned());
    }
    let (symbols, angles) = symbols_of(&exprs);
    let mut tally = Tally::default();

    let partials = compose(p.axes, &p.motions).map_err(too_large)?;
    let t_canon = partials.last().expect("a frame has motions").clone();
    let t = t_canon.compact();
    tally.closed(&t, &t_canon)?;
    let (rt, minus) = inverse_parts(&t_canon).map_err(too_large)?;
    let inv_canon = homogeneous(
        &rt,
        [minus.get(0, 0), minus.get(1, 0), minus.get(2, 0)],
        Poly::zero(),
        Poly::int(1),
    );
    tally.same(
        &inv_canon.mul(&t_canon).map_err(too_large)?,
        &Matrix::<Poly>::identity(4),
    )?;
    tally.same(
        &t_canon.mul(&inv_canon).map_err(too_large)?,
        &Matrix::<Poly>::identity(4),
    )?;
    let inv = inv_canon.compact();
    tally.closed(&inv, &inv_canon)?;

    // Points (w = 1): mapped, mapped back, and (about fixed axes) followed motion by motion.
    let mut mapped = Vec::new();
    for it in &p.points {
        let col = column(&it.coords, 1).map_err(too_large)?;
        let (there, back) = if it.given_in == 2 {
            (&t_canon, &inv_canon)
        } else {
            (&inv_canon, &t_canon)
        };
        let out = there.mul(&col).map_err(too_large)?;
        tally.same(&back.mul(&out).map_err(too_large)?, &col)?;
        let mut stages = Vec::new();
        if it.given_in == 2 && p.axes == Axes::Fixed && n > 1 {
            let mut c = col.clone();
            for m in &p.motions {
                c = m
                    .matrix()
                    .expand()
                    .map_err(too_large)?
                    .mul(&c)
                    .map_err(too_large)?;
                stages.push(xyz(&c));
            }
            tally.same(&c, &out)?;
        }
        mapped.push(Mapped {
            item: it.clone(),
            result: xyz(&out),
            stages,
        });
    }
    // Vectors: free (w = 0) and as positions (w = 1).
    let mut vectors = Vec::new();
    for it in &p.vectors {
        let there = if it.given_in == 2 {
            &t_canon
        } else {
            &inv_canon
        };
        let free = there
            .mul(&column(&it.coords, 0).map_err(too_large)?)
            .map_err(too_large)?;
        let pos = there
            .mul(&column(&it.coords, 1).map_err(too_large)?)
            .map_err(too_large)?;
        vectors.push((it.clone(), xyz(&free), xyz(&pos)));
    }

    let motion_mats: Vec<Matrix<Expr>> = p.motions.iter().map(|m| m.matrix()).collect();
    let mut all: Vec<&Expr> = exprs.iter().collect();
    all.extend(t.entries());
    all.extend(inv.entries());
    let lg = Legend::for_exprs(all);
    let mut steps = Vec::new();

    // 1. The motions and ¹T₂.
    let mut blocks = vec![Block::Text(
        Words::new(Msg::FrMotionsIntro).with("n", n.to_string()),
    )];
    for (k, (m, h)) in p.motions.iter().zip(&motion_mats).enumerate() {
        blocks.push(Block::Math(format!(
            "H_{{{}}} = {} = {}",
            k + 1,
            motion_name(m, &lg),
            matrix(h, &lg)
        )));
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
            Words::new(msg).with("order", order.join("\\,")),
        ));
    }
    blocks.push(Block::Text(Words::new(Msg::FrHtm)));
    blocks.push(Block::Math(format!(
        "{{}}^{{1}}T_{{2}} = {} = {}",
        order.join("\\,"),
        matrix(&t, &lg)
    )));
    if let Some(a) = approx_matrix(&t) {
        blocks.push(Block::Math(format!("{{}}^{{1}}T_{{2}} \\approx {a}")));
    }
    steps.push(Step {
        heading: Words::new(Msg::FrFrame),
        blocks,
    });

    // 2. The rotation from dot products.
    if p.derive_rotation {
        steps.push(dot_products(p, &mut tally, &lg)?);
    }

    // 3. The inverse.
    let rt_e = rt.compact();
    let minus_e = minus.compact();
    steps.push(Step {
        heading: Words::new(Msg::FrInverse),
        blocks: vec![
            Block::Text(Words::new(Msg::FrInverseRule)),
            Block::Math(format!(
                "R^{{T}} = {}, \\quad -R^{{T}} d = {}",
                matrix(&rt_e, &lg),
                column_tex(
                    &[
                        minus_e.get(0, 0).clone(),
                        minus_e.get(1, 0).clone(),
                        minus_e.get(2, 0).clone()
                    ],
                    &lg
                )
            )),
            Block::Math(format!(
                "{{}}^{{2}}T_{{1}} = \\left({{}}^{{1}}T_{{2}}\\right)^{{-1}} = {}",
                matrix(&inv, &lg)
            )),
            Block::Text(Words::new(Msg::FrInverseCheck)),
        ],
    });

    // 4. Points.
    if !mapped.is_empty() {
        let mut blocks = vec![Block::Text(Words::new(Msg::FrPointsIntro))];
        for mp in &mapped {
            point_blocks(mp, &mut blocks, &lg);
        }
        steps.push(Step {
            heading: Words::new(Msg::FrPoints),
            blocks,
        });
    }

    // 5. Vectors.
    if !vectors.is_empty() {
        let mut blocks = vec![Block::Text(Words::new(Msg::FrVectorsRule))];
        for (it, free, pos) in &vectors {
            let (to, from) = if it.given_in == 2 { (1, 2) } else { (2, 1) };
            let tname = format!("{{}}^{{{to}}}T_{{{from}}}");
            let hom = |w: i64| {
                let mut v: Vec<Expr> = it.coords.to_vec();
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
                column_tex(
                    &[
                        free[0].clone(),
                        free[1].clone(),
                        free[2].clone(),
                        Expr::int(0)
                    ],
                    &lg
                )
            )));
            blocks.push(Block::Text(
                Words::new(Msg::FrVectorPosition).with("v", name.as_str()),
            ));
            blocks.push(Block::Math(format!(
                "{{}}^{{{to}}}{name} = {tname} {} = {}",
                hom(1),
                column_tex(
                    &[pos[0].clone(), pos[1].clone(), pos[2].clone(), Expr::int(1)],
                    &lg
                )
            )));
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

    // 6. The verification, against nalgebra's own composition and general inverse.
    let axes = p.axes;
    let motions = p.motions.clone();
    let (t2, inv2) = (t.clone(), inv.clone());
    let pts: Vec<(Item, [Expr; 3])> = mapped
        .iter()
        .map(|m| (m.item.clone(), m.result.clone()))
        .collect();
    let vecs = vectors.clone();
    let verification = tally.numeric(&symbols, &angles, &|value| {
        let num = numeric_motions(axes, &motions, value);
        let ninv = num
            .try_inverse()
            .unwrap_or_else(|| nalgebra::Matrix4::from_element(f64::NAN));
        let d4 = |m: &nalgebra::Matrix4<f64>| DMatrix::from_column_slice(4, 4, m.as_slice());
        let mut pairs = vec![
            (dmatrix(&t2, value), d4(&num)),
            (dmatrix(&inv2, value), d4(&ninv)),
        ];
        let ev = |v: &[Expr; 3]| {
            DMatrix::from_column_slice(
                3,
                1,
                &[v[0].eval(value), v[1].eval(value), v[2].eval(value)],
            )
        };
        let apply = |m: &nalgebra::Matrix4<f64>, v: &[Expr; 3], w: f64| {
            let r =
                m * nalgebra::Vector4::new(v[0].eval(value), v[1].eval(value), v[2].eval(value), w);
            DMatrix::from_column_slice(3, 1, &[r[0], r[1], r[2]])
        };
        for (it, res) in &pts {
            let m = if it.given_in == 2 { &num } else { &ninv };
            pairs.push((ev(res), apply(m, &it.coords, 1.0)));
        }
        for (it, free, pos) in &vecs {
            let m = if it.given_in == 2 { &num } else { &ninv };
            pairs.push((ev(free), apply(m, &it.coords, 0.0)));
            pairs.push((ev(pos), apply(m, &it.coords, 1.0)));
        }
        pairs
    })?;
    steps.push(verification_step(
        &verification,
        Msg::FrVerifiedExact,
        Msg::FrVerifiedNumeric,
    ));

    let mut results = serde_json::Map::new();
    results.insert("axes".into(), json!(p.axes));
    results.insert("transform".into(), matrix_json(&t));
    results.insert("transform_value".into(), matrix_values(&t));
    results.insert("inverse".into(), matrix_json(&inv));
    results.insert(
        "points".into(),
        Value::Array(
            mapped
                .iter()
                .map(|m| {
                    json!({
                        "name": m.item.name,
                        "given_in": m.item.given_in,
                        "given": point_json(&m.item.name, &m.item.coords),
                        "mapped_in": 3 - m.item.given_in,
                        "mapped": point_json(&m.item.name, &m.result),
                        "stages": m.stages.iter().map(|s| point_json(&m.item.name, s)).collect::<Vec<_>>(),
                    })
                })
                .collect(),
        ),
    );
    results.insert(
        "vectors".into(),
        Value::Array(
            vectors
                .iter()
                .map(|(it, free, pos)| {
                    json!({
                        "name": it.name,
                        "given_in": it.given_in,
                        "given": point_json(&it.name, &it.coords),
                        "free": point_json(&it.name, free),
                        "position": point_json(&it.name, pos),
                    })
                })
                .collect(),
        ),
    );

    Ok(Worked {
        steps,
        results,
        verification,
        outcome: crate::solution::Outcome::Verified,
    })
}
