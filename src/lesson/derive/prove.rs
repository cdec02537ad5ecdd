//! Proving a claim: its sides compared exactly (canonical forms), then evaluated again at
//! sampled values in floating point and compared with the printed result.

use super::float::Floats;
use super::*;

/// The factors of a product as it multiplies them: a 3×3 rotation next to a 4×4 transform is
/// lifted to [[R, 0], [0, 1]] (the running product of rotations before a 4×4 factor, or a
/// rotation after one), and shown so.
pub(super) fn lift_shown(factors: &mut [Shown]) {
    let mut running: Option<(usize, usize)> = None;
    for k in 0..factors.len() {
        if factors[k].scalar {
            continue;
        }
        let shape = factors[k].shown.shape();
        running = Some(match running {
            None => shape,
            Some((3, 3)) if shape.0 == 4 => {
                for f in factors[..k].iter_mut().filter(|f| !f.scalar) {
                    f.shown = homogeneous(&f.shown, None);
                }
                (4, shape.1)
            }
            Some((r, 4)) if shape == (3, 3) => {
                factors[k].shown = homogeneous(&factors[k].shown, None);
                (r, 4)
            }
            Some((r, _)) => (r, shape.1),
        });
    }
}

impl Deriver<'_> {
    /// The numeric check of a statement's sides against its printed result, and the formula.
    pub(super) fn prove(
        &self,
        st: &Located,
        sides: &[Ast],
        value: &Value,
        leaves: &[Expr],
    ) -> Result<Formula, Failure> {
        // Compaction, the read-back of its form and the page's writing grow with the terms of
        // the value: charged before.
        let terms: usize = value.exact.entries().map(Poly::len).sum();
        budget::charge((terms as u64).saturating_mul(budget::COMPACT_TERM))
            .map_err(|s| too_large(self.src, &st.span, &s.to_string()))?;
        let result = value.exact.compact();
        // The printed result expands to the canonical form it was compacted from.
        for i in 0..result.rows() {
            for j in 0..result.cols() {
                let p = result
                    .get(i, j)
                    .expand()
                    .map_err(|t| too_large(self.src, &st.span, &t.to_string()))?;
                if &p != value.exact.get(i, j) {
                    return Err(Failure::False(self.src.error(
                        st.span.clone(),
                        format!("exact check failed: the printed result at entry ({}, {}) does not expand to the derived value (a bug)", i + 1, j + 1),
                    )));
                }
            }
        }
        let (symbols, angles) = symbols_of(leaves.iter());
        let samples = if symbols.iter().all(|s| s.name() == "pi") {
            1
        } else {
            SAMPLES
        };
        // The numeric check evaluates the printed result at every sample (exactly where f64
        // cancels): charged before.
        let cost: u64 = result.entries().map(Expr::eval_cost).sum();
        budget::charge(
            cost.saturating_mul(samples as u64)
                .saturating_mul(budget::EVAL_NODE),
        )
        .map_err(|s| too_large(self.src, &st.span, &s.to_string()))?;
        let mut rng = Sampler::new(0x6c65_7373_6f6e_7321);
        for _ in 0..samples {
            let values = sample_values(&symbols, &angles, &mut rng);
            let value_of = lookup(&values);
            let printed = crate::verify::models::dmatrix(&result, &value_of);
            let mut memo = Floats::default();
            for side in sides {
                memo.peak = 0.0;
                let numeric = self.float(side, &self.subs, &value_of, &mut memo)?;
                // A value beyond floating point cannot be checked numerically: bad input.
                if printed.iter().any(|x| !x.is_finite())
                    || numeric.0.iter().any(|x| x.is_infinite())
                    || memo.peak.is_infinite()
                {
                    return Err(Failure::Input(self.src.error(
                        side.span.clone(),
                        format!(
                            "a value is out of range for the numeric check: `{}` at the sampled values is beyond the range of floating point (±1.8e308)",
                            crate::print::audit::shorten(&self.written(side)),
                        ),
                    ).hint("use smaller values in `with`, or a smaller power")));
                }
                let (error, row, col) = if numeric.0.shape() == printed.shape() {
                    matrix_difference(&printed, &numeric.0, memo.peak)
                } else {
                    (f64::INFINITY, 0, 0)
                };
                if error.is_nan() || error > TOLERANCE {
                    let at: Vec<String> = values
                        .iter()
                        .map(|(s, v)| format!("{s} = {}", crate::print::numbers::fixed(*v, 6)))
                        .collect();
                    let d = self
                        .src
                        .error(
                            side.span.clone(),
                            format!(
                                "numeric check failed: at entry ({}, {}) the printed result is {} but `{}` evaluates to {} in floating point",
                                row + 1,
                                col + 1,
                                printed.get((row, col)).copied().unwrap_or(f64::NAN),
                                crate::print::audit::shorten(&self.written(side)),
                                numeric.0.get((row, col)).copied().unwrap_or(f64::NAN),
                            ),
                        )
                        .hint(format!("at the sampled values {}", at.join(", ")));
                    return Err(Failure::False(d));
                }
            }
        }
        let factors = match &sides[0].node {
            Node::Product(fs) if !value.scalar && fs.iter().all(|(d, _)| !d) => {
                let mut out = Vec::new();
                let mut ok = true;
                for (_, f) in fs {
                    match self.exact_quiet(f) {
                        Some(v) => out.push(Shown {
                            scalar: v.scalar,
                            shown: v.shown(),
                        }),
                        None => ok = false,
                    }
                }
                lift_shown(&mut out);
                ok.then_some(out)
            }
            _ => None,
        };
        let readings = sides
            .iter()
            .map(|side| {
                if !self.pure(side) {
                    return (None, None);
                }
                let read = |substituted: bool| {
                    self.scalar_ast(side, substituted)
                        .ok()
                        .and_then(|a| lower_value(&a).ok())
                };
                (
                    read(false),
                    (!self.subs.is_empty()).then(|| read(true)).flatten(),
                )
            })
            .collect();
        // With values given, the sines and cosines of the angles they make are special
        // values a student writes down (cos 45° = √2/2): each, by where it is written.
        let mut specials = Vec::new();
        if !self.subs.is_empty() {
            for side in sides.iter().filter(|x| self.pure(x)) {
                self.specials(side, &mut specials);
            }
        }
        Ok(Formula {
            readings,
            specials,
            name: None,
            sides: sides.to_vec(),
            subs: self.shown_subs.clone(),
            factors,
            result,
            scalar: value.scalar,
            samples,
        })
    }

    /// The sine or cosine calls of a part whose angle the `with` makes a constant with an exact
    /// value: (where the call starts, its value).
    pub(super) fn specials(&self, a: &Ast, out: &mut Vec<(usize, Expr)>) {
        match &a.node {
            Node::Call { name, args, .. } if matches!(name.as_str(), "sin" | "cos") => {
                if let [arg] = args.as_slice()
                    && let Ok(ast) = self.scalar_ast(&arg.value, true)
                    && let Ok(f) = lower_angle(&ast)
                    && f.is_constant()
                {
                    let e = if name == "cos" {
                        Expr::cos(&f)
                    } else {
                        Expr::sin(&f)
                    };
                    if matches!(e, Expr::Num(_)) {
                        out.push((a.span.start, e));
                    }
                }
            }
            Node::Call { args, .. } => args.iter().for_each(|x| self.specials(&x.value, out)),
            Node::Neg(x) | Node::Group(x) | Node::Transpose(x) => self.specials(x, out),
            Node::Sum(v) | Node::Product(v) => v.iter().for_each(|(_, x)| self.specials(x, out)),
            Node::Pow(x, y) => {
                self.specials(x, out);
                self.specials(y, out);
            }
            Node::Matrix(rows) => rows.iter().flatten().for_each(|x| self.specials(x, out)),
            Node::Num | Node::Name(_) => {}
        }
    }

    /// A factor evaluated again for its written-out form (it was evaluated once already).
    pub(super) fn exact_quiet(&self, a: &Ast) -> Option<Value> {
        let mut again = Deriver {
            src: self.src,
            text: self.text,
            lets: std::rc::Rc::clone(&self.lets),
            horizon: self.horizon,
            subs: self.subs.clone(),
            shown_subs: Vec::new(),
            leaves: Vec::new(),
            memo: BTreeMap::new(),
        };
        again.exact(a).ok()
    }

    /// A part as written, on one line (a continued statement's lines joined, comments dropped).
    pub(super) fn written(&self, a: &Ast) -> String {
        self.text[a.span.clone()]
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ")
    }
}
