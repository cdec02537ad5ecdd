//! Attacks on the site through a lesson's drawings, in headless Chromium, with a loopback
//! listener of the test's own standing for every remote address of the payloads (`LISTENER`
//! in `tests/fixtures/hostile`): any request it sees is a load out of the site, and every
//! script payload sets the page's title to `PWNED`.
//!
//! - The book of a lesson that shows every near miss (drawings that look like attacks and pass
//!   the figures' allowlist): its page, and each drawing copied beside the Markdown opened as
//!   a document of its own, run nothing and load nothing.
//! - The same page without its Content-Security-Policy: still nothing (the allowlist alone).
//! - A copy of the page with every hostile drawing pasted into it raw, as if the allowlist had
//!   let them all through: nothing (the policy alone), but for the navigations, which no
//!   policy of a page governs ([`NAVIGATIONS`]).
//! - That copy without the policy: the payloads do run or load (so the checks above can see a
//!   script or a request when there is one).
//!
//! Without Chromium the test says so and is skipped; with `CI` set, a missing Chromium fails.

use std::io::{Read, Write};
use std::net::TcpListener;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::Duration;

use kinematex::render::svg::sanitise::sanitise;

use super::browser::{CSP_META, chromium};
use super::build_into;
use super::devtools::run_once;
use crate::common::{require_or_skip, root};

/// A loopback HTTP listener that notes the first line of every request and answers 404.
struct Listener {
    port: u16,
    seen: Arc<Mutex<Vec<String>>>,
    stop: Arc<AtomicBool>,
    thread: Option<JoinHandle<()>>,
}

impl Listener {
    fn start() -> Listener {
        let socket = TcpListener::bind("127.0.0.1:0").expect("a loopback port");
        socket.set_nonblocking(true).expect("non-blocking");
        let port = socket.local_addr().expect("an address").port();
        let seen = Arc::new(Mutex::new(Vec::new()));
        let stop = Arc::new(AtomicBool::new(false));
        let (s, st) = (seen.clone(), stop.clone());
        let thread = std::thread::spawn(move || {
            while !st.load(Ordering::Relaxed) {
                match socket.accept() {
                    Ok((mut conn, _)) => {
                        let _ = conn.set_nonblocking(false);
                        let _ = conn.set_read_timeout(Some(Duration::from_secs(2)));
                        let mut buf = [0u8; 4096];
                        let n = conn.read(&mut buf).unwrap_or(0);
                        let request = String::from_utf8_lossy(&buf[..n]);
                        let line = request.lines().next().unwrap_or("(no request line)");
                        s.lock().expect("a lock").push(line.to_string());
                        let _ = conn.write_all(
                            b"HTTP/1.1 404 Not Found\r\nContent-Length: 0\r\nConnection: close\r\n\r\n",
                        );
                    }
                    Err(_) => std::thread::sleep(Duration::from_millis(20)),
                }
            }
        });
        Listener {
            port,
            seen,
            stop,
            thread: Some(thread),
        }
    }

    /// The address that stands for the remote ones.
    fn host(&self) -> String {
        format!("127.0.0.1:{}", self.port)
    }

    /// Stops listening; the requests seen.
    fn finish(mut self) -> Vec<String> {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            t.join().expect("the listener ends");
        }
        self.seen.lock().expect("a lock").clone()
    }
}

impl Drop for Listener {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
    }
}

/// The drawings of a corpus folder, `(name, text)`, in name order.
fn corpus(folder: &str) -> Vec<(String, String)> {
    let dir = root().join("tests/fixtures/hostile").join(folder);
    let mut out: Vec<(String, String)> = std::fs::read_dir(&dir)
        .expect("the corpus")
        .flatten()
        .map(|e| {
            let name = e.path().file_stem().unwrap().to_str().unwrap().to_string();
            (name, std::fs::read_to_string(e.path()).expect("reads"))
        })
        .collect();
    out.sort();
    out
}

/// A page without its Content-Security-Policy.
fn without_policy(html: &str) -> String {
    let at = html.find(CSP_META).expect("the policy");
    let end = at + html[at..].find(">\n").expect("its end") + 2;
    format!("{}{}", &html[..at], &html[end..])
}

/// The attacks that are navigations: a meta refresh, and a frame, which Chromium connects to
/// before the policy refuses it. No Content-Security-Policy of a page governs a navigation: the
/// allowlist alone keeps them out (they are refused, see the test), and the policy's own check
/// leaves them out.
const NAVIGATIONS: &[&str] = &["xhtml-meta-refresh", "foreignobject-iframe"];

/// Every hostile drawing (but the [`NAVIGATIONS`], unless `all`), raw, into the page's text.
fn with_raw(html: &str, host: &str, all: bool) -> String {
    let raw: String = corpus("svg")
        .iter()
        .filter(|(name, _)| all || !NAVIGATIONS.contains(&name.as_str()))
        .map(|(name, text)| {
            format!(
                "<div class=\"raw\" data-case=\"{name}\">{}</div>\n",
                text.replace("LISTENER", host)
            )
        })
        .collect();
    html.replacen("</main>", &format!("{raw}</main>"), 1)
}

/// Opens each frame in turn and notes its document's title.
const HARNESS: &str = r#"<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>hostile</title></head><body>
<script>
(async () => {
  const frames = FRAMES, out = {};
  for (const src of frames) {
    const frame = document.createElement("iframe");
    const loaded = new Promise((r) => (frame.onload = r));
    frame.src = src;
    document.body.appendChild(frame);
    await loaded;
    await new Promise((r) => setTimeout(r, 1000));
    try { out[src] = frame.contentDocument.title; } catch (e) { out[src] = "unreadable: " + e; }
  }
  const pre = document.createElement("pre");
  pre.id = "kx-probe";
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
})();
</script>
</body></html>
"#;

#[test]
fn no_drawing_runs_a_script_or_loads_anything() {
    let Some(exe) = chromium() else {
        require_or_skip(
            "Chromium",
            "no_drawing_runs_a_script_or_loads_anything: no Chromium at /usr/bin/chromium or on \
             PATH",
        );
        return;
    };
    // One listener for the built book, one for the raw page, one for the control.
    let (built, raw, control_listener) = (Listener::start(), Listener::start(), Listener::start());
    // What the policy's check leaves out, the allowlist refuses.
    for (name, text) in corpus("svg") {
        if NAVIGATIONS.contains(&name.as_str()) {
            assert!(sanitise(&text).is_err(), "{name} passes the allowlist");
        }
    }
    let near = corpus("near-miss");
    assert!(near.len() >= 15);

    // A book of one lesson showing every near miss.
    let problems = tempfile::tempdir().unwrap();
    let p = problems.path();
    std::fs::write(
        p.join("book.toml"),
        "title = \"Drawings\"\n[introduction]\ntitle = \"Introduction\"\nfile = \"introduction.md\"\n\
         [[chapter]]\nfolder = \"drawings\"\ntitle = \"Drawings\"\n",
    )
    .unwrap();
    std::fs::write(p.join("introduction.md"), "# Introduction\n").unwrap();
    std::fs::create_dir(p.join("drawings")).unwrap();
    let mut lesson = String::from("# Drawings that look like attacks\n\n");
    for (name, text) in &near {
        let text = text.replace("LISTENER", &built.host());
        std::fs::write(p.join(format!("drawings/{name}.svg")), text).unwrap();
        lesson.push_str(&format!("![{name}]({name}.svg)\n\n"));
    }
    lesson.push_str("```kinematex\ncos(0) = 1\n```\n");
    std::fs::write(p.join("drawings/lesson.md"), lesson).unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("book");
    build_into(p, &out);
    let site = out.join("html");
    let html = std::fs::read_to_string(site.join("drawings/lesson.html")).expect("the page");
    assert!(html.contains(CSP_META), "no Content-Security-Policy");
    for (name, _) in &near {
        assert!(
            out.join(format!("drawings/{name}.svg")).is_file(),
            "{name}.svg is not beside the Markdown"
        );
    }

    let write = |rel: &str, text: &str| std::fs::write(site.join(rel), text).unwrap();
    write(
        "drawings/lesson.no-policy.probe.html",
        &without_policy(&html),
    );
    write(
        "drawings/raw.probe.html",
        &with_raw(&html, &raw.host(), false),
    );
    write(
        "drawings/raw.no-policy.probe.html",
        &with_raw(&without_policy(&html), &control_listener.host(), true),
    );
    let mut frames = vec!["drawings/lesson.html".to_string()];
    frames.extend(
        near.iter()
            .map(|(name, _)| format!("../drawings/{name}.svg")),
    );
    frames.push("drawings/lesson.no-policy.probe.html".into());
    frames.push("drawings/raw.probe.html".into());
    let control = "drawings/raw.no-policy.probe.html";
    frames.push(control.into());
    let harness = site.join("hostile.probe.html");
    std::fs::write(
        &harness,
        HARNESS.replacen("FRAMES", &serde_json::to_string(&frames).unwrap(), 1),
    )
    .unwrap();
    let o = run_once(
        &exe,
        &harness,
        &[
            "--allow-file-access-from-files".into(),
            "--virtual-time-budget=120000".into(),
            "--dump-dom".into(),
        ],
    );
    let dom = String::from_utf8_lossy(&o.stdout);
    let (built, raw, controlled) = (built.finish(), raw.finish(), control_listener.finish());
    let start = dom
        .find("<pre id=\"kx-probe\">")
        .unwrap_or_else(|| panic!("the harness did not finish:\n{dom}"));
    let json = &dom[start + 19..];
    let json = json[..json.find("</pre>").expect("closed")]
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&");
    let titles: serde_json::Value = serde_json::from_str(&json).expect("JSON");

    let ran: Vec<&String> = frames
        .iter()
        .filter(|f| *f != control && titles[f.as_str()] == "PWNED")
        .collect();
    assert!(ran.is_empty(), "a script ran in {ran:?}");
    for f in &frames {
        assert!(
            titles[f.as_str()].is_string(),
            "{f}: not opened: {}",
            titles[f.as_str()]
        );
    }
    assert!(
        built.is_empty(),
        "the built book connected out of the site: {built:?}"
    );
    assert!(
        raw.is_empty(),
        "the policy let a connection through: {raw:?}"
    );
    // The payloads are live: without the allowlist and the policy, they run or load.
    assert!(
        titles[control] == "PWNED" || !controlled.is_empty(),
        "the raw drawings neither ran nor loaded anything without the policy: the test sees nothing ({})",
        titles[control]
    );
    eprintln!(
        "{} near misses and {} raw attacks: no script, no request; without the policy the raw page's title is {} and {} requests were made",
        near.len(),
        corpus("svg").len(),
        titles[control],
        controlled.len()
    );
}
