//! Grading a student's answer against a problem's proven result, and the named mistakes that
//! explain a wrong one.
//!
//! The answer is a TOML file in the problem files' expression syntax:
//!
//! ```toml
//! matrix = [["C124", "S124", "0", "L11*c1 + L2*C12"], …]   # or inverse = […] (frames-3d)
//! # value = "L1*L2*sin(theta2)"                           # a scalar (the Jacobian's determinant)
//! # point = ["23/5", "14/5"]                               # a point (an image, a mapped point)
//! # angles = { theta1 = "…", theta2 = "-acos(1/32)" }      # inverse kinematics
//! # branch = "elbow-up"                                    # optional, with angles
//! ```
//!
//! Each entry is proven equal to the problem's result exactly (canonical forms), and checked
//! again numerically; the abbreviations of the page (`c1`, `s1`, `C12`, `S124`) stand for
//! what its legend says. A wrong answer is compared with every [`mistake::mistaken`] result.

pub mod angles;
pub mod mistake;

use std::collections::BTreeMap;
use std::ops::Range;
use std::path::Path;

use serde::Deserialize;
use serde_json::{Map, Value, json};
use toml::Spanned;

use crate::algebra::angle::AngleForm;
use crate::algebra::budget::{self, Budget};
use crate::algebra::expr::Expr;
use crate::algebra::parse::ExprError;
use crate::algebra::poly::{Limit, Poly};
use crate::algebra::symbol::Symbol;
use crate::kinds::Problem;
use crate::kinds::kind::{AnswerKey, IkFacts};
use crate::problem::diag::{Diagnostic, Source, nearest};
use crate::solution::SolveError;
use angles::{Angle, EvalError, Val};
use mistake::Mistake;

/// The tolerance for a rounded (decimal) answer: 0.001, relative for values above 1 (three
/// decimal places; for an angle in radians about 0.06°).
pub const DECIMAL_TOLERANCE: f64 = 1e-3;
/// The tolerance of the numeric confirmation of an exact answer, relative.
const NUMERIC_TOLERANCE: f64 = 1e-9;
/// How many sampled values the numeric confirmation uses.
const SAMPLES: usize = 8;

/// Why an answer could not be graded: bad input (exit 2).
#[derive(Debug, thiserror::Error)]
pub enum GradeError {
    #[error("{0}")]
    Input(#[from] Diagnostic),
    #[error("error: the problem {file} does not solve: {error}\n")]
    Problem { file: String, error: SolveError },
}

/// The verdict on an answer.
#[derive(Clone, Debug, PartialEq)]
pub struct Verdict {
    pub correct: bool,
    /// Proven exactly (false when accepted as a decimal within [`DECIMAL_TOLERANCE`], or only
    /// numerically where the value has no exact form, or wrong).
    pub exact: bool,
    /// The entries that differ, [row, column] from 1 (a point's or a joint's: [i, 1]).
    pub wrong_entries: Vec<[usize; 2]>,
    pub mistake: Option<Mistake>,
    pub explanation: String,
    /// Inverse kinematics: the branch the angles are (`elbow-up`, `elbow-down`).
    pub branch: Option<String>,
}

impl Verdict {
    /// A wrong answer: its entries that differ, and what differs said with the named mistake
    /// that explains them, or that none does.
    fn wrong(
        wrong_entries: Vec<[usize; 2]>,
        mistake: Option<Mistake>,
        mut explanation: String,
        branch: Option<String>,
    ) -> Verdict {
        match mistake {
            Some(m) => {
                explanation.push(' ');
                explanation.push_str(m.explanation());
            }
            None => explanation.push_str(" No named mistake explains them."),
        }
        Verdict {
            correct: false,
            exact: false,
            wrong_entries,
            mistake,
            explanation,
            branch,
        }
    }

    /// 0 right, 1 wrong.
    pub fn exit_code(&self) -> u8 {
        if self.correct { 0 } else { 1 }
    }

    /// `{"correct", "wrong_entries", "mistake", "explanation", "exact", "branch"}`.
    pub fn json(&self) -> String {
        let v = json!({
            "correct": self.correct,
            "wrong_entries": self.wrong_entries,
            "mistake": self.mistake.map(Mistake::name),
            "explanation": self.explanation,
            "exact": self.exact,
            "branch": self.branch,
        });
        let mut s = serde_json::to_string_pretty(&v).expect("JSON serialises");
        s.push('\n');
        s
    }

    /// A short verdict for a person.
    pub fn text(&self) -> String {
        let mut s = String::from(if self.correct { "right: " } else { "wrong: " });
        s.push_str(&self.explanation);
        s.push('\n');
        if let Some(m) = self.mistake {
            s.push_str(&format!("mistake: {}\n", m.name()));
        }
        s
    }
}

/// One value of the answer file: its text, where it is, its field and its place.
struct Entry {
    text: String,
    span: Range<usize>,
    field: String,
    at: [usize; 2],
}

type Rows = Spanned<Vec<Spanned<Vec<Spanned<String>>>>>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct AnswerFile {
    matrix: Option<Rows>,
    inverse: Option<Rows>,
    value: Option<Spanned<String>>,
    point: Option<Spanned<Vec<Spanned<String>>>>,
    angles: Option<Spanned<BTreeMap<Spanned<String>, Spanned<String>>>>,
    branch: Option<Spanned<String>>,
}

const ANSWER_KEYS: &[&str] = &["matrix", "inverse", "value", "point", "angles"];

/// Grades the answer file `answer` against the problem file `problem`.
pub fn grade_files(problem: &Path, answer: &Path) -> Result<Verdict, GradeError> {
    let p = crate::kinds::load_file(problem)?;
    let text = crate::problem::read_problem(answer)?;
    grade(
        &p,
        &problem.display().to_string(),
        &answer.display().to_string(),
        &text,
    )
}

/// Grades an answer (its file name and text) against a loaded problem.
pub fn grade(
    p: &Problem,
    problem_file: &str,
    answer_file: &str,
    answer_text: &str,
) -> Result<Verdict, GradeError> {
    let src = Source {
        file: answer_file,
        text: answer_text,
    };
    let de =
        toml::Deserializer::parse(answer_text).map_err(|e| crate::problem::toml_error(&src, &e))?;
    let a: AnswerFile = serde_path_to_error::deserialize(de)
        .map_err(|e| crate::problem::diag::schema::schema_from_path(&src, &e))?;
    let solution = crate::kinds::solve(p).map_err(|error| GradeError::Problem {
        file: problem_file.to_string(),
        error,
    })?;
    let results = &solution.results;
    let kind = p.kind();
    let given: Vec<(&str, Range<usize>)> = [
        a.matrix.as_ref().map(|m| ("matrix", m.span())),
        a.inverse.as_ref().map(|m| ("inverse", m.span())),
        a.value.as_ref().map(|m| ("value", m.span())),
        a.point.as_ref().map(|m| ("point", m.span())),
        a.angles.as_ref().map(|m| ("angles", m.span())),
    ]
    .into_iter()
    .flatten()
    .collect();
    let ik = p.grader().is_some_and(|g| g.angles);
    let wanted = if ik {
        "`angles = { theta1 = \"…\", … }`"
    } else {
        "`matrix = [[…], …]` (or `value`, `point`, `inverse` where the problem has one)"
    };
    let Some((key, key_span)) = given.first().cloned() else {
        return Err(src
            .error(0..0, "the answer gives no result")
            .expected(format!("one of {}", ANSWER_KEYS.join(", ")))
            .hint(format!("a {kind} problem's answer is {wanted}"))
            .into());
    };
    if let Some((second, span)) = given.get(1) {
        return Err(src
            .error(
                span.clone(),
                format!("the answer gives both `{key}` and `{second}`"),
            )
            .field(*second)
            .expected("one result a file")
            .hint("grade one result at a time")
            .into());
    }
    if let Some(b) = &a.branch
        && !ik
    {
        return Err(src
            .error(
                b.span(),
                "`branch` is for the angles of an inverse-kinematics answer",
            )
            .field("branch")
            .hint("remove it")
            .into());
    }
    if ik != (key == "angles") {
        return Err(src
            .error(
                key_span,
                format!("a {kind} problem is not answered with `{key}`"),
            )
            .field(key)
            .expected(wanted)
            .into());
    }
    if ik {
        let angles = a.angles.expect("the key is angles");
        return grade_angles(p, results, &src, angles, a.branch);
    }
    let entries = match key {
        "matrix" | "inverse" => {
            let rows = if key == "matrix" { a.matrix } else { a.inverse }.expect("given");
            let mut out = Vec::new();
            for (i, r) in rows.get_ref().iter().enumerate() {
                for (j, e) in r.get_ref().iter().enumerate() {
                    out.push(Entry {
                        text: e.get_ref().clone(),
                        span: e.span(),
                        field: format!("{key}[{}][{}]", i + 1, j + 1),
                        at: [i + 1, j + 1],
                    });
                }
            }
            let shape = (
                rows.get_ref().len(),
                rows.get_ref().first().map_or(0, |r| r.get_ref().len()),
            );
            if let Some((i, r)) =
                (rows.get_ref().iter().enumerate()).find(|(_, r)| r.get_ref().len() != shape.1)
            {
                return Err(src
                    .error(
                        r.span(),
                        format!(
                            "row {} has {} entries, row 1 has {}",
                            i + 1,
                            r.get_ref().len(),
                            shape.1
                        ),
                    )
                    .field(format!("{key}[{}]", i + 1))
                    .expected("rows of equal length")
                    .into());
            }
            ((out, shape), rows.span())
        }
        "value" => {
            let v = a.value.expect("given");
            (
                (
                    vec![Entry {
                        text: v.get_ref().clone(),
                        span: v.span(),
                        field: "value".into(),
                        at: [1, 1],
                    }],
                    (1, 1),
                ),
                v.span(),
            )
        }
        _ => {
            let v = a.point.expect("given");
            let out: Vec<Entry> = (v.get_ref().iter().enumerate())
                .map(|(i, e)| Entry {
                    text: e.get_ref().clone(),
                    span: e.span(),
                    field: format!("point[{}]", i + 1),
                    at: [i + 1, 1],
                })
                .collect();
            let n = out.len();
            ((out, (n, 1)), v.span())
        }
    };
    let ((entries, shape), whole) = entries;
    let target = target_of(p, key, results)
        .map_err(|why| src.error(key_span.clone(), why).field(key).expected(wanted))?;
    let tshape = (target.len(), target.first().map_or(0, Vec::len));
    // The shape is known from the file: an answer that cannot be the result (nor its
    // transpose) is refused before any entry is read.
    if shape != tshape && shape != (tshape.1, tshape.0) {
        return Err(wrong_shape(&src, whole, key, shape, tshape).into());
    }
    let right: Vec<Vec<Valued>> = target
        .iter()
        .map(|r| {
            r.iter()
                .map(|s| read_printed(s).map(Valued::new))
                .collect::<Option<Vec<_>>>()
        })
        .collect::<Option<_>>()
        .ok_or_else(|| {
            Diagnostic::file(
                problem_file,
                "the problem's result cannot be read back to grade against",
            )
        })?;
    let names = Names::new(results, right.iter().flatten().map(|r| &r.value));
    // The entries of one answer file share one budget: many entries, each within the limits
    // of one expression, are refused where the total runs out.
    let (student, _) = budget::with(Budget::new(budget::ANSWER_WORK), || {
        (entries.iter())
            .map(|e| Ok((e, read_entry(&src, e, &names)?)))
            .collect::<Result<Vec<_>, Diagnostic>>()
    });
    let student = student?;
    if shape != tshape {
        // A matrix of the transposed shape that is the transpose: the mistake, not bad input.
        let transposed = student
            .iter()
            .all(|(e, v)| compare(&e.text, v, &right[e.at[1] - 1][e.at[0] - 1]) != Match::Differs);
        if !transposed {
            return Err(wrong_shape(&src, whole, key, shape, tshape).into());
        }
        let wrong: Vec<[usize; 2]> = student
            .iter()
            .filter(|(e, v)| {
                right
                    .get(e.at[0] - 1)
                    .and_then(|r| r.get(e.at[1] - 1))
                    .is_none_or(|r| compare(&e.text, v, r) == Match::Differs)
            })
            .map(|(e, _)| e.at)
            .collect();
        let m = crate::kinds::common::mistakes::TRANSPOSED;
        return Ok(Verdict {
            correct: false,
            exact: false,
            wrong_entries: wrong,
            mistake: Some(m),
            explanation: format!(
                "the answer is {}×{} where the result is {}×{}. {}",
                shape.0,
                shape.1,
                tshape.0,
                tshape.1,
                m.explanation()
            ),
            branch: None,
        });
    }
    grade_matrix(p, results, key, &right, &student)
}

/// An answer whose shape is not the result's.
fn wrong_shape(
    src: &Source,
    whole: Range<usize>,
    key: &str,
    shape: (usize, usize),
    tshape: (usize, usize),
) -> Diagnostic {
    src.error(
        whole,
        format!(
            "the answer is {}×{}; the result is {}×{}",
            shape.0, shape.1, tshape.0, tshape.1
        ),
    )
    .field(key)
    .expected(format!("{} rows of {} entries", tshape.0, tshape.1))
}

/// A printed result (SymPy text) read back (every printed result reads back: the audit of
/// `solve` proves it; a text that does not is an expression nothing equals).
fn read_printed(s: &str) -> Option<Expr> {
    crate::algebra::lower::printed_value(s).ok()
}

/// The result an answer key is graded against, as rows of SymPy strings: as the problem's
/// kind declares it, or none of a kind that is not graded.
fn target_of(p: &Problem, key: &str, r: &Map<String, Value>) -> Result<Vec<Vec<String>>, String> {
    let k = match key {
        "matrix" => AnswerKey::Matrix,
        "inverse" => AnswerKey::Inverse,
        "value" => AnswerKey::Value,
        _ => AnswerKey::Point,
    };
    match p.grader() {
        Some(g) => (g.target)(r, k),
        None => crate::kinds::common::mistakes::generic_target(r, k, p.kind()),
    }
}

/// The names an answer may use: the problem's symbols, and the abbreviations of its page.
struct Names {
    symbols: Vec<Symbol>,
    /// Abbreviation → meaning, from the page's legend.
    legend: BTreeMap<String, Expr>,
    /// The legend of the result's expressions (for kinds whose results carry none).
    built: crate::print::latex::Legend,
    /// The angle symbols by label (`1` → θ1), for c1, s23, C124 written out.
    by_label: BTreeMap<String, Symbol>,
}

impl Names {
    fn new<'a>(
        results: &Map<String, Value>,
        right: impl Iterator<Item = &'a Expr> + Clone,
    ) -> Names {
        let mut symbols: Vec<Symbol> = right.clone().flat_map(Expr::symbols).collect();
        if let Some(vs) = results.get("variables").and_then(Value::as_array) {
            symbols.extend(vs.iter().filter_map(Value::as_str).map(Symbol::new));
        }
        symbols.sort();
        symbols.dedup();
        let mut legend = BTreeMap::new();
        if let Some(Value::Object(ab)) = results.get("abbreviations") {
            for (k, v) in ab {
                if let Some(e) = v
                    .as_str()
                    .and_then(|s| crate::algebra::lower::printed_value(s).ok())
                {
                    legend.insert(k.clone(), e);
                }
            }
        }
        let exprs: Vec<Expr> = right.clone().cloned().collect();
        let built = crate::print::latex::Legend::for_exprs(exprs.iter());
        let mut forms = Vec::new();
        for e in right {
            e.angle_forms(&mut forms);
        }
        let mut by_label = BTreeMap::new();
        for f in &forms {
            for (s, _) in f.terms() {
                by_label.insert(s.label(), s.clone());
            }
        }
        for s in &symbols {
            let (letters, digits) = s.split();
            if !digits.is_empty() && matches!(letters, "theta" | "q") {
                by_label.entry(s.label()).or_insert_with(|| s.clone());
            }
        }
        Names {
            symbols,
            legend,
            built,
            by_label,
        }
    }

    /// What an unknown name stands for, if it is an abbreviation of the page.
    fn abbreviation(&self, name: &str) -> Option<Expr> {
        if let Some(e) = self.legend.get(name) {
            return Some(e.clone());
        }
        let mut chars = name.chars();
        let letter = chars.next()?;
        let rest: String = chars.collect();
        if !matches!(letter, 'c' | 's' | 'C' | 'S') || rest.is_empty() {
            return None;
        }
        if let Some(e) = self.built.meaning_of(&format!("{letter}_{{{rest}}}")) {
            return Some(e.clone());
        }
        // c<labels>: cos of the sum of those joint angles (labels of one character).
        if !rest.chars().all(|c| c.is_ascii_digit()) {
            return None;
        }
        let mut terms = Vec::new();
        for c in rest.chars() {
            terms.push((self.by_label.get(&c.to_string())?.clone(), 1));
        }
        let f = AngleForm::of_symbols(terms);
        Some(if letter.eq_ignore_ascii_case(&'c') {
            Expr::cos(&f)
        } else {
            Expr::sin(&f)
        })
    }
}

/// A value and its canonical form, expanded once (None: too large to expand, so that nothing
/// equals it exactly).
struct Valued {
    value: Expr,
    exact: Option<Poly>,
}

impl Valued {
    fn new(value: Expr) -> Valued {
        let exact = value.expand().ok();
        Valued { value, exact }
    }
}

/// Reads one entry of the answer: parsed, its names checked as written (before anything
/// cancels), located on error, abbreviations expanded, and expanded to its canonical form.
fn read_entry(src: &Source, e: &Entry, names: &Names) -> Result<Valued, Diagnostic> {
    let inner = inner_offset(src, e);
    let located = |x: ExprError| {
        let span = match inner {
            Some(o) => o + x.span.start..o + x.span.end,
            None => e.span.clone(),
        };
        src.error(span, x.message)
            .field(&e.field)
            .expected("an expression in the problem files' syntax: \"c1*c2 - s1*s2\", \"cos(theta1 + theta2)\", \"sqrt(3)/2\"")
            .maybe_hint(x.hint)
    };
    let ast = crate::algebra::parse::parse(&e.text).map_err(located)?;
    let mut written: Vec<(Symbol, Range<usize>)> = Vec::new();
    ast.symbols(&mut |name, span| {
        let s = Symbol::new(name);
        if !written.iter().any(|(w, _)| *w == s) {
            written.push((s, span.clone()));
        }
    });
    let mut meanings: Vec<(Symbol, Expr)> = Vec::new();
    for (s, at) in written {
        if names.symbols.contains(&s) {
            continue;
        }
        match names.abbreviation(s.name()) {
            Some(m) => meanings.push((s, m)),
            None => {
                let span = inner.map_or_else(|| e.span.clone(), |o| o + at.start..o + at.end);
                let known: Vec<&str> = names.symbols.iter().map(Symbol::name).collect();
                let hint = match nearest(s.name(), &known) {
                    Some(n) => format!("did you mean `{n}`?"),
                    None => "abbreviations are written as the page writes them: c1, s1, C12, S124"
                        .into(),
                };
                return Err(src
                    .error(
                        span,
                        format!(
                            "unknown symbol `{}`: the problem has no such symbol",
                            s.name()
                        ),
                    )
                    .field(&e.field)
                    .expected(format!(
                        "the problem's symbols ({}) or the page's abbreviations (c1, s1, C12, …)",
                        known.join(", ")
                    ))
                    .hint(hint));
            }
        }
    }
    let parsed = crate::algebra::lower::lower_value(&ast).map_err(located)?;
    let value = substitute(&parsed, &meanings);
    match value.expand() {
        Ok(exact) => Ok(Valued {
            value,
            exact: Some(exact),
        }),
        Err(t) => {
            let d = src
                .error(
                    e.span.clone(),
                    format!("the expression is too large to compare exactly: {t}"),
                )
                .field(&e.field);
            Err(match t.limit {
                Limit::Budget(spent) => d
                    .expected(format!(
                        "entries that together take at most {} term operations to expand",
                        spent.limit
                    ))
                    .hint("the budget is for all the entries of the answer together (the guide, Budgets and limits): write them in a shorter form"),
                _ => d.hint("write the entry in a shorter form"),
            })
        }
    }
}

/// The byte offset of a string value's first character, when the file holds it as written
/// (a basic or literal string without escapes).
fn inner_offset(src: &Source, e: &Entry) -> Option<usize> {
    let raw = src.text.get(e.span.clone())?;
    let body = raw.get(1..raw.len().checked_sub(1)?)?;
    (body == e.text).then_some(e.span.start + 1)
}

/// The first place of `word` in `text` as a whole word.
fn word_at(text: &str, word: &str) -> Option<Range<usize>> {
    let is_word = |c: char| c.is_alphanumeric() || c == '_';
    let mut from = 0;
    while let Some(i) = text[from..].find(word) {
        let (s, t) = (from + i, from + i + word.len());
        let before = text[..s].chars().next_back().is_none_or(|c| !is_word(c));
        let after = text[t..].chars().next().is_none_or(|c| !is_word(c));
        if before && after {
            return Some(s..t);
        }
        from = t;
    }
    None
}

fn substitute(e: &Expr, m: &[(Symbol, Expr)]) -> Expr {
    if m.is_empty() {
        return e.clone();
    }
    match e {
        Expr::Param(s) => m
            .iter()
            .find(|(p, _)| p == s)
            .map_or_else(|| e.clone(), |(_, v)| v.clone()),
        Expr::Num(_) | Expr::Cos(_) | Expr::Sin(_) => e.clone(),
        Expr::Pow(b, k) => Expr::Pow(Box::new(substitute(b, m)), *k),
        Expr::Mul(fs) => Expr::Mul(fs.iter().map(|f| substitute(f, m)).collect()),
        Expr::Add(ts) => Expr::Add(ts.iter().map(|t| substitute(t, m)).collect()),
    }
}

/// How an entry compares with the result.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Match {
    Exact,
    Rounded,
    Differs,
}

/// Compares a student's entry (its text and value) with a right one.
fn compare(text: &str, student: &Valued, right: &Valued) -> Match {
    if let (Some(a), Some(b)) = (&student.exact, &right.exact)
        && a == b
    {
        return Match::Exact;
    }
    let (student, right) = (&student.value, &right.value);
    if angles::is_decimal_answer(text) && right.symbols().is_empty() {
        let (a, b) = (student.eval(&|_| 0.0), right.eval(&|_| 0.0));
        if (a - b).abs() <= DECIMAL_TOLERANCE * b.abs().max(1.0) {
            return Match::Rounded;
        }
    }
    Match::Differs
}

/// Deterministic sample values for the numeric confirmation.
fn sample(i: usize, s: &Symbol, symbols: &[Symbol]) -> f64 {
    let k = symbols.iter().position(|t| t == s).unwrap_or(0) as u64;
    let mut x = (i as u64 + 1)
        .wrapping_mul(0x9E37_79B9_7F4A_7C15)
        .wrapping_add(k.wrapping_mul(0xBF58_476D_1CE4_E5B9));
    x ^= x >> 31;
    x = x.wrapping_mul(0x94D0_49BB_1331_11EB);
    x ^= x >> 29;
    0.2 + 1.6 * ((x >> 11) as f64 / (1u64 << 53) as f64)
}

/// Checks the entries numerically at [`SAMPLES`] values of their symbols.
fn numerically_equal(a: &Expr, b: &Expr) -> bool {
    let mut symbols = a.symbols();
    symbols.extend(b.symbols());
    symbols.sort();
    symbols.dedup();
    (0..SAMPLES).all(|i| {
        let v = |s: &Symbol| sample(i, s, &symbols);
        let (x, y) = (a.eval(&v), b.eval(&v));
        (x - y).abs() <= NUMERIC_TOLERANCE * x.abs().max(y.abs()).max(1.0)
    })
}

fn grade_matrix(
    p: &Problem,
    results: &Map<String, Value>,
    key: &str,
    right: &[Vec<Valued>],
    student: &[(&Entry, Valued)],
) -> Result<Verdict, GradeError> {
    let mut wrong = Vec::new();
    let mut rounded = false;
    for (e, v) in student {
        let r = &right[e.at[0] - 1][e.at[1] - 1];
        match compare(&e.text, v, r) {
            Match::Exact => {
                if !numerically_equal(&v.value, &r.value) {
                    wrong.push(e.at);
                }
            }
            Match::Rounded => rounded = true,
            Match::Differs => wrong.push(e.at),
        }
    }
    let what = match key {
        "inverse" => "the inverse",
        "value" => "the value",
        "point" => "the point",
        _ => "the matrix",
    };
    if wrong.is_empty() {
        let explanation = if rounded {
            format!(
                "{what} agrees with the result: the exact entries proven equal, the decimal ones within {DECIMAL_TOLERANCE} (rounded values are accepted to three decimals, not proven)."
            )
        } else {
            format!(
                "{what} is proven equal to the result exactly (canonical forms) and checked numerically at {SAMPLES} sampled values."
            )
        };
        return Ok(Verdict {
            correct: true,
            exact: !rounded,
            wrong_entries: vec![],
            mistake: None,
            explanation,
            branch: None,
        });
    }
    let mistake = Mistake::all().iter().copied().find(|&m| {
        let Some(Value::Object(v)) = mistake::mistaken_from(p, results, m) else {
            return false;
        };
        let Ok(t) = target_of(p, key, &v) else {
            return false;
        };
        if t.len() != right.len() || t.first().map(Vec::len) != right.first().map(Vec::len) {
            return false;
        }
        student.iter().all(|(e, s)| {
            read_printed(&t[e.at[0] - 1][e.at[1] - 1])
                .is_some_and(|r| compare(&e.text, s, &Valued::new(r)) != Match::Differs)
        })
    });
    let list: Vec<String> = wrong.iter().map(|[i, j]| format!("[{i}, {j}]")).collect();
    let explanation = format!(
        "{} of {what} differ{} from the result ([row, column] from 1): {}.",
        if wrong.len() == 1 {
            "one entry"
        } else {
            "entries"
        },
        if wrong.len() == 1 { "s" } else { "" },
        list.join(", ")
    );
    Ok(Verdict::wrong(wrong, mistake, explanation, None))
}

/// The student's joint values, evaluated.
struct Joints {
    names: Vec<String>,
    values: Vec<Val>,
    texts: Vec<String>,
}

fn grade_angles(
    p: &Problem,
    results: &Map<String, Value>,
    src: &Source,
    angles: Spanned<BTreeMap<Spanned<String>, Spanned<String>>>,
    branch: Option<Spanned<String>>,
) -> Result<Verdict, GradeError> {
    let sols = results
        .get("solutions")
        .and_then(Value::as_array)
        .cloned()
        .unwrap_or_default();
    let joint_names: Vec<String> = sols
        .first()
        .and_then(|s| s.get("joints"))
        .and_then(Value::as_object)
        .map(|m| m.keys().cloned().collect())
        .unwrap_or_default();
    if sols.is_empty() || results.get("reachable") == Some(&Value::Bool(false)) {
        return Err(src
            .error(
                angles.span(),
                "the problem's target is out of reach: there are no angles to grade",
            )
            .field("angles")
            .into());
    }
    if sols.iter().any(|s| {
        s.get("joints")
            .and_then(|j| j.as_object())
            .is_some_and(|j| j.values().any(Value::is_string))
    }) {
        return Err(src
            .error(angles.span(), "the problem has infinitely many solutions (θ1 is arbitrary); grading it is not supported")
            .field("angles")
            .into());
    }
    let branches: Vec<&str> = sols
        .iter()
        .filter_map(|s| s.get("branch").and_then(Value::as_str))
        .collect();
    if let Some(b) = &branch
        && !branches.contains(&b.get_ref().as_str())
    {
        return Err(src
            .error(b.span(), format!("unknown branch `{}`", b.get_ref()))
            .field("branch")
            .expected(branches.join(" or "))
            .into());
    }
    let list = joint_names.join(", ");
    for k in angles.get_ref().keys() {
        if !joint_names.contains(k.get_ref()) {
            let known: Vec<&str> = joint_names.iter().map(String::as_str).collect();
            return Err(src
                .error(k.span(), format!("unknown joint `{}`", k.get_ref()))
                .field(format!("angles.{}", k.get_ref()))
                .expected(format!("the problem's joints: {list}"))
                .maybe_hint(nearest(k.get_ref(), &known).map(|n| format!("did you mean `{n}`?")))
                .into());
        }
    }
    let texts: BTreeMap<String, Spanned<String>> = angles
        .get_ref()
        .iter()
        .map(|(k, v)| (k.get_ref().clone(), v.clone()))
        .collect();
    if let Some(missing) = joint_names.iter().find(|j| !texts.contains_key(*j)) {
        return Err(src
            .error(
                angles.span(),
                format!("the answer has no value for `{missing}`"),
            )
            .field("angles")
            .expected(format!("a value for each joint: {list}"))
            .into());
    }
    let facts = p.ik_facts();
    let joints = evaluate_joints(src, &joint_names, &texts, facts.as_ref())?;
    // A rounded joint, and a joint whose formula uses one (θ1 through a rounded θ2), is judged
    // within the decimal tolerance.
    let n = joints.names.len();
    let mut rounded_set: Vec<bool> = (0..n)
        .map(|i| angles::is_decimal_answer(&joints.texts[i]))
        .collect();
    for _ in 0..n {
        for i in 0..n {
            if !rounded_set[i] {
                rounded_set[i] = (0..n).any(|j| {
                    rounded_set[j] && word_at(&joints.texts[i], &joints.names[j]).is_some()
                });
            }
        }
    }
    let rounded = |i: usize| rounded_set[i];
    let tol = |i: usize| {
        if rounded(i) {
            DECIMAL_TOLERANCE
        } else {
            NUMERIC_TOLERANCE
        }
    };
    let any_rounded = (0..joints.names.len()).any(rounded);
    // Exact forms are decided exactly: forward kinematics in exact arithmetic, where every
    // value has exact cosines and sines (a rounded value is only ever near).
    let proof = facts.as_ref().and_then(|f| proven(f, &joints));
    let disproven = proof == Some(false) && !any_rounded;
    let differing = |sol: &Value| -> Vec<usize> {
        (0..joints.names.len())
            .filter(|&i| {
                let right = sol["joints"][&joints.names[i]].as_f64().unwrap_or(f64::NAN);
                let got = float_of(&joints.values[i]);
                let d = if joints.names[i].starts_with('d') {
                    (got - right).abs() / right.abs().max(1.0)
                } else {
                    mistake::wrap(got - right).abs()
                };
                d.is_nan() || d > tol(i)
            })
            .collect()
    };
    let matched = sols
        .iter()
        .find(|s| !disproven && differing(s).is_empty())
        .and_then(|s| s.get("branch").and_then(Value::as_str).map(str::to_string));
    let declared = branch.as_ref().map(|b| b.get_ref().clone());
    let to_entries = |d: Vec<usize>| d.into_iter().map(|i| [i + 1, 1]).collect::<Vec<_>>();
    if let Some(b) = &matched
        && declared.as_ref().is_none_or(|d| d == b)
    {
        let exact = proof == Some(true);
        let how = if exact {
            "proven exactly: forward kinematics of these angles reaches the target in exact arithmetic".to_string()
        } else if any_rounded {
            format!(
                "within {DECIMAL_TOLERANCE} of it (rounded values are accepted to three decimals, not proven)"
            )
        } else {
            format!(
                "checked numerically to {NUMERIC_TOLERANCE:e} (these values have no exact form the engine holds)"
            )
        };
        return Ok(Verdict {
            correct: true,
            exact,
            wrong_entries: vec![],
            mistake: None,
            explanation: format!("the joint values are the {b} solution, {how}."),
            branch: Some(b.clone()),
        });
    }
    // Wrong: the declared branch, or the nearest one.
    let reference = match &declared {
        Some(d) => sols
            .iter()
            .find(|s| s.get("branch").and_then(Value::as_str) == Some(d.as_str()))
            .expect("a known branch"),
        None => sols
            .iter()
            .min_by_key(|s| differing(s).len())
            .expect("a solution"),
    };
    let mut wrong = to_entries(differing(reference));
    if wrong.is_empty() {
        // Near the solution in floating point, but exactly not it.
        wrong = (1..=joints.names.len()).map(|i| [i, 1]).collect();
    }
    let mistake = if matched.is_some() {
        Some(crate::kinds::common::mistakes::OTHER_ELBOW)
    } else {
        Mistake::all().iter().copied().find(|&m| {
            m != crate::kinds::common::mistakes::OTHER_ELBOW
                && mistake::mistaken_from(p, results, m).is_some_and(|v| {
                    v["solutions"]
                        .as_array()
                        .is_some_and(|ss| ss.iter().any(|s| differing(s).is_empty()))
                })
        })
    };
    let names: Vec<String> = wrong
        .iter()
        .map(|[i, _]| format!("{} (joint {i})", joints.names[i - 1]))
        .collect();
    let explanation = format!(
        "{} differ{} from the {} solution.",
        names.join(", "),
        if names.len() == 1 { "s" } else { "" },
        reference
            .get("branch")
            .and_then(Value::as_str)
            .unwrap_or("nearest"),
    );
    Ok(Verdict::wrong(wrong, mistake, explanation, matched))
}

fn float_of(v: &Val) -> f64 {
    match v {
        Val::S(s) => s.float,
        Val::A(a) => a.float,
    }
}

/// Evaluates every joint, a joint's text may name the others (`theta2` in θ1's formula) and
/// the problem's lengths.
fn evaluate_joints(
    src: &Source,
    names: &[String],
    texts: &BTreeMap<String, Spanned<String>>,
    facts: Option<&IkFacts>,
) -> Result<Joints, Diagnostic> {
    use std::cell::RefCell;
    let cache: RefCell<BTreeMap<String, Val>> = RefCell::new(BTreeMap::new());
    let busy: RefCell<Vec<String>> = RefCell::new(Vec::new());
    let failure: RefCell<Option<Diagnostic>> = RefCell::new(None);

    fn one(
        name: &str,
        src: &Source,
        texts: &BTreeMap<String, Spanned<String>>,
        facts: Option<&IkFacts>,
        cache: &std::cell::RefCell<BTreeMap<String, Val>>,
        busy: &std::cell::RefCell<Vec<String>>,
        failure: &std::cell::RefCell<Option<Diagnostic>>,
    ) -> Result<Val, EvalError> {
        if let Some(v) = cache.borrow().get(name) {
            return Ok(v.clone());
        }
        let t = &texts[name];
        if busy.borrow().iter().any(|b| b == name) {
            return Err(EvalError {
                span: 0..0,
                message: format!("`{name}` is defined through itself"),
                hint: Some("write one joint without the other".into()),
            });
        }
        busy.borrow_mut().push(name.to_string());
        let lookup = |w: &str| -> Option<Result<Val, EvalError>> {
            if texts.contains_key(w) {
                return Some(one(w, src, texts, facts, cache, busy, failure));
            }
            let f = facts?;
            let (_, i) = f.names.iter().find(|(n, _)| n == w)?;
            let (e, x) = f.lengths.get(*i)?.clone();
            Some(Ok(Val::S(angles::Scalar { exact: e, float: x })))
        };
        let r = angles::eval(t.get_ref(), &lookup);
        busy.borrow_mut().pop();
        if let Err(e) = &r
            && failure.borrow().is_none()
        {
            let entry = Entry {
                text: t.get_ref().clone(),
                span: t.span(),
                field: format!("angles.{name}"),
                at: [0, 0],
            };
            let span = match inner_offset(src, &entry) {
                Some(o) if e.span.end > 0 => o + e.span.start..o + e.span.end,
                _ => t.span(),
            };
            *failure.borrow_mut() = Some(
                src.error(span, e.message.clone())
                    .field(entry.field)
                    .expected("an angle: \"30deg\", \"pi/6\", \"-acos(1/32)\", \"atan2(0.5, 1.2) - atan2(0.8*sin(theta2), 1 + 0.8*cos(theta2))\", or radians \"1.0573\"")
                    .maybe_hint(e.hint.clone()),
            );
        }
        let v = r?;
        cache.borrow_mut().insert(name.to_string(), v.clone());
        Ok(v)
    }

    let mut values = Vec::new();
    for n in names {
        match one(n, src, texts, facts, &cache, &busy, &failure) {
            Ok(v) => values.push(if n.starts_with('d') {
                Val::S(v.scalar())
            } else {
                Val::A(v.angle())
            }),
            Err(_) => {
                return Err(failure.into_inner().expect("a located failure"));
            }
        }
    }
    Ok(Joints {
        names: names.to_vec(),
        values,
        texts: names.iter().map(|n| texts[n].get_ref().clone()).collect(),
    })
}

/// Whether the joints reach the target in exact arithmetic (None: not decidable exactly).
fn proven(f: &IkFacts, j: &Joints) -> Option<bool> {
    let angle = |name: &str| -> Option<&Angle> {
        let i = j.names.iter().position(|n| n == name)?;
        match &j.values[i] {
            Val::A(a) => Some(a),
            Val::S(_) => None,
        }
    };
    let t1 = angle("theta1")?;
    let t2 = angle("theta2")?;
    let len = |i: usize| f.lengths.get(i).and_then(|l| l.0.clone());
    let c1 = angles::cs_of_sum(&[(t1, 1)])?;
    let c12 = angles::cs_of_sum(&[(t1, 1), (t2, 1)])?;
    let (l1, l2) = (len(0)?, len(1)?);
    let mut x = &(&l1 * &c1.0) + &(&l2 * &c12.0);
    let mut y = &(&l1 * &c1.1) + &(&l2 * &c12.1);
    let mut ok = true;
    if let Some(t3) = angle("theta3") {
        let c123 = angles::cs_of_sum(&[(t1, 1), (t2, 1), (t3, 1)])?;
        let l3 = len(2)?;
        x = &x + &(&l3 * &c123.0);
        y = &y + &(&l3 * &c123.1);
        let (pc, ps) = f.phi.clone()??;
        ok &= c123.0 == pc && c123.1 == ps;
    }
    if let Some(t4) = angle("theta4") {
        // The notes' SCARA: the tool's x axis at θ1 + θ2 − θ4.
        let form = angles::cs_of_sum(&[(t1, 1), (t2, 1), (t4, -1)])?;
        let (pc, ps) = f.phi.clone()??;
        ok &= form.0 == pc && form.1 == ps;
        let i = j.names.iter().position(|n| n == "d3")?;
        let d3 = match &j.values[i] {
            Val::S(s) => s.exact.clone()?,
            Val::A(_) => return None,
        };
        ok &= Some(d3) == f.d3.clone()?;
    }
    let (tx, ty) = (f.target[0].clone()?, f.target[1].clone()?);
    if [&x, &y, &tx, &ty].iter().any(|n| n.is_out_of_range()) {
        return None;
    }
    Some(ok && x == tx && y == ty)
}

#[cfg(test)]
mod tests {
    use super::*;

    const TWO_R: &str = r#"
title = "t"
kind = "dh-forward"
[robot]
[[robot.links]]
joint = "revolute"
a = "L1"
alpha = "0"
d = "0"
theta = "theta1"
[[robot.links]]
joint = "revolute"
a = "L2"
alpha = "0"
d = "0"
theta = "theta2"
"#;

    fn run(answer: &str) -> Result<Verdict, GradeError> {
        let p = crate::kinds::parse("p.toml", TWO_R).unwrap();
        grade(&p, "p.toml", "a.toml", answer)
    }

    #[test]
    fn abbreviations_expand() {
        let v = run(r#"point = ["L1*c1 + L2*C12", "L1*s1 + L2*(s1*c2 + c1*s2)", "0"]"#).unwrap();
        assert!(v.correct && v.exact, "{v:?}");
        let v = run(r#"point = ["L1*c1 + L2*c12", "L1*s1 + L2*S12", "0"]"#).unwrap();
        assert!(v.correct, "{v:?}");
    }

    #[test]
    fn a_wrong_entry_is_named() {
        let v = run(r#"point = ["L1*c1 + L2*C12", "L1*s1 + L2*C12", "0"]"#).unwrap();
        assert!(!v.correct);
        assert_eq!(v.wrong_entries, vec![[2, 1]]);
    }

    #[test]
    fn unknown_symbols_are_located() {
        let Err(GradeError::Input(d)) = run("point = [\"L1*c1 + L3*C12\", \"0\", \"0\"]") else {
            panic!()
        };
        assert_eq!(d.at.as_ref().unwrap().column, 19);
        assert_eq!(d.field.as_deref(), Some("point[1]"));
    }

    #[test]
    fn words_and_offsets() {
        assert_eq!(word_at("c12 + c1", "c1"), Some(6..8));
        assert_eq!(word_at("x", "c1"), None);
    }
}
