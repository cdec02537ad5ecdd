//! Benchmarks of the inverse-kinematics derivations (2R, 3R: load, derive, verify, write up),
//! of the six-joint pages (ik-spatial: the file read and the method chosen, every solution
//! derived, verified exactly and numerically, the page written and every printed form read
//! back) and of the PUMA 560 (Craig) Jacobian.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use kinematex::algebra::symbol::Symbol;
use kinematex::kinematics::dh_float::numeric_world;
use kinematex::kinematics::jacobian::jacobian;
use kinematex::{Problem, load, parse, solve};

fn problem(rel: &str) -> Problem {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(rel);
    load(&path).unwrap_or_else(|d| panic!("{d}"))
}

fn derivations(c: &mut Criterion) {
    for (name, file) in [
        ("ik 2R (notes)", "problems/kinematics/02-ik-2r-notes.toml"),
        ("ik 3R (notes)", "problems/kinematics/06-ik-3r-notes.toml"),
        ("ik SCARA", "problems/beyond/01-scara-ik.toml"),
    ] {
        let p = problem(file);
        c.bench_function(name, |b| b.iter(|| solve(black_box(&p)).expect("solves")));
    }
    let Problem::DhForward(puma) = problem("problems/robots/41-puma560-modified.toml") else {
        panic!("a dh-forward problem");
    };
    c.bench_function("jacobian PUMA 560 (Craig)", |b| {
        b.iter(|| jacobian(black_box(&puma.problem.chain)).expect("derives"))
    });
    let page = problem("problems/beyond/05-jacobian-puma560-craig.toml");
    let mut slow = c.benchmark_group("pages");
    slow.sample_size(10);
    slow.bench_function("jacobian page PUMA 560 (Craig)", |b| {
        b.iter(|| solve(black_box(&page)).expect("solves"))
    });
    slow.finish();
}

fn six_joints(c: &mut Criterion) {
    for (name, file) in [
        (
            "PUMA 560 (standard)",
            "problems/ik-spatial/10-puma560-standard.toml",
        ),
        (
            "PUMA 560 (Craig)",
            "problems/ik-spatial/11-puma560-modified.toml",
        ),
        ("UR5", "problems/ik-spatial/40-ur5.toml"),
    ] {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
        let text = std::fs::read_to_string(&path).expect("the page's file");
        c.bench_function(&format!("ik-spatial {name}: parse and solve"), |b| {
            b.iter(|| {
                let p = parse(file, black_box(&text)).unwrap_or_else(|d| panic!("{d}"));
                solve(&p).expect("solves")
            })
        });
    }
    let p = problem("problems/ik-spatial/10-puma560-standard.toml");
    c.bench_function("ik-spatial PUMA 560 (standard): solve", |b| {
        b.iter(|| solve(black_box(&p)).expect("solves"))
    });
}

/// The PUMA 560's solver as `codegen --lang rust` writes it (tests/it/ik_codegen.rs checks that
/// the committed file is what codegen writes now).
mod generated {
    include!("generated/puma560_ik.rs");
}

fn generated_solver(c: &mut Criterion) {
    // The pose of the PUMA 560 page: q = (60°, 30°, −30°, 30°, 60°, 0), by the nalgebra chain.
    let Problem::DhForward(puma) = problem("problems/robots/40-puma560-standard.toml") else {
        panic!("a dh-forward problem");
    };
    let q = [60.0f64, 30.0, -30.0, 30.0, 60.0, 0.0].map(f64::to_radians);
    let chain = &puma.problem.chain;
    let vars = chain.variables();
    let t = numeric_world(chain, &puma.problem.ends, &|s: &Symbol| {
        vars.iter().position(|v| v == s).map_or(f64::NAN, |i| q[i])
    });
    let pose: [[f64; 4]; 4] = std::array::from_fn(|i| std::array::from_fn(|j| t[(i, j)]));
    assert_eq!(generated::puma560_ik(&pose).len(), 8);
    c.bench_function(
        "ik-spatial PUMA 560 (standard): generated Rust solver, one pose, all 8 branches",
        |b| b.iter(|| generated::puma560_ik(black_box(&pose))),
    );
}

criterion_group!(benches, derivations, six_joints, generated_solver);
criterion_main!(benches);
