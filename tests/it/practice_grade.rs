//! A practice question connects to `grade`: its page carries the problem file, the form of the
//! answer file and the command line, and the answer key written into that form is graded right
//! through the CLI (a choice's distractor, written the same way, is graded wrong, by the mistake
//! that made it).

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
    for topic in topics {
        for seed in ["1", "2"] {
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
            // The key written into the form is right.
            let lib = kinematex::practice::generate(&kinematex::practice::Options {
                topics: vec![kinematex::practice::Topic::parse(topic).expect("a topic")],
                count: 1,
                seed: seed.parse().expect("a number"),
            })
            .expect("a set");
            let lq = &lib.questions[0];
            assert_eq!(lq.problem, q["problem"].as_str().expect("text"), "{topic}");
            let mut key = lq.topic.key(&lq.answer);
            // Several images: the form asks for the composite matrix, which the page shows.
            let points = topic == "transform-2d" && key.as_array().is_some_and(|k| k.len() > 1);
            if form.starts_with("matrix") && points {
                key = lq.answer["composite"].clone();
            }
            let key = &key;
            let answer = filled(form, &entries(form, key));
            std::fs::write(dir.path().join("q1-answer.toml"), &answer).expect("written");
            let o = run(&["grade", &at("q1.toml"), &at("q1-answer.toml")]);
            assert_eq!(
                o.status.code(),
                Some(0),
                "{topic} seed {seed}: {answer}\n{}{}",
                String::from_utf8_lossy(&o.stdout),
                String::from_utf8_lossy(&o.stderr)
            );
            // Each distractor of a multiple-choice question, written the same way, is wrong;
            // joint values (a question of inverse kinematics) are named by their mistake.
            if let Some(choices) = q["choices"].as_array() {
                for (i, ch) in choices.iter().enumerate() {
                    if Some(i as u64) == q["correct"].as_u64() {
                        continue;
                    }
                    let text = entries(form, &ch["value"]);
                    if text.len() != form.matches('…').count() {
                        // Several images, where the form asks for the composite: a choice
                        // shows the images only.
                        continue;
                    }
                    std::fs::write(dir.path().join("c.toml"), filled(form, &text))
                        .expect("written");
                    let o = run(&["grade", &at("q1.toml"), &at("c.toml"), "--format", "json"]);
                    if o.status.code() == Some(2) && ch["mistake"] == "degrees-as-radians" {
                        // Its value prints cos(60) where an answer writes cos(60rad): the
                        // printed text is refused as an answer's, unitless.
                        continue;
                    }
                    assert_eq!(o.status.code(), Some(1), "{topic} seed {seed}: choice {i}");
                    // And named by the mistake that made it (a transposed matrix read into the
                    // form of the right one's shape is not the transpose any more).
                    if ch["mistake"] == "transposed" {
                        continue;
                    }
                    let v: Value = serde_json::from_slice(&o.stdout).expect("a JSON verdict");
                    assert_eq!(
                        v["mistake"], ch["mistake"],
                        "{topic} seed {seed}: choice {i}: {}",
                        v["explanation"]
                    );
                }
            }
        }
    }
}
