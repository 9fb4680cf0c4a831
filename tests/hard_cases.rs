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

/// The `[[fault]]`s of `tests/hard-cases/cases.toml`: scene values under which a lecture
/// program meets a case GLSL leaves undefined. On both backends the named site must report
/// where the fault starts, with the same count and first pixel (the sites decide from their
/// arguments, not from how a driver propagates NaN), and the checked program must draw the
/// plain program's picture bit for bit. The table goes to `target/hard-case-faults.md`.
#[test]
fn each_fault_is_found_at_its_site_the_same_on_both_backends() {
    let r = root();
    let dir = r.join("tests/hard-cases");
    let faults = glsl_run_bench::hard_cases::load_faults(&dir.join("cases.toml")).expect("the cases file");
    assert!(faults.len() >= 8, "{} faults", faults.len());
    let vulkan = Gpu::new(BackendChoice::Vulkan).expect("no Vulkan adapter: install Mesa's lavapipe (apt-get install mesa-vulkan-drivers)");
    let gl = Gpu::new(BackendChoice::Gl).expect("wgpu's GL backend needs OpenGL through EGL (Mesa's libegl-mesa0 and libgl1-mesa-dri)");
    let mut problems = Vec::new();
    let mut rows = Vec::new();
    for f in &faults {
        let on_vulkan = glsl_run_bench::hard_cases::run_fault(&vulkan, &r, &dir, f);
        let on_gl = glsl_run_bench::hard_cases::run_fault(&gl, &r, &dir, f);
        let (v, g) = match (on_vulkan, on_gl) {
            (Ok(v), Ok(g)) => (v, g),
            (Err(e), _) | (_, Err(e)) => {
                problems.push(format!("{}: {e}", f.name));
                continue;
            }
        };
        let top = v.started.first();
        if !top.is_some_and(|s| s.0 == f.site && s.2 > 0) {
            problems.push(format!("{}: the first site is {top:?}, not `{}`", f.name, f.site));
        }
        // Site, stage, count and first pixel agree; whether a NaN reached the picture may not.
        let key = |run: &glsl_run_bench::hard_cases::FaultRun| run.started.iter().map(|s| (s.0.clone(), s.1, s.2, s.3.clone())).collect::<Vec<_>>();
        if key(&v) != key(&g) {
            problems.push(format!("{}: Vulkan reports {:?}, GL {:?}", f.name, key(&v), key(&g)));
        }
        for (backend, run) in [("Vulkan", &v), ("GL", &g)] {
            if !run.same_picture {
                problems.push(format!("{}: the checked program's picture differs from the plain program's on {backend}", f.name));
            }
        }
        rows.push((f.clone(), v));
    }
    let table = glsl_run_bench::hard_cases::fault_markdown(&rows, &vulkan.info.name);
    let _ = std::fs::create_dir_all(r.join("target"));
    let _ = std::fs::write(r.join("target/hard-case-faults.md"), &table);
    println!("{table}");
    // See xtask's bench_render: the GL backend's device is kept to the end of the process.
    std::mem::forget(gl);
    assert!(problems.is_empty(), "{}\n\n{table}", problems.join("\n"));
}
