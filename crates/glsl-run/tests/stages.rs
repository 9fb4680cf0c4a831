//! How the commands tell a shader's stage and find a program's files, as a user meets it: every
//! naming course repositories use, the stem form, the fallback on contents, the errors when it
//! cannot be told or is ambiguous, and `--vertex`/`--fragment`. Each case is a row: a folder of
//! files made for it (a temporary one), a command line, and what must come out.

use std::io::Write;
use std::path::Path;
use std::process::{Command, Output, Stdio};

const VERTEX: &str = "#version 330 core\nin vec4 VertexPosition;\nvoid main() { gl_Position = VertexPosition; }\n";
const FRAGMENT: &str = "#version 330 core\nout vec4 FragColor;\nvoid main() { FragColor = vec4(1.0, 0.5, 0.25, 1.0); }\n";
/// A fragment shader whose contents tell nothing but its global `out`.
const FRAGMENT_BY_OUT_ONLY: &str = "#version 330 core\nlayout(location = 0) out vec4 color;\nvoid main() { color = vec4(1.0); }\n";
/// A shader whose contents tell no stage.
const NEITHER: &str = "#version 330 core\nuniform float scale;\nvoid main() { }\n";

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

fn glsl_run(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_glsl-run")).current_dir(dir).env("XDG_RUNTIME_DIR", dir).args(args).output().expect("run glsl-run")
}

fn folder(files: &[(&str, &str)]) -> tempfile::TempDir {
    let d = tempfile::tempdir().expect("temporary folder");
    for (name, contents) in files {
        std::fs::write(d.path().join(name), contents).expect("write a shader");
    }
    d
}

/// The stages `translate --format json` translated, in the order it prints them.
fn stages_of(o: &Output) -> Vec<String> {
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap_or_default();
    let mut stages: Vec<String> = v["wgsl"].as_object().map(|m| m.keys().cloned().collect()).unwrap_or_default();
    stages.sort();
    stages
}

/// `translate ARGS` in a folder holding `files`: exit 0, these stages translated, and no note
/// that a stage came from contents unless `note` is a text the notes must hold.
fn check_translates(files: &[(&str, &str)], args: &[&str], stages: &[&str], note: Option<&str>) {
    let d = folder(files);
    let mut all = vec!["translate", "--format", "json"];
    all.extend_from_slice(args);
    let o = glsl_run(d.path(), &all);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(0), "{args:?}: {err}");
    assert_eq!(stages_of(&o), stages, "{args:?}: {err}");
    match note {
        Some(words) => assert!(err.contains(words), "{args:?}: `{words}` missing from: {err}"),
        None => assert!(!err.contains("taken as the"), "{args:?}: the stage did not come from the name: {err}"),
    }
}

/// `translate ARGS` in a folder holding `files`: exit 2 and each of `words` in the message.
fn check_refused(files: &[(&str, &str)], args: &[&str], words: &[&str]) {
    let d = folder(files);
    let mut all = vec!["translate"];
    all.extend_from_slice(args);
    let o = glsl_run(d.path(), &all);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    for w in words {
        assert!(err.contains(w), "{args:?}: `{w}` missing from: {err}");
    }
}

#[test]
fn every_common_name_tells_the_stage() {
    for (name, stage) in [
        ("phong.vert", "vertex"),
        ("phong.frag", "fragment"),
        ("phong.vs", "vertex"),
        ("phong.fs", "fragment"),
        ("phong.vsh", "vertex"),
        ("phong.fsh", "fragment"),
        ("x.vs.glsl", "vertex"),
        ("x.fs.glsl", "fragment"),
        ("x.vert.glsl", "vertex"),
        ("x.frag.glsl", "fragment"),
        ("3D.vs.glsl", "vertex"),
        ("x.v.glsl", "vertex"),
        ("x.f.glsl", "fragment"),
        ("phong.frag.txt", "fragment"),
        ("a.glslv", "vertex"),
        ("a.glslf", "fragment"),
        ("Simple.vertexshader", "vertex"),
        ("Simple.fragmentshader", "fragment"),
        ("vertshader_phong.glsl", "vertex"),
        ("fragshader_phong.glsl", "fragment"),
        ("phong_vs.glsl", "vertex"),
        ("phong_fs.glsl", "fragment"),
        ("basic_vertex.glsl", "vertex"),
        ("basic_fragment.glsl", "fragment"),
        ("PhongVertexShader.glsl", "vertex"),
        ("phongFS.glsl", "fragment"),
        ("PHONG.VERT", "vertex"),
    ] {
        let contents = if stage == "vertex" { VERTEX } else { FRAGMENT };
        check_translates(&[(name, contents)], &[name], &[stage], None);
    }
}

#[test]
fn a_stem_names_both_files_in_its_folder() {
    // The files of other programs and glsl-run's own outputs beside them are not candidates.
    let beside = [("other.vert", VERTEX), ("other.frag", FRAGMENT), ("NAME.vert.wgsl", "// output"), ("NAME.reflect.json", "{}"), ("NAME.png", "")];
    for (stem, vertex, fragment) in [
        ("phong", "phong.vert", "phong.frag"),
        ("x", "x.vs.glsl", "x.fs.glsl"),
        ("3D", "3D.vs.glsl", "3D.fs.glsl"),
        ("x", "x.v.glsl", "x.f.glsl"),
        ("a", "a.glslv", "a.glslf"),
        ("Simple", "Simple.vertexshader", "Simple.fragmentshader"),
        ("phong", "vertshader_phong.glsl", "fragshader_phong.glsl"),
        ("phong", "phong_vs.glsl", "phong_fs.glsl"),
        ("basic", "basic_vertex.glsl", "basic_fragment.glsl"),
        ("blinn-phong", "Blinn_Phong_VS.glsl", "blinn-phong.frag"),
    ] {
        let mut files = vec![(vertex, VERTEX), (fragment, FRAGMENT)];
        let beside: Vec<(String, &str)> = beside.iter().map(|(n, c)| (n.replace("NAME", stem), *c)).collect();
        files.extend(beside.iter().map(|(n, c)| (n.as_str(), *c)));
        check_translates(&files, &[stem], &["fragment", "vertex"], None);
        // The same from another folder, the stem with its folder.
        let d = folder(&files);
        let o = glsl_run(d.path(), &["translate", "--format", "json", &d.path().join(stem).to_string_lossy()]);
        assert_eq!((o.status.code(), stages_of(&o)), (Some(0), vec!["fragment".to_string(), "vertex".to_string()]), "{stem}: {}", text(&o.stderr));
    }
}

#[test]
fn the_closest_spelling_wins_and_two_equally_close_are_an_error() {
    // `phong.vert` is closer to `phong` than `phong_vs.glsl`, which is closer than `Phong-VS.glsl`.
    check_translates(
        &[("phong.vert", VERTEX), ("phong_vs.glsl", NEITHER), ("Phong-VS.glsl", NEITHER), ("phong.frag", FRAGMENT)],
        &["phong"],
        &["fragment", "vertex"],
        None,
    );
    check_translates(&[("phong_vs.glsl", VERTEX), ("Phong-VS.glsl", NEITHER), ("phong.frag", FRAGMENT)], &["phong"], &["fragment", "vertex"], None);
    check_refused(
        &[("phong.vert", VERTEX), ("phong.vs.glsl", VERTEX), ("phong.frag", FRAGMENT)],
        &["phong"],
        &["names program `phong`", "2 files", "could be its vertex shader", "phong.vert", "phong.vs.glsl", "--vertex FILE"],
    );
    check_refused(
        &[("phong_fs.glsl", FRAGMENT), ("fragshader_phong.glsl", FRAGMENT)],
        &["phong"],
        &["could be its fragment shader", "phong_fs.glsl", "fragshader_phong.glsl"],
    );
    // A stem that names nothing says where it looked.
    check_refused(&[("other.vert", VERTEX)], &["phong"], &["cannot read phong", "no such file", "phong.vert", "phong_vs.glsl"]);
}

#[test]
fn contents_tell_the_stage_when_the_name_does_not() {
    check_translates(
        &[("shader1.glsl", VERTEX)],
        &["shader1.glsl"],
        &["vertex"],
        Some("note: shader1.glsl:3:15: taken as the vertex shader: it names `gl_Position`"),
    );
    check_translates(
        &[("shader2.glsl", FRAGMENT)],
        &["shader2.glsl"],
        &["fragment"],
        Some("note: shader2.glsl:2:1: taken as the fragment shader: it declares a global `out`"),
    );
    check_translates(&[("lit.glsl", FRAGMENT_BY_OUT_ONLY)], &["lit.glsl"], &["fragment"], Some("lit.glsl:2:22: taken as the fragment shader"));
    let discarding = "#version 330 core\nin vec2 uv;\nlayout(location = 0) out vec4 c;\nvoid main() { if (uv.x < 0.0) discard; c = vec4(1.0); }\n";
    check_translates(&[("cutout", discarding)], &["cutout"], &["fragment"], Some("cutout:4:31: taken as the fragment shader: it names `discard`"));
    check_translates(
        &[("a.glsl", VERTEX), ("b.glsl", FRAGMENT)],
        &["a.glsl", "b.glsl"],
        &["fragment", "vertex"],
        Some("b.glsl:2:1: taken as the fragment shader"),
    );
    // Words of both stages in the name tell nothing; the contents do.
    check_translates(&[("vertex_to_fragment.glsl", FRAGMENT)], &["vertex_to_fragment.glsl"], &["fragment"], Some("words of both stages"));
}

#[test]
fn standard_input_takes_its_stage_from_its_contents() {
    let d = folder(&[]);
    let mut child = Command::new(env!("CARGO_BIN_EXE_glsl-run"))
        .current_dir(d.path())
        .args(["translate", "-", "--format", "json"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    child.stdin.take().expect("stdin").write_all(FRAGMENT.as_bytes()).expect("write");
    let o = child.wait_with_output().expect("wait");
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert_eq!(stages_of(&o), ["fragment"]);
    assert!(text(&o.stderr).contains("<stdin>:2:1: taken as the fragment shader"), "{}", text(&o.stderr));
}

#[test]
fn a_stage_that_cannot_be_told_is_a_usage_error_naming_the_file_and_what_was_tried() {
    check_refused(
        &[("shader1.glsl", NEITHER)],
        &["shader1.glsl"],
        &[
            "cannot tell the stage of shader1.glsl",
            "`.glsl` names no stage",
            "no built-in only one stage has",
            "--vertex shader1.glsl",
            "--fragment shader1.glsl",
        ],
    );
    let both = "#version 330 core\nvoid main() {\n  gl_Position = vec4(0.0);\n  gl_FragColor = vec4(1.0);\n}\n";
    check_refused(&[("both.glsl", both)], &["both.glsl"], &["cannot tell the stage of both.glsl", "`gl_Position` at 3:3", "`gl_FragColor` at 4:3"]);
    // Another format is not guessed from its contents.
    check_refused(&[("notes.md", VERTEX)], &["notes.md"], &["cannot tell the stage of notes.md", "`.md` is not a GLSL extension"]);
    // Two files of one stage: each with what gave it that stage.
    check_refused(
        &[("a.vert", VERTEX), ("b.glsl", VERTEX), ("c.glsl", VERTEX)],
        &["b.glsl", "c.glsl"],
        &["a program has one vertex shader", "b.glsl (its contents: `gl_Position` at 3:15)", "c.glsl"],
    );
    check_refused(
        &[("a.vert", VERTEX), ("b.vs.glsl", VERTEX)],
        &["a.vert", "b.vs.glsl"],
        &["a.vert (its extension `.vert`)", "b.vs.glsl (the extension `.vs` before `.glsl`)"],
    );
}

#[test]
fn vertex_and_fragment_options_override_names_and_contents() {
    // Names that tell nothing, or another format, or the other stage: the options decide.
    check_translates(&[("a.src", VERTEX), ("b.src", FRAGMENT)], &["--vertex", "a.src", "--fragment", "b.src"], &["fragment", "vertex"], None);
    check_translates(&[("looks.vert", FRAGMENT)], &["--fragment", "looks.vert"], &["fragment"], None);
    check_translates(&[("plain.glsl", NEITHER)], &["--vertex", "plain.glsl"], &["vertex"], None);
    // One option and one file: the file is the other stage, whatever its contents show.
    check_translates(
        &[("a.src", VERTEX), ("other.glsl", NEITHER)],
        &["other.glsl", "--vertex", "a.src"],
        &["fragment", "vertex"],
        Some("taken as the fragment shader"),
    );
    // The stem's own file for a stage and an option for the same stage are two shaders.
    check_refused(
        &[("phong.vert", VERTEX), ("phong.frag", FRAGMENT), ("mine.frag", FRAGMENT)],
        &["phong", "--fragment", "mine.frag"],
        &["one fragment shader", "--fragment"],
    );
    // The hidden --stage kept for scripts: one file only.
    check_translates(&[("plain.glsl", FRAGMENT_BY_OUT_ONLY)], &["plain.glsl", "--stage", "fragment"], &["fragment"], None);
    check_refused(&[("a.glsl", VERTEX), ("b.glsl", FRAGMENT)], &["a.glsl", "b.glsl", "--stage", "vertex"], &["--stage applies to a single file"]);
}

#[test]
fn every_command_that_takes_shaders_has_the_options() {
    let d = folder(&[]);
    for command in ["translate", "render", "watch"] {
        let o = glsl_run(d.path(), &[command, "--help"]);
        let help = text(&o.stdout);
        for w in ["--vertex <FILE>", "--fragment <FILE>", "vertshader_phong.glsl", ".glslv", "gl_Position"] {
            assert!(help.contains(w), "`{command} --help` lacks `{w}`: {help}");
        }
    }
}

#[test]
fn render_takes_a_stem_of_any_naming_and_the_options() {
    let d = folder(&[("vertshader_phong.glsl", VERTEX), ("fragshader_phong.glsl", FRAGMENT), ("shader1.glsl", VERTEX), ("shader2.glsl", FRAGMENT)]);
    let o = glsl_run(d.path(), &["render", "phong", "--size", "16x16"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    // The picture is named after the program, not after a file.
    assert!(d.path().join("phong.png").is_file(), "{}", text(&o.stderr));
    let o = glsl_run(d.path(), &["render", "--vertex", "shader1.glsl", "--fragment", "shader2.glsl", "--size", "16x16", "-o", "both.png"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(d.path().join("both.png").is_file());
}

#[test]
fn a_folder_named_like_the_program_does_not_hide_its_shaders() {
    let d = folder(&[("phong.vert", VERTEX), ("phong.frag", FRAGMENT)]);
    std::fs::create_dir(d.path().join("phong")).expect("mkdir");
    std::fs::create_dir(d.path().join("textures")).expect("mkdir");
    let o = glsl_run(d.path(), &["translate", "--format", "json", "phong"]);
    assert_eq!((o.status.code(), stages_of(&o)), (Some(0), vec!["fragment".to_string(), "vertex".to_string()]), "{}", text(&o.stderr));
    let o = glsl_run(d.path(), &["translate", "textures"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("textures is a directory"), "{}", text(&o.stderr));
}
