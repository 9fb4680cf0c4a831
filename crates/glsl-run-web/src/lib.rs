//! glsl-run in a browser: the lecture's GLSL translated and drawn by the same Rust code as the
//! CLI, compiled to `wasm32-unknown-unknown` and run on the browser's WebGPU.
//!
//! - `program.rs`: a vertex and a fragment shader translated, and the answer as the page shows
//!   it (WGSL, reflection, diagnostics at `file:line:column`).
//! - `scene.rs`: a scene from TOML text with the page's settings over it (orbit, sliders), and
//!   the sliders a scene offers. No files: a scene that names one is refused with the reason.
//! - `browser.rs` (wasm32 only): what the page's JavaScript calls (`wasm-bindgen`).
//! - `page.rs` (host only): builds the static page (`cargo xtask web`, the browser test).
//!
//! **Architecture invariant:** nothing native reaches the `.wasm`: no EGL (`glsl-run-gl` is a
//! native-only dependency of `glsl-run-render`), no files, no processes, no threads. The draw
//! is `glsl_run_render::prepare_program` and `Prepared::frame`, the CLI's own, so the page's
//! picture is the CLI's.

pub mod program;
pub mod scene;

#[cfg(target_arch = "wasm32")]
mod browser;
#[cfg(not(target_arch = "wasm32"))]
pub mod page;

pub use program::{ProgramText, TranslateReport, translate_program};
pub use scene::{BUILT_IN_SCENE_TEXT, Control, SceneText, Settings, controls, scene_from_text};
