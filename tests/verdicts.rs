//! Compile verdicts: does glsl-run accept or reject each program in `tests/verdicts/` as Mesa
//! (the platform's real OpenGL, llvmpipe through EGL) does?
//!
//! A program is a `.frag` (compiled for Mesa with a trivial vertex shader of the same `#version`
//! line) or a `.vert` + `.frag` pair sharing a stem. Each file opens with a comment naming the
//! GLSL rule it exercises, then Mesa's measured verdict as a marker line:
//! `// mesa: accept` or `// mesa: reject: <Mesa's first error line>`.
//!
//! `verdicts_agree_with_mesa` checks three things: every marker still matches live Mesa (a Mesa
//! upgrade that changes a verdict or a message is noticed); every program on which glsl-run's
//! verdict (`translate` Ok or Err) differs from Mesa's is listed in `tests/verdicts/KNOWN.txt`
//! with the reason; every listed program still differs (the list shrinks as the front end
//! learns GLSL's rules, and cannot go stale).
//!
//! `bless_mesa_markers` (ignored) rewrites the markers from live Mesa and prints the programs on
//! which glsl-run differs: `cargo test -p glsl-run-tests --test verdicts -- --ignored --nocapture`.

use glsl_run_front::{Stage, translate};
use glsl_run_tests::{Program, load, programs, root};
use std::collections::BTreeMap;

const BASE: &str = "tests/verdicts";
const KNOWN: &str = "tests/verdicts/KNOWN.txt";
const MARKER: &str = "// mesa:";

/// Mesa's verdict on a program: `None` accepts, `Some(line)` rejects with that log line.
type Verdict = Option<String>;

fn marker_text(v: &Verdict) -> String {
    match v {
        None => format!("{MARKER} accept"),
        Some(line) => format!("{MARKER} reject: {line}"),
    }
}

/// The marker of one file: `Err` when it has none or it is malformed.
fn marker(text: &str) -> Result<Verdict, String> {
    let line = text.lines().find(|l| l.starts_with(MARKER)).ok_or("no `// mesa: accept` or `// mesa: reject: LOG` line")?;
    let rest = line[MARKER.len()..].trim();
    if rest == "accept" {
        return Ok(None);
    }
    match rest.strip_prefix("reject:") {
        Some(log) => Ok(Some(log.trim().to_string())),
        None => Err(format!("malformed marker `{line}`")),
    }
}

/// The file opens with a comment (the rule and its spec section), then the marker.
fn check_header(text: &str) -> Result<(), String> {
    let mut lines = text.lines();
    match lines.next() {
        Some(l) if l.starts_with("//") && !l.starts_with(MARKER) => {}
        _ => return Err("does not open with a `//` comment naming the rule and its spec section".into()),
    }
    for l in lines {
        if l.starts_with(MARKER) {
            return Ok(());
        }
        if !l.starts_with("//") {
            return Err("the `// mesa:` marker must follow the opening comment".into());
        }
    }
    Err("no `// mesa:` marker".into())
}

/// The `#version` line of a shader, for the trivial stage that completes a one-stage program.
fn version_line(text: &str) -> String {
    text.lines().map(str::trim).find(|l| l.starts_with("#version")).map(|l| format!("{l}\n")).unwrap_or_default()
}

/// Compiles and links the program with Mesa; a fragment-only program gets a vertex shader that
/// only writes `gl_Position`, a vertex-only one an empty fragment shader.
fn mesa(gl: &mut glsl_run_gl::Gl, p: &Program, texts: &[String]) -> Verdict {
    let stage = |f: &std::path::PathBuf| Stage::from_path(&f.to_string_lossy());
    let (vs, fs, trivial) = match (p.files.as_slice(), texts) {
        ([a, _], [vs, fs]) if stage(a) == Some(Stage::Vertex) => (vs.clone(), fs.clone(), None),
        ([a], [t]) if stage(a) == Some(Stage::Vertex) => (t.clone(), format!("{}void main() {{}}\n", version_line(t)), Some("fragment")),
        ([_], [t]) => (format!("{}void main() {{ gl_Position = vec4(0.0); }}\n", version_line(t)), t.clone(), Some("vertex")),
        _ => panic!("{}: a program is a .frag or a .vert + .frag pair", p.stem),
    };
    let e = match gl.program(&vs, &fs) {
        Ok(_) => return None,
        Err(e) => e.to_string(),
    };
    if let Some(t) = trivial {
        assert!(!e.starts_with(&format!("the {t} shader")), "{}: the harness's trivial {t} shader failed: {e}", p.stem);
    }
    // `the fragment shader does not compile with RENDERER: LOG`: the log, without the renderer
    // (which names LLVM's version).
    let with = format!(" with {}: ", gl.renderer);
    let log = e.split_once(&with).map_or(e.as_str(), |(_, log)| log);
    Some(first_error(log))
}

/// The line of Mesa's log the marker records: its first error (a warning may come before it).
/// Errors with no source position (`error: …` from the linker, `0:0(0): error: …` from the
/// recursion check) come from walks over hash tables, in no fixed order: of those, the smallest.
fn first_error(log: &str) -> String {
    let errors: Vec<&str> = log.lines().map(str::trim).filter(|l| l.contains("error")).collect();
    let unplaced = |l: &&str| l.starts_with("error") || l.starts_with("0:0(0)");
    let first = match errors.first() {
        Some(f) if unplaced(f) => errors.iter().copied().filter(unplaced).min(),
        f => f.copied(),
    };
    first.or_else(|| log.lines().next()).unwrap_or("(empty log)").trim().to_string()
}

/// glsl-run's verdict: `Err` holds its first error.
fn glsl_run(p: &Program) -> Result<(), String> {
    let (files, stages) = load(p);
    match translate(&files, &stages) {
        Ok(_) => Ok(()),
        Err(f) => Err(f.diagnostics.iter().find(|d| d.is_error()).map_or_else(|| "(no error)".into(), |d| d.message.clone())),
    }
}

fn read_texts(p: &Program) -> Vec<String> {
    p.files.iter().map(|f| std::fs::read_to_string(f).unwrap_or_else(|e| panic!("{}: {e}", f.display()))).collect()
}

/// `KNOWN.txt`: `stem: reason` per line; `#` lines are comments.
fn known() -> BTreeMap<String, String> {
    let text = std::fs::read_to_string(root().join(KNOWN)).unwrap_or_else(|e| panic!("{KNOWN}: {e}"));
    let mut out = BTreeMap::new();
    for (n, l) in text.lines().enumerate() {
        let l = l.trim();
        if l.is_empty() || l.starts_with('#') {
            continue;
        }
        let (stem, why) = l.split_once(':').unwrap_or_else(|| panic!("{KNOWN}:{}: not `stem: reason`", n + 1));
        assert!(!why.trim().is_empty(), "{KNOWN}:{}: `{stem}` has no reason", n + 1);
        assert!(out.insert(stem.trim().to_string(), why.trim().to_string()).is_none(), "{KNOWN}:{}: `{stem}` listed twice", n + 1);
    }
    out
}

fn gl() -> glsl_run_gl::Gl {
    glsl_run_gl::Gl::new().expect("OpenGL through EGL is needed for these tests (Mesa's libegl-mesa0 and libgl1-mesa-dri)")
}

fn describe(ours: &Result<(), String>, mesa: &Verdict) -> String {
    let ours = match ours {
        Ok(()) => "glsl-run accepts".to_string(),
        Err(e) => format!("glsl-run rejects ({e})"),
    };
    match mesa {
        None => format!("{ours}; Mesa accepts"),
        Some(line) => format!("{ours}; Mesa rejects: {line}"),
    }
}

#[test]
fn verdicts_agree_with_mesa() {
    let start = std::time::Instant::now();
    let progs = programs(BASE);
    assert!(progs.len() >= 150, "only {} programs in {BASE}", progs.len());
    let known = known();
    let mut gl = gl();
    let mut problems = Vec::new();
    let (mut agree, mut differ) = (0, 0);
    for p in &progs {
        let texts = read_texts(p);
        let mut recorded: Option<Verdict> = None;
        for (f, t) in p.files.iter().zip(&texts) {
            let name = f.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
            if let Err(e) = check_header(t) {
                problems.push(format!("{name}: {e}"));
            }
            match marker(t) {
                Ok(v) if recorded.as_ref().is_some_and(|r| *r != v) => problems.push(format!("{name}: its marker differs from its pair's")),
                Ok(v) => recorded = Some(v),
                Err(e) => problems.push(format!("{name}: {e}")),
            }
        }
        let live = mesa(&mut gl, p, &texts);
        if let Some(r) = &recorded
            && *r != live
        {
            problems.push(format!(
                "{}: Mesa's verdict changed: the file says `{}`, Mesa now says `{}` (rerun with `-- --ignored` to rewrite the markers)",
                p.stem,
                marker_text(r),
                marker_text(&live)
            ));
        }
        let ours = glsl_run(p);
        let same = ours.is_ok() == live.is_none();
        match (same, known.get(&p.stem)) {
            (true, None) => agree += 1,
            (false, Some(_)) => differ += 1,
            (false, None) => problems.push(format!("{}: {} — fix it or list it in {KNOWN}", p.stem, describe(&ours, &live))),
            (true, Some(why)) => {
                problems.push(format!("{}: now agrees with Mesa ({}): remove it from {KNOWN} (`{why}`)", p.stem, describe(&ours, &live)));
            }
        }
    }
    for stem in known.keys() {
        if !progs.iter().any(|p| &p.stem == stem) {
            problems.push(format!("{KNOWN}: `{stem}` names no program"));
        }
    }
    eprintln!("verdicts: {agree} agree with Mesa, {differ} known differences ({:.1} s)", start.elapsed().as_secs_f64());
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// Rewrites every file's marker from live Mesa (the marker line is replaced in place, or
/// inserted after the opening comment, before Mesa compiles the file, so line numbers in the
/// log are the file's) and prints the programs on which glsl-run differs, one line each (the
/// stem and both verdicts: what a KNOWN.txt line starts from).
#[test]
#[ignore = "rewrites tests/verdicts/: run it after adding programs or upgrading Mesa"]
fn bless_mesa_markers() {
    let mut gl = gl();
    let placeholder = format!("{MARKER} ?");
    for p in programs(BASE) {
        let mut texts = read_texts(&p);
        for t in &mut texts {
            let lines: Vec<&str> = t.lines().collect();
            let out: Vec<String> = if let Some(i) = lines.iter().position(|l| l.starts_with(MARKER)) {
                lines.iter().enumerate().map(|(j, l)| if j == i { placeholder.clone() } else { (*l).to_string() }).collect()
            } else {
                let at = lines.iter().position(|l| !l.starts_with("//")).unwrap_or(lines.len());
                let mut v: Vec<String> = lines.iter().map(|l| (*l).to_string()).collect();
                v.insert(at, placeholder.clone());
                v
            };
            *t = out.join("\n") + "\n";
        }
        let live = mesa(&mut gl, &p, &texts);
        for (f, t) in p.files.iter().zip(&texts) {
            std::fs::write(f, t.replace(&placeholder, &marker_text(&live))).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        }
        let ours = glsl_run(&p);
        if ours.is_ok() != live.is_none() {
            println!("{}: {}", p.stem, describe(&ours, &live));
        }
    }
}

/// Every operator on every pair of basic types and every one-argument constructor, in GLSL
/// 1.20 and 4.00 fragment shaders (the programs of the front end's `every_operator` test),
/// compiled by glsl-run and by live Mesa: prints how many agree and the operations on which they
/// differ, grouped. A measurement over some 33,000 programs (a few minutes), not a check:
/// `cargo test -p glsl-run-tests --test verdicts operations -- --ignored --nocapture`.
#[test]
#[ignore = "a measurement against live Mesa over some 33,000 generated programs"]
fn generated_operations_against_mesa() {
    const TYPES: &[&str] = &[
        "float", "vec2", "vec3", "vec4", "int", "ivec2", "ivec3", "ivec4", "uint", "uvec2", "uvec3", "uvec4", "bool", "bvec2", "bvec3", "bvec4", "mat2",
        "mat3", "mat4", "mat2x3", "mat3x2", "mat2x4", "mat4x3", "double", "dvec2", "dvec3", "dvec4", "dmat2", "dmat3", "dmat2x3",
    ];
    const BINARY: &[&str] = &["+", "-", "*", "/", "%", "<<", ">>", "&", "|", "^", "&&", "||", "^^", "<", ">", "<=", ">=", "==", "!="];
    const ASSIGNING: &[&str] = &["+=", "-=", "*=", "/=", "%=", "<<=", ">>=", "&=", "|=", "^="];
    const UNARY: &[&str] = &["-", "+", "!", "~", "++", "--"];
    let value = |ty: &str| match ty {
        "bool" => "true".to_string(),
        "uint" => "3u".to_string(),
        "int" => "3".to_string(),
        "float" => "1.5".to_string(),
        "double" => "1.5lf".to_string(),
        t => format!("{t}(1)"),
    };
    let mut gl = gl();
    let (mut agree, mut total) = (0usize, 0usize);
    let mut differ: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for version in [120u32, 400] {
        let (out, write) = if version >= 130 { ("out vec4 colour;\n", "colour") } else { ("", "gl_FragColor") };
        let mut cases: Vec<(String, String, String, String)> = Vec::new();
        for ta in TYPES {
            for op in UNARY {
                let st = if matches!(*op, "++" | "--") { format!("{op}a; a{op};") } else { format!("{ta} r = {op}a;") };
                cases.push((format!("{op}{ta}"), ta.to_string(), "float".into(), st));
            }
            for tb in TYPES {
                for op in BINARY.iter().chain(ASSIGNING) {
                    cases.push((format!("{ta} {op} {tb}"), ta.to_string(), tb.to_string(), format!("a {op} b;")));
                }
                cases.push((format!("{ta}({tb})"), ta.to_string(), tb.to_string(), format!("{ta} r = {ta}(b);")));
                cases.push((format!("{ta} = {tb}"), ta.to_string(), tb.to_string(), "a = b;".into()));
            }
        }
        for (what, ta, tb, st) in cases {
            let text = format!(
                "#version {version}\n{out}uniform float z;\nvoid main()\n{{\n    {ta} a = {};\n    {tb} b = {};\n    {st}\n    {write} = vec4(z);\n}}\n",
                value(&ta),
                value(&tb)
            );
            let files = [glsl_run_front::SourceFile::new("op.frag".to_string(), text.clone())];
            let ours = translate(&files, &[(Stage::Fragment, 0)]);
            let vs = format!("#version {version}\nvoid main() {{ gl_Position = vec4(0.0); }}\n");
            let theirs = gl.program(&vs, &text).map(|_| ()).map_err(|e| e.to_string());
            total += 1;
            if ours.is_ok() == theirs.is_ok() {
                agree += 1;
                continue;
            }
            let key = match (&ours, &theirs) {
                (Ok(_), Err(e)) => format!("{version}: glsl-run accepts, Mesa rejects: {}", e.lines().find(|l| l.contains("error")).unwrap_or("").trim()),
                (Err(f), _) => {
                    format!("{version}: Mesa accepts, glsl-run rejects: {}", f.diagnostics.iter().find(|d| d.is_error()).map_or("", |d| d.message.as_str()))
                }
                _ => unreachable!(),
            };
            differ.entry(key).or_default().push(what);
        }
    }
    println!("generated operations: {agree} of {total} verdicts agree with Mesa");
    for (key, whats) in &differ {
        println!("{} × {key}\n    {}", whats.len(), whats.iter().take(12).cloned().collect::<Vec<_>>().join("; "));
    }
}

/// Every built-in variable and constant of GLSL 1.10–4.10 (and some of later versions or other
/// stages), read (`NAME;`) and written (`NAME = NAME;`) in each stage and version (core and
/// compatibility from 1.50), compiled by glsl-run and by live Mesa: prints how many verdicts agree
/// and the differences, grouped, and any program that failed after glsl-run's own checks (a naga
/// error reaching the user). A measurement, not a check:
/// `cargo test -p glsl-run-tests --test verdicts builtin_variables -- --ignored --nocapture`.
#[test]
#[ignore = "a measurement against live Mesa over some 7,000 generated programs"]
fn generated_builtin_variables_against_mesa() {
    const NAMES: &[&str] = &[
        "gl_Position",
        "gl_PointSize",
        "gl_ClipDistance",
        "gl_ClipVertex",
        "gl_VertexID",
        "gl_InstanceID",
        "gl_FrontColor",
        "gl_BackColor",
        "gl_FrontSecondaryColor",
        "gl_BackSecondaryColor",
        "gl_TexCoord",
        "gl_FogFragCoord",
        "gl_Vertex",
        "gl_Normal",
        "gl_Color",
        "gl_SecondaryColor",
        "gl_MultiTexCoord0",
        "gl_MultiTexCoord7",
        "gl_FogCoord",
        "gl_FragCoord",
        "gl_FrontFacing",
        "gl_PointCoord",
        "gl_FragColor",
        "gl_FragData",
        "gl_FragDepth",
        "gl_PrimitiveID",
        "gl_SampleID",
        "gl_SamplePosition",
        "gl_SampleMaskIn",
        "gl_SampleMask",
        "gl_ModelViewMatrix",
        "gl_ProjectionMatrix",
        "gl_ModelViewProjectionMatrix",
        "gl_NormalMatrix",
        "gl_TextureMatrix",
        "gl_ModelViewMatrixInverse",
        "gl_ModelViewMatrixTranspose",
        "gl_ModelViewProjectionMatrixInverseTranspose",
        "gl_NormalScale",
        "gl_DepthRange",
        "gl_LightSource",
        "gl_LightModel",
        "gl_FrontMaterial",
        "gl_Fog",
        "gl_ClipPlane",
        "gl_Point",
        "gl_EyePlaneS",
        "gl_TextureEnvColor",
        "gl_FrontLightProduct",
        "gl_MaxLights",
        "gl_MaxClipPlanes",
        "gl_MaxTextureUnits",
        "gl_MaxTextureCoords",
        "gl_MaxVertexAttribs",
        "gl_MaxVertexUniformComponents",
        "gl_MaxVaryingFloats",
        "gl_MaxVaryingComponents",
        "gl_MaxVertexTextureImageUnits",
        "gl_MaxCombinedTextureImageUnits",
        "gl_MaxTextureImageUnits",
        "gl_MaxFragmentUniformComponents",
        "gl_MaxDrawBuffers",
        "gl_MaxClipDistances",
        "gl_MaxVertexOutputComponents",
        "gl_MaxFragmentInputComponents",
        "gl_MaxGeometryInputComponents",
        "gl_MaxProgramTexelOffset",
        "gl_MinProgramTexelOffset",
        "gl_MaxVertexUniformVectors",
        "gl_MaxFragmentUniformVectors",
        "gl_MaxVaryingVectors",
        "gl_Layer",
        "gl_ViewportIndex",
        "gl_HelperInvocation",
        "gl_CullDistance",
        "gl_in",
        "gl_InvocationID",
        "gl_PatchVerticesIn",
        "gl_TessLevelOuter",
        "gl_NumSamples",
        "gl_VertexIndex",
        "gl_BaseVertex",
        "gl_DrawID",
    ];
    let versions: &[&str] = &["110", "120", "130", "140", "150 core", "150 compatibility", "330 core", "330 compatibility", "400 core", "410 core"];
    let mut gl = gl();
    let (mut agree, mut total) = (0usize, 0usize);
    let mut leaks = Vec::new();
    let mut differ: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for version in versions {
        let number: u32 = version[..3].parse().unwrap_or(110);
        for stage in [Stage::Vertex, Stage::Fragment] {
            for name in NAMES {
                for (what, statement) in [("read", format!("{name};")), ("write", format!("{name} = {name};"))] {
                    let (decl, colour) = match (stage, number >= 130) {
                        (Stage::Vertex, _) => (String::new(), String::new()),
                        (Stage::Fragment, true) if *name != "gl_FragColor" && *name != "gl_FragData" => {
                            ("out vec4 colour;\n".into(), "    colour = vec4(0.0);\n".into())
                        }
                        (Stage::Fragment, _) => (String::new(), String::new()),
                    };
                    let position = if stage == Stage::Vertex && *name != "gl_Position" { "    gl_Position = vec4(0.0);\n" } else { "" };
                    let text = format!("#version {version}\n{decl}void main()\n{{\n    {statement}\n{position}{colour}}}\n");
                    let file = if stage == Stage::Vertex { "v.vert" } else { "f.frag" };
                    let files = [glsl_run_front::SourceFile::new(file.to_string(), text.clone())];
                    let ours = translate(&files, &[(stage, 0)]);
                    if let Err(f) = &ours
                        && !f.naga_glsl.is_empty()
                    {
                        leaks.push(format!("{}\n{text}", f.diagnostics.iter().find(|d| d.is_error()).map_or("", |d| d.message.as_str())));
                    }
                    let line = format!("#version {version}\n");
                    let (vs, fs) = match stage {
                        Stage::Vertex => (text.clone(), format!("{line}void main() {{}}\n")),
                        Stage::Fragment => (format!("{line}void main() {{ gl_Position = vec4(0.0); }}\n"), text.clone()),
                    };
                    let theirs = gl.program(&vs, &fs).map(|_| ()).map_err(|e| e.to_string());
                    total += 1;
                    if ours.is_ok() == theirs.is_ok() {
                        agree += 1;
                        continue;
                    }
                    let key = match (&ours, &theirs) {
                        (Ok(_), Err(e)) => format!("glsl-run accepts, Mesa rejects: {}", e.lines().find(|l| l.contains("error")).unwrap_or("").trim()),
                        (Err(f), _) => {
                            format!("Mesa accepts, glsl-run rejects: {}", f.diagnostics.iter().find(|d| d.is_error()).map_or("", |d| d.message.as_str()))
                        }
                        _ => unreachable!(),
                    };
                    differ.entry(key).or_default().push(format!("{version} {stage:?} {what} {name}"));
                }
            }
        }
    }
    println!("generated built-in variables: {agree} of {total} verdicts agree with Mesa; {} failed after glsl-run's checks", leaks.len());
    for (key, whats) in &differ {
        println!("{} × {key}\n    {}", whats.len(), whats.iter().take(8).cloned().collect::<Vec<_>>().join("; "));
    }
    for l in leaks.iter().take(10) {
        println!("LEAK {l}");
    }
}

/// Globals of every basic type with every storage and interpolation qualifier, in every version
/// (core and compatibility from 1.50): vertex inputs read, uniforms and constants read in both
/// stages, and varyings written by the vertex shader and read by the fragment shader with each
/// pair of qualifiers. Compiled and linked by glsl-run and by live Mesa: prints how many verdicts
/// agree and the differences, grouped, and any program that failed after glsl-run's own checks.
/// A measurement, not a check: `cargo test -p glsl-run-tests --test verdicts declarations --
/// --ignored --nocapture`.
#[test]
#[ignore = "a measurement against live Mesa over some 20,000 generated programs"]
fn generated_declarations_against_mesa() {
    const TYPES: &[&str] = &[
        "float", "vec2", "vec3", "vec4", "int", "ivec3", "uint", "uvec2", "bool", "bvec2", "mat2", "mat3", "mat4", "mat2x3", "mat4x2", "double", "dvec3",
        "dmat2", "float[2]", "vec3[3]", "int[2]", "mat2[2]", "S",
    ];
    let versions: &[&str] = &["110", "120", "130", "140", "150 core", "150 compatibility", "330 core", "330 compatibility", "400 core", "410 core"];
    let varying_pairs: &[(&str, &str)] = &[
        ("varying", "varying"),
        ("out", "in"),
        ("flat out", "flat in"),
        ("smooth out", "smooth in"),
        ("noperspective out", "noperspective in"),
        ("centroid out", "centroid in"),
        ("centroid varying", "centroid varying"),
        ("invariant out", "in"),
        ("invariant varying", "varying"),
        ("flat out", "in"),
        ("out", "flat in"),
        ("smooth out", "noperspective in"),
        ("layout(location = 1) out", "layout(location = 1) in"),
        ("sample out", "sample in"),
    ];
    let vertex_inputs: &[&str] =
        &["attribute", "in", "layout(location = 2) in", "flat in", "centroid in", "const", "uniform", "highp uniform", "invariant uniform"];
    let struct_decl = "struct S { float f; vec2 v; };\n";
    let value = |ty: &str| -> String {
        match ty {
            "S" => "S(1.0, vec2(2.0))".into(),
            t if t.ends_with(']') => {
                let (base, n) = t.trim_end_matches(']').split_once('[').unwrap_or((t, "1"));
                let n: usize = n.parse().unwrap_or(1);
                let one = if base == "int" { "1".to_string() } else { format!("{base}(1)") };
                format!("{t}({})", vec![one; n].join(", "))
            }
            "bool" => "true".into(),
            "int" => "1".into(),
            "uint" => "1u".into(),
            "float" => "1.0".into(),
            "double" => "1.0lf".into(),
            t => format!("{t}(1)"),
        }
    };
    let mut gl = gl();
    let (mut agree, mut total) = (0usize, 0usize);
    let mut leaks = Vec::new();
    let mut differ: BTreeMap<String, Vec<String>> = BTreeMap::new();
    let mut judge = |what: String, vs: String, fs: String, gl: &mut glsl_run_gl::Gl| {
        let files = [glsl_run_front::SourceFile::new("v.vert".to_string(), vs.clone()), glsl_run_front::SourceFile::new("f.frag".to_string(), fs.clone())];
        let ours = translate(&files, &[(Stage::Vertex, 0), (Stage::Fragment, 1)]);
        if let Err(f) = &ours
            && !f.naga_glsl.is_empty()
        {
            leaks.push(format!("{}\n{vs}\n{fs}", f.diagnostics.iter().find(|d| d.is_error()).map_or("", |d| d.message.as_str())));
        }
        let theirs = gl.program(&vs, &fs).map(|_| ()).map_err(|e| e.to_string());
        total += 1;
        if ours.is_ok() == theirs.is_ok() {
            agree += 1;
            return;
        }
        let key = match (&ours, &theirs) {
            (Ok(_), Err(e)) => format!("glsl-run accepts, Mesa rejects: {}", e.lines().find(|l| l.contains("error")).unwrap_or("").trim()),
            (Err(f), _) => format!("Mesa accepts, glsl-run rejects: {}", f.diagnostics.iter().find(|d| d.is_error()).map_or("", |d| d.message.as_str())),
            _ => unreachable!(),
        };
        differ.entry(key).or_default().push(what);
    };
    for version in versions {
        let number: u32 = version[..3].parse().unwrap_or(110);
        let (fs_out, colour) = if number >= 130 { ("out vec4 colour;\n", "colour") } else { ("", "gl_FragColor") };
        for ty in TYPES {
            let (base, dims) = match ty.split_once('[') {
                Some((b, d)) => (b, format!("[{d}")),
                None => (*ty, String::new()),
            };
            let decl = |quals: &str, name: &str| format!("{quals} {base} {name}{dims}");
            // Vertex inputs, uniforms and constants, read in the vertex shader.
            for q in vertex_inputs {
                let init = if *q == "const" { format!(" = {}", value(ty)) } else { String::new() };
                let vs = format!("#version {version}\n{struct_decl}{}{init};\nvoid main()\n{{\n    x;\n    gl_Position = vec4(0.0);\n}}\n", decl(q, "x"));
                let fs = format!("#version {version}\n{fs_out}void main()\n{{\n    {colour} = vec4(0.0);\n}}\n");
                judge(format!("{version}: vertex `{q} {ty}`"), vs, fs, &mut gl);
            }
            // Varyings.
            for (vq, fq) in varying_pairs {
                let vs =
                    format!("#version {version}\n{struct_decl}{};\nvoid main()\n{{\n    x = {};\n    gl_Position = vec4(0.0);\n}}\n", decl(vq, "x"), value(ty));
                let fs = format!("#version {version}\n{struct_decl}{fs_out}{};\nvoid main()\n{{\n    x;\n    {colour} = vec4(0.0);\n}}\n", decl(fq, "x"));
                judge(format!("{version}: varying `{vq} {ty}` / `{fq} {ty}`"), vs, fs, &mut gl);
            }
        }
    }
    println!("generated declarations: {agree} of {total} verdicts agree with Mesa; {} failed after glsl-run's checks", leaks.len());
    for (key, whats) in &differ {
        println!("{} × {key}\n    {}", whats.len(), whats.iter().take(6).cloned().collect::<Vec<_>>().join("; "));
    }
    for l in leaks.iter().take(8) {
        println!("LEAK {l}");
    }
}

/// Statements of every kind (control flow, declarations, jumps in and out of place) in `main`
/// of each stage and version, compiled by glsl-run and by live Mesa: prints how many verdicts
/// agree and the differences, and any program that failed after glsl-run's own checks. A
/// measurement, not a check: `cargo test -p glsl-run-tests --test verdicts statements --
/// --ignored --nocapture`.
#[test]
#[ignore = "a measurement against live Mesa over generated programs"]
fn generated_statements_against_mesa() {
    const STATEMENTS: &[&str] = &[
        "int i = 0; while (i < 3) i++;",
        "for (int i = 0; i < 3; i++) { if (i == 1) continue; }",
        "for (;;) { break; }",
        "int i = 0; do { i++; } while (i < 2);",
        "int k = 1; switch (k) { case 0: k = 2; break; case 1: default: k = 3; }",
        "int k = 1; switch (k) { }",
        "int k = 1; switch (k) { case 0: }",
        "int k = 1; switch (k) { k = 2; case 0: break; }",
        "uint u = 1u; switch (u) { case 1u: break; }",
        "float f = 1.0; switch (f) { case 1: break; }",
        "int k = 0; switch (k) { case 0: case 0: break; }",
        "break;",
        "continue;",
        "return;",
        "return 1.0;",
        "discard;",
        "if (true) { float x = 1.0; } else { float x = 2.0; }",
        "float x = 1.0; { float x = 2.0; }",
        "float x = 1.0; float x = 2.0;",
        "for (int i = 0; i < 2; i++) { int i = 3; }",
        "while (bool b = false) { }",
        "for (int i = 0; bool b = i < 2; i++) { }",
        "int a[2]; a.length();",
        "int a[2]; int n = a.length();",
        "const int c = 2; int a[c];",
        "int n = 2; int a[n];",
        "float a[] = float[](1.0, 2.0); float b = a[1];",
        "vec4 v = vec4(1.0); v.xyzw = v.wzyx;",
        "vec4 v = vec4(1.0); v.xx = vec2(1.0);",
        "vec4 v = vec4(1.0); v.rgba = v.stpq;",
        "vec4 v = vec4(1.0); v.xg = vec2(1.0);",
        "int i = 1; i = i++ + ++i;",
        "float f = 1.0, g = f + 1.0;",
        "struct T { float a; } t; t.a = 1.0;",
        "struct T { float a; }; T t = T(1.0);",
        "precision highp float;",
        "invariant gl_Position;",
        "bool b = true; b = b ^^ false;",
        "int i = 5 % 2; i = i << 1 | 1 & 3 ^ 2;",
        "float f = 1.0; f = f > 0.0 ? f : -f;",
        "mat2 m = mat2(1.0); m[0][1] = 2.0; m[1] = vec2(0.0);",
        "vec3 v = vec3(1.0); float l = v.length();",
        "int i = int(1.5); float f = float(true); bool b = bool(0.5);",
        "gl_FragDepth = 0.5;",
    ];
    let versions: &[&str] = &["110", "120", "130", "140", "150 core", "330 core", "400 core", "410 core"];
    let mut gl = gl();
    let (mut agree, mut total) = (0usize, 0usize);
    let mut leaks = Vec::new();
    let mut differ: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for version in versions {
        let number: u32 = version[..3].parse().unwrap_or(110);
        for stage in [Stage::Vertex, Stage::Fragment] {
            for st in STATEMENTS {
                let (decl, tail) = match (stage, number >= 130) {
                    (Stage::Vertex, _) => ("", "    gl_Position = vec4(0.0);\n"),
                    (Stage::Fragment, true) => ("out vec4 colour;\n", "    colour = vec4(0.0);\n"),
                    (Stage::Fragment, false) => ("", "    gl_FragColor = vec4(0.0);\n"),
                };
                let text = format!("#version {version}\n{decl}void main()\n{{\n{tail}    {st}\n}}\n");
                let file = if stage == Stage::Vertex { "v.vert" } else { "f.frag" };
                let files = [glsl_run_front::SourceFile::new(file.to_string(), text.clone())];
                let ours = translate(&files, &[(stage, 0)]);
                if let Err(f) = &ours
                    && !f.naga_glsl.is_empty()
                {
                    leaks.push(format!("{}\n{text}", f.diagnostics.iter().find(|d| d.is_error()).map_or("", |d| d.message.as_str())));
                }
                let line = format!("#version {version}\n");
                let (vs, fs) = match stage {
                    Stage::Vertex => (text.clone(), format!("{line}void main() {{}}\n")),
                    Stage::Fragment => (format!("{line}void main() {{ gl_Position = vec4(0.0); }}\n"), text.clone()),
                };
                let theirs = gl.program(&vs, &fs).map(|_| ()).map_err(|e| e.to_string());
                total += 1;
                if ours.is_ok() == theirs.is_ok() {
                    agree += 1;
                    continue;
                }
                let key = match (&ours, &theirs) {
                    (Ok(_), Err(e)) => format!("glsl-run accepts, Mesa rejects: {}", e.lines().find(|l| l.contains("error")).unwrap_or("").trim()),
                    (Err(f), _) => {
                        format!("Mesa accepts, glsl-run rejects: {}", f.diagnostics.iter().find(|d| d.is_error()).map_or("", |d| d.message.as_str()))
                    }
                    _ => unreachable!(),
                };
                differ.entry(key).or_default().push(format!("{version} {stage:?}: {st}"));
            }
        }
    }
    println!("generated statements: {agree} of {total} verdicts agree with Mesa; {} failed after glsl-run's checks", leaks.len());
    for (key, whats) in &differ {
        println!("{} × {key}\n    {}", whats.len(), whats.iter().take(6).cloned().collect::<Vec<_>>().join(" | "));
    }
    for l in leaks.iter().take(10) {
        println!("LEAK {l}");
    }
}

/// Functions of many shapes (prototypes, overloads, parameter qualifiers, recursion, return
/// forms, `main`'s own rules) in each stage and version, compiled by glsl-run and by live Mesa:
/// prints how many verdicts agree and the differences, and any program that failed after
/// glsl-run's own checks. A measurement, not a check: `cargo test -p glsl-run-tests --test
/// verdicts functions -- --ignored --nocapture`.
#[test]
#[ignore = "a measurement against live Mesa over generated programs"]
fn generated_functions_against_mesa() {
    // (global functions, a statement in main that uses them)
    const CASES: &[(&str, &str)] = &[
        ("float f(float x) { return x; }", "float y = f(1.0);"),
        ("float f(float x);\nfloat f(float x) { return x; }", "float y = f(1.0);"),
        ("float f(float);\nfloat f(float x) { return x; }", "float y = f(1.0);"),
        ("float f(float x);", "float y = f(1.0);"),
        ("float f(float x);", ""),
        ("float f(float x) { return x; }\nfloat f(float x) { return x; }", ""),
        ("float f(float x) { return x; }\nint f(float x) { return 1; }", ""),
        ("float f(float x) { return x; }\nfloat f(int x) { return 2.0; }", "float y = f(1) + f(1.0);"),
        ("void f(out float x) { x = 1.0; }", "float y; f(y);"),
        ("void f(inout float x) { x += 1.0; }", "float y = 0.0; f(y);"),
        ("void f(out float x) { x = 1.0; }", "f(1.0);"),
        ("void f(const in float x) { }", "f(1.0);"),
        ("void f(const float x) { x = 2.0; }", "f(1.0);"),
        ("void f(in float x) { x = 2.0; }", "f(1.0);"),
        ("void f(const out float x) { }", "float y; f(y);"),
        ("float f(float x) { return f(x); }", "float y = f(1.0);"),
        ("float g(float x);\nfloat f(float x) { return g(x); }\nfloat g(float x) { return f(x); }", "float y = f(1.0);"),
        ("float f() { }", "float y = f();"),
        ("void f() { return 1.0; }", "f();"),
        ("float f() { return; }", "float y = f();"),
        ("float f(void) { return 1.0; }", "float y = f();"),
        ("void f(float x[2]) { }", "float a[2]; f(a);"),
        ("float[2] f() { return float[2](1.0, 2.0); }", "float a[2] = f();"),
        ("struct S { float a; };\nS f() { return S(1.0); }", "S s = f();"),
        ("void f(float x, float x) { }", "f(1.0, 2.0);"),
        ("void main(int x) { }", ""),
        ("int main() { return 0; }", ""),
        ("void f() { }", "float f = 1.0;"),
        ("float sin(float x) { return x; }", "float y = sin(1.0);"),
        ("void f(sampler2D s) { }", ""),
        ("vec4 f(sampler2D s, vec2 uv) { return texture2D(s, uv); }", ""),
        ("void f(highp float x) { }", "f(1.0);"),
        ("float f(float x) { float x = 2.0; return x; }", "float y = f(1.0);"),
        ("float f(float x) { { float x = 2.0; } return x; }", "float y = f(1.0);"),
        ("void f(float x) { }", "float f; f(1.0);"),
    ];
    let versions: &[&str] = &["110", "120", "130", "140", "150 core", "330 core", "400 core", "410 core"];
    let mut gl = gl();
    let (mut agree, mut total) = (0usize, 0usize);
    let mut leaks = Vec::new();
    let mut differ: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for version in versions {
        let number: u32 = version[..3].parse().unwrap_or(110);
        for stage in [Stage::Vertex, Stage::Fragment] {
            for (functions, st) in CASES {
                let (decl, tail) = match (stage, number >= 130) {
                    (Stage::Vertex, _) => ("", "    gl_Position = vec4(0.0);\n"),
                    (Stage::Fragment, true) => ("out vec4 colour;\n", "    colour = vec4(0.0);\n"),
                    (Stage::Fragment, false) => ("", "    gl_FragColor = vec4(0.0);\n"),
                };
                let has_main = functions.contains("main(");
                let main = if has_main { String::new() } else { format!("void main()\n{{\n{tail}    {st}\n}}\n") };
                let text = format!("#version {version}\n{decl}{functions}\n{main}");
                let file = if stage == Stage::Vertex { "v.vert" } else { "f.frag" };
                let files = [glsl_run_front::SourceFile::new(file.to_string(), text.clone())];
                let ours = translate(&files, &[(stage, 0)]);
                if let Err(f) = &ours
                    && !f.naga_glsl.is_empty()
                {
                    leaks.push(format!("{}\n{text}", f.diagnostics.iter().find(|d| d.is_error()).map_or("", |d| d.message.as_str())));
                }
                let line = format!("#version {version}\n");
                let (vs, fs) = match stage {
                    Stage::Vertex => (text.clone(), format!("{line}void main() {{}}\n")),
                    Stage::Fragment => (format!("{line}void main() {{ gl_Position = vec4(0.0); }}\n"), text.clone()),
                };
                let theirs = gl.program(&vs, &fs).map(|_| ()).map_err(|e| e.to_string());
                total += 1;
                if ours.is_ok() == theirs.is_ok() {
                    agree += 1;
                    continue;
                }
                let key = match (&ours, &theirs) {
                    (Ok(_), Err(e)) => format!("glsl-run accepts, Mesa rejects: {}", e.lines().find(|l| l.contains("error")).unwrap_or("").trim()),
                    (Err(f), _) => {
                        format!("Mesa accepts, glsl-run rejects: {}", f.diagnostics.iter().find(|d| d.is_error()).map_or("", |d| d.message.as_str()))
                    }
                    _ => unreachable!(),
                };
                differ.entry(key).or_default().push(format!("{version} {stage:?}: {} | {st}", functions.replace('\n', " ")));
            }
        }
    }
    println!("generated functions: {agree} of {total} verdicts agree with Mesa; {} failed after glsl-run's checks", leaks.len());
    for (key, whats) in &differ {
        println!("{} × {key}\n    {}", whats.len(), whats.iter().take(4).cloned().collect::<Vec<_>>().join(" || "));
    }
    for l in leaks.iter().take(10) {
        println!("LEAK {l}");
    }
}

/// Structs, arrays and interface blocks in many forms (declared and used in the fragment
/// shader; in/out blocks between the stages), in each version, compiled and linked by glsl-run
/// and by live Mesa: prints how many verdicts agree and the differences, and any program that
/// failed after glsl-run's own checks. A measurement, not a check: `cargo test -p
/// glsl-run-tests --test verdicts aggregates -- --ignored --nocapture`.
#[test]
#[ignore = "a measurement against live Mesa over generated programs"]
fn generated_aggregates_against_mesa() {
    // (fragment globals, a statement in the fragment main)
    const CASES: &[(&str, &str)] = &[
        ("struct S { float a; vec2 b; };\nuniform S s;", "float x = s.a + s.b.y;"),
        ("struct S { float a; };\nstruct T { S s; float b[2]; };\nuniform T t;", "float x = t.s.a + t.b[1];"),
        ("struct { float a; } s;", "s.a = 1.0;"),
        ("struct S { float a; } s1, s2;", "s1 = s2;"),
        ("struct S { float a[]; };", ""),
        ("struct S { };", ""),
        ("struct S { float a; float a; };", ""),
        ("struct S { struct T { float b; } t; };", ""),
        ("struct S { float a; };\nS f(S s) { return s; }", "S s = f(S(1.0));"),
        ("struct S { sampler2D t; };\nuniform S s;", "vec4 c = texture(s.t, vec2(0.0));"),
        ("uniform float a[4];", "float x = a[3];"),
        ("uniform float[4] a;", "float x = a[3];"),
        ("uniform float a[];", "float x = a[2];"),
        ("uniform float a[2][2];", "float x = a[1][1];"),
        ("const float a[2] = float[2](1.0, 2.0);", "float x = a[1];"),
        ("const float a[] = float[](1.0, 2.0);", "float x = a.length() > 1 ? a[1] : 0.0;"),
        ("float a[2] = float[](1.0, 2.0, 3.0);", ""),
        ("uniform Block { float a; vec4 b; };", "float x = a + b.w;"),
        ("uniform Block { float a; } blk;", "float x = blk.a;"),
        ("layout(std140) uniform Block { mat3 m; float a[2]; };", "float x = m[1][1] + a[1];"),
        ("layout(shared) uniform Block { float a; };", "float x = a;"),
        ("layout(packed) uniform Block { float a; };", "float x = a;"),
        ("layout(row_major) uniform Block { mat2 m; };", "float x = m[0][1];"),
        ("uniform Block { layout(row_major) mat2 m; };", "float x = m[0][1];"),
        ("layout(std140, row_major) uniform Block { mat3x2 m; };", "float x = m[0][1];"),
        ("uniform Block { float a; } blk[2];", "float x = blk[1].a;"),
        ("uniform Block { float a; };\nuniform Other { float a; };", "float x = a;"),
        ("uniform Block { float a; };\nuniform float a;", "float x = a;"),
        ("uniform Block { uniform float a; };", "float x = a;"),
        ("uniform Block { sampler2D t; };", ""),
        ("uniform Block { float a = 1.0; };", "float x = a;"),
        ("uniform Block { struct S { float x; } s; };", ""),
        ("struct S { float x; };\nuniform Block { S s[2]; };", "float x = s[1].x;"),
        ("uniform Block { float a; };", "a = 1.0;"),
        ("in Data { vec4 c; } data;", "vec4 x = data.c;"),
        ("in Data { vec4 c; };", "vec4 x = c;"),
        ("in Data { flat int i; } data;", "int x = data.i;"),
    ];
    let versions: &[&str] = &["110", "120", "130", "140", "150 core", "330 core", "400 core", "410 core"];
    let mut gl = gl();
    let (mut agree, mut total) = (0usize, 0usize);
    let mut leaks = Vec::new();
    let mut differ: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for version in versions {
        let number: u32 = version[..3].parse().unwrap_or(110);
        for (globals, st) in CASES {
            let (decl, colour) = if number >= 130 { ("out vec4 colour;\n", "colour") } else { ("", "gl_FragColor") };
            let fs = format!("#version {version}\n{decl}{globals}\nvoid main()\n{{\n    {st}\n    {colour} = vec4(0.0);\n}}\n");
            // An `in` block is written by the vertex shader.
            let vs_block = if globals.starts_with("in Data") {
                let members = globals.split_once('{').and_then(|(_, r)| r.split_once('}')).map_or("", |(m, _)| m);
                let writes: String = members
                    .split(';')
                    .filter_map(|m| m.split_whitespace().last())
                    .map(|n| {
                        let inst = if globals.contains("} data") { "data." } else { "" };
                        let value = if members.contains("int") { "1" } else { "vec4(1.0)" };
                        format!("    {inst}{n} = {value};\n")
                    })
                    .collect();
                let inst = if globals.contains("} data") { " data" } else { "" };
                (format!("out Data {{{members}}}{inst};\n"), writes)
            } else {
                (String::new(), String::new())
            };
            let vs = format!("#version {version}\n{}void main()\n{{\n{}    gl_Position = vec4(0.0);\n}}\n", vs_block.0, vs_block.1);
            let files = [glsl_run_front::SourceFile::new("v.vert".to_string(), vs.clone()), glsl_run_front::SourceFile::new("f.frag".to_string(), fs.clone())];
            let ours = translate(&files, &[(Stage::Vertex, 0), (Stage::Fragment, 1)]);
            if let Err(f) = &ours
                && !f.naga_glsl.is_empty()
            {
                leaks.push(format!("{}\n{vs}\n{fs}", f.diagnostics.iter().find(|d| d.is_error()).map_or("", |d| d.message.as_str())));
            }
            let theirs = gl.program(&vs, &fs).map(|_| ()).map_err(|e| e.to_string());
            total += 1;
            if ours.is_ok() == theirs.is_ok() {
                agree += 1;
                continue;
            }
            let key = match (&ours, &theirs) {
                (Ok(_), Err(e)) => format!("glsl-run accepts, Mesa rejects: {}", e.lines().find(|l| l.contains("error")).unwrap_or("").trim()),
                (Err(f), _) => format!("Mesa accepts, glsl-run rejects: {}", f.diagnostics.iter().find(|d| d.is_error()).map_or("", |d| d.message.as_str())),
                _ => unreachable!(),
            };
            differ.entry(key).or_default().push(format!("{version}: {} | {st}", globals.replace('\n', " ")));
        }
    }
    println!("generated aggregates: {agree} of {total} verdicts agree with Mesa; {} failed after glsl-run's checks", leaks.len());
    for (key, whats) in &differ {
        println!("{} × {key}\n    {}", whats.len(), whats.iter().take(4).cloned().collect::<Vec<_>>().join(" || "));
    }
    for l in leaks.iter().take(10) {
        println!("LEAK {l}");
    }
}
