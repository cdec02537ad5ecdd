//! No performance cliffs on valid input: cases that took minutes (a Jacobian of a chain with
//! constants in radians, the UR5's Jacobian with a turned base, a 12×12 product of cos 17θ
//! entries, 64 symbolic points through eight rotations) are answered and verified, or refused
//! by a budget that names itself (exit 2) before the expensive work. No case asserts a time;
//! `cargo bench --bench jacobian` measures them.

use kinematex::kinematics::dh_float::numeric_world;
use kinematex::kinematics::jacobian::{jacobian_with, square_block, square_rows};
use kinematex::verify::{Sampler, lookup};
use kinematex::{Problem, SolveError, parse, solve};

use crate::common::{run, temp_problem};

/// A random chain of revolute links with lengths of two decimals, twists in radians
/// (`twisted`) or drawn from 0, ±90° and radians, and offsets in radians (the benchmark's
/// tables, `benches/jacobian.rs`).
fn random_table(seed: u64, n: usize, twisted: bool) -> String {
    let mut rng = Sampler::new(seed);
    let tenth = |lo: f64, hi: f64, rng: &mut Sampler| (rng.uniform(lo, hi) * 10.0).round() / 10.0;
    let mut text = String::from("[robot]\n");
    for k in 1..=n {
        let a = (rng.uniform(0.1, 1.0) * 100.0).round() / 100.0;
        let d = (rng.uniform(0.1, 1.0) * 100.0).round() / 100.0;
        let radians = format!("{}rad", tenth(0.1, 1.5, &mut rng));
        let alpha = if twisted {
            radians
        } else {
            match rng.uniform(0.0, 4.0) as u32 {
                0 => "0".to_string(),
                1 => "90deg".to_string(),
                2 => "-90deg".to_string(),
                _ => radians,
            }
        };
        let offset = tenth(0.1, 1.5, &mut rng);
        let theta = if twisted || rng.uniform(0.0, 1.0) < 0.5 {
            format!("theta{k} + {offset}rad")
        } else {
            format!("theta{k}")
        };
        text.push_str(&format!(
            "[[robot.links]]\njoint = \"revolute\"\na = \"{a}\"\nalpha = \"{alpha}\"\nd = \"{d}\"\ntheta = \"{theta}\"\n"
        ));
    }
    text
}

fn problem(kind: &str, body: &str) -> Problem {
    parse(
        "t.toml",
        &format!("title = \"t\"\nkind = \"{kind}\"\n{body}"),
    )
    .unwrap_or_else(|d| panic!("{d}"))
}

/// The jacobian problem's chain and ends.
fn chain_and_ends(
    p: &Problem,
) -> (
    kinematex::kinematics::dh::Chain,
    kinematex::kinematics::dh::Ends,
) {
    match p {
        Problem::Jacobian(j) => (j.problem.chain.clone(), j.problem.ends.clone()),
        _ => panic!("a jacobian problem"),
    }
}

/// Central differences of the nalgebra chain between its ends against J's linear rows.
fn assert_linear_rows_match_differences(p: &Problem, samples: usize) {
    let (chain, ends) = chain_and_ends(p);
    let j = jacobian_with(&chain, &ends).unwrap_or_else(|e| panic!("{e}"));
    let vars = chain.variables();
    let mut rng = Sampler::new(19);
    for _ in 0..samples {
        let q: Vec<(kinematex::algebra::symbol::Symbol, f64)> = vars
            .iter()
            .map(|v| (v.clone(), rng.uniform(-3.0, 3.0)))
            .collect();
        let value = lookup(&q);
        for (c, v) in vars.iter().enumerate() {
            let h = 1e-6;
            let moved = |dh: f64| {
                let shifted: Vec<_> = q
                    .iter()
                    .map(|(s, x)| (s.clone(), if s == v { x + dh } else { *x }))
                    .collect();
                numeric_world(&chain, &ends, &lookup(&shifted))
            };
            let d = (moved(h) - moved(-h)) / (2.0 * h);
            for row in 0..3 {
                let got = j.compact.get(row, c).eval(&value);
                assert!(
                    (got - d[(row, 3)]).abs() < 1e-7,
                    "J[{row}][{c}] = {got}, differences give {}",
                    d[(row, 3)]
                );
            }
        }
    }
}

#[test]
fn jacobians_of_chains_with_radian_constants() {
    // Five links with every twist and offset in radians (minutes before: the cross products
    // were taken in the joint angles, thousands of terms that cancelled), and six links with
    // mixed twists, whose 6×6 determinant is taken in the chain's middle frame.
    // The whole page of each: the cross products are not worked (the five-link chain's multiply
    // out over 800,000 pairs of terms, which took most of a minute in a release build; the
    // six-link chains' thousands) and the page says so.
    for (seed, n, twisted) in [(1, 5, true), (3, 6, false), (4, 6, false)] {
        let p = problem("jacobian", &random_table(seed, n, twisted));
        assert_linear_rows_match_differences(&p, 3);
        let s = solve(&p).unwrap_or_else(|e| panic!("seed {seed}: {e}"));
        if n == 6 {
            assert!(s.results["determinant"].is_string(), "seed {seed}");
        }
        let page = kinematex::render::markdown::markdown(&s, kinematex::Lang::En);
        let worked = page.contains("Each revolute column's cross product, worked");
        let not_worked =
            page.contains("The cross products $z \\times d$ of this chain are not worked out here");
        assert_eq!((worked, not_worked), (false, true), "seed {seed}");
    }
}

#[test]
fn the_ur5_jacobian_with_a_turned_base_has_the_determinant_of_its_chain() {
    // A base frame moved and turned by roll, pitch and yaw (30 s before, against 0.04 s for its
    // forward kinematics): J_W = diag(R, R)·J_0, and the determinant is the chain's own.
    let file = std::fs::read_to_string(crate::common::root().join("problems/robots/51-ur5.toml"))
        .expect("the UR5");
    let table = &file[file.find("[robot]").expect("a robot")..];
    let turned = format!(
        "{table}\n[robot.base]\nxyz = [\"0.1\", \"0.2\", \"0.3\"]\nrpy = [\"10deg\", \"20deg\", \"30deg\"]\n"
    );
    let with_base = problem("jacobian", &turned);
    let plain = problem("jacobian", table);
    assert_linear_rows_match_differences(&with_base, 3);
    let det = |p: &Problem| {
        let (chain, ends) = chain_and_ends(p);
        let j = jacobian_with(&chain, &ends).unwrap();
        let rows = square_rows(&j).expect("six live rows");
        square_block(&j, &rows).unwrap().determinant().unwrap()
    };
    assert_eq!(det(&with_base), det(&plain));
    let s = solve(&with_base).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        s.results["determinant"],
        solve(&plain).unwrap().results["determinant"]
    );
}

/// `count` n×n matrices with entries `entry(k, i, j)`.
fn matrices(count: usize, n: usize, entry: &dyn Fn(usize, usize, usize) -> String) -> String {
    let mut s = String::new();
    for k in 0..count {
        s.push_str("[[matrices]]\nrows = [\n");
        for i in 0..n {
            let row: Vec<String> = (0..n).map(|j| format!("\"{}\"", entry(k, i, j))).collect();
            s.push_str(&format!("  [{}],\n", row.join(", ")));
        }
        s.push_str("]\n");
    }
    s
}

#[test]
fn a_12x12_product_of_high_multiples_is_answered() {
    // cos 17θ in every entry (beyond 12 s before: the numeric check fell back to exact
    // arithmetic on 1,800-bit numbers; double-double with a bound on its error decides).
    let p = problem(
        "matrix-product",
        &matrices(2, 12, &|_, _, _| "cos(17*theta)".into()),
    );
    let s = solve(&p).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.results["shape"], serde_json::json!([12, 12]));
}

#[test]
fn a_12x12_product_too_large_to_print_is_refused_before_it_is_compacted() {
    // Every entry a sum of twelve products of two cos 17θ of different angles and a symbol:
    // 103,104 terms, refused by the budget of a product (a minute of compaction before).
    let body = matrices(2, 12, &|k, i, j| {
        if k == 0 {
            format!("cos(17*theta{})", (i + j) % 3 + 1)
        } else {
            format!("a{i}*cos(17*theta{})", (i * j) % 3 + 1)
        }
    });
    match solve(&problem("matrix-product", &body)) {
        Err(e @ SolveError::Budget { .. }) => {
            let text = e.to_string();
            assert!(
                text.contains("the product AB could hold 103104 canonical terms"),
                "{text}"
            );
            assert!(text.contains("over the budget of 50000"), "{text}");
        }
        other => panic!("expected the budget, got {:?}", other.map(|_| ())),
    }
    let (_dir, path) = temp_problem(
        "big.toml",
        format!("title = \"t\"\nkind = \"matrix-product\"\n{body}").as_bytes(),
    );
    let out = run(&["check", path.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("over the budget of 50000") && err.contains("big.toml"),
        "{err}"
    );
}

/// A frames-3d problem: `rotations` rotations about fixed axes, each followed by a symbolic
/// translation, and 64 symbolic points, half given in each frame.
fn frames(rotations: usize) -> String {
    let mut s = "[frame]\naxes = \"fixed\"\n".to_string();
    for i in 0..rotations {
        let axis = ["x", "y", "z"][i % 3];
        s.push_str(&format!(
            "[[frame.motions]]\nrotate = \"{axis}\"\nangle = \"t{i}\"\n[[frame.motions]]\ntranslate = [\"a{i}\", \"b{i}\", \"c{i}\"]\n"
        ));
    }
    for k in 0..64 {
        s.push_str(&format!(
            "[[points]]\nname = \"P{k}\"\ngiven-in = {}\ncoords = [\"x{k}\", \"y{k}\", \"z{k}\"]\n",
            1 + k % 2
        ));
    }
    s
}

#[test]
fn sixty_four_symbolic_points_are_mapped_or_refused_by_their_budget() {
    // Three rotations: mapped, each mapped back motion by motion (not through the inverse
    // matrix, whose product with a large point cost |T|² pairs a point).
    let s = solve(&problem("frames-3d", &frames(3))).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.results["points"].as_array().map(Vec::len), Some(64));
    // Eight: 87,392 terms to map, print and read back (10 s before), refused before any point
    // is mapped, the budget named.
    let (_dir, path) = temp_problem(
        "points.toml",
        format!("title = \"t\"\nkind = \"frames-3d\"\n{}", frames(8)).as_bytes(),
    );
    let out = run(&["check", path.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("the 64 points and 0 vectors, mapped between the frames, could hold 87392 canonical terms together, over the budget of 50000")
            && err.contains("points.toml"),
        "{err}"
    );
}
