//! Benchmarks of the dynamics kind: the 3-link PUMA 560 and the notes' SCARA, derived by
//! Euler–Lagrange and by Newton–Euler (the two canonical derivations alone), and derived with
//! their pages (the properties proven, every form shown proven, the numeric check against the
//! numeric Newton–Euler, the page written and every printed formula read back, then rendered
//! as Markdown).

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use kinematex::kinematics::dynamics::{lagrange, newton_euler};
use kinematex::render::markdown::markdown;
use kinematex::{Lang, Problem, load, solve};

fn problem(rel: &str) -> Problem {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(rel);
    load(&path).unwrap_or_else(|d| panic!("{d}"))
}

fn dynamics(c: &mut Criterion) {
    for (name, file) in [
        (
            "PUMA 560 (3 links)",
            "problems/dynamics/06-puma560-three-links.toml",
        ),
        ("SCARA", "problems/dynamics/05-scara.toml"),
    ] {
        let p = problem(file);
        let Problem::Dynamics(l) = &p else {
            panic!("a dynamics problem");
        };
        let arm = &l.problem.arm;
        c.bench_function(&format!("lagrange+newton-euler {name}"), |b| {
            b.iter(|| {
                let lg = lagrange::lagrange(black_box(arm)).expect("derives");
                let ne = newton_euler::newton_euler(black_box(arm)).expect("derives");
                (lg, ne)
            })
        });
        let mut pages = c.benchmark_group("pages");
        pages.sample_size(20);
        pages.bench_function(format!("dynamics page {name}"), |b| {
            b.iter(|| markdown(&solve(black_box(&p)).expect("solves"), Lang::En))
        });
        pages.finish();
    }
}

criterion_group!(benches, dynamics);
criterion_main!(benches);
