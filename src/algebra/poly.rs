//! The canonical form: a polynomial in parameters and in the sines and cosines of single angle
//! variables, with every s² replaced by 1 − c². Two expressions are equal exactly when their
//! canonical forms are identical, which is the exact check of every derived result.

use num_rational::BigRational;
use rustc_hash::FxHashMap;

use crate::algebra::angle::{AngleForm, AngleVar};
use crate::algebra::budget::{self, Spent};
use crate::algebra::number::{Number, OutOfRange};
use crate::algebra::symbol::Symbol;

/// A factor of a canonical monomial.
#[derive(Clone, PartialEq, Eq, Hash, Debug, PartialOrd, Ord)]
pub(crate) enum Atom {
    Param(Symbol),
    Cos(AngleVar),
    Sin(AngleVar),
}

/// A product of atoms with non-zero exponents, sorted by atom. Sines have exponent 1 and trig
/// exponents are positive; parameters may have negative exponents (division by a parameter).
#[derive(Clone, PartialEq, Eq, Hash, Debug, PartialOrd, Ord, Default)]
pub(crate) struct Monomial(pub Vec<(Atom, i32)>);

/// A polynomial in canonical form. Terms are stored unordered for speed; `Poly::terms`
/// gives them in the canonical order (by monomial).
#[derive(Clone, PartialEq, Eq, Debug, Default)]
pub struct Poly {
    terms: FxHashMap<Monomial, Number>,
}

/// The expression is too large to expand: a budget of the canonical form would be passed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TooLarge {
    /// The size reached or foreseen: terms, pairs of terms or an exponent (see `limit`).
    pub(crate) terms: usize,
    /// Which budget.
    pub(crate) limit: Limit,
}

/// The budgets of the canonical form (see the guide, "Budgets and limits").
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Limit {
    /// [`MAX_TERMS`] terms in one canonical form.
    Terms,
    /// [`MAX_PAIRS`] pairs of terms in one product.
    Pairs,
    /// [`MAX_DEGREE`] for the exponent of an atom.
    Degree,
    /// A limit of the exact numbers (radicand or size).
    Number(OutOfRange),
    /// The work budget of the whole file ([`budget`]).
    ///
    /// [`budget`]: crate::algebra::budget
    Budget(Spent),
}

impl TooLarge {
    /// Over the term budget with `terms` terms.
    pub(crate) fn terms(terms: usize) -> TooLarge {
        TooLarge {
            terms,
            limit: Limit::Terms,
        }
    }

    /// The file's work budget ran out.
    pub(crate) fn budget(spent: Spent) -> TooLarge {
        TooLarge {
            terms: usize::try_from(spent.reached).unwrap_or(usize::MAX),
            limit: Limit::Budget(spent),
        }
    }

    /// A coefficient passed a limit of the exact numbers.
    pub(crate) fn number(why: OutOfRange) -> TooLarge {
        TooLarge {
            terms: 0,
            limit: Limit::Number(why),
        }
    }
}

impl std::fmt::Display for TooLarge {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.limit {
            Limit::Terms => write!(
                f,
                "the canonical form would hold more than {MAX_TERMS} terms (the term limit; it reached {})",
                self.terms
            ),
            Limit::Pairs => write!(
                f,
                "a product would multiply {} pairs of terms, over the limit of {MAX_PAIRS}",
                self.terms
            ),
            Limit::Degree => write!(
                f,
                "a power reached the exponent {}, over the degree limit of {MAX_DEGREE}",
                self.terms
            ),
            Limit::Number(why) => write!(f, "a coefficient became {why}"),
            Limit::Budget(spent) => write!(f, "{spent}"),
        }
    }
}

/// The largest number of terms a canonical form may hold (see the guide, "Budgets and limits"), checked as
/// each term is added.
pub(crate) const MAX_TERMS: usize = 200_000;

/// The most pairs of terms one product may multiply: a product whose factors have more
/// (|a|·|b|) is refused before any work, even if its result would be small.
pub(crate) const MAX_PAIRS: usize = 4_000_000;

/// The largest exponent of one atom in a canonical monomial (x^1000), and of a power of a power.
pub(crate) const MAX_DEGREE: i32 = 1_000;

impl Monomial {
    pub(crate) fn one() -> Self {
        Monomial(Vec::new())
    }

    pub(crate) fn atom(a: Atom) -> Self {
        Monomial(vec![(a, 1)])
    }

    /// The product of two monomials as a polynomial (a sine squared becomes 1 − c²); `Err`
    /// with the exponent when one passes [`MAX_DEGREE`].
    fn mul(&self, other: &Monomial) -> Result<Vec<(Monomial, i64)>, i64> {
        let mut out: Vec<(Atom, i32)> = Vec::with_capacity(self.0.len() + other.0.len());
        let (mut i, mut j) = (0, 0);
        let mut sin_sq: Vec<AngleVar> = Vec::new();
        while i < self.0.len() || j < other.0.len() {
            let take = match (self.0.get(i), other.0.get(j)) {
                (Some(a), Some(b)) => a.0.cmp(&b.0),
                (Some(_), None) => std::cmp::Ordering::Less,
                (None, _) => std::cmp::Ordering::Greater,
            };
            match take {
                std::cmp::Ordering::Less => {
                    out.push(self.0[i].clone());
                    i += 1;
                }
                std::cmp::Ordering::Greater => {
                    out.push(other.0[j].clone());
                    j += 1;
                }
                std::cmp::Ordering::Equal => {
                    let e = i64::from(self.0[i].1) + i64::from(other.0[j].1);
                    if e.abs() > i64::from(MAX_DEGREE) {
                        return Err(e);
                    }
                    let e = e as i32;
                    match &self.0[i].0 {
                        Atom::Sin(v) => sin_sq.push(v.clone()), // s·s = 1 − c²
                        a => {
                            if e != 0 {
                                out.push((a.clone(), e));
                            }
                        }
                    }
                    i += 1;
                    j += 1;
                }
            }
        }
        let mut terms = vec![(Monomial(out), 1i64)];
        for v in sin_sq {
            let mut next = Vec::with_capacity(terms.len() * 2);
            for (m, k) in terms {
                next.push((m.clone(), k));
                let c2 = Monomial(vec![(Atom::Cos(v.clone()), 2)]);
                for (p, k2) in m.mul(&c2)? {
                    next.push((p, -k * k2));
                }
            }
            terms = next;
        }
        Ok(terms)
    }

    pub(crate) fn degree_of(&self, a: &Atom) -> i32 {
        self.0.iter().find(|(b, _)| b == a).map_or(0, |(_, e)| *e)
    }
}

impl Poly {
    pub(crate) fn zero() -> Self {
        Poly::default()
    }

    pub(crate) fn constant(n: Number) -> Self {
        let mut p = Poly::zero();
        if !n.is_zero() {
            p.terms.insert(Monomial::one(), n);
        }
        p
    }

    pub(crate) fn int(n: i64) -> Self {
        Poly::constant(Number::from_int(n))
    }

    pub(crate) fn atom(a: Atom) -> Self {
        let mut p = Poly::zero();
        p.terms.insert(Monomial::atom(a), Number::one());
        p
    }

    pub(crate) fn param(s: Symbol) -> Self {
        Poly::atom(Atom::Param(s))
    }

    /// 1/s for a parameter s.
    pub(crate) fn param_inverse(s: Symbol) -> Self {
        let mut p = Poly::zero();
        p.terms
            .insert(Monomial(vec![(Atom::Param(s), -1)]), Number::one());
        p
    }

    pub(crate) fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    pub(crate) fn len(&self) -> usize {
        self.terms.len()
    }

    /// Terms in canonical order.
    pub(crate) fn terms(&self) -> impl Iterator<Item = (&Monomial, &Number)> {
        let mut v: Vec<(&Monomial, &Number)> = self.terms.iter().collect();
        v.sort_unstable_by(|a, b| a.0.cmp(b.0));
        v.into_iter()
    }

    /// The value if the polynomial is a constant.
    pub(crate) fn as_constant(&self) -> Option<Number> {
        match self.terms.len() {
            0 => Some(Number::zero()),
            1 => {
                let (m, c) = self.terms.iter().next()?;
                m.0.is_empty().then(|| c.clone())
            }
            _ => None,
        }
    }

    pub(crate) fn from_terms(terms: impl IntoIterator<Item = (Monomial, Number)>) -> Self {
        let mut acc: FxHashMap<Monomial, Number> = FxHashMap::default();
        for (m, c) in terms {
            add_into(&mut acc, m, c);
        }
        Poly::from_acc(acc)
    }

    fn from_acc(mut acc: FxHashMap<Monomial, Number>) -> Self {
        acc.retain(|_, c| !c.is_zero());
        Poly { terms: acc }
    }

    pub(crate) fn add(&self, o: &Poly) -> Poly {
        let mut out = self.clone();
        out.add_assign(o, false);
        out
    }

    /// self += o (or −= o), in place.
    pub(crate) fn add_assign(&mut self, o: &Poly, negate: bool) {
        for (m, c) in &o.terms {
            match self.terms.get_mut(m) {
                Some(x) => {
                    *x = if negate { &*x - c } else { &*x + c };
                    if x.is_zero() {
                        self.terms.remove(m);
                    }
                }
                None => {
                    self.terms
                        .insert(m.clone(), if negate { -c } else { c.clone() });
                }
            }
        }
    }

    pub(crate) fn neg(&self) -> Poly {
        Poly {
            terms: self.terms.iter().map(|(m, c)| (m.clone(), -c)).collect(),
        }
    }

    pub(crate) fn sub(&self, o: &Poly) -> Poly {
        let mut out = self.clone();
        out.add_assign(o, true);
        out
    }

    pub(crate) fn scale(&self, k: &Number) -> Poly {
        if k.is_zero() {
            return Poly::zero();
        }
        Poly {
            terms: self.terms.iter().map(|(m, c)| (m.clone(), c * k)).collect(),
        }
    }

    /// The product, refused before any work when the factors have more than [`MAX_PAIRS`]
    /// pairs of terms or the pairs do not fit in the file's budget, and as soon as the result
    /// holds more than [`MAX_TERMS`] terms, an exponent passes [`MAX_DEGREE`] or a coefficient
    /// passes a limit of the exact numbers.
    pub(crate) fn mul(&self, o: &Poly) -> Result<Poly, TooLarge> {
        let bound = self.terms.len().saturating_mul(o.terms.len());
        if bound > MAX_PAIRS {
            return Err(TooLarge {
                terms: bound,
                limit: Limit::Pairs,
            });
        }
        budget::charge(bound as u64).map_err(TooLarge::budget)?;
        let mut acc: FxHashMap<Monomial, Number> = FxHashMap::default();
        acc.reserve(bound.min(MAX_TERMS));
        for (ma, ca) in &self.terms {
            for (mb, cb) in &o.terms {
                let c = ca * cb;
                if let Err(why) = c.check() {
                    return Err(TooLarge::number(why));
                }
                let product = ma.mul(mb).map_err(|e| TooLarge {
                    terms: e.unsigned_abs() as usize,
                    limit: Limit::Degree,
                })?;
                for (m, k) in product {
                    let ck = if k == 1 {
                        c.clone()
                    } else {
                        &c * &Number::from_int(k)
                    };
                    let (m, ck) = reduce_half(m, ck);
                    add_into(&mut acc, m, ck);
                }
                if acc.len() > MAX_TERMS {
                    return Err(TooLarge::terms(acc.len()));
                }
            }
        }
        let p = Poly::from_acc(acc);
        p.check_numbers()?;
        Ok(p)
    }

    /// `Err` when a coefficient is out of range (a sum of coefficients can pass [`MAX_BITS`]).
    ///
    /// [`MAX_BITS`]: crate::algebra::number::MAX_BITS
    pub(crate) fn check_numbers(&self) -> Result<(), TooLarge> {
        for c in self.terms.values() {
            c.check().map_err(TooLarge::number)?;
        }
        Ok(())
    }

    /// Checks the term budget after sums: `Err` when more than [`MAX_TERMS`] terms.
    pub(crate) fn within_budget(self) -> Result<Poly, TooLarge> {
        if self.terms.len() > MAX_TERMS {
            return Err(TooLarge::terms(self.terms.len()));
        }
        self.check_numbers()?;
        Ok(self)
    }

    /// self^n, refused before any work when the multinomial bound C(t + n − 1, n) on the
    /// number of terms exceeds [`MAX_TERMS`] (t: the number of terms of self).
    pub(crate) fn pow(&self, n: u32) -> Result<Poly, TooLarge> {
        // The highest exponent of an atom grows n-fold: refuse before the work.
        let top = self
            .terms
            .keys()
            .flat_map(|m| m.0.iter().map(|(_, e)| i64::from(*e).abs()))
            .max()
            .unwrap_or(0);
        if top.saturating_mul(i64::from(n)) > i64::from(MAX_DEGREE) {
            return Err(TooLarge {
                terms: usize::try_from(top.saturating_mul(i64::from(n))).unwrap_or(usize::MAX),
                limit: Limit::Degree,
            });
        }
        let t = self.terms.len() as u128;
        if t > 1 && n > 1 {
            // C(t + n − 1, n), built up factor by factor and stopped once past the limit; the
            // product by self at each step multiplies t pairs a term of the power so far.
            let mut bound: u128 = 1;
            let mut pairs: u128 = 0;
            for i in 1..=n as u128 {
                pairs = pairs.saturating_add(bound.saturating_mul(t));
                bound = bound.saturating_mul(t + i - 1) / i;
                if bound > MAX_TERMS as u128 {
                    return Err(TooLarge::terms(MAX_TERMS + 1));
                }
            }
            budget::fits(u64::try_from(pairs).unwrap_or(u64::MAX)).map_err(TooLarge::budget)?;
        }
        let mut out = Poly::int(1);
        for _ in 0..n {
            out = out.mul(self)?;
        }
        Ok(out)
    }

    /// cos of an angle form, expanded into single angle variables.
    pub(crate) fn cos(f: &AngleForm) -> Result<Poly, TooLarge> {
        Ok(trig_pair(f)?.0)
    }

    /// sin of an angle form, expanded into single angle variables.
    pub(crate) fn sin(f: &AngleForm) -> Result<Poly, TooLarge> {
        Ok(trig_pair(f)?.1)
    }

    /// The numeric value for given symbol values.
    pub fn eval(&self, value: &dyn Fn(&Symbol) -> f64) -> f64 {
        let mut total = 0.0;
        for (m, c) in &self.terms {
            let mut t = c.to_f64();
            for (a, e) in &m.0 {
                let v = match a {
                    Atom::Param(s) => value(s),
                    Atom::Cos(v) => v.form().eval(value).cos(),
                    Atom::Sin(v) => v.form().eval(value).sin(),
                };
                t *= v.powi(*e);
            }
            total += t;
        }
        total
    }
}

fn add_into(acc: &mut FxHashMap<Monomial, Number>, m: Monomial, c: Number) {
    match acc.get_mut(&m) {
        Some(x) => *x = &*x + &c,
        None => {
            acc.insert(m, c);
        }
    }
}

/// The cached expansions of cos f and sin f, and the terms they hold.
type TrigCache = (FxHashMap<AngleForm, (Poly, Poly)>, usize);

thread_local! {
    /// The expansions of cos f and sin f already made, for forms of three parts or more (a
    /// product of matrices, a check and a read-back expand the same cos 17θ thousands of
    /// times); emptied when it holds more than [`CACHED_TERMS`] terms.
    static TRIG: std::cell::RefCell<TrigCache> =
        std::cell::RefCell::new((FxHashMap::default(), 0));
}

/// The most terms the cache of expansions holds.
const CACHED_TERMS: usize = 200_000;

/// (cos f, sin f) expanded by the addition formulas, one term of the form at a time (from the
/// cache for forms of three parts or more).
fn trig_pair(f: &AngleForm) -> Result<(Poly, Poly), TooLarge> {
    let parts: u64 = f
        .terms()
        .iter()
        .map(|(_, n)| n.unsigned_abs())
        .chain(f.consts().iter().map(|(_, n)| n.unsigned_abs()))
        .fold(0u64, u64::saturating_add);
    if parts < 3 {
        return expand_trig_pair(f);
    }
    if let Some(hit) = TRIG.with(|c| c.borrow().0.get(f).cloned()) {
        return Ok(hit);
    }
    let pair = expand_trig_pair(f)?;
    TRIG.with(|c| {
        let mut c = c.borrow_mut();
        let size = pair.0.len() + pair.1.len();
        if c.1 + size > CACHED_TERMS {
            c.0.clear();
            c.1 = 0;
        }
        if size <= CACHED_TERMS {
            c.1 += size;
            c.0.insert(f.clone(), pair.clone());
        }
    });
    Ok(pair)
}

/// (cos f, sin f) expanded by the addition formulas, one term of the form at a time.
fn expand_trig_pair(f: &AngleForm) -> Result<(Poly, Poly), TooLarge> {
    // cos of a form with Σ|n_i| = m (symbols and constant atoms) expands to at most 2^(m−1)
    // terms: refuse before expanding.
    let m: u64 = f
        .terms()
        .iter()
        .map(|(_, n)| n.unsigned_abs())
        .chain(f.consts().iter().map(|(_, n)| n.unsigned_abs()))
        .fold(0u64, u64::saturating_add);
    if m > 40 || (1u64 << m.saturating_sub(1)) > MAX_TERMS as u64 {
        return Err(TooLarge::terms(if m > 62 {
            usize::MAX
        } else {
            1usize << m.saturating_sub(1)
        }));
    }
    let (mut c, mut s) = constant_trig(f);
    let vars = f.consts().iter().map(|(k, n)| (k.var(), *n)).chain(
        f.terms()
            .iter()
            .map(|(x, n)| (AngleVar::Sym(x.clone()), *n)),
    );
    for (var, n) in vars {
        let (cv, sv) = multiple_angle(&var, n)?;
        (c, s) = add_angle(&c, &s, &cv, &sv)?;
    }
    Ok((c, s))
}

/// cos(a + b), sin(a + b) from the cosines and sines of a and b.
fn add_angle(ca: &Poly, sa: &Poly, cb: &Poly, sb: &Poly) -> Result<(Poly, Poly), TooLarge> {
    let mut nc = ca.mul(cb)?;
    nc.add_assign(&sa.mul(sb)?, true);
    let mut ns = sa.mul(cb)?;
    ns.add_assign(&ca.mul(sb)?, false);
    Ok((nc, ns))
}

/// cos and sin of the exact part of a form (a multiple of 7.5°): numbers for multiples of
/// 15°, a number times the atom cos 7.5° for the odd multiples of 7.5°.
fn constant_trig(f: &AngleForm) -> (Poly, Poly) {
    let m = f.half_steps();
    let (ec, es) = exact_fifteens(m.div_euclid(2));
    if m % 2 == 0 {
        return (Poly::constant(ec), Poly::constant(es));
    }
    add_constant_atom(ec, es)
}

/// (cos, sin) of (a + 7.5°) for an exact a: cos(a + h) = (cos a − t·sin a)·c_h and
/// sin(a + h) = (sin a + t·cos a)·c_h, with t = tan 7.5° and c_h = cos 7.5° the atom.
fn add_constant_atom(ca: Number, sa: Number) -> (Poly, Poly) {
    let t = tan_half();
    let ch = Poly::atom(Atom::Cos(AngleVar::Half));
    (
        ch.scale(&(&ca - &(&t * &sa))),
        ch.scale(&(&sa + &(&t * &ca))),
    )
}

/// tan 7.5° = √6 − √3 + √2 − 2, exactly.
pub(crate) fn tan_half() -> Number {
    let r = |n: i64| Number::sqrt_of(&BigRational::from_integer(n.into())).expect("small");
    &(&(&r(6) - &r(3)) + &r(2)) - &Number::from_int(2)
}

/// cos² 7.5° = (1 + cos 15°)/2, exactly: the reduction that keeps {1, cos 7.5°} a basis.
pub(crate) fn cos_half_squared() -> Number {
    let (c15, _) = exact_fifteens(1);
    &(&Number::one() + &c15) * &Number::ratio(1, 2)
}

/// A monomial with cos² 7.5° replaced by its value (see [`cos_half_squared`]).
fn reduce_half(m: Monomial, c: Number) -> (Monomial, Number) {
    let Some(i) =
        m.0.iter()
            .position(|(a, _)| *a == Atom::Cos(AngleVar::Half))
    else {
        return (m, c);
    };
    let e = m.0[i].1;
    if e < 2 {
        return (m, c);
    }
    let mut atoms = m.0;
    let sq = cos_half_squared();
    let mut c = c;
    for _ in 0..e / 2 {
        c = &c * &sq;
    }
    if e % 2 == 0 {
        atoms.remove(i);
    } else {
        atoms[i].1 = 1;
    }
    (Monomial(atoms), c)
}

/// cos(n·v), sin(n·v) in powers of cos v and sin v.
fn multiple_angle(v: &AngleVar, n: i64) -> Result<(Poly, Poly), TooLarge> {
    let c1 = Poly::atom(Atom::Cos(v.clone()));
    let s1 = Poly::atom(Atom::Sin(v.clone()));
    let (mut c, mut s) = (Poly::int(1), Poly::zero());
    for _ in 0..n.unsigned_abs() {
        (c, s) = add_angle(&c, &s, &c1, &s1)?;
    }
    if n < 0 {
        s = s.neg();
    }
    Ok((c, s))
}

/// (cos, sin) of k·15° exactly.
pub(crate) fn exact_fifteens(k: i64) -> (Number, Number) {
    let k = k.rem_euclid(24);
    // cos of 0°, 15°, …, 90° as (rational part, √2 part, √3 part, √6 part) / 4
    let quarter = |a: i64, b: i64, c: i64, d: i64| {
        let s2 = Number::sqrt_of(&BigRational::from_integer(2.into())).expect("√2");
        let s3 = Number::sqrt_of(&BigRational::from_integer(3.into())).expect("√3");
        let s6 = Number::sqrt_of(&BigRational::from_integer(6.into())).expect("√6");
        let sum = &(&(&Number::from_int(a) + &(&s2 * &Number::from_int(b)))
            + &(&s3 * &Number::from_int(c)))
            + &(&s6 * &Number::from_int(d));
        &sum * &Number::ratio(1, 4)
    };
    let cos_first = |j: i64| match j {
        0 => quarter(4, 0, 0, 0),
        1 => quarter(0, 1, 0, 1),
        2 => quarter(0, 0, 2, 0),
        3 => quarter(0, 2, 0, 0),
        4 => quarter(2, 0, 0, 0),
        5 => quarter(0, -1, 0, 1),
        _ => Number::zero(),
    };
    // cos(k·15°) by quadrant symmetry; sin x = cos(90° − x).
    let cos_k = |k: i64| {
        let k = k.rem_euclid(24);
        match k {
            0..=6 => cos_first(k),
            7..=12 => -&cos_first(12 - k),
            13..=18 => -&cos_first(k - 12),
            _ => cos_first(24 - k),
        }
    };
    (cos_k(k), cos_k(6 - k))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(s: &str) -> Poly {
        Poly::param(Symbol::new(s))
    }
    fn form(names: &[(&str, i64)]) -> AngleForm {
        let mut f = AngleForm::zero();
        for (n, k) in names {
            f = f
                .add_scaled(&AngleForm::symbol(Symbol::new(n)), *k)
                .unwrap();
        }
        f
    }

    #[test]
    fn pythagoras_is_canonical() {
        let t = form(&[("t1", 1)]);
        let c = Poly::cos(&t).unwrap();
        let s = Poly::sin(&t).unwrap();
        let one = c.mul(&c).unwrap().add(&s.mul(&s).unwrap());
        assert_eq!(one, Poly::int(1));
    }

    #[test]
    fn two_link_identity() {
        // (L1c1 + L2c12)² + (L1s1 + L2s12)² = L1² + L2² + 2L1L2c2
        let t1 = form(&[("t1", 1)]);
        let t12 = form(&[("t1", 1), ("t2", 1)]);
        let x = p("L1")
            .mul(&Poly::cos(&t1).unwrap())
            .unwrap()
            .add(&p("L2").mul(&Poly::cos(&t12).unwrap()).unwrap());
        let y = p("L1")
            .mul(&Poly::sin(&t1).unwrap())
            .unwrap()
            .add(&p("L2").mul(&Poly::sin(&t12).unwrap()).unwrap());
        let lhs = x.pow(2).unwrap().add(&y.pow(2).unwrap());
        let rhs = p("L1").pow(2).unwrap().add(&p("L2").pow(2).unwrap()).add(
            &p("L1")
                .mul(&p("L2"))
                .unwrap()
                .mul(&Poly::cos(&form(&[("t2", 1)])).unwrap())
                .unwrap()
                .scale(&Number::from_int(2)),
        );
        assert_eq!(lhs, rhs);
    }

    #[test]
    fn exact_angles_table() {
        let cases: &[(i64, &str, &str)] = &[
            (0, "1", "0"),
            (1, "sqrt(2)/4 + sqrt(6)/4", "-sqrt(2)/4 + sqrt(6)/4"),
            (2, "sqrt(3)/2", "1/2"),
            (6, "0", "1"),
            (8, "-1/2", "sqrt(3)/2"),
            (12, "-1", "0"),
            (-2, "sqrt(3)/2", "-1/2"),
            (18, "0", "-1"),
        ];
        for (k, c, s) in cases {
            let (ec, es) = exact_fifteens(*k);
            assert_eq!(
                (ec.to_string().as_str(), es.to_string().as_str()),
                (*c, *s),
                "k = {k}"
            );
            let a = (*k as f64 * 15.0).to_radians();
            assert!((ec.to_f64() - a.cos()).abs() < 1e-15 && (es.to_f64() - a.sin()).abs() < 1e-15);
        }
    }

    #[test]
    fn multiple_and_offset_angles_match_numbers() {
        let f = form(&[("a", 2), ("b", -3)])
            .add_scaled(
                &AngleForm::degrees(BigRational::new(37.into(), 1.into())),
                1,
            )
            .unwrap()
            .add_scaled(&AngleForm::radians(BigRational::new(6.into(), 5.into())), 1)
            .unwrap();
        let val = |s: &Symbol| if s.name() == "a" { 0.3 } else { -1.1 };
        let want = f.eval(&val);
        assert!((Poly::cos(&f).unwrap().eval(&val) - want.cos()).abs() < 1e-12);
        assert!((Poly::sin(&f).unwrap().eval(&val) - want.sin()).abs() < 1e-12);
    }

    fn sum(prefix: &str, n: usize) -> Poly {
        let mut out = Poly::zero();
        for i in 0..n {
            out.add_assign(&p(&format!("{prefix}{i}")), false);
        }
        out
    }

    #[test]
    fn budgets_of_products_and_powers() {
        let x = p("x");
        let cases: Vec<(&str, Result<Poly, TooLarge>, Option<Limit>)> = vec![
            // 2,001 × 2,001 pairs: refused before the work.
            (
                "pairs",
                sum("a", 2001).mul(&sum("b", 2001)),
                Some(Limit::Pairs),
            ),
            // 501 × 400 = 200,400 distinct terms: refused as the budget is passed, not 8× later.
            (
                "terms",
                sum("a", 501).mul(&sum("b", 400)),
                Some(Limit::Terms),
            ),
            ("within", sum("a", 400).mul(&sum("b", 400)), None),
            ("degree", x.pow(32).unwrap().pow(32), Some(Limit::Degree)),
            (
                "degree by products",
                x.pow(600).unwrap().mul(&x.pow(401).unwrap()),
                Some(Limit::Degree),
            ),
            (
                "degree 1000",
                x.pow(600).unwrap().mul(&x.pow(400).unwrap()),
                None,
            ),
            ("multinomial", sum("a", 8).pow(20), Some(Limit::Terms)),
            (
                "bits",
                Poly::constant(Number::from_int(2).pow(10_000))
                    .mul(&Poly::constant(Number::from_int(2).pow(10_000))),
                Some(Limit::Number(OutOfRange::Bits)),
            ),
        ];
        for (name, got, want) in cases {
            match (got, want) {
                (Ok(_), None) => {}
                (Err(e), Some(l)) => {
                    assert_eq!(e.limit, l, "{name}");
                    if l == Limit::Terms {
                        assert!(
                            e.terms <= MAX_TERMS + 1,
                            "{name}: checked late, at {}",
                            e.terms
                        );
                    }
                    assert!(!e.to_string().is_empty());
                }
                (got, want) => panic!("{name}: {:?} for {want:?}", got.map(|p| p.len())),
            }
        }
    }

    #[test]
    fn half_of_fifteen_identities() {
        let h = 7.5f64.to_radians();
        assert!((tan_half().to_f64() - h.tan()).abs() < 1e-15);
        assert!((cos_half_squared().to_f64() - h.cos().powi(2)).abs() < 1e-15);
        // Identities that hold only with the reductions c_h² = (1 + cos 15°)/2, s_h = t·c_h:
        // (left, right) are equal, so their canonical forms must be identical.
        let e = |src: &str| crate::algebra::lower::value(src).unwrap().expand().unwrap();
        let cases = [
            ("cos(7.5deg)^2 + sin(7.5deg)^2", "1"),
            ("2*cos(7.5deg)^2 - 1", "cos(15deg)"),
            ("2*sin(7.5deg)*cos(7.5deg)", "sin(15deg)"),
            ("cos(pi/8)", "cos(7.5deg + 15deg)"),
            (
                "cos(t + 22.5deg)*cos(t - 7.5deg) - sin(t + 22.5deg)*sin(t - 7.5deg)",
                "cos(2*t + 15deg)",
            ),
            ("cos(37.5deg)^2", "(1 + cos(75deg))/2"),
            (
                "cos(3*t + 7.5deg)",
                "cos(t)^3*cos(7.5deg)*4 - 3*cos(t)*cos(7.5deg) - sin(3*t)*sin(7.5deg)",
            ),
        ];
        for (l, r) in cases {
            assert_eq!(e(l), e(r), "{l} = {r}");
            let v = |_: &Symbol| 0.7;
            assert!((e(l).eval(&v) - e(r).eval(&v)).abs() < 1e-12, "{l} = {r}");
        }
        // {1, c_h} stays a basis: cos 7.5° is not a number.
        assert!(e("cos(7.5deg)").as_constant().is_none());
    }

    #[test]
    fn constants_expand_by_the_addition_formulas() {
        let e = |src: &str| crate::algebra::lower::value(src).unwrap().expand().unwrap();
        // (left, right) equal by the addition formulas over separate constant atoms.
        let cases = [
            (
                "cos(t1 + 0.1rad)*cos(t2 + 0.2rad) - sin(t1 + 0.1rad)*sin(t2 + 0.2rad)",
                "cos(t1 + t2 + 0.1rad + 0.2rad)",
            ),
            (
                "cos(37deg)*cos(41deg) - sin(37deg)*sin(41deg)",
                "cos(37deg + 41deg)",
            ),
            ("sin(2*(0.1rad))", "2*sin(0.1rad)*cos(0.1rad)"),
            ("cos(t - 37deg + 37deg)", "cos(t)"),
            ("cos(397deg)", "cos(37deg)"),
            ("sin(-37deg)", "-sin(37deg)"),
            (
                "cos(t + 30deg + 37deg)",
                "cos(t + 37deg)*sqrt(3)/2 - sin(t + 37deg)/2",
            ),
        ];
        for (l, r) in cases {
            assert_eq!(e(l), e(r), "{l} = {r}");
        }
        // Distinct constants are independent atoms: 78° is not 37° + 41° to the exact check
        // (a false alarm at worst, never a false proof).
        assert_ne!(e("cos(78deg)"), e("cos(37deg + 41deg)"));
    }

    #[test]
    fn size_budget_refuses() {
        let mut f = AngleForm::zero();
        for i in 0..40 {
            f = f
                .add_scaled(&AngleForm::symbol(Symbol::new(&format!("t{i}"))), 1)
                .unwrap();
        }
        assert!(Poly::cos(&f).is_err());
    }
}
