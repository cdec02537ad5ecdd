//! Benchmarks of `kinematex practice`: generating 1,000 questions of every topic in turn (each
//! problem written, derived and verified exactly and numerically, its answer taken from the
//! results, the distractors of the multiple-choice ones derived from their mistaken problems),
//! and writing sets of 30, 60 and 120 questions as one HTML page (120: near the most a page holds) (`--format html`: the worked
//! solutions as MathML, the figures inline), whose time grows with the count, not its square.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use kinematex::Lang;
use kinematex::practice::{Options, PracticeSet, generate, html};

fn practice(c: &mut Criterion) {
    let mut g = c.benchmark_group("practice");
    g.sample_size(10);
    g.bench_function("1000 questions, every topic", |b| {
        b.iter(|| {
            let set = generate(black_box(&Options {
                topics: Vec::new(),
                count: 1000,
                seed: 1,
            }))
            .expect("generates");
            assert_eq!(set.questions.len(), 1000);
            set
        })
    });
    g.finish();
}

fn practice_html(c: &mut Criterion) {
    let all = generate(&Options {
        topics: Vec::new(),
        count: 120,
        seed: 1,
    })
    .expect("generates");
    let mut g = c.benchmark_group("practice html");
    g.sample_size(10);
    for n in [30, 60, 120] {
        let set = PracticeSet {
            questions: all.questions[..n].to_vec(),
            ..all.clone()
        };
        g.bench_with_input(BenchmarkId::new("page of", n), &set, |b, set| {
            b.iter(|| html(black_box(set), Lang::En).expect("fits in a page"))
        });
    }
    g.finish();
}

criterion_group!(benches, practice, practice_html);
criterion_main!(benches);
