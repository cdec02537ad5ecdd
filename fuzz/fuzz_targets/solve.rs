//! End to end: load, solve (derive and verify), render Markdown and JSON. A diagnostic or a
//! refusal is an answer; only a panic, a hang or running out of memory is a finding.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let problem = match kinematex::parse("fuzz.toml", text) {
        Ok(p) => p,
        Err(d) => {
            let _ = d.to_string();
            return;
        }
    };
    match kinematex::solve(&problem) {
        Ok(s) => {
            let _ = kinematex::render::markdown::markdown(&s, kinematex::Lang::En);
            let _ = kinematex::render::json::json(&s);
        }
        Err(e) => {
            let _ = e.to_string();
        }
    }
});
