//! The `glsl-run` command as a user meets it: exit codes, output files, stdin, JSON
//! diagnostics, and no partial output when something fails.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_glsl-run"));
    c.current_dir(root());
    c
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("run glsl-run")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

fn tmpdir(name: &str) -> PathBuf {
    let d = root().join("target").join("cli-tests").join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("mkdir");
    d
}

#[test]
fn translate_prints_wgsl_for_a_program() {
    let o = run(&["translate", "shaders-glsl/lecture/directional-light.vert", "shaders-glsl/lecture/directional-light.frag"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(out.contains("@vertex") && out.contains("@fragment"), "{out}");
    assert!(out.contains("var<uniform> fragment_uniforms: FragmentUniforms"));
}

#[test]
fn translate_writes_files_into_a_directory() {
    let d = tmpdir("outdir");
    let ds = d.to_string_lossy().into_owned();
    let o = run(&["translate", "shaders-glsl/lecture/multi-light.vert", "shaders-glsl/lecture/multi-light.frag", "-o", &ds]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    for f in ["multi-light.vert.wgsl", "multi-light.frag.wgsl", "multi-light.reflect.json"] {
        assert!(d.join(f).is_file(), "missing {f}");
    }
    let json: serde_json::Value = serde_json::from_slice(&std::fs::read(d.join("multi-light.reflect.json")).expect("read")).expect("json");
    let names: Vec<&str> = json["uniforms"].as_array().expect("uniforms").iter().filter_map(|u| u["name"].as_str()).collect();
    assert!(names.contains(&"Lights[2].color"), "{names:?}");
    let leftovers: Vec<_> = std::fs::read_dir(&d).expect("ls").flatten().filter(|e| e.file_name().to_string_lossy().ends_with(".tmp")).collect();
    assert!(leftovers.is_empty());
}

#[test]
fn a_shader_error_exits_1_and_writes_nothing() {
    let d = tmpdir("failing");
    let src = d.join("bad.frag");
    std::fs::write(&src, "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0) * missing; }\n").expect("write");
    let o = run(&["translate", &src.to_string_lossy(), "-o", &d.to_string_lossy()]);
    assert_eq!(o.status.code(), Some(1));
    let err = text(&o.stderr);
    assert!(err.contains("bad.frag:3:31"), "{err}");
    assert!(err.contains("missing"), "{err}");
    let files: Vec<String> = std::fs::read_dir(&d).expect("ls").flatten().map(|e| e.file_name().to_string_lossy().into_owned()).collect();
    assert_eq!(files, ["bad.frag"], "no output may be written on failure");
}

#[test]
fn usage_and_io_errors_exit_2() {
    let o = run(&["translate", "no/such/file.frag"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("no/such/file.frag"));
    let o = run(&["translate", "README.md"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("cannot tell the stage"), "{}", text(&o.stderr));
    let o = run(&["translate"]);
    assert_eq!(o.status.code(), Some(2));
    let o = run(&["frobnicate"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn help_lists_the_commands() {
    let o = run(&["--help"]);
    assert_eq!(o.status.code(), Some(0));
    assert!(text(&o.stdout).contains("translate"));
    let o = run(&["translate", "--help"]);
    assert!(text(&o.stdout).contains("--out-dir"));
}

#[test]
fn stdin_with_an_explicit_stage() {
    let mut child =
        bin().args(["translate", "-", "--stage", "fragment"]).stdin(Stdio::piped()).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().expect("spawn");
    child.stdin.take().expect("stdin").write_all(b"#version 330 core\nout vec4 c;\nvoid main() { c = vec4(gl_FragCoord.xy, 0.0, 1.0); }\n").expect("write");
    let o = child.wait_with_output().expect("wait");
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("@fragment"));
}

#[test]
fn json_diagnostics() {
    let d = tmpdir("json");
    let src = d.join("bad.frag");
    std::fs::write(&src, "#version 330 core\nout vec4 c;\nvoid main() {\n  c = vec3(1.0);\n}\n").expect("write");
    let o = run(&["translate", &src.to_string_lossy(), "--format", "json"]);
    assert_eq!(o.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json on stdout");
    let d0 = &v["diagnostics"][0];
    assert_eq!(d0["severity"], "error");
    assert_eq!(d0["line"], 4);
    assert_eq!(d0["column"], 7);
}

#[test]
fn bytes_that_are_not_utf8_warn_in_comments_and_fail_outside() {
    // A Latin-1 comment (GL drivers accept it): a warning at the byte, and the program runs.
    let d = tmpdir("utf8");
    let src = d.join("bytes.frag");
    std::fs::write(&src, b"#version 330 core\nout vec4 c; // caf\xe9 \xff\xfe\nvoid main() { c = vec4(1.0); }\n").expect("write");
    let o = run(&["translate", &src.to_string_lossy()]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let err = text(&o.stderr);
    assert!(err.contains("bytes.frag:2:19") && err.contains("warning") && err.contains("UTF-8"), "{err}");
    // Outside a comment the byte is a positioned error.
    std::fs::write(&src, b"#version 330 core\nout vec4 c; \xe9\nvoid main() { c = vec4(1.0); }\n").expect("write");
    let o = run(&["translate", &src.to_string_lossy()]);
    assert_eq!(o.status.code(), Some(1));
    let err = text(&o.stderr);
    assert!(err.contains("bytes.frag:2:13") && err.contains("error"), "{err}");
}

#[test]
fn a_fragment_input_no_vertex_output_writes_is_an_error_only_when_read() {
    // Read (a typo, `TexCoord` for the vertex shader's `TexCoord0`, or a missing geometry
    // stage): an error at the input that says both; declared and never read: accepted, as GL.
    let d = tmpdir("unwritten");
    let (vs, fs) = (d.join("t.vert"), d.join("t.frag"));
    std::fs::write(
        &vs,
        "#version 330 core\nin vec4 VertexPosition;\nout vec2 TexCoord0;\nvoid main() { TexCoord0 = vec2(1); gl_Position = VertexPosition; }\n",
    )
    .expect("write");
    std::fs::write(&fs, "#version 330 core\nin vec2 TexCoord;\nout vec4 c;\nvoid main() { c = vec4(TexCoord, 0.0, 1.0); }\n").expect("write");
    let o = run(&["translate", &vs.to_string_lossy(), &fs.to_string_lossy()]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stderr));
    let err = text(&o.stderr);
    assert!(err.contains("error: fragment shader input `TexCoord` is not written by the vertex shader") && err.contains("t.frag:2:9"), "{err}");
    assert!(err.contains("geometry"), "{err}");
    std::fs::write(&fs, "#version 330 core\nin vec2 TexCoord;\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n").expect("write");
    let o = run(&["translate", &vs.to_string_lossy(), &fs.to_string_lossy()]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
}

#[test]
fn outputs_no_code_writes_are_warnings_at_their_declarations() {
    let d = tmpdir("never-written");
    let (vs, fs) = (d.join("n.vert"), d.join("n.frag"));
    std::fs::write(&vs, "#version 330 core\nin vec4 P;\nout vec3 Normal;\nout vec4 Color;\nvoid main() { Color = P; }\n").expect("write");
    std::fs::write(
        &fs,
        "#version 330 core\nin vec3 Normal;\nin vec4 Color;\nout vec4 FragColor;\nout vec4 Second;\nvoid main() { FragColor = Color + vec4(Normal, 0.0); }\n",
    )
    .expect("write");
    let o = run(&["translate", &vs.to_string_lossy(), &fs.to_string_lossy()]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let err = text(&o.stderr);
    for (want, at) in [
        ("the vertex shader never writes `gl_Position`", "n.vert:5:6"),
        ("vertex shader output `Normal` is read by the fragment shader but never written", "n.vert:3:10"),
        ("fragment shader output `Second` is never written", "n.frag:5:10"),
    ] {
        assert!(err.contains(want) && err.contains(at), "{want} at {at}:\n{err}");
    }
    assert!(!err.contains("`Color` is read by the fragment shader but never written"), "{err}");
}

#[test]
fn subroutine_uniforms_call_the_function_chosen_for_them() {
    let d = tmpdir("subroutine");
    let fs = d.join("s.frag");
    std::fs::write(
        &fs,
        "#version 400\nsubroutine vec4 colorType(float k);\nsubroutine uniform colorType pickColor;\nout vec4 c;\n\
         subroutine(colorType) vec4 green(float k) { return vec4(0.0, k, 0.0, 1.0); }\n\
         subroutine(colorType) vec4 red(float k) { return vec4(k, 0.0, 0.0, 1.0); }\n\
         void main() { c = pickColor(1.0); }\n",
    )
    .expect("write");
    let f = fs.to_string_lossy();
    // Not chosen: the first function of the type, with a warning at the uniform.
    let o = run(&["translate", &f]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("green("), "{}", text(&o.stdout));
    assert!(text(&o.stderr).contains("subroutine uniform `pickColor` is not set") && text(&o.stderr).contains("s.frag:3:30"), "{}", text(&o.stderr));
    // Chosen on the command line.
    let o = run(&["translate", "--subroutine", "pickColor=red", &f]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("red(") && !text(&o.stderr).contains("not set"), "{}", text(&o.stderr));
    // A function of another type, or a uniform the program lacks: errors.
    let o = run(&["translate", "--subroutine", "pickColor=blue", &f]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o.stderr).contains("`blue` is not a function of subroutine type `colorType`") && text(&o.stderr).contains("`green`, `red`"),
        "{}",
        text(&o.stderr)
    );
    let o = run(&["translate", "--subroutine", "pick=red", &f]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("subroutine uniform `pick`"), "{}", text(&o.stderr));
    let o = run(&["translate", "--subroutine", "pick", &f]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn warnings_for_inactive_uniforms_do_not_fail() {
    let d = tmpdir("warn");
    let src = d.join("w.frag");
    std::fs::write(&src, "#version 330 core\nuniform float unused;\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n").expect("write");
    let o = run(&["translate", &src.to_string_lossy()]);
    assert_eq!(o.status.code(), Some(0));
    let err = text(&o.stderr);
    assert!(err.contains("warning: uniform `unused` is declared but never used") && err.contains("w.frag:2:15"), "{err}");
}

fn xdg() -> String {
    let d = root().join("target").join("xdg");
    let _ = std::fs::create_dir_all(&d);
    d.to_string_lossy().into_owned()
}

fn render(args: &[&str]) -> Output {
    bin().env("XDG_RUNTIME_DIR", xdg()).arg("render").args(args).output().expect("run glsl-run render")
}

#[test]
fn render_writes_a_png_on_the_default_scene() {
    let d = tmpdir("render-default");
    let out = d.join("dl.png");
    let o = render(&["shaders-glsl/lecture/directional-light", "--size", "64x64", "-o", &out.to_string_lossy(), "--timings"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let err = text(&o.stderr);
    assert!(err.contains("MVPMatrix") && err.contains("model-view-projection matrix [lecture: MVPMatrix]"), "{err}");
    assert!(err.contains("positions and directions in eye space"), "{err}");
    assert!(err.contains("readback") && err.contains("PNG write"), "{err}");
    let img = glsl_run_image::Image::read_png(&out).expect("png");
    assert_eq!((img.width, img.height), (64, 64));
    // The sphere is in the middle, the clear colour in the corner.
    assert_ne!(img.pixel(32, 32), img.pixel(1, 1));
}

#[test]
fn render_the_torus_knot_scene() {
    // The built-in (2, 3) torus knot: 256 segments × 24 rings, two triangles each.
    let d = tmpdir("render-knot");
    let out = d.join("k.png");
    let o = render(&["shaders-glsl/lecture/blinn-phong", "--scene", "scenes/torus-knot.toml", "--size", "64x64", "-o", &out.to_string_lossy()]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains("12288 triangles"), "{}", text(&o.stderr));
    assert!(out.is_file());
}

#[test]
fn render_an_obj_mesh_with_msaa() {
    let d = tmpdir("render-obj");
    let out = d.join("t.png");
    let o = render(&["shaders-glsl/lecture/lambert", "--scene", "tests/scenes/obj-mesh.toml", "-o", &out.to_string_lossy()]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains("4 triangles"), "{}", text(&o.stderr));
    assert!(out.is_file());
}

#[test]
fn uniforms_table_overrides_conventions() {
    let d = tmpdir("render-override");
    let out = d.join("o.png");
    let o = render(&["shaders-glsl/lecture/directional-light", "--scene", "tests/scenes/override.toml", "-o", &out.to_string_lossy()]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let img = glsl_run_image::Image::read_png(&out).expect("png");
    let p = img.pixel(32, 28);
    assert!(p[0] > 40 && p[1] == 0 && p[2] == 0, "lit by red only: {p:?}");
}

#[test]
fn set_gives_any_uniform_a_value_and_says_so() {
    let d = tmpdir("render-set");
    let out = d.join("o.png");
    let o = render(&[
        "shaders-glsl/lecture/directional-light",
        "--size",
        "64x64",
        "--set",
        "LightColor=1,0,0",
        "--set",
        "Ambient=[0, 0, 0]",
        "-o",
        &out.to_string_lossy(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let err = text(&o.stderr);
    assert!(err.contains("LightColor                   ← --set on the command line"), "{err}");
    let p = glsl_run_image::Image::read_png(&out).expect("png").pixel(32, 28);
    assert!(p[0] > 40 && p[1] == 0 && p[2] == 0, "lit by red only: {p:?}");
    for (set, words) in [
        ("NoSuchUniform=1", vec!["--set NoSuchUniform", "no uniform of this name"]),
        ("LightColor=1,x,0", vec!["--set LightColor=1,x,0", "`x` is not a finite number"]),
        ("LightColor", vec!["expected NAME=VALUE"]),
        ("LightColor=1,0", vec!["--set LightColor", "vec3", "found 2"]),
    ] {
        let o = render(&["shaders-glsl/lecture/directional-light", "--size", "16x16", "--set", set, "-o", &d.join("bad.png").to_string_lossy()]);
        assert_eq!(o.status.code(), Some(2), "{set}: {}", text(&o.stderr));
        let err = text(&o.stderr);
        assert!(words.iter().all(|w| err.contains(w)), "{set}: {err}");
    }
}

#[test]
fn a_lecture_program_takes_its_scene() {
    let d = tmpdir("render-lecture-scene");
    let out = d.join("fog.png");
    let o = render(&["shaders-glsl/lecture/fog-exp.vert", "shaders-glsl/lecture/fog-exp.frag", "--size", "64x64", "-o", &out.to_string_lossy()]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let err = text(&o.stderr);
    assert!(err.contains("rendered scenes/fog.toml") && err.contains("FogDensity") && err.contains("lecture-scenes.toml"), "{err}");
    // The clear colour of the fog scene, not the built-in one's.
    assert_eq!(glsl_run_image::Image::read_png(&out).expect("png").pixel(0, 0)[0], 153);
}

#[test]
fn unfilled_names_get_the_closest_known_name() {
    let d = tmpdir("render-suggestion");
    let (vs, fs) = (d.join("typo.vert"), d.join("typo.frag"));
    std::fs::write(&vs, "#version 330\nin vec3 VertexPosition;\nuniform mat4 MVP;\nvoid main() { gl_Position = MVP * vec4(VertexPosition, 1.0); }\n")
        .expect("write");
    std::fs::write(&fs, "#version 330\nstruct L { vec3 La; vec3 Lx; };\nuniform L Light;\nout vec4 c;\nvoid main() { c = vec4(Light.La + Light.Lx, 1.0); }\n")
        .expect("write");
    let o = render(&[&vs.to_string_lossy(), &fs.to_string_lossy(), "--size", "16x16", "-o", &d.join("typo.png").to_string_lossy()]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let err = text(&o.stderr);
    assert!(err.contains("Light.La                     ← light 0 (directional): ambient colour [cookbook: Light.La]"), "{err}");
    assert!(err.contains("Light.Lx                     (no value: zero, as in GL; did you mean `Light.La` (cookbook)?)"), "{err}");
}

#[test]
fn bad_scenes_name_the_file_and_key_and_write_nothing() {
    let d = tmpdir("render-bad");
    for (scene, words) in [
        ("bad-key.toml", vec!["bad-key.toml", "colour", "line 3"]),
        ("missing-obj.toml", vec!["missing-obj.toml", "mesh.path", "no-such-mesh.obj"]),
        ("unknown-uniform.toml", vec!["unknown-uniform.toml", "uniforms.Shinyness", "no uniform"]),
        ("wrong-type.toml", vec!["wrong-type.toml", "uniforms.LightColor", "vec3"]),
    ] {
        let out = d.join("never.png");
        let o = render(&["shaders-glsl/lecture/directional-light", "--scene", &format!("tests/scenes/{scene}"), "-o", &out.to_string_lossy()]);
        assert_eq!(o.status.code(), Some(2), "{scene}: {}", text(&o.stderr));
        let err = text(&o.stderr);
        for w in words {
            assert!(err.contains(w), "{scene}: `{w}` missing from: {err}");
        }
        assert!(!out.exists(), "{scene}: an output file was written");
    }
    let leftovers = std::fs::read_dir(&d).expect("ls").count();
    assert_eq!(leftovers, 0);
}

#[test]
fn render_reports_shader_errors_with_exit_1() {
    let d = tmpdir("render-shader-error");
    let v = d.join("a.vert");
    let f = d.join("a.frag");
    std::fs::write(&v, "#version 330 core\nin vec4 VertexPosition;\nvoid main() { gl_Position = VertexPosition; }\n").expect("w");
    std::fs::write(&f, "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0) * undefined; }\n").expect("w");
    let out = d.join("a.png");
    let o = render(&[&v.to_string_lossy(), &f.to_string_lossy(), "-o", &out.to_string_lossy()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("a.frag:3:31"), "{}", text(&o.stderr));
    assert!(!out.exists());
}

#[test]
fn info_lists_adapters() {
    let o = bin().env("XDG_RUNTIME_DIR", xdg()).arg("info").output().expect("run");
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("selected:"));
}

#[test]
fn check_nonfinite_finds_the_division_by_zero_and_names_it() {
    let d = tmpdir("nonfinite");
    let out = d.join("spot.png");
    let o = run(&[
        "render",
        "tests/nonfinite/spot-falloff",
        "--scene",
        "tests/nonfinite/hard-edged-spot.toml",
        "-o",
        &out.to_string_lossy(),
        "--check-nonfinite",
        "-q",
    ]);
    let s = text(&o.stdout);
    assert_eq!(o.status.code(), Some(1), "{s}{}", text(&o.stderr));
    assert!(s.contains("NON-FINITE:") && s.contains("an infinity"), "{s}");
    assert!(s.contains("tests/nonfinite/spot-falloff.frag:17:43: `(cosAngle - OuterCos) / (InnerCos - OuterCos)` (fragment stage)"), "{s}");
    assert!(s.contains("reached a colour output"), "{s}");
    let site_mask = glsl_run_image::Image::read_png(&d.join("spot.nonfinite.site3.png")).expect("the site's mask");
    assert!(site_mask.data.chunks_exact(4).any(|p| p == [255, 0, 0, 255]));
    let mask = glsl_run_image::Image::read_png(&d.join("spot.nonfinite.png")).expect("the mask");
    // Yellow (infinity) pixels on the sphere, dimmed picture elsewhere.
    assert!(mask.data.chunks_exact(4).any(|p| p == [255, 255, 0, 255]));
    assert!(out.is_file());
}

#[test]
fn check_nonfinite_passes_a_well_behaved_program() {
    let d = tmpdir("finite");
    let out = d.join("bp.png");
    let o = run(&["render", "shaders-glsl/lecture/blinn-phong", "--size", "96x96", "-o", &out.to_string_lossy(), "--check-nonfinite", "-q"]);
    let s = text(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{s}{}", text(&o.stderr));
    assert!(s.contains("no NaN or infinite colour in any of the 9216 pixels"), "{s}");
    assert!(!d.join("bp.nonfinite.png").exists());
}

#[test]
fn bench_prints_a_table_and_draws_the_plot() {
    let d = tmpdir("bench");
    let plot = d.join("plot.png");
    let o = run(&[
        "bench",
        "--tessellations",
        "8x4,16x8",
        "--sizes",
        "64",
        "--samples",
        "1",
        "--frames",
        "1",
        "--iterations",
        "2",
        "--format",
        "json",
        "--plot",
        &plot.to_string_lossy(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    let points = v["points"].as_array().expect("points");
    // Two tessellations × per-vertex and per-fragment lighting.
    assert_eq!(points.len(), 4, "{v}");
    assert!(points.iter().all(|p| p["frame_ms"].as_f64().is_some_and(|t| t > 0.0) && p["mean_error"].as_f64().is_some()));
    assert!(points.iter().any(|p| p["pareto"] == true));
    assert!(v["translate"].as_array().is_some_and(|t| t.len() >= 13), "{v}");
    let img = glsl_run_image::Image::read_png(&plot).expect("the plot");
    assert_eq!((img.width, img.height), (1200, 800));
    let bad = run(&["bench", "--tessellations", "8"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(text(&bad.stderr).contains("expected SEGMENTSxRINGS"));
}

#[test]
fn watch_rerenders_on_save_and_survives_a_shader_error() {
    use std::io::{BufRead, BufReader};
    let d = tmpdir("watch");
    for e in ["vert", "frag"] {
        std::fs::copy(root().join(format!("shaders-glsl/lecture/lambert.{e}")), d.join(format!("lambert.{e}"))).expect("copy");
    }
    let frag = d.join("lambert.frag");
    let png = d.join("out.png");
    let mut child = bin()
        .args(["watch", &d.join("lambert").to_string_lossy(), "-o", &png.to_string_lossy()])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start watch");
    let mut lines = BufReader::new(child.stderr.take().expect("stderr")).lines();
    let mut wait_for = |what: &str| -> String {
        let mut seen = String::new();
        for l in lines.by_ref() {
            let l = l.expect("line");
            seen.push_str(&l);
            seen.push('\n');
            if l.contains(what) {
                return seen;
            }
        }
        panic!("watch ended before `{what}`:\n{seen}");
    };
    wait_for("rendered →");
    let first = std::fs::read(&png).expect("first picture");
    // A broken save: the error at its line, the picture kept.
    let good = std::fs::read_to_string(&frag).expect("read");
    std::thread::sleep(std::time::Duration::from_millis(1100));
    std::fs::write(&frag, good.replacen("vec3 n", "vec3 n = ;\n    vec3 unused", 1)).expect("write");
    let seen = wait_for("not rendered");
    assert!(seen.contains("lambert.frag:"), "{seen}");
    assert_eq!(std::fs::read(&png).expect("kept"), first);
    // A fixed save with another colour: rendered again.
    std::thread::sleep(std::time::Duration::from_millis(1100));
    std::fs::write(&frag, good.replace("FragColor = vec4(", "FragColor = vec4(0.5 * ")).expect("write");
    wait_for("rendered →");
    assert_ne!(std::fs::read(&png).expect("new picture"), first);
    let _ = child.kill();
    let _ = child.wait();
}

/// Starts `glsl-run watch` with `args`, waits for its first picture and stops it; its stderr up to then.
fn watch_first_picture(args: &[&str]) -> String {
    use std::io::{BufRead, BufReader};
    let mut child = bin().env("XDG_RUNTIME_DIR", xdg()).arg("watch").args(args).stdout(Stdio::null()).stderr(Stdio::piped()).spawn().expect("start watch");
    let mut seen = String::new();
    for l in BufReader::new(child.stderr.take().expect("stderr")).lines() {
        let l = l.expect("line");
        seen.push_str(&l);
        seen.push('\n');
        if l.contains("rendered →") || l.contains("error") {
            break;
        }
    }
    let _ = child.kill();
    let _ = child.wait();
    seen
}

#[test]
fn watch_takes_the_lecture_scene_and_set_as_render_does() {
    let d = tmpdir("watch-scene");
    let fog = d.join("fog.png");
    let seen = watch_first_picture(&["shaders-glsl/lecture/fog-exp.vert", "shaders-glsl/lecture/fog-exp.frag", "-o", &fog.to_string_lossy()]);
    assert!(seen.contains("rendered →") && seen.contains("scenes/fog.toml") && seen.contains("lecture-scenes.toml"), "{seen}");
    assert!(seen.contains("watching") && seen.contains("scenes/fog.toml"), "the mapped scene is watched too: {seen}");
    // The clear colour of the fog scene, not the built-in one's.
    assert_eq!(glsl_run_image::Image::read_png(&fog).expect("png").pixel(0, 0)[0], 153);

    let red = d.join("red.png");
    let seen = watch_first_picture(&[
        "shaders-glsl/lecture/directional-light",
        "--set",
        "LightColor=1,0,0",
        "--set",
        "Ambient=[0, 0, 0]",
        "-o",
        &red.to_string_lossy(),
    ]);
    assert!(seen.contains("rendered →"), "{seen}");
    let img = glsl_run_image::Image::read_png(&red).expect("png");
    let p = img.pixel(img.width / 2, img.height * 7 / 16);
    assert!(p[0] > 40 && p[1] == 0 && p[2] == 0, "lit by red only: {p:?}");

    // A malformed --set is said once, before watching, and ends it.
    let o = bin().env("XDG_RUNTIME_DIR", xdg()).args(["watch", "shaders-glsl/lecture/directional-light", "--set", "LightColor=1,x,0"]).output().expect("run");
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains("`x` is not a finite number"), "{}", text(&o.stderr));
}

#[test]
fn fragment_output_picks_which_output_is_written_and_compared() {
    let d = tmpdir("render-fragment-output");
    let (vs, fs) = (d.join("gbuffer.vert"), d.join("gbuffer.frag"));
    std::fs::write(&vs, "#version 330 core\nin vec3 VertexPosition;\nuniform mat4 MVP;\nvoid main() { gl_Position = MVP * vec4(VertexPosition, 1.0); }\n")
        .expect("write");
    std::fs::write(
        &fs,
        "#version 330 core\nlayout(location = 0) out vec4 Albedo;\nlayout(location = 1) out vec4 Normal;\n\
         void main() { Albedo = vec4(1.0, 0.0, 0.0, 1.0); Normal = vec4(0.0, 0.0, 1.0, 1.0); }\n",
    )
    .expect("write");
    let (vs, fs) = (vs.to_string_lossy().into_owned(), fs.to_string_lossy().into_owned());
    let centre = |png: &Path| glsl_run_image::Image::read_png(png).expect("png").pixel(16, 16);

    let one = d.join("one.png");
    let o = render(&[&vs, &fs, "--size", "32x32", "--fragment-output", "1", "-o", &one.to_string_lossy()]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains("one.png (fragment output 1)"), "{}", text(&o.stderr));
    assert_eq!(centre(&one), [0, 0, 255, 255]);

    let all = d.join("all.png");
    let o = render(&[&vs, &fs, "--size", "32x32", "--fragment-output", "all", "-o", &all.to_string_lossy()]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert_eq!(centre(&d.join("all.out0.png")), [255, 0, 0, 255]);
    assert_eq!(centre(&d.join("all.out1.png")), [0, 0, 255, 255]);
    assert!(!all.exists(), "with `all` every picture is numbered");

    for (choice, words) in
        [("2", vec!["--fragment-output 2", "no fragment output at location 2", "location(s) 0, 1"]), ("x", vec!["--fragment-output x", "expected a location"])]
    {
        let o = render(&[&vs, &fs, "--size", "16x16", "--fragment-output", choice, "-o", &d.join("bad.png").to_string_lossy()]);
        assert_eq!(o.status.code(), Some(2), "{choice}: {}", text(&o.stderr));
        let err = text(&o.stderr);
        assert!(words.iter().all(|w| err.contains(w)), "{choice}: {err}");
    }
    assert!(!d.join("bad.png").exists());
    // Multisampled: output 1 is resolved as output 0 is, and compared with GL's draw buffer 1.
    let msaa = d.join("msaa.png");
    let o = render(&[&vs, &fs, "--size", "32x32", "--samples", "4", "--fragment-output", "1", "-o", &msaa.to_string_lossy(), "--compare-gl"]);
    assert_eq!(o.status.code(), Some(0), "{}{}", text(&o.stdout), text(&o.stderr));
    assert!(text(&o.stdout).starts_with("same (fragment output 1, draw buffer 1)"), "{}", text(&o.stdout));
    assert_eq!(centre(&msaa), [0, 0, 255, 255]);

    // watch writes the chosen output too.
    let watched = d.join("watched.png");
    let seen = watch_first_picture(&[&vs, &fs, "--fragment-output", "1", "-o", &watched.to_string_lossy()]);
    assert!(seen.contains("rendered →"), "{seen}");
    assert_eq!(glsl_run_image::Image::read_png(&watched).expect("png").pixel(256, 256), [0, 0, 255, 255]);

    // OpenGL's draw buffer 1 against glsl-run's output 1: the same blue, where output 0 is red.
    let gl = d.join("gl.png");
    let o = render(&[&vs, &fs, "--size", "32x32", "--fragment-output", "all", "-o", &all.to_string_lossy(), "--compare-gl", "--gl-out", &gl.to_string_lossy()]);
    if text(&o.stderr).contains("--compare-gl needs OpenGL") {
        eprintln!("no OpenGL here: the comparison is not checked");
        return;
    }
    assert_eq!(o.status.code(), Some(0), "{}{}", text(&o.stdout), text(&o.stderr));
    let out = text(&o.stdout);
    assert!(out.contains("same (fragment output 0, draw buffer 0)") && out.contains("same (fragment output 1, draw buffer 1)"), "{out}");
    assert_eq!(centre(&d.join("gl.out0.png")), [255, 0, 0, 255]);
    assert_eq!(centre(&d.join("gl.out1.png")), [0, 0, 255, 255]);
}
