//! What a problem kind is: its name, its strict input, how it is loaded, derived (and
//! verified) and presented. The registry in [`crate::kinds`] lists the kinds; everything else
//! (the `kind` key's choices, loading, solving, JSON) is generated from that list.
//!
//! What a kind can do beyond being solved: optional capabilities beside [`Kind`], each
//! implemented in the kind's folder (`grade.rs`, `practice.rs`, `code.rs`, `convert.rs`) and
//! declared by [`Kind::capabilities`]. The registry ([`crate::kinds`]) erases their types into
//! methods on [`crate::kinds::Problem`], so that the commands above (grade, practice, codegen,
//! convert) never name a kind.
//!
//! - [`Graded`]: what a student answers (the result each answer form is graded against) and the
//!   kind's named [`Mistake`]s.
//! - [`Practised`]: the kind's practice topics ([`KindTopic`]: a [`TopicDef`], whose parameter
//!   draw writes a problem file, and the part of the kind's result a student writes down).
//! - [`Exported`]: the functions code export writes for a problem.
//! - [`Converted`]: the DH table a convention conversion rewrites, and what else it must keep.

use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::number::Number;
use crate::algebra::poly::Poly;
use crate::algebra::symbol::Symbol;
use crate::kinds::common::practice::Draft;
use crate::kinds::common::rng::Rng;
use crate::kinematics::dh::{Chain, Ends};
use crate::kinematics::dynamics::Body;
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::header::Header;
use crate::solution::{Block, Msg, Outcome, SolveError, Step};
use crate::verify::Verification;
use serde::Serialize;
use serde::de::DeserializeOwned;
use serde_json::Value;

/// A problem kind. The type is the loaded problem; the header (`title`, `statement`) is read
/// once for every kind and handed to [`Kind::present`].
pub(crate) trait Kind: Clone + std::fmt::Debug + Sized + 'static {
    /// The `kind` key of its files.
    const NAME: &'static str;
    /// Whether its files may say `expect = "unreachable"` (a target out of reach on purpose).
    const MAY_BE_UNREACHABLE: bool = false;
    /// The kind's own keys of a file, strict (unknown keys refused); the header's keys are
    /// not seen here.
    type Input: DeserializeOwned;
    /// The derived and verified result: what grading and practice read (typed), and whose
    /// serialization is the `results` of the JSON (what is printed, nothing reads it back).
    type Result: Serialize + Clone;
    /// Checks the input and builds the problem; errors are located in `src`.
    fn load(input: Self::Input, src: &Source) -> Result<Self, Diagnostic>;
    /// Derives the result and verifies it, exactly and numerically.
    fn derive(&self) -> Result<Derivation<Self::Result>, SolveError>;
    /// The worked solution of a derivation: its steps, and what its verification says (the
    /// registry appends that as the page's last step, so a kind cannot forget it or put it
    /// elsewhere).
    fn present(&self, header: &Header, d: &Derivation<Self::Result>) -> Presented;
    /// What else the kind can do (grading, practice, code export, conversion); one line of
    /// its `impl Kind`: `Capabilities::NONE.graded().practised()`.
    fn capabilities() -> Capabilities<Self> {
        Capabilities::NONE
    }
}

/// A kind's worked solution: the steps of the derivation, and the blocks of the verification
/// step, which [`crate::kinds`] appends under its heading as the last step of the page.
#[derive(Clone, Debug)]
pub(crate) struct Presented {
    pub(crate) steps: Vec<Step>,
    pub(crate) verification: Vec<Block>,
}

/// A derived, verified result with what was checked and how it ended.
#[derive(Clone, Debug)]
pub(crate) struct Derivation<R> {
    pub(crate) result: R,
    pub(crate) verification: Verification,
    pub(crate) outcome: Outcome,
}

impl<R> Derivation<R> {
    /// A verified result.
    pub(crate) fn verified(result: R, verification: Verification) -> Derivation<R> {
        Derivation {
            result,
            verification,
            outcome: Outcome::Verified,
        }
    }
}

/// The `impl Kind` of a kind whose folder has the usual parts: `input::Input` read by
/// `input::load`, `derive::derive`, and `page::present` (given the header where the kind's
/// page uses it: `present: with_header`). A kind whose parts differ writes its `impl Kind`.
///
/// ```ignore
/// kind_in_folder! {
///     DhForward, "dh-forward", result: derive::ForwardResult,
///     present: without_header,
///     capabilities: Capabilities::NONE.graded().practised(),
/// }
/// ```
macro_rules! kind_in_folder {
    (
        $ty:ty, $name:literal, result: $result:ty,
        $(may_be_unreachable: $unreachable:literal,)?
        present: $present:ident,
        capabilities: $caps:expr $(,)?
    ) => {
        impl $crate::kinds::kind::Kind for $ty {
            const NAME: &'static str = $name;
            $(const MAY_BE_UNREACHABLE: bool = $unreachable;)?
            type Input = input::Input;
            type Result = $result;

            fn load(
                input: Self::Input,
                src: &$crate::problem::diag::Source,
            ) -> Result<Self, $crate::problem::diag::Diagnostic> {
                input::load(input, src)
            }

            fn derive(
                &self,
            ) -> Result<$crate::kinds::kind::Derivation<Self::Result>, $crate::solution::SolveError>
            {
                derive::derive(self)
            }

            fn present(
                &self,
                header: &$crate::problem::header::Header,
                d: &$crate::kinds::kind::Derivation<Self::Result>,
            ) -> $crate::kinds::kind::Presented {
                kind_in_folder!(@present $present, self, header, d)
            }

            fn capabilities() -> $crate::kinds::kind::Capabilities<Self> {
                use $crate::kinds::kind::Capabilities;
                $caps
            }
        }
    };
    (@present with_header, $s:expr, $h:expr, $d:expr) => {
        page::present($s, $h, $d)
    };
    (@present without_header, $s:expr, $h:expr, $d:expr) => {{
        let _ = $h;
        page::present($s, $d)
    }};
}
pub(crate) use kind_in_folder;

/// A named mistake: the wrong answer a student gets by a known slip. Shared mistakes are
/// declared in `crate::kinds::common::mistakes`, a kind's own in its `grade.rs`; grading and
/// practice name them alike.
#[derive(Clone, Copy, Debug)]
pub struct Mistake {
    /// The kebab-case id (`transposed`).
    pub id: &'static str,
    /// Its place in the order a diagnosis tries the mistakes (the first that explains an answer
    /// names it) and in which practice draws its distractors.
    pub rank: u8,
    /// Made on the answer (its result transformed: a matrix transposed), not on the input (a
    /// mistaken problem file solved).
    pub on_answer: bool,
    /// One sentence a student reads.
    pub explanation: &'static str,
}

impl Mistake {
    /// The kebab-case id.
    pub fn name(self) -> &'static str {
        self.id
    }

    /// One sentence a student reads.
    pub fn explanation(self) -> &'static str {
        self.explanation
    }
}

impl PartialEq for Mistake {
    fn eq(&self, other: &Mistake) -> bool {
        self.id == other.id
    }
}

impl Eq for Mistake {}

/// Rows of SymPy texts: a result as an answer is graded against it.
pub(crate) type Rows = Vec<Vec<String>>;

/// The forms of an answer file (its one key).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum AnswerKey {
    Matrix,
    Inverse,
    Value,
    Point,
    /// The joint torques τ of a dynamics problem.
    Torque,
    /// The gravity vector G of a dynamics problem.
    Gravity,
    /// A trajectory's polynomial coefficients a0, a1, … (one row a segment).
    Coefficients,
    /// A trajectory's q(t), an expression in t (one a segment).
    Position,
}

impl AnswerKey {
    /// Why a problem of `kind` has no result of this form.
    pub(crate) fn missing(self, kind: &str) -> String {
        let what = match self {
            AnswerKey::Matrix => "matrix",
            AnswerKey::Inverse => "inverse (the problem does not ask for it)",
            AnswerKey::Value => "scalar result",
            AnswerKey::Point => "point",
            AnswerKey::Torque => "torque vector",
            AnswerKey::Gravity => "gravity vector",
            AnswerKey::Coefficients => "polynomial coefficients",
            AnswerKey::Position => "position q(t)",
        };
        format!("a {kind} problem has no {what} to grade")
    }
}

/// The exact and floating-point facts of an inverse-kinematics problem that an answer's
/// angles are checked by (forward kinematics, exactly).
pub(crate) struct IkFacts {
    /// The links in the plane (L1, L2[, L3]) or the SCARA's arm (L11, L2).
    pub(crate) lengths: Vec<(Option<Number>, f64)>,
    pub(crate) names: Vec<(String, usize)>,
    pub(crate) target: [Option<Number>; 2],
    /// The end orientation: cos φ, sin φ exactly (three links, the SCARA).
    pub(crate) phi: Option<Option<(Number, Number)>>,
    /// The SCARA's d3, exactly.
    pub(crate) d3: Option<Option<Number>>,
}

/// The names of a result's page that an answer may use beside the symbols of the result: the
/// joint variables, and each abbreviation of the legend with its meaning (SymPy text).
#[derive(Clone, Debug, Default)]
pub(crate) struct PageNames {
    pub(crate) variables: Vec<String>,
    pub(crate) abbreviations: Vec<(String, String)>,
}

/// The solutions of an inverse-kinematics result, as an answer's angles are matched to them.
#[derive(Clone, Debug)]
pub(crate) struct IkSolutions {
    /// Whether the target is in reach.
    pub(crate) reachable: bool,
    /// Each solution: its branch and each joint's value by name, in the joints' order.
    pub(crate) branches: Vec<IkBranch>,
}

/// One solution of an inverse-kinematics result.
#[derive(Clone, Debug)]
pub(crate) struct IkBranch {
    /// The branch's name (`elbow-up`).
    pub(crate) name: String,
    pub(crate) joints: Vec<(String, crate::kinds::ik_steps::JointValue)>,
}

impl IkBranch {
    /// The value of joint `name` in radians (or a length), where it is a number.
    pub(crate) fn value(&self, name: &str) -> Option<f64> {
        self.joints
            .iter()
            .find(|(n, _)| n == name)
            .and_then(|(_, v)| match v {
                crate::kinds::ik_steps::JointValue::Value(x) => Some(*x),
                _ => None,
            })
    }
}

/// Grading: what a student answers and the mistakes that explain a wrong answer.
pub(crate) trait Graded: Kind {
    /// The kind's named mistakes.
    const MISTAKES: &'static [Mistake];
    /// Answered with joint `angles` (inverse kinematics), not a matrix, value or point.
    const ANGLES: bool = false;
    /// The result an answer of form `key` is graded against, as rows of SymPy texts, or why
    /// the kind has none.
    fn target(r: &Self::Result, key: AnswerKey) -> Result<Rows, String>;
    /// Whether a mistaken result's answer (what a student is graded on: the parts of the
    /// result a mistake changes) differs from the right one's, as they are printed.
    fn answer_changed(right: &Self::Result, wrong: &Self::Result) -> bool;
    /// The result with a mistake made on the answer ([`Mistake::on_answer`]), from the right
    /// one; `None` where it does not apply.
    fn mistaken_results(&self, _right: &Self::Result, _m: Mistake) -> Option<Self::Result> {
        None
    }
    /// The problem file (its TOML table) changed by a mistake made on the input; `None` where
    /// it does not apply.
    fn mistaken_file(_t: &mut toml::Table, _m: Mistake) -> Option<()> {
        None
    }
    /// What a mistaken file drops (the notes' answers, which are the right ones).
    fn tidy_mistaken(_t: &mut toml::Table) {}
    /// The results of a mistaken file as the student who makes the mistake writes them, where
    /// the file's own order differs from the student's (a chain reversed in the file numbers
    /// its joints the other way round; the student keeps θ1's column first).
    fn student_order(_wrong: &mut Self::Result, _m: Mistake) {}
    /// The names of the result's page an answer may use (its joint variables and the
    /// abbreviations of its legend); none by default.
    fn page_names(_r: &Self::Result) -> PageNames {
        PageNames::default()
    }
    /// The solutions an answer's angles are matched to (kinds answered with `angles`).
    fn ik_solutions(_r: &Self::Result) -> Option<IkSolutions> {
        None
    }
    /// The facts the angles of an answer are checked by (kinds answered with `angles`).
    fn ik_facts(&self) -> Option<IkFacts> {
        None
    }
    /// Whether an answer's joint values (by the results' joint names) put the problem's
    /// chain at its target, by its forward kinematics; `None` where the kind has no such check
    /// (the planar kinds check by [`Graded::ik_facts`]).
    fn reach(&self, _joints: &[(String, GivenJoint)]) -> Option<Reach> {
        None
    }
}

/// A joint value of an answer, for a forward-kinematics check: an angle in radians with its
/// exact cosine and sine where known, or a length with its exact value where known.
#[derive(Clone, Debug)]
pub(crate) enum GivenJoint {
    Angle {
        rad: f64,
        cos_sin: Option<(Number, Number)>,
    },
    Length {
        value: f64,
        exact: Option<Number>,
    },
}

/// What the forward kinematics of an answer's joint values says: whether they reach the
/// target exactly (`None` where not every value and entry is exact), and how far the pose
/// they give is from it in floating point (the largest entry's difference, relative to the
/// arm's size).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Reach {
    pub(crate) exact: Option<bool>,
    pub(crate) error: f64,
}

/// How a topic's key value is written on a page.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Shown {
    /// A matrix as display math.
    Matrix,
    /// One point inline.
    Point,
    /// Several points inline.
    Points,
    /// The joint angles of each branch.
    Joints,
    /// A matrix under a key (its symbol on the page: `J`) with its `determinant`.
    WithDeterminant {
        matrix: &'static str,
        symbol: &'static str,
    },
    /// One value inline (a scalar, answered as `value = "…"`).
    #[allow(
        dead_code,
        reason = "for a kind whose topic asks for one scalar; no bundled topic does yet, and the \
                  dry run of a new kind (ARCHITECTURE.md) is what showed it was missing"
    )]
    Value,
}

/// A practice topic: one template of problem files and what a student writes down.
#[derive(Debug)]
pub struct TopicDef {
    /// The name, as `--topic` takes it.
    pub name: &'static str,
    /// Its place in the book's practice chapter and in the default set.
    pub rank: u8,
    pub(crate) title: Msg,
    /// What the choices of its questions show.
    pub(crate) subject: Msg,
    /// Draws the parameters and writes the problem file.
    pub(crate) draw: fn(&mut Rng) -> Draft,
    pub(crate) shown: Shown,
    /// The key of the answer file `grade` takes for it (`point`, `matrix`, `angles`, `torque`).
    pub(crate) answer: &'static str,
    /// Whether the questions may be multiple-choice (their key values exact).
    pub(crate) multiple_choice: bool,
    /// The most bytes one question adds to the HTML page of a set (measured, with a margin).
    pub(crate) html_bytes: usize,
}

/// A practice topic of a kind, with what a student writes down, taken from the kind's
/// result (its key value, as a choice shows it and the choices are compared).
pub(crate) struct KindTopic<K: Kind> {
    pub(crate) topic: TopicDef,
    pub(crate) key: fn(&K::Result) -> Value,
}

/// Practice: the kind's topics.
pub(crate) trait Practised: Kind {
    const TOPICS: &'static [KindTopic<Self>];
}

/// One function code export writes: its name's suffix, the matrix symbol of its
/// comments, the matrix and what it returns.
pub(crate) struct ExportFn {
    pub(crate) what: &'static str,
    pub(crate) symbol: &'static str,
    pub(crate) matrix: Matrix<Expr>,
    pub(crate) doc: String,
}

/// What code is written from: the DH chain, its ends and the robot's name.
pub(crate) struct ExportTable<'a> {
    pub(crate) chain: &'a Chain,
    pub(crate) ends: &'a Ends,
    pub(crate) robot: Option<&'a str>,
}

/// What a function of a kind of motion takes beyond the joint values and the parameters, and
/// what it returns.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct Takes {
    /// The joint rates `qd`.
    pub(crate) rates: bool,
    /// The joint accelerations `qdd`.
    pub(crate) accels: bool,
    /// A vector (its matrix n×1), not a matrix.
    pub(crate) vector: bool,
}

/// The inputs of functions of motion (the dynamics) beyond the chain's: the joint rates and
/// accelerations, and the problem's other constants.
pub(crate) struct Motion {
    /// The joint rates, in joint order.
    pub(crate) rates: Vec<Symbol>,
    /// The joint accelerations, in joint order.
    pub(crate) accels: Vec<Symbol>,
    /// The constants beyond the chain's symbols (masses, centres of mass, inertias, gravity),
    /// each with what it is (`mass`).
    pub(crate) constants: Vec<(Symbol, &'static str)>,
    /// What each function (by its suffix) takes and returns.
    pub(crate) takes: fn(&str) -> Takes,
}

/// Code export: functions from the joint values to matrices of closed-form entries (the
/// matrix shape), or one solver from a pose to every joint vector (the solver shape, where
/// [`Exported::SOLVER`] is set).
pub(crate) trait Exported: Kind {
    /// The suffixes of the functions' names, in order.
    const FUNCTIONS: &'static [&'static str];
    /// Whether the export is a solver (inverse kinematics) rather than matrices.
    const SOLVER: bool = false;
    fn table(&self) -> ExportTable<'_>;
    /// The functions of the matrix shape, derived and verified.
    fn functions(&self) -> Result<Vec<ExportFn>, SolveError>;
    /// The program of the solver shape, derived and verified (asked only where
    /// [`Exported::SOLVER`] is set; by default the solver of nothing, with no joint vector).
    fn solver(&self) -> Result<crate::kinds::common::solver::Solver, SolveError> {
        Ok(crate::kinds::common::solver::Solver::new("solver"))
    }
    /// The rates, accelerations and constants the functions take, for a kind of motion;
    /// `None` (the joint values and the chain's symbols only) by default.
    fn motion(&self) -> Option<Motion> {
        None
    }
}

/// A DH table to convert: the chain, its ends, and the links' inertial data where the file
/// has them (they move with the frames).
pub(crate) struct DhTable<'a> {
    pub(crate) chain: &'a Chain,
    pub(crate) ends: &'a Ends,
    pub(crate) bodies: Option<&'a [Body]>,
}

/// What a conversion keeps beyond the end-effector transform, in canonical form.
pub(crate) enum Kept {
    /// A matrix (the Jacobian), by the name a message gives it.
    Matrix(&'static str, Matrix<Poly>),
    /// The joint torques.
    Torques(Vec<Poly>),
}

/// Convention conversion.
pub(crate) trait Converted: Kind {
    /// The file's tables beside `[robot]` that a conversion writes back as they are (an
    /// ik-spatial file's `[target]` and `[values]`): they do not depend on the convention.
    const KEEPS: &'static [&'static str] = &[];
    fn dh_table(&self) -> DhTable<'_>;
    /// What else a converted problem must keep (its Jacobian, its torques).
    fn kept(&self) -> Result<Vec<Kept>, String> {
        Ok(Vec::new())
    }
}

/// The grading of a kind, its types erased.
pub(crate) struct Grading<K: Kind> {
    pub(crate) mistakes: &'static [Mistake],
    pub(crate) angles: bool,
    pub(crate) target: TargetFn<K>,
    pub(crate) answer_changed: fn(&K::Result, &K::Result) -> bool,
    pub(crate) mistaken_results: MistakenFn<K>,
    pub(crate) mistaken_file: fn(&mut toml::Table, Mistake) -> Option<()>,
    pub(crate) tidy_mistaken: fn(&mut toml::Table),
    pub(crate) student_order: fn(&mut K::Result, Mistake),
    pub(crate) ik_facts: fn(&K) -> Option<IkFacts>,
    pub(crate) reach: ReachFn<K>,
    pub(crate) page_names: fn(&K::Result) -> PageNames,
    pub(crate) ik_solutions: fn(&K::Result) -> Option<IkSolutions>,
}

/// The result a kind's answer of a form is graded against.
pub(crate) type TargetFn<K> = fn(&<K as Kind>::Result, AnswerKey) -> Result<Rows, String>;

/// How a kind makes a mistake on a right result.
pub(crate) type MistakenFn<K> =
    fn(&K, &<K as Kind>::Result, Mistake) -> Option<<K as Kind>::Result>;

/// How a kind checks an answer's joint values by its forward kinematics.
pub(crate) type ReachFn<K> = fn(&K, &[(String, GivenJoint)]) -> Option<Reach>;

/// The kind-independent part of a grading.
#[derive(Clone, Copy)]
pub(crate) struct Grader {
    pub(crate) mistakes: &'static [Mistake],
    pub(crate) angles: bool,
    pub(crate) mistaken_file: fn(&mut toml::Table, Mistake) -> Option<()>,
    pub(crate) tidy_mistaken: fn(&mut toml::Table),
}

impl<K: Kind> Grading<K> {
    pub(crate) fn grader(&self) -> Grader {
        Grader {
            mistakes: self.mistakes,
            angles: self.angles,
            mistaken_file: self.mistaken_file,
            tidy_mistaken: self.tidy_mistaken,
        }
    }
}

/// Code export, its types erased.
pub(crate) struct Exporting<K> {
    pub(crate) functions: &'static [&'static str],
    pub(crate) table: for<'a> fn(&'a K) -> ExportTable<'a>,
    pub(crate) derive: fn(&K) -> Result<Vec<ExportFn>, SolveError>,
    /// The solver shape's program, for a kind whose export is a solver.
    pub(crate) solver: Option<SolverFn<K>>,
    pub(crate) motion: fn(&K) -> Option<Motion>,
}

/// How a kind of the solver shape derives its program.
pub(crate) type SolverFn<K> = fn(&K) -> Result<crate::kinds::common::solver::Solver, SolveError>;

/// Convention conversion, its types erased.
pub(crate) struct Converting<K> {
    pub(crate) table: for<'a> fn(&'a K) -> DhTable<'a>,
    pub(crate) kept: fn(&K) -> Result<Vec<Kept>, String>,
    pub(crate) keeps: &'static [&'static str],
}

/// What a kind can do beyond being solved: [`Capabilities::NONE`], and a method a capability
/// that exists only where the kind implements its trait.
pub(crate) struct Capabilities<K: Kind> {
    pub(crate) graded: Option<Grading<K>>,
    pub(crate) topics: &'static [KindTopic<K>],
    pub(crate) exported: Option<Exporting<K>>,
    pub(crate) converted: Option<Converting<K>>,
}

impl<K: Kind> Capabilities<K> {
    /// Nothing beyond being solved.
    pub(crate) const NONE: Capabilities<K> = Capabilities {
        graded: None,
        topics: &[],
        exported: None,
        converted: None,
    };

    /// Answers of the kind are graded.
    pub(crate) fn graded(mut self) -> Self
    where
        K: Graded,
    {
        self.graded = Some(Grading {
            mistakes: K::MISTAKES,
            angles: K::ANGLES,
            target: K::target,
            answer_changed: K::answer_changed,
            mistaken_results: K::mistaken_results,
            mistaken_file: K::mistaken_file,
            tidy_mistaken: K::tidy_mistaken,
            student_order: K::student_order,
            ik_facts: K::ik_facts,
            reach: K::reach,
            page_names: K::page_names,
            ik_solutions: K::ik_solutions,
        });
        self
    }

    /// The kind has practice topics.
    pub(crate) fn practised(mut self) -> Self
    where
        K: Practised,
    {
        self.topics = K::TOPICS;
        self
    }

    /// Its closed form is written as code.
    pub(crate) fn exported(mut self) -> Self
    where
        K: Exported,
    {
        self.exported = Some(Exporting {
            functions: K::FUNCTIONS,
            table: K::table,
            derive: K::functions,
            solver: K::SOLVER.then_some(K::solver),
            motion: K::motion,
        });
        self
    }

    /// Its DH table converts between the conventions.
    pub(crate) fn converted(mut self) -> Self
    where
        K: Converted,
    {
        self.converted = Some(Converting {
            table: K::dh_table,
            kept: K::kept,
            keeps: K::KEEPS,
        });
        self
    }
}
