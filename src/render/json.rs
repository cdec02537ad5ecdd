//! A solution's results in machine form: the kind's results, plus the verification record.

use serde_json::{Value, json};

use crate::solution::Solution;

/// The JSON document of a solution (pretty-printed, keys in a fixed order).
pub fn json(s: &Solution) -> String {
    let mut doc = serde_json::Map::new();
    doc.insert("title".into(), json!(s.title));
    doc.insert("kind".into(), json!(s.kind));
    for (k, v) in &s.results {
        doc.insert(k.clone(), v.clone());
    }
    // A solution exists only when every check that ran passed (a failure is an error, never a
    // page); a check with nothing to compare (no sample, no entry) did not run: null.
    let v = &s.verification;
    let ran = |n: usize| if n > 0 { json!(true) } else { Value::Null };
    doc.insert(
        "verification".into(),
        json!({
            "exact": {
                "method": "canonical forms identical (polynomials in sines and cosines of single angle variables, s^2 = 1 - c^2)",
                "entries": v.exact_entries,
                "canonical_terms": v.canonical_terms,
                "passed": ran(v.exact_entries),
            },
            "numeric": {
                "method": "the same quantities computed independently in floating point with nalgebra",
                "samples": v.numeric_samples,
                "tolerance": v.tolerance,
                "passed": ran(v.numeric_samples),
            },
            "printed": {
                "method": "every printed expression (SymPy text and LaTeX) read back by kinematex's parser and proven equal to the result it shows",
                "expressions": v.printed,
                "passed": ran(v.printed),
            }
        }),
    );
    let mut out = serde_json::to_string_pretty(&Value::Object(doc)).expect("JSON serialises");
    out.push('\n');
    out
}
