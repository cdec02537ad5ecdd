//! The expression parser: any text is parsed as a value and as an angle; what parses is
//! printed in SymPy syntax. An error is an answer (its span must lie in the text); only a panic,
//! a hang or running out of memory is a finding.
#![no_main]

use kinematex::algebra::lower::{angle, value};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match value(text) {
        Ok(e) => {
            let _ = kinematex::print::sympy::sympy(&e);
        }
        // A diagnostic shows the span's text: it must lie in the input.
        Err(err) => assert!(text.get(err.span.clone()).is_some(), "{err:?}"),
    }
    if let Err(err) = angle(text) {
        assert!(text.get(err.span.clone()).is_some(), "{err:?}");
    }
});
