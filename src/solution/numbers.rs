//! Numbers as pages and JSON write them.

/// A number in fixed precision, without a negative zero.
pub(crate) fn fixed(v: f64, places: usize) -> String {
    let s = format!("{v:.places$}");
    if s.starts_with('-') && s.chars().all(|c| matches!(c, '-' | '0' | '.')) {
        s[1..].to_string()
    } else {
        s
    }
}

/// Rounds for JSON: twelve decimals, so the output does not depend on the last bits.
pub(crate) fn round12(v: f64) -> f64 {
    let r = (v * 1e12).round() / 1e12;
    if r == 0.0 { 0.0 } else { r }
}
