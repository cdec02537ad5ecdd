//! Practice question sets: every question's problem solves to its answer and is verified, the
//! choices are distinct with one right, each wrong choice is what its named mistake gives, the
//! set depends on its seed only, and bad flags are refused.

use std::collections::BTreeMap;

use kinematex::grade::mistake::{Mistake, mistaken_problem};
use kinematex::practice::{self, Options, PracticeSet, Question, Topic, same_value};
use serde_json::Value;

use crate::common::{root, run, temp_problem};

/// The questions of a seed: 1,000, every topic in turn (100 a topic).
fn set(seed: u64) -> PracticeSet {
    practice::generate(&Options {
        topics: Vec::new(),
        count: 1000,
        seed,
    })
    .unwrap_or_else(|e| panic!("seed {seed}: {e}"))
}

/// The three seeds of the acceptance test, generated once for every test of this file.
fn sets() -> &'static [PracticeSet] {
    static SETS: std::sync::OnceLock<Vec<PracticeSet>> = std::sync::OnceLock::new();
    SETS.get_or_init(|| [1, 2, 3].into_iter().map(set).collect())
}

/// Runs `check` on every question of the sets `seeds` (of [`sets`]), on every core (the checks
/// are independent; a debug build takes minutes on one core), and sums what each returns.
///
/// The acceptance test (every question solves to its answer and is verified) takes the three
/// seeds; each check that solves or renders the questions again for what they show takes one
/// seed of its own, 1,000 questions (100 a topic): its choices' mistakes the first, its page's
/// bound the second.
fn each_question(
    seeds: std::ops::Range<usize>,
    check: impl Fn(&PracticeSet, &Question) -> BTreeMap<String, usize> + Sync,
) -> BTreeMap<String, usize> {
    let all: Vec<(&PracticeSet, &Question)> = sets()[seeds]
        .iter()
        .flat_map(|s| s.questions.iter().map(move |q| (s, q)))
        .collect();
    let parts = crate::common::on_every_core(&all, |(s, q)| check(s, q));
    let mut total = BTreeMap::new();
    for part in parts {
        for (k, n) in part {
            *total.entry(k).or_default() += n;
        }
    }
    total
}

fn load(q: &Question) -> kinematex::Problem {
    kinematex::parse(&format!("{}.toml", q.id), &q.problem)
        .unwrap_or_else(|d| panic!("{}: {d}\n{}", q.id, q.problem))
}

#[test]
fn every_question_of_three_seeds_solves_to_its_answer_and_is_verified() {
    let tally = each_question(0..3, |s, q| {
        // `kinematex solve` of the problem: loaded, derived, verified exactly and
        // numerically, every printed text read back and proven.
        let solution = kinematex::solve(&load(q))
            .unwrap_or_else(|e| panic!("seed {} {}: {e}\n{}", s.seed, q.id, q.problem));
        assert_eq!(
            solution.outcome,
            kinematex::Outcome::Verified,
            "{}",
            q.problem
        );
        assert_eq!(solution.results, q.answer, "{}", q.problem);
        let v = &solution.verification;
        assert!(v.exact_entries > 0, "{}: nothing proven exactly", q.problem);
        assert!(
            v.numeric_samples > 0,
            "{}: nothing checked numerically",
            q.problem
        );
        assert!(v.printed > 0, "{}: nothing read back", q.problem);
        let mut t = BTreeMap::new();
        t.insert(q.topic.name().to_string(), 1);
        t.insert(
            "multiple-choice".to_string(),
            usize::from(q.choices.is_some()),
        );
        t
    });
    for s in sets() {
        assert_eq!(s.questions.len(), 1000);
    }
    // Each set of 1000 takes the topics in turn: ⌊1000/k⌋ or ⌈1000/k⌉ questions a topic.
    let k = Topic::all().len();
    let fewest = 3 * (1000 / k);
    for t in Topic::all() {
        let got = tally.get(t.name()).copied().unwrap_or(0);
        assert!(
            (fewest..=fewest + 3).contains(&got),
            "{}: {got} questions",
            t.name()
        );
    }
    eprintln!("questions by topic: {tally:?}");
    // About half of the questions of the topics with exact answers are multiple-choice.
    let mc = tally["multiple-choice"];
    assert!(mc > 1000, "{mc} multiple-choice questions");
}

/// Whether a choice shows a value: the same exactly, or each entry that differs a decimal that
/// is the value rounded to its places.
fn shows(value: &Value, shown: &Value) -> bool {
    match (value, shown) {
        (Value::String(v), Value::String(s)) => {
            same_value(value, shown)
                || s.parse::<f64>().is_ok_and(|x| {
                    let places = s.split('.').nth(1).map_or(0, str::len) as i32;
                    kinematex::algebra::lower::printed_value(v).is_ok_and(|e| {
                        (e.eval(&|_| 0.0) - x).abs() <= 0.5 * 10f64.powi(-places) + 1e-12
                    })
                })
        }
        (Value::Array(a), Value::Array(b)) => {
            a.len() == b.len() && a.iter().zip(b).all(|(x, y)| shows(x, y))
        }
        (Value::Object(a), Value::Object(b)) => {
            a.len() == b.len() && a.iter().all(|(k, x)| b.get(k).is_some_and(|y| shows(x, y)))
        }
        _ => value == shown,
    }
}

#[test]
fn choices_are_distinct_one_is_right_and_each_mistake_gives_its_value() {
    let tally = each_question(0..1, |_, q| {
        let mut t = BTreeMap::new();
        let Some((choices, correct)) = &q.choices else {
            return t;
        };
        assert!(q.topic.multiple_choice());
        assert!((2..=4).contains(&choices.len()), "{}", q.problem);
        let right: Vec<usize> = (0..choices.len())
            .filter(|i| choices[*i].mistake.is_none())
            .collect();
        assert_eq!(right, vec![*correct], "{}", q.problem);
        // The right answer, exactly or (where the choices are written in decimals) rounded to
        // its places, its exact value kept for the answer page.
        let key = q.key.clone();
        let c = &choices[*correct];
        assert!(
            shows(&key, &c.value),
            "{}: {} is not {key}",
            q.problem,
            c.value
        );
        assert!(
            same_value(c.exact.as_ref().unwrap_or(&c.value), &key),
            "{}: the exact answer kept is not {key}",
            q.problem
        );
        for (i, a) in choices.iter().enumerate() {
            for b in &choices[i + 1..] {
                assert!(
                    !same_value(&a.value, &b.value),
                    "{}: two choices are equal: {} and {}",
                    q.problem,
                    a.text,
                    b.text
                );
            }
        }
        let p = load(q);
        for c in choices.iter().filter(|c| c.mistake.is_some()) {
            let name = c.mistake.unwrap();
            let m = Mistake::from_name(name).unwrap_or_else(|| panic!("a named mistake: {name}"));
            // The mistaken problem file, solved as `kinematex solve` solves it, gives the
            // choice; where the mistake is no input, its result form does.
            let got = match mistaken_problem(&q.problem, &p, m) {
                Some(text) => {
                    *t.entry("from a file".to_string()).or_default() += 1;
                    let wrong = kinematex::parse("mistaken.toml", &text)
                        .unwrap_or_else(|d| panic!("{d}\n{text}"));
                    (q.topic.file_key(m, &wrong)).unwrap_or_else(|e| panic!("{e}\n{text}"))
                }
                None => (q.topic.mistaken_key(&p, m)).unwrap_or_else(|| panic!("{name} applies")),
            };
            // Of the answer's shape, and its value (a decimal to its places).
            assert!(
                shows(&got, &c.value),
                "{}: the mistake {name} gives {got}, the choice says {}",
                q.problem,
                c.value
            );
            *t.entry(name.to_string()).or_default() += 1;
        }
        t
    });
    eprintln!("distractors by mistake: {tally:?}");
    // Of a seed's 1,000 questions, about 500 have choices.
    // The distractors come from several mistakes, most from mistaken problem files.
    for name in [
        "transposed",
        "clockwise",
        "reversed-order",
        "degrees-as-radians",
    ] {
        assert!(
            tally.get(name).is_some_and(|n| *n > 10),
            "{name}: {tally:?}"
        );
    }
    assert!(
        tally.get("from a file").is_some_and(|n| *n > 500),
        "{tally:?}"
    );
}

#[test]
fn the_cli_solves_a_question_to_its_answer() {
    // One question of every topic, through `kinematex solve --format json`.
    let s = practice::generate(&Options {
        topics: Vec::new(),
        count: Topic::all().len(),
        seed: 5,
    })
    .unwrap();
    for q in &s.questions {
        let (_dir, path) = temp_problem("q.toml", q.problem.as_bytes());
        let out = run(&["solve", path.to_str().unwrap(), "--format", "json"]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let mut doc: serde_json::Map<String, Value> =
            serde_json::from_slice(&out.stdout).expect("JSON");
        for k in ["title", "kind", "verification"] {
            doc.remove(k);
        }
        assert_eq!(doc, q.answer, "{}", q.problem);
    }
}

#[test]
fn the_json_has_the_documented_schema() {
    let out = run(&[
        "practice", "--count", "20", "--seed", "11", "--format", "json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: Value = serde_json::from_slice(&out.stdout).unwrap();
    let keys = |v: &Value| -> Vec<String> { v.as_object().unwrap().keys().cloned().collect() };
    assert_eq!(keys(&doc), ["seed", "questions"]);
    assert_eq!(doc["seed"], 11);
    let qs = doc["questions"].as_array().unwrap();
    assert_eq!(qs.len(), 20);
    let s = practice::generate(&Options {
        topics: Vec::new(),
        count: 20,
        seed: 11,
    })
    .unwrap();
    for (v, q) in qs.iter().zip(&s.questions) {
        assert_eq!(
            keys(v),
            [
                "id",
                "topic",
                "statement",
                "problem",
                "answer",
                "choices",
                "correct"
            ]
        );
        assert_eq!(v["id"], q.id.as_str());
        assert_eq!(v["topic"], q.topic.name());
        assert_eq!(v["problem"], q.problem.as_str());
        assert_eq!(v["answer"], Value::Object(q.answer.clone()));
        match &q.choices {
            None => {
                assert!(v["choices"].is_null() && v["correct"].is_null());
            }
            Some((cs, i)) => {
                assert_eq!(v["correct"], *i);
                for (c, want) in v["choices"].as_array().unwrap().iter().zip(cs) {
                    assert_eq!(keys(c), ["text", "value", "mistake", "answer"]);
                    assert_eq!(c["answer"], want.answer);
                    assert_eq!(c["text"], want.text.as_str());
                    assert_eq!(c["mistake"], serde_json::json!(want.mistake));
                }
            }
        }
    }
}

#[test]
fn a_seed_gives_the_same_set_and_another_seed_another() {
    let args = |seed: &'static str| {
        [
            "practice", "--count", "25", "--seed", seed, "--format", "json",
        ]
    };
    let a = run(&args("7"));
    let b = run(&args("7"));
    let c = run(&args("8"));
    assert!(a.status.success() && c.status.success());
    assert_eq!(a.stdout, b.stdout, "the same seed, byte for byte");
    assert_ne!(a.stdout, c.stdout);
    // The Markdown too, with its worked solutions.
    let m1 = run(&[
        "practice",
        "--topic",
        "forward-2r",
        "--count",
        "2",
        "--seed",
        "3",
    ]);
    let m2 = run(&[
        "practice",
        "--topic",
        "forward-2r",
        "--count",
        "2",
        "--seed",
        "3",
    ]);
    assert!(m1.status.success());
    assert_eq!(m1.stdout, m2.stdout);
    let md = String::from_utf8(m1.stdout).unwrap();
    assert!(md.contains("# Answer key") && md.contains("### Practice: forward kinematics"));
}

#[test]
fn topics_choose_the_questions_in_turn() {
    let out = run(&[
        "practice",
        "--topic",
        "ik-2r",
        "--topic",
        "matrix-product",
        "--count",
        "5",
        "--format",
        "json",
    ]);
    assert!(out.status.success());
    let doc: Value = serde_json::from_slice(&out.stdout).unwrap();
    let topics: Vec<&str> = (doc["questions"].as_array().unwrap().iter())
        .map(|q| q["topic"].as_str().unwrap())
        .collect();
    assert_eq!(
        topics,
        [
            "ik-2r",
            "matrix-product",
            "ik-2r",
            "matrix-product",
            "ik-2r"
        ]
    );
    // Inverse kinematics answers are floating-point angles: numerical-answer questions.
    for q in doc["questions"].as_array().unwrap() {
        if q["topic"] == "ik-2r" {
            assert!(q["choices"].is_null());
        }
    }
}

#[test]
fn html_is_one_standalone_page() {
    let out = run(&[
        "practice",
        "--topic",
        "transform-2d",
        "--count",
        "2",
        "--format",
        "html",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let html = String::from_utf8(out.stdout).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>") || html.starts_with("<!doctype html>"));
    assert!(html.contains("<math") && html.contains("<svg"));
}

#[test]
fn every_question_fits_in_the_html_bound_of_its_topic() {
    // The bound of a set's page, known before a question is made, holds for every question of
    // a seed (another than those the bounds were measured on), and for a page.
    let empty = PracticeSet {
        seed: 1,
        topics: Vec::new(),
        questions: Vec::new(),
    };
    let page = |set: &PracticeSet| practice::html(set, kinematex::Lang::En).expect("a page");
    let base = page(&empty).len();
    assert!(base <= practice::HTML_PAGE_BYTES, "{base}");
    let over = each_question(1..2, |s, q| {
        let one = PracticeSet {
            seed: s.seed,
            topics: vec![q.topic],
            questions: vec![q.clone()],
        };
        let bytes = page(&one).len() - base;
        let bound = practice::html_question_bytes(q.topic);
        if bytes > bound {
            [(
                format!(
                    "{} {} of seed {}: {bytes} > {bound}",
                    q.topic.name(),
                    q.id,
                    s.seed
                ),
                1,
            )]
            .into()
        } else {
            BTreeMap::new()
        }
    });
    assert!(over.is_empty(), "{over:?}");
    let first: Vec<Question> = sets()[0].questions[..100].to_vec();
    let bound = practice::HTML_PAGE_BYTES
        + first
            .iter()
            .map(|q| practice::html_question_bytes(q.topic))
            .sum::<usize>();
    let set = PracticeSet {
        questions: first,
        ..sets()[0].clone()
    };
    assert!(page(&set).len() <= bound);
}

#[test]
fn bad_flags_are_refused_with_exit_2() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["practice", "--topic", "forward2r"],
            "did you mean `forward-2r`?",
        ),
        (
            &["practice", "--topic", "nothing-like-it"],
            "expected: one of matrix-product",
        ),
        (&["practice", "--count", "0"], "from 1 to 10000"),
        (&["practice", "--count", "10001"], "from 1 to 10000"),
        (&["practice", "--count", "many"], "invalid value"),
        (&["practice", "--seed", "-1"], "unexpected argument"),
        (&["practice", "--format", "pdf"], "invalid value"),
        (
            &["practice", "--topics", "dh-forward"],
            "unexpected argument",
        ),
    ];
    for (args, says) in cases {
        let out = run(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?}");
    }
    // The help lists every topic.
    let help = run(&["practice", "--help"]);
    assert!(help.status.success());
    let text = String::from_utf8_lossy(&help.stdout).replace('\n', " ");
    for t in Topic::all() {
        assert!(text.contains(t.name()), "{} in --help", t.name());
    }
}

#[test]
fn the_committed_book_has_a_set_a_topic_and_every_question_links_to_its_answer() {
    let dir = root().join("book/practice");
    for t in Topic::all() {
        let set = std::fs::read_to_string(dir.join(format!("{}.md", t.name())))
            .unwrap_or_else(|e| panic!("{}: {e}", t.name()));
        let questions = set.matches("\n## Question ").count();
        assert!(questions > 0);
        for n in 1..=questions {
            let link = format!("]({}-{n}.md)", t.name());
            assert!(
                set.contains(&link),
                "{}: question {n} links to its answer",
                t.name()
            );
            let answer = std::fs::read_to_string(dir.join(format!("{}-{n}.md", t.name()))).unwrap();
            assert!(
                answer.contains(&format!("]({}.md)", t.name())),
                "back to the set"
            );
            assert!(
                answer.contains("**Answer"),
                "{}-{n} states the answer",
                t.name()
            );
        }
    }
}

/// The choices of each question of the committed book's practice sets, as the set page shows
/// them (Markdown with math), with the `choices` lines of its answer form (TOML).
fn book_choices() -> Vec<(String, Vec<String>, Vec<String>)> {
    let dir = root().join("book/practice");
    let mut out = Vec::new();
    for t in Topic::all() {
        let set = std::fs::read_to_string(dir.join(format!("{}.md", t.name()))).unwrap();
        for (n, q) in set.split("\n## Question ").skip(1).enumerate() {
            let Some(from) = q.find("\n**(a)**") else {
                continue;
            };
            let end = q.find("\n**Check your answer").expect("the grade block");
            let shown: Vec<String> = q[from..end]
                .split("\n**(")
                .skip(1)
                .map(|c| c.split_once(")**").expect("a letter").1.trim().to_string())
                .collect();
            let form = q[end..].split("```toml\n").nth(2).expect("the answer form");
            let lines: Vec<String> = form
                .lines()
                .take_while(|l| *l != "]")
                .filter(|l| l.starts_with("  {"))
                .map(str::to_string)
                .collect();
            assert_eq!(lines.len(), shown.len(), "{} question {}", t.name(), n + 1);
            out.push((format!("{} question {}", t.name(), n + 1), shown, lines));
        }
    }
    assert!(out.len() > 10, "{} multiple-choice questions", out.len());
    out
}

/// No choice of the committed book gives itself away: every angle has a unit and a cosine of
/// a number is evaluated as the answer's are, every homogeneous 4×4 ends with 0 0 0 1, no two
/// choices of a question read the same.
#[test]
fn the_committed_books_choices_give_nothing_away() {
    for (at, shown, lines) in book_choices() {
        for (i, c) in shown.iter().enumerate() {
            for f in ["\\cos\\left(", "\\sin\\left("] {
                for arg in c.split(f).skip(1) {
                    let arg = &arg[..arg.find("\\right)").unwrap_or(arg.len())];
                    let bare = arg
                        .trim_start_matches('-')
                        .chars()
                        .all(|ch| ch.is_ascii_digit() || ch == '.' || ch == ' ')
                        || arg
                            .replace("\\thinspace \\mathrm{rad}", "")
                            .trim()
                            .parse::<f64>()
                            .is_ok();
                    assert!(
                        !bare,
                        "{at}: choice {i} shows a trigonometric value of a number, {arg}: {c}"
                    );
                }
            }
            // The answer form's line of this choice: each angle in a cosine or sine has a unit.
            let line = &lines[i];
            for f in ["cos(", "sin("] {
                for arg in line.split(f).skip(1) {
                    let arg = &arg[..arg.find(')').unwrap_or(arg.len())];
                    for term in arg
                        .split([' ', '+', '-', '*', '('])
                        .filter(|w| !w.is_empty())
                    {
                        let number = term.chars().next().is_some_and(|ch| ch.is_ascii_digit());
                        assert!(
                            !number
                                || term.ends_with("rad")
                                || term.ends_with("deg")
                                || term.contains("pi"),
                            "{at}: choice {i}'s answer has an angle without a unit: {line}"
                        );
                    }
                }
            }
            // A 4×4 (a homogeneous transform) ends with the row 0 0 0 1.
            if let Some(m) = c.split("\\begin{bmatrix}\n").nth(1) {
                let rows: Vec<&str> = m
                    .split("\n\\end{bmatrix}")
                    .next()
                    .unwrap()
                    .split(" \\\\\n")
                    .collect();
                if rows.len() == 4 && rows.iter().all(|r| r.split(" & ").count() == 4) {
                    assert_eq!(rows[3].trim(), "0 & 0 & 0 & 1", "{at}: choice {i}: {c}");
                }
            }
            if line.starts_with("  { matrix = [[") {
                let table: toml::Table = toml::from_str(
                    line.trim()
                        .trim_end_matches(|ch| ch != '}')
                        .trim_start_matches("{ ")
                        .trim_end_matches('}'),
                )
                .expect("TOML");
                let rows = table["matrix"].as_array().unwrap();
                if rows.len() == 4 && rows.iter().all(|r| r.as_array().unwrap().len() == 4) {
                    let last: Vec<&str> = rows[3]
                        .as_array()
                        .unwrap()
                        .iter()
                        .map(|e| e.as_str().unwrap())
                        .collect();
                    assert_eq!(last, ["0", "0", "0", "1"], "{at}: choice {i}: {line}");
                }
            }
            for (j, d) in shown.iter().enumerate().skip(i + 1) {
                assert_ne!(c, d, "{at}: choices {i} and {j} read the same");
            }
        }
        // One form for all: a decimal choice (degrees read as radians) beside an exact one
        // (a root, a fraction) would be told apart by its form alone.
        let decimal = |c: &str| {
            c.as_bytes()
                .windows(3)
                .any(|w| w[0].is_ascii_digit() && w[1] == b'.' && w[2].is_ascii_digit())
        };
        let exact = |c: &str| c.contains("\\sqrt") || c.contains("\\frac") || c.contains("\\pi");
        assert!(
            !(shown.iter().any(|c| decimal(c)) && shown.iter().any(|c| exact(c))),
            "{at}: decimal choices beside exact ones: {shown:?}"
        );
    }
}
