//! Every operator on every pair of basic types, and every constructor from one basic type to
//! another, either translates (to WGSL that reads back as wgpu reads it) or is refused by
//! glsl-run's own checks: an operation naga cannot compile must never reach naga, whose error
//! would leak its wording. `GLSL_RUN_LIST_REFUSED=1` prints each refusal with its message.

use crate::source::{SourceFile, Stage};

const TYPES: &[&str] = &[
    "float", "vec2", "vec3", "vec4", "int", "ivec2", "ivec3", "ivec4", "uint", "uvec2", "uvec3", "uvec4", "bool", "bvec2", "bvec3", "bvec4", "mat2", "mat3",
    "mat4", "mat2x3", "mat3x2", "mat2x4", "mat4x3", "double", "dvec2", "dvec3", "dvec4", "dmat2", "dmat3", "dmat2x3",
];

const BINARY: &[&str] = &["+", "-", "*", "/", "%", "<<", ">>", "&", "|", "^", "&&", "||", "^^", "<", ">", "<=", ">=", "==", "!="];
const ASSIGNING: &[&str] = &["+=", "-=", "*=", "/=", "%=", "<<=", ">>=", "&=", "|=", "^="];
const UNARY: &[&str] = &["-", "+", "!", "~", "++", "--"];

fn value(ty: &str) -> String {
    match ty {
        "bool" => "true".into(),
        "uint" => "3u".into(),
        "int" => "3".into(),
        "float" => "1.5".into(),
        "double" => "1.5lf".into(),
        t => format!("{t}(1)"),
    }
}

/// `statement` in `main` of a GLSL `version` fragment shader, with `a` and `b` of types `ta`, `tb`.
fn program(version: u32, ta: &str, tb: &str, statement: &str) -> String {
    let out = if version >= 130 { "out vec4 colour;\n" } else { "" };
    let write = if version >= 130 { "colour" } else { "gl_FragColor" };
    format!(
        "#version {version}\n{out}uniform float z;\nvoid main()\n{{\n    {ta} a = {};\n    {tb} b = {};\n    {statement}\n    {write} = vec4(z);\n}}\n",
        value(ta),
        value(tb)
    )
}

struct Tally {
    translated: usize,
    refused: usize,
    leaks: Vec<String>,
}

fn try_program(text: String, tally: &mut Tally) {
    let files = [SourceFile::new("op.frag".to_string(), text.clone())];
    match crate::translate(&files, &[(Stage::Fragment, 0)]) {
        Ok(t) => {
            tally.translated += 1;
            for out in &t.stages {
                let read = crate::pipeline::wgsl_reads_back(&out.wgsl);
                if let Err(e) = read {
                    tally.leaks.push(format!("the WGSL written does not read back: {e}\n{text}"));
                }
            }
        }
        Err(f) if f.naga_glsl.is_empty() => {
            tally.refused += 1;
            if std::env::var_os("GLSL_RUN_LIST_REFUSED").is_some() {
                let first = f.diagnostics.iter().find(|d| d.is_error()).map(|d| d.message.clone()).unwrap_or_default();
                println!("refused: {first}\n{text}");
            }
        }
        Err(f) => {
            let first = f.diagnostics.iter().find(|d| d.is_error()).map(|d| d.message.clone()).unwrap_or_default();
            tally.leaks.push(format!("naga refused it: {first}\n{text}"));
        }
    }
}

#[test]
fn every_operator_and_constructor_translates_or_is_refused_before_naga() {
    let mut tally = Tally { translated: 0, refused: 0, leaks: Vec::new() };
    for version in [120, 400] {
        for ta in TYPES {
            for op in UNARY {
                let statement = if matches!(*op, "++" | "--") { format!("{op}a; a{op};") } else { format!("{ta} r = {op}a;") };
                try_program(program(version, ta, "float", &statement), &mut tally);
            }
            for tb in TYPES {
                for op in BINARY {
                    try_program(program(version, ta, tb, &format!("a {op} b;")), &mut tally);
                }
                for op in ASSIGNING {
                    try_program(program(version, ta, tb, &format!("a {op} b;")), &mut tally);
                }
                try_program(program(version, ta, tb, &format!("{ta} r = {ta}(b);")), &mut tally);
                try_program(program(version, ta, tb, "a = b;"), &mut tally);
            }
        }
    }
    println!("operations: {} translate, {} refused by glsl-run's checks, {} failed later", tally.translated, tally.refused, tally.leaks.len());
    assert!(tally.translated > 1000, "only {} operations translate", tally.translated);
    let shown: Vec<&String> = tally.leaks.iter().take(40).collect();
    assert!(
        tally.leaks.is_empty(),
        "{} operations failed after glsl-run's checks:\n{}",
        tally.leaks.len(),
        shown.iter().map(|s| s.as_str()).collect::<Vec<_>>().join("\n")
    );
}
