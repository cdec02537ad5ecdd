//! The Jacobian against the forward kinematics of the same table: the whole solution of a
//! `jacobian` problem (derived, verified exactly and numerically, the determinant, the page and
//! every printed form read back) beside the same table solved as `dh-forward`, on random chains
//! with constants in radians (deterministic seeds) and on the UR5 with a base frame turned by
//! roll, pitch and yaw. A Jacobian should cost a few times its forward kinematics.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use kinematex::verify::Sampler;
use kinematex::{Problem, parse, solve};

/// A number in [lo, hi) rounded to one decimal.
fn tenth(rng: &mut Sampler, lo: f64, hi: f64) -> f64 {
    (rng.uniform(lo, hi) * 10.0).round() / 10.0
}

/// A random chain of `n` revolute links: lengths a and d of two decimals, twists in radians
/// (`twisted`) or drawn from 0, ±90° and radians, offsets in radians on every other joint or
/// none.
fn random_table(seed: u64, n: usize, twisted: bool) -> String {
    let mut rng = Sampler::new(seed);
    let mut text = String::from("[robot]\n");
    for k in 1..=n {
        let a = (rng.uniform(0.1, 1.0) * 100.0).round() / 100.0;
        let d = (rng.uniform(0.1, 1.0) * 100.0).round() / 100.0;
        let radians = format!("{}rad", tenth(&mut rng, 0.1, 1.5));
        let alpha = if twisted {
            radians
        } else {
            match (rng.uniform(0.0, 4.0)) as u32 {
                0 => "0".to_string(),
                1 => "90deg".to_string(),
                2 => "-90deg".to_string(),
                _ => radians,
            }
        };
        let offset = tenth(&mut rng, 0.1, 1.5);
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

/// The UR5's table (the bundled file's links) with a base frame moved and turned by roll,
/// pitch and yaw.
fn ur5_with_base() -> String {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/problems/robots/51-ur5.toml");
    let file = std::fs::read_to_string(path).expect("the bundled UR5");
    let robot = &file[file.find("[robot]").expect("a [robot] table")..];
    format!(
        "{robot}\n[robot.base]\nxyz = [\"0.1\", \"0.2\", \"0.3\"]\nrpy = [\"10deg\", \"20deg\", \"30deg\"]\n"
    )
}

fn problem(kind: &str, table: &str) -> Problem {
    let text = format!("title = \"bench\"\nkind = \"{kind}\"\n{table}");
    parse("bench.toml", &text).unwrap_or_else(|d| panic!("{d}"))
}

fn jacobian_against_forward(c: &mut Criterion) {
    let cases = [
        (
            "5 links, radian twists and offsets, seed 1",
            random_table(1, 5, true),
        ),
        (
            "5 links, radian twists and offsets, seed 2",
            random_table(2, 5, true),
        ),
        (
            "6 links, mixed twists, radian offsets, seed 3",
            random_table(3, 6, false),
        ),
        (
            "6 links, mixed twists, radian offsets, seed 4",
            random_table(4, 6, false),
        ),
        ("UR5 with a base frame (rpy)", ur5_with_base()),
    ];
    for (name, table) in cases {
        let mut group = c.benchmark_group(format!("jacobian vs forward/{name}"));
        group.sample_size(10);
        for kind in ["dh-forward", "jacobian"] {
            let p = problem(kind, &table);
            group.bench_function(kind, |b| b.iter(|| solve(black_box(&p)).expect("solves")));
        }
        group.finish();
    }
}

criterion_group!(benches, jacobian_against_forward);
criterion_main!(benches);
