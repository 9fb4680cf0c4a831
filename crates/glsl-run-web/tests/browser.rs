//! The page in a real browser: builds it (`glsl_run_web::page::build`, what `cargo xtask web`
//! runs), opens it from `file://` in Debian's Chromium headless with WebGPU on its software
//! adapter (SwiftShader), draws every lecture program on its scene, reads the canvas back and
//! compares it with the native render of the same program on the same scene (`glsl-run render`'s
//! code, on lavapipe or llvmpipe); then types an error into the fragment editor and checks that
//! the diagnostic shows at its line. It also takes the README's screenshot.
//!
//! Chromium is driven over the DevTools protocol (`--remote-debugging-port`, a minimal WebSocket
//! client below). A missing wasm32 target, wasm-bindgen-cli or Chromium fails the test with the
//! reason; it never passes without a browser.

// Tests stop at the first surprise: `unwrap`/`expect` is how they say so.
#![allow(clippy::unwrap_used)]

use anyhow::{Context, Result, anyhow, bail};
use base64::Engine;
use glsl_run_front::{SourceFile, Stage, translate};
use glsl_run_gpu::{BackendChoice, Gpu};
use glsl_run_image::Image;
use glsl_run_web::page;
use glsl_run_web::program::{ProgramText, translate_program};
use glsl_run_web::scene::{SceneText, Settings, scene_from_text};
use serde_json::{Value, json};
use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// The largest channel difference allowed after the 3×3 neighbourhood minimum: two GPUs'
/// rasterisers may round a pixel's edge coverage and an interpolated value differently
/// (SwiftShader against lavapipe or llvmpipe), the bound for "the same picture".
const MAX_NEIGHBOURHOOD_DIFFERENCE: u8 = 2;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().unwrap()
}

#[test]
fn the_page_draws_every_lecture_program_as_the_cli_does_and_shows_errors_at_their_lines() {
    let root = root();
    let target = page::target_dir(&root);
    let t = Instant::now();
    let built = page::build(&root, &target).unwrap_or_else(|e| panic!("the page could not be built: {e}"));
    eprintln!(
        "page built in {:.1} s ({}); .wasm {} bytes, {} gzipped",
        t.elapsed().as_secs_f64(),
        built.steps.iter().map(|(s, d)| format!("{s} {:.1} s", d.as_secs_f64())).collect::<Vec<_>>().join(", "),
        built.wasm_bytes,
        built.wasm_gzip_bytes
    );
    let out = target.join("web-test");
    std::fs::create_dir_all(&out).unwrap();

    let mut browser = Browser::launch(&built.dir.join("index.html"), &out).unwrap_or_else(|e| panic!("{e:#}"));
    // The page's scripts (5 MB of them, the .wasm as base64) load before `glslRun` exists.
    while browser.page.eval("typeof glslRun !== 'undefined'", 10).map_or(true, |v| v != true) {
        assert!(browser.started.elapsed() < Duration::from_secs(120), "the page's scripts did not load in 120 s");
        std::thread::sleep(Duration::from_millis(50));
    }
    let ready =
        browser.page.eval("glslRun.ready.then(() => ({ adapter: glslRun.adapter, first: glslRun.firstPictureMs }))", 120).unwrap_or_else(|e| panic!("{e:#}"));
    eprintln!(
        "first picture {:.2} s after Chromium started ({:.0} ms after the page's navigation began), adapter {}",
        browser.started.elapsed().as_secs_f64(),
        ready["first"].as_f64().unwrap_or(f64::NAN),
        ready["adapter"]
    );

    let gpu = Gpu::new(BackendChoice::Auto).expect("a native adapter for the reference renders");
    let presets = page::presets(&root).unwrap();
    let mut failures = Vec::new();
    for p in &presets {
        let shown = browser.page.eval(&format!("glslRun.show({})", json!(p.name)), 120).unwrap_or_else(|e| panic!("{}: {e:#}", p.name));
        let report = &shown["report"];
        assert!(report["picture"] == true, "{}: the page drew no picture: {report}", p.name);
        let (w, h) = (shown["width"].as_u64().unwrap() as u32, shown["height"].as_u64().unwrap() as u32);
        let data = base64::engine::general_purpose::STANDARD.decode(shown["pixels"].as_str().unwrap()).unwrap();
        let page_img = Image { width: w, height: h, data };
        let native = native_render(&gpu, p);
        let diff = glsl_run_image::compare(&page_img, &native)
            .unwrap_or_else(|| panic!("{}: {w}×{h} on the page, {}×{} natively", p.name, native.width, native.height));
        eprintln!(
            "{:<18} {w}×{h}  max {:>3}  after 3×3 {:>2}  rmse {:.3}  pixels over 1: {}",
            p.name, diff.max, diff.max_neighbourhood, diff.rmse, diff.pixels_over_1
        );
        if diff.max_neighbourhood > MAX_NEIGHBOURHOOD_DIFFERENCE {
            page_img.write_png(&out.join(format!("{}.page.png", p.name))).unwrap();
            native.write_png(&out.join(format!("{}.native.png", p.name))).unwrap();
            failures.push(format!("{}: {} after the 3×3 neighbourhood (pictures in {})", p.name, diff.max_neighbourhood, out.display()));
        }
    }

    // `translate` alone: the WGSL and reflection the CLI's `translate` writes, byte for byte.
    for p in presets.iter().filter(|p| ["multi-light", "textured"].contains(&p.name.as_str())) {
        let args = json!([p.vertex_name, p.vertex, p.fragment_name, p.fragment]);
        let web = browser.page.eval(&format!("JSON.parse(wasm_bindgen.translate(...{args}))"), 30).unwrap();
        let program =
            ProgramText { vertex_name: p.vertex_name.clone(), vertex: p.vertex.clone(), fragment_name: p.fragment_name.clone(), fragment: p.fragment.clone() };
        let native = serde_json::to_value(translate_program(&program).1).unwrap();
        for key in ["ok", "vertex_wgsl", "fragment_wgsl", "reflection"] {
            assert_eq!(web[key], native[key], "{}: the page's `translate` differs in {key}", p.name);
        }
    }

    // A statement of more than 400 tokens goes to naga on a 1 GiB-stack thread natively; a
    // browser starts no thread, so such a program is an error there, never a crash of the page.
    let long = format!("#version 330 core\nout vec4 FragColor;\nvoid main() {{ FragColor = vec4({}); }}\n", vec!["0.001"; 300].join(" + "));
    let args = json!(["t.vert", "#version 330 core\nin vec4 P;\nvoid main() { gl_Position = P; }\n", "t.frag", long]);
    let deep = browser.page.eval(&format!("JSON.parse(wasm_bindgen.translate(...{args}))"), 30).unwrap();
    assert_eq!(deep["ok"], false, "{deep}");
    assert!(deep["text"].as_str().unwrap_or_default().contains("cannot start a thread for naga"), "{}", deep["text"]);
    let again = browser.page.eval("glslRun.show('phong').then(s => s.report.picture)", 60).unwrap();
    assert_eq!(again, true, "the page draws after a program it could not translate");

    // The README's screenshot: the directional-light program as the page first shows it, the
    // whole page (editors, picture, diagnostics, uniform sources, sliders).
    browser.page.eval("glslRun.show('directional-light').then(() => true)", 60).unwrap();
    let metrics = browser.page.call("Page.getLayoutMetrics", json!({}), 10).unwrap();
    let (width, height) = (metrics["cssContentSize"]["width"].as_f64().unwrap_or(1400.0), metrics["cssContentSize"]["height"].as_f64().unwrap_or(1100.0));
    let clip = json!({ "x": 0, "y": 0, "width": width, "height": height, "scale": 1 });
    let shot = browser.page.call("Page.captureScreenshot", json!({ "format": "png", "clip": clip, "captureBeyondViewport": true }), 60).unwrap();
    let png = base64::engine::general_purpose::STANDARD.decode(shot["data"].as_str().unwrap()).unwrap();
    std::fs::write(out.join("browser.png"), &png).unwrap();
    if std::env::var_os("GLSL_RUN_BLESS_SCREENSHOT").is_some() {
        std::fs::write(root.join("docs/browser.png"), &png).unwrap();
    }

    // Orbit: a drag across the picture turns the camera, and the picture with it.
    let still = browser.page.eval("glslRun.canvasPixels()", 10).unwrap();
    let r = browser
        .page
        .eval("(() => { const r = document.getElementById('picture').getBoundingClientRect(); return [r.left + r.width / 2, r.top + r.height / 2]; })()", 10)
        .unwrap();
    let (x, y) = (r[0].as_f64().unwrap(), r[1].as_f64().unwrap());
    let mouse = |kind: &str, x: f64, buttons: u32| json!({ "type": kind, "x": x, "y": y, "button": "left", "buttons": buttons, "clickCount": 1 });
    browser.page.call("Input.dispatchMouseEvent", mouse("mousePressed", x, 1), 10).unwrap();
    for step in 1..=6 {
        browser.page.call("Input.dispatchMouseEvent", mouse("mouseMoved", x + 15.0 * f64::from(step), 1), 10).unwrap();
    }
    browser.page.call("Input.dispatchMouseEvent", mouse("mouseReleased", x + 90.0, 0), 10).unwrap();
    let orbited = browser.page.eval("glslRun.idle().then(() => ({ orbit: glslRun.state.settings.orbit, pixels: glslRun.canvasPixels() }))", 60).unwrap();
    assert!(orbited["orbit"][0].as_f64().unwrap_or(0.0) != 0.0, "the drag set no orbit: {}", orbited["orbit"]);
    assert_ne!(orbited["pixels"], still, "the picture did not turn with the camera");

    // A slider: the light's red turned off takes the red out of the lit sphere.
    let slid = browser
        .page
        .eval(
            "(async () => { const s = document.querySelector('#sliders input[data-path=\"light.0.color.0\"]'); if (!s) return null; \
             s.value = 0; s.dispatchEvent(new Event('input')); await glslRun.idle(); return glslRun.canvasPixels(); })()",
            60,
        )
        .unwrap();
    let red = |v: &Value| -> u64 {
        let data = base64::engine::general_purpose::STANDARD.decode(v.as_str().unwrap_or_default()).unwrap_or_default();
        data.chunks_exact(4).map(|p| u64::from(p[0])).sum()
    };
    assert!(slid.is_string(), "no slider for light 0's red");
    assert!(red(&slid) < red(&orbited["pixels"]) * 9 / 10, "the light's red slider did not take red out of the picture");

    // A student types a mistake: the diagnostic appears at its line, the last picture stays.
    let fragment = &presets.iter().find(|p| p.name == "directional-light").unwrap().fragment;
    let line = fragment.lines().position(|l| l.contains("FragColor =") || l.contains("gl_FragColor =")).expect("a line that writes the colour") + 1;
    let before = browser.page.eval("glslRun.state.renders", 10).unwrap();
    browser.page.eval(&format!("(() => {{ const e = document.getElementById('fragment'); e.focus(); const at = e.value.split('\\n').slice(0, {}).join('\\n').length + 1; e.setSelectionRange(at, at); return at; }})()", line - 1), 10).unwrap();
    browser.page.call("Input.insertText", json!({ "text": "oops " }), 10).unwrap();
    let typed = browser
        .page
        .eval(
            &format!(
                "(async () => {{ const t0 = performance.now(); while (glslRun.state.renders === {before} && performance.now() - t0 < 20000) await new Promise(r => setTimeout(r, 20)); await glslRun.idle(); \
                 const li = document.querySelector('#diagnostics li.error'); const mark = document.querySelector('#fragment-gutter span.error'); \
                 return {{ li: li && {{ ...li.dataset, text: li.textContent }}, mark: mark && mark.dataset.line, picture: glslRun.state.lastReport.picture, pixels: glslRun.canvasPixels().length }}; }})()"
            ),
            60,
        )
        .unwrap();
    eprintln!("typed an error: {typed}");
    let li = &typed["li"];
    assert!(li.is_object(), "no error shown after typing one: {typed}");
    assert_eq!(li["file"], "directional-light.frag", "{typed}");
    assert_eq!(li["line"], line.to_string(), "the error is at the line typed on: {typed}");
    // Where the CLI reports the same text's first error.
    let mut edited: Vec<String> = fragment.lines().map(str::to_string).collect();
    edited[line - 1].insert_str(0, "oops ");
    let program = ProgramText {
        vertex_name: "directional-light.vert".into(),
        vertex: String::new(),
        fragment_name: "directional-light.frag".into(),
        fragment: edited.join("\n") + "\n",
    };
    let (_, cli) = translate_program(&ProgramText { vertex: presets.iter().find(|p| p.name == "directional-light").unwrap().vertex.clone(), ..program });
    let first = cli.diagnostics.as_array().and_then(|d| d.iter().find(|d| d["severity"] == "error")).expect("the CLI reports an error");
    assert_eq!(li["column"], first["column"].to_string(), "the column the CLI gives: {typed} against {first}");
    assert_eq!(li["line"], first["line"].to_string(), "the line the CLI gives: {typed} against {first}");
    assert_eq!(typed["mark"], line.to_string(), "the fragment editor's gutter marks the line: {typed}");
    assert_eq!(typed["picture"], false, "a program with an error draws nothing new: {typed}");
    browser.close();

    assert!(failures.is_empty(), "the page's pictures differ from the CLI's:\n{}", failures.join("\n"));
}

/// `glsl-run render` of a preset: its files translated as the CLI does, its scene (the preset's
/// text, which is the scene file the CLI takes) drawn with `glsl-run-render`.
fn native_render(gpu: &Gpu, p: &page::Preset) -> Image {
    let files = [SourceFile::new(p.vertex_name.clone(), p.vertex.clone()), SourceFile::new(p.fragment_name.clone(), p.fragment.clone())];
    let t =
        translate(&files, &[(Stage::Vertex, 0), (Stage::Fragment, 1)]).unwrap_or_else(|f| panic!("{}", glsl_run_front::render_text(&f.diagnostics, &files)));
    let scene = scene_from_text(&SceneText { name: &p.scene_name, text: &p.scene }, &Settings::default()).unwrap();
    let cli_scene = match p.scene_name.as_str() {
        "built-in" => glsl_run_scene::Scene::default_scene(),
        file => glsl_run_scene::Scene::load(&root().join("scenes").join(file)).unwrap(),
    };
    assert_eq!(scene.window.size, cli_scene.window.size, "{}: the page's scene is the CLI's", p.name);
    glsl_run_render::render(gpu, &t, &cli_scene, &mut glsl_run_render::Steps::default()).unwrap().0
}

/// Headless Chromium with a DevTools connection to its page.
struct Browser {
    child: Child,
    page: Cdp,
    started: Instant,
    _profile: tempfile::TempDir,
}

impl Browser {
    fn launch(index: &Path, out: &Path) -> Result<Browser> {
        let profile = tempfile::tempdir()?;
        let started = Instant::now();
        let log = std::fs::File::create(out.join("chromium.log"))?;
        let child = Command::new("chromium")
            .args([
                "--headless=new",
                "--no-sandbox",
                "--enable-unsafe-webgpu",
                "--enable-features=Vulkan",
                "--use-vulkan=swiftshader",
                "--use-webgpu-adapter=swiftshader",
                "--disable-gpu-sandbox",
                "--no-first-run",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                "--remote-debugging-port=0",
                "--hide-scrollbars",
                "--window-size=1400,1100",
            ])
            .arg(format!("--user-data-dir={}", profile.path().display()))
            .arg(format!("file://{}", index.display()))
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(log)
            .spawn()
            .context("headless Chromium is needed for the browser test (apt-get install chromium; .ci/run installs it)")?;
        let mut browser = Browser { child, page: Cdp::none(), started, _profile: profile };
        // Chromium writes the port it listens on into the profile.
        let port_file = browser._profile.path().join("DevToolsActivePort");
        let port = loop {
            if let Some(port) = std::fs::read_to_string(&port_file).ok().and_then(|t| t.lines().next().and_then(|l| l.trim().parse::<u16>().ok())) {
                break port;
            }
            if let Some(status) = browser.child.try_wait()? {
                bail!("Chromium exited ({status}) before it listened: see {}", out.join("chromium.log").display());
            }
            if started.elapsed() > Duration::from_secs(60) {
                bail!("Chromium did not open its DevTools port in 60 s: see {}", out.join("chromium.log").display());
            }
            std::thread::sleep(Duration::from_millis(50));
        };
        let page_ws = loop {
            let list: Value = serde_json::from_str(&http_get(port, "/json/list")?)?;
            if let Some(url) = list.as_array().into_iter().flatten().find(|t| t["type"] == "page").and_then(|t| t["webSocketDebuggerUrl"].as_str()) {
                break url.to_string();
            }
            if started.elapsed() > Duration::from_secs(60) {
                bail!("Chromium shows no page: {list}");
            }
            std::thread::sleep(Duration::from_millis(50));
        };
        browser.page = Cdp::connect(&page_ws)?;
        Ok(browser)
    }

    fn close(mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

impl Drop for Browser {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// A GET on Chromium's DevTools HTTP server (it keeps the connection open: the body is read
/// to its Content-Length).
fn http_get(port: u16, path: &str) -> Result<String> {
    let s = TcpStream::connect(("127.0.0.1", port))?;
    s.set_read_timeout(Some(Duration::from_secs(10)))?;
    write!(&s, "GET {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n\r\n")?;
    let mut reader = BufReader::new(s);
    let mut length = 0usize;
    loop {
        let mut line = String::new();
        reader.read_line(&mut line)?;
        if line == "\r\n" || line.is_empty() {
            break;
        }
        if let Some((k, v)) = line.split_once(':')
            && k.eq_ignore_ascii_case("content-length")
        {
            length = v.trim().parse()?;
        }
    }
    let mut body = vec![0u8; length];
    reader.read_exact(&mut body)?;
    Ok(String::from_utf8(body)?)
}

/// A DevTools-protocol connection: a WebSocket (RFC 6455, text frames, masked from the client)
/// over which commands go out with ids and answers come back with them.
struct Cdp {
    stream: Option<TcpStream>,
    next: u64,
}

impl Cdp {
    fn none() -> Cdp {
        Cdp { stream: None, next: 1 }
    }

    fn connect(url: &str) -> Result<Cdp> {
        let rest = url.strip_prefix("ws://").ok_or_else(|| anyhow!("not a ws:// URL: {url}"))?;
        let (host, path) = rest.split_once('/').ok_or_else(|| anyhow!("no path in {url}"))?;
        let stream = TcpStream::connect(host)?;
        let mut w = stream.try_clone()?;
        write!(
            w,
            "GET /{path} HTTP/1.1\r\nHost: {host}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: Z2xzbC1ydW4td2ViLXRlc3Q=\r\nSec-WebSocket-Version: 13\r\n\r\n"
        )?;
        let mut reader = BufReader::new(stream.try_clone()?);
        let mut status = String::new();
        reader.read_line(&mut status)?;
        if !status.contains(" 101 ") {
            bail!("the DevTools WebSocket refused: {status}");
        }
        loop {
            let mut line = String::new();
            reader.read_line(&mut line)?;
            if line == "\r\n" || line.is_empty() {
                break;
            }
        }
        if !reader.buffer().is_empty() {
            bail!("data before the first frame");
        }
        Ok(Cdp { stream: Some(stream), next: 1 })
    }

    fn stream(&mut self) -> Result<&mut TcpStream> {
        self.stream.as_mut().ok_or_else(|| anyhow!("not connected"))
    }

    fn send(&mut self, text: &str) -> Result<()> {
        let payload = text.as_bytes();
        let mut frame = vec![0x81u8];
        match payload.len() {
            n if n < 126 => frame.push(0x80 | n as u8),
            n if n < 65536 => {
                frame.push(0x80 | 126);
                frame.extend_from_slice(&(n as u16).to_be_bytes());
            }
            n => {
                frame.push(0x80 | 127);
                frame.extend_from_slice(&(n as u64).to_be_bytes());
            }
        }
        let mask = [0x67, 0x6c, 0x73, 0x6c];
        frame.extend_from_slice(&mask);
        frame.extend(payload.iter().enumerate().map(|(i, b)| b ^ mask[i % 4]));
        self.stream()?.write_all(&frame)?;
        Ok(())
    }

    /// The next whole text message (continuation frames joined; pings answered).
    fn receive(&mut self, deadline: Instant) -> Result<String> {
        let mut message = Vec::new();
        loop {
            let left = deadline.saturating_duration_since(Instant::now()).max(Duration::from_millis(1));
            let s = self.stream()?;
            s.set_read_timeout(Some(left))?;
            let mut head = [0u8; 2];
            s.read_exact(&mut head).context("waiting for Chromium")?;
            let (fin, opcode) = (head[0] & 0x80 != 0, head[0] & 0x0f);
            let mut len = u64::from(head[1] & 0x7f);
            if len == 126 {
                let mut b = [0u8; 2];
                s.read_exact(&mut b)?;
                len = u64::from(u16::from_be_bytes(b));
            } else if len == 127 {
                let mut b = [0u8; 8];
                s.read_exact(&mut b)?;
                len = u64::from_be_bytes(b);
            }
            let mut payload = vec![0u8; len as usize];
            s.read_exact(&mut payload)?;
            match opcode {
                0x8 => bail!("Chromium closed the DevTools connection"),
                0x9 => {
                    let mut pong = vec![0x8a, 0x80 | payload.len() as u8, 0, 0, 0, 0];
                    pong.extend_from_slice(&payload);
                    s.write_all(&pong)?;
                    continue;
                }
                0xa => continue,
                _ => message.extend_from_slice(&payload),
            }
            if fin {
                return Ok(String::from_utf8(message)?);
            }
        }
    }

    /// Sends a command and waits `seconds` at most for its answer (events are skipped).
    fn call(&mut self, method: &str, params: Value, seconds: u64) -> Result<Value> {
        let id = self.next;
        self.next += 1;
        self.send(&json!({ "id": id, "method": method, "params": params }).to_string())?;
        let deadline = Instant::now() + Duration::from_secs(seconds);
        loop {
            let answer: Value = serde_json::from_str(&self.receive(deadline).with_context(|| format!("no answer to {method} in {seconds} s"))?)?;
            if answer["id"] != id {
                continue;
            }
            if answer.get("error").is_some() {
                bail!("{method}: {}", answer["error"]);
            }
            return Ok(answer["result"].clone());
        }
    }

    /// The value of a JavaScript expression in the page (a promise is awaited).
    fn eval(&mut self, expression: &str, seconds: u64) -> Result<Value> {
        let r = self.call("Runtime.evaluate", json!({ "expression": expression, "awaitPromise": true, "returnByValue": true }), seconds)?;
        if let Some(e) = r.get("exceptionDetails") {
            bail!("{expression}: {}", e["exception"]["description"].as_str().map_or_else(|| e.to_string(), str::to_string));
        }
        Ok(r["result"]["value"].clone())
    }
}
