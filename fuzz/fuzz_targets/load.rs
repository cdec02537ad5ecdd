//! A problem file of any kind: loading either gives a problem or a located diagnostic (which
//! must display); only a panic, a hang or running out of memory is a finding.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Err(d) = kinematex::parse("fuzz.toml", text) {
        let _ = d.to_string();
    }
});
