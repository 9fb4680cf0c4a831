//! glsl-run against the platform's real OpenGL (llvmpipe through EGL here), on the same inputs.
//!
//! Every program in `shaders-glsl/` is rendered on its scene by glsl-run (wgpu, lavapipe) and,
//! from the original GLSL, by OpenGL; every `.shader_test` in `tests/shader_tests/` runs on both.
//! The pictures must agree within [`MAX_NEIGHBOURHOOD`] steps of 255 after a 3×3 neighbourhood
//! minimum (two rasterizers may put an edge pixel on either side; rounding of lighting differs by
//! a step), and a `.shader_test` must get the same verdict from both.
//!
//! Scenes: a lecture program uses its reference scene (`scenes/lecture-scenes.toml`); a corpus
//! program uses `tests/scenes/corpus/<name>.toml` when it needs one (attributes the mesh cannot
//! name, sampler units, a defined input for an undefined operation), else the built-in scene.
//!
//! Known differences are listed in [`KNOWN`] with the reason; the test checks that each still
//! differs, so the list cannot go stale. A failing comparison writes both pictures and a heat
//! map under `target/compare-gl/`.
//!
//! `tests/programs/conventions/<family>-<name>` are programs written from the public naming
//! conventions of course books and tutorial sites (the cookbook's `Light.Ld`, LearnOpenGL's
//! `lightPos`, ogldev's `gWVP`, opengl-tutorial.org's `vertexPosition_modelspace`, ...): each must
//! have every active uniform filled, come out lit (not black, not the clear colour), and agree
//! with OpenGL, on the built-in scene and on `<stem>.toml` beside it, or only on `<stem>.only.toml`
//! when it needs that scene (a course's own conventions file).

use glsl_run_front::{SourceFile, Stage, translate};
use glsl_run_gpu::{BackendChoice, Gpu};
use glsl_run_image::{Image, compare, heat_map};
use glsl_run_render::{Steps, reference, render, render_gl};
use glsl_run_scene::Scene;
use glsl_run_shadertest::{Outcome, run_file, run_text_gl};
use glsl_run_tests::{load, programs, root};

const MAX_NEIGHBOURHOOD: u8 = 2;
/// Small enough for a debug build on two cores; the lecture references are 256².
const SIZE: u32 = 128;

/// Programs and test files whose pictures differ from OpenGL's, and why.
const KNOWN: &[(&str, &str)] = &[
    ("corpus/point-sprite-particles", "gl_PointCoord on a triangle is undefined in GL; Mesa gives (0, 0), glsl-run the value of a one-pixel point, (0.5, 0.5)"),
    (
        "sem-clip-distance-vertex-only",
        "OpenGL FAILs, glsl-run PASSes: GL clips by gl_ClipDistance[i] only while GL_CLIP_DISTANCEi is enabled (GL 3.0 section 2.17) and the file enables none; Mesa 22.3's llvmpipe clips by every distance the vertex shader writes",
    ),
];

fn known(id: &str) -> Option<&'static str> {
    KNOWN.iter().find(|(k, _)| *k == id).map(|(_, why)| *why)
}

fn gpu() -> Gpu {
    Gpu::new(BackendChoice::Vulkan)
        .or_else(|_| Gpu::new(BackendChoice::Auto))
        .expect("no graphics adapter: install Mesa's software drivers (apt-get install mesa-vulkan-drivers)")
}

fn gl() -> glsl_run_gl::Gl {
    glsl_run_gl::Gl::new().expect("OpenGL through EGL is needed for these tests (Mesa's libegl-mesa0 and libgl1-mesa-dri)")
}

fn save(name: &str, ours: &Image, theirs: &Image) -> String {
    let out = root().join("target/compare-gl");
    let _ = std::fs::create_dir_all(&out);
    let stem = name.replace('/', "__");
    let _ = ours.write_png(&out.join(format!("{stem}.glsl-run.png")));
    let _ = theirs.write_png(&out.join(format!("{stem}.opengl.png")));
    if let Some(h) = heat_map(ours, theirs, 16) {
        let _ = h.write_png(&out.join(format!("{stem}.diff.png")));
    }
    format!("see target/compare-gl/{stem}.*.png")
}

fn scene_for(id: &str, stem: &str) -> Scene {
    let r = root();
    let mut scene = if id.starts_with("lecture/") {
        reference::scene_for(&r, stem).unwrap_or_else(|e| panic!("{id}: {e}"))
    } else {
        let p = r.join(format!("tests/scenes/corpus/{stem}.toml"));
        if p.exists() { Scene::load(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display())) } else { Scene::default_scene() }
    };
    scene.window.size = [SIZE, SIZE];
    scene
}

#[test]
fn every_program_renders_as_opengl_renders_it() {
    let g = gpu();
    let mut gl = gl();
    let mut problems = Vec::new();
    let mut compared = 0;
    let mut all = programs("shaders-glsl/lecture");
    all.extend(programs("shaders-glsl/corpus"));
    assert!(all.len() >= 60, "{} programs", all.len());
    for p in &all {
        let id = p.id("shaders-glsl");
        let mut files = Vec::new();
        let mut stages = Vec::new();
        for f in &p.files {
            let name = f.strip_prefix(root()).unwrap_or(f).to_string_lossy().into_owned();
            let stage = Stage::from_path(&name).expect("a shader file");
            stages.push((stage, files.len()));
            files.push(SourceFile::new(name, std::fs::read_to_string(f).expect("readable shader")));
        }
        let (Some(vs), Some(fs)) =
            (files.iter().zip(&stages).find(|(_, s)| s.0 == Stage::Vertex), files.iter().zip(&stages).find(|(_, s)| s.0 == Stage::Fragment))
        else {
            problems.push(format!("{id}: needs a vertex and a fragment shader"));
            continue;
        };
        let (vs, fs) = (vs.0.text.clone(), fs.0.text.clone());
        let t = match translate(&files, &stages) {
            Ok(t) => t,
            Err(f) => {
                problems.push(format!("{id}: does not translate:\n{}", glsl_run_front::render_text(&f.diagnostics, &files)));
                continue;
            }
        };
        let scene = scene_for(&id, &p.stem);
        let (ours, prepared) = match render(&g, &t, &scene, &mut Steps::default()) {
            Ok(x) => x,
            Err(e) => {
                problems.push(format!("{id}: glsl-run cannot render it on {}: {e}", scene.name()));
                continue;
            }
        };
        let theirs = match render_gl(&mut gl, &vs, &fs, &prepared) {
            Ok(i) => i,
            Err(e) => {
                problems.push(format!("{id}: OpenGL cannot render it: {e}"));
                continue;
            }
        };
        compared += 1;
        let d = compare(&ours, &theirs).expect("same size");
        let same = d.max_neighbourhood <= MAX_NEIGHBOURHOOD;
        match (same, known(&id)) {
            (true, None) | (false, Some(_)) => {}
            (false, None) => problems.push(format!("{id}: differs from OpenGL: {d:?} ({})", save(&id, &ours, &theirs))),
            (true, Some(why)) => problems.push(format!("{id}: listed as a known difference ({why}) but now matches OpenGL: remove it from KNOWN")),
        }
    }
    assert!(problems.is_empty(), "{} of {} programs compared:\n{}", problems.len(), all.len(), problems.join("\n"));
    assert_eq!(compared, all.len());
}

#[test]
fn every_shader_test_gets_the_verdict_and_picture_opengl_gives() {
    let g = gpu();
    let mut gl = gl();
    let mut problems = Vec::new();
    let dir = root().join("tests/shader_tests");
    let mut files: Vec<_> = std::fs::read_dir(&dir).expect("tests/shader_tests").flatten().map(|e| e.path()).collect();
    files.retain(|f| f.extension().is_some_and(|e| e == "shader_test"));
    files.sort();
    assert!(files.len() >= 60, "{} files", files.len());
    for f in &files {
        let stem = f.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        let ours = run_file(&g, f);
        let text = std::fs::read_to_string(f).expect("readable test");
        let theirs = run_text_gl(&mut gl, &ours.path, &text);
        let mut why = Vec::new();
        if ours.outcome.word() != theirs.outcome.word() {
            why.push(format!("glsl-run {} ({}), OpenGL {} ({})", ours.outcome.word(), ours.outcome.reason(), theirs.outcome.word(), theirs.outcome.reason()));
        }
        if let (Some(a), Some(b)) = (&ours.image, &theirs.image) {
            match compare(a, b) {
                Some(d) if d.max_neighbourhood > MAX_NEIGHBOURHOOD => why.push(format!("pictures differ: {d:?} ({})", save(&stem, a, b))),
                Some(_) => {}
                None => why.push("framebuffers of different sizes".into()),
            }
        } else if !matches!(ours.outcome, Outcome::Skip(_)) && ours.image.is_some() != theirs.image.is_some() {
            why.push("only one of the two drew anything".into());
        }
        match (why.is_empty(), known(&stem)) {
            (true, None) | (false, Some(_)) => {}
            (false, None) => problems.push(format!("{stem}: {}", why.join("; "))),
            (true, Some(k)) => problems.push(format!("{stem}: listed as a known difference ({k}) but now agrees with OpenGL: remove it from KNOWN")),
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// Whether a picture shows a lit object: at least a tenth of the pixels differ from the clear
/// colour, and those are not dark on average (a program whose uniforms got no value draws black).
fn lit(img: &Image, clear: [f32; 4]) -> Result<(), String> {
    let clear = clear.map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as i32);
    let (mut object, mut brightness) = (0usize, 0usize);
    for px in img.data.chunks_exact(4) {
        if (0..3).any(|c| (i32::from(px[c]) - clear[c]).abs() > 8) {
            object += 1;
            brightness += usize::from(px[0].max(px[1]).max(px[2]));
        }
    }
    let pixels = img.data.len() / 4;
    if object * 10 < pixels {
        return Err(format!("only {object} of {pixels} pixels differ from the clear colour"));
    }
    let mean = brightness / object;
    if mean < 40 {
        return Err(format!("the object is dark: its brightest channel averages {mean}/255"));
    }
    Ok(())
}

#[test]
fn convention_programs_are_filled_lit_and_drawn_as_opengl_draws_them() {
    let g = gpu();
    let mut gl = gl();
    let mut problems = Vec::new();
    let all = programs("tests/programs/conventions");
    assert!(all.len() >= 15, "{} programs", all.len());
    let mut drawn = 0;
    for p in &all {
        let id = p.id("tests/programs");
        let (files, stages) = load(p);
        let text = |s: Stage| files.iter().zip(&stages).find(|(_, x)| x.0 == s).map(|(f, _)| f.text.clone()).unwrap_or_default();
        let (vs, fs) = (text(Stage::Vertex), text(Stage::Fragment));
        let t = match translate(&files, &stages) {
            Ok(t) => t,
            Err(f) => {
                problems.push(format!("{id}: does not translate:\n{}", glsl_run_front::render_text(&f.diagnostics, &files)));
                continue;
            }
        };
        let dir = root().join(&p.dir);
        let (only, also) = (dir.join(format!("{}.only.toml", p.stem)), dir.join(format!("{}.toml", p.stem)));
        let mut scenes = Vec::new();
        if only.exists() {
            scenes.push(Scene::load(&only).unwrap_or_else(|e| panic!("{e}")));
        } else {
            scenes.push(Scene::default_scene());
            if also.exists() {
                scenes.push(Scene::load(&also).unwrap_or_else(|e| panic!("{e}")));
            }
        }
        for mut scene in scenes {
            scene.window.size = [SIZE, SIZE];
            let on = format!("{id} on {}", scene.name());
            let (ours, prepared) = match render(&g, &t, &scene, &mut Steps::default()) {
                Ok(x) => x,
                Err(e) => {
                    problems.push(format!("{on}: glsl-run cannot render it: {e}"));
                    continue;
                }
            };
            let unfilled: Vec<&str> = prepared.report.unfilled.iter().map(|u| u.name.as_str()).collect();
            if !unfilled.is_empty() {
                problems.push(format!("{on}: no convention fills {}", unfilled.join(", ")));
            }
            if let Err(why) = lit(&ours, scene.window.clear) {
                problems.push(format!("{on}: {why} ({})", save(&format!("{id}-unlit"), &ours, &ours)));
            }
            match render_gl(&mut gl, &vs, &fs, &prepared) {
                Ok(theirs) => {
                    drawn += 1;
                    let d = compare(&ours, &theirs).expect("same size");
                    if d.max_neighbourhood > MAX_NEIGHBOURHOOD {
                        problems.push(format!("{on}: differs from OpenGL: {d:?} ({})", save(&id, &ours, &theirs)));
                    }
                }
                Err(e) => problems.push(format!("{on}: OpenGL cannot render it: {e}")),
            }
        }
    }
    assert!(problems.is_empty(), "{} problems in {} programs:\n{}", problems.len(), all.len(), problems.join("\n"));
    assert!(drawn >= all.len());
}
