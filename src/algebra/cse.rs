//! Named shared subexpressions: the compact closed form of a matrix written with names for the
//! sums and products it repeats, as Craig writes the PUMA 560 (eq. 3.14): r₁₁ = c₁X + s₁Y,
//! r₂₁ = s₁X − c₁Y with X and Y defined once beside the matrix.
//!
//! A subtree is matched up to the order of its terms and factors and up to its sign (−X is a use
//! of X). Names are chosen greedily: each round takes the sum or product whose naming lowers the
//! total operation count the most (the entries, plus each definition counted once, by SymPy's
//! `count_ops` as `compact::cost` models it), until no naming lowers it; a name that ends up
//! used once is written back in full. Sines and cosines are never named: the legend already
//! abbreviates them (c₁, C₂₃).
//!
//! Definitions are numbered in the order a reader meets them (row by row, each definition after
//! the ones it uses), so a definition uses only earlier names. The names are one letter and a
//! number (`u1`, `u2`, … printed u₁, u₂), the letter the first of u, v, w, q, z that no symbol of
//! the problem uses with a number after it.
//!
//! This module only rewrites; [`crate::verify`] proves every entry with the definitions
//! substituted back equal to the entry without names (`verify::share_proven`).

use std::collections::BTreeMap;

use crate::algebra::compact::cost;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::symbol::Symbol;

/// A matrix written with named shared subexpressions.
#[derive(Clone, Debug, PartialEq)]
pub struct Shared {
    /// Each name and its value, which may use earlier names only.
    pub definitions: Vec<(Symbol, Expr)>,
    /// The matrix, its entries using the names.
    pub transform: Matrix<Expr>,
}

impl Shared {
    /// The form without names: the matrix itself.
    pub(crate) fn plain(m: &Matrix<Expr>) -> Shared {
        Shared {
            definitions: Vec::new(),
            transform: m.clone(),
        }
    }

    /// Each definition's value with every earlier name replaced by its value, in full.
    pub fn full_definitions(&self) -> Vec<(Symbol, Expr)> {
        let mut full: Vec<(Symbol, Expr)> = Vec::new();
        for (name, value) in &self.definitions {
            let v = substitute(value, &full);
            full.push((name.clone(), v));
        }
        full
    }

    /// The matrix with every name replaced by its value, in full.
    pub fn expanded(&self) -> Matrix<Expr> {
        let full = self.full_definitions();
        self.transform.map(|e| substitute(e, &full))
    }
}

/// `e` with each named symbol replaced by its value (values are not substituted again).
pub(crate) fn substitute(e: &Expr, names: &[(Symbol, Expr)]) -> Expr {
    if names.is_empty() {
        return e.clone();
    }
    match e {
        Expr::Param(s) => names
            .iter()
            .find(|(n, _)| n == s)
            .map_or_else(|| e.clone(), |(_, v)| v.clone()),
        Expr::Num(_) | Expr::Cos(_) | Expr::Sin(_) => e.clone(),
        Expr::Pow(b, k) => Expr::Pow(Box::new(substitute(b, names)), *k),
        Expr::Mul(fs) => Expr::mul(fs.iter().map(|f| substitute(f, names)).collect()),
        Expr::Add(ts) => Expr::add(ts.iter().map(|t| substitute(t, names)).collect()),
    }
}

/// The letter of the names: the first of these that no symbol uses with a number after it.
const LETTERS: &[&str] = &["u", "v", "w", "q", "z"];

/// The letter for the names of a problem whose symbols are `taken`, if one is free.
pub(crate) fn letter(taken: &[Symbol]) -> Option<&'static str> {
    LETTERS.iter().copied().find(|l| {
        !taken.iter().any(|s| {
            let rest = s.name().strip_prefix(l).map(|r| r.trim_start_matches('_'));
            rest.is_some_and(|r| !r.is_empty() && r.bytes().all(|b| b.is_ascii_digit()))
        })
    })
}

/// A round's choice: the total count, the entries, the definitions with its name, and the
/// count of each entry and definition.
type Choice = (
    usize,
    Vec<Expr>,
    Vec<(Symbol, Expr)>,
    Vec<usize>,
    Vec<usize>,
);

/// How many candidates of a round, by the estimate, are tried before the choosing stops.
const CANDIDATES: usize = 12;

/// The shared form of `m`: names for the repeated sums and products where they lower the
/// operation count, `m` itself where none does (or no letter is free of the `taken` symbols).
pub fn share(m: &Matrix<Expr>, taken: &[Symbol]) -> Shared {
    let Some(letter) = letter(taken) else {
        return Shared::plain(m);
    };
    let mut entries: Vec<Expr> = m.entries().cloned().collect();
    let mut defs: Vec<(Symbol, Expr)> = Vec::new();
    let total = |entries: &[Expr], defs: &[(Symbol, Expr)]| {
        entries.iter().map(cost).sum::<usize>() + defs.iter().map(|(_, v)| cost(v)).sum::<usize>()
    };
    let mut best_total = total(&entries, &defs);
    let start = best_total;
    // Each entry's and definition's count, kept up to date (only changed ones are recounted).
    let mut entry_costs: Vec<usize> = entries.iter().map(cost).collect();
    let mut def_costs: Vec<usize> = Vec::new();
    // Names while choosing; renumbered in reading order at the end.
    let temp = |k: usize| Symbol::new(&format!("{letter}{}", 1000 + k));
    loop {
        // Every sum and product of the entries and definitions, by the hash of its key: how
        // often it occurs, and the first one met.
        let mut seen: BTreeMap<u64, (usize, &Expr)> = BTreeMap::new();
        for e in entries.iter().chain(defs.iter().map(|(_, v)| v)) {
            occurrences(e, &mut seen);
        }
        // The most promising by the estimate (uses − 1)·ops.
        let mut promising: Vec<(usize, u64, &Expr)> = seen
            .iter()
            .filter(|(_, (uses, _))| *uses >= 2)
            .map(|(h, (uses, e))| ((uses - 1) * cost(e), *h, *e))
            .filter(|(saving, _, _)| *saving > 0)
            .collect();
        promising.sort_by(|a, b| b.0.cmp(&a.0).then_with(|| a.1.cmp(&b.1)));
        promising.truncate(CANDIDATES);
        // The first, by the estimate, whose naming lowers the exact count.
        let mut best: Option<Choice> = None;
        for (_, _, first) in promising {
            let value = reads_positive(first);
            let (k, flip) = self::key(&value);
            let target = Target {
                hash: hashes(&value).0.min(hashes(&value).1),
                key: &k,
                flip,
            };
            let name = temp(defs.len());
            let u = Expr::Param(name.clone());
            let mut es = Vec::with_capacity(entries.len());
            let mut ec = entry_costs.clone();
            for (i, e) in entries.iter().enumerate() {
                let (r, changed) = replace(e, &target, &u);
                if changed {
                    ec[i] = cost(&r);
                }
                es.push(r);
            }
            let mut ds = Vec::with_capacity(defs.len() + 1);
            let mut dc = def_costs.clone();
            for (i, (n, v)) in defs.iter().enumerate() {
                let (r, changed) = replace(v, &target, &u);
                if changed {
                    dc[i] = cost(&r);
                }
                ds.push((n.clone(), r));
            }
            dc.push(cost(&value));
            ds.push((name, value));
            let t = ec.iter().sum::<usize>() + dc.iter().sum::<usize>();
            if t < best_total {
                best = Some((t, es, ds, ec, dc));
                break;
            }
        }
        let Some((t, es, ds, ec, dc)) = best else {
            break;
        };
        best_total = t;
        entries = es;
        defs = ds;
        entry_costs = ec;
        def_costs = dc;
    }
    if defs.is_empty() || best_total >= start {
        return Shared::plain(m);
    }
    // A name used once is written back in full.
    loop {
        let counts = use_counts(&entries, &defs);
        let Some(k) = (0..defs.len()).find(|k| counts.get(&defs[*k].0).copied().unwrap_or(0) < 2)
        else {
            break;
        };
        let (name, value) = defs.remove(k);
        let one = [(name.clone(), value)];
        for e in entries.iter_mut().chain(defs.iter_mut().map(|(_, v)| v)) {
            if uses(e, &name) {
                *e = substitute(e, &one);
            }
        }
    }
    if defs.is_empty() || total(&entries, &defs) >= start {
        return Shared::plain(m);
    }
    // Each name stands for the sign of its value that reads best: a flip (u for −u, everywhere)
    // is kept where it lowers the count, or keeps it and leaves fewer minus signs (in all, then
    // in the definitions), in two passes.
    // Each expression's (count, minus signs), recounted only where a flip changes it.
    let score_of = |e: &Expr| (cost(e), minus_signs(e));
    let mut entry_scores: Vec<(usize, usize)> = entries.iter().map(score_of).collect();
    let mut def_scores: Vec<(usize, usize)> = defs.iter().map(|(_, v)| score_of(v)).collect();
    let score = |es: &[(usize, usize)], ds: &[(usize, usize)]| {
        let in_defs: usize = ds.iter().map(|d| d.1).sum();
        let all = in_defs + es.iter().map(|e| e.1).sum::<usize>();
        let count = es.iter().chain(ds).map(|x| x.0).sum::<usize>();
        (count, all, in_defs)
    };
    for _ in 0..2 {
        let mut flipped = false;
        for k in 0..defs.len() {
            let name = defs[k].0.clone();
            let minus_u = [(name.clone(), Expr::Param(name.clone()).negate())];
            let flip = |e: &Expr| uses(e, &name).then(|| tidy(&substitute(e, &minus_u)));
            let es: Vec<Option<Expr>> = entries.iter().map(flip).collect();
            let mut ds: Vec<Option<Expr>> = defs.iter().map(|(_, v)| flip(v)).collect();
            ds[k] = Some(tidy(&negate(&defs[k].1)));
            let rescore = |new: &[Option<Expr>], old: &[(usize, usize)]| -> Vec<(usize, usize)> {
                new.iter()
                    .zip(old)
                    .map(|(n, o)| n.as_ref().map_or(*o, score_of))
                    .collect()
            };
            let (esc, dsc) = (rescore(&es, &entry_scores), rescore(&ds, &def_scores));
            if score(&esc, &dsc) < score(&entry_scores, &def_scores) {
                for (e, n) in entries.iter_mut().zip(es) {
                    if let Some(n) = n {
                        *e = n;
                    }
                }
                for (d, n) in defs.iter_mut().zip(ds) {
                    if let Some(n) = n {
                        d.1 = n;
                    }
                }
                entry_scores = esc;
                def_scores = dsc;
                flipped = true;
            }
        }
        if !flipped {
            break;
        }
    }
    renumber(m, entries, defs, letter)
}

/// Whether `e` uses the name `n`.
fn uses(e: &Expr, n: &Symbol) -> bool {
    match e {
        Expr::Param(s) => s == n,
        Expr::Pow(b, _) => uses(b, n),
        Expr::Mul(v) | Expr::Add(v) => v.iter().any(|x| uses(x, n)),
        _ => false,
    }
}

/// The minus signs a reader sees in an expression: each term that reads negative.
fn minus_signs(e: &Expr) -> usize {
    match e {
        Expr::Add(ts) => ts
            .iter()
            .map(|t| usize::from(t.looks_negative()) + minus_signs(&strip(t)))
            .sum(),
        Expr::Mul(fs) => fs.iter().map(minus_signs).sum::<usize>(),
        Expr::Pow(b, _) => minus_signs(b),
        Expr::Num(n) => usize::from(n.looks_negative()),
        _ => 0,
    }
}

/// A term without its leading minus.
fn strip(t: &Expr) -> Expr {
    if t.looks_negative() {
        t.clone().negate()
    } else {
        t.clone()
    }
}

/// An expression rebuilt with numbers folded into products and each sum's positive terms first.
fn tidy(e: &Expr) -> Expr {
    match e {
        Expr::Mul(fs) => Expr::mul(fs.iter().map(tidy).collect()),
        Expr::Add(ts) => positive_first(Expr::add(ts.iter().map(tidy).collect())),
        Expr::Pow(b, k) => Expr::Pow(Box::new(tidy(b)), *k),
        e => e.clone(),
    }
}

/// The definitions in reading order (each after the ones it uses), named `{letter}1`, ….
fn renumber(
    m: &Matrix<Expr>,
    entries: Vec<Expr>,
    defs: Vec<(Symbol, Expr)>,
    letter: &str,
) -> Shared {
    fn visit(e: &Expr, defs: &[(Symbol, Expr)], order: &mut Vec<usize>) {
        match e {
            Expr::Param(s) => {
                if let Some(k) = defs.iter().position(|(n, _)| n == s)
                    && !order.contains(&k)
                {
                    visit(&defs[k].1, defs, order);
                    order.push(k);
                }
            }
            Expr::Pow(b, _) => visit(b, defs, order),
            Expr::Mul(v) | Expr::Add(v) => v.iter().for_each(|x| visit(x, defs, order)),
            _ => {}
        }
    }
    let mut order = Vec::new();
    for e in &entries {
        visit(e, &defs, &mut order);
    }
    let renames: Vec<(Symbol, Expr)> = order
        .iter()
        .enumerate()
        .map(|(i, k)| {
            (
                defs[*k].0.clone(),
                Expr::Param(Symbol::new(&format!("{letter}{}", i + 1))),
            )
        })
        .collect();
    let definitions = order
        .iter()
        .zip(&renames)
        .map(|(k, (_, new))| {
            let Expr::Param(s) = new else { unreachable!() };
            (s.clone(), substitute(&defs[*k].1, &renames))
        })
        .collect();
    let cols = m.cols();
    let entries: Vec<Expr> = entries.iter().map(|e| substitute(e, &renames)).collect();
    Shared {
        definitions,
        transform: Matrix::from_fn(m.rows(), cols, |i, j| entries[i * cols + j].clone()),
    }
}

/// How often each name is used in the entries and definitions.
fn use_counts(entries: &[Expr], defs: &[(Symbol, Expr)]) -> BTreeMap<Symbol, usize> {
    fn count(e: &Expr, out: &mut BTreeMap<Symbol, usize>) {
        match e {
            Expr::Param(s) => *out.entry(s.clone()).or_default() += 1,
            Expr::Pow(b, _) => count(b, out),
            Expr::Mul(v) | Expr::Add(v) => v.iter().for_each(|x| count(x, out)),
            _ => {}
        }
    }
    let mut out = BTreeMap::new();
    for e in entries.iter().chain(defs.iter().map(|(_, v)| v)) {
        count(e, &mut out);
    }
    out
}

/// Counts every sum and product under `e` (and `e` itself) by the hash of its key, keeping the
/// first one met of each; returns e's hashes ([`hashes`]).
fn occurrences<'a>(e: &'a Expr, seen: &mut BTreeMap<u64, (usize, &'a Expr)>) -> (u64, u64) {
    let h = match e {
        Expr::Mul(v) | Expr::Add(v) => {
            let children: Vec<(u64, u64)> = v.iter().map(|x| occurrences(x, seen)).collect();
            combine(e, &children)
        }
        Expr::Pow(b, k) => {
            let hb = occurrences(b, seen);
            pow_hashes(hb, *k)
        }
        _ => atom_hashes(e),
    };
    if matches!(e, Expr::Mul(_) | Expr::Add(_)) {
        seen.entry(h.0.min(h.1)).or_insert((0, e)).0 += 1;
    }
    h
}

/// The hashes of e's key read as e and as −e: equal keys (up to order) have equal hashes, and
/// e and −e have them swapped. A filter only: equal hashes are confirmed by the keys.
fn hashes(e: &Expr) -> (u64, u64) {
    match e {
        Expr::Mul(v) | Expr::Add(v) => {
            let children: Vec<(u64, u64)> = v.iter().map(hashes).collect();
            combine(e, &children)
        }
        Expr::Pow(b, k) => pow_hashes(hashes(b), *k),
        _ => atom_hashes(e),
    }
}

fn hash_of(x: &impl std::hash::Hash) -> u64 {
    use std::hash::Hasher;
    let mut h = std::collections::hash_map::DefaultHasher::new();
    x.hash(&mut h);
    h.finish()
}

/// The hashes of a product with coefficient c and other factors hashing to `rest` (summed).
fn product_hashes(c: &crate::algebra::number::Number, rest: u64) -> (u64, u64) {
    let mix = |c: &crate::algebra::number::Number| hash_of(&(1u8, hash_of(c), rest));
    (mix(c), mix(&-c))
}

/// A number, symbol, sine or cosine: itself, and −1 times it.
fn atom_hashes(e: &Expr) -> (u64, u64) {
    if let Expr::Num(n) = e {
        return (hash_of(&(0u8, hash_of(n))), hash_of(&(0u8, hash_of(&-n))));
    }
    // By the names, not by `Expr`'s hash: symbols hash by identity (their address), which
    // differs between runs and threads, and these hashes order the candidates.
    let h = match e {
        Expr::Param(s) => hash_of(&(3u8, s.name())),
        Expr::Cos(f) => hash_of(&(4u8, f.sympy())),
        Expr::Sin(f) => hash_of(&(5u8, f.sympy())),
        other => hash_of(other),
    };
    (
        h,
        product_hashes(&crate::algebra::number::Number::from_int(-1), h).0,
    )
}

fn pow_hashes(base: (u64, u64), k: i32) -> (u64, u64) {
    let h = hash_of(&(2u8, base.0, k));
    (
        h,
        product_hashes(&crate::algebra::number::Number::from_int(-1), h).0,
    )
}

/// The hashes of a sum or product from its children's.
fn combine(e: &Expr, children: &[(u64, u64)]) -> (u64, u64) {
    match e {
        Expr::Add(_) => {
            let plus = children.iter().fold(0u64, |a, h| a.wrapping_add(h.0));
            let minus = children.iter().fold(0u64, |a, h| a.wrapping_add(h.1));
            (hash_of(&(3u8, plus)), hash_of(&(3u8, minus)))
        }
        Expr::Mul(fs) => {
            let mut c = crate::algebra::number::Number::one();
            let mut rest = 0u64;
            for (f, h) in fs.iter().zip(children) {
                match f {
                    Expr::Num(n) => c = &c * n,
                    _ => rest = rest.wrapping_add(h.0),
                }
            }
            product_hashes(&c, rest)
        }
        _ => unreachable!("a sum or a product"),
    }
}

/// Of e and −e the one a name should stand for: the sum with fewer terms that read negative
/// (e on a tie), the product without a leading minus.
fn reads_positive(e: &Expr) -> Expr {
    let minus = negate(e);
    let negatives = |x: &Expr| match x {
        Expr::Add(ts) => ts.iter().filter(|t| t.looks_negative()).count(),
        x => usize::from(x.looks_negative()),
    };
    if negatives(&minus) < negatives(e) {
        minus
    } else {
        e.clone()
    }
}

/// The subtrees a name replaces: those whose key is `key` (its hash `hash`, for a cheap test
/// first); a subtree whose key reads negated as the value's does (`flip`) is u, the other −u.
struct Target<'a> {
    hash: u64,
    key: &'a Expr,
    flip: bool,
}

/// `e` with every subtree of the target replaced by `u` or −u, and whether any was.
fn replace(e: &Expr, t: &Target, u: &Expr) -> (Expr, bool) {
    /// The replaced tree (None where nothing changed) and e's hashes.
    fn walk(e: &Expr, t: &Target, u: &Expr) -> (Option<Expr>, (u64, u64)) {
        match e {
            Expr::Mul(v) | Expr::Add(v) => {
                let parts: Vec<(Option<Expr>, (u64, u64))> =
                    v.iter().map(|x| walk(x, t, u)).collect();
                let hs: Vec<(u64, u64)> = parts.iter().map(|p| p.1).collect();
                let h = combine(e, &hs);
                if h.0.min(h.1) == t.hash {
                    let (k, negated) = key(e);
                    if &k == t.key {
                        let named = if negated != t.flip {
                            u.clone().negate()
                        } else {
                            u.clone()
                        };
                        return (Some(named), h);
                    }
                }
                if parts.iter().all(|p| p.0.is_none()) {
                    return (None, h);
                }
                let xs: Vec<Expr> = parts
                    .into_iter()
                    .zip(v)
                    .map(|(p, x)| p.0.unwrap_or_else(|| x.clone()))
                    .collect();
                let rebuilt = if matches!(e, Expr::Mul(_)) {
                    Expr::mul(xs)
                } else {
                    positive_first(Expr::add(xs))
                };
                (Some(rebuilt), h)
            }
            Expr::Pow(b, n) => {
                let (r, hb) = walk(b, t, u);
                (r.map(|r| Expr::Pow(Box::new(r), *n)), pow_hashes(hb, *n))
            }
            _ => (None, atom_hashes(e)),
        }
    }
    match walk(e, t, u).0 {
        Some(r) => (r, true),
        None => (e.clone(), false),
    }
}

/// A sum with the terms that read positive first (each group in its order), as sums are written.
fn positive_first(e: Expr) -> Expr {
    let Expr::Add(ts) = e else { return e };
    let (mut pos, neg): (Vec<Expr>, Vec<Expr>) = ts.into_iter().partition(|t| !t.looks_negative());
    pos.extend(neg);
    Expr::Add(pos)
}

/// −e, a sum negated term by term.
fn negate(e: &Expr) -> Expr {
    match e {
        Expr::Add(ts) => Expr::Add(ts.iter().map(|t| t.clone().negate()).collect()),
        e => e.clone().negate(),
    }
}

/// The key of a subtree up to the order of terms and factors and up to sign: the smaller of
/// the ordered forms of e and −e, and whether it is that of −e.
fn key(e: &Expr) -> (Expr, bool) {
    let plus = ordered(e);
    let minus = ordered(&negate(e));
    if minus < plus {
        (minus, true)
    } else {
        (plus, false)
    }
}

/// The subtree with the terms of each sum and the factors of each product sorted (numbers
/// folded, nested sums and products flattened).
fn ordered(e: &Expr) -> Expr {
    match e {
        Expr::Num(_) | Expr::Param(_) | Expr::Cos(_) | Expr::Sin(_) => e.clone(),
        Expr::Pow(b, k) => Expr::Pow(Box::new(ordered(b)), *k),
        Expr::Mul(fs) => match Expr::mul(fs.iter().map(ordered).collect()) {
            Expr::Mul(mut fs) => {
                let start = usize::from(matches!(fs.first(), Some(Expr::Num(_))));
                fs[start..].sort();
                Expr::Mul(fs)
            }
            other => other,
        },
        Expr::Add(ts) => match Expr::add(ts.iter().map(ordered).collect()) {
            Expr::Add(mut ts) => {
                ts.sort();
                Expr::Add(ts)
            }
            other => other,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::value;

    fn matrix(rows: &[&[&str]]) -> Matrix<Expr> {
        Matrix::from_rows(
            rows.iter()
                .map(|r| r.iter().map(|s| value(s).unwrap()).collect())
                .collect(),
        )
    }

    #[test]
    fn a_sum_used_twice_up_to_sign_and_order_is_named_once() {
        let w = "a2*cos(theta2) + a3*cos(theta2 + theta3) - d4*sin(theta2 + theta3)";
        let w_neg = "d4*sin(theta2 + theta3) - a3*cos(theta2 + theta3) - a2*cos(theta2)";
        let m = matrix(&[
            &[&format!("cos(theta1)*({w}) - d3*sin(theta1)")],
            &[&format!("sin(theta1)*({w_neg}) + d3*cos(theta1)")],
        ]);
        let s = share(&m, &m.entries().flat_map(Expr::symbols).collect::<Vec<_>>());
        assert_eq!(s.definitions.len(), 1, "{s:?}");
        assert_eq!(s.definitions[0].0.name(), "u1");
        let ops = |s: &Shared| {
            s.transform.entries().map(cost).sum::<usize>()
                + s.definitions.iter().map(|(_, v)| cost(v)).sum::<usize>()
        };
        assert!(ops(&s) < ops(&Shared::plain(&m)));
        // The second use carries the sign: sin(theta1)*(−u1), not sin(theta1)*u1.
        let expanded = s.expanded();
        for (a, b) in expanded.entries().zip(m.entries()) {
            assert_eq!(a.expand().unwrap(), b.expand().unwrap());
        }
        let flipped = value("d3*cos(theta1) - sin(theta1)*u1").unwrap();
        assert_eq!(s.transform.get(1, 0), &flipped, "{s:?}");
    }

    #[test]
    fn nothing_is_named_where_it_does_not_shorten() {
        let m = matrix(&[&["a*b + c", "d*e"], &["a*cos(theta1)", "b + c"]]);
        assert_eq!(share(&m, &[]), Shared::plain(&m));
    }

    #[test]
    fn the_letter_avoids_the_problems_symbols() {
        let syms = |names: &[&str]| names.iter().map(|n| Symbol::new(n)).collect::<Vec<_>>();
        assert_eq!(letter(&syms(&["theta1", "a2", "u", "uu1"])), Some("u"));
        assert_eq!(letter(&syms(&["u1", "theta2"])), Some("v"));
        assert_eq!(letter(&syms(&["u_3", "v12", "w1", "q2", "z9"])), None);
    }
}
