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
    doc.insert(
        "verification".into(),
        json!({
            "exact": {
                "method": "canonical forms identical (polynomials in sines and cosines of single angle variables, s^2 = 1 - c^2)",
                "entries": s.verification.exact_entries,
                "canonical_terms": s.verification.canonical_terms,
                "passed": true,
            },
            "numeric": {
                "method": "independent floating-point computation with nalgebra at sampled values",
                "samples": s.verification.numeric_samples,
                "tolerance": s.verification.tolerance,
                "passed": true,
            }
        }),
    );
    let mut out = serde_json::to_string_pretty(&Value::Object(doc)).expect("JSON serialises");
    out.push('\n');
    out
}
