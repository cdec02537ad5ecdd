//! Angle forms: integer combinations of angle symbols and constant angles plus an exact
//! multiple of 7.5°, such as θ1 + θ2 − θ4, q2 − 90° or θ1 + 0.1 rad + 0.2 rad. Sines and
//! cosines take angle forms as their arguments.
//!
//! Multiples of 7.5° are exact (15°-multiples have exact sines and cosines, the odd 7.5°-multiples
//! one atom cos 7.5°, see `algebra::poly`). Every other constant is its own atom (`Constant`):
//! degrees reduced into (−180°, 180°] with the sign moved to its integer coefficient, and radians
//! (> 0) as written. Constants are never folded into one number, so cos(θ + 0.1 rad + 0.2 rad)
//! expands by the addition formulas into the sines and cosines of 0.1 rad and 0.2 rad, the same
//! canonical form that the product of the two link matrices has. Distinct constants are treated
//! as independent, which can only make an exact check fail, never pass falsely.

use std::cmp::Ordering;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};

use crate::algebra::number::hash_rational;
use crate::algebra::symbol::Symbol;

/// A constant angle kept as an atom: r degrees with 0 < r ≤ 180 that is not a multiple of
/// 7.5°, or r radians with r > 0.
#[derive(Clone, PartialEq, Eq, Debug, PartialOrd, Ord)]
pub(crate) enum Constant {
    Deg(BigRational),
    Rad(BigRational),
}

/// Σ n_i·x_i + Σ m_j·c_j + deg°, with integer n_i, m_j ≠ 0 sorted by symbol and constant, and
/// `deg` a multiple of 7.5°.
#[derive(Clone, PartialEq, Eq, Debug, PartialOrd, Ord)]
pub struct AngleForm {
    terms: Vec<(Symbol, i64)>,
    consts: Vec<(Constant, i64)>,
    deg: BigRational,
}

impl std::hash::Hash for Constant {
    fn hash<H: std::hash::Hasher>(&self, h: &mut H) {
        std::mem::discriminant(self).hash(h);
        match self {
            Constant::Deg(q) | Constant::Rad(q) => hash_rational(q, h),
        }
    }
}

impl std::hash::Hash for AngleForm {
    fn hash<H: std::hash::Hasher>(&self, h: &mut H) {
        self.terms.hash(h);
        self.consts.hash(h);
        hash_rational(&self.deg, h);
    }
}

/// The variable of a trigonometric atom in the canonical form: a symbol, a constant angle
/// ([`Constant`]), or 7.5° (only its cosine is an atom: sin 7.5° = tan 7.5°·cos 7.5°).
#[derive(Clone, PartialEq, Eq, Debug, PartialOrd, Ord)]
pub(crate) enum AngleVar {
    Sym(Symbol),
    Deg(BigRational),
    Rad(BigRational),
    Half,
}

impl std::hash::Hash for AngleVar {
    fn hash<H: std::hash::Hasher>(&self, h: &mut H) {
        std::mem::discriminant(self).hash(h);
        match self {
            AngleVar::Sym(s) => s.hash(h),
            AngleVar::Deg(q) | AngleVar::Rad(q) => hash_rational(q, h),
            AngleVar::Half => {}
        }
    }
}

impl AngleVar {
    pub(crate) fn form(&self) -> AngleForm {
        match self {
            AngleVar::Sym(s) => AngleForm::symbol(s.clone()),
            AngleVar::Deg(d) => AngleForm::constant(Constant::Deg(d.clone()), 1),
            AngleVar::Rad(r) => AngleForm::constant(Constant::Rad(r.clone()), 1),
            AngleVar::Half => AngleForm::degrees(BigRational::new(15.into(), 2.into())),
        }
    }
}

impl Constant {
    /// The atom variable of the constant.
    pub(crate) fn var(&self) -> AngleVar {
        match self {
            Constant::Deg(d) => AngleVar::Deg(d.clone()),
            Constant::Rad(r) => AngleVar::Rad(r.clone()),
        }
    }

    /// The value in radians.
    pub(crate) fn radians(&self) -> f64 {
        match self {
            Constant::Deg(d) => d.to_f64().unwrap_or(f64::NAN).to_radians(),
            Constant::Rad(r) => r.to_f64().unwrap_or(f64::NAN),
        }
    }
}

fn rat(n: i64) -> BigRational {
    BigRational::from_integer(BigInt::from(n))
}

/// Whether d degrees is a whole multiple of 7.5°.
pub(crate) fn is_exact_degrees(d: &BigRational) -> bool {
    (d * BigRational::new(2.into(), 15.into())).is_integer()
}

/// d degrees split into an exact multiple of 7.5° (whole turns included) and, when d is not
/// such a multiple, the atom of its remainder in (−180°, 180°] with the remainder's sign.
pub(crate) fn split_degrees(d: &BigRational) -> (BigRational, Option<(Constant, i64)>) {
    if is_exact_degrees(d) {
        return (d.clone(), None);
    }
    let turn = rat(360);
    let mut r = d - (d / &turn).floor() * &turn; // [0, 360)
    if r > rat(180) {
        r -= &turn;
    }
    let whole = d - &r;
    let sign = if r.is_negative() { -1 } else { 1 };
    (whole, Some((Constant::Deg(r.abs()), sign)))
}

impl AngleForm {
    pub(crate) fn zero() -> Self {
        AngleForm {
            terms: Vec::new(),
            consts: Vec::new(),
            deg: BigRational::zero(),
        }
    }

    pub(crate) fn symbol(s: Symbol) -> Self {
        AngleForm {
            terms: vec![(s, 1)],
            ..AngleForm::zero()
        }
    }

    /// d degrees: exact when d is a multiple of 7.5°, else an atom (see [`split_degrees`]).
    pub(crate) fn degrees(d: BigRational) -> Self {
        let (deg, atom) = split_degrees(&d);
        AngleForm {
            consts: atom.into_iter().collect(),
            deg,
            ..AngleForm::zero()
        }
    }

    /// r radians: an atom of |r| with the sign of r.
    #[cfg(test)]
    pub(crate) fn radians(r: BigRational) -> Self {
        if r.is_zero() {
            return AngleForm::zero();
        }
        let n = if r.is_negative() { -1 } else { 1 };
        AngleForm::constant(Constant::Rad(r.abs()), n)
    }

    /// n times a constant atom.
    pub(crate) fn constant(c: Constant, n: i64) -> Self {
        AngleForm {
            consts: if n == 0 { Vec::new() } else { vec![(c, n)] },
            ..AngleForm::zero()
        }
    }

    pub(crate) fn terms(&self) -> &[(Symbol, i64)] {
        &self.terms
    }

    /// The constant atoms with their coefficients, sorted.
    pub(crate) fn consts(&self) -> &[(Constant, i64)] {
        &self.consts
    }

    /// The exact part in degrees: a multiple of 7.5°.
    pub(crate) fn deg(&self) -> &BigRational {
        &self.deg
    }

    /// The form without its symbols: the exact part and the constant atoms.
    pub(crate) fn constant_part(&self) -> AngleForm {
        AngleForm {
            terms: Vec::new(),
            ..self.clone()
        }
    }

    #[cfg(test)]
    pub(crate) fn is_zero(&self) -> bool {
        self.terms.is_empty() && self.is_constant_free()
    }

    /// The form has no symbol: a constant angle.
    pub(crate) fn is_constant(&self) -> bool {
        self.terms.is_empty()
    }

    /// The form has no constant part.
    pub(crate) fn is_constant_free(&self) -> bool {
        self.deg.is_zero() && self.consts.is_empty()
    }

    /// The coefficient of a symbol (0 if absent).
    pub(crate) fn coefficient(&self, s: &Symbol) -> i64 {
        self.terms
            .iter()
            .find(|(t, _)| t == s)
            .map_or(0, |(_, n)| *n)
    }

    /// `self + k·other`; `None` if an integer coefficient would overflow.
    /// The form Σ n_i·x_i of symbols with whole coefficients, in any order (zeros dropped).
    pub(crate) fn of_symbols(mut terms: Vec<(Symbol, i64)>) -> AngleForm {
        terms.sort_by(|a, b| a.0.cmp(&b.0));
        let mut out: Vec<(Symbol, i64)> = Vec::with_capacity(terms.len());
        for (s, n) in terms {
            match out.last_mut() {
                Some((t, m)) if *t == s => *m += n,
                _ => out.push((s, n)),
            }
        }
        out.retain(|(_, n)| *n != 0);
        AngleForm {
            terms: out,
            ..AngleForm::zero()
        }
    }

    pub(crate) fn add_scaled(&self, other: &AngleForm, k: i64) -> Option<AngleForm> {
        Some(AngleForm {
            terms: merge(&self.terms, &other.terms, k)?,
            consts: merge(&self.consts, &other.consts, k)?,
            deg: &self.deg + &other.deg * rat(k),
        })
    }

    pub(crate) fn neg(&self) -> AngleForm {
        AngleForm {
            terms: self.terms.iter().map(|(s, n)| (s.clone(), -n)).collect(),
            consts: self.consts.iter().map(|(c, n)| (c.clone(), -n)).collect(),
            deg: -self.deg.clone(),
        }
    }

    /// Whether the form reads negative: its first symbol's coefficient (or, with no symbol, its
    /// exact part, then its first constant) is negative. cos(−x) = cos x and sin(−x) = −sin x
    /// use it to normalise.
    pub(crate) fn is_negative(&self) -> bool {
        match self.terms.first() {
            Some((_, n)) => *n < 0,
            None => match self.deg.cmp(&BigRational::zero()) {
                Ordering::Less => true,
                Ordering::Greater => false,
                Ordering::Equal => self.consts.first().is_some_and(|(_, n)| *n < 0),
            },
        }
    }

    /// The form with its sign chosen to read positive, and whether it was flipped.
    pub(crate) fn normalised(&self) -> (AngleForm, bool) {
        if self.is_negative() {
            (self.neg(), true)
        } else {
            (self.clone(), false)
        }
    }

    /// The exact part reduced into [0°, 360°) as a multiple m of 7.5° (m in 0..48).
    pub(crate) fn half_steps(&self) -> i64 {
        let m = &self.deg * BigRational::new(2.into(), 15.into());
        // A multiple of 7.5° by construction; only m mod 48 matters (48·7.5° = 360°).
        let m = m.to_integer() % BigInt::from(48);
        m.to_i64().unwrap_or(0).rem_euclid(48)
    }

    /// The value in radians for given symbol values.
    pub(crate) fn eval(&self, value: &dyn Fn(&Symbol) -> f64) -> f64 {
        // The exact part is reduced exactly into [0°, 360°) first, so that huge constants stay
        // accurate (small ones skip the big-number arithmetic).
        let deg = if self.deg.is_zero() {
            0.0
        } else if self.deg.numer().bits() <= 12 && self.deg.denom().bits() <= 32 {
            self.deg.to_f64().unwrap_or(f64::NAN)
        } else {
            self.half_steps() as f64 * 7.5
        };
        let mut v = deg.to_radians();
        for (c, n) in &self.consts {
            v += *n as f64 * c.radians();
        }
        for (s, n) in &self.terms {
            v += *n as f64 * value(s);
        }
        v
    }

    /// The exact part as an integer multiple k of 15° (k mod 24), if the form has no constant
    /// atom and its exact part is a multiple of 15°.
    pub(crate) fn deg_in_fifteens(&self) -> Option<i64> {
        if !self.consts.is_empty() {
            return None;
        }
        let m = self.half_steps();
        (m % 2 == 0).then_some(m / 2)
    }

    /// SymPy syntax: `theta1 + theta2 - theta4`, `q2 - pi/2`, `theta1 + 37*pi/180`,
    /// `theta1 + 1/10 + 2*(1/5)` (radians are plain numbers, as SymPy reads them). Each
    /// constant atom is printed on its own, a multiple as `k*(atom)`, so that the text reads
    /// back ([`crate::algebra::lower::printed_value`]) into the identical form.
    pub fn sympy(&self) -> String {
        let Ok(s) = self.written(|r| Ok::<_, std::convert::Infallible>(r.to_string()));
        s
    }

    /// The problem files' syntax: as [`AngleForm::sympy`], but each constant in radians with
    /// its unit (`theta1 + 90rad`, `2*(1.5rad)`); `None` where one has no short decimal.
    pub(crate) fn input(&self) -> Option<String> {
        self.written(|r| {
            if r.is_integer() {
                Ok(format!("{r}rad"))
            } else {
                short_decimal(r).map(|d| format!("{d}rad")).ok_or(())
            }
        })
        .ok()
    }

    /// The plain-text form, each constant in radians written by `rad` (its error where one has
    /// no such form): the joint terms, the degrees as a multiple of `pi`, the constants.
    fn written<E>(&self, rad: impl Fn(&BigRational) -> Result<String, E>) -> Result<String, E> {
        let mut parts: Vec<(bool, String)> = Vec::new();
        for (s, n) in &self.terms {
            parts.push((*n < 0, times(*n, s.name(), false)));
        }
        if !self.deg.is_zero() {
            parts.push((self.deg.is_negative(), pi_multiple(&self.deg.abs())));
        }
        for (c, n) in &self.consts {
            let body = match c {
                Constant::Deg(d) => pi_multiple(d),
                Constant::Rad(r) => rad(r)?,
            };
            parts.push((*n < 0, times(*n, &body, true)));
        }
        Ok(join_signed(parts, "0"))
    }

    /// LaTeX in full: `\theta_{1}+\theta_{2}-\theta_{4}`, constants in degrees (`-90^{\circ}`),
    /// each constant atom on its own (`\theta_{1}+0.1\,\mathrm{rad}+0.2\,\mathrm{rad}`).
    pub(crate) fn latex(&self) -> String {
        let mut parts: Vec<(bool, String)> = Vec::new();
        for (s, n) in &self.terms {
            let a = n.unsigned_abs();
            let body = if a == 1 {
                s.latex()
            } else {
                format!("{a}{}", s.latex())
            };
            parts.push((*n < 0, body));
        }
        if !self.deg.is_zero() {
            parts.push((
                self.deg.is_negative(),
                format!("{}^{{\\circ}}", latex_rational(&self.deg.abs())),
            ));
        }
        for (c, n) in &self.consts {
            let body = match c {
                Constant::Deg(d) => format!("{}^{{\\circ}}", latex_rational(d)),
                Constant::Rad(r) => format!("{}\\,\\mathrm{{rad}}", latex_rational(r)),
            };
            let a = n.unsigned_abs();
            let body = if a == 1 {
                body
            } else {
                format!("{a}\\cdot {body}")
            };
            parts.push((*n < 0, body));
        }
        let s = join_signed(parts, "0");
        s.replace(" + ", "+").replace(" - ", "-")
    }
}

/// `a + k·b` of two sorted coefficient lists, zeros dropped; `None` on overflow.
fn merge<K: Ord + Clone>(a: &[(K, i64)], b: &[(K, i64)], k: i64) -> Option<Vec<(K, i64)>> {
    // Both lists are sorted by key with no zero: one linear pass.
    let mut out = Vec::with_capacity(a.len() + b.len());
    let (mut i, mut j) = (0, 0);
    while i < a.len() || j < b.len() {
        let order = match (a.get(i), b.get(j)) {
            (Some(x), Some(y)) => x.0.cmp(&y.0),
            (Some(_), None) => Ordering::Less,
            (None, _) => Ordering::Greater,
        };
        match order {
            Ordering::Less => {
                out.push(a[i].clone());
                i += 1;
            }
            Ordering::Greater => {
                out.push((b[j].0.clone(), b[j].1.checked_mul(k)?));
                j += 1;
            }
            Ordering::Equal => {
                let n = a[i].1.checked_add(b[j].1.checked_mul(k)?)?;
                if n != 0 {
                    out.push((a[i].0.clone(), n));
                }
                i += 1;
                j += 1;
            }
        }
    }
    out.retain(|(_, n)| *n != 0);
    Some(out)
}

/// `|n|*body` (`|n|*(body)` for a constant atom), or `body` when |n| = 1.
fn times(n: i64, body: &str, atom: bool) -> String {
    match n.unsigned_abs() {
        1 => body.to_string(),
        a if atom => format!("{a}*({body})"),
        a => format!("{a}*{body}"),
    }
}

/// d degrees (d > 0) as a multiple of pi in SymPy syntax: `pi/2`, `37*pi/180`.
fn pi_multiple(d: &BigRational) -> String {
    let q = d / rat(180);
    let (n, den) = (q.numer().abs(), q.denom().clone());
    let mut body = if n.is_one() {
        "pi".to_string()
    } else {
        format!("{n}*pi")
    };
    if !den.is_one() {
        body = format!("{body}/{den}");
    }
    body
}

/// A non-negative rational in LaTeX: `3`, `\tfrac{1}{2}`, or as a decimal when exact and short.
pub(crate) fn latex_rational(q: &BigRational) -> String {
    if q.is_integer() {
        q.to_integer().to_string()
    } else if let Some(dec) = short_decimal(q) {
        dec
    } else {
        format!("\\tfrac{{{}}}{{{}}}", q.numer(), q.denom())
    }
}

/// The exact decimal of q if its denominator divides 10^6 (1.2, 0.75), else `None`.
pub(crate) fn short_decimal(q: &BigRational) -> Option<String> {
    let mut d = q.denom().clone();
    let mut places = 0u32;
    let ten = BigInt::from(10);
    while places <= 6 {
        if (&BigInt::from(10u32).pow(places) % q.denom()).is_zero() {
            break;
        }
        places += 1;
    }
    if places > 6 {
        return None;
    }
    d = ten.pow(places) / d;
    let scaled = q.numer() * d;
    let neg = scaled.is_negative();
    let digits = scaled.abs().to_string();
    let p = places as usize;
    let padded = if digits.len() <= p {
        format!("{}{}", "0".repeat(p + 1 - digits.len()), digits)
    } else {
        digits
    };
    let (int, frac) = padded.split_at(padded.len() - p);
    let mut out = String::new();
    if neg {
        out.push('-');
    }
    out.push_str(int);
    if !frac.is_empty() {
        out.push('.');
        out.push_str(frac);
    }
    Some(out)
}

/// Joins signed parts as `a + b - c`, a leading minus as `-a`.
fn join_signed(parts: Vec<(bool, String)>, empty: &str) -> String {
    if parts.is_empty() {
        return empty.to_string();
    }
    let mut out = String::new();
    for (i, (neg, body)) in parts.into_iter().enumerate() {
        if i == 0 {
            if neg {
                out.push('-');
            }
        } else {
            out.push_str(if neg { " - " } else { " + " });
        }
        out.push_str(&body);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sym(s: &str) -> AngleForm {
        AngleForm::symbol(Symbol::new(s))
    }

    #[test]
    fn equal_constants_hash_alike_however_they_were_made() {
        use std::hash::{Hash, Hasher};
        let hash = |v: &dyn Fn(&mut rustc_hash::FxHasher)| {
            let mut h = rustc_hash::FxHasher::default();
            v(&mut h);
            h.finish()
        };
        let q = |n: i64, d: i64| BigRational::new(BigInt::from(n), BigInt::from(d));
        // (made one way, made another way): equal values, equal hashes.
        let same = [
            (q(2, 4), q(1, 2)),
            (q(-3, 6), q(1, -2)),
            (q(3, 2) + q(1, 2), q(2, 1)),
            (q(7, 10) * q(10, 7), q(1, 1)),
            (q(0, 5), q(0, 1)),
        ];
        for (a, b) in &same {
            assert_eq!(a, b);
            for (x, y) in [
                (AngleVar::Rad(a.clone()), AngleVar::Rad(b.clone())),
                (AngleVar::Deg(a.clone()), AngleVar::Deg(b.clone())),
            ] {
                assert_eq!(x, y);
                assert_eq!(hash(&|h| x.hash(h)), hash(&|h| y.hash(h)), "{x:?}");
            }
            let (x, y) = (Constant::Rad(a.clone()), Constant::Rad(b.clone()));
            assert_eq!(hash(&|h| x.hash(h)), hash(&|h| y.hash(h)), "{x:?}");
        }
        // Different values, and the same value in degrees and in radians, hash apart here.
        let r = AngleVar::Rad(q(1, 2));
        for other in [
            AngleVar::Deg(q(1, 2)),
            AngleVar::Rad(q(2, 1)),
            AngleVar::Rad(q(-1, 2)),
            AngleVar::Half,
        ] {
            assert_ne!(hash(&|h| r.hash(h)), hash(&|h| other.hash(h)), "{other:?}");
        }
    }
    #[test]
    fn forms_add_and_print() {
        let f = sym("theta1")
            .add_scaled(&sym("theta2"), 1)
            .unwrap()
            .add_scaled(&sym("theta4"), -1)
            .unwrap();
        assert_eq!(f.sympy(), "theta1 + theta2 - theta4");
        assert_eq!(f.latex(), "\\theta_{1}+\\theta_{2}-\\theta_{4}");
        let g = sym("q2")
            .add_scaled(
                &AngleForm::degrees(BigRational::from_integer(90.into())),
                -1,
            )
            .unwrap();
        assert_eq!(g.sympy(), "q2 - pi/2");
        assert_eq!(g.latex(), "q_{2}-90^{\\circ}");
        let zero = f.add_scaled(&f, -1).unwrap();
        assert!(zero.is_zero());
    }

    #[test]
    fn sign_normalisation() {
        let f = sym("theta2").add_scaled(&sym("theta1"), -1).unwrap();
        assert!(f.is_negative()); // θ1 comes first: −θ1 + θ2
        assert_eq!(f.normalised().0.sympy(), "theta1 - theta2");
    }

    /// Every printed form reads back into the identical form: SymPy text through the parser of
    /// printed text (and, without radians, through the input parser too).
    #[test]
    fn printed_forms_read_back() {
        use crate::algebra::expr::Expr;
        use crate::algebra::lower::{angle, printed_value, value};
        // (input, SymPy text, LaTeX)
        let cases: &[(&str, &str, &str)] = &[
            ("theta1", "theta1", "\\theta_{1}"),
            ("2*t1 - 3*t2", "2*t1 - 3*t2", "2t_{1}-3t_{2}"),
            ("q2 - 90deg", "q2 - pi/2", "q_{2}-90^{\\circ}"),
            ("pi/8", "pi/8", "22.5^{\\circ}"),
            ("7.5deg", "pi/24", "7.5^{\\circ}"),
            ("t1 - 22.5deg", "t1 - pi/8", "t_{1}-22.5^{\\circ}"),
            ("t1 + 37deg", "t1 + 37*pi/180", "t_{1}+37^{\\circ}"),
            (
                "37deg + 41deg",
                "37*pi/180 + 41*pi/180",
                "37^{\\circ}+41^{\\circ}",
            ),
            ("78deg", "13*pi/30", "78^{\\circ}"),
            ("2*37deg", "2*(37*pi/180)", "2\\cdot 37^{\\circ}"),
            ("-37deg", "-37*pi/180", "-37^{\\circ}"),
            ("397deg", "2*pi + 37*pi/180", "360^{\\circ}+37^{\\circ}"),
            ("323deg", "2*pi - 37*pi/180", "360^{\\circ}-37^{\\circ}"),
            ("37deg/2", "37*pi/360", "18.5^{\\circ}"),
            ("t1 + 0.5deg", "t1 + pi/360", "t_{1}+0.5^{\\circ}"),
            (
                "t1 + 0.1rad + 0.2rad",
                "t1 + 1/10 + 1/5",
                "t_{1}+0.1\\,\\mathrm{rad}+0.2\\,\\mathrm{rad}",
            ),
            (
                "q4 - 0.0427rad - pi/2",
                "q4 - pi/2 - 427/10000",
                "q_{4}-90^{\\circ}-0.0427\\,\\mathrm{rad}",
            ),
            ("2*0.1rad", "2*(1/10)", "2\\cdot 0.1\\,\\mathrm{rad}"),
            ("-1.6135rad", "-3227/2000", "-1.6135\\,\\mathrm{rad}"),
            ("t1 + 1rad", "t1 + 1", "t_{1}+1\\,\\mathrm{rad}"),
            ("3*1rad", "3*(1)", "3\\cdot 1\\,\\mathrm{rad}"),
            (
                "t1 - t2 + 45deg + 37deg - 0.3rad",
                "t1 - t2 + pi/4 + 37*pi/180 - 3/10",
                "t_{1}-t_{2}+45^{\\circ}+37^{\\circ}-0.3\\,\\mathrm{rad}",
            ),
            ("100*37deg", "20*pi + 5*pi/9", "3600^{\\circ}+100^{\\circ}"), // one constant
        ];
        for (src, sympy, latex) in cases {
            let f = angle(src).unwrap();
            assert_eq!(
                (f.sympy().as_str(), f.latex().as_str()),
                (*sympy, *latex),
                "{src}"
            );
            let text = format!("cos({})", f.sympy());
            assert_eq!(
                printed_value(&text).unwrap(),
                Expr::cos(&f),
                "{src}: {text}"
            );
            if !f
                .consts()
                .iter()
                .any(|(c, _)| matches!(c, Constant::Rad(_)))
            {
                assert_eq!(value(&text).unwrap(), Expr::cos(&f), "{src}: {text}");
            }
            // The value is kept: the form evaluates to the input.
            let v = |_: &Symbol| 0.25;
            let want = crate::algebra::lower::printed_value(&format!("cos({src})"))
                .ok()
                .map(|e| e.eval(&v));
            if let Some(w) = want {
                assert!((Expr::cos(&f).eval(&v) - w).abs() < 1e-12, "{src}");
            }
        }
    }

    #[test]
    fn constants_reduce_and_normalise() {
        // degrees: (input, exact part, atoms)
        type Case<'a> = (&'a str, i64, &'a [(&'a str, i64)]);
        let cases: &[Case] = &[
            ("37deg", 0, &[("37", 1)]),
            ("-37deg", 0, &[("37", -1)]),
            ("217deg", 360, &[("143", -1)]),
            ("22.5deg", 0, &[]),
            ("-7.5deg", 0, &[]),
            ("720deg + 5deg", 720, &[("5", 1)]),
        ];
        for (src, whole, atoms) in cases {
            let f = crate::algebra::lower::angle(src).unwrap();
            let got: Vec<(String, i64)> = f
                .consts()
                .iter()
                .map(|(c, n)| match c {
                    Constant::Deg(d) => (d.to_string(), *n),
                    Constant::Rad(r) => (format!("{r}rad"), *n),
                })
                .collect();
            let want: Vec<(String, i64)> = atoms.iter().map(|(d, n)| (d.to_string(), *n)).collect();
            assert_eq!(got, want, "{src}");
            if atoms.is_empty() {
                assert!(is_exact_degrees(f.deg()), "{src}");
            } else {
                assert_eq!(f.deg(), &rat(*whole), "{src}");
            }
        }
    }

    #[test]
    fn decimals() {
        let cases = [
            ((6, 5), Some("1.2")),
            ((1, 3), None),
            ((-3, 4), Some("-0.75")),
            ((1, 20), Some("0.05")),
        ];
        for ((n, d), want) in cases {
            let q = BigRational::new(n.into(), d.into());
            assert_eq!(short_decimal(&q).as_deref(), want);
        }
    }
}
