//! The values of a question compared exactly, and written as a person writes them.

use serde_json::Value;

/// Whether two values of a question are the same: strings as exact expressions (their
/// canonical forms identical: `sqrt(3)/2` and `3/(2*sqrt(3))` are one value), arrays and
/// objects entry by entry, other values as they are.
pub fn same_value(a: &Value, b: &Value) -> bool {
    match (a, b) {
        (Value::String(x), Value::String(y)) => x == y || same_expr(x, y).unwrap_or(false),
        (Value::Array(xs), Value::Array(ys)) => {
            xs.len() == ys.len() && xs.iter().zip(ys).all(|(x, y)| same_value(x, y))
        }
        (Value::Object(xs), Value::Object(ys)) => {
            xs.len() == ys.len()
                && xs
                    .iter()
                    .all(|(k, x)| ys.get(k).is_some_and(|y| same_value(x, y)))
        }
        _ => a == b,
    }
}

/// Two printed expressions proven equal by their canonical forms, or `None` if one cannot be
/// read.
fn same_expr(a: &str, b: &str) -> Option<bool> {
    let pa = crate::algebra::lower::printed_value(a)
        .ok()?
        .expand()
        .ok()?;
    let pb = crate::algebra::lower::printed_value(b)
        .ok()?
        .expand()
        .ok()?;
    Some(pa == pb)
}

/// The places a value evaluated to a decimal is shown at (the answers a choice is compared
/// with are exact; a decimal is judged by its places when graded).
pub(crate) const PLACES: usize = 3;

/// A value with each angle in radians written as an answer is written, so that a choice cannot
/// be told by its form: an entry whose cosines or sines have a constant in radians (the value
/// of degrees read as radians, `cos(90)`) is its decimal to [`PLACES`] places where it has no
/// symbols, else the expression with each such constant's unit (`cos(theta1 + 90rad)`, read
/// back and proven the same); the other entries as they are. `None` where an entry cannot be so
/// written.
pub(crate) fn as_written(v: &Value) -> Option<Value> {
    map_entries(v, &|s| {
        let e = crate::algebra::lower::printed_value(s).ok()?;
        if !has_radians(&e) {
            return Some(s.to_string());
        }
        if e.symbols().is_empty() {
            return decimal_of(&e);
        }
        let t = crate::print::sympy::input_syntax(&e)?;
        let back = crate::algebra::lower::value(&t).ok()?;
        (back.expand().ok()? == e.expand().ok()?).then_some(t)
    })
}

/// A value with each string entry (at any depth) written by `f`; `None` where `f` has no form
/// for one.
fn map_entries(v: &Value, f: &dyn Fn(&str) -> Option<String>) -> Option<Value> {
    Some(match v {
        Value::String(s) => Value::String(f(s)?),
        Value::Array(xs) => Value::Array(
            xs.iter()
                .map(|x| map_entries(x, f))
                .collect::<Option<_>>()?,
        ),
        Value::Object(m) => Value::Object(
            m.iter()
                .map(|(k, x)| Some((k.clone(), map_entries(x, f)?)))
                .collect::<Option<_>>()?,
        ),
        other => other.clone(),
    })
}

/// The decimal of an expression without symbols, to [`PLACES`] places; `None` where it is not
/// finite.
fn decimal_of(e: &crate::algebra::expr::Expr) -> Option<String> {
    let x = e.eval(&|_| 0.0);
    x.is_finite().then(|| decimal(x))
}

/// Whether a value has an entry written as a decimal with places (`-9.208`).
pub(crate) fn has_decimal(v: &Value) -> bool {
    any_entry(v, &|s| s.contains('.') && s.parse::<f64>().is_ok())
}

/// Whether a value has an entry without symbols that its decimal does not write as it is
/// (`sqrt(3)/2`, `1/2`; not `-4` or `0.5`): beside a decimal, that form tells a choice apart.
pub(crate) fn has_exact_form(v: &Value) -> bool {
    any_entry(v, &|s| number(s).is_some_and(|x| decimal(x) != s))
}

/// A value with each entry that has no symbols written as its decimal to [`PLACES`] places
/// (`sqrt(3)/2` as `0.866`), the entries with symbols as they are; `None` where one does not
/// evaluate to a finite number.
pub(crate) fn as_decimals(v: &Value) -> Option<Value> {
    map_entries(v, &|s| {
        let e = crate::algebra::lower::printed_value(s).ok()?;
        if e.symbols().is_empty() {
            decimal_of(&e)
        } else {
            Some(s.to_string())
        }
    })
}

/// The value of an entry without symbols, or `None`.
fn number(s: &str) -> Option<f64> {
    let e = crate::algebra::lower::printed_value(s).ok()?;
    e.symbols().is_empty().then(|| e.eval(&|_| 0.0))
}

/// Whether some string entry of a value (at any depth) satisfies `f`.
fn any_entry(v: &Value, f: &dyn Fn(&str) -> bool) -> bool {
    match v {
        Value::String(s) => f(s),
        Value::Array(xs) => xs.iter().any(|x| any_entry(x, f)),
        Value::Object(m) => m.values().any(|x| any_entry(x, f)),
        _ => false,
    }
}

/// A number rounded to [`PLACES`] places as a person writes it: no padded zeros (0.1, not
/// 0.100; 2, not 2.000) and no sign on zero.
fn decimal(x: f64) -> String {
    let t = format!("{x:.p$}", p = PLACES);
    let t = t.trim_end_matches('0').trim_end_matches('.');
    match t.trim_start_matches('-') {
        "0" | "" => "0".to_string(),
        _ => t.to_string(),
    }
}

/// The places a decimal is written with (`0.25`: 2; `3`: 0).
fn places(w: &str) -> i32 {
    w.split_once('.').map_or(0, |(_, f)| f.len() as i32)
}

/// Whether an expression has a cosine or sine of a constant in radians.
fn has_radians(e: &crate::algebra::expr::Expr) -> bool {
    use crate::algebra::angle::Constant;
    use crate::algebra::expr::Expr;
    match e {
        Expr::Cos(f) | Expr::Sin(f) => f
            .consts()
            .iter()
            .any(|(c, _)| matches!(c, Constant::Rad(_))),
        Expr::Pow(b, _) => has_radians(b),
        Expr::Mul(xs) | Expr::Add(xs) => xs.iter().any(has_radians),
        Expr::Num(_) | Expr::Param(_) => false,
    }
}

/// Whether a value written by [`as_written`] reads as `right` all the same: each entry the same
/// text, or a decimal within the rounding of its places of right's value (half a unit in its
/// last place, as `grade` judges a decimal: 0.1 reads as 0.12).
pub(crate) fn reads_as(written: &Value, right: &Value) -> bool {
    match (written, right) {
        (Value::String(w), Value::String(r)) => {
            w == r
                || same_value(written, right)
                || (w.parse::<f64>().is_ok()
                    && crate::algebra::lower::printed_value(r).is_ok_and(|e| {
                        e.symbols().is_empty()
                            && (e.eval(&|_| 0.0) - w.parse::<f64>().unwrap_or(f64::NAN)).abs()
                                <= 0.5 * 10f64.powi(-places(w))
                    }))
        }
        (Value::Array(xs), Value::Array(ys)) => {
            xs.len() == ys.len() && xs.iter().zip(ys).all(|(x, y)| reads_as(x, y))
        }
        (Value::Object(xs), Value::Object(ys)) => {
            xs.len() == ys.len()
                && xs
                    .iter()
                    .all(|(k, x)| ys.get(k).is_some_and(|y| reads_as(x, y)))
        }
        _ => written == right,
    }
}

/// Whether two values have one shape: arrays of the same lengths all the way down, objects of
/// the same keys (a choice of another shape than the answer's gives itself away).
pub(crate) fn same_shape(a: &Value, b: &Value) -> bool {
    match (a, b) {
        (Value::Array(xs), Value::Array(ys)) => {
            xs.len() == ys.len() && xs.iter().zip(ys).all(|(x, y)| same_shape(x, y))
        }
        (Value::Object(xs), Value::Object(ys)) => {
            xs.len() == ys.len()
                && xs
                    .iter()
                    .all(|(k, x)| ys.get(k).is_some_and(|y| same_shape(x, y)))
        }
        (Value::Array(_) | Value::Object(_), _) | (_, Value::Array(_) | Value::Object(_)) => false,
        _ => true,
    }
}

/// A value as a person writes it: a matrix `[[a, b], [c, d]]`, a point `(x, y)`, a list of
/// points `(x1, y1), (x2, y2)`.
pub(crate) fn value_text(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        Value::Array(xs) if xs.iter().all(Value::is_string) => {
            let parts: Vec<String> = xs.iter().map(value_text).collect();
            format!("({})", parts.join(", "))
        }
        Value::Array(xs)
            if xs
                .iter()
                .all(|x| x.as_array().is_some_and(|r| r.iter().all(Value::is_string))) =>
        {
            // A matrix (rows of entries) or a list of points: both are written as rows.
            let rows: Vec<String> = xs
                .iter()
                .map(|r| {
                    let cells: Vec<String> =
                        r.as_array().into_iter().flatten().map(value_text).collect();
                    format!("[{}]", cells.join(", "))
                })
                .collect();
            format!("[{}]", rows.join(", "))
        }
        Value::Object(m) => {
            let parts: Vec<String> = m
                .iter()
                .map(|(k, v)| format!("{k} = {}", value_text(v)))
                .collect();
            parts.join("; ")
        }
        other => other.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn values_compare_exactly() {
        assert!(same_value(&json!("sqrt(3)/2"), &json!("3/(2*sqrt(3))")));
        assert!(!same_value(&json!("sqrt(3)/2"), &json!("0.866025403784")));
        assert!(same_value(&json!([["1/2", "0"]]), &json!([["0.5", "0"]])));
        assert!(!same_value(&json!([["1", "0"]]), &json!([["0", "1"]])));
    }

    #[test]
    fn radians_are_written_as_an_answer_is() {
        // Degrees read as radians: a number to three places, or the unit kept.
        let v = json!([
            "1 + 2*cos(90)",
            "2*sin(90)",
            "sqrt(3)/2",
            "cos(theta1 + 90)",
            "cos(180)"
        ]);
        let w = as_written(&v).unwrap();
        assert_eq!(
            w,
            json!([
                "0.104",
                "1.788",
                "sqrt(3)/2",
                "cos(theta1 + 90rad)",
                "-0.598"
            ])
        );
        assert!(!reads_as(
            &w,
            &json!(["1", "2", "sqrt(3)/2", "cos(theta1)", "-1"])
        ));
        // A decimal within its rounding of the right value reads as it.
        assert!(reads_as(&json!(["0.866"]), &json!(["sqrt(3)/2"])));
        assert!(!reads_as(&json!(["0.867"]), &json!(["sqrt(3)/2"])));
        // Judged by its own places: 0.9 reads as √3/2, 0.8 does not.
        assert!(reads_as(&json!(["0.9"]), &json!(["sqrt(3)/2"])));
        assert!(!reads_as(&json!(["0.8"]), &json!(["sqrt(3)/2"])));
    }

    #[test]
    fn decimals_are_written_without_padded_zeros() {
        let cases = [
            (0.1, "0.1"),
            (0.0996, "0.1"),
            (-0.02, "-0.02"),
            (2.0, "2"),
            (-0.0001, "0"),
            (0.0, "0"),
            (-1.6374, "-1.637"),
            (10.0, "10"),
        ];
        for (x, t) in cases {
            assert_eq!(decimal(x), t, "{x}");
        }
    }

    #[test]
    fn shapes() {
        assert!(same_shape(&json!([["1", "2"]]), &json!([["a", "b"]])));
        assert!(!same_shape(&json!([["1", "2"]]), &json!([["1"], ["2"]])));
    }

    #[test]
    fn values_are_written_as_a_person_writes_them() {
        assert_eq!(value_text(&json!(["3", "-1/2"])), "(3, -1/2)");
        assert_eq!(
            value_text(&json!([["1", "0"], ["0", "1"]])),
            "[[1, 0], [0, 1]]"
        );
    }
}
