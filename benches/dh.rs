//! Speed of the core: derive (multiply the links), compact and verify (exact and numeric) the
//! bundled robots, planar 12R and 30R arms and a 30-link chain of mixed joints; the named shared
//! subexpressions of each closed form, found and proven; the whole PUMA 560 solution.

use criterion::{Criterion, criterion_group, criterion_main};
use kinematex::algebra::lower::{angle, value};
use kinematex::kinematics::dh::{Chain, Convention, Joint, Link};
use kinematex::verify::verify_forward;
use kinematex::{Problem, load};

fn bundled(rel: &str) -> Chain {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(rel);
    match load(&path).expect("bundled problem loads") {
        Problem::DhForward(p) => p.problem.chain,
        #[allow(unreachable_patterns)]
        _ => panic!("{rel} is not dh-forward"),
    }
}

fn link(joint: Joint, a: &str, alpha: &str, d: &str, theta: &str) -> Link {
    Link::new(
        joint,
        value(a).unwrap(),
        angle(alpha).unwrap(),
        value(d).unwrap(),
        angle(theta).unwrap(),
    )
    .unwrap()
}

/// A planar arm of n revolute joints.
pub fn planar(n: usize) -> Chain {
    let links = (1..=n)
        .map(|i| {
            link(
                Joint::Revolute,
                &format!("L{i}"),
                "0",
                "0",
                &format!("theta{i}"),
            )
        })
        .collect();
    Chain {
        convention: Convention::Standard,
        links,
    }
}

/// A 30-link chain: five modules of a revolute joint on a twisted link, a prismatic stage,
/// a fixed offset link, a revolute joint with parallel axis and two fixed links.
pub fn thirty() -> Chain {
    let mut links = Vec::new();
    for m in 0..5 {
        let k = |j: usize| 6 * m + j;
        links.push(link(
            Joint::Revolute,
            &format!("a{}", k(1)),
            "90deg",
            "0",
            &format!("q{}", k(1)),
        ));
        links.push(link(Joint::Prismatic, "0", "0", &format!("q{}", k(2)), "0"));
        links.push(link(
            Joint::Fixed,
            &format!("a{}", k(3)),
            "-90deg",
            &format!("d{}", k(3)),
            "0",
        ));
        links.push(link(
            Joint::Revolute,
            &format!("a{}", k(4)),
            "0",
            "0",
            &format!("q{}", k(4)),
        ));
        links.push(link(Joint::Fixed, "0", "0", &format!("d{}", k(5)), "0"));
        links.push(link(Joint::Fixed, &format!("a{}", k(6)), "0", "0", "0"));
    }
    Chain {
        convention: Convention::Standard,
        links,
    }
}

fn bench(c: &mut Criterion) {
    let cases: Vec<(&str, Chain)> = vec![
        ("scara", bundled("problems/dh/scara.toml")),
        (
            "puma560-craig",
            bundled("problems/robots/41-puma560-modified.toml"),
        ),
        ("stanford", bundled("problems/robots/30-stanford-arm.toml")),
        ("planar-12r", planar(12)),
        ("planar-30r", planar(30)),
        ("chain-30", thirty()),
    ];
    let mut g = c.benchmark_group("derive+compact+verify");
    g.sample_size(20);
    for (name, chain) in &cases {
        g.bench_function(*name, |b| {
            b.iter(|| {
                let f = chain.forward().expect("within the budget");
                verify_forward(chain, &f).expect("verifies")
            })
        });
    }
    g.finish();
    // The named shared subexpressions of the closed form, found and proven (on a derived chain).
    let mut g = c.benchmark_group("share+prove");
    g.sample_size(20);
    for (name, chain) in &cases {
        let f = chain.forward().expect("within the budget");
        g.bench_function(*name, |b| {
            b.iter(|| kinematex::verify::share_proven(&f, &[]).expect("proven"))
        });
    }
    g.finish();
    // The whole dh-forward solution of the PUMA 560: derived, verified, shared, its page written
    // and every printed form read back.
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("problems/robots/41-puma560-modified.toml");
    let puma = load(&path).expect("loads");
    let mut g = c.benchmark_group("solve");
    g.sample_size(20);
    g.bench_function("puma560-craig page", |b| {
        b.iter(|| kinematex::solve(&puma).expect("solves"))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
