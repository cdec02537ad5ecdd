//! Compaction: from the canonical form to the textbook form.
//!
//! (1) Start from the canonical form. (2) Pair terms: two terms with the same cofactor and
//! coefficients ±k whose trig parts are cₓc_y / sₓs_y become k·C_{x∓y}, and sₓc_y / cₓs_y become
//! k·S_{x±y}, for any angle forms x, y, pass after pass until no pair is left. (3) Factor
//! recursively by the atom that occurs in the most terms (greedy Horner), trying each tied
//! atom on small sums and keeping the cheapest by `cost`. The result expands back to the
//! same canonical form; callers check that (see `verify`).

use rustc_hash::FxHashMap;

use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::number::Number;
use crate::algebra::poly::{Atom, Poly};
use crate::algebra::random::Random;
use crate::algebra::symbol::Symbol;

/// A factor of a term during compaction, interned: parameters and trig atoms of angle forms.
#[derive(Clone, PartialEq, Eq, Hash, Debug, PartialOrd, Ord)]
enum Factor {
    /// cos (false) or sin (true) of an angle form; ordered by form so joints come in order.
    Trig(AngleForm, bool),
    Param(Symbol),
}

struct Table {
    factors: Vec<Factor>,
    ids: FxHashMap<Factor, u32>,
    hashes: Vec<u64>,
}

impl Table {
    fn new() -> Table {
        Table {
            factors: Vec::new(),
            ids: FxHashMap::default(),
            hashes: Vec::new(),
        }
    }

    fn id(&mut self, f: Factor) -> u32 {
        if let Some(&i) = self.ids.get(&f) {
            return i;
        }
        let i = self.factors.len() as u32;
        self.factors.push(f.clone());
        self.ids.insert(f, i);
        self.hashes.push(Random::new(i as u64 + 1).next_u64());
        i
    }
}

/// A term: coefficient times factors (id, exponent), sorted by id.
#[derive(Clone, Debug)]
struct Term {
    coef: Number,
    factors: Vec<(u32, i32)>,
}

/// The textbook form of a canonical polynomial.
pub fn compact(p: &Poly) -> Expr {
    compact_mapped(p, &|f| f.clone())
}

/// The textbook form of a polynomial that is canonical in other angle variables (a chain's
/// basis): each trig atom's argument is first mapped back by `map`.
pub(crate) fn compact_mapped(p: &Poly, map: &dyn Fn(&AngleForm) -> AngleForm) -> Expr {
    let mut table = Table::new();
    let mut terms: Vec<Term> = p
        .terms()
        .map(|(m, c)| {
            let mut coef = c.clone();
            let mut fs: Vec<(u32, i32)> = Vec::with_capacity(m.0.len());
            for (a, e) in &m.0 {
                let f = match a {
                    Atom::Param(s) => Factor::Param(s.clone()),
                    // t·cos 7.5° reads better as sin 7.5° (t = tan 7.5°) when the coefficient
                    // gets simpler: sin 7.5° expands back to t·cos 7.5°.
                    Atom::Cos(crate::algebra::angle::AngleVar::Half)
                        if *e == 1 && {
                            let over = &coef * &cot_half();
                            over.terms().len() < coef.terms().len()
                        } =>
                    {
                        coef = &coef * &cot_half();
                        Factor::Trig(map(&v_half()).normalised().0, true)
                    }
                    Atom::Cos(v) => Factor::Trig(map(&v.form()).normalised().0, false),
                    Atom::Sin(v) => {
                        // sin(−x) = −sin x
                        let (g, flipped) = map(&v.form()).normalised();
                        if flipped && e % 2 == 1 {
                            coef = -&coef;
                        }
                        Factor::Trig(g, true)
                    }
                };
                let id = table.id(f);
                match fs.iter_mut().find(|(x, _)| *x == id) {
                    Some(x) => x.1 += e,
                    None => fs.push((id, *e)),
                }
            }
            fs.sort_unstable();
            Term { coef, factors: fs }
        })
        .collect();
    let mut pairings = Vec::new();
    terms = pair_all(terms, &mut table, &mut pairings);
    let order = factor_order(&table);
    let mut budget = 4_000usize;
    horner(&terms, &table, &order, &mut budget)
}

fn term_hash(t: &Term, table: &Table) -> u64 {
    t.factors.iter().fold(0u64, |h, (id, e)| {
        h.wrapping_add(table.hashes[*id as usize].wrapping_mul(*e as u64))
    })
}

/// Pairing passes until one merges nothing; each merge is recorded in `pairings`.
fn pair_all(mut terms: Vec<Term>, table: &mut Table, pairings: &mut Vec<Pairing>) -> Vec<Term> {
    loop {
        let (next, merged) = pair_pass(terms, table, pairings);
        terms = next;
        if !merged {
            return terms;
        }
    }
}

/// One pass of pairing: every term is merged at most once. Returns whether anything merged;
/// each merge is recorded in `pairings`.
fn pair_pass(
    terms: Vec<Term>,
    table: &mut Table,
    pairings: &mut Vec<Pairing>,
) -> (Vec<Term>, bool) {
    let hashes: Vec<u64> = terms.iter().map(|t| term_hash(t, table)).collect();
    let mut by_hash: FxHashMap<u64, Vec<usize>> = FxHashMap::default();
    for (i, h) in hashes.iter().enumerate() {
        by_hash.entry(*h).or_default().push(i);
    }
    let mut used = vec![false; terms.len()];
    let mut out: Vec<Term> = Vec::new();
    let mut merged = false;
    for i in 0..terms.len() {
        if used[i] {
            continue;
        }
        let t = &terms[i];
        // Trig factors with multiplicity, as positions in t.factors.
        let trig: Vec<usize> = (0..t.factors.len())
            .filter(|&k| matches!(table.factors[t.factors[k].0 as usize], Factor::Trig(..)))
            .collect();
        let mut done = None;
        'pairs: for (ai, &a) in trig.iter().enumerate() {
            for &b in &trig[ai + 1..] {
                let (fa, fb) = (t.factors[a].0, t.factors[b].0);
                let Factor::Trig(x, sa) = table.factors[fa as usize].clone() else {
                    continue;
                };
                let Factor::Trig(y, sb) = table.factors[fb as usize].clone() else {
                    continue;
                };
                // The partner flips both functions: cc ↔ ss, sc ↔ cs.
                let pa = table.id(Factor::Trig(x.clone(), !sa));
                let pb = table.id(Factor::Trig(y.clone(), !sb));
                let h = hashes[i]
                    .wrapping_sub(table.hashes[fa as usize])
                    .wrapping_sub(table.hashes[fb as usize])
                    .wrapping_add(table.hashes[pa as usize])
                    .wrapping_add(table.hashes[pb as usize]);
                let Some(cands) = by_hash.get(&h) else {
                    continue;
                };
                let want = replace_two(&t.factors, a, b, pa, pb);
                for &j in cands {
                    if j == i || used[j] || terms[j].factors != want {
                        continue;
                    }
                    let Some((coef, f, is_sin)) = combine(&t.coef, &terms[j].coef, &x, sa, &y, sb)
                    else {
                        continue;
                    };
                    pairings.push(Pairing::of(&t.coef, &terms[j].coef, &x, sa, &y, sb));
                    done = Some((j, a, b, coef, f, is_sin));
                    break 'pairs;
                }
            }
        }
        if let Some((j, a, b, coef, f, is_sin)) = done {
            used[i] = true;
            used[j] = true;
            merged = true;
            out.push(merged_term(t, a, b, coef, &f, is_sin, table));
        }
    }
    for (i, t) in terms.into_iter().enumerate() {
        if !used[i] {
            out.push(t);
        }
    }
    (collect_like(out), merged)
}

/// The factors with positions a and b (exponent one each taken off) replaced by pa and pb.
fn replace_two(fs: &[(u32, i32)], a: usize, b: usize, pa: u32, pb: u32) -> Vec<(u32, i32)> {
    let mut v: Vec<(u32, i32)> = Vec::with_capacity(fs.len() + 2);
    for (k, (id, e)) in fs.iter().enumerate() {
        let e = if k == a || k == b { e - 1 } else { *e };
        if e != 0 {
            v.push((*id, e));
        }
    }
    for p in [pa, pb] {
        match v.iter_mut().find(|(id, _)| *id == p) {
            Some(x) => x.1 += 1,
            None => v.push((p, 1)),
        }
    }
    v.sort_unstable();
    v
}

/// A sum-of-angles identity compaction used: two products of a sine or cosine of `u` and of
/// `v` paired into the cosine (`sin` false) or sine of u + v (`plus`) or u − v:
/// cos u cos v ∓ sin u sin v = cos(u ± v), sin u cos v ± cos u sin v = sin(u ± v).
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) struct Pairing {
    pub(crate) u: AngleForm,
    pub(crate) v: AngleForm,
    pub(crate) sin: bool,
    pub(crate) plus: bool,
}

impl Pairing {
    /// The identity of the merge of k·f(x)g(y) with its partner p·f'(x)g'(y) (as [`combine`]
    /// makes it).
    fn of(k: &Number, p: &Number, x: &AngleForm, sx: bool, y: &AngleForm, sy: bool) -> Pairing {
        let (same, opposite) = (p == k, *p == -k);
        let (u, v, sin, plus) = match (sx, sy) {
            (false, false) | (true, true) => (x, y, false, opposite),
            (true, false) => (x, y, true, same),
            (false, true) => (y, x, true, same),
        };
        // One identity whichever angle comes first: cos(u ± v) = cos(v ± u) (cos is even),
        // sin(u + v) = sin(v + u), and sin(u − v) = −sin(v − u) is the same identity negated;
        // written with the angles in joint order.
        let (u, v) = if v < u { (v, u) } else { (u, v) };
        Pairing {
            u: u.clone(),
            v: v.clone(),
            sin,
            plus,
        }
    }

    /// The angle of the sum, u ± v.
    pub(crate) fn sum(&self) -> Option<AngleForm> {
        self.u.add_scaled(&self.v, if self.plus { 1 } else { -1 })
    }

    /// The identity as two expressions, `left = right`: the products, then the sine or cosine
    /// of the sum. `None` if the sum's coefficients pass the angle forms' limits.
    pub(crate) fn sides(&self) -> Option<(Expr, Expr)> {
        let (u, v) = (&self.u, &self.v);
        let f = self.sum()?;
        let sign = if self.sin == self.plus { 1 } else { -1 };
        let two = |a: Expr, b: Expr| Expr::mul(vec![a, b]);
        let (first, second, right) = if self.sin {
            (
                two(Expr::sin(u), Expr::cos(v)),
                two(Expr::cos(u), Expr::sin(v)),
                Expr::sin(&f),
            )
        } else {
            (
                two(Expr::cos(u), Expr::cos(v)),
                two(Expr::sin(u), Expr::sin(v)),
                Expr::cos(&f),
            )
        };
        let second = if sign < 0 { second.negate() } else { second };
        Some((Expr::add(vec![first, second]), right))
    }
}

/// The pairings compaction makes in a sum of products whose sines and cosines are kept whole
/// (a row of a matrix in textbook form times a column of another, as a student multiplies
/// them): each merge of two terms into the sine or cosine of a sum, in the order made, each
/// once. Nothing when the expression is not a polynomial in numbers, symbols, sines and
/// cosines, or its distribution passes `MAX_DISTRIBUTED` terms.
pub(crate) fn pairings(e: &Expr) -> Vec<Pairing> {
    let mut table = Table::new();
    let Some(terms) = distribute(e, &mut table) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    pair_all(collect_like(terms), &mut table, &mut out);
    let mut seen = std::collections::BTreeSet::new();
    out.retain(|p| seen.insert(p.clone()));
    out
}

/// The most terms [`pairings`] distributes an expression into.
const MAX_DISTRIBUTED: usize = 4_096;

/// An expression multiplied out over its sums, sines and cosines kept whole.
fn distribute(e: &Expr, table: &mut Table) -> Option<Vec<Term>> {
    let one = |coef: Number, factors: Vec<(u32, i32)>| vec![Term { coef, factors }];
    let out = match e {
        Expr::Num(n) => one(n.clone(), Vec::new()),
        Expr::Param(s) => one(
            Number::from_int(1),
            vec![(table.id(Factor::Param(s.clone())), 1)],
        ),
        Expr::Cos(f) => one(
            Number::from_int(1),
            vec![(table.id(Factor::Trig(f.normalised().0, false)), 1)],
        ),
        Expr::Sin(f) => {
            let (g, flipped) = f.normalised();
            let coef = Number::from_int(if flipped { -1 } else { 1 });
            one(coef, vec![(table.id(Factor::Trig(g, true)), 1)])
        }
        Expr::Pow(b, k) if *k > 0 => {
            let b = distribute(b, table)?;
            let mut acc = one(Number::from_int(1), Vec::new());
            for _ in 0..*k {
                acc = times(&acc, &b)?;
            }
            acc
        }
        Expr::Pow(..) => return None,
        Expr::Mul(fs) => {
            let mut acc = one(Number::from_int(1), Vec::new());
            for f in fs {
                acc = times(&acc, &distribute(f, table)?)?;
            }
            acc
        }
        Expr::Add(ts) => {
            let mut acc = Vec::new();
            for t in ts {
                acc.extend(distribute(t, table)?);
                if acc.len() > MAX_DISTRIBUTED {
                    return None;
                }
            }
            acc
        }
    };
    Some(out)
}

/// The product of two distributed sums, like terms not yet collected.
fn times(a: &[Term], b: &[Term]) -> Option<Vec<Term>> {
    if a.len() * b.len() > MAX_DISTRIBUTED {
        return None;
    }
    let mut out = Vec::with_capacity(a.len() * b.len());
    for x in a {
        for y in b {
            let mut fs = x.factors.clone();
            for (id, e) in &y.factors {
                match fs.iter_mut().find(|(f, _)| f == id) {
                    Some(f) => f.1 += e,
                    None => fs.push((*id, *e)),
                }
            }
            fs.sort_unstable();
            out.push(Term {
                coef: &x.coef * &y.coef,
                factors: fs,
            });
        }
    }
    Some(out)
}

/// Given k·f(x)g(y) and the partner p·f'(x)g'(y), the single term they make, if any:
/// (coefficient, angle form, is it a sine).
fn combine(
    k: &Number,
    p: &Number,
    x: &AngleForm,
    sx: bool,
    y: &AngleForm,
    sy: bool,
) -> Option<(Number, AngleForm, bool)> {
    let same = p == k;
    let opposite = *p == -k;
    if !same && !opposite {
        return None;
    }
    let form = |sign: i64| x.add_scaled(y, sign);
    match (sx, sy) {
        // k(cx cy ∓ sx sy) = k C(x ± y)
        (false, false) => Some((k.clone(), form(if opposite { 1 } else { -1 })?, false)),
        // p = the cc coefficient: p(cx cy ∓ sx sy)
        (true, true) => Some((p.clone(), form(if opposite { 1 } else { -1 })?, false)),
        // k(sx cy ± cx sy) = k S(x ± y)
        (true, false) => Some((k.clone(), form(if same { 1 } else { -1 })?, true)),
        // k(cx sy ± sx cy) = k S(y ± x)
        (false, true) => Some((k.clone(), y.add_scaled(x, if same { 1 } else { -1 })?, true)),
    }
}

fn merged_term(
    t: &Term,
    a: usize,
    b: usize,
    coef: Number,
    f: &AngleForm,
    is_sin: bool,
    table: &mut Table,
) -> Term {
    let mut fs: Vec<(u32, i32)> = Vec::with_capacity(t.factors.len());
    for (k, (id, e)) in t.factors.iter().enumerate() {
        let e = if k == a || k == b { e - 1 } else { *e };
        if e != 0 {
            fs.push((*id, e));
        }
    }
    let mut coef = coef;
    // The new atom, normalised: cos is even, sin odd; constants become numbers.
    let e = if is_sin { Expr::sin(f) } else { Expr::cos(f) };
    let (c, rest) = e.split_coefficient();
    coef = &coef * &c;
    for r in rest {
        let fac = match r {
            Expr::Cos(g) => Factor::Trig(g.clone(), false),
            Expr::Sin(g) => Factor::Trig(g.clone(), true),
            _ => unreachable!("cos and sin give trig atoms or numbers"),
        };
        let id = table.id(fac);
        match fs.iter_mut().find(|(x, _)| *x == id) {
            Some(x) => x.1 += 1,
            None => fs.push((id, 1)),
        }
    }
    fs.sort_unstable();
    Term { coef, factors: fs }
}

/// Sums the coefficients of equal factor lists, dropping zeros; keeps first-seen order.
fn collect_like(terms: Vec<Term>) -> Vec<Term> {
    let mut index: FxHashMap<Vec<(u32, i32)>, usize> = FxHashMap::default();
    let mut out: Vec<Term> = Vec::with_capacity(terms.len());
    for t in terms {
        match index.get(&t.factors) {
            Some(&i) => out[i].coef = &out[i].coef + &t.coef,
            None => {
                index.insert(t.factors.clone(), out.len());
                out.push(t);
            }
        }
    }
    out.retain(|t| !t.coef.is_zero());
    out
}

/// Rank of each factor id in the documented order: trig atoms by angle form (joint order),
/// cos before sin, then parameters in natural order.
fn factor_order(table: &Table) -> Vec<usize> {
    let mut ids: Vec<usize> = (0..table.factors.len()).collect();
    ids.sort_by(|a, b| table.factors[*a].cmp(&table.factors[*b]));
    let mut rank = vec![0; ids.len()];
    for (r, id) in ids.into_iter().enumerate() {
        rank[id] = r;
    }
    rank
}

fn factor_expr(table: &Table, id: u32, e: i32) -> Expr {
    let base = match &table.factors[id as usize] {
        Factor::Param(s) => Expr::Param(s.clone()),
        Factor::Trig(f, false) => Expr::Cos(f.clone()),
        Factor::Trig(f, true) => Expr::Sin(f.clone()),
    };
    if e == 1 {
        base
    } else {
        Expr::Pow(Box::new(base), e)
    }
}

fn monomial(t: &Term, table: &Table, order: &[usize]) -> Expr {
    let mut fs: Vec<(u32, i32)> = t.factors.clone();
    fs.sort_by_key(|(id, _)| print_rank(table, order, *id));
    let mut v = vec![Expr::Num(t.coef.clone())];
    v.extend(fs.iter().map(|(id, e)| factor_expr(table, *id, *e)));
    Expr::mul(v)
}

/// Print order inside a product: parameters first (`L_{11} c_1`), then trig atoms.
fn print_rank(table: &Table, order: &[usize], id: u32) -> (u8, usize) {
    let is_trig = matches!(table.factors[id as usize], Factor::Trig(..));
    (is_trig as u8, order[id as usize])
}

/// Greedy Horner factoring.
fn horner(terms: &[Term], table: &Table, order: &[usize], budget: &mut usize) -> Expr {
    if terms.is_empty() {
        return Expr::int(0);
    }
    if terms.len() == 1 {
        return monomial(&terms[0], table, order);
    }
    // How many terms contain each factor with each positive exponent: a power is factored out
    // whole (a²(b + c)), never split (L₁² + 2L₁L₂c₂ stays as it is).
    let mut count: FxHashMap<(u32, i32), usize> = FxHashMap::default();
    for t in terms {
        for (id, e) in &t.factors {
            if *e > 0 {
                *count.entry((*id, *e)).or_default() += 1;
            }
        }
    }
    let best = count.values().copied().max().unwrap_or(0);
    if best < 2 {
        return sum(
            terms.iter().map(|t| monomial(t, table, order)).collect(),
            table,
            order,
        );
    }
    let mut cands: Vec<(u32, i32)> = count
        .iter()
        .filter(|(_, c)| **c == best)
        .map(|(k, _)| *k)
        .collect();
    cands.sort_by_key(|(id, e)| (order[*id as usize], *e));
    let explore = terms.len() <= 48 && *budget > 0;
    if !explore {
        cands.truncate(1);
    }
    let mut chosen: Option<(usize, Expr)> = None;
    for (id, exp) in cands {
        *budget = budget.saturating_sub(1);
        let e = factor_by(terms, id, exp, table, order, budget);
        let c = cost(&e);
        if chosen.as_ref().is_none_or(|(bc, _)| c < *bc) {
            chosen = Some((c, e));
        }
    }
    chosen.expect("one candidate").1
}

/// atom^m · (the quotients of the terms holding exactly atom^m) + (the other terms).
fn factor_by(
    terms: &[Term],
    id: u32,
    m: i32,
    table: &Table,
    order: &[usize],
    budget: &mut usize,
) -> Expr {
    let mut with = Vec::new();
    let mut without = Vec::new();
    for t in terms {
        match t.factors.iter().position(|(f, e)| *f == id && *e == m) {
            Some(k) => {
                let mut q = t.clone();
                q.factors[k].1 -= m;
                if q.factors[k].1 == 0 {
                    q.factors.remove(k);
                }
                with.push(q);
            }
            None => without.push(t.clone()),
        }
    }
    let inner = horner(&with, table, order, budget);
    let grouped = product(factor_expr(table, id, m), inner, table, order);
    let rest = horner(&without, table, order, budget);
    sum(vec![grouped, rest], table, order)
}

/// atom^m · inner, with a sum's common sign pulled in front: c₁(−a − b) → −c₁(a + b).
fn product(atom: Expr, inner: Expr, table: &Table, order: &[usize]) -> Expr {
    match inner {
        Expr::Add(ts) if ts.iter().all(Expr::looks_negative) => {
            let pos: Vec<Expr> = ts.into_iter().map(Expr::negate).collect();
            Expr::mul(vec![Expr::int(-1), atom, sum(pos, table, order)])
        }
        Expr::Mul(mut fs) => {
            // Keep the print order: coefficient, parameters, trig atoms, then sums.
            fs.push(atom);
            sort_factors(&mut fs);
            Expr::mul(fs)
        }
        inner => {
            let mut fs = vec![atom, inner];
            sort_factors(&mut fs);
            Expr::mul(fs)
        }
    }
}

fn sort_factors(fs: &mut [Expr]) {
    fs.sort_by_key(|f| match f {
        Expr::Num(_) => (0, None),
        Expr::Param(_) => (1, Some(f.clone())),
        Expr::Pow(b, _) if matches!(b.as_ref(), Expr::Param(_)) => (1, Some(f.clone())),
        Expr::Cos(_) | Expr::Sin(_) | Expr::Pow(..) => (2, Some(trig_key(f))),
        _ => (3, None),
    });
}

/// Orders trig factors by angle form, cos before sin.
fn trig_key(f: &Expr) -> Expr {
    match f {
        Expr::Pow(b, _) => trig_key(b),
        e => e.clone(),
    }
}

/// A sum in the documented order: terms that read positive first, then by their leading
/// factor (trig atoms in joint order, then parameters), so `L_{11}c_1 + L_2C_{12}`.
fn sum(terms: Vec<Expr>, table: &Table, order: &[usize]) -> Expr {
    // Expr::add flattens and folds the numbers into one constant; then the documented order.
    match Expr::add(terms) {
        Expr::Add(mut flat) => {
            flat.sort_by_cached_key(|e| {
                (e.looks_negative(), has_trig(e), lead_rank(e, table, order))
            });
            Expr::Add(flat)
        }
        e => e,
    }
}

/// Whether a term has a sine, a cosine or a sum among its top-level factors.
fn has_trig(e: &Expr) -> bool {
    match e {
        Expr::Cos(_) | Expr::Sin(_) | Expr::Add(_) => true,
        Expr::Pow(b, _) => has_trig(b),
        Expr::Mul(fs) => fs.iter().any(has_trig),
        _ => false,
    }
}

fn lead_rank(e: &Expr, table: &Table, order: &[usize]) -> usize {
    let rank_of = |f: &Factor| {
        table
            .ids
            .get(f)
            .map_or(usize::MAX - 1, |id| order[*id as usize])
    };
    match e {
        Expr::Param(s) => rank_of(&Factor::Param(s.clone())),
        Expr::Cos(f) => rank_of(&Factor::Trig(f.clone(), false)),
        Expr::Sin(f) => rank_of(&Factor::Trig(f.clone(), true)),
        Expr::Pow(b, _) => lead_rank(b, table, order),
        Expr::Mul(fs) => fs
            .iter()
            .filter(|f| !matches!(f, Expr::Add(_) | Expr::Num(_)))
            .map(|f| lead_rank(f, table, order))
            .min()
            .unwrap_or(usize::MAX),
        _ => usize::MAX,
    }
}

/// The operation count of an expression as printed in SymPy syntax, modelled on SymPy's
/// `count_ops`: one per + or −, ×, ÷, power and function, one for a leading minus.
pub(crate) fn cost(e: &Expr) -> usize {
    match e {
        Expr::Num(n) => number_cost(n),
        Expr::Param(_) => 0,
        Expr::Cos(f) | Expr::Sin(f) => 1 + angle_cost(f),
        Expr::Pow(b, _) => 1 + cost(b),
        Expr::Mul(fs) => {
            let (c, rest) = e.split_coefficient();
            let mut n: usize =
                rest.iter().map(|f| cost(f)).sum::<usize>() + rest.len().saturating_sub(1);
            if c.looks_negative() {
                n += 1;
            }
            let a = if c.looks_negative() { -&c } else { c };
            if !a.is_one() {
                n += number_cost(&a) + 1;
            }
            let _ = fs;
            n
        }
        Expr::Add(ts) => {
            let lead = ts.first().is_some_and(Expr::looks_negative) as usize;
            ts.iter().map(|t| cost(&strip_sign(t))).sum::<usize>() + ts.len() - 1 + lead
        }
    }
}

fn strip_sign(e: &Expr) -> Expr {
    if e.looks_negative() {
        e.clone().negate()
    } else {
        e.clone()
    }
}

fn number_cost(n: &Number) -> usize {
    let mut c = 0;
    for (i, (k, q)) in n.terms().iter().enumerate() {
        // a + or − between terms, or a leading minus
        if i > 0 || q < &num_rational::BigRational::from_integer(0.into()) {
            c += 1;
        }
        if *k != 1 {
            c += 2; // sqrt(k) is a power; a coefficient in front is a product
        }
        if !q.is_integer() {
            c += 1;
        }
    }
    c
}

/// cot 7.5° = √6 + √3 + √2 + 2, exactly (the inverse of tan 7.5°).
fn cot_half() -> crate::algebra::number::Number {
    crate::algebra::poly::tan_half()
        .inverse()
        .expect("tan 7.5° is not zero")
}

fn v_half() -> AngleForm {
    crate::algebra::angle::AngleVar::Half.form()
}

fn angle_cost(f: &AngleForm) -> usize {
    let mut parts = f.terms().len();
    let mut extra = 0;
    for (_, n) in f.terms() {
        if n.abs() != 1 {
            extra += 1;
        }
    }
    if !num_traits::Zero::is_zero(f.deg()) {
        parts += 1;
        extra += 2;
    }
    for (_, n) in f.consts() {
        parts += 1;
        extra += 1 + usize::from(n.abs() != 1);
    }
    parts.saturating_sub(1) + extra + f.terms().first().is_some_and(|(_, n)| *n < 0) as usize
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::value;

    #[test]
    fn pairings_name_the_identities_a_product_uses() {
        let sides = |src: &str| -> Vec<(Expr, Expr)> {
            pairings(&value(src).unwrap())
                .iter()
                .map(|p| p.sides().unwrap())
                .collect()
        };
        let e = |s: &str| value(s).unwrap();
        let cases: &[(&str, &[(&str, &str)])] = &[
            // A row of ⁰T₃ of the SCARA times a column of ³T₄.
            (
                "cos(t1 + t2)*cos(t4) + sin(t1 + t2)*sin(t4)",
                &[(
                    "cos(t1 + t2)*cos(t4) + sin(t1 + t2)*sin(t4)",
                    "cos(t1 + t2 - t4)",
                )],
            ),
            // −S: the same identity as S, with the angles in joint order.
            (
                "cos(t1)*(-sin(t2)) - sin(t1)*cos(t2) + 3",
                &[("sin(t1)*cos(t2) + cos(t1)*sin(t2)", "sin(t1 + t2)")],
            ),
            ("L1*cos(t1) + L2*sin(t2)", &[]),
        ];
        for (src, want) in cases {
            let got = sides(src);
            assert_eq!(got.len(), want.len(), "{src}: {got:?}");
            for ((l, r), (wl, wr)) in got.iter().zip(want.iter()) {
                assert_eq!(l.expand().unwrap(), e(wl).expand().unwrap(), "{src}");
                assert_eq!(r, &e(wr), "{src}");
            }
        }
    }

    fn compacted(src: &str) -> Expr {
        let p = value(src).unwrap().expand().unwrap();
        let c = compact(&p);
        assert_eq!(
            c.expand().unwrap(),
            p,
            "{src}: compaction changed the value"
        );
        c
    }

    #[test]
    fn pairs_sums_and_differences() {
        let cases = [
            (
                "cos(t1)*cos(t2) - sin(t1)*sin(t2)",
                Expr::cos(&crate::algebra::lower::angle("t1 + t2").unwrap()),
            ),
            (
                "sin(t1+t2)*cos(t4) - cos(t1+t2)*sin(t4)",
                Expr::sin(&crate::algebra::lower::angle("t1 + t2 - t4").unwrap()),
            ),
            (
                "cos(t1+t2+t3+t4+t5)",
                Expr::cos(&crate::algebra::lower::angle("t1+t2+t3+t4+t5").unwrap()),
            ),
        ];
        for (src, want) in cases {
            assert_eq!(compacted(src), want, "{src}");
        }
    }

    #[test]
    fn sine_of_half_of_fifteen_reads_as_a_sine() {
        // (input, the SymPy text of its compacted form)
        let cases = [
            ("sin(7.5deg)*x", "x*sin(pi/24)"),
            // a constant stays a number times one atom: sin 22.5° = (1 + √2/2 + √6/2)·sin 7.5°
            ("sin(pi/8)", "(1 + sqrt(2)/2 + sqrt(6)/2)*sin(pi/24)"),
            ("cos(7.5deg)*(sqrt(6) - 1)", "(-1 + sqrt(6))*cos(pi/24)"),
        ];
        for (src, want) in cases {
            assert_eq!(crate::print::sympy::sympy(&compacted(src)), want, "{src}");
        }
    }

    #[test]
    fn factors_common_atoms() {
        let e = compacted("L1*cos(t1) + L2*cos(t1+t2) + a*cos(t1) + b*cos(t1)");
        assert_eq!(
            cost(&e),
            cost(&compacted("cos(t1)*(L1 + a + b) + L2*cos(t1+t2)"))
        );
    }
}
