//! Numerical hard cases (`tests/hard-cases/cases.toml`): defined answers that stress f32 and
//! the lecture's formulas — huge and tiny shininess, grazing light, point lights at 1e-3 and
//! 1e6, attenuation coefficients from 1e-8 to 1e8, normals of length 1e-3 and 1e3, a spot
//! cutoff of exactly cos = 1, fog beyond its end. Each is drawn by glsl-run (lavapipe) and by
//! real OpenGL from the same inputs and scored against the exact f64 answer; a case fails when
//! glsl-run is worse than OpenGL by more than 1/255 (max or mean error). The table goes to
//! `target/hard-cases.md` (`cargo xtask hard-cases` prints it for every backend).

use glsl_run_bench::hard_cases::{load, markdown, run};
use glsl_run_gpu::{BackendChoice, Gpu};
use glsl_run_tests::root;

#[test]
fn glsl_run_is_never_worse_than_opengl_on_the_hard_cases() {
    let r = root();
    let dir = r.join("tests/hard-cases");
    let cases = load(&dir.join("cases.toml")).expect("the cases file");
    assert!(cases.len() >= 20, "{} cases", cases.len());
    let gpu = Gpu::new(BackendChoice::Vulkan)
        .or_else(|_| Gpu::new(BackendChoice::Auto))
        .expect("no graphics adapter: install Mesa's software drivers (apt-get install mesa-vulkan-drivers)");
    let mut gl = glsl_run_gl::Gl::new().expect("OpenGL through EGL is needed for this test (Mesa's libegl-mesa0 and libgl1-mesa-dri)");
    let mut rows = Vec::new();
    let mut problems = Vec::new();
    for c in &cases {
        match run(&gpu, Some(&mut gl), &r, &dir, c) {
            Ok(row) => {
                if row.worse_than_gl(1.0) {
                    problems.push(format!("{}: glsl-run {:?}, OpenGL {:?}", c.name, row.ours, row.gl));
                }
                rows.push(row);
            }
            Err(e) => problems.push(format!("{}: {e}", c.name)),
        }
    }
    let table = markdown(&rows, &gpu.info.name, Some(&gl.renderer));
    let _ = std::fs::create_dir_all(r.join("target"));
    let _ = std::fs::write(r.join("target/hard-cases.md"), &table);
    println!("{table}");
    assert!(problems.is_empty(), "{}\n\n{table}", problems.join("\n"));
}
