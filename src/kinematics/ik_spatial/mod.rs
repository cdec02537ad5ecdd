//! Closed-form inverse kinematics of six-joint arms, derived in the table's own symbols: the
//! method chosen from conditions proven on the link transforms ([`classify`]), the position
//! problem ([`position`]), the Euler set of the wrist ([`orientation`]), and the solutions at a
//! target with their branches and degenerate cases ([`branches`]).
//!
//! The derivation works on canonical forms in the joint variables, with the target's entries
//! as symbols (`r11` … `r33`, `px`, `py`, `pz`) and the wrist point as `xc`, `yc`, `zc`; a
//! numeric entry of the table is given a symbol of its own first ([`symbolize`]: `a2`, `d4`, as
//! the textbook names them), so the formulas read like a textbook's and stay structural.

pub(crate) mod branches;
pub(crate) mod classify;
pub(crate) mod orientation;
pub(crate) mod position;
pub(crate) mod value;

use crate::algebra::expr::Expr;
use crate::algebra::poly::Poly;
use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::{Chain, Convention, Joint};

/// The names the derivation uses for the target and the wrist point; a table may not use them.
pub(crate) const RESERVED: &[&str] = &[
    "r11", "r12", "r13", "r21", "r22", "r23", "r31", "r32", "r33", "px", "py", "pz", "xc", "yc",
    "zc",
];

/// The target's rotation entries r_ij as symbols.
pub(crate) fn rotation_symbols() -> [[Symbol; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| Symbol::new(&format!("r{}{}", i + 1, j + 1))))
}

pub(crate) fn rotation_polys() -> [[Poly; 3]; 3] {
    let r = rotation_symbols();
    std::array::from_fn(|i| std::array::from_fn(|j| Poly::param(r[i][j].clone())))
}

/// The target's position p_x, p_y, p_z as symbols.
pub(crate) fn point_symbols() -> [Symbol; 3] {
    ["px", "py", "pz"].map(Symbol::new)
}

/// The wrist point x_c, y_c, z_c as symbols.
pub(crate) fn wrist_names() -> [Symbol; 3] {
    ["xc", "yc", "zc"].map(Symbol::new)
}

pub(crate) fn wrist_symbols() -> [Poly; 3] {
    wrist_names().map(Poly::param)
}

/// The world position of a point with coordinates `c` in the last frame, in the target's
/// symbols: p + R·c.
pub(crate) fn world_point(c: &[Poly; 3]) -> [Poly; 3] {
    let r = rotation_polys();
    let p = point_symbols();
    std::array::from_fn(|i| {
        let mut v = Poly::param(p[i].clone());
        for (j, cj) in c.iter().enumerate() {
            v = v.add(&r[i][j].mul(cj).expect("small"));
        }
        v
    })
}

/// The chain with each numeric length given a symbol, as the textbook names it (standard:
/// a_i, d_i of row i; modified: a_{i−1} and d_i), unless the table already uses that name;
/// with each new symbol's value. Zeros stay zeros, twists and joint variables as they are.
pub(crate) fn symbolize(chain: &Chain) -> (Chain, Vec<(Symbol, Expr)>) {
    let mut taken: Vec<Symbol> = Vec::new();
    for l in &chain.links {
        taken.extend(l.a.symbols());
        taken.extend(l.d.symbols());
        taken.extend(l.theta.terms().iter().map(|(s, _)| s.clone()));
        taken.extend(l.alpha.terms().iter().map(|(s, _)| s.clone()));
    }
    let mut named = Vec::new();
    let mut links = Vec::with_capacity(chain.links.len());
    for (i, l) in chain.links.iter().enumerate() {
        let mut l = l.clone();
        let a_index = match chain.convention {
            Convention::Standard => i + 1,
            Convention::Modified => i,
        };
        let mut name = |e: &Expr, stem: &str, k: usize| -> Expr {
            if e.is_zero() || !e.symbols().is_empty() {
                return e.clone();
            }
            let s = Symbol::new(&format!("{stem}{k}"));
            if taken.contains(&s) || named.iter().any(|(t, _): &(Symbol, Expr)| t == &s) {
                return e.clone();
            }
            named.push((s.clone(), e.clone()));
            Expr::Param(s)
        };
        l.a = name(&l.a, "a", a_index);
        if l.joint != Joint::Prismatic {
            l.d = name(&l.d, "d", i + 1);
        }
        links.push(l);
    }
    (
        Chain {
            convention: chain.convention,
            links,
        },
        named,
    )
}

#[cfg(test)]
mod tests {
    use super::branches::{Pose, solve};
    use super::classify::{Method, Refusal, classify};
    use super::value::{Env, Val};
    use super::*;
    use crate::kinematics::dh_float::numeric_chain;
    use crate::verify::Sampler;

    /// A bundled robot's chain (as it is, or converted to the modified convention), its
    /// numbers named, and the values of every symbol.
    fn robot_in(file: &str, values: &[(&str, f64)], modified: bool) -> (Chain, Env) {
        let path = format!("{}/problems/robots/{file}", env!("CARGO_MANIFEST_DIR"));
        let mut text = std::fs::read_to_string(&path).unwrap();
        if modified {
            text = crate::convert::convert(&path, &text, Convention::Modified)
                .unwrap()
                .text;
        }
        let p = crate::kinds::parse(&path, &text).unwrap();
        let crate::kinds::Problem::DhForward(l) = p else {
            panic!("{file} is not dh-forward")
        };
        let (chain, named) = symbolize(&l.problem.chain);
        let mut env = Env::default();
        for (s, e) in named {
            env.set(&s, Val::float(e.eval(&|_| f64::NAN)));
        }
        for (s, v) in values {
            env.set(&Symbol::new(s), Val::float(*v));
        }
        (chain, env)
    }

    fn robot(file: &str, values: &[(&str, f64)]) -> (Chain, Env) {
        robot_in(file, values, false)
    }

    fn wrap(a: f64) -> f64 {
        crate::kinematics::ik::wrap(a)
    }

    type Case<'a> = (&'a str, &'a [(&'a str, f64)], Method, usize);
    const ARMS: &[Case] = &[
        ("40-puma560-standard.toml", &[], Method::SphericalWrist, 8),
        (
            "41-puma560-modified.toml",
            &[
                ("a2", 0.4318),
                ("a3", 0.0203),
                ("d3", 0.15005),
                ("d4", 0.4318),
            ],
            Method::SphericalWrist,
            8,
        ),
        (
            "30-stanford-arm.toml",
            &[("d2", 0.154), ("d6", 0.263)],
            Method::SphericalWrist,
            8,
        ),
        ("60-kuka-kr5.toml", &[], Method::SphericalWrist, 8),
        ("61-abb-irb140.toml", &[], Method::SphericalWrist, 8),
        ("50-ur3.toml", &[], Method::ParallelAxes, 8),
        ("51-ur5.toml", &[], Method::ParallelAxes, 8),
        ("52-ur10.toml", &[], Method::ParallelAxes, 8),
    ];

    /// The arms with a shoulder offset a1, which their modified tables put in joint 2's row.
    const OFFSET: &[&str] = &["60-kuka-kr5.toml", "61-abb-irb140.toml"];

    #[test]
    fn the_bundled_arms_get_their_method_and_every_solution() {
        let cases = (ARMS.iter().map(|c| (c, false))).chain(
            ARMS.iter()
                .filter(|c| OFFSET.contains(&c.0))
                .map(|c| (c, true)),
        );
        for ((file, values, method, count), modified) in cases {
            let (chain, env) = robot_in(file, values, modified);
            assert_eq!(
                chain.convention == Convention::Modified,
                modified || file.contains("modified")
            );
            let arm = classify(&chain).unwrap_or_else(|r| panic!("{file}: {r:?}"));
            assert_eq!(arm.method, *method, "{file}");
            // The reach from frame 1's origin, or from frame 2's where the offset a1 is off it.
            assert_eq!(arm.two.centred_at_origin(), !modified, "{file}");
            let vars = chain.variables();
            let mut rng = Sampler::new(22);
            for _ in 0..5 {
                let q: Vec<f64> = vars
                    .iter()
                    .map(|v| {
                        if v.name() == "d3" {
                            rng.uniform(0.3, 0.8)
                        } else {
                            rng.uniform(-3.0, 3.0)
                        }
                    })
                    .collect();
                let value = |s: &Symbol| match vars.iter().position(|v| v == s) {
                    Some(i) => q[i],
                    None => env.float_of(s),
                };
                let t = numeric_chain(&chain, &value);
                let rows: [[Val; 4]; 3] =
                    std::array::from_fn(|i| std::array::from_fn(|j| Val::float(t[(i, j)])));
                let pose = Pose {
                    t: &rows,
                    params: &env,
                    scale: 1.0,
                };
                let solved = solve(&arm, &pose);
                // At most the arm's count (fewer where a shoulder or a wrist branch cannot
                // reach; tests/it/ik_spatial.rs counts them against a numeric search).
                assert!(solved.solutions.len() <= *count, "{file} at {q:?}");
                let mut found = false;
                for s in &solved.solutions {
                    let qs: Vec<f64> = s.joints.iter().map(|j| j.float()).collect();
                    let got = numeric_chain(&chain, &|x: &Symbol| match vars
                        .iter()
                        .position(|v| v == x)
                    {
                        Some(i) => qs[i],
                        None => env.float_of(x),
                    });
                    let err = (got - t).abs().max();
                    assert!(err < 1e-9, "{file}: {} misses by {err:e}", s.branch.name());
                    let same = qs.iter().zip(&q).zip(&vars).all(|((a, b), v)| {
                        if v.name() == "d3" {
                            (a - b).abs() < 1e-9
                        } else {
                            wrap(a - b).abs() < 1e-9
                        }
                    });
                    found |= same;
                }
                assert!(found, "{file}: {q:?} is not among the solutions");
            }
        }
    }

    #[test]
    fn arms_outside_the_methods_are_refused_with_the_condition() {
        for (file, want) in [
            ("70-kinova-jaco.toml", "do not meet in one point"),
            ("71-kinova-mico.toml", "do not meet in one point"),
            ("80-franka-panda.toml", "the arm has 7 joints"),
            ("13-articulated.toml", "the arm has 3 joints"),
        ] {
            let (chain, _) = robot(file, &[]);
            match classify(&chain) {
                Err(Refusal::Methods(f)) => {
                    assert!(f[0].message.contains(want), "{file}: {f:?}");
                    assert!(f[1].message.contains("parallel"), "{file}: {f:?}");
                }
                Err(Refusal::Shape(f)) => assert!(f.message.contains(want), "{file}: {f:?}"),
                other => panic!("{file}: {other:?}"),
            }
        }
    }
}
