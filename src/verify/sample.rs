//! Sampled values: a deterministic sampler, values for every symbol (angles and lengths in
//! their ranges), and the symbols of a chain or of some expressions.

use crate::algebra::expr::Expr;
use crate::algebra::random::Random;
use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::Chain;

/// Deterministic pseudo-random numbers (the crate's one generator,
/// [`crate::algebra::random`]), so that checks repeat exactly.
pub struct Sampler(Random);

/// How many samples a numeric check takes: one where nothing varies (no symbol but π), else
/// [`super::report::SAMPLES`].
pub(super) fn sample_count(symbols: &[Symbol]) -> usize {
    if symbols.iter().all(|s| s.name() == "pi") {
        1
    } else {
        super::report::SAMPLES
    }
}

impl Sampler {
    /// The sampler whose stream starts after the state `seed`.
    pub fn new(seed: u64) -> Sampler {
        Sampler(Random::new(seed))
    }

    /// A uniform number in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0.uniform(lo, hi)
    }
}

/// Values for every symbol: angles in [−π, π), lengths and other parameters in [0.5, 2).
pub fn sample_values(
    symbols: &[Symbol],
    angles: &[Symbol],
    rng: &mut Sampler,
) -> Vec<(Symbol, f64)> {
    symbols
        .iter()
        .map(|s| {
            let v = if s.name() == "pi" {
                std::f64::consts::PI
            } else if angles.contains(s) {
                rng.uniform(-std::f64::consts::PI, std::f64::consts::PI)
            } else {
                rng.uniform(0.5, 2.0)
            };
            (s.clone(), v)
        })
        .collect()
}

/// Looks a symbol up in sampled values.
pub fn lookup(values: &[(Symbol, f64)]) -> impl Fn(&Symbol) -> f64 + '_ {
    // A map, not a scan: long chains look up hundreds of symbols in every evaluation.
    let map: rustc_hash::FxHashMap<&Symbol, f64> = values.iter().map(|(s, v)| (s, *v)).collect();
    move |s: &Symbol| map.get(s).copied().unwrap_or(f64::NAN)
}

/// Every symbol of a chain (sorted), and those that are angles (in α or θ).
pub fn chain_symbols(chain: &Chain) -> (Vec<Symbol>, Vec<Symbol>) {
    let mut symbols: Vec<Symbol> = Vec::new();
    let mut angles: Vec<Symbol> = Vec::new();
    for l in &chain.links {
        symbols.extend(l.a.symbols());
        symbols.extend(l.d.symbols());
        for f in [&l.alpha, &l.theta] {
            for (s, _) in f.terms() {
                symbols.push(s.clone());
                angles.push(s.clone());
            }
        }
    }
    symbols.sort();
    symbols.dedup();
    (symbols, angles)
}

/// Every symbol of some expressions (`pi` included, which the sampler sets to π), and those
/// that occur inside a sine or cosine (sampled as angles).
pub fn symbols_of<'a>(exprs: impl IntoIterator<Item = &'a Expr>) -> (Vec<Symbol>, Vec<Symbol>) {
    let mut all = Vec::new();
    let mut angles = Vec::new();
    for e in exprs {
        all.extend(e.symbols());
        let mut forms = Vec::new();
        e.angle_forms(&mut forms);
        for f in forms {
            angles.extend(f.terms().iter().map(|(s, _)| s.clone()));
        }
    }
    angles.retain(|s| s.name() != "pi");
    for v in [&mut all, &mut angles] {
        v.sort();
        v.dedup();
    }
    (all, angles)
}
