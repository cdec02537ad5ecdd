//! A choice's answer table: what a student who takes the choice writes in the answer file
//! (`{ point = ["1", "2"] }`), in the form `kinematex grade` reads. Practice lists the tables
//! of a question's choices, in letter order, as `choices` in the answer form it hands out, so
//! that `choice = "b"` is graded as that table written out.

use serde_json::{Map, Value, json};

use super::topic::Topic;
use crate::kinds::Solved;
use crate::kinds::kind::{AnswerKey, Shown};

/// The answer table of a choice: its key value (`key`, as the choice shows it) in the form of
/// the topic's answer file, from the result that gives it (`solved`: where a 2D shape's images
/// are several, the form asks for the matrix that maps them, the result's `matrix` target).
/// `None` where the value has no such form.
pub(crate) fn table(t: Topic, key: &Value, solved: Option<&Solved>) -> Option<Value> {
    let answer = t.answer_key();
    let flat = |v: &Value| -> Option<Value> {
        let mut out = Vec::new();
        flatten(v, &mut out)?;
        Some(Value::Array(out))
    };
    Some(match t.shown() {
        Shown::Matrix if !matches!(answer, "matrix" | "inverse") => json!({ answer: flat(key)? }),
        Shown::Matrix => json!({ answer: key }),
        Shown::Point | Shown::Value => json!({ answer: key }),
        Shown::Points => match key.as_array().map(Vec::as_slice) {
            Some([one]) => json!({ "point": one }),
            _ => json!({ "matrix": solved?.target(AnswerKey::Matrix).ok()? }),
        },
        Shown::WithDeterminant { matrix, .. } => json!({ "matrix": key.get(matrix)? }),
        Shown::Joints => {
            let first = key.as_array()?.first()?;
            let joints: Map<String, Value> = first
                .get("joints")?
                .as_object()?
                .iter()
                .map(|(k, x)| {
                    let text = match x {
                        Value::Number(n) => format!("{}rad", n.as_f64()?),
                        Value::String(s) => s.clone(),
                        _ => return None,
                    };
                    Some((k.clone(), Value::String(text)))
                })
                .collect::<Option<_>>()?;
            let mut m = Map::new();
            m.insert("angles".into(), Value::Object(joints));
            if let Some(b) = first.get("branch").filter(|b| b.is_string()) {
                m.insert("branch".into(), b.clone());
            }
            Value::Object(m)
        }
    })
}

/// The strings of a value, in order (rows of a matrix, a column's entries).
fn flatten(v: &Value, out: &mut Vec<Value>) -> Option<()> {
    match v {
        Value::Array(xs) => xs.iter().try_for_each(|x| flatten(x, out)),
        Value::String(_) => {
            out.push(v.clone());
            Some(())
        }
        _ => None,
    }
}

/// A value as TOML on one line: an inline table `{ point = ["1", "2"] }`, strings as TOML
/// basic strings.
pub(crate) fn inline_toml(v: &Value) -> String {
    match v {
        Value::String(s) => crate::kinds::common::practice::toml_str(s),
        Value::Array(xs) => {
            let items: Vec<String> = xs.iter().map(inline_toml).collect();
            format!("[{}]", items.join(", "))
        }
        Value::Object(m) => {
            let items: Vec<String> = m
                .iter()
                .map(|(k, x)| format!("{k} = {}", inline_toml(x)))
                .collect();
            format!("{{ {} }}", items.join(", "))
        }
        other => other.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_are_toml_a_grade_file_reads() {
        let t = json!({ "angles": { "theta1": "0.5rad" }, "branch": "elbow-up" });
        let text = inline_toml(&t);
        assert_eq!(
            text,
            "{ angles = { theta1 = \"0.5rad\" }, branch = \"elbow-up\" }"
        );
        let back: toml::Table = toml::from_str(&format!("x = {text}")).unwrap();
        assert_eq!(back["x"]["branch"].as_str(), Some("elbow-up"));
    }

    #[test]
    fn a_point_topic_answers_with_its_key() {
        let t = Topic::parse("forward-2r").unwrap();
        let key = json!(["1", "2"]);
        assert_eq!(table(t, &key, None), Some(json!({ "point": ["1", "2"] })));
    }
}
