//! A lesson's drawing of any kind: the figures' allowlist either refuses it, at a place inside
//! the text, or writes a figure that parses again, holds nothing the allowlist forbids (checked
//! afresh by `forbidden`) and is written unchanged a second time. A panic, a hang or running out
//! of memory is a finding too.
#![no_main]

use kinematex::render::svg::sanitise::{forbidden, sanitise};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match sanitise(text) {
        Err(e) => {
            assert!(
                e.range.start <= e.range.end && e.range.end <= text.len(),
                "{e:?} outside the text of {} bytes",
                text.len()
            );
            let _ = e.to_string();
        }
        Ok(out) => {
            if let Some(bad) = forbidden(&out) {
                panic!("written with {bad}:\n{out}");
            }
            assert_eq!(sanitise(&out).as_deref(), Ok(out.as_str()), "not stable");
        }
    }
});
