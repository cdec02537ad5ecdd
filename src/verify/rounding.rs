//! Evaluation with a bound on its error, so that the numeric checks follow the conditioning of
//! what they evaluate instead of a fixed tolerance.
//!
//! An expression is evaluated at the sampled values in double-double arithmetic (about 106
//! bits: cos 17θ written in powers of cos θ, whose terms are 10⁵ times the value, keeps some
//! 90 bits). The parameters are the sampled numbers themselves, exact; every sine and cosine is
//! rounded once, by at most δ = 2u·|value| (one ulp; the angle itself is summed in
//! double-double and corrected to first order). What that rounding can change is bounded to
//! first order by Σ |∂f/∂a|·δ_a over the distinct sines and cosines a, each derivative signed
//! and summed over every place the atom occurs (by one backward pass over the tree), so that
//! terms which cancel in the value cancel in the bound too; a second-order term T·D²·η² (T the
//! value with every sine and cosine taken as 1 and every term positive, D the degree in them,
//! η the largest δ) covers the rest, and the double-double arithmetic carries its own running
//! bound (8u² an operation, relative to the magnitude of its terms). The bound is rigorous for
//! sums, products and whole powers of the leaves; a negative power of a sum that holds sines
//! or cosines has no bound here (`bound` is infinite) and the callers fall back to the fixed
//! tolerance.
//!
//! Where little cancels, the plain f64 evaluation with its classical running bound is enough
//! and is kept; where the double-double arithmetic's own bound would be too large (magnitudes
//! beyond 10¹⁶ times the value), [`eval_bounded`] evaluates again exactly at the same rounded
//! leaves, which leaves only the first- and second-order terms.

use num_rational::BigRational;
use rustc_hash::FxHashMap;

use crate::algebra::angle::{AngleForm, Constant};
use crate::algebra::expr::Expr;
use crate::algebra::number::Number;
use crate::algebra::symbol::Symbol;

/// The unit roundoff of f64.
pub(super) const U: f64 = f64::EPSILON / 2.0;

/// A bound on the rounding error of an angle evaluated in f64: a few units of roundoff of the
/// sum of the magnitudes of its parts, per part.
pub(super) fn angle_error(f: &AngleForm, value: &dyn Fn(&Symbol) -> f64) -> f64 {
    let c = f.constant_part().eval(&|_| 0.0);
    let mut mag = c.abs();
    let mut error = if f.is_constant_free() {
        0.0
    } else {
        2.0 * U * mag
    };
    for (s, n) in f.terms() {
        let x = (*n as f64 * value(s)).abs();
        mag += x;
        if *n != 1 && *n != -1 {
            error += U * x;
        }
    }
    // One rounding per addition after the first part.
    let parts = f.terms().len() + usize::from(!f.is_constant_free());
    error + parts.saturating_sub(1) as f64 * U * mag
}

/// A value computed in floating point and a bound on its distance from the exact value of the
/// expression at the same sampled inputs (infinite when no bound is known).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Bounded {
    pub(crate) value: f64,
    pub(crate) bound: f64,
}

impl Bounded {
    /// A number known exactly.
    pub(crate) fn exact(value: f64) -> Bounded {
        Bounded { value, bound: 0.0 }
    }
}

/// The relative error bound of one double-double operation (Joldes, Muller and Popescu give
/// 3u² for the sum and 7u² for the product; 8u² covers both), and of a reciprocal.
const U_DD: f64 = 8.0 * U * U;
const U_RECIP: f64 = 32.0 * U * U;
/// Added to every bound an operation makes, for results near the underflow range.
const TINY: f64 = 1e-300;

/// A double-double number hi + lo, |lo| ≤ ulp(hi)/2.
#[derive(Clone, Copy, Debug)]
struct Dd {
    hi: f64,
    lo: f64,
}

fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

fn fast_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

/// Dekker's split and product: a·b = p + e exactly (for |a|, |b| below 2^996).
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    const SPLIT: f64 = 134_217_729.0; // 2^27 + 1
    let split = |x: f64| {
        let c = SPLIT * x;
        let hi = c - (c - x);
        (hi, x - hi)
    };
    let p = a * b;
    let ((ah, al), (bh, bl)) = (split(a), split(b));
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

impl Dd {
    const ZERO: Dd = Dd { hi: 0.0, lo: 0.0 };
    const ONE: Dd = Dd { hi: 1.0, lo: 0.0 };
    /// π to double-double precision.
    const PI: Dd = Dd {
        hi: std::f64::consts::PI,
        lo: 1.224_646_799_147_353_2e-16,
    };

    fn of(x: f64) -> Dd {
        Dd { hi: x, lo: 0.0 }
    }

    fn add(self, o: Dd) -> Dd {
        let (sh, sl) = two_sum(self.hi, o.hi);
        let (th, tl) = two_sum(self.lo, o.lo);
        let (vh, vl) = fast_two_sum(sh, sl + th);
        let (hi, lo) = fast_two_sum(vh, tl + vl);
        Dd { hi, lo }
    }

    fn mul(self, o: Dd) -> Dd {
        let (ch, cl) = two_prod(self.hi, o.hi);
        let cl = cl + (self.hi * o.lo + self.lo * o.hi);
        let (hi, lo) = fast_two_sum(ch, cl);
        Dd { hi, lo }
    }

    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }

    /// 1/x by one Newton step from the f64 reciprocal.
    fn recip(self) -> Dd {
        let y = Dd::of(1.0 / self.hi);
        let r = Dd::ONE.add(self.mul(y).neg());
        y.add(y.mul(r))
    }

    fn powi(self, k: u32) -> (Dd, u32) {
        let (mut out, mut base, mut k, mut ops) = (Dd::ONE, self, k, 0);
        while k > 0 {
            if k & 1 == 1 {
                out = out.mul(base);
                ops += 1;
            }
            k >>= 1;
            if k > 0 {
                base = base.mul(base);
                ops += 1;
            }
        }
        (out, ops)
    }

    fn to_f64(self) -> f64 {
        self.hi + self.lo
    }

    /// The exact value of hi + lo.
    fn exactly(self) -> Option<Number> {
        let hi = BigRational::from_float(self.hi)?;
        let lo = BigRational::from_float(self.lo)?;
        Some(Number::rational(hi + lo))
    }
}

/// A rational to double-double: its rounding and the rounding of the remainder.
fn rational_dd(q: &BigRational) -> Dd {
    use num_traits::ToPrimitive;
    let hi = q.to_f64().unwrap_or(f64::NAN);
    let lo = BigRational::from_float(hi)
        .and_then(|h| (q - h).to_f64())
        .unwrap_or(0.0);
    let (hi, lo) = fast_two_sum(hi, lo);
    Dd { hi, lo }
}

/// An exact number Σ q_k √k to double-double, with a bound on the error (relative 16u² of the
/// sum of its parts' sizes).
fn number_dd(n: &Number) -> (Dd, f64) {
    if n.is_out_of_range() {
        return (Dd::of(f64::NAN), 0.0);
    }
    let mut sum = Dd::ZERO;
    let mut size = 0.0;
    for (k, q) in n.terms() {
        let mut part = rational_dd(q);
        if *k != 1 {
            // √k: the f64 root and one correction, (k − s²)/2s, with s² exact.
            let kf = *k as f64;
            let s = kf.sqrt();
            let (p, e) = two_prod(s, s);
            let (hi, lo) = fast_two_sum(s, ((kf - p) - e) / (2.0 * s));
            part = part.mul(Dd { hi, lo });
        }
        size += part.hi.abs();
        sum = sum.add(part);
    }
    (sum, 16.0 * U * U * size + TINY)
}

/// An angle at sampled values in double-double: its exact part reduced to [0°, 360°), each
/// constant and each multiple of a sampled value; with a bound on the error.
fn angle_dd(f: &AngleForm, value: &dyn Fn(&Symbol) -> f64) -> (Dd, f64) {
    let mut parts: Vec<Dd> = Vec::new();
    let steps = f.half_steps();
    if steps != 0 {
        // k·7.5° = k·π/24.
        parts.push(Dd::PI.mul(Dd::of(steps as f64)).mul(Dd::of(24.0).recip()));
    }
    for (c, n) in f.consts() {
        let radians = match c {
            Constant::Deg(d) => {
                rational_dd(&(d / BigRational::from_integer(180.into()))).mul(Dd::PI)
            }
            Constant::Rad(r) => rational_dd(r),
        };
        parts.push(radians.mul(Dd::of(*n as f64)));
    }
    for (s, n) in f.terms() {
        let (p, e) = two_prod(*n as f64, value(s));
        parts.push(Dd { hi: p, lo: e });
    }
    let size: f64 = parts.iter().map(|p| p.hi.abs()).sum();
    let sum = parts.into_iter().fold(Dd::ZERO, Dd::add);
    (sum, 64.0 * U * U * size + TINY)
}

/// cos or sin of an angle in double-double: the f64 function of hi, corrected by lo to first
/// order; with the bound δ on its error (one ulp of the libm value, the angle's error, the
/// second-order remainder of the correction).
fn trig_dd(f: &AngleForm, sine: bool, value: &dyn Fn(&Symbol) -> f64) -> (Dd, f64) {
    let (a, angle_error) = angle_dd(f, value);
    let (s, c) = a.hi.sin_cos();
    // cos(h + l) ≈ cos h − l·sin h, sin(h + l) ≈ sin h + l·cos h.
    let (v, slope) = if sine { (s, c) } else { (c, -s) };
    let (hi, lo) = two_sum(v, slope * a.lo);
    let delta = 2.0 * U * v.abs() + angle_error + a.lo * a.lo + U * (a.lo * slope).abs() + TINY;
    (Dd { hi, lo }, delta)
}

/// A node of the evaluated tree.
struct Node {
    value: Dd,
    /// The value with every term positive (the scale of the arithmetic's rounding).
    magnitude: f64,
    /// The value with every sine and cosine taken as 1 and every term positive, and the degree
    /// in the sines and cosines (for the second-order term); infinite where unbounded.
    trig_free: f64,
    degree: f64,
    /// The double-double arithmetic's running error bound.
    arith: f64,
    op: Op,
}

enum Op {
    /// A number or a parameter: exact, or rounded to double-double (in `arith`).
    Exact,
    /// A sine or cosine: the index of its distinct atom.
    Atom(usize),
    Add(Vec<usize>),
    Mul(Vec<usize>),
    Pow(usize, i32),
}

/// The distinct sines and cosines of an expression: each rounding and its derivative.
struct Atom {
    value: Dd,
    delta: f64,
    /// ∂f/∂a summed over the places it occurs (signed), and the sum of their sizes.
    slope: f64,
    size: f64,
    places: usize,
}

struct Tape<'a> {
    nodes: Vec<Node>,
    atoms: Vec<Atom>,
    ids: FxHashMap<(&'a AngleForm, bool), usize>,
    depth: usize,
}

impl<'a> Tape<'a> {
    fn push(&mut self, e: &'a Expr, value: &dyn Fn(&Symbol) -> f64, depth: usize) -> usize {
        self.depth = self.depth.max(depth);
        let node = match e {
            Expr::Num(n) => {
                let (v, err) = number_dd(n);
                let a = v.hi.abs();
                leaf(v, a, a, 0.0, err, Op::Exact)
            }
            Expr::Param(s) => {
                let x = value(s);
                leaf(Dd::of(x), x.abs(), x.abs(), 0.0, 0.0, Op::Exact)
            }
            Expr::Cos(f) | Expr::Sin(f) => {
                let sine = matches!(e, Expr::Sin(_));
                let id = match self.ids.get(&(f, sine)) {
                    Some(&id) => id,
                    None => {
                        let (v, delta) = trig_dd(f, sine, value);
                        self.atoms.push(Atom {
                            value: v,
                            delta,
                            slope: 0.0,
                            size: 0.0,
                            places: 0,
                        });
                        self.ids.insert((f, sine), self.atoms.len() - 1);
                        self.atoms.len() - 1
                    }
                };
                self.atoms[id].places += 1;
                let v = self.atoms[id].value;
                leaf(v, v.hi.abs(), 1.0, 1.0, 0.0, Op::Atom(id))
            }
            Expr::Add(ts) => {
                let kids: Vec<usize> = ts.iter().map(|t| self.push(t, value, depth + 1)).collect();
                let (mut v, mut m, mut t, mut d, mut err) = (Dd::ZERO, 0.0, 0.0, 0.0f64, 0.0);
                for &k in &kids {
                    let n = &self.nodes[k];
                    v = v.add(n.value);
                    m += n.magnitude;
                    t += n.trig_free;
                    d = d.max(n.degree);
                    err += n.arith + U_DD * m;
                }
                leaf(v, m, t, d, err + TINY, Op::Add(kids))
            }
            Expr::Mul(fs) => {
                let kids: Vec<usize> = fs.iter().map(|f| self.push(f, value, depth + 1)).collect();
                let (mut v, mut m, mut t, mut d, mut err) = (Dd::ONE, 1.0, 1.0, 0.0, 0.0);
                for &k in &kids {
                    let n = &self.nodes[k];
                    v = v.mul(n.value);
                    err = m * n.arith + err * n.magnitude + err * n.arith;
                    m *= n.magnitude;
                    err += U_DD * m + TINY;
                    t *= n.trig_free;
                    d += n.degree;
                }
                leaf(v, m, t, d, err, Op::Mul(kids))
            }
            Expr::Pow(b, k) => {
                let kid = self.push(b, value, depth + 1);
                let n = &self.nodes[kid];
                let kk = k.unsigned_abs();
                let base = if *k < 0 { n.value.recip() } else { n.value };
                let (v, ops) = base.powi(kk);
                let (m, t, d, err) = if *k >= 0 {
                    let m = n.magnitude.powi(*k);
                    let err = f64::from(kk) * n.magnitude.powi(*k - 1) * n.arith
                        + f64::from(ops) * U_DD * m;
                    (m, n.trig_free.powi(*k), f64::from(kk) * n.degree, err)
                } else {
                    // 1/b^k: relative errors add; the magnitude is the value's.
                    let b = n.value.hi.abs();
                    let rel = n.arith / b + U_RECIP;
                    let m = v.hi.abs();
                    let (t, d) = if n.degree == 0.0 {
                        (m, 0.0)
                    } else {
                        (f64::INFINITY, f64::INFINITY)
                    };
                    (m, t, d, f64::from(kk) * rel * m + f64::from(ops) * U_DD * m)
                };
                leaf(v, m, t, d, err + TINY, Op::Pow(kid, *k))
            }
        };
        self.nodes.push(node);
        self.nodes.len() - 1
    }

    /// The backward pass: ∂f/∂(each node), accumulated into the atoms.
    fn slopes(&mut self, root: usize) {
        let mut adj = vec![0.0f64; self.nodes.len()];
        adj[root] = 1.0;
        for i in (0..self.nodes.len()).rev() {
            let a = adj[i];
            if a == 0.0 {
                continue;
            }
            match &self.nodes[i].op {
                Op::Exact => {}
                Op::Atom(id) => {
                    let atom = &mut self.atoms[*id];
                    atom.slope += a;
                    atom.size += a.abs();
                }
                Op::Add(kids) => {
                    for &k in kids {
                        adj[k] += a;
                    }
                }
                Op::Mul(kids) => {
                    // ∂/∂f_j = Π_{i≠j} f_i, from prefix and suffix products.
                    let vals: Vec<f64> = kids.iter().map(|&k| self.nodes[k].value.hi).collect();
                    let mut suffix = vec![1.0; vals.len() + 1];
                    for j in (0..vals.len()).rev() {
                        suffix[j] = suffix[j + 1] * vals[j];
                    }
                    let mut prefix = 1.0;
                    for (j, &k) in kids.iter().enumerate() {
                        adj[k] += a * prefix * suffix[j + 1];
                        prefix *= vals[j];
                    }
                }
                Op::Pow(kid, k) => {
                    let b = self.nodes[*kid].value.hi;
                    adj[*kid] += a * f64::from(*k) * b.powi(*k - 1);
                }
            }
        }
    }
}

fn leaf(value: Dd, magnitude: f64, trig_free: f64, degree: f64, arith: f64, op: Op) -> Node {
    Node {
        value,
        magnitude,
        trig_free,
        degree,
        arith,
        op,
    }
}

/// The plain f64 evaluation of [`Expr::eval`] with its classical running error bound (each
/// leaf's rounding, each operation's u times the magnitude of its result, propagated to first
/// order with the magnitudes) and the magnitude of the value, every term taken positive.
fn plain(e: &Expr, value: &dyn Fn(&Symbol) -> f64) -> (f64, f64, f64) {
    match e {
        Expr::Num(n) => {
            let v = n.to_f64();
            (v, v.abs(), 4.0 * U * v.abs() * n.terms().len() as f64)
        }
        Expr::Param(s) => {
            let v = value(s);
            (v, v.abs(), 0.0)
        }
        Expr::Cos(f) | Expr::Sin(f) => {
            let v = e.eval(value);
            let angle = angle_error(f, value);
            (v, v.abs(), angle + 2.0 * U * v.abs() + TINY)
        }
        Expr::Pow(b, k) => {
            let (x, m, err) = plain(b, value);
            let v = x.powi(*k);
            let kk = f64::from(k.unsigned_abs());
            // Repeated squaring: at most 2·log₂k + 2 roundings of the result's size.
            let ops = 2.0 * kk.log2().ceil().max(1.0) + 2.0;
            if *k >= 0 {
                // d(bᵏ) = k·bᵏ⁻¹·db, with |b| at most its magnitude.
                let first = if *k == 0 {
                    0.0
                } else {
                    kk * m.powi(*k - 1) * err
                };
                let m = m.powi(*k);
                (v, m, first + ops * U * m)
            } else {
                // Relative errors add; a base near its own error has no bound.
                let rel = if err < 0.5 * x.abs() {
                    err / x.abs()
                } else {
                    f64::INFINITY
                };
                (v, v.abs(), (kk * rel + ops * U) * v.abs())
            }
        }
        Expr::Mul(fs) => fs.iter().fold((1.0, 1.0, 0.0), |(v, m, err), f| {
            let (a, ma, ea) = plain(f, value);
            let mm = m * ma;
            (v * a, mm, m * ea + err * ma + err * ea + U * mm + TINY)
        }),
        Expr::Add(ts) => ts.iter().fold((0.0, 0.0, 0.0), |(v, m, err), t| {
            let (a, ma, ea) = plain(t, value);
            (v + a, m + ma, err + ea + U * (m + ma))
        }),
    }
}

/// The value of an expression at sampled values with a bound on its error (see the module's
/// documentation). Where little cancels (the terms add up to at most 16 times the value, or
/// 16), the plain f64 value with its running bound; else double-double, and exact
/// re-evaluation at the same rounded leaves where the double-double arithmetic's own bound
/// would dominate.
pub(crate) fn eval_bounded(e: &Expr, value: &dyn Fn(&Symbol) -> f64) -> Bounded {
    let (v, m, err) = plain(e, value);
    if v.is_finite() && m <= 16.0 * v.abs().max(1.0) && err.is_finite() {
        return Bounded {
            value: v,
            bound: err,
        };
    }
    if m.is_nan() || m >= BEYOND_DD {
        // Terms beyond the range of the double-double arithmetic (its products split at
        // 2^996): the same leaves exactly, without a bound (the fixed tolerance alone); an
        // infinite value is refused by the callers as out of range.
        return beyond(e, value);
    }
    let mut tape = Tape {
        nodes: Vec::new(),
        atoms: Vec::new(),
        ids: FxHashMap::default(),
        depth: 0,
    };
    let root = tape.push(e, value, 1);
    tape.slopes(root);
    let r = &tape.nodes[root];
    // The error of the slopes themselves (each computed in f64 through the tree, summed over
    // the atom's places) is a few units of roundoff of their sizes.
    let depth = tape.depth as f64;
    let mut first = 0.0;
    let mut eta: f64 = 0.0;
    for a in &tape.atoms {
        let slack = 4.0 * (depth + a.places as f64) * U * a.size;
        first += (a.slope.abs() + slack) * a.delta;
        eta = eta.max(a.delta);
    }
    let y = r.degree * eta;
    let second = if y <= 1.0 {
        r.trig_free * y * y
    } else {
        f64::INFINITY
    };
    let leaves = first + second;
    let v = r.value.to_f64();
    if !v.is_finite() || !r.magnitude.is_finite() {
        return beyond(e, value);
    }
    // Rounding the double-double result to f64 costs half an ulp.
    let rounding = U * v.abs();
    if r.arith <= leaves + rounding || r.arith <= 1e-3 * 1e-12 * v.abs() {
        return Bounded {
            value: v,
            bound: leaves + r.arith + rounding,
        };
    }
    // The arithmetic's bound dominates: the same leaves, exactly.
    let exact = exactly(e, value).map_or(f64::NAN, |n| n.to_f64());
    Bounded {
        value: exact,
        bound: leaves + U * exact.abs(),
    }
}

/// The largest magnitude of terms the double-double arithmetic evaluates (Dekker's split
/// overflows beyond 2^996).
const BEYOND_DD: f64 = 1e290;

/// An expression whose terms pass the range of double-double: its value at the same rounded
/// leaves, exactly (infinite beyond f64, NaN where it has none), with no bound.
fn beyond(e: &Expr, value: &dyn Fn(&Symbol) -> f64) -> Bounded {
    Bounded {
        value: exactly(e, value).map_or(f64::NAN, |n| n.to_f64()),
        bound: f64::INFINITY,
    }
}

/// The expression at the same rounded leaves as [`eval_bounded`], in exact arithmetic.
fn exactly(e: &Expr, value: &dyn Fn(&Symbol) -> f64) -> Option<Number> {
    Some(match e {
        Expr::Num(n) => n.clone(),
        Expr::Param(s) => Number::rational(BigRational::from_float(value(s))?),
        Expr::Cos(f) => trig_dd(f, false, value).0.exactly()?,
        Expr::Sin(f) => trig_dd(f, true, value).0.exactly()?,
        Expr::Pow(b, k) => {
            let x = exactly(b, value)?;
            if *k >= 0 {
                x.pow(*k as u32)
            } else {
                x.inverse()?.pow(k.unsigned_abs())
            }
        }
        Expr::Mul(v) => {
            let mut p = Number::one();
            for x in v {
                p = &p * &exactly(x, value)?;
            }
            p
        }
        Expr::Add(v) => {
            let mut t = Number::zero();
            for x in v {
                t = &t + &exactly(x, value)?;
            }
            t
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::value as parse;

    fn at(t: f64) -> impl Fn(&Symbol) -> f64 {
        move |s: &Symbol| match s.name() {
            "L" => 1.25,
            _ => t,
        }
    }

    #[test]
    fn high_multiples_in_powers_of_cos_are_bounded_tightly() {
        // cos 17θ and sin 11θ expanded: terms 10⁵ times the value. The bound must hold the
        // true value and stay near the rounding of cos θ times the derivative (17² at most),
        // not the terms' sizes times u.
        for src in [
            "cos(17*t)",
            "sin(11*t)",
            "L*cos(17*t)^2 + sin(11*t)*cos(6*t)",
        ] {
            let e = parse(src).unwrap();
            let expanded = Expr::from_poly(&e.expand().unwrap());
            for t in [0.3f64, 1.1, -2.9, 3.1, 1e-3] {
                let v = at(t);
                let want = e.eval(&v);
                let b = eval_bounded(&expanded, &v);
                assert!(
                    (b.value - want).abs() <= b.bound + 4.0 * U * 300.0,
                    "{src} at {t}: {} vs {want}, bound {}",
                    b.value,
                    b.bound
                );
                assert!(b.bound < 1e-12, "{src} at {t}: bound {}", b.bound);
            }
        }
    }

    #[test]
    fn two_forms_of_one_function_agree_within_their_bounds() {
        // The same function written two ways (as given, one rounding a leaf, and expanded in
        // powers of cos t and sin t) at 500 sampled angles: the two values may differ by no
        // more than the sum of their bounds, and the bounds stay near the derivative's size
        // times the roundoff (10⁻¹⁰ at most for multiples up to 18).
        let cases = [
            "cos(18*t)",
            "sin(17*t)*L",
            "cos(11*t)*sin(17*t) - L^2*cos(13*t)^2",
            "cos(t + 0.7rad)^5*sin(3*t - 20deg)",
        ];
        let mut rng = crate::verify::Sampler::new(7);
        for src in cases {
            let e = parse(src).unwrap();
            let expanded = Expr::from_poly(&e.expand().unwrap());
            for _ in 0..500 {
                let v = at(rng.uniform(-std::f64::consts::PI, std::f64::consts::PI));
                let (a, b) = (eval_bounded(&e, &v), eval_bounded(&expanded, &v));
                assert!(
                    (a.value - b.value).abs() <= a.bound + b.bound,
                    "{src}: {} and {} differ beyond {} + {}",
                    a.value,
                    b.value,
                    a.bound,
                    b.bound
                );
                assert!(b.bound < 1e-10, "{src}: bound {}", b.bound);
            }
        }
    }

    #[test]
    fn a_bound_holds_the_exact_value() {
        // Against exact evaluation at the same rounded leaves, the double-double value is
        // within its arithmetic bound; the leaves' part bounds what rounding them can change.
        let cases = [
            "cos(t)^32 - sin(t)^32",
            "(L + cos(t))^12 - L^12",
            "1/L^3 + 0.4318*cos(t + 0.3rad) - sqrt(2)/2*sin(t - 45deg)",
            "cos(t + 100000rad)",
        ];
        for src in cases {
            let e = parse(src).unwrap();
            for t in [0.7f64, -1.9, 2.5] {
                let v = at(t);
                let b = eval_bounded(&e, &v);
                let exact = exactly(&e, &v).unwrap().to_f64();
                assert!(b.bound.is_finite(), "{src}");
                assert!((b.value - exact).abs() <= b.bound, "{src} at {t}");
                assert!(
                    (b.value - e.eval(&v)).abs() <= b.bound + 1e-9,
                    "{src} at {t}"
                );
            }
        }
    }

    #[test]
    fn little_cancellation_stays_in_f64_within_its_bound() {
        // The plain value is kept, to the bit, and the double-double value is within its
        // running bound.
        for src in [
            "L*cos(t) + 0.4318*sin(t + 0.3rad)",
            "(L + 2)^3*cos(2*t)",
            "1/L^2 + sin(t)",
        ] {
            let e = parse(src).unwrap();
            for t in [0.4f64, -2.2, 3.0] {
                let v = at(t);
                let b = eval_bounded(&e, &v);
                assert_eq!(b.value, e.eval(&v), "{src}");
                let exact = exactly(&e, &v).unwrap().to_f64();
                assert!((b.value - exact).abs() <= b.bound, "{src} at {t}");
                assert!(
                    b.bound < 1e-14 * b.value.abs().max(1.0),
                    "{src}: {}",
                    b.bound
                );
            }
        }
    }

    #[test]
    fn double_double_arithmetic() {
        let third = Dd::ONE.mul(Dd::of(3.0).recip());
        let back = third.mul(Dd::of(3.0)).add(Dd::ONE.neg());
        assert!(back.to_f64().abs() < 1e-30);
        let (r2, _) = number_dd(&Number::sqrt_of(&BigRational::from_integer(2.into())).unwrap());
        let sq = r2.mul(r2).add(Dd::of(-2.0));
        assert!(sq.to_f64().abs() < 1e-30, "{}", sq.to_f64());
        let (p, e) = two_prod(0.1, 0.3);
        assert_eq!(
            BigRational::from_float(p).unwrap() + BigRational::from_float(e).unwrap(),
            BigRational::from_float(0.1).unwrap() * BigRational::from_float(0.3).unwrap()
        );
    }
}
