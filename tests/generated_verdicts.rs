//! Compile verdicts of generated programs, against live Mesa: measurements, not checks (every
//! test here is ignored; `tests/verdicts.rs` holds the checked programs). Each test generates
//! programs of one kind in many types, stages and versions, has glsl-run translate them and
//! Mesa (llvmpipe through EGL) compile and link them, and prints how many verdicts agree, the
//! differences grouped by message, and every program that failed after glsl-run's own checks (a
//! naga error reaching the user, which is a bug):
//! `cargo test --release -p glsl-run-tests --test generated_verdicts -- --ignored --nocapture`.

use glsl_run_front::{SourceFile, Stage, translate};
use std::collections::BTreeMap;

/// Versions the generators use (core and compatibility where they differ).
const VERSIONS: &[&str] = &["110", "120", "130", "140", "150 core", "150 compatibility", "330 core", "330 compatibility", "400 core", "410 core"];

/// The same without the compatibility profiles.
const CORE_VERSIONS: &[&str] = &["110", "120", "130", "140", "150 core", "330 core", "400 core", "410 core"];

fn number(version: &str) -> u32 {
    version[..3].parse().unwrap_or(110)
}

/// The verdicts of one measurement so far.
struct Tally {
    gl: glsl_run_gl::Gl,
    agree: usize,
    total: usize,
    /// Programs glsl-run refused after its own checks, with naga's message.
    leaks: Vec<String>,
    /// Programs on which the verdicts differ, by the message of the side that refused.
    differ: BTreeMap<String, Vec<String>>,
}

impl Tally {
    fn new() -> Tally {
        let gl = glsl_run_gl::Gl::new().expect("OpenGL through EGL is needed (Mesa's libegl-mesa0 and libgl1-mesa-dri)");
        Tally { gl, agree: 0, total: 0, leaks: Vec::new(), differ: BTreeMap::new() }
    }

    /// Judges a program of a vertex and a fragment shader (`what` names it in the report).
    fn pair(&mut self, what: String, vs: &str, fs: &str) {
        let files = [SourceFile::new("v.vert".to_string(), vs.to_string()), SourceFile::new("f.frag".to_string(), fs.to_string())];
        let ours = translate(&files, &[(Stage::Vertex, 0), (Stage::Fragment, 1)]);
        self.judge(what, ours, vs, fs);
    }

    /// Judges one stage, completed for Mesa by a trivial other stage of the same `#version`.
    fn single(&mut self, what: String, stage: Stage, text: &str) {
        let file = if stage == Stage::Vertex { "v.vert" } else { "f.frag" };
        let ours = translate(&[SourceFile::new(file.to_string(), text.to_string())], &[(stage, 0)]);
        let line = text.lines().find(|l| l.trim().starts_with("#version")).map(|l| format!("{l}\n")).unwrap_or_default();
        let (vs, fs) = match stage {
            Stage::Vertex => (text.to_string(), format!("{line}void main() {{}}\n")),
            Stage::Fragment => (format!("{line}void main() {{ gl_Position = vec4(0.0); }}\n"), text.to_string()),
        };
        self.judge(what, ours, &vs, &fs);
    }

    fn judge(&mut self, what: String, ours: Result<glsl_run_front::Translation, glsl_run_front::Failed>, vs: &str, fs: &str) {
        let first = |f: &glsl_run_front::Failed| f.diagnostics.iter().find(|d| d.is_error()).map_or(String::new(), |d| d.message.clone());
        if let Err(f) = &ours
            && !f.naga_glsl.is_empty()
        {
            self.leaks.push(format!("{}\n{vs}\n{fs}", first(f)));
        }
        let theirs = self.gl.program(vs, fs).map(|_| ()).map_err(|e| e.to_string());
        self.total += 1;
        let key = match (&ours, &theirs) {
            (Ok(_), Ok(())) | (Err(_), Err(_)) => {
                self.agree += 1;
                return;
            }
            (Ok(_), Err(e)) => format!("glsl-run accepts, Mesa rejects: {}", e.lines().find(|l| l.contains("error")).unwrap_or("").trim()),
            (Err(f), Ok(())) => format!("Mesa accepts, glsl-run rejects: {}", first(f)),
        };
        self.differ.entry(key).or_default().push(what);
    }

    fn report(&self, kind: &str) {
        println!("generated {kind}: {} of {} verdicts agree with Mesa; {} failed after glsl-run's checks", self.agree, self.total, self.leaks.len());
        for (key, whats) in &self.differ {
            println!("{} × {key}\n    {}", whats.len(), whats.iter().take(6).cloned().collect::<Vec<_>>().join(" || "));
        }
        for l in self.leaks.iter().take(10) {
            println!("LEAK {l}");
        }
    }
}

/// A fragment shader's colour output, declared and written, for a version.
fn colour_output(version: &str) -> (&'static str, &'static str) {
    if number(version) >= 130 { ("out vec4 colour;\n", "    colour = vec4(0.0);\n") } else { ("", "    gl_FragColor = vec4(0.0);\n") }
}

/// `statement` in `main` of a shader of `stage`, which writes its position or colour first.
fn in_main(version: &str, stage: Stage, globals: &str, statement: &str) -> String {
    let (decl, tail) = match stage {
        Stage::Vertex => ("", "    gl_Position = vec4(0.0);\n"),
        Stage::Fragment => colour_output(version),
    };
    format!("#version {version}\n{decl}{globals}void main()\n{{\n{tail}    {statement}\n}}\n")
}

/// A value of a basic type (or a `T[N]` array, or the struct `S { float f; vec2 v; }`).
fn value(ty: &str) -> String {
    match ty {
        "S" => "S(1.0, vec2(2.0))".into(),
        t if t.ends_with(']') => {
            let (base, n) = t.trim_end_matches(']').split_once('[').unwrap_or((t, "1"));
            let n: usize = n.parse().unwrap_or(1);
            format!("{t}({})", vec![value(base); n].join(", "))
        }
        "bool" => "true".into(),
        "int" => "1".into(),
        "uint" => "1u".into(),
        "float" => "1.5".into(),
        "double" => "1.5lf".into(),
        t => format!("{t}(1)"),
    }
}

/// Every operator on every pair of basic types and every one-argument constructor, in GLSL
/// 1.20 and 4.00 fragment shaders (the programs of the front end's `every_operator` test).
#[test]
#[ignore = "a measurement against live Mesa over some 56,000 generated programs"]
fn operations() {
    const TYPES: &[&str] = &[
        "float", "vec2", "vec3", "vec4", "int", "ivec2", "ivec3", "ivec4", "uint", "uvec2", "uvec3", "uvec4", "bool", "bvec2", "bvec3", "bvec4", "mat2",
        "mat3", "mat4", "mat2x3", "mat3x2", "mat2x4", "mat4x3", "double", "dvec2", "dvec3", "dvec4", "dmat2", "dmat3", "dmat2x3",
    ];
    const BINARY: &[&str] = &["+", "-", "*", "/", "%", "<<", ">>", "&", "|", "^", "&&", "||", "^^", "<", ">", "<=", ">=", "==", "!="];
    const ASSIGNING: &[&str] = &["+=", "-=", "*=", "/=", "%=", "<<=", ">>=", "&=", "|=", "^="];
    const UNARY: &[&str] = &["-", "+", "!", "~", "++", "--"];
    let mut tally = Tally::new();
    for version in ["120", "400"] {
        let program = |ta: &str, tb: &str, st: &str| {
            let (decl, tail) = colour_output(version);
            format!(
                "#version {version}\n{decl}uniform float z;\nvoid main()\n{{\n    {ta} a = {};\n    {tb} b = {};\n    {st}\n{tail}}}\n",
                value(ta),
                value(tb)
            )
        };
        for ta in TYPES {
            for op in UNARY {
                let st = if matches!(*op, "++" | "--") { format!("{op}a; a{op};") } else { format!("{ta} r = {op}a;") };
                tally.single(format!("{version}: {op}{ta}"), Stage::Fragment, &program(ta, "float", &st));
            }
            for tb in TYPES {
                for op in BINARY.iter().chain(ASSIGNING) {
                    tally.single(format!("{version}: {ta} {op} {tb}"), Stage::Fragment, &program(ta, tb, &format!("a {op} b;")));
                }
                tally.single(format!("{version}: {ta}({tb})"), Stage::Fragment, &program(ta, tb, &format!("{ta} r = {ta}(b);")));
                tally.single(format!("{version}: {ta} = {tb}"), Stage::Fragment, &program(ta, tb, "a = b;"));
            }
        }
    }
    tally.report("operations");
}

/// Every built-in variable and constant of GLSL 1.10–4.10 (and some of later versions or other
/// stages), read (`NAME;`) and written (`NAME = NAME;`) in each stage and version.
#[test]
#[ignore = "a measurement against live Mesa over some 3,000 generated programs"]
fn builtin_variables() {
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
    let mut tally = Tally::new();
    for version in VERSIONS {
        for stage in [Stage::Vertex, Stage::Fragment] {
            for name in NAMES {
                for (what, statement) in [("read", format!("{name};")), ("write", format!("{name} = {name};"))] {
                    // The statement alone after the stage's own output, which it may be.
                    let (decl, tail) = match stage {
                        Stage::Vertex if *name == "gl_Position" => ("", ""),
                        Stage::Vertex => ("", "    gl_Position = vec4(0.0);\n"),
                        Stage::Fragment if matches!(*name, "gl_FragColor" | "gl_FragData") => ("", ""),
                        Stage::Fragment => colour_output(version),
                    };
                    let text = format!("#version {version}\n{decl}void main()\n{{\n    {statement}\n{tail}}}\n");
                    tally.single(format!("{version} {stage:?} {what} {name}"), stage, &text);
                }
            }
        }
    }
    tally.report("built-in variables");
}

/// Globals of every basic type with every storage and interpolation qualifier, in every version:
/// vertex inputs, uniforms and constants read in the vertex shader, and varyings written by the
/// vertex shader and read by the fragment shader with each pair of qualifiers.
#[test]
#[ignore = "a measurement against live Mesa over some 5,000 generated programs"]
fn declarations() {
    const TYPES: &[&str] = &[
        "float", "vec2", "vec3", "vec4", "int", "ivec3", "uint", "uvec2", "bool", "bvec2", "mat2", "mat3", "mat4", "mat2x3", "mat4x2", "double", "dvec3",
        "dmat2", "float[2]", "vec3[3]", "int[2]", "mat2[2]", "S",
    ];
    const VARYING_PAIRS: &[(&str, &str)] = &[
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
    const VERTEX_INPUTS: &[&str] =
        &["attribute", "in", "layout(location = 2) in", "flat in", "centroid in", "const", "uniform", "highp uniform", "invariant uniform"];
    let struct_decl = "struct S { float f; vec2 v; };\n";
    let mut tally = Tally::new();
    for version in VERSIONS {
        let (fs_out, colour) = colour_output(version);
        for ty in TYPES {
            let (base, dims) = match ty.split_once('[') {
                Some((b, d)) => (b, format!("[{d}")),
                None => (*ty, String::new()),
            };
            let decl = |quals: &str| format!("{quals} {base} x{dims}");
            let fs_plain = format!("#version {version}\n{fs_out}void main()\n{{\n{colour}}}\n");
            for q in VERTEX_INPUTS {
                let init = if *q == "const" { format!(" = {}", value(ty)) } else { String::new() };
                let vs = format!("#version {version}\n{struct_decl}{}{init};\nvoid main()\n{{\n    x;\n    gl_Position = vec4(0.0);\n}}\n", decl(q));
                tally.pair(format!("{version}: vertex `{q} {ty}`"), &vs, &fs_plain);
            }
            for (vq, fq) in VARYING_PAIRS {
                let vs = format!("#version {version}\n{struct_decl}{};\nvoid main()\n{{\n    x = {};\n    gl_Position = vec4(0.0);\n}}\n", decl(vq), value(ty));
                let fs = format!("#version {version}\n{struct_decl}{fs_out}{};\nvoid main()\n{{\n    x;\n{colour}}}\n", decl(fq));
                tally.pair(format!("{version}: varying `{vq} {ty}` / `{fq} {ty}`"), &vs, &fs);
            }
        }
    }
    tally.report("declarations");
}

/// Statements of every kind (control flow, declarations, jumps in and out of place) in `main`
/// of each stage and version.
#[test]
#[ignore = "a measurement against live Mesa over generated programs"]
fn statements() {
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
    let mut tally = Tally::new();
    for version in CORE_VERSIONS {
        for stage in [Stage::Vertex, Stage::Fragment] {
            for st in STATEMENTS {
                tally.single(format!("{version} {stage:?}: {st}"), stage, &in_main(version, stage, "", st));
            }
        }
    }
    tally.report("statements");
}

/// Functions of many shapes (prototypes, overloads, parameter qualifiers, recursion, return
/// forms, `main`'s own rules) in each stage and version.
#[test]
#[ignore = "a measurement against live Mesa over generated programs"]
fn functions() {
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
    let mut tally = Tally::new();
    for version in CORE_VERSIONS {
        for stage in [Stage::Vertex, Stage::Fragment] {
            for (functions, st) in CASES {
                let what = format!("{version} {stage:?}: {} | {st}", functions.replace('\n', " "));
                let text = if functions.contains("main(") {
                    let (decl, _) = if stage == Stage::Fragment { colour_output(version) } else { ("", "") };
                    format!("#version {version}\n{decl}{functions}\n")
                } else {
                    in_main(version, stage, &format!("{functions}\n"), st)
                };
                tally.single(what, stage, &text);
            }
        }
    }
    tally.report("functions");
}

/// Structs, arrays and interface blocks in many forms (declared and used in the fragment
/// shader; an `in` block written by the vertex shader), in each version.
#[test]
#[ignore = "a measurement against live Mesa over generated programs"]
fn aggregates() {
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
    let mut tally = Tally::new();
    for version in CORE_VERSIONS {
        for (globals, st) in CASES {
            let fs = in_main(version, Stage::Fragment, &format!("{globals}\n"), st);
            // An `in` block is written by the vertex shader: the same block as `out`.
            let vs = match globals.strip_prefix("in ") {
                Some(block) => {
                    let members = block.split_once('{').and_then(|(_, r)| r.split_once('}')).map_or("", |(m, _)| m);
                    let prefix = if block.contains("} data") { "data." } else { "" };
                    let writes: String = members
                        .split(';')
                        .filter_map(|m| m.split_whitespace().last())
                        .map(|n| format!("{prefix}{n} = {};", if members.contains("int") { "1" } else { "vec4(1.0)" }))
                        .collect();
                    in_main(version, Stage::Vertex, &format!("out {block}\n"), &writes)
                }
                None => in_main(version, Stage::Vertex, "", ""),
            };
            tally.pair(format!("{version}: {} | {st}", globals.replace('\n', " ")), &vs, &fs);
        }
    }
    tally.report("aggregates");
}
