//! A practice question connects to `grade`: its page carries the problem file, the form of the
//! answer file and the command line, and the answer key written into that form is graded right
//! through the CLI. Each choice of a multiple-choice question, its answer table written out
//! and by its letter in the form, is graded right (the answer) or wrong by the mistake that
//! made it (a distractor), over every topic.

use serde_json::Value;

use crate::common::run;

/// The fenced blocks of a Markdown page with their info strings, in order.
fn fenced(md: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut open: Option<(String, String)> = None;
    for line in md.lines() {
        match (&mut open, line.strip_prefix("```")) {
            (None, Some(info)) => open = Some((info.to_string(), String::new())),
            (Some(_), Some("")) => out.push(open.take().expect("open")),
            (Some((_, body)), _) => {
                body.push_str(line);
                body.push('\n');
            }
            (None, None) => {}
        }
    }
    out
}

/// The entries a key value puts into the answer form, in the form's order (rows of a matrix,
/// a point's coordinates, the first solution's joints).
fn entries(shown_form: &str, key: &Value) -> Vec<String> {
    let text = |v: &Value| match v {
        Value::String(s) => s.clone(),
        Value::Number(n) => format!("{}rad", n.as_f64().expect("a number")),
        other => panic!("an entry {other}"),
    };
    if shown_form.starts_with("angles") {
        let first = &key.as_array().expect("solutions")[0];
        return (first["joints"].as_object().expect("joints").values())
            .map(text)
            .collect();
    }
    fn flat(v: &Value, out: &mut Vec<Value>) {
        match v {
            Value::Array(xs) => xs.iter().for_each(|x| flat(x, out)),
            Value::Object(m) => {
                // A Jacobian with its determinant: the matrix is the answer.
                let (k, v) = m.iter().find(|(_, v)| v.is_array()).expect("a matrix");
                let _ = k;
                flat(v, out);
            }
            x => out.push(x.clone()),
        }
    }
    let mut out = Vec::new();
    flat(key, &mut out);
    out.iter().map(text).collect()
}

/// Fills the form's `…` with the entries, in order.
fn filled(form: &str, with: &[String]) -> String {
    let parts: Vec<&str> = form.split('…').collect();
    assert_eq!(parts.len() - 1, with.len(), "{form} ← {with:?}");
    let mut out = parts[0].to_string();
    for (p, w) in parts[1..].iter().zip(with) {
        out.push_str(w);
        out.push_str(p);
    }
    out
}

#[test]
fn every_topics_question_is_graded_right_by_its_key_through_the_cli() {
    let topics = String::from_utf8(run(&["practice", "--help"]).stdout).expect("UTF-8");
    let topics: Vec<&str> = topics
        .lines()
        .find_map(|l| l.split("default: every topic): ").nth(1))
        .expect("the topics listed")
        .split(", ")
        .collect();
    assert!(topics.len() >= 10, "{topics:?}");
    let dir = tempfile::tempdir().expect("a temporary folder");
    let mut named = std::collections::BTreeSet::new();
    for topic in topics {
        for seed in ["1", "2", "3"] {
            let args = ["practice", "--topic", topic, "--count", "1", "--seed", seed];
            let md = String::from_utf8(run(&args).stdout).expect("UTF-8");
            let json: Value =
                serde_json::from_slice(&run(&[&args[..], &["--format", "json"]].concat()).stdout)
                    .expect("JSON");
            let q = &json["questions"][0];
            let question = md.split("\n---\n").next().expect("the questions");
            let blocks = fenced(question);
            let [(p, problem), (f, form), (c, command)] = &blocks[..] else {
                panic!("{topic}: three blocks under the question: {blocks:?}");
            };
            assert_eq!(
                (p.as_str(), f.as_str(), c.as_str()),
                ("toml", "toml", "console")
            );
            // The problem file is the question's, whole.
            assert_eq!(
                problem.trim_end(),
                q["problem"].as_str().expect("text").trim_end()
            );
            assert_eq!(
                command, "$ kinematex grade q1.toml q1-answer.toml\n",
                "{topic}"
            );
            std::fs::write(dir.path().join("q1.toml"), problem).expect("written");
            let at = |n: &str| dir.path().join(n).to_str().expect("UTF-8").to_string();
            let grade = |name: &str, answer: &str| {
                std::fs::write(dir.path().join(name), answer).expect("written");
                let o = run(&["grade", &at("q1.toml"), &at(name), "--format", "json"]);
                let v: Value = serde_json::from_slice(&o.stdout).unwrap_or(Value::Null);
                (
                    o.status.code(),
                    v,
                    String::from_utf8_lossy(&o.stderr).into_owned(),
                )
            };
            let Some(choices) = q["choices"].as_array() else {
                // A numerical-answer question: the key written into the form is right.
                let lib = kinematex::practice::generate(&kinematex::practice::Options {
                    topics: vec![kinematex::practice::Topic::parse(topic).expect("a topic")],
                    count: 1,
                    seed: seed.parse().expect("a number"),
                })
                .expect("a set");
                let lq = &lib.questions[0];
                assert_eq!(lq.problem, q["problem"].as_str().expect("text"), "{topic}");
                let mut key = lq.key.clone();
                // Several images: the form asks for the composite matrix, which the page shows.
                let points = topic == "transform-2d" && key.as_array().is_some_and(|k| k.len() > 1);
                if form.starts_with("matrix") && points {
                    key = lq.answer["composite"].clone();
                }
                let answer = filled(form, &entries(form, &key));
                let (code, v, err) = grade("q1-answer.toml", &answer);
                assert_eq!(code, Some(0), "{topic} seed {seed}: {answer}\n{v}{err}");
                continue;
            };
            // A multiple-choice question: its form lists each choice's answer table, in letter
            // order, and asks for the letter.
            assert!(form.starts_with("choices = [\n"), "{topic}: {form}");
            assert!(form.ends_with("\nchoice = \"…\"\n"), "{topic}: {form}");
            assert_eq!(form.matches('…').count(), 1, "{topic}: {form}");
            for (i, ch) in choices.iter().enumerate() {
                let letter = (b'a' + i as u8) as char;
                let right = Some(i as u64) == q["correct"].as_u64();
                // Its answer table, written out as the student would.
                let table: toml::Table =
                    toml::from_str(&format!("x = {}", toml_of(&ch["answer"]))).expect("TOML");
                let written = toml::to_string(&table["x"]).expect("TOML");
                let (code, v, err) = grade("c.toml", &written);
                let (lcode, lv, lerr) = grade("l.toml", &form.replace('…', &letter.to_string()));
                let label = format!("{topic} seed {seed}: choice ({letter}) {}", ch["text"]);
                assert_eq!(
                    code,
                    Some(if right { 0 } else { 1 }),
                    "{label}\n{written}{v}{err}"
                );
                // Every wrong choice is named by the mistake that made it.
                assert_eq!(v["mistake"], ch["mistake"], "{label}: {}", v["explanation"]);
                // By its letter, the same verdict.
                assert_eq!((lcode, &lv), (code, &v), "{label}: {lerr}");
                named.insert(v["mistake"].as_str().unwrap_or("").to_string());
            }
        }
    }
    // Among them the distractors that once gave themselves away: a transposed matrix, degrees
    // read as radians.
    for m in ["transposed", "degrees-as-radians", "reversed-order"] {
        assert!(named.contains(m), "{m}: {named:?}");
    }
}

/// A JSON answer table as TOML (strings, arrays and tables).
fn toml_of(v: &Value) -> String {
    match v {
        Value::String(s) => toml::Value::String(s.clone()).to_string(),
        Value::Array(xs) => {
            let items: Vec<String> = xs.iter().map(toml_of).collect();
            format!("[{}]", items.join(", "))
        }
        Value::Object(m) => {
            let items: Vec<String> = m
                .iter()
                .map(|(k, x)| format!("{k} = {}", toml_of(x)))
                .collect();
            format!("{{ {} }}", items.join(", "))
        }
        other => panic!("an answer table holds {other}"),
    }
}
