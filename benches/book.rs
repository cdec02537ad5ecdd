//! Building the whole bundled book: load, solve and verify every problem, render Markdown and
//! the HTML site with MathML, and write it to a fresh folder (the swap included); and the
//! largest lesson alone.

use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};

use kinematex::render::templates::Templates;
use kinematex::{BuildOptions, Lang};

fn book(c: &mut Criterion) {
    let problems = Path::new(env!("CARGO_MANIFEST_DIR")).join("problems");
    let tmp = tempfile::tempdir().expect("a temporary folder");
    let out = tmp.path().join("book");
    let templates = Templates::builtin();
    let opts = BuildOptions {
        problems: &problems,
        out: &out,
        templates: &templates,
        lang: Lang::En,
    };
    c.bench_function("build the bundled book", |b| {
        b.iter(|| kinematex::build(&opts).expect("the bundled book builds"))
    });
    // The largest lesson: every formula of the book derived, proven exactly and at sampled
    // values, typeset and read back.
    let sheet = problems.join("reference/01-formula-sheet.md");
    c.bench_function("check the formula sheet lesson", |b| {
        b.iter(|| kinematex::book::check_lesson(&sheet, Lang::En).expect("the formula sheet holds"))
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = book
}
criterion_main!(benches);
