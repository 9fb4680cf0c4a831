//! Fuzz target: arbitrary bytes through the whole rewrite + translate path.
//!
//! The input is split at the first NUL byte into a vertex and a fragment shader (no NUL: a
//! fragment shader alone). Translation must never panic, whatever the bytes; errors are fine,
//! and so is success. Run with `cargo fuzz run translate` from the repository root (cargo-fuzz;
//! seeds: `shaders-glsl/`).
#![no_main]

use glsl_run_front::{SourceFile, Stage, render_text, translate};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let (vs, fs) = match data.iter().position(|&b| b == 0) {
        Some(i) => (Some(&data[..i]), &data[i + 1..]),
        None => (None, data),
    };
    let mut files = Vec::new();
    let mut stages = Vec::new();
    for (stage, bytes) in [(Stage::Vertex, vs), (Stage::Fragment, Some(fs))] {
        let Some(bytes) = bytes else { continue };
        let f = match SourceFile::from_bytes(format!("fuzz.{}", if stage == Stage::Vertex { "vert" } else { "frag" }), bytes.to_vec()) {
            Ok(f) | Err((f, _)) => f,
        };
        stages.push((stage, files.len()));
        files.push(f);
    }
    if let Err(failed) = translate(&files, &stages) {
        let _ = render_text(&failed.diagnostics, &files);
    }
});
