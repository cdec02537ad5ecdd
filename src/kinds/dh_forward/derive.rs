//! The derivation of a dh-forward problem: each A_i, the product ⁰T_n and the partial products
//! the page shows, every one verified exactly and numerically, and the legend of their
//! abbreviations.

use serde::Serialize;

use crate::algebra::cse::Shared;
use crate::kinds::common::legend::abbreviations;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::poly::Poly;
use crate::kinds::dh_forward::input::DhForward;
use crate::kinds::kind::Derivation;
use crate::kinematics::dh::{Convention, Forward, World};
use crate::print::latex::{Legend, LegendEntry};
use crate::print::sympy::sympy;
use crate::solution::SolveError;
use crate::verify::{share_proven_in, verify_forward, verify_shown, verify_world};

/// Partial products are shown (and so derived and checked) for chains up to this many links.
pub(crate) const SHOW_PARTIALS: usize = 6;

/// The derived pose of the last frame; its JSON is the `results` of the page.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct ForwardResult {
    pub(crate) robot: Option<String>,
    pub(crate) convention: Convention,
    /// T = base·⁰T_n·tool (⁰T_n itself without base and tool frames), row by row, in SymPy
    /// syntax.
    pub(crate) transform: Vec<Vec<String>>,
    /// ⁰T_n with named shared subexpressions, as the page prints it.
    pub(crate) shared: SharedJson,
    /// The joint variables, from the base.
    pub(crate) variables: Vec<String>,
    /// Each abbreviation of the page and its definition in SymPy syntax.
    #[serde(serialize_with = "abbreviations")]
    pub(crate) abbreviations: Vec<LegendEntry>,
    /// The link transforms, the product and its canonical forms.
    #[serde(skip)]
    pub(crate) forward: Forward,
    /// The base and tool matrices and the whole transform T = base·⁰T_n·tool.
    #[serde(skip)]
    pub(crate) world: World,
    /// The partial products ⁰T_2 … ⁰T_{n-1} the page shows (none for long chains).
    #[serde(skip)]
    pub(crate) shown: Vec<Matrix<Expr>>,
    /// The abbreviations of every matrix shown.
    #[serde(skip)]
    pub(crate) legend: Legend,
    /// The shared form itself (its entries proven equal to ⁰T_n's with the names substituted).
    #[serde(skip)]
    pub(crate) shared_form: Shared,
    /// The sum-of-angles identities each product ⁰T_k = ⁰T_{k−1}·A_k pairs its products by
    /// (k from 2; each identity at the first product that uses it), each proven; empty where
    /// the partial products are not shown.
    #[serde(skip)]
    pub(crate) pairings: Vec<Vec<(Expr, Expr)>>,
}

/// The JSON of the shared form: `{"definitions": [{"name", "value"}], "transform": [[…]]}`.
#[derive(Clone, Debug, Serialize)]
pub(crate) struct SharedJson {
    pub(crate) definitions: Vec<Definition>,
    pub(crate) transform: Vec<Vec<String>>,
}

/// One named subexpression: its name and its value in SymPy syntax (may use earlier names).
#[derive(Clone, Debug, Serialize)]
pub(crate) struct Definition {
    pub(crate) name: String,
    pub(crate) value: String,
}

/// The shared form of the end-effector transform T = base·⁰T_n·tool (⁰T_n without frames),
/// proven ([`crate::verify::share_proven_in`]); adds the entries and terms it compared to
/// `verification`.
pub(crate) fn shared_form(
    fwd: &Forward,
    world: &World,
    taken: &[crate::algebra::symbol::Symbol],
    verification: &mut crate::verify::Verification,
) -> Result<Shared, SolveError> {
    let (shared, entries, terms) =
        share_proven_in(world.transform(), &world.canonical_basis, &fwd.basis, taken)?;
    verification.exact_entries += entries;
    verification.canonical_terms += terms;
    Ok(shared)
}

/// The canonical form of an expression of the chain, in its angle basis (for the read-back).
pub(crate) fn canon_in(fwd: &Forward) -> impl Fn(&Expr) -> Result<Poly, String> + '_ {
    |e| fwd.basis.to_basis(e).expand().map_err(|err| err.to_string())
}

/// The SymPy text of the shared form, each definition and entry read back with the
/// definitions substituted and proven equal to its value without names (`t`'s entry, printed
/// as `plain`).
pub(crate) fn shared_json(
    fwd: &Forward,
    t: &Matrix<Expr>,
    s: &Shared,
    plain: &[Vec<String>],
) -> SharedJson {
    let canon = canon_in(fwd);
    let full = s.full_definitions();
    let legend = Legend::default();
    let definitions = s
        .definitions
        .iter()
        .enumerate()
        .map(|(k, (name, value))| {
            let text = sympy(value);
            crate::print::audit::shared_printed("sympy", &text, &legend, &full[..k], &full[k].1, &canon);
            Definition {
                name: name.name().to_string(),
                value: text,
            }
        })
        .collect();
    if s.definitions.is_empty() {
        // No names: the plain form's text.
        return SharedJson {
            definitions,
            transform: plain.to_vec(),
        };
    }
    let transform = s
        .transform
        .to_rows()
        .iter()
        .enumerate()
        .map(|(i, r)| {
            r.iter()
                .enumerate()
                .map(|(j, e)| {
                    let text = sympy(e);
                    crate::print::audit::shared_printed("sympy", &text, &legend, &full, t.get(i, j), &canon);
                    text
                })
                .collect()
        })
        .collect();
    SharedJson {
        definitions,
        transform,
    }
}

impl ForwardResult {
    /// The end-effector transform T = base·⁰T_n·tool in textbook form (⁰T_n when the file
    /// gives no base or tool frame).
    pub(crate) fn world_transform(&self) -> Matrix<Expr> {
        self.world.transform().clone()
    }
}

/// The sum-of-angles identities of each product ⁰T_k = ⁰T_{k−1}·A_k as a student multiplies
/// the textbook forms shown (k from 2 to n): the pairings compaction makes in each entry's row
/// by column, each identity once (at the first product that uses it), each proven exactly and
/// numerically. An identity whose sum the product does not keep (the textbook form grouped
/// its terms otherwise) is not one it used, and is left out.
fn product_pairings(
    links: &[Matrix<Expr>],
    shown: &[Matrix<Expr>],
    transform: &Matrix<Expr>,
) -> Result<Vec<Vec<(Expr, Expr)>>, SolveError> {
    let mut seen = std::collections::BTreeSet::new();
    let mut out = Vec::new();
    for k in 1..links.len() {
        let (left, right) = (if k == 1 { &links[0] } else { &shown[k - 2] }, &links[k]);
        let product = if k + 1 == links.len() { transform } else { &shown[k - 1] };
        let mut kept = Vec::new();
        for e in product.entries() {
            e.angle_forms(&mut kept);
        }
        let kept: std::collections::BTreeSet<_> =
            kept.into_iter().map(|f| f.normalised().0).collect();
        let mut step = Vec::new();
        for i in 0..3 {
            for j in 0..4 {
                let sum = Expr::add(
                    (0..4)
                        .map(|m| Expr::mul(vec![left.get(i, m).clone(), right.get(m, j).clone()]))
                        .collect(),
                );
                for p in crate::algebra::compact::pairings(&sum) {
                    let used = p.sum().is_some_and(|f| kept.contains(&f.normalised().0));
                    if used
                        && seen.insert(p.clone())
                        && let Some(sides) = p.sides()
                    {
                        step.push(sides);
                    }
                }
            }
        }
        crate::verify::identities(&step).map_err(SolveError::Verify)?;
        out.push(step);
    }
    Ok(out)
}

/// Derives and verifies a dh-forward problem.
pub(crate) fn derive(p: &DhForward) -> Result<Derivation<ForwardResult>, SolveError> {
    let chain = &p.chain;
    let fwd = chain.forward().map_err(SolveError::Chain)?;
    let mut verification = verify_forward(chain, &fwd)?;
    let n = chain.links.len();
    let t = fwd.transform();

    let shown: Vec<Matrix<Expr>> = if n <= SHOW_PARTIALS {
        (2..n).map(|i| fwd.partial(i)).collect()
    } else {
        Vec::new()
    };
    // Every matrix the page shows is checked, not only ⁰T_n.
    let numbered: Vec<(usize, Matrix<Expr>)> = shown
        .iter()
        .cloned()
        .enumerate()
        .map(|(k, m)| (k + 2, m))
        .collect();
    verify_shown(chain, &fwd, &numbered, &mut verification)?;
    let world = fwd.world(&p.ends).map_err(SolveError::Chain)?;
    verify_world(chain, &p.ends, &fwd, &world, &mut verification)?;
    let mut all: Vec<&Expr> = t.entries().collect();
    for m in fwd.links.iter().chain(&shown) {
        all.extend(m.entries());
    }
    if !p.ends.is_empty() {
        for m in world.base.iter().chain(&world.tool) {
            all.extend(m.entries());
        }
        all.extend(world.transform().entries());
    }
    let mut taken: Vec<crate::algebra::symbol::Symbol> =
        all.iter().flat_map(|e| e.symbols()).collect();
    taken.extend(chain.variables());
    let pairings = if n <= SHOW_PARTIALS {
        product_pairings(&fwd.links, &shown, t)?
    } else {
        Vec::new()
    };
    let legend = Legend::for_exprs(all);
    let shared = shared_form(&fwd, &world, &taken, &mut verification)?;

    let transform: Vec<Vec<String>> = world
        .transform()
        .to_rows()
        .iter()
        .map(|r| r.iter().map(sympy).collect())
        .collect();
    let result = ForwardResult {
        robot: p.robot.clone(),
        convention: chain.convention,
        shared: shared_json(&fwd, world.transform(), &shared, &transform),
        transform,
        variables: chain
            .variables()
            .iter()
            .map(|v| v.name().to_string())
            .collect(),
        abbreviations: legend.entries(),
        forward: fwd,
        world,
        shown,
        legend,
        shared_form: shared,
        pairings,
    };
    Ok(Derivation::verified(result, verification))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::symbol::Symbol;
    use crate::kinds::Problem;

    /// The PUMA 560's chain, its closed form and the shared form of it.
    fn puma() -> (Forward, Shared) {
        let text = include_str!("../../../problems/robots/41-puma560-modified.toml");
        let Ok(Problem::DhForward(l)) = crate::kinds::parse("puma560-craig.toml", text) else {
            panic!("the PUMA loads");
        };
        let fwd = l.problem.chain.forward().unwrap();
        let taken: Vec<Symbol> = fwd.transform().entries().flat_map(Expr::symbols).collect();
        let shared = crate::algebra::cse::share(fwd.transform(), &taken);
        (fwd, shared)
    }

    /// The shared form with `name` negated in entry (i, j) only.
    fn flipped(s: &Shared, i: usize, j: usize, name: &str) -> Shared {
        let u = Symbol::new(name);
        let minus = [(u.clone(), Expr::Param(u).negate())];
        let mut bad = s.clone();
        let rows = bad
            .transform
            .to_rows()
            .into_iter()
            .enumerate()
            .map(|(a, r)| {
                r.into_iter()
                    .enumerate()
                    .map(|(b, e)| {
                        if (a, b) == (i, j) {
                            crate::algebra::cse::substitute(&e, &minus)
                        } else {
                            e
                        }
                    })
                    .collect()
            })
            .collect();
        bad.transform = Matrix::from_rows(rows);
        bad
    }

    #[test]
    fn the_puma_is_shared_and_proven() {
        let (fwd, shared) = puma();
        assert!(shared.definitions.len() >= 4, "{shared:?}");
        let full = shared.expanded().map(|e| fwd.basis.to_basis(e));
        assert!(crate::verify::exact(&full, &fwd.canonical_basis).is_ok());
        // Each name is used at least twice, and each definition uses earlier names only.
        for (k, (name, value)) in shared.definitions.iter().enumerate() {
            let later: Vec<&Symbol> = shared.definitions[k..].iter().map(|(n, _)| n).collect();
            assert!(value.symbols().iter().all(|s| !later.contains(&s)), "{name:?}");
        }
    }

    #[test]
    fn a_wrong_sign_in_front_of_a_name_fails_the_proof() {
        let (fwd, shared) = puma();
        for (k, (name, _)) in shared.definitions.iter().enumerate() {
            // The first entry that uses the name, with the name's sign flipped there.
            let (i, j) = (0..3)
                .flat_map(|i| (0..4).map(move |j| (i, j)))
                .find(|&(i, j)| shared.transform.get(i, j).symbols().contains(name))
                .unwrap_or_else(|| panic!("{k}: {name:?} is used in the matrix"));
            let bad = flipped(&shared, i, j, name.name());
            let full = bad.expanded().map(|e| fwd.basis.to_basis(e));
            assert!(
                crate::verify::exact(&full, &fwd.canonical_basis).is_err(),
                "{name:?} flipped in ({i}, {j}) still passed"
            );
        }
    }

    #[test]
    fn a_printed_wrong_sign_fails_the_read_back() {
        let (fwd, shared) = puma();
        let t = fwd.transform();
        let canon = canon_in(&fwd);
        let full = shared.full_definitions();
        let legend = Legend::for_exprs(t.entries());
        let e = shared.transform.get(0, 0);
        let ((), audit) = crate::print::audit::scope(|| {
            let text = crate::print::sympy::sympy(e);
            let tex = crate::print::latex::latex(e, crate::print::latex::Notation::Compact, &legend);
            assert!(text.contains(" - ") && tex.contains(" - "), "{text} / {tex}");
            // Right, then the same text with its minus read as a plus.
            for (printer, text) in [("sympy", text), ("latex", tex)] {
                crate::print::audit::shared_printed(printer, &text, &legend, &full, t.get(0, 0), &canon);
                let wrong = text.replacen(" - ", " + ", 1);
                crate::print::audit::shared_printed(printer, &wrong, &legend, &full, t.get(0, 0), &canon);
            }
            // A definition printed with its sign flipped.
            let (k, value) = (1, &shared.definitions[1].1);
            let text = crate::print::sympy::sympy(value);
            let wrong = format!("-({text})");
            crate::print::audit::shared_printed("sympy", &text, &legend, &full[..k], &full[k].1, &canon);
            crate::print::audit::shared_printed("sympy", &wrong, &legend, &full[..k], &full[k].1, &canon);
        });
        // The plain audits of the printers and the three right texts pass; the three wrong fail.
        assert_eq!(audit.mismatches.len(), 3, "{:?}", audit.mismatches);
        assert!(audit.mismatches.iter().all(|m| m.reason.contains("different value")));
        assert_eq!(audit.proven, 6);
    }
}
