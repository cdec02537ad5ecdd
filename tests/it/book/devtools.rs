//! One headless Chromium for many pages, driven over the DevTools protocol on a pipe: the
//! browser starts once (about a second and a half on the 2-core machine), then each page is
//! opened at a width and a colour scheme, measured, photographed or printed in a fraction of
//! that. The protocol's messages are JSON, each ended by a NUL byte, read by Chromium from its
//! file descriptor 3 and written to its 4 (`--remote-debugging-pipe`); a shell started with
//! `3<&0 4>&1` gives it this process's pipes there.
//!
//! Browsers of different tests run side by side: what a test measures waits for what it
//! depends on (a page's load event, its fonts, its own script), never for a length of time,
//! so a busy machine makes it slower, not wrong. (The one run with a virtual time budget,
//! the hostile drawings' harness, waits on virtual time, which a busy machine does not
//! shorten.)

use std::io::{BufRead, BufReader, Write};
use std::path::Path;
use std::process::{Child, ChildStdin, Command, Output, Stdio};
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use base64::Engine as _;
use serde_json::{Value, json};

/// How long one step (a page to load, a script to answer, a picture to be taken) may take
/// before the test gives up: a guard against a hung browser, not a speed limit.
const TIMEOUT: Duration = Duration::from_secs(300);

/// The flags every run has: headless, no sandbox (CI runs as root), nothing fetched from the
/// network, no first-run pages, and the log (console messages among it) on standard error.
const FLAGS: [&str; 11] = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--hide-scrollbars",
    "--enable-logging=stderr",
    "--v=0",
];

/// A running Chromium with one page (a tab) attached.
pub(crate) struct Browser {
    child: Child,
    to: ChildStdin,
    from: Receiver<Value>,
    stderr: Option<JoinHandle<Vec<u8>>>,
    /// Events received while waiting for an answer, kept for [`Browser::wait_event`].
    events: Vec<Value>,
    session: String,
    next: u64,
    _profile: tempfile::TempDir,
}

impl Browser {
    /// Starts Chromium with a fresh profile and `extra` flags, and opens a blank page.
    pub(crate) fn launch(exe: &Path, extra: &[&str]) -> Browser {
        let profile = tempfile::tempdir().expect("a profile folder");
        let mut child = Command::new("sh")
            .arg("-c")
            .arg("exec \"$0\" \"$@\" 3<&0 4>&1 </dev/null >/dev/null")
            .arg(exe)
            .args(FLAGS)
            .arg("--remote-debugging-pipe")
            .arg(format!("--user-data-dir={}", profile.path().display()))
            .args(extra)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("Chromium starts");
        let to = child.stdin.take().expect("a pipe to Chromium");
        let pipe = child.stdout.take().expect("a pipe from Chromium");
        let (send, from) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let mut pipe = BufReader::new(pipe);
            let mut message = Vec::new();
            while pipe.read_until(0, &mut message).is_ok_and(|n| n > 0) {
                if message.pop() != Some(0) {
                    break;
                }
                let value = serde_json::from_slice(&message).expect("Chromium sends JSON");
                if send.send(value).is_err() {
                    break;
                }
                message.clear();
            }
        });
        // The log is drained while Chromium runs: beyond the pipe's buffer (64 KiB) it would
        // otherwise block the browser.
        let mut err = child.stderr.take().expect("Chromium's log");
        let stderr = std::thread::spawn(move || {
            let mut bytes = Vec::new();
            let _ = std::io::Read::read_to_end(&mut err, &mut bytes);
            bytes
        });
        let mut browser = Browser {
            child,
            to,
            from,
            stderr: Some(stderr),
            events: Vec::new(),
            session: String::new(),
            next: 0,
            _profile: profile,
        };
        let target = browser.call_browser("Target.createTarget", json!({"url": "about:blank"}));
        let target = target["targetId"].clone();
        let attached = browser.call_browser(
            "Target.attachToTarget",
            json!({"targetId": target, "flatten": true}),
        );
        browser.session = attached["sessionId"]
            .as_str()
            .expect("a session")
            .to_string();
        browser.call("Page.enable", json!({}));
        browser
    }

    /// Sends a command to the browser itself and waits for its result.
    fn call_browser(&mut self, method: &str, params: Value) -> Value {
        self.send(method, params, None)
    }

    /// Sends a command to the page and waits for its result.
    pub(crate) fn call(&mut self, method: &str, params: Value) -> Value {
        let session = self.session.clone();
        self.send(method, params, Some(&session))
    }

    fn send(&mut self, method: &str, params: Value, session: Option<&str>) -> Value {
        self.next += 1;
        let id = self.next;
        let mut message = json!({"id": id, "method": method, "params": params});
        if let Some(s) = session {
            message["sessionId"] = json!(s);
        }
        let mut bytes = serde_json::to_vec(&message).expect("JSON");
        bytes.push(0);
        if let Err(e) = self.to.write_all(&bytes).and_then(|()| self.to.flush()) {
            panic!("{method}: Chromium is gone ({e}): {}", self.log_tail());
        }
        let start = Instant::now();
        loop {
            let m = self.receive(method, start);
            if m["id"].as_u64() == Some(id) {
                assert!(m.get("error").is_none(), "{method}: {}", m["error"]);
                return m["result"].clone();
            }
            if m.get("method").is_some() {
                self.events.push(m);
            }
        }
    }

    /// The next message from Chromium; fails the test on a timeout or a closed pipe.
    fn receive(&mut self, waiting_for: &str, start: Instant) -> Value {
        match self
            .from
            .recv_timeout(TIMEOUT.saturating_sub(start.elapsed()))
        {
            Ok(m) => m,
            Err(RecvTimeoutError::Timeout) => {
                let _ = self.child.kill();
                panic!("Chromium did not answer {waiting_for} within {TIMEOUT:?}");
            }
            Err(RecvTimeoutError::Disconnected) => {
                panic!(
                    "Chromium closed its pipe while {waiting_for} was pending: {}",
                    self.log_tail()
                )
            }
        }
    }

    /// Waits for the page's event `method`, kept or still to come.
    fn wait_event(&mut self, method: &str) -> Value {
        if let Some(at) = self.events.iter().position(|e| e["method"] == method) {
            return self.events.drain(..=at).next_back().expect("found");
        }
        self.events.clear();
        let start = Instant::now();
        loop {
            let m = self.receive(method, start);
            if m["method"] == method {
                return m;
            }
        }
    }

    /// Opens `page` in a viewport `width` × `height` CSS pixels wide, light or dark, and waits
    /// until it and its fonts are loaded.
    pub(crate) fn open(&mut self, page: &Path, width: u32, height: u32, dark: bool) {
        self.emulate(width, height, dark);
        self.events.clear();
        let url = format!("file://{}", page.display());
        let nav = self.call("Page.navigate", json!({"url": url}));
        assert!(
            nav.get("errorText").is_none(),
            "{url}: {}",
            nav["errorText"]
        );
        self.wait_event("Page.loadEventFired");
        self.eval("document.fonts.ready.then(() => true)");
    }

    /// Shows the open page in a viewport `width` × `height` CSS pixels wide, light or dark,
    /// as a page opened so would be shown: laid out again, its media queries and fonts with it.
    pub(crate) fn show_as(&mut self, width: u32, height: u32, dark: bool) {
        self.emulate(width, height, dark);
        self.eval("document.fonts.ready.then(() => true)");
    }

    /// The viewport's size and colour scheme, for the open page and the next.
    fn emulate(&mut self, width: u32, height: u32, dark: bool) {
        self.call(
            "Emulation.setDeviceMetricsOverride",
            json!({"width": width, "height": height, "deviceScaleFactor": 1, "mobile": false}),
        );
        let scheme = if dark { "dark" } else { "light" };
        self.call(
            "Emulation.setEmulatedMedia",
            json!({"features": [{"name": "prefers-color-scheme", "value": scheme}]}),
        );
    }

    /// The value of a script run in the page (a promise is awaited); fails the test if it
    /// throws. The page's Content-Security-Policy does not apply to it.
    pub(crate) fn eval(&mut self, script: &str) -> Value {
        let r = self.call(
            "Runtime.evaluate",
            json!({"expression": script, "awaitPromise": true, "returnByValue": true}),
        );
        assert!(
            r.get("exceptionDetails").is_none(),
            "the script threw: {}",
            r["exceptionDetails"]
        );
        r["result"]["value"].clone()
    }

    /// The text of the element `#id` once the page's own script has written it.
    pub(crate) fn wait_for_text(&mut self, id: &str) -> String {
        let script = format!(
            "new Promise((done) => {{ const look = () => {{ const e = document.getElementById({id:?}); \
             if (e) done(e.textContent); else setTimeout(look, 100); }}; look(); }})"
        );
        self.eval(&script)
            .as_str()
            .expect("the element's text")
            .to_string()
    }

    /// A picture of the viewport, as PNG (encoded for speed rather than size), written to
    /// `png`; fails the test on a picture too small to show a page.
    pub(crate) fn screenshot(&mut self, png: &Path) {
        let r = self.call(
            "Page.captureScreenshot",
            json!({"format": "png", "optimizeForSpeed": true}),
        );
        let bytes = base64::engine::general_purpose::STANDARD
            .decode(r["data"].as_str().expect("the picture"))
            .expect("base64");
        assert!(
            bytes.len() > 10_000,
            "{}: no screenshot ({} bytes)",
            png.display(),
            bytes.len()
        );
        std::fs::write(png, bytes).expect("the picture written");
    }

    /// The page printed to PDF, at the page size its print stylesheet asks for, without
    /// Chromium's header and footer.
    pub(crate) fn print_to_pdf(&mut self) -> Vec<u8> {
        let r = self.call(
            "Page.printToPDF",
            json!({"preferCSSPageSize": true, "displayHeaderFooter": false}),
        );
        base64::engine::general_purpose::STANDARD
            .decode(r["data"].as_str().expect("the PDF"))
            .expect("base64")
    }

    /// Closes the browser and returns the console messages of every page it opened: the book
    /// runs no script, so any is a problem.
    pub(crate) fn close(mut self) -> Vec<String> {
        let log = self.finish();
        console_messages(&log)
    }

    /// Asks the browser to close, waits for it, and returns its log.
    fn finish(&mut self) -> Vec<u8> {
        self.next += 1;
        let mut bytes =
            serde_json::to_vec(&json!({"id": self.next, "method": "Browser.close"})).unwrap();
        bytes.push(0);
        let _ = self.to.write_all(&bytes).and_then(|()| self.to.flush());
        let start = Instant::now();
        while self.child.try_wait().ok().flatten().is_none() {
            if start.elapsed() > TIMEOUT {
                let _ = self.child.kill();
                break;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        (self.stderr.take())
            .map(|h| h.join().unwrap_or_default())
            .unwrap_or_default()
    }

    /// The last lines of the log, for a message about a browser that went away.
    fn log_tail(&mut self) -> String {
        let _ = self.child.kill();
        let log = self.finish();
        let text = String::from_utf8_lossy(&log);
        let lines: Vec<&str> = text.lines().collect();
        lines[lines.len().saturating_sub(20)..].join("\n")
    }
}

/// Runs Chromium once on a page with a fresh profile, `extra` flags saying what to do with it
/// (as `--dump-dom`); fails the test on a timeout.
pub(crate) fn run_once(exe: &Path, page: &Path, extra: &[String]) -> Output {
    let profile = tempfile::tempdir().expect("a profile folder");
    let mut child = Command::new(exe)
        .args(FLAGS)
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .args(extra)
        .arg(format!("file://{}", page.display()))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("Chromium starts");
    // Both pipes are drained while Chromium runs: a dumped DOM or a log beyond the pipe's
    // buffer (64 KiB) would otherwise block it for ever.
    let drain = |pipe: Option<Box<dyn std::io::Read + Send>>| {
        std::thread::spawn(move || {
            use std::io::Read;
            let mut bytes = Vec::new();
            if let Some(mut p) = pipe {
                let _ = p.read_to_end(&mut bytes);
            }
            bytes
        })
    };
    let stdout = drain(child.stdout.take().map(|p| Box::new(p) as _));
    let stderr = drain(child.stderr.take().map(|p| Box::new(p) as _));
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("waitable") {
            break status;
        }
        if start.elapsed() > TIMEOUT {
            let _ = child.kill();
            panic!(
                "Chromium did not finish within {TIMEOUT:?} on {}",
                page.display()
            );
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    let out = Output {
        status,
        stdout: stdout.join().expect("stdout read"),
        stderr: stderr.join().expect("stderr read"),
    };
    assert!(
        out.status.success(),
        "Chromium failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// Console messages in Chromium's log: the site runs no script, so any is a problem.
pub(crate) fn console_messages(stderr: &[u8]) -> Vec<String> {
    String::from_utf8_lossy(stderr)
        .lines()
        .filter(|l| l.contains(":CONSOLE"))
        .map(str::to_string)
        .collect()
}

impl Drop for Browser {
    fn drop(&mut self) {
        if self.stderr.is_some() {
            let _ = self.child.kill();
            let _ = self.child.wait();
        }
    }
}
