//! The one lexer of the expression syntax, shared by the problem files' scalar expressions
//! ([`crate::algebra::parse`]), the statements of a lesson's blocks (`lesson::syntax`) and the
//! angle formulas of a graded answer (`grade::angles`).
//!
//! The three read the same tokens: numbers (digits with a decimal point, `0.8`, `.5`), a unit
//! right after a number (`90deg`, `90°`, `1.2rad`), names (a letter or `_`, then letters,
//! digits and `_`), the operators `+ - * / ^` (`−`, U+2212, is `-`) and parentheses. What
//! differs is data the caller gives, a [`Syntax`]: the punctuation it accepts besides these, the
//! other spellings of `^` and `*`, how names are spelt, and how numbers are read ([`Numbers`]).
//! A refusal is a [`LexError`] at a byte span; each caller words it as its users read it.

use std::ops::Range;

use num_bigint::BigInt;
use num_rational::BigRational;

/// The most digits a number literal may have.
pub(crate) const MAX_DIGITS: usize = 60;
/// The largest decimal exponent of a number literal (`1e40`).
pub(crate) const MAX_EXP10: i64 = 40;

thread_local! {
    static READING_BACK: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Runs `f` with the limits for reading back kinematex's own printed text: no limit on the
/// length, the digits of a number, the exponent of a power or the size of a constant angle
/// (the printed form of a result can be larger than any input), and nesting up to
/// `parse::READ_BACK_DEPTH` levels. Inputs always get the documented limits.
pub(crate) fn read_back<T>(f: impl FnOnce() -> T) -> T {
    let before = READING_BACK.with(|r| r.replace(true));
    let out = f();
    READING_BACK.with(|r| r.set(before));
    out
}

/// Whether the input limits are lifted (inside [`read_back`]).
pub(crate) fn reading_back() -> bool {
    READING_BACK.with(|r| r.get())
}

/// The unit written after a number.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Unit {
    Deg,
    Rad,
}

/// A token of the expression syntax; its byte span stands beside it.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Token {
    /// A number with its unit: its exact value, or `None` where the syntax keeps numbers as
    /// text (the span is the text, [`Numbers::Text`]).
    Num(Option<BigRational>, Option<Unit>),
    /// A name, as the syntax spells it ([`Names`]).
    Name(String),
    /// An operator or a bracket: `+ - * / ^ ( )` or one of the syntax's punctuation.
    Op(char),
}

/// How a syntax spells names.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Names {
    /// Through [`crate::algebra::symbol::spelling`]: brought to NFKC (`Ｌ1` is `L1`), and
    /// refused where a character is no letter of the syntax (a look-alike, a superscript).
    Spelling,
    /// As written, with `θ` read as `theta`.
    Theta,
}

/// How a syntax reads numbers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Numbers {
    /// Exact values with exponents (`1e-3`, within ±[`MAX_EXP10`]) and units; letters right
    /// after a number (`2L1`) and a unit after a space (`90 deg`) are refused.
    Exact,
    /// Kept as text for the scalar parser to read: a number (with its exponent) and the
    /// letters or `°` right after it are one token, with no value.
    Text,
    /// Exact decimals with units, no exponents; letters right after a number are a name of
    /// their own, and a `.` alone is a number (refused as one).
    Decimal,
}

/// What a syntax accepts besides numbers, names, `+ - * / ^`, `−` and parentheses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Syntax {
    /// Punctuation tokens of its own, each a character (`"[],;="`).
    pub(crate) punctuation: &'static str,
    /// Whether `**` is `^`.
    pub(crate) double_star: bool,
    /// Whether `·` and `×` are `*`.
    pub(crate) times_signs: bool,
    /// How names are spelt.
    pub(crate) names: Names,
    /// How numbers are read.
    pub(crate) numbers: Numbers,
}

/// The problem files' scalar expressions.
pub(crate) const SCALAR: Syntax = Syntax {
    punctuation: "",
    double_star: true,
    times_signs: false,
    names: Names::Spelling,
    numbers: Numbers::Exact,
};

/// A lesson's statements: matrices, arguments, claims and `let`.
pub(crate) const LESSON: Syntax = Syntax {
    punctuation: "[],;=",
    double_star: true,
    times_signs: true,
    names: Names::Spelling,
    numbers: Numbers::Text,
};

/// A graded answer's angle formulas: arguments of `atan2(y, x)`.
pub(crate) const ANSWER: Syntax = Syntax {
    punctuation: ",",
    double_star: false,
    times_signs: false,
    names: Names::Theta,
    numbers: Numbers::Decimal,
};

/// Why a text is not a sequence of tokens of the syntax.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum LexError {
    /// A character the syntax does not use, at its span.
    Unexpected { at: Range<usize>, c: char },
    /// A number with two decimal points; `mantissa` is the digits and points, `at` the
    /// number with its exponent.
    TwoPoints {
        at: Range<usize>,
        mantissa: Range<usize>,
    },
    /// A number of more than [`MAX_DIGITS`] digits.
    Digits { at: Range<usize>, digits: usize },
    /// A number with no digit (`.`, [`Numbers::Decimal`] only).
    NoDigits { at: Range<usize> },
    /// A decimal exponent beyond ±[`MAX_EXP10`] (`1e999`), at the number with it.
    Exponent { at: Range<usize> },
    /// Letters right after a number (`2L1`): `at` spans both, `number` the number.
    Letters {
        at: Range<usize>,
        number: Range<usize>,
    },
    /// A unit after a space (`90 deg`): `at` spans both, `number` the number.
    SpacedUnit {
        at: Range<usize>,
        number: Range<usize>,
        unit: &'static str,
    },
    /// A name that [`crate::algebra::symbol::spelling`] refuses, at the character in error.
    Spelling {
        at: Range<usize>,
        message: String,
        hint: String,
    },
}

impl LexError {
    /// The same error `offset` bytes further on (for a text lexed out of a larger one).
    pub(crate) fn shifted(self, offset: usize) -> LexError {
        let s = |r: Range<usize>| r.start + offset..r.end + offset;
        match self {
            LexError::Unexpected { at, c } => LexError::Unexpected { at: s(at), c },
            LexError::TwoPoints { at, mantissa } => LexError::TwoPoints {
                at: s(at),
                mantissa: s(mantissa),
            },
            LexError::Digits { at, digits } => LexError::Digits { at: s(at), digits },
            LexError::NoDigits { at } => LexError::NoDigits { at: s(at) },
            LexError::Exponent { at } => LexError::Exponent { at: s(at) },
            LexError::Letters { at, number } => LexError::Letters {
                at: s(at),
                number: s(number),
            },
            LexError::SpacedUnit { at, number, unit } => LexError::SpacedUnit {
                at: s(at),
                number: s(number),
                unit,
            },
            LexError::Spelling { at, message, hint } => LexError::Spelling {
                at: s(at),
                message,
                hint,
            },
        }
    }
}

fn ident_char(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

fn ident_continues(rest: &str) -> bool {
    rest.chars().next().is_some_and(ident_char)
}

/// The tokens of `src` in `syntax`, each with its byte span in `src`.
pub(crate) fn tokens(src: &str, syntax: &Syntax) -> Result<Vec<(Token, Range<usize>)>, LexError> {
    let mut out = Vec::new();
    let chars: Vec<(usize, char)> = src.char_indices().collect();
    let at = |i: usize| chars.get(i).map(|c| c.1);
    let off = |i: usize| chars.get(i).map_or(src.len(), |c| c.0);
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i].1;
        let start = off(i);
        let one = start..off(i + 1);
        if c.is_whitespace() {
            i += 1;
        } else if c.is_ascii_digit()
            || (c == '.'
                && (syntax.numbers == Numbers::Decimal
                    || at(i + 1).is_some_and(|d| d.is_ascii_digit())))
        {
            let (token, end) = number(src, &chars, i, syntax.numbers)?;
            out.push((token, start..off(end)));
            i = end;
        } else if c.is_alphabetic() || c == '_' {
            let mut j = i;
            while at(j).is_some_and(ident_char) {
                j += 1;
            }
            let text = &src[start..off(j)];
            let name = match syntax.names {
                Names::Spelling => {
                    crate::algebra::symbol::spelling(text).map_err(|e| LexError::Spelling {
                        at: start + e.at.start..start + e.at.end,
                        message: e.message,
                        hint: e.hint,
                    })?
                }
                Names::Theta => text.replace('θ', "theta"),
            };
            out.push((Token::Name(name), start..off(j)));
            i = j;
        } else if syntax.double_star && c == '*' && at(i + 1) == Some('*') {
            out.push((Token::Op('^'), start..off(i + 2)));
            i += 2;
        } else if "+-*/^()".contains(c) || syntax.punctuation.contains(c) {
            out.push((Token::Op(c), one));
            i += 1;
        } else if c == '−' {
            out.push((Token::Op('-'), one));
            i += 1;
        } else if syntax.times_signs && (c == '·' || c == '×') {
            out.push((Token::Op('*'), one));
            i += 1;
        } else {
            return Err(LexError::Unexpected { at: one, c });
        }
    }
    Ok(out)
}

/// The number that starts at character `i`: its token and the character after it.
fn number(
    src: &str,
    chars: &[(usize, char)],
    i: usize,
    numbers: Numbers,
) -> Result<(Token, usize), LexError> {
    let at = |i: usize| chars.get(i).map(|c| c.1);
    let off = |i: usize| chars.get(i).map_or(src.len(), |c| c.0);
    let start = off(i);
    let mut j = i;
    while at(j).is_some_and(|d| d.is_ascii_digit() || d == '.') {
        j += 1;
    }
    let mantissa = start..off(j);
    let mut exp10: i64 = 0;
    // An exponent: e or E, an optional sign, digits (but not the `e` of a unit or name).
    if numbers != Numbers::Decimal && matches!(at(j), Some('e' | 'E')) {
        let mut k = j + 1;
        if matches!(at(k), Some('+' | '-')) {
            k += 1;
        }
        if at(k).is_some_and(|d| d.is_ascii_digit()) {
            while at(k).is_some_and(|d| d.is_ascii_digit()) {
                k += 1;
            }
            exp10 = src[off(j) + 1..off(k)].parse::<i64>().unwrap_or(i64::MAX);
            if numbers == Numbers::Exact && exp10.abs() > MAX_EXP10 && !reading_back() {
                return Err(LexError::Exponent { at: start..off(k) });
            }
            j = k;
        }
    }
    if numbers == Numbers::Text {
        // A unit, or letters that the scalar parser refuses with its own message.
        if at(j) == Some('°') {
            j += 1;
        } else {
            while at(j).is_some_and(ident_char) {
                j += 1;
            }
        }
        return Ok((Token::Num(None, None), j));
    }
    let value = decimal(&src[mantissa.clone()], exp10).map_err(|e| match e {
        Bad::TwoPoints => LexError::TwoPoints {
            at: start..off(j),
            mantissa: mantissa.clone(),
        },
        Bad::Digits(digits) => LexError::Digits {
            at: start..off(j),
            digits,
        },
        Bad::NoDigits => LexError::NoDigits { at: start..off(j) },
    })?;
    // A unit directly after the number.
    let rest = &src[off(j)..];
    let (unit, len) = if rest.starts_with("deg") && !ident_continues(&rest[3..]) {
        (Some(Unit::Deg), 3)
    } else if rest.starts_with('°') {
        (Some(Unit::Deg), 1)
    } else if rest.starts_with("rad") && !ident_continues(&rest[3..]) {
        (Some(Unit::Rad), 3)
    } else {
        (None, 0)
    };
    j += len;
    if numbers == Numbers::Exact && unit.is_none() {
        if at(j).is_some_and(|d| d.is_alphabetic() || d == '_') {
            let mut k = j;
            while at(k).is_some_and(ident_char) {
                k += 1;
            }
            return Err(LexError::Letters {
                at: start..off(k),
                number: start..off(j),
            });
        }
        if let Some(e) = spaced_unit(start..off(j), &src[off(j)..]) {
            return Err(e);
        }
    }
    Ok((Token::Num(Some(value), unit), j))
}

/// `90 deg`: a unit after a space, which would otherwise read as a second symbol.
fn spaced_unit(number: Range<usize>, rest: &str) -> Option<LexError> {
    let unit_at = rest.len() - rest.trim_start().len();
    if unit_at == 0 {
        return None;
    }
    let after = &rest[unit_at..];
    let unit = ["deg", "rad", "°"]
        .into_iter()
        .find(|u| after.starts_with(u) && (*u == "°" || !ident_continues(&after[u.len()..])))?;
    Some(LexError::SpacedUnit {
        at: number.start..number.end + unit_at + unit.len(),
        number,
        unit,
    })
}

/// Why a decimal literal has no value.
enum Bad {
    TwoPoints,
    Digits(usize),
    NoDigits,
}

/// The exact value of a decimal literal `123.45` times 10^exp10.
fn decimal(text: &str, exp10: i64) -> Result<BigRational, Bad> {
    let (int, frac) = text.split_once('.').unwrap_or((text, ""));
    if frac.contains('.') {
        return Err(Bad::TwoPoints);
    }
    let digits = format!("{int}{frac}");
    if digits.len() > MAX_DIGITS && !reading_back() {
        return Err(Bad::Digits(digits.len()));
    }
    let n: BigInt = digits.parse().map_err(|_| Bad::NoDigits)?;
    let scale = exp10 - frac.len() as i64;
    let ten = BigInt::from(10);
    Ok(if scale >= 0 {
        BigRational::from_integer(n * ten.pow(scale as u32))
    } else {
        BigRational::new(n, ten.pow((-scale) as u32))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tokens as text: `num VALUE [UNIT] SPAN`, `num text SPAN`, `name NAME SPAN`,
    /// `op C SPAN`.
    fn shown(src: &str, syntax: &Syntax) -> String {
        let toks = tokens(src, syntax).unwrap_or_else(|e| panic!("{src}: {e:?}"));
        let one = |(t, r): &(Token, Range<usize>)| match t {
            Token::Num(Some(q), unit) => {
                let unit = match unit {
                    Some(Unit::Deg) => " deg",
                    Some(Unit::Rad) => " rad",
                    None => "",
                };
                format!("num {q}{unit} {r:?}")
            }
            Token::Num(None, _) => format!("num text {r:?}"),
            Token::Name(n) => format!("name {n} {r:?}"),
            Token::Op(c) => format!("op {c} {r:?}"),
        };
        toks.iter().map(one).collect::<Vec<_>>().join(", ")
    }

    #[test]
    fn tokens_and_spans_of_each_syntax() {
        // (syntax, text, its tokens)
        let cases: &[(&Syntax, &str, &str)] = &[
            // The problem files: exact numbers with exponents and units, names spelt.
            (
                &SCALAR,
                "2*L_1^2",
                "num 2 0..1, op * 1..2, name L_1 2..5, op ^ 5..6, num 2 6..7",
            ),
            (
                &SCALAR,
                "1.5e2rad + .5",
                "num 150 rad 0..8, op + 9..10, num 1/2 11..13",
            ),
            (
                &SCALAR,
                "90° - 2.5E-1deg",
                "num 90 deg 0..4, op - 5..6, num 1/4 deg 7..16",
            ),
            (&SCALAR, "a**2", "name a 0..1, op ^ 1..3, num 2 3..4"),
            (&SCALAR, "−Ｌ1", "op - 0..3, name L1 3..7"),
            (
                &SCALAR,
                "sin(θ1)",
                "name sin 0..3, op ( 3..4, name θ1 4..7, op ) 7..8",
            ),
            (&SCALAR, "2 * degx", "num 2 0..1, op * 2..3, name degx 4..8"),
            // The lessons: punctuation, `·` and `×`, numbers as text with what follows them.
            (
                &LESSON,
                "[a, 2L1; 30deg]",
                "op [ 0..1, name a 1..2, op , 2..3, num text 4..7, op ; 7..8, num text 9..14, op ] 14..15",
            ),
            (
                &LESSON,
                "x·y×z",
                "name x 0..1, op * 1..3, name y 3..4, op * 4..6, name z 6..7",
            ),
            (
                &LESSON,
                "2e+5x = 1.2.3",
                "num text 0..5, op = 6..7, num text 8..13",
            ),
            (
                &LESSON,
                "2e+ 90°C",
                "num text 0..2, op + 2..3, num text 4..8, name C 8..9",
            ),
            (&LESSON, "x ** 2", "name x 0..1, op ^ 2..4, num text 5..6"),
            // The answers: exact decimals without exponents, θ read as theta, `,` only.
            (
                &ANSWER,
                "atan2(θ1, .5)",
                "name atan2 0..5, op ( 5..6, name theta1 6..9, op , 9..10, num 1/2 11..13, op ) 13..14",
            ),
            (&ANSWER, "1e3", "num 1 0..1, name e3 1..3"),
            (
                &ANSWER,
                "2L1 - 30 deg",
                "num 2 0..1, name L1 1..3, op - 4..5, num 30 6..8, name deg 9..12",
            ),
            (
                &ANSWER,
                "a**2",
                "name a 0..1, op * 1..2, op * 2..3, num 2 3..4",
            ),
            (
                &ANSWER,
                "-45° + 0.25rad",
                "op - 0..1, num 45 deg 1..5, op + 6..7, num 1/4 rad 8..15",
            ),
        ];
        for (syntax, text, want) in cases {
            assert_eq!(shown(text, syntax), *want, "{text}");
        }
    }

    #[test]
    fn refusals_of_each_syntax() {
        let sixty_one = "1".repeat(61);
        // (syntax, text, the refusal)
        let cases: Vec<(&Syntax, &str, LexError)> = vec![
            (&SCALAR, "a $ b", LexError::Unexpected { at: 2..3, c: '$' }),
            (&SCALAR, "a, b", LexError::Unexpected { at: 1..2, c: ',' }),
            (&SCALAR, "x·y", LexError::Unexpected { at: 1..3, c: '·' }),
            (
                &SCALAR,
                "1.2.3e1",
                LexError::TwoPoints {
                    at: 0..7,
                    mantissa: 0..5,
                },
            ),
            (&SCALAR, "1e999", LexError::Exponent { at: 0..5 }),
            (&SCALAR, "1e-41", LexError::Exponent { at: 0..5 }),
            (
                &SCALAR,
                &sixty_one,
                LexError::Digits {
                    at: 0..61,
                    digits: 61,
                },
            ),
            (
                &SCALAR,
                "x + 2L1",
                LexError::Letters {
                    at: 4..7,
                    number: 4..5,
                },
            ),
            (
                &SCALAR,
                "30degx",
                LexError::Letters {
                    at: 0..6,
                    number: 0..2,
                },
            ),
            (
                &SCALAR,
                "90 deg",
                LexError::SpacedUnit {
                    at: 0..6,
                    number: 0..2,
                    unit: "deg",
                },
            ),
            (
                &SCALAR,
                "45  °",
                LexError::SpacedUnit {
                    at: 0..6,
                    number: 0..2,
                    unit: "°",
                },
            ),
            (&SCALAR, ". 5", LexError::Unexpected { at: 0..1, c: '.' }),
            (&LESSON, "x $ y", LexError::Unexpected { at: 2..3, c: '$' }),
            (&LESSON, "30 °", LexError::Unexpected { at: 3..5, c: '°' }),
            (&ANSWER, ".", LexError::NoDigits { at: 0..1 }),
            (
                &ANSWER,
                "1..2",
                LexError::TwoPoints {
                    at: 0..4,
                    mantissa: 0..4,
                },
            ),
            (
                &ANSWER,
                &sixty_one,
                LexError::Digits {
                    at: 0..61,
                    digits: 61,
                },
            ),
            (&ANSWER, "x = 1", LexError::Unexpected { at: 2..3, c: '=' }),
            (&ANSWER, "[1]", LexError::Unexpected { at: 0..1, c: '[' }),
            (&ANSWER, "2×x", LexError::Unexpected { at: 1..3, c: '×' }),
        ];
        for (syntax, text, want) in cases {
            assert_eq!(tokens(text, syntax), Err(want), "{text}");
        }
        // A misspelt name, at its character, in the syntaxes that spell names.
        for syntax in [&SCALAR, &LESSON] {
            let Err(LexError::Spelling { at, message, .. }) = tokens("1 + L²", syntax) else {
                panic!("L² is refused")
            };
            assert_eq!(at, 5..7);
            assert!(message.contains("superscript"), "{message}");
        }
        assert!(
            tokens("1 + L²", &ANSWER).is_ok(),
            "answers do not spell names"
        );
    }

    #[test]
    fn reading_back_lifts_the_number_limits() {
        let long = "7".repeat(100);
        assert!(tokens("1e999", &SCALAR).is_err());
        assert!(tokens(&long, &SCALAR).is_err());
        assert!(read_back(|| tokens("1e999", &SCALAR)).is_ok());
        assert!(read_back(|| tokens(&long, &SCALAR)).is_ok());
    }

    #[test]
    fn a_shifted_error_moves_every_span() {
        let e = LexError::SpacedUnit {
            at: 0..6,
            number: 0..2,
            unit: "deg",
        };
        assert_eq!(
            e.shifted(10),
            LexError::SpacedUnit {
                at: 10..16,
                number: 10..12,
                unit: "deg",
            }
        );
    }
}
