//! Builds the static page into one folder (`cargo xtask web` → `target/web/`; the browser test
//! builds the same): the crate compiled to `wasm32-unknown-unknown` (in its own target folder,
//! `target/web-build/`, so that a build from inside `cargo test` never waits on the outer
//! cargo's lock), `wasm-bindgen --target no-modules` for the JavaScript glue, the `.wasm` also
//! embedded as base64 in a script (a page opened from `file://` may not fetch files), the
//! lecture programs and their scenes as presets, and `page/index.html` and `page/app.js`.
//!
//! Each tool that is missing is an error that says how to install it: the test that builds the
//! page fails with it, it never passes without a page.

use base64::Engine;
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

#[derive(Debug, thiserror::Error)]
pub enum PageError {
    #[error("{what}: {source}")]
    Io { what: String, source: std::io::Error },
    #[error("cargo could not build glsl-run-web for wasm32-unknown-unknown{hint}\n{stderr}")]
    WasmBuild { hint: &'static str, stderr: String },
    #[error(
        "`wasm-bindgen` is {found}; the page needs wasm-bindgen-cli {wanted}, the version of the wasm-bindgen crate in Cargo.lock: `cargo install wasm-bindgen-cli --version {wanted}` (.ci/run installs it)"
    )]
    Bindgen { found: String, wanted: String },
    #[error("wasm-bindgen failed: {0}")]
    BindgenRun(String),
    #[error("{0}")]
    Presets(String),
}

fn io(what: impl Into<String>) -> impl FnOnce(std::io::Error) -> PageError {
    let what = what.into();
    move |source| PageError::Io { what, source }
}

/// One preset of the page's menu: a lecture program and the scene it is drawn on.
#[derive(Clone, Debug, Serialize)]
pub struct Preset {
    pub name: String,
    pub vertex_name: String,
    pub vertex: String,
    pub fragment_name: String,
    pub fragment: String,
    /// `three-lights.toml`, or `built-in` for the built-in scene.
    pub scene_name: String,
    pub scene: String,
}

/// Every lecture program (`shaders-glsl/lecture/`), sorted, with the scene
/// `scenes/lecture-scenes.toml` maps it to (the CLI's choice), else the built-in scene.
pub fn presets(root: &Path) -> Result<Vec<Preset>, PageError> {
    let map_path = root.join("scenes/lecture-scenes.toml");
    let map_text = std::fs::read_to_string(&map_path).map_err(io(map_path.display().to_string()))?;
    let map: std::collections::BTreeMap<String, String> = toml::from_str(&map_text).map_err(|e| PageError::Presets(format!("{}: {e}", map_path.display())))?;
    let mut out = Vec::new();
    for name in glsl_run_render::reference::programs(root) {
        let read = |p: PathBuf| std::fs::read_to_string(&p).map_err(io(p.display().to_string()));
        let dir = root.join("shaders-glsl/lecture");
        let (scene_name, scene) = match map.get(&name) {
            Some(file) => (file.clone(), read(root.join("scenes").join(file))?),
            None => ("built-in".to_string(), crate::BUILT_IN_SCENE_TEXT.to_string()),
        };
        out.push(Preset {
            vertex_name: format!("{name}.vert"),
            vertex: read(dir.join(format!("{name}.vert")))?,
            fragment_name: format!("{name}.frag"),
            fragment: read(dir.join(format!("{name}.frag")))?,
            name,
            scene_name,
            scene,
        });
    }
    if out.is_empty() {
        return Err(PageError::Presets(format!("no lecture programs in {}", root.join("shaders-glsl/lecture").display())));
    }
    Ok(out)
}

/// The version of the `wasm-bindgen` crate in `Cargo.lock`: the CLI must be the same.
pub fn locked_wasm_bindgen(root: &Path) -> Result<String, PageError> {
    let lock = std::fs::read_to_string(root.join("Cargo.lock")).map_err(io("Cargo.lock"))?;
    let mut lines = lock.lines();
    while let Some(l) = lines.next() {
        if l == "name = \"wasm-bindgen\""
            && let Some(v) = lines.next().and_then(|v| v.strip_prefix("version = \"")).and_then(|v| v.strip_suffix('"'))
        {
            return Ok(v.to_string());
        }
    }
    Err(PageError::Presets("Cargo.lock has no wasm-bindgen crate".into()))
}

/// What a build made, and how long its steps took.
#[derive(Clone, Debug)]
pub struct Built {
    /// The page's folder (`index.html` inside).
    pub dir: PathBuf,
    pub wasm_bytes: u64,
    pub wasm_gzip_bytes: u64,
    pub steps: Vec<(&'static str, std::time::Duration)>,
}

/// Builds the page from the repository at `root` into `target_dir/web/`.
pub fn build(root: &Path, target_dir: &Path) -> Result<Built, PageError> {
    let mut steps = Vec::new();
    let wanted = locked_wasm_bindgen(root)?;
    let found = Command::new("wasm-bindgen")
        .arg("--version")
        .stdin(Stdio::null())
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|e| format!("not installed ({e})"));
    if found != format!("wasm-bindgen {wanted}") {
        return Err(PageError::Bindgen { found: format!("`{found}`"), wanted });
    }

    let t = std::time::Instant::now();
    let build_dir = target_dir.join("web-build");
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let out = Command::new(cargo)
        .args(["build", "--release", "--target", "wasm32-unknown-unknown", "-p", "glsl-run-web", "--target-dir"])
        .arg(&build_dir)
        .current_dir(root)
        // The outer cargo's settings for the host (a test's RUSTFLAGS, its target) are not the page's.
        .env_remove("RUSTFLAGS")
        .env_remove("CARGO_BUILD_TARGET")
        .env_remove("CARGO_ENCODED_RUSTFLAGS")
        // The page needs no debugger's tables (the workspace's release profile keeps line tables).
        .env("CARGO_PROFILE_RELEASE_DEBUG", "false")
        .stdin(Stdio::null())
        .output()
        .map_err(io("cargo"))?;
    if !out.status.success() {
        let stderr = String::from_utf8_lossy(&out.stderr).to_string();
        let hint = if stderr.contains("wasm32-unknown-unknown")
            && (stderr.contains("target may not be installed") || stderr.contains("can't find crate for `core`"))
        {
            ": the target is not installed (`rustup target add wasm32-unknown-unknown`; .ci/run does it)"
        } else {
            ""
        };
        return Err(PageError::WasmBuild { hint, stderr });
    }
    steps.push(("cargo build (wasm32)", t.elapsed()));

    let t = std::time::Instant::now();
    let wasm = build_dir.join("wasm32-unknown-unknown/release/glsl_run_web.wasm");
    let glue = build_dir.join("bindgen");
    let out = Command::new("wasm-bindgen")
        .args(["--target", "no-modules", "--no-typescript", "--out-dir"])
        .arg(&glue)
        .arg(&wasm)
        .stdin(Stdio::null())
        .output()
        .map_err(io("wasm-bindgen"))?;
    if !out.status.success() {
        return Err(PageError::BindgenRun(String::from_utf8_lossy(&out.stderr).to_string()));
    }
    steps.push(("wasm-bindgen", t.elapsed()));

    let dir = target_dir.join("web");
    std::fs::create_dir_all(&dir).map_err(io(dir.display().to_string()))?;
    let copy = |from: &Path, to: &str| std::fs::copy(from, dir.join(to)).map(|_| ()).map_err(io(from.display().to_string()));
    copy(&glue.join("glsl_run_web.js"), "glsl_run_web.js")?;
    copy(&glue.join("glsl_run_web_bg.wasm"), "glsl_run_web_bg.wasm")?;
    let wasm_bytes = std::fs::read(glue.join("glsl_run_web_bg.wasm")).map_err(io("glsl_run_web_bg.wasm"))?;
    let inline = format!(
        "// The page's .wasm (glsl_run_web_bg.wasm beside this file), embedded: a page opened from file:// may not fetch it.\nvar GLSL_RUN_WASM = \"{}\";\n",
        base64::engine::general_purpose::STANDARD.encode(&wasm_bytes)
    );
    let write = |name: &str, text: &str| std::fs::write(dir.join(name), text).map_err(io(name.to_string()));
    write("glsl_run_web_wasm.js", &inline)?;
    let presets = serde_json::to_string_pretty(&presets(root)?).map_err(|e| PageError::Presets(e.to_string()))?;
    write(
        "presets.js",
        &format!("// The lecture programs (shaders-glsl/lecture/) and the scenes scenes/lecture-scenes.toml gives them.\nvar GLSL_RUN_PRESETS = {presets};\n"),
    )?;
    write("index.html", include_str!("../page/index.html"))?;
    write("app.js", include_str!("../page/app.js"))?;
    steps.push(("page", t.elapsed()));
    let wasm_gzip_bytes = gzip_size(&dir.join("glsl_run_web_bg.wasm"));
    Ok(Built { dir, wasm_bytes: wasm_bytes.len() as u64, wasm_gzip_bytes, steps })
}

/// Bytes of `file` compressed by `gzip -9` (what a static host sends), or 0 without gzip.
fn gzip_size(file: &Path) -> u64 {
    Command::new("gzip").arg("-9c").arg(file).stdin(Stdio::null()).output().map_or(0, |o| o.stdout.len() as u64)
}

/// The target folder cargo builds into: `CARGO_TARGET_DIR`, else `target/` in `root`.
pub fn target_dir(root: &Path) -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) if Path::new(&d).is_absolute() => PathBuf::from(d),
        Some(d) => root.join(d),
        None => root.join("target"),
    }
}
