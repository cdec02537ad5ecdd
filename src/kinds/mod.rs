//! The problem kinds, one folder each, and the registry: the one list of kinds from which the
//! `kind` key's choices, the loaded [`Problem`], loading and solving are generated.
//!
//! A new kind is a folder `src/kinds/<kind>/` with a type that implements `Kind`, one line
//! in `registry!` below and its messages in the catalog.

pub(crate) mod common;
pub(crate) mod hand;
pub(crate) mod ik_steps;
pub(crate) mod kind;
pub(crate) mod space;

pub(crate) use kind::Kind;
pub use kind::{Mistake, TopicDef};

use kind::{
    AnswerKey, DhTable, ExportFn, ExportTable, GivenJoint, Grader, IkFacts, IkSolutions, Kept,
    Motion, PageNames, Reach, Rows,
};

use crate::problem::diag::{Diagnostic, Source};
use crate::problem::header::{self, Header};
use crate::solution::{Msg, Outcome, Solution, SolveError, Step, Words};

/// A loaded problem of kind `K`: the shared header and the kind's own problem.
#[derive(Clone, Debug)]
pub struct Loaded<K> {
    pub(crate) header: Header,
    /// The kind's own problem.
    pub problem: K,
}

/// Loads a file's kind-specific part.
fn load<K: Kind>(header: Header, src: &Source) -> Result<Loaded<K>, Diagnostic> {
    let input: K::Input = header::body(src, K::MAY_BE_UNREACHABLE)?;
    Ok(Loaded {
        header,
        problem: K::load(input, src)?,
    })
}

/// A derived result as the `results` object of the JSON (a result that is no object is put
/// under `result`).
fn results_json<R: serde::Serialize>(
    r: &R,
) -> Result<serde_json::Map<String, serde_json::Value>, SolveError> {
    match serde_json::to_value(r) {
        Ok(serde_json::Value::Object(m)) => Ok(m),
        Ok(other) => {
            let mut m = serde_json::Map::new();
            m.insert("result".into(), other);
            Ok(m)
        }
        Err(e) => Err(SolveError::Results(e)),
    }
}

/// Derives, verifies and presents a problem of kind `K`: its solution, and the typed result
/// the solution's JSON `results` print.
fn solve_kind<K: Kind>(l: &Loaded<K>) -> Result<(Solution, K::Result), SolveError> {
    let d = l.problem.derive()?;
    let presented = l.problem.present(&l.header, &d);
    let mut steps = presented.steps;
    steps.push(Step {
        heading: Words::new(Msg::Verification),
        blocks: presented.verification,
    });
    let results = results_json(&d.result)?;
    let solution = Solution {
        title: l.header.title.clone(),
        kind: K::NAME,
        statement: l.header.statement.clone(),
        steps,
        results,
        verification: d.verification,
        outcome: d.outcome,
    };
    Ok((solution, d.result))
}

/// The registry: `module::Type` of every kind, in the order of the `kind` key's choices.
macro_rules! registry {
    ($($module:ident :: $kind:ident),* $(,)?) => {
        $(pub mod $module;)*

        /// A loaded problem, of one of the registered kinds.
        #[derive(Clone, Debug)]
        pub enum Problem {
            $(
                #[doc = concat!("A problem of the kind `", stringify!($module), "::", stringify!($kind), "`.")]
                $kind(Box<Loaded<$module::$kind>>),
            )*
        }

        /// A derived and verified result, of one of the registered kinds: what grading and
        /// practice read, typed (its JSON, [`Solved::json`], is only what is printed).
        #[derive(Clone, Debug)]
        pub(crate) enum Solved {
            $(
                #[doc = concat!("A result of the kind `", stringify!($module), "::", stringify!($kind), "`.")]
                $kind(Box<<$module::$kind as Kind>::Result>),
            )*
        }

        impl Solved {
            /// The `results` object that `solve --format json` prints.
            pub(crate) fn json(&self) -> Result<serde_json::Map<String, serde_json::Value>, SolveError> {
                match self {
                    $(Solved::$kind(r) => results_json(&**r),)*
                }
            }

            /// The names of the result's page an answer may use (joint variables,
            /// abbreviations).
            pub(crate) fn page_names(&self) -> PageNames {
                match self {
                    $(Solved::$kind(r) => <$module::$kind as Kind>::capabilities().graded.map_or_else(PageNames::default, |g| (g.page_names)(r)),)*
                }
            }

            /// The solutions an answer's angles are matched to, of an inverse-kinematics kind.
            pub(crate) fn ik_solutions(&self) -> Option<IkSolutions> {
                match self {
                    $(Solved::$kind(r) => (<$module::$kind as Kind>::capabilities().graded?.ik_solutions)(r),)*
                }
            }

            /// What a student writes down for the practice topic named `topic`, from this
            /// result (`None` where the result's kind has no such topic).
            pub(crate) fn topic_key(&self, topic: &str) -> Option<serde_json::Value> {
                match self {
                    $(Solved::$kind(r) => (<$module::$kind as Kind>::capabilities().topics.iter())
                        .find(|t| t.topic.name == topic)
                        .map(|t| (t.key)(r)),)*
                }
            }

            /// The result an answer of form `key` is graded against, as rows of SymPy texts,
            /// or why the kind has none.
            pub(crate) fn target(&self, key: AnswerKey) -> Result<Rows, String> {
                match self {
                    $(Solved::$kind(r) => match <$module::$kind as Kind>::capabilities().graded {
                        Some(g) => (g.target)(r, key),
                        None => Err(key.missing(<$module::$kind as Kind>::NAME)),
                    },)*
                }
            }

            /// Whether `wrong`'s answer differs from this result's (a result of another kind
            /// differs).
            pub(crate) fn answer_changed(&self, wrong: &Solved) -> bool {
                match (self, wrong) {
                    $((Solved::$kind(a), Solved::$kind(b)) => <$module::$kind as Kind>::capabilities()
                        .graded
                        .is_none_or(|g| (g.answer_changed)(a, b)),)*
                    _ => true,
                }
            }

            /// A mistaken file's result put in the order of the joints the student writes
            /// (mistake `m` numbers them otherwise in the file).
            pub(crate) fn student_order(&mut self, m: Mistake) {
                match self {
                    $(Solved::$kind(r) => {
                        if let Some(g) = <$module::$kind as Kind>::capabilities().graded {
                            (g.student_order)(r, m);
                        }
                    })*
                }
            }
        }

        /// The kinds, by their `kind` key.
        pub(crate) const KINDS: &[&str] = &[$(<$module::$kind as Kind>::NAME),*];

        /// The kinds whose files may say `expect = "unreachable"`.
        fn may_be_unreachable() -> Vec<&'static str> {
            [$((<$module::$kind as Kind>::NAME, <$module::$kind as Kind>::MAY_BE_UNREACHABLE)),*]
                .into_iter()
                .filter_map(|(name, may)| may.then_some(name))
                .collect()
        }

        /// Loads the kind named `name`, or `None` if there is no such kind.
        fn load_kind(name: &str, header: Header, src: &Source) -> Option<Result<Problem, Diagnostic>> {
            $(
                if name == <$module::$kind as Kind>::NAME {
                    return Some(load::<$module::$kind>(header, src).map(|l| Problem::$kind(Box::new(l))));
                }
            )*
            None
        }

        /// Every named mistake of the kinds, in the order a diagnosis tries them.
        pub(crate) fn all_mistakes() -> &'static [Mistake] {
            static ALL: std::sync::LazyLock<Vec<Mistake>> = std::sync::LazyLock::new(|| {
                let mut all: Vec<Mistake> = Vec::new();
                $(
                    if let Some(g) = <$module::$kind as Kind>::capabilities().graded {
                        for m in g.mistakes {
                            if !all.contains(m) {
                                all.push(*m);
                            }
                        }
                    }
                )*
                all.sort_by_key(|m| m.rank);
                all
            });
            &ALL
        }

        /// Every practice topic of the kinds, in the order of the book's practice chapter.
        pub(crate) fn all_topics() -> &'static [&'static TopicDef] {
            static ALL: std::sync::LazyLock<Vec<&'static TopicDef>> = std::sync::LazyLock::new(|| {
                let mut all: Vec<&'static TopicDef> = Vec::new();
                $(all.extend(<$module::$kind as Kind>::capabilities().topics.iter().map(|t| &t.topic));)*
                all.sort_by_key(|t| t.rank);
                all
            });
            &ALL
        }

        /// The kinds whose closed form code export writes.
        pub(crate) fn exported_kinds() -> Vec<&'static str> {
            let mut v = Vec::new();
            $(
                if <$module::$kind as Kind>::capabilities().exported.is_some() {
                    v.push(<$module::$kind as Kind>::NAME);
                }
            )*
            v
        }

        /// The kinds whose files hold a DH table that converts between the conventions.
        pub(crate) fn converted_kinds() -> Vec<&'static str> {
            let mut v = Vec::new();
            $(
                if <$module::$kind as Kind>::capabilities().converted.is_some() {
                    v.push(<$module::$kind as Kind>::NAME);
                }
            )*
            v
        }

        impl Problem {
            /// How answers to the problem are graded, if they are.
            pub(crate) fn grader(&self) -> Option<Grader> {
                match self {
                    $(Problem::$kind(_) => <$module::$kind as Kind>::capabilities().graded.map(|g| g.grader()),)*
                }
            }

            /// The result with mistake `m` made on the answer, from the right one (`None`
            /// where it does not apply, or `right` is of another kind).
            pub(crate) fn mistaken(&self, right: &Solved, m: Mistake) -> Option<Solved> {
                match (self, right) {
                    $((Problem::$kind(l), Solved::$kind(r)) => {
                        let g = <$module::$kind as Kind>::capabilities().graded?;
                        (g.mistaken_results)(&l.problem, r, m).map(|w| Solved::$kind(Box::new(w)))
                    })*
                    _ => None,
                }
            }

            /// The facts the angles of an answer are checked by.
            pub(crate) fn ik_facts(&self) -> Option<IkFacts> {
                match self {
                    $(Problem::$kind(l) => (<$module::$kind as Kind>::capabilities().graded?.ik_facts)(&l.problem),)*
                }
            }

            /// What the forward kinematics of an answer's joint values says, where the kind
            /// checks them so.
            pub(crate) fn joint_reach(&self, joints: &[(String, GivenJoint)]) -> Option<Reach> {
                match self {
                    $(Problem::$kind(l) => (<$module::$kind as Kind>::capabilities().graded?.reach)(&l.problem, joints),)*
                }
            }

            /// What code is written from, for a kind that code export writes.
            pub(crate) fn export_table(&self) -> Option<ExportTable<'_>> {
                match self {
                    $(Problem::$kind(l) => <$module::$kind as Kind>::capabilities().exported.map(|e| (e.table)(&l.problem)),)*
                }
            }

            /// The suffixes of the names of the functions code export writes.
            pub(crate) fn export_names(&self) -> &'static [&'static str] {
                match self {
                    $(Problem::$kind(_) => <$module::$kind as Kind>::capabilities().exported.map_or(&[], |e| e.functions),)*
                }
            }

            /// The solver code export writes (a kind of the solver shape), derived and verified.
            pub(crate) fn export_solver(&self) -> Option<Result<crate::kinds::common::solver::Solver, SolveError>> {
                match self {
                    $(Problem::$kind(l) => <$module::$kind as Kind>::capabilities().exported.and_then(|e| e.solver).map(|f| f(&l.problem)),)*
                }
            }

            /// Whether code export writes a solver (not matrices) for the problem.
            pub(crate) fn exports_solver(&self) -> bool {
                match self {
                    $(Problem::$kind(_) => <$module::$kind as Kind>::capabilities().exported.is_some_and(|e| e.solver.is_some()),)*
                }
            }

            /// The functions code export writes, derived and verified.
            pub(crate) fn export_functions(&self) -> Option<Result<Vec<ExportFn>, SolveError>> {
                match self {
                    $(Problem::$kind(l) => <$module::$kind as Kind>::capabilities().exported.map(|e| (e.derive)(&l.problem)),)*
                }
            }

            /// The rates, accelerations and constants the exported functions take (a kind of
            /// motion).
            pub(crate) fn export_motion(&self) -> Option<Motion> {
                match self {
                    $(Problem::$kind(l) => <$module::$kind as Kind>::capabilities().exported.and_then(|e| (e.motion)(&l.problem)),)*
                }
            }

            /// The DH table a conversion rewrites.
            pub(crate) fn dh_table(&self) -> Option<DhTable<'_>> {
                match self {
                    $(Problem::$kind(l) => <$module::$kind as Kind>::capabilities().converted.map(|c| (c.table)(&l.problem)),)*
                }
            }

            /// What a conversion keeps beyond the end-effector transform.
            pub(crate) fn kept(&self) -> Option<Result<Vec<Kept>, String>> {
                match self {
                    $(Problem::$kind(l) => <$module::$kind as Kind>::capabilities().converted.map(|c| (c.kept)(&l.problem)),)*
                }
            }

            /// The file's tables beside `[robot]` a conversion writes back as they are.
            pub(crate) fn convert_keeps(&self) -> &'static [&'static str] {
                match self {
                    $(Problem::$kind(_) => <$module::$kind as Kind>::capabilities().converted.map_or(&[], |c| c.keeps),)*
                }
            }

            /// The shared header.
            pub(crate) fn header(&self) -> &Header {
                match self {
                    $(Problem::$kind(l) => &l.header,)*
                }
            }

            /// The `kind` key.
            pub fn kind(&self) -> &'static str {
                match self {
                    $(Problem::$kind(_) => <$module::$kind as Kind>::NAME,)*
                }
            }

            /// Derives and verifies the problem without writing its page: its typed result,
            /// and how it ended.
            pub(crate) fn derive_solved(&self) -> Result<(Solved, Outcome), SolveError> {
                match self {
                    $(Problem::$kind(l) => {
                        let d = l.problem.derive()?;
                        Ok((Solved::$kind(Box::new(d.result)), d.outcome))
                    })*
                }
            }

            /// Derives, verifies and presents the problem (without the audit of what is
            /// printed; [`solve`] adds it): its solution and its typed result.
            pub(crate) fn solve_unaudited(&self) -> Result<(Solution, Solved), SolveError> {
                match self {
                    $(Problem::$kind(l) => solve_kind(l).map(|(s, r)| (s, Solved::$kind(Box::new(r)))),)*
                }
            }
        }
    };
}

registry! {
    dh_forward::DhForward,
    ik_planar::IkPlanar,
    ik_scara::IkScara,
    ik_spatial::IkSpatial,
    jacobian::Jacobian,
    matrix_product::MatrixProduct,
    transform_2d::Transform2d,
    frames_3d::Frames3d,
    rotation_sequence::RotationSequence,
    dynamics::Dynamics,
    trajectory::Trajectory,
}

/// The kind of a DH table alone (the chain, its base and tool frames, nothing asked of it):
/// what `convert` loads a converted table as, to prove it gives the same end effector where
/// the file's own kind refuses the table in the other convention.
pub(crate) const TABLE_ALONE: &str = <dh_forward::DhForward as Kind>::NAME;

/// The names of the registered kinds (their `kind` key), in the registry's order.
pub fn names() -> &'static [&'static str] {
    KINDS
}

impl Problem {
    /// The problem's title, from its header.
    pub fn title(&self) -> &str {
        &self.header().title
    }
}

/// Solves a loaded problem: derives, verifies and writes up the steps. Every expression
/// printed on the way (SymPy text and LaTeX) is read back and proven equal to the result it
/// shows (`crate::print::audit`); a printed text that is not its result fails the
/// verification.
pub fn solve(p: &Problem) -> Result<Solution, SolveError> {
    solve_typed(p).map(|(s, _)| s)
}

/// As [`solve`], with the typed result the solution's `results` print (what grading reads).
pub(crate) fn solve_typed(p: &Problem) -> Result<(Solution, Solved), SolveError> {
    let (solved, audit) = crate::print::audit::scope(|| p.solve_unaudited());
    let (mut solution, typed) = solved?;
    if let Some(m) = audit.mismatches.into_iter().next() {
        return Err(SolveError::Verify(crate::verify::VerifyError::Printed {
            printer: m.printer,
            text: crate::print::audit::shorten(&m.text),
            reason: m.reason,
        }));
    }
    solution.verification.printed = audit.proven;
    Ok((solution, typed))
}

/// Reads and loads a problem file.
pub fn load_file(path: &std::path::Path) -> Result<Problem, Diagnostic> {
    let text = crate::problem::read_problem(path)?;
    parse(&path.display().to_string(), &text)
}

/// Loads a problem from its text; `file` names it in diagnostics.
pub fn parse(file: &str, text: &str) -> Result<Problem, Diagnostic> {
    let src = Source { file, text };
    let name = crate::problem::check_header(&src, KINDS, &may_be_unreachable())?;
    let header = header::read(&src)?;
    match load_kind(&name, header, &src) {
        Some(p) => p,
        None => Err(crate::problem::unknown_kind(&src, 0..0, &name, KINDS)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_kind_near_a_registered_one_is_suggested() {
        // (word, the suggestion)
        let cases: &[(&str, Option<&str>)] = &[
            ("dh-forwards", Some("dh-forward")),
            ("dhforward", Some("dh-forward")),
            ("ik_scara", Some("ik-scara")),
            ("Jacobian", Some("jacobian")),
            ("transform-2d-ops", Some("transform-2d")),
            ("rotation", None),
            ("", None),
        ];
        for (word, want) in cases {
            assert_eq!(crate::problem::nearest(word, KINDS), *want, "{word}");
        }
    }
}
