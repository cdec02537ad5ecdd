//! Hand arithmetic: the lines a student writes in a timed exam, built from the verified values
//! and proven as printed.
//!
//! - A row by a column, each coordinate times the entry of the row it meets, as the notes write
//!   it: `3(0.8) + 2(0.6) = 2.4 + 1.2 = 3.6`. Every side of the line is read back from its
//!   LaTeX and proven equal to the verified entry of the product (inside the solve's audit
//!   scope; a side that differs fails the verification).
//! - Numbers as a person writes them: an exact number as the printers write it (a short decimal
//!   as given, 0.4318; a surd as √3/2); a number known only in floating point at
//!   [`PLACES`] decimals with the trailing zeros dropped, after ≈ (1.3, not 1.300000); an angle
//!   in radians at [`PLACES`] decimals and in degrees at [`DEGREE_PLACES`]
//!   (0.9273 rad = 53.13°).

use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::symbol::Symbol;
use crate::print::latex::Legend;
use crate::print::sympy::signed_sum;
use crate::solution::Block;
use crate::solution::present::tex;
use crate::solution::words::{Msg, Words};

/// Decimals of a value known only in floating point.
pub(crate) const PLACES: usize = 4;

/// Decimals of an angle in degrees.
pub(crate) const DEGREE_PLACES: usize = 2;

/// `x` rounded to `places` decimals, trailing zeros (and a bare point) dropped, never `-0`:
/// 1.3, 0.9273, −6.
pub(crate) fn rounded(x: f64, places: usize) -> String {
    let s = format!("{x:.places$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        &s
    };
    if s == "-0" { "0".into() } else { s.to_string() }
}

/// A value known only in floating point, at [`PLACES`] decimals.
pub(crate) fn approx(x: f64) -> String {
    rounded(x, PLACES)
}

/// An angle as inline LaTeX: `0.9273\ \mathrm{rad} = 53.13^\circ`.
pub(crate) fn angle(a: f64) -> String {
    format!(
        "{}\\,\\mathrm{{rad}} = {}^\\circ",
        approx(a),
        rounded(a.to_degrees(), DEGREE_PLACES)
    )
}

/// An angle as a short cell: `0.9273 (53.13°)`. The space is `\\enspace`: a code host's
/// Markdown would read `\\;` as an escaped `;` (the Markdown rule in the README).
pub(crate) fn angle_cell(a: f64) -> String {
    format!(
        "{}\\enspace({}^\\circ)",
        approx(a),
        rounded(a.to_degrees(), DEGREE_PLACES)
    )
}

/// A factor in parentheses, the way a student writes it after a number: `(0.8)`, `(-0.6)`,
/// `\left(-\frac{\sqrt{3}}{2}\right)`.
fn bracketed_in(e: &Expr, print: &dyn Fn(&Expr) -> String) -> String {
    let t = print(e);
    if t.contains("\\frac") || t.contains("\\sqrt") || t.contains(' ') {
        format!("\\left({t}\\right)")
    } else {
        format!("({t})")
    }
}

/// A coordinate in front of a bracket: bare (`3`, and `-5` first), bracketed when it is
/// negative after a plus or not a single number (`(-2)`, `\\left(…\\right)`).
fn leading(e: &Expr, first: bool, print: &dyn Fn(&Expr) -> String) -> String {
    let t = print(e);
    let compound = t.contains(' ') || t.contains("\\frac") || t.contains("\\sqrt");
    if compound {
        bracketed_in(e, print)
    } else if t.starts_with('-') && !first {
        format!("({t})")
    } else {
        t
    }
}

/// One row of a matrix times a column, as the three sides a student writes: the products
/// written out, their values, and the entry of the result.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct RowByColumn {
    /// `3(0.8) + 2(0.6) + 1(0)`.
    pub(crate) written: String,
    /// `2.4 + 1.2`, or `None` when it would only repeat a side.
    pub(crate) products: Option<String>,
    /// `3.6`.
    pub(crate) result: String,
}

impl RowByColumn {
    /// `written = products = result`.
    pub(crate) fn line(&self) -> String {
        match &self.products {
            Some(p) => format!("{} = {p} = {}", self.written, self.result),
            None => format!("{} = {}", self.written, self.result),
        }
    }
}

/// The signed terms of a printed sum, sorted: `a - b + c` gives `+a`, `+c`, `-b` (a sign
/// inside braces or brackets is part of its term).
fn terms(s: &str) -> Vec<String> {
    let mut out = Vec::new();
    let (mut depth, mut cur, mut sign) = (0i32, String::new(), '+');
    let mut rest = s.trim();
    if let Some(r) = rest.strip_prefix('-') {
        sign = '-';
        rest = r;
    }
    while let Some(c) = rest.chars().next() {
        if depth == 0 && (rest.starts_with(" + ") || rest.starts_with(" - ")) {
            out.push(format!("{sign}{}", cur.trim()));
            cur.clear();
            sign = if rest.starts_with(" + ") { '+' } else { '-' };
            rest = &rest[3..];
            continue;
        }
        match c {
            '{' | '(' => depth += 1,
            '}' | ')' => depth -= 1,
            _ => {}
        }
        cur.push(c);
        rest = &rest[c.len_utf8()..];
    }
    out.push(format!("{sign}{}", cur.trim()));
    out.sort();
    out
}

/// `row · column`, proven as printed: each side is read back and proven equal to `want`, the
/// verified entry of the product (a mismatch fails the verification of the solve it is part
/// of). `None` if the expansion of a product passes the budgets (then no line is written).
pub(crate) fn row_by_column(
    row: &[Expr],
    column: &[Expr],
    want: &Expr,
    lg: &Legend,
) -> Option<RowByColumn> {
    row_by_column_in(row, column, want, lg, &|e| tex(e, lg))
}

/// [`row_by_column`] with the numbers printed by `print` (a page whose matrices write ½ as a
/// fraction writes its hand arithmetic so too).
pub(crate) fn row_by_column_in(
    row: &[Expr],
    column: &[Expr],
    want: &Expr,
    lg: &Legend,
    print: &dyn Fn(&Expr) -> String,
) -> Option<RowByColumn> {
    let written: Vec<String> = row
        .iter()
        .zip(column)
        .enumerate()
        .map(|(j, (entry, coord))| {
            format!(
                "{}{}",
                leading(coord, j == 0, print),
                bracketed_in(entry, print)
            )
        })
        .collect();
    let written = written.join(" + ");
    // A product's value in the printers' form: expanded exactly, then written back.
    let mut values = Vec::new();
    for (entry, coord) in row.iter().zip(column) {
        let p = Expr::mul(vec![coord.clone(), entry.clone()])
            .expand()
            .ok()?;
        if !p.is_zero() {
            values.push(Expr::from_poly(&p));
        }
    }
    let result = print(want);
    // The products are a step of their own only where adding them does something: the
    // result's own terms in another order are not written twice.
    let products = match values.len() {
        0 => None,
        _ => {
            let s = signed_sum(&values, |e| print(e));
            (s != result && s != written && terms(&s) != terms(&result)).then_some(s)
        }
    };
    for side in [Some(&written), products.as_ref(), Some(&result)]
        .into_iter()
        .flatten()
    {
        crate::print::audit::latex_printed(want, side, lg);
    }
    Some(RowByColumn {
        written,
        products,
        result,
    })
}

/// The rows `x'`, `y'` (and `z'`) of a matrix times a column, as `aligned` lines; the
/// homogeneous row is left out (it gives w). `names` are the left sides (`x'`, `y'` …), one a
/// row shown.
pub(crate) fn product_lines(
    m: &crate::algebra::matrix::Matrix<Expr>,
    column: &[Expr],
    result: &[Expr],
    names: &[&str],
    lg: &Legend,
) -> Option<String> {
    let mut lines = Vec::new();
    for (i, name) in names.iter().enumerate() {
        let row: Vec<Expr> = (0..m.cols()).map(|j| m.get(i, j).clone()).collect();
        let rc = row_by_column(&row, column, &result[i], lg)?;
        lines.push(format!("{name} &= {}", rc.line()));
    }
    Some(format!(
        "\\begin{{aligned}} {} \\end{{aligned}}",
        lines.join(" \\\\ ")
    ))
}

/// The cosine and sine of a constant angle as a student writes them before filling in a
/// matrix, with the decimal the approximate matrices use where the value is a surd:
/// `\cos 30^{\circ} = \frac{\sqrt{3}}{2} \approx 0.866, \quad \sin 30^{\circ} = 0.5`, then a
/// sentence on how surds are written. Nothing for an angle with symbols or a value that is
/// not a number.
pub(crate) fn special_values(f: &AngleForm, lg: &Legend) -> Vec<Block> {
    special_values_in(f, lg, &|e| tex(e, lg))
}

/// [`special_values`] with the values printed by `print`.
pub(crate) fn special_values_in(
    f: &AngleForm,
    lg: &Legend,
    print: &dyn Fn(&Expr) -> String,
) -> Vec<Block> {
    if !f.is_constant() {
        return Vec::new();
    }
    let a = crate::print::latex::angle(f);
    let mut parts = Vec::new();
    for (name, v) in [("\\cos", Expr::cos(f)), ("\\sin", Expr::sin(f))] {
        if !matches!(v, Expr::Num(_)) {
            return Vec::new();
        }
        let near = crate::solution::present::approx(&v)
            .map(|d| format!(" \\approx {d}"))
            .unwrap_or_default();
        let shown = print(&v);
        crate::print::audit::latex_printed(&v, &shown, lg);
        parts.push(format!("{name} {a} = {shown}{near}"));
    }
    let math = parts.join(", \\quad ");
    let mut out = vec![
        Block::Text(Words::new(Msg::HandSpecialValues)),
        Block::Math(math.clone()),
    ];
    if math.contains("\\sqrt") {
        out.push(Block::Text(Words::new(Msg::HandSurds)));
    }
    out
}

/// An expression of numbers and symbols with each symbol's number put in, in the
/// expression's own order, as a student writes the substitution: `L_{12} - L_{4}` with
/// L12 = 0.4 and L4 = 0.1 is `0.4 - 0.1`. `number` gives a symbol's number as written
/// (`None`: no number, no line). Sines, cosines and nested powers are not written.
pub(crate) fn substituted(e: &Expr, number: &dyn Fn(&Symbol) -> Option<String>) -> Option<String> {
    let atom = |e: &Expr| -> Option<String> {
        match e {
            Expr::Param(s) => number(s),
            Expr::Num(_) => Some(tex(e, &Legend::default())),
            Expr::Pow(b, k) => match b.as_ref() {
                Expr::Param(s) => {
                    let v = number(s)?;
                    Some(if v.starts_with('-') {
                        format!("({v})^{{{k}}}")
                    } else {
                        format!("{v}^{{{k}}}")
                    })
                }
                _ => None,
            },
            _ => None,
        }
    };
    let product = |e: &Expr| -> Option<String> {
        match e {
            Expr::Mul(fs) => {
                let mut out = String::new();
                for (i, f) in fs.iter().enumerate() {
                    let t = atom(f)?;
                    if i == 0 && matches!(f, Expr::Num(_)) {
                        out.push_str(&t);
                    } else {
                        out.push_str(&format!("({t})"));
                    }
                }
                Some(out)
            }
            e => atom(e),
        }
    };
    match e {
        Expr::Add(ts) => {
            let mut out = String::new();
            for t in ts {
                let neg = crate::print::sympy::reads_negative(t);
                let body = product(&if neg { t.clone().negate() } else { t.clone() })?;
                match (out.is_empty(), neg) {
                    (true, true) => out.push('-'),
                    (true, false) => {}
                    (false, true) => out.push_str(" - "),
                    (false, false) => out.push_str(" + "),
                }
                out.push_str(&body);
            }
            Some(out)
        }
        e => product(e),
    }
}

/// Whether every entry is a number (hand arithmetic is written for numbers only).
pub(crate) fn numeric<'a>(es: impl IntoIterator<Item = &'a Expr>) -> bool {
    es.into_iter().all(|e| e.symbols().is_empty())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::value;

    fn e(s: &str) -> Expr {
        value(s).unwrap()
    }

    #[test]
    fn rounded_drops_padding_and_negative_zero() {
        for (x, places, want) in [
            (1.3, 4, "1.3"),
            (1.300000001, 4, "1.3"),
            (0.9272952180016122, 4, "0.9273"),
            (53.13010235415598, 2, "53.13"),
            (-6.0, 4, "-6"),
            (-0.00001, 4, "0"),
            (0.03125, 6, "0.03125"),
            (100.0, 2, "100"),
            (-1.5395408, 4, "-1.5395"),
        ] {
            assert_eq!(rounded(x, places), want, "{x} at {places}");
        }
    }

    #[test]
    fn angles_in_radians_and_degrees() {
        assert_eq!(
            angle(0.9272952180016122),
            "0.9273\\,\\mathrm{rad} = 53.13^\\circ"
        );
        assert_eq!(angle_cell(-1.5395408), "-1.5395\\enspace(-88.21^\\circ)");
        assert_eq!(angle(0.0), "0\\,\\mathrm{rad} = 0^\\circ");
    }

    #[test]
    fn rows_by_columns_as_the_notes_write_them() {
        let lg = Legend::default();
        let cases: [(&[&str], &[&str], &str, &str); 6] = [
            (
                &["0.8", "0.6"],
                &["3", "2"],
                "3.6",
                "3(0.8) + 2(0.6) = 2.4 + 1.2 = 3.6",
            ),
            (
                &["-0.6", "0.8"],
                &["3", "2"],
                "-0.2",
                "3(-0.6) + 2(0.8) = -1.8 + 1.6 = -0.2",
            ),
            (
                &["1", "0", "-1"],
                &["4", "5", "1"],
                "3",
                "4(1) + 5(0) + 1(-1) = 4 - 1 = 3",
            ),
            (&["0", "-1"], &["2", "5"], "-5", "2(0) + 5(-1) = -5"),
            (
                &["0", "1", "-sqrt(3)/2", "5"],
                &["2", "4", "6", "1"],
                "9 - 3*sqrt(3)",
                "2(0) + 4(1) + 6\\left(-\\frac{\\sqrt{3}}{2}\\right) + 1(5) = 4 - 3\\sqrt{3} + 5 = 9 - 3\\sqrt{3}",
            ),
            (&["1", "0"], &["-5", "-2"], "-5", "-5(1) + (-2)(0) = -5"),
        ];
        for (row, col, want, line) in cases {
            let row: Vec<Expr> = row.iter().map(|s| e(s)).collect();
            let col: Vec<Expr> = col.iter().map(|s| e(s)).collect();
            let rc = row_by_column(&row, &col, &e(want), &lg).unwrap();
            assert_eq!(rc.line(), line);
        }
    }

    #[test]
    fn a_sum_of_the_results_own_terms_is_not_a_step() {
        let lg = Legend::default();
        // (√6/4)(1/2) + (−1/2)(√3/2) + (√6/4)(0): the products are the result's two terms.
        let row = [e("1/2"), e("sqrt(3)/2"), e("0")];
        let col = [e("sqrt(6)/4"), e("-1/2"), e("sqrt(6)/4")];
        let rc = row_by_column(&row, &col, &e("sqrt(6)/8 - sqrt(3)/4"), &lg).unwrap();
        assert_eq!(rc.products, None, "{}", rc.line());
        assert_eq!(terms("a - b + c"), ["+a", "+c", "-b"]);
        assert_eq!(terms("-\\frac{1}{4} - x"), ["-\\frac{1}{4}", "-x"]);
        assert_eq!(terms("(a - b)"), ["+(a - b)"]);
        // Printed by another rule: ½ as a fraction.
        let print =
            |x: &Expr| crate::print::latex::latex(x, crate::print::latex::Notation::Compact, &lg);
        let rc = row_by_column_in(&[e("1/2")], &[e("3")], &e("3/2"), &lg, &print).unwrap();
        assert_eq!(rc.line(), "3\\left(\\frac{1}{2}\\right) = \\frac{3}{2}");
    }

    #[test]
    fn substitution_in_the_expressions_order() {
        let number = |s: &Symbol| match s.name() {
            "L12" => Some("0.4".to_string()),
            "L4" => Some("0.1".to_string()),
            "a" => Some("-2".to_string()),
            _ => None,
        };
        for (src, want) in [
            ("L12 - L4", Some("0.4 - 0.1")),
            ("2*L12*L4 + a^2", Some("2(0.4)(0.1) + (-2)^{2}")),
            ("-L4 + L12", Some("-0.1 + 0.4")),
            ("L12 + b", None),
            ("cos(L12)", None),
        ] {
            assert_eq!(substituted(&e(src), &number).as_deref(), want, "{src}");
        }
    }

    #[test]
    fn every_side_is_read_back_and_a_wrong_result_is_caught() {
        let lg = Legend::default();
        let row = [e("0.8"), e("0.6")];
        let col = [e("3"), e("2")];
        let ((), audit) = crate::print::audit::scope(|| {
            row_by_column(&row, &col, &e("3.6"), &lg).unwrap();
        });
        assert!(audit.mismatches.is_empty(), "{:?}", audit.mismatches);
        assert!(audit.proven >= 3, "{}", audit.proven);
        // A result that is not the product: every side that reads as 3.6 is refused.
        let ((), audit) = crate::print::audit::scope(|| {
            row_by_column(&row, &col, &e("3.5"), &lg).unwrap();
        });
        assert_eq!(audit.mismatches.len(), 2, "{:?}", audit.mismatches);
    }
}
