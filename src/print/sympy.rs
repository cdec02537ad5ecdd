//! Plain text in SymPy syntax: `cos(theta1 + theta2 - theta4)`, `**`, `sqrt(3)/2`, `pi`.
//! What this prints, SymPy's `parse_expr` reads back as the same expression.

use crate::algebra::expr::Expr;
use crate::algebra::number::Number;

/// An expression in SymPy syntax, read back and proven equal to `e` inside an audit scope.
pub fn sympy(e: &Expr) -> String {
    let text = write(e);
    crate::print::audit::sympy_printed(e, &text);
    text
}

/// An expression in the problem files' syntax: as [`sympy`] writes it, but a constant angle in
/// radians carries its unit (`cos(theta1 + 90rad)`, where SymPy reads `cos(theta1 + 90)`), as
/// an answer file is written. `None` where a constant has no short form with a unit; the
/// caller reads the text back to prove it.
pub(crate) fn input_syntax(e: &Expr) -> Option<String> {
    let mut ok = true;
    let text = write_with(e, &mut |f| {
        let t = f.input();
        ok &= t.is_some();
        t.unwrap_or_default()
    });
    ok.then_some(text)
}

fn write(e: &Expr) -> String {
    write_with(e, &mut |f| f.sympy())
}

fn write_with(
    e: &Expr,
    angle: &mut dyn FnMut(&crate::algebra::angle::AngleForm) -> String,
) -> String {
    match e {
        Expr::Num(n) => n.to_string(),
        Expr::Param(s) => s.name().to_string(),
        Expr::Cos(f) => format!("cos({})", angle(f)),
        Expr::Sin(f) => format!("sin({})", angle(f)),
        Expr::Pow(b, k) => {
            let base = match b.as_ref() {
                Expr::Param(_) | Expr::Cos(_) | Expr::Sin(_) => write_with(b, angle),
                other => format!("({})", write_with(other, angle)),
            };
            if *k < 0 {
                format!("{base}**({k})")
            } else {
                format!("{base}**{k}")
            }
        }
        Expr::Mul(_) => product(e, angle),
        Expr::Add(ts) => signed_sum(ts, |t| write_with(t, angle)),
    }
}

/// A sum written term by term with `write`: `a + b - c`, a leading minus as `-a`. A number with
/// several parts is a sum, so its parts are terms of their own; a term that [`reads_negative`]
/// is written negated after a minus. Both printers write sums this way.
pub(crate) fn signed_sum(ts: &[Expr], mut write: impl FnMut(&Expr) -> String) -> String {
    let mut out = String::new();
    for t in ts {
        let parts = match t {
            Expr::Num(n) => n.parts().into_iter().map(Expr::Num).collect(),
            t => vec![t.clone()],
        };
        for t in parts {
            let neg = reads_negative(&t);
            let body = if neg { write(&t.negate()) } else { write(&t) };
            match (out.is_empty(), neg) {
                (true, true) => out.push('-'),
                (true, false) => {}
                (false, true) => out.push_str(" - "),
                (false, false) => out.push_str(" + "),
            }
            out.push_str(&body);
        }
    }
    out
}

/// Whether a term of a sum is written with a minus: a product whose numeric coefficient reads
/// negative, or a negative number with one part. The negated term then has no leading minus and
/// no top-level sum, so `- body` reads right.
pub(crate) fn reads_negative(t: &Expr) -> bool {
    match t {
        Expr::Num(n) => n.parts().len() == 1 && n.looks_negative(),
        Expr::Mul(fs) => match fs.first() {
            Some(Expr::Num(n)) => n.looks_negative(),
            _ => false,
        },
        _ => false,
    }
}

fn product(e: &Expr, angle: &mut dyn FnMut(&crate::algebra::angle::AngleForm) -> String) -> String {
    let (coef, rest) = e.split_coefficient();
    let factors: Vec<String> = rest
        .iter()
        .map(|f| match f {
            Expr::Add(_) => format!("({})", write_with(f, angle)),
            Expr::Num(n) if n.terms().len() > 1 => format!("({})", write_with(f, angle)),
            f => write_with(f, angle),
        })
        .collect();
    let body = factors.join("*");
    if body.is_empty() {
        return coef.to_string();
    }
    coefficient_times(&coef, &body)
}

/// `k*body` with a rational k written as `-3*body/4`, a surd sum in parentheses.
fn coefficient_times(k: &Number, body: &str) -> String {
    if k.is_one() {
        return body.to_string();
    }
    if let Some(q) = k.as_rational() {
        let neg = q < num_rational::BigRational::from_integer(0.into());
        let a = if neg { -q } else { q };
        let sign = if neg { "-" } else { "" };
        let (n, d) = (a.numer(), a.denom());
        let num = if num_traits::One::is_one(n) {
            body.to_string()
        } else {
            format!("{n}*{body}")
        };
        return if num_traits::One::is_one(d) {
            format!("{sign}{num}")
        } else {
            format!("{sign}{num}/{d}")
        };
    }
    if k.terms().len() == 1 {
        return format!("{k}*{body}");
    }
    format!("({k})*{body}")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::value;

    #[test]
    fn prints_sympy_syntax() {
        let cases = [
            (
                "L1*cos(theta1) + L2*cos(theta1 + theta2)",
                "L1*cos(theta1) + L2*cos(theta1 + theta2)",
            ),
            ("-d3*sin(t1)", "-d3*sin(t1)"),
            ("a - b", "a - b"),
            ("-(a + b)*c", "-(a + b)*c"),
            ("3/4*x", "3*x/4"),
            ("sqrt(3)/2", "sqrt(3)/2"),
            ("x^2/L1", "x**2*L1**(-1)"),
            ("(sqrt(2) + sqrt(6))/4*x", "(sqrt(2)/4 + sqrt(6)/4)*x"),
            ("cos(q2 - 90deg + 1.2rad)", "cos(q2 - pi/2 + 6/5)"),
        ];
        for (src, want) in cases {
            assert_eq!(sympy(&value(src).unwrap()), want, "{src}");
        }
    }

    #[test]
    fn input_syntax_gives_radians_their_unit() {
        let cases = [
            ("cos(theta1 + 90rad)", "cos(theta1 + 90rad)"),
            ("2*sin(30rad + 45rad)", "2*sin(30rad + 45rad)"),
            ("cos(q2 - 90deg + 1.2rad)", "cos(q2 - pi/2 + 1.2rad)"),
            ("L1*cos(theta1)", "L1*cos(theta1)"),
        ];
        for (src, want) in cases {
            let e = value(src).unwrap();
            let text = input_syntax(&e).unwrap();
            assert_eq!(text, want, "{src}");
            assert_eq!(value(&text).unwrap().expand(), e.expand(), "{src}");
        }
    }
}
