//! Answers in half angles: `1 - 2*sin(theta2/2)^2` for cos θ2. The engine's canonical forms
//! hold whole multiples of an angle only, so where an answer takes a symbol's half (third,
//! quarter) inside a sine or cosine, that symbol is read as a multiple of a new one
//! (θ2 = 2h) in the answer and in the result alike; both are then whole in h and compare
//! exactly, and cos θ2 = cos 2h = 1 − 2 sin²h follows from the addition formulas.

use crate::algebra::budget::{self, Budget};
use crate::algebra::expr::Expr;
use crate::algebra::parse::Ast;
use crate::algebra::symbol::Symbol;

use crate::algebra::poly::Poly;

/// The largest multiple a symbol is read as (a sixth: a half and a third): larger ones multiply the
/// terms of every entry the symbol is in, and are refused as before, where the answer is read.
const MAX_MULTIPLE: u64 = 6;

/// The symbols an answer takes fractions of, each with the multiple of its new symbol.
#[derive(Debug, Default)]
pub(super) struct HalfAngles {
    by: Vec<(Symbol, i64, Symbol)>,
}

impl HalfAngles {
    /// The fractions of angles in the answer's entries (their texts); entries that do not
    /// parse are passed over (reading them refuses them where they stand).
    pub(super) fn of<'a>(texts: impl Iterator<Item = &'a str>) -> HalfAngles {
        let mut multiple: std::collections::BTreeMap<Symbol, u64> = Default::default();
        for t in texts {
            let Ok(ast) = crate::algebra::parse::parse(t) else {
                continue;
            };
            for (s, k) in crate::algebra::lower::angle_denominators(&ast) {
                let e = multiple.entry(s).or_insert(1);
                *e = num_integer::Integer::lcm(e, &k);
            }
        }
        let by = multiple
            .into_iter()
            .filter(|(_, k)| (2..=MAX_MULTIPLE).contains(k))
            // `~` is no character of a name in a file, so the new symbol is no one's.
            .map(|(s, k)| {
                let h = Symbol::new(&format!("{}~{k}", s.name()));
                (s, k as i64, h)
            })
            .collect();
        HalfAngles { by }
    }

    /// Whether the answer takes no fraction of an angle.
    pub(super) fn is_empty(&self) -> bool {
        self.by.is_empty()
    }

    /// An answer's parsed entry with its fractions of angles made whole.
    pub(super) fn ast(&self, ast: &Ast) -> Ast {
        if self.is_empty() {
            return ast.clone();
        }
        ast.with_symbols_scaled(&self.by)
    }

    /// A value in the problem's symbols (the result, an abbreviation's meaning) in the new
    /// ones.
    pub(super) fn expr(&self, e: &Expr) -> Expr {
        if self.is_empty() {
            return e.clone();
        }
        e.with_symbols_scaled(&self.by)
    }

    /// A result's value in the new symbols with its canonical form; where the answer takes
    /// fractions of angles, the expansion (whose terms the multiples raise) is held to the
    /// answer's budget, and `None` when it runs out.
    pub(super) fn valued(&self, e: &Expr) -> Option<(Expr, Option<Poly>)> {
        if self.is_empty() {
            return Some((e.clone(), e.expand().ok()));
        }
        let value = self.expr(e);
        let (exact, _) = budget::with(Budget::new(budget::ANSWER_WORK), || value.expand());
        Some((value, Some(exact.ok()?)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn value(s: &str) -> Expr {
        crate::algebra::lower::value(s).unwrap()
    }

    #[test]
    fn half_angle_forms_equal_the_whole_angle() {
        // (the answer's form, the result's)
        let cases: &[(&str, &str, bool)] = &[
            ("1 - 2*sin(theta2/2)^2", "cos(theta2)", true),
            ("2*sin(theta2/2)*cos(theta2/2)", "sin(theta2)", true),
            (
                "cos(theta1/2)^2 - sin(theta1/2)^2 + L1",
                "cos(theta1) + L1",
                true,
            ),
            ("4*cos(q1/3)^3 - 3*cos(q1/3)", "cos(q1)", true),
            ("2*cos(theta2/2)^2 - 1", "cos(theta2)", true),
            ("2*cos(theta2/2)^2", "cos(theta2)", false),
            ("1 - 2*sin(theta2/2)^2", "sin(theta2)", false),
        ];
        for (answer, result, equal) in cases {
            let h = HalfAngles::of([*answer].into_iter());
            assert!(!h.is_empty(), "{answer}");
            let ast = h.ast(&crate::algebra::parse::parse(answer).unwrap());
            let a = crate::algebra::lower::lower_value(&ast)
                .unwrap()
                .expand()
                .unwrap();
            let r = h.valued(&value(result)).unwrap().1.unwrap();
            assert_eq!(a == r, *equal, "{answer} = {result}");
        }
    }

    #[test]
    fn whole_angles_and_large_fractions_are_left_as_they_are() {
        assert!(
            HalfAngles::of(["cos(theta1 + theta2)", "L1*sin(2*theta1)"].into_iter()).is_empty()
        );
        // An eighth is beyond the multiples read; lowering refuses it where it stands.
        assert!(HalfAngles::of(["cos(theta1/8)"].into_iter()).is_empty());
        // The multiple is the least common one of all the entries: a half and a third, a sixth.
        let h = HalfAngles::of(["cos(theta1/2)", "sin(theta1/3)"].into_iter());
        assert_eq!(h.by.len(), 1);
        assert_eq!(h.by[0].1, 6);
    }
}
