//! The runner on a real device (lavapipe when present) with hostile or replaced inputs: sizes
//! over the limits fail before anything is allocated, a large window is read back once for all
//! its probes, and `run_text_with` compiles a lab's replacement sources as their own files.

use glsl_run_front::SourceFile;
use glsl_run_gpu::{BackendChoice, Gpu};
use glsl_run_shadertest::{FileResult, Outcome, Shaders, probe_count, run_text, run_text_with};

fn gpu() -> Gpu {
    Gpu::new(BackendChoice::Vulkan)
        .or_else(|_| Gpu::new(BackendChoice::Auto))
        .expect("no graphics adapter: install Mesa's software drivers (apt-get install mesa-vulkan-drivers)")
}

fn outcome(r: &FileResult) -> String {
    format!("{} {}", r.outcome.word(), r.outcome.reason())
}

/// A lab's file: a passthrough vertex stage and a red fragment shader, probes for green.
const LAB_TEST: &str = "[require]
GLSL >= 1.30

[vertex shader passthrough]

[fragment shader]
#version 130
out vec4 c;
void main() { c = vec4(1.0, 0.0, 0.0, 1.0); }

[test]
clear color 0.0 0.0 1.0 1.0
clear
draw rect -1 -1 2 2
probe rgba 125 125 0.0 1.0 0.0 1.0
relative probe rgb (0.0, 0.0) (0.0, 1.0, 0.0)
";

/// A student's fragment shader: green, with a line that opens a section in a `.shader_test`.
const STUDENT_FRAG: &str = "#version 130
/* Blinn-Phong, as in the lecture:
[see lecture 3, slide 12]
*/
out vec4 c;
void main() { c = vec4(0.0, 1.0, 0.0, 1.0); }
";

#[test]
fn sizes_over_the_limit_fail_with_the_line() {
    let g = gpu();
    let r = run_text(&g, "big.shader_test", "[require]\nSIZE 8193 8193\n\n[test]\nprobe all rgba 0 0 0 1\n");
    assert_eq!(r.outcome.word(), "FAIL", "{}", outcome(&r));
    assert!(r.outcome.reason().starts_with("line 2:") && r.outcome.reason().contains("8192"), "{}", outcome(&r));
    let r = run_text(&g, "big.shader_test", "[test]\ntexture rgbw 0 (65536, 65537)\nprobe all rgba 0 0 0 1\n");
    assert!(r.outcome.reason().starts_with("line 2:") && r.outcome.reason().contains("1..=8192"), "{}", outcome(&r));
    let r = run_text(&g, "big.shader_test", "[test]\ntexture checkerboard 0 0 (65536, 65537) (1, 0, 0, 1) (0, 1, 0, 1)\n");
    assert!(r.outcome.reason().starts_with("line 2:") && r.outcome.reason().contains("1..=8192"), "{}", outcome(&r));
    let r = run_text(&g, "far.shader_test", "[test]\nclear color 0 0 0 1\nclear\nprobe rgba 1000000 1000000 0 0 0 1\n");
    assert!(r.outcome.reason().starts_with("line 4:") && r.outcome.reason().contains("250×250 window"), "{}", outcome(&r));
}

#[test]
fn a_large_window_is_read_back_once_for_all_its_probes() {
    let g = gpu();
    let mut text = String::from("[require]\nSIZE 8192 8192\n\n[test]\nclear color 0.0 1.0 0.0 1.0\nclear\n");
    for i in 0..300 {
        text.push_str(&format!("probe rgba {} {} 0.0 1.0 0.0 1.0\n", i * 27, 8191 - i * 27));
    }
    text.push_str("relative probe rgba (1.0, 1.0) (0.0, 1.0, 0.0, 1.0)\n");
    let start = std::time::Instant::now();
    let r = run_text(&g, "large.shader_test", &text);
    let took = start.elapsed();
    assert_eq!((r.outcome.clone(), r.probes_passed), (Outcome::Pass, 301), "{}", outcome(&r));
    // The read-back and the clear dominate; 300 copies of the 256 MiB picture took 53 s.
    assert!(took < std::time::Duration::from_secs(30), "301 probes of an 8192×8192 window took {took:?}");
}

#[test]
fn replacement_sources_take_the_place_of_the_sections() {
    let g = gpu();
    // The file's own shaders draw red: its green probes fail.
    let own = run_text(&g, "lab.shader_test", LAB_TEST);
    assert_eq!(own.outcome.word(), "FAIL", "{}", outcome(&own));
    assert_eq!(run_text_with(&g, "lab.shader_test", LAB_TEST, &Shaders::default()).outcome, own.outcome);
    // The student's shader, compiled as its own file: the line that looks like a section
    // header is a comment line of the student's source.
    let student = Shaders { vertex: None, fragment: Some(SourceFile::new("blinn-phong.frag", STUDENT_FRAG)), check_nonfinite: false };
    let r = run_text_with(&g, "lab.shader_test", LAB_TEST, &student);
    assert_eq!((r.outcome.clone(), r.probes_passed), (Outcome::Pass, 2), "{}", outcome(&r));
}

#[test]
fn a_vertex_replacement_replaces_the_passthrough() {
    let g = gpu();
    // Half-size rect: the corners keep the clear colour (blue), the centre is green.
    let vs = "#version 130\nin vec4 piglit_vertex;\nvoid main() { gl_Position = vec4(piglit_vertex.xy * 0.5, 0.0, 1.0); }\n";
    let text = LAB_TEST.replace("relative probe rgb (0.0, 0.0) (0.0, 1.0, 0.0)", "relative probe rgb (0.0, 0.0) (0.0, 0.0, 1.0)");
    let both =
        Shaders { vertex: Some(SourceFile::new("half.vert", vs)), fragment: Some(SourceFile::new("blinn-phong.frag", STUDENT_FRAG)), check_nonfinite: false };
    let r = run_text_with(&g, "lab.shader_test", &text, &both);
    assert_eq!((r.outcome.clone(), r.probes_passed), (Outcome::Pass, 2), "{}", outcome(&r));
}

#[test]
fn diagnostics_name_the_replacement_and_its_lines() {
    let g = gpu();
    let mut bad = String::from("#version 130\nout vec4 c;\n");
    for _ in 0..17 {
        bad.push_str("// padding\n");
    }
    bad.push_str("void main() {\n    c = vec4(colr, 1.0);\n}\n");
    let student = Shaders { vertex: None, fragment: Some(SourceFile::new("blinn-phong.frag", bad)), check_nonfinite: false };
    let r = run_text_with(&g, "lab.shader_test", LAB_TEST, &student);
    assert_eq!(r.outcome.word(), "FAIL", "{}", outcome(&r));
    assert!(r.outcome.reason().contains("blinn-phong.frag:21:14"), "{}", outcome(&r));
    assert!(r.diagnostics.as_deref().is_some_and(|d| d.contains("blinn-phong.frag")), "{:?}", r.diagnostics);
    // A replacement for a file with no shader sections gives it a program (fixed-function
    // vertex processing feeds it).
    let bare = "[test]\nclear color 0 0 1 1\nclear\ndraw rect -1 -1 2 2\nprobe all rgba 0 1 0 1\n";
    let r = run_text_with(
        &g,
        "bare.shader_test",
        bare,
        &Shaders { vertex: None, fragment: Some(SourceFile::new("blinn-phong.frag", STUDENT_FRAG)), check_nonfinite: false },
    );
    assert_eq!(r.outcome, Outcome::Pass, "{}", outcome(&r));
}

#[test]
fn probes_are_counted() {
    assert_eq!(probe_count(LAB_TEST), 2);
    assert_eq!(probe_count("[test]\nclear\ndraw rect -1 -1 2 2\n"), 0);
}

#[test]
fn hostile_lines_on_the_device_fail_or_skip() {
    let g = gpu();
    let program = "[require]\nGLSL >= 1.30\n\n[vertex shader passthrough]\n\n[fragment shader]\n#version 130\nuniform vec4 color;\nuniform float w[4];\nuniform sampler2D tex;\nout vec4 c;\nvoid main() { c = color * w[1] + texture(tex, vec2(0.5)); }\n\n[test]\n";
    let lines = [
        "uniform vec4 color[99999999999] 1 2 3 4",
        "uniform float w[18446744073709551616] 1",
        "uniform float w[-1] 1",
        "uniform float w[4] 1",
        "uniform vec4 color.x.y.z 1 2 3 4",
        "uniform int tex 4294967295\ndraw rect -1 -1 2 2\nprobe all rgba 0 0 0 0",
        "uniform int tex -2147483648\ndraw rect -1 -1 2 2\nprobe all rgba 0 0 0 0",
        "texture rgbw 31 (1, 1)\nuniform int tex 31\ndraw rect 1e30 -1e30 inf nan\nprobe all rgba 1 1 1 1",
        "draw rect tex -1 -1 2 2 0 0 1e38 1e38\nprobe rgba 0 0 0.5 0.5 0.5 0.5",
        // Without [vertex data] a draw has no attributes (piglit_vertex reads (0, 0, 0, 1)):
        // nothing is drawn, and no vertex count beyond the runner's bound is.
        "draw arrays GL_TRIANGLES 0 3\nprobe all rgba 1 1 1 1",
        "draw arrays GL_TRIANGLE_FAN 0 2000000",
        "draw rect ortho 0 0 1e9 1e9\nprobe rgba 0 0 0.5 0.5 0.5 0.5",
    ];
    let mut problems = Vec::new();
    for l in lines {
        let text = format!("{program}{l}\n");
        match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| run_text(&g, "hostile.shader_test", &text))) {
            Err(_) => problems.push(format!("panicked on `{l}`")),
            Ok(r) if r.outcome == Outcome::Pass => problems.push(format!("passed `{l}`")),
            Ok(r) => eprintln!("`{l}`: {}", outcome(&r)),
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}
