//! Symbols: parameters (`L11`, `d3`) and angles (`theta1`, `θ1`), one name each.
//!
//! Spellings are normalised so that `θ1`, `theta1` and `theta_1` are the same symbol, named
//! `theta1` (the SymPy name); symbols order naturally (`theta2` before `theta10`).
//!
//! An identifier as written is first brought to Unicode's compatibility form (NFKC), so that
//! the full-width `Ｌ1` is `L1`, the ligature `ﬁ` is `fi` and a subscript `θ₁` is `theta1`; then
//! every character must be an ASCII letter or digit, `_` or `θ` (`π` is pi, a word of its own)
//! (`spelling`). Anything else (the Cyrillic `а` that looks like a Latin `a`, a Greek `ν`
//! that looks like `v`, a superscript `L²`) is refused with its position, so look-alikes never
//! become distinct symbols silently.

use std::cmp::Ordering;
use std::collections::HashMap;
use std::fmt;
use std::ops::Range;
use std::sync::{Arc, Mutex, OnceLock};

use unicode_normalization::UnicodeNormalization;

/// Greek letters by ASCII name (as LaTeX writes them) and Unicode character.
pub(crate) const GREEK: &[(&str, char)] = &[
    ("alpha", 'α'),
    ("beta", 'β'),
    ("gamma", 'γ'),
    ("delta", 'δ'),
    ("epsilon", 'ε'),
    ("zeta", 'ζ'),
    ("eta", 'η'),
    ("theta", 'θ'),
    ("iota", 'ι'),
    ("kappa", 'κ'),
    ("lambda", 'λ'),
    ("mu", 'μ'),
    ("nu", 'ν'),
    ("xi", 'ξ'),
    ("rho", 'ρ'),
    ("sigma", 'σ'),
    ("tau", 'τ'),
    ("upsilon", 'υ'),
    ("phi", 'φ'),
    ("chi", 'χ'),
    ("psi", 'ψ'),
    ("omega", 'ω'),
];

/// Why an identifier's spelling is refused, at a byte range of the spelling.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct SpellingError {
    pub(crate) at: Range<usize>,
    pub(crate) message: String,
    pub(crate) hint: String,
}

/// The non-ASCII letters an identifier may use, besides the ASCII ones.
const ALLOWED: &[char] = &['θ', 'π'];

fn allowed(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_' || ALLOWED.contains(&c)
}

/// The identifier as the input syntax reads it: NFKC-normalised, and refused (with the place
/// of the first offending character) unless every character is allowed.
pub(crate) fn spelling(text: &str) -> Result<String, SpellingError> {
    if text.is_ascii() {
        return Ok(text.to_string());
    }
    for (i, c) in text.char_indices() {
        let at = i..i + c.len_utf8();
        // A superscript reads as a power, never as a digit of the name.
        if matches!(c, '¹' | '²' | '³' | '\u{2070}'..='\u{207F}') {
            return Err(SpellingError {
                at,
                message: format!("`{c}` (U+{:04X}) is a superscript", c as u32),
                hint: "write powers with `^` (`L^2`) and indices as digits (`L2`)".into(),
            });
        }
        let normal: String = c.to_string().nfkc().collect();
        if let Some(bad) = normal.chars().find(|d| !allowed(*d)) {
            let greek = GREEK.iter().find(|(_, g)| *g == bad).map(|(n, _)| *n);
            return Err(SpellingError {
                at,
                message: format!(
                    "`{c}` (U+{:04X}) is not a letter of the input syntax",
                    c as u32
                ),
                hint: match greek {
                    Some(name) => format!("write the Greek letter by its name: `{name}`"),
                    None => "symbols are ASCII letters, digits and `_` (and θ); a letter that looks Latin may be another alphabet's: type it again".into(),
                },
            });
        }
    }
    let normal: String = text.nfkc().collect();
    // π is the number pi, a word of its own, never a letter of a name.
    if normal != "π"
        && let Some(i) = text.find('π')
    {
        return Err(SpellingError {
            at: i..i + 'π'.len_utf8(),
            message: "`π` is the number pi, not a letter of a name".into(),
            hint: "write products with `*` (`pi*r`)".into(),
        });
    }
    Ok(normal)
}

/// A named symbol. Cheap to clone; symbols are interned, so equality and hashing are by
/// identity, while ordering is the natural order of the names.
#[derive(Clone)]
pub struct Symbol(Arc<Inner>);

struct Inner {
    name: Box<str>,
    /// Byte length of the stem (the name without its trailing digits).
    stem: usize,
}

impl PartialEq for Symbol {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

impl Eq for Symbol {}

impl std::hash::Hash for Symbol {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        // By identity; hash maps keyed by symbols are only looked up, never iterated into output.
        (Arc::as_ptr(&self.0) as usize).hash(state);
    }
}

fn interner() -> &'static Mutex<HashMap<Box<str>, Symbol>> {
    static TABLE: OnceLock<Mutex<HashMap<Box<str>, Symbol>>> = OnceLock::new();
    TABLE.get_or_init(|| Mutex::new(HashMap::new()))
}

impl Symbol {
    /// The symbol for a spelling as written in an input (`θ_1`, `L_11`, `d3`).
    pub(crate) fn new(spelling: &str) -> Symbol {
        let normal: String = if spelling.is_ascii() {
            spelling.to_string()
        } else {
            spelling.nfkc().collect()
        };
        let mut name = String::with_capacity(normal.len());
        for ch in normal.chars() {
            match GREEK.iter().find(|(_, g)| *g == ch) {
                Some((ascii, _)) => name.push_str(ascii),
                None => name.push(ch),
            }
        }
        // An underscore before a trailing number is a subscript mark, not part of the name;
        // marks are taken off until none is left (`x_1_2` is `x12`), so that a name read back
        // is the same symbol.
        while let Some(pos) = name.rfind('_') {
            let tail = &name[pos + 1..];
            if pos > 0 && !tail.is_empty() && tail.chars().all(|c| c.is_ascii_digit()) {
                name.remove(pos);
            } else {
                break;
            }
        }
        let mut table = interner().lock().unwrap_or_else(|e| e.into_inner());
        if let Some(s) = table.get(name.as_str()) {
            return s.clone();
        }
        let digits = name
            .chars()
            .rev()
            .take_while(|c| c.is_ascii_digit())
            .count();
        let stem = name.len() - digits;
        let sym = Symbol(Arc::new(Inner {
            name: name.clone().into_boxed_str(),
            stem,
        }));
        table.insert(name.into_boxed_str(), sym.clone());
        sym
    }

    /// The symbol's name.
    pub fn name(&self) -> &str {
        &self.0.name
    }

    /// The name split into its stem and trailing digits: `theta12` → (`theta`, `12`).
    pub fn split(&self) -> (&str, &str) {
        self.0.name.split_at(self.0.stem)
    }

    /// LaTeX: `theta1` → `\theta_{1}`, `L11` → `L_{11}`, `d3` → `d_{3}`, `xp` → `x_{p}`,
    /// `Lab` → `\mathit{Lab}`.
    pub(crate) fn latex(&self) -> String {
        // The constant π (which the parser reads as the symbol `pi`).
        if &*self.0.name == "pi" {
            return "\\pi".into();
        }
        let (stem, digits) = self.split();
        if let Some((accent, base)) = dotted(stem) {
            let tex = format!("\\{accent}{{{}}}", letter_latex(base));
            return if digits.is_empty() {
                tex
            } else {
                format!("{tex}_{{{digits}}}")
            };
        }
        if digits.is_empty()
            && let Some((base, sub)) = subscripted(stem)
        {
            return format!("{base}_{{{sub}}}");
        }
        let stem_tex = if GREEK.iter().any(|(g, _)| *g == stem) {
            format!("\\{stem}")
        } else if stem.chars().count() == 1 {
            stem.to_string()
        } else {
            // An underscore in a name is a letter of it, not a subscript.
            format!("\\mathit{{{}}}", stem.replace('_', "\\_"))
        };
        if digits.is_empty() {
            stem_tex
        } else {
            format!("{stem_tex}_{{{digits}}}")
        }
    }

    /// The label used in the compact notation: the trailing number (`theta12` → `12`), or
    /// the LaTeX name when there is none.
    pub(crate) fn label(&self) -> String {
        let (_, digits) = self.split();
        if digits.is_empty() {
            self.latex()
        } else {
            digits.to_string()
        }
    }

    /// The spelling is an identifier of the input syntax: a letter, then letters, digits or
    /// `_`, all of them allowed by [`spelling`].
    pub(crate) fn is_identifier(text: &str) -> bool {
        let mut chars = text.chars();
        matches!(chars.next(), Some(c) if c.is_alphabetic())
            && chars.all(|c| c.is_alphanumeric() || c == '_')
            && spelling(text).is_ok()
    }
}

/// The name of the rate (`dot`) or the acceleration (`ddot`) of a variable: its stem, `dot` or
/// `ddot`, then its digits (`theta1` → `thetadot1`, `thetaddot1`; `d3` → `ddot3`, `dddot3`).
/// Such a name prints with its accent, $\dot{\theta}_{1}$, when the stem is one letter or a
/// Greek letter's name ([`dotted`]).
pub(crate) fn time_derivative(s: &Symbol, order: usize) -> Symbol {
    let (stem, digits) = s.split();
    let accent = if order == 1 { "dot" } else { "ddot" };
    Symbol::new(&format!("{stem}{accent}{digits}"))
}

/// A stem that names a rate or an acceleration: `thetadot` → (`dot`, `theta`), `qddot` →
/// (`ddot`, `q`), `ddot` → (`dot`, `d`); the base must be one ASCII letter or a Greek letter's
/// name, so that the accent sits on a letter.
pub(crate) fn dotted(stem: &str) -> Option<(&'static str, &str)> {
    let simple = |b: &str| {
        (b.len() == 1 && b.chars().all(|c| c.is_ascii_alphabetic()))
            || GREEK.iter().any(|(g, _)| *g == b)
    };
    for accent in ["ddot", "dot"] {
        if let Some(base) = stem.strip_suffix(accent)
            && simple(base)
        {
            return Some((accent, base));
        }
    }
    None
}

/// A letter as LaTeX: a Greek letter's name as its command, one ASCII letter as itself.
fn letter_latex(base: &str) -> String {
    if GREEK.iter().any(|(g, _)| *g == base) {
        format!("\\{base}")
    } else {
        base.to_string()
    }
}

/// Two-letter names that are words, constants or function names (ln, tg, sh), not a letter with a
/// subscript.
const WORDS: &[&str] = &[
    "an", "as", "at", "be", "by", "ch", "do", "id", "if", "in", "is", "it", "lg", "ln", "no", "of",
    "on", "or", "pi", "sh", "so", "tg", "th", "to", "up", "us", "we",
];

/// The notes' subscript rule: a name of two ASCII letters, the second lower case, that is not a
/// Greek letter's name, a function's or a word (`xp` → x_p, `dx` → d_x, `Sx` → S_x), is the
/// first letter with the second as its subscript. `None` for any other name.
pub(crate) fn subscripted(name: &str) -> Option<(char, char)> {
    let mut chars = name.chars();
    let (Some(base), Some(sub), None) = (chars.next(), chars.next(), chars.next()) else {
        return None;
    };
    let letters = base.is_ascii_alphabetic() && sub.is_ascii_lowercase();
    let reserved = GREEK.iter().any(|(g, _)| *g == name) || WORDS.contains(&name);
    (letters && !reserved).then_some((base, sub))
}

impl Ord for Symbol {
    fn cmp(&self, other: &Self) -> Ordering {
        if Arc::ptr_eq(&self.0, &other.0) {
            return Ordering::Equal;
        }
        let (a, da) = self.split();
        let (b, db) = other.split();
        a.cmp(b)
            .then_with(|| da.len().cmp(&db.len()))
            .then_with(|| da.cmp(db))
            .then_with(|| self.0.name.cmp(&other.0.name))
    }
}

impl PartialOrd for Symbol {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl fmt::Display for Symbol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0.name)
    }
}

impl fmt::Debug for Symbol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0.name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spellings_normalise() {
        let cases = [
            ("θ1", "theta1"),
            ("theta_1", "theta1"),
            ("L_11", "L11"),
            ("d3", "d3"),
            ("q_a", "q_a"),
            ("x_1_2", "x12"),
            ("m0_1_2", "m012"),
        ];
        for (spelling, name) in cases {
            assert_eq!(Symbol::new(spelling).name(), name, "{spelling}");
            // A name is its own spelling: printed and read back, it is the same symbol.
            assert_eq!(Symbol::new(name).name(), name, "{name}");
        }
    }

    #[test]
    fn look_alikes_are_one_symbol_or_refused() {
        // spelling => the symbol's name, or the offending character
        let cases: &[(&str, Result<&str, &str>)] = &[
            ("L1", Ok("L1")),
            ("Ｌ1", Ok("L1")),
            ("Ｌ１", Ok("L1")),
            ("ﬁx", Ok("fix")),
            ("θ₁", Ok("theta1")),
            ("ϑ1", Ok("theta1")),
            ("π", Ok("π")),
            ("\u{430}", Err("\u{430}")),
            ("L\u{430}", Err("\u{430}")),
            ("ν1", Err("ν")),
            ("µ", Err("µ")),
            ("L²", Err("²")),
            ("Ω", Err("Ω")),
            ("πr", Err("π")),
        ];
        for (text, want) in cases {
            match (spelling(text), want) {
                (Ok(n), Ok(w)) => assert_eq!(
                    Symbol::new(&n).name(),
                    if *w == "π" { "π" } else { w },
                    "{text}"
                ),
                (Err(e), Err(c)) => assert_eq!(&text[e.at.clone()], *c, "{text}"),
                (got, _) => panic!("{text}: {got:?}"),
            }
        }
        assert_eq!(Symbol::new("Ｌ1"), Symbol::new("L1"));
        assert!(spelling("ν1").unwrap_err().hint.contains("`nu`"));
        assert!(!Symbol::is_identifier("\u{430}1") && Symbol::is_identifier("θ1"));
    }

    #[test]
    fn latex_and_labels() {
        let cases = [
            ("theta1", "\\theta_{1}", "1"),
            ("L11", "L_{11}", "11"),
            ("d3", "d_{3}", "3"),
            ("psi", "\\psi", "\\psi"),
            ("len", "\\mathit{len}", "\\mathit{len}"),
            ("pi", "\\pi", "\\pi"),
            ("xp", "x_{p}", "x_{p}"),
            ("Sy", "S_{y}", "S_{y}"),
            ("dx", "d_{x}", "d_{x}"),
            ("xp1", "\\mathit{xp}_{1}", "1"),
            ("mu", "\\mu", "\\mu"),
            ("ln", "\\mathit{ln}", "\\mathit{ln}"),
            ("xY", "\\mathit{xY}", "\\mathit{xY}"),
            ("a_b1", "\\mathit{a\\_b}_{1}", "1"),
            ("thetadot1", "\\dot{\\theta}_{1}", "1"),
            ("thetaddot12", "\\ddot{\\theta}_{12}", "12"),
            ("qdot", "\\dot{q}", "\\dot{q}"),
            ("ddot3", "\\dot{d}_{3}", "3"),
            ("dddot3", "\\ddot{d}_{3}", "3"),
            ("xpdot1", "\\mathit{xpdot}_{1}", "1"),
        ];
        for (name, tex, label) in cases {
            let s = Symbol::new(name);
            assert_eq!(s.latex(), tex);
            assert_eq!(s.label(), label);
        }
    }

    #[test]
    fn natural_order() {
        let mut v: Vec<Symbol> = ["theta10", "theta2", "L1", "d3", "theta1"]
            .iter()
            .map(|s| Symbol::new(s))
            .collect();
        v.sort();
        let names: Vec<&str> = v.iter().map(|s| s.name()).collect();
        assert_eq!(names, ["L1", "d3", "theta1", "theta2", "theta10"]);
    }
}
