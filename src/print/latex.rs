//! LaTeX in the notes' notation: c_{1}, s_{1} for a single joint, C_{12}, S_{124} for sums
//! and differences of joint angles, with a legend that defines every abbreviation; or in full
//! (\cos\theta_{1}). The names are the `Legend`'s.

use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::number::Number;
pub(crate) use crate::print::legend::Legend;
use num_traits::Signed;

/// How sines and cosines are written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Notation {
    /// c_{1}, S_{124}, with a legend.
    Compact,
    /// \cos\theta_{1}, \sin(\theta_{1}+\theta_{2}-\theta_{4}).
    Full,
}

/// One legend line: the abbreviation, its definition, and both in plain text.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct LegendEntry {
    pub(crate) latex: String,
    pub(crate) definition: String,
    pub(crate) name: String,
    pub(crate) sympy: String,
}

/// The legend's lines are printed text: this printer writes them (and they are proven).
impl Legend {
    /// The legend lines in document order of the forms: single angles first, then by form.
    pub(crate) fn entries(&self) -> Vec<LegendEntry> {
        let mut out = Vec::new();
        for (f, n, abbreviations) in self.named() {
            for a in abbreviations {
                let func = a.func;
                let entry = LegendEntry {
                    latex: a.latex,
                    definition: format!("\\{func}({})", f.latex()),
                    name: format!("{}{}", a.letter, n.replace(['{', '}', '\\'], "")),
                    sympy: format!("{func}({})", f.sympy()),
                };
                // What the legend says an abbreviation means is printed text too.
                crate::print::audit::latex_printed(
                    &a.meaning,
                    &entry.definition,
                    &Legend::default(),
                );
                crate::print::audit::latex_printed(&a.meaning, &entry.latex, self);
                crate::print::audit::sympy_printed(&a.meaning, &entry.sympy);
                out.push(entry);
            }
        }
        out
    }
}

/// An angle form in LaTeX in full (`q_{2}-90^{\circ}`), read back and proven inside an audit
/// scope.
pub(crate) fn angle(f: &AngleForm) -> String {
    let text = f.latex();
    crate::print::audit::angle_printed(f, &text);
    text
}

/// An expression in LaTeX.
/// Inside an audit scope the text is read back (abbreviations by the legend) and proven equal
/// to `e`.
pub fn latex(e: &Expr, notation: Notation, legend: &Legend) -> String {
    let p = Printer { notation, legend };
    let text = p.expr(e);
    crate::print::audit::latex_printed(e, &text, legend);
    text
}

/// A number in LaTeX: `3`, `-\frac{1}{2}`, `\frac{\sqrt{3}}{2}`, `0.4318` (a rational is a decimal
/// by the book's rule, [`crate::print::numbers::written_decimal`]); read back and proven
/// inside an audit scope.
pub(crate) fn number(n: &Number) -> String {
    let text = write_number(n);
    crate::print::audit::latex_printed(&Expr::Num(n.clone()), &text, &Legend::default());
    text
}

fn write_number(n: &Number) -> String {
    if n.is_zero() {
        return "0".to_string();
    }
    let mut out = String::new();
    for (i, (k, q)) in n.terms().iter().enumerate() {
        let neg = q < &num_rational::BigRational::from_integer(0.into());
        if i > 0 {
            out.push_str(if neg { " - " } else { " + " });
        } else if neg {
            out.push('-');
        }
        // A decimal of the problem (0.4318) is written as given: see the book's number rule.
        if let Some(d) = crate::print::numbers::written_decimal(&q.abs()) {
            out.push_str(&d);
            if *k != 1 {
                out.push_str(&format!("\\sqrt{{{k}}}"));
            }
            continue;
        }
        let num = q.numer().magnitude().to_string();
        let den = q.denom().to_string();
        let top = match (*k, num.as_str()) {
            (1, _) => num.clone(),
            (k, "1") => format!("\\sqrt{{{k}}}"),
            (k, _) => format!("{num}\\sqrt{{{k}}}"),
        };
        if den == "1" {
            out.push_str(&top);
        } else {
            out.push_str(&format!("\\frac{{{top}}}{{{den}}}"));
        }
    }
    out
}

struct Printer<'a> {
    notation: Notation,
    legend: &'a Legend,
}

impl Printer<'_> {
    fn expr(&self, e: &Expr) -> String {
        match e {
            Expr::Num(n) => write_number(n),
            Expr::Param(s) => s.latex(),
            Expr::Cos(f) => self.trig(f, false, None),
            Expr::Sin(f) => self.trig(f, true, None),
            Expr::Pow(b, k) => match b.as_ref() {
                Expr::Cos(f) => self.trig(f, false, Some(*k)),
                Expr::Sin(f) => self.trig(f, true, Some(*k)),
                Expr::Param(s) => format!("{}^{{{k}}}", s.latex()),
                other => format!("\\left({}\\right)^{{{k}}}", self.expr(other)),
            },
            Expr::Mul(_) => self.product(e),
            Expr::Add(ts) => crate::print::sympy::signed_sum(ts, |t| self.expr(t)),
        }
    }

    fn trig(&self, f: &AngleForm, sin: bool, power: Option<i32>) -> String {
        let pow = power.map(|k| format!("^{{{k}}}")).unwrap_or_default();
        if self.notation == Notation::Compact
            && let Some(n) = self.legend.name(f)
        {
            let single = f.terms().len() == 1;
            let letter = match (sin, single) {
                (false, true) => "c",
                (true, true) => "s",
                (false, false) => "C",
                (true, false) => "S",
            };
            return format!("{letter}_{{{n}}}{pow}");
        }
        let func = if sin { "\\sin" } else { "\\cos" };
        match f.terms() {
            [(s, 1)] if f.is_constant_free() => format!("{func}{pow} {}", s.latex()),
            _ => format!("{func}{pow}\\left({}\\right)", f.latex()),
        }
    }

    fn product(&self, e: &Expr) -> String {
        let (coef, rest) = e.split_coefficient();
        let mut parts: Vec<String> = Vec::new();
        for f in &rest {
            parts.push(match f {
                Expr::Add(_) => format!("\\left({}\\right)", self.expr(f)),
                Expr::Num(n) if n.terms().len() > 1 => {
                    format!("\\left({}\\right)", write_number(n))
                }
                f => self.expr(f),
            });
        }
        let body = parts.join(" ");
        if body.is_empty() {
            return write_number(&coef);
        }
        if coef.is_one() {
            return body;
        }
        if (-&coef).is_one() {
            return format!("-{body}");
        }
        if coef.terms().len() > 1 {
            return format!("\\left({}\\right) {body}", write_number(&coef));
        }
        format!("{} {body}", write_number(&coef))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::value;

    fn both(src: &str) -> (String, String) {
        let e = value(src).unwrap();
        let legend = Legend::for_exprs([&e]);
        (
            latex(&e, Notation::Compact, &legend),
            latex(&e, Notation::Full, &legend),
        )
    }

    #[test]
    fn notes_notation() {
        let cases = [
            (
                "L11*cos(theta1) + L2*cos(theta1+theta2)",
                "L_{11} c_{1} + L_{2} C_{12}",
                "L_{11} \\cos \\theta_{1} + L_{2} \\cos\\left(\\theta_{1}+\\theta_{2}\\right)",
            ),
            (
                "sin(theta1+theta2-theta4)",
                "S_{124}",
                "\\sin\\left(\\theta_{1}+\\theta_{2}-\\theta_{4}\\right)",
            ),
            (
                "-sqrt(3)/2*a",
                "-\\frac{\\sqrt{3}}{2} a",
                "-\\frac{\\sqrt{3}}{2} a",
            ),
            (
                "cos(q10 + q11)",
                "C_{10,11}",
                "\\cos\\left(q_{10}+q_{11}\\right)",
            ),
            (
                "cos(2*t1)",
                "\\cos\\left(2t_{1}\\right)",
                "\\cos\\left(2t_{1}\\right)",
            ),
        ];
        for (src, compact, full) in cases {
            assert_eq!(both(src), (compact.to_string(), full.to_string()), "{src}");
        }
    }

    #[test]
    fn decimals_of_the_problem_are_written_as_given() {
        // (input, compact LaTeX): a denominator with a factor 5 is a decimal, halves and
        // quarters stay fractions; each text is read back and proven (the audit scope).
        let cases = [
            ("0.4318*cos(q2)", "0.4318 c_{2}"),
            ("-0.0203*x + 0.15005", "-0.0203 x + 0.15005"),
            ("x/2 + 3/4*y", "\\frac{1}{2} x + \\frac{3}{4} y"),
            ("0.8*sqrt(2)", "0.8\\sqrt{2}"),
            ("-sqrt(3)/20", "-0.05\\sqrt{3}"),
            ("1/3*a", "\\frac{1}{3} a"),
            ("1.64 - sqrt(3)/2", "1.64 - \\frac{\\sqrt{3}}{2}"),
        ];
        for (src, want) in cases {
            let e = value(src).unwrap();
            let legend = Legend::for_exprs([&e]);
            let (text, audit) =
                crate::print::audit::scope(|| latex(&e, Notation::Compact, &legend));
            assert_eq!(text, want, "{src}");
            assert!(audit.mismatches.is_empty(), "{src}: {:?}", audit.mismatches);
            assert_eq!(audit.proven, 1, "{src}");
        }
    }

    #[test]
    fn a_symbol_named_like_an_abbreviation_keeps_its_name() {
        let e = value("c1*cos(theta1) + C12*sin(theta1 + theta2) + s2*cos(theta2)").unwrap();
        let legend = Legend::for_exprs([&e]);
        assert_eq!(
            latex(&e, Notation::Compact, &legend),
            "c_{1} \\cos \\theta_{1} + C_{12} \\sin\\left(\\theta_{1}+\\theta_{2}\\right) + s_{2} \\cos \\theta_{2}"
        );
    }

    #[test]
    fn colliding_names_get_signs() {
        let e = value("cos(t1 + t2 - t4) + cos(t1 + t2 + t4)").unwrap();
        let legend = Legend::for_exprs([&e]);
        assert_eq!(latex(&e, Notation::Compact, &legend), "C_{12-4} + C_{124}");
        let names: Vec<String> = legend.entries().into_iter().map(|l| l.name).collect();
        assert_eq!(names, ["C12-4", "S12-4", "C124", "S124"]);
    }
}
