//! What the page's JavaScript calls (`wasm-bindgen`, glue made with `--target no-modules`):
//! `open_device` once, then `render` whenever the editors, the scene or a setting change;
//! `translate` alone gives WGSL and the reflection without drawing.
//!
//! A render translates the program (`program.rs`), builds the scene (`scene.rs`), and draws it
//! with the CLI's own `glsl_run_render::prepare_program` and `Prepared::frame` on the browser's
//! WebGPU; the picture is read back (the same upright RGBA8 bytes `glsl-run render` writes to its
//! PNG) and the page puts it on its canvas. Every answer is JSON text the page parses.

use crate::program::{ProgramText, TranslateReport, translate_program};
use crate::scene::{Control, SceneText, Settings, controls, scene_from_text};
use glsl_run_gpu::{Gpu, Program};
use serde::Serialize;
use std::cell::RefCell;
use std::rc::Rc;
use std::sync::Arc;
use wasm_bindgen::prelude::*;
use web_time::Instant;

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = console, js_name = error)]
    fn console_error(message: &str);
}

thread_local! {
    /// The page's one device, opened by `open_device`.
    static GPU: RefCell<Option<Rc<Gpu>>> = const { RefCell::new(None) };
}

/// Opens the browser's WebGPU device; the adapter's name and backend, as JSON.
#[wasm_bindgen]
pub async fn open_device() -> Result<String, JsError> {
    std::panic::set_hook(Box::new(|info| console_error(&format!("glsl-run-web panicked: {info}"))));
    let gpu = Gpu::in_browser().await.map_err(|e| JsError::new(&e.to_string()))?;
    let info = serde_json::json!({ "name": gpu.info.name, "backend": gpu.info.backend, "driver": gpu.info.driver });
    GPU.with(|g| *g.borrow_mut() = Some(Rc::new(gpu)));
    Ok(info.to_string())
}

/// Translates a program: a [`TranslateReport`] as JSON.
#[wasm_bindgen]
pub fn translate(vertex_name: String, vertex: String, fragment_name: String, fragment: String) -> String {
    let (_, report) = translate_program(&ProgramText { vertex_name, vertex, fragment_name, fragment });
    serde_json::to_string(&report).unwrap_or_default()
}

/// One uniform and where its value came from (`MVPMatrix ← projection × view × model`).
#[derive(Serialize)]
struct Source {
    name: String,
    source: String,
}

/// What a render says besides its picture.
#[derive(Serialize, Default)]
struct RenderReport {
    /// A picture was drawn (else the page keeps the last one).
    picture: bool,
    translation: Option<TranslateReport>,
    /// The scene's or the device's error, in words.
    error: Option<String>,
    width: u32,
    height: u32,
    /// Every filled uniform, and where its value came from.
    sources: Vec<Source>,
    /// Active uniforms nothing filled (zero, as in GL), with the closest name a convention knows.
    unfilled: Vec<String>,
    /// Texture units given a default texture, and lights the scene lacks, in words.
    notes: Vec<String>,
    controls: Vec<Control>,
    translate_ms: f64,
    draw_ms: f64,
}

/// A render's picture (upright RGBA8, `width`×`height`) and its report (JSON).
#[wasm_bindgen]
pub struct Frame {
    pixels: Vec<u8>,
    report: String,
}

#[wasm_bindgen]
impl Frame {
    pub fn pixels(&self) -> Vec<u8> {
        self.pixels.clone()
    }
    pub fn report(&self) -> String {
        self.report.clone()
    }
}

/// Translates the program and draws it on the scene (TOML text) with the page's `settings`
/// (JSON: [`Settings`]).
#[wasm_bindgen]
pub async fn render(
    vertex_name: String,
    vertex: String,
    fragment_name: String,
    fragment: String,
    scene_name: String,
    scene: String,
    settings: String,
) -> Frame {
    let mut report = RenderReport::default();
    let pixels = match GPU.with(|g| g.borrow().clone()) {
        None => Err("no WebGPU device: open_device first".to_string()),
        Some(gpu) => {
            let drawn = render_into(&gpu, &mut report, ProgramText { vertex_name, vertex, fragment_name, fragment }, &scene_name, &scene, &settings).await;
            // Every error scope this render opened is answered here, whether it got to its
            // picture or not: none is left to be blamed on the next render.
            match (drawn, gpu.settle().await) {
                (_, Err(e)) => Err(e.to_string()),
                (drawn, Ok(())) => drawn,
            }
        }
    };
    let pixels = pixels.unwrap_or_else(|message| {
        report.error = Some(message);
        Vec::new()
    });
    report.picture = !pixels.is_empty();
    Frame { pixels, report: serde_json::to_string(&report).unwrap_or_default() }
}

async fn render_into(
    gpu: &Gpu,
    report: &mut RenderReport,
    program: ProgramText,
    scene_name: &str,
    scene_text: &str,
    settings: &str,
) -> Result<Vec<u8>, String> {
    let settings: Settings =
        if settings.trim().is_empty() { Settings::default() } else { serde_json::from_str(settings).map_err(|e| format!("settings: {e}"))? };
    let scene = scene_from_text(&SceneText { name: scene_name, text: scene_text }, &settings).map_err(|e| e.to_string());
    if let Ok(s) = &scene {
        report.controls = controls(s);
    }
    let t = Instant::now();
    let (translation, translated) = translate_program(&program);
    report.translate_ms = t.elapsed().as_secs_f64() * 1e3;
    report.translation = Some(translated);
    let scene = scene?;
    let Some(translation) = translation else { return Ok(Vec::new()) };
    let t = Instant::now();
    let gpu_program = Program::new(gpu, &translation).map_err(|e| e.to_string())?;
    let mut prepared = glsl_run_render::prepare_program(gpu, Arc::new(gpu_program), &scene).map_err(|e| e.to_string())?;
    report.sources = prepared.report.filled.iter().filter(|f| !f.light_off).map(|f| Source { name: f.name.clone(), source: f.source.clone() }).collect();
    report.unfilled = prepared
        .report
        .unfilled
        .iter()
        .map(|u| match &u.closest {
            Some((name, family)) => format!("{} is not filled: it stays zero, as in GL (did you mean {name} ({family})?)", u.name),
            None => format!("{} is not filled: it stays zero, as in GL", u.name),
        })
        .collect();
    report.notes = prepared.texture_notes.clone();
    report.notes.extend(prepared.report.lights_off.iter().map(|l| format!("{l}: the scene has no such light, so it is off")));
    let mut target = prepared.target(gpu).map_err(|e| e.to_string())?;
    prepared.frame(gpu, &mut target).map_err(|e| e.to_string())?;
    let image = target.read_in_browser(gpu).await.map_err(|e| e.to_string())?;
    report.draw_ms = t.elapsed().as_secs_f64() * 1e3;
    (report.width, report.height) = (image.width, image.height);
    Ok(image.data)
}
