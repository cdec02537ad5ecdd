//! SymPy's `count_ops`, in Rust, for the strings kinematex prints (`solve --format json`).
//!
//! The compactness figures of the guide are SymPy's `count_ops(parse_expr(s, evaluate=False))`
//! summed over the entries of a closed form. This module reproduces that count without Python,
//! so that the compactness test runs from a clone alone; `compactness.rs` cross-checks it
//! against SymPy wherever SymPy is installed.
//!
//! The count is of SymPy's tree, not of the text, so the module models what SymPy builds:
//! - `parse_expr(…, evaluate=False)` turns `a + b`, `a*b`, `a**b` into unevaluated `Add`, `Mul`,
//!   `Pow` (nested sums and products written in a row are flattened), `a - b` into
//!   `Add(a, Mul(-1, b))`, `a/b` into `Mul(a, Pow(b, -1))` and `sqrt(x)` into `Pow(x, 1/2)`; a
//!   unary minus is Python's negation, which *does* evaluate: `-(a + b)` distributes into
//!   `-a - b`, `-3` is the number −3, `-x` is `Mul(-1, x)`.
//! - `count_ops` then counts: a negative number NEG, a fraction DIV; a sum of k terms k − 1
//!   ADD or SUB, plus NEG when every term is negative; a product MUL for each factor after the
//!   first, a leading negative coefficient NEG, a denominator DIV (SymPy's `fraction`, which
//!   multiplies the numerator and the denominator out with its evaluating `Mul`); `x**-1` DIV;
//!   any other power or function one op.
//!
//! What SymPy's evaluation does here is modelled for the numbers kinematex prints (rationals
//! and square roots of integers), symbols, `pi`, `sin`, `cos` and powers with rational
//! exponents; anything else (a float, an unknown function, a name SymPy reads as one of its
//! own objects) is refused with an error rather than counted wrongly.

mod python;
mod sympy;

use num_traits::{One, Signed};

use python::Parser;
use sympy::{Node, as_two_terms, build, coeff_isneg, fraction, minus_one, neg};

/// SymPy's `count_ops(parse_expr(text, evaluate=False))`.
pub fn count_ops(text: &str) -> Result<usize, String> {
    let ast = Parser::new(text)?.parse()?;
    let node = build(&ast)?;
    let mut ops: i64 = 0;
    let mut stack = vec![node];
    while let Some(mut a) = stack.pop() {
        if let Node::Num(q) = &a {
            if !q.is_one() {
                ops += i64::from(q.is_negative()) + i64::from(!q.denom().is_one());
                continue;
            }
        } else if let Node::Mul(_) = a {
            if coeff_isneg(&a) {
                ops += 1; // NEG
                a = if matches!(&a, Node::Mul(f) if f[0] == minus_one()) {
                    as_two_terms(&a).1
                } else {
                    neg(&a)?
                };
            }
            let (n, d) = fraction(&a)?;
            if let Node::Num(k) = &n
                && k.is_integer()
            {
                ops += 1 + i64::from(k.is_negative()); // DIV (and NEG)
                stack.push(d);
                continue;
            } else if !d.is_one() {
                if !matches!(&d, Node::Num(k) if k.is_integer()) {
                    stack.push(d);
                }
                ops += 1; // DIV
                stack.push(n);
                continue;
            }
        } else if let Node::Add(terms) = &a {
            let negs = terms.iter().filter(|t| coeff_isneg(t)).count();
            for t in terms {
                stack.push(if coeff_isneg(t) { neg(t)? } else { t.clone() });
            }
            ops += terms.len() as i64 - 1 + i64::from(negs == terms.len());
            continue;
        }
        if let Node::Pow(b, e) = &a
            && **e == minus_one()
        {
            ops += 1; // DIV
            stack.push((**b).clone());
            continue;
        }
        match a {
            Node::Mul(f) => {
                ops += f.len() as i64 - 1;
                stack.extend(f);
            }
            Node::Pow(b, e) => {
                ops += 1;
                stack.push(*b);
                stack.push(*e);
            }
            Node::Func(_, args) => {
                ops += 1;
                stack.extend(args);
            }
            Node::Add(_) | Node::Num(_) | Node::Sym(_) | Node::Pi => {}
        }
    }
    usize::try_from(ops).map_err(|_| "a negative count".to_string())
}

/// (expression, SymPy's count, read off SymPy 1.14: `count_ops(parse_expr(s, evaluate=False))`).
pub const CASES: &[(&str, usize)] = &[
    ("x", 0),
    ("-x", 1),
    ("x - y", 1),
    ("-x - y", 2),
    ("x/2", 1),
    ("3*x/4", 2),
    ("-3*x/4", 3),
    ("sqrt(3)/2", 3),
    ("-2", 1),
    ("-1/2", 2),
    ("pi/2", 1),
    ("-pi/2", 2),
    ("x**(-1)", 1),
    ("1/x", 1),
    ("2*x**2", 2),
    ("x*x/y", 2),
    ("-(a + b)", 2),
    ("-(a - b)", 1),
    ("-(-a - b)", 1),
    ("-(a + b)*c", 3),
    ("3*(a + b)/2", 4),
    ("-(2*x - 3*y)/4", 4),
    ("-(3*sqrt(2)/16 - sqrt(6)/16)", 8),
    ("(sqrt(2)/4 + sqrt(6)/4)*x", 8),
    ("-sqrt(2)/2*x", 5),
    ("x**2*L1**(-1)", 2),
    ("cos(q2 - pi/2 + 6/5)", 5),
    ("L1*cos(theta1) + L2*cos(theta1 + theta2)", 6),
];

#[cfg(test)]
mod tests {
    use super::{CASES, count_ops};

    #[test]
    fn counts_as_sympy_does() {
        for (text, want) in CASES {
            assert_eq!(count_ops(text), Ok(*want), "{text}");
        }
    }

    #[test]
    fn refuses_what_it_does_not_model() {
        for text in ["1.5*x", "exp(x)", "atan2(y, x)", "x +", "E*x", "x $ y"] {
            assert!(count_ops(text).is_err(), "{text}");
        }
    }
}
