//! Every overload in the built-in table, called once in the version and stage that first has
//! it, either translates or is refused by glsl-run's own checks with a diagnostic in GLSL's
//! words: a table entry naga cannot compile must never reach naga (its error would leak naga's
//! wording and internal names). `GLSL_RUN_LIST_REFUSED=1` prints each refusal with its message.

use super::{Sig, functions};
use crate::source::{SourceFile, Stage};
use crate::types::{GlType, Scalar};

/// A value of `ty` for an `in` argument: a constant (some built-ins need constant arguments,
/// like `textureOffset`'s offset).
fn constant_of(ty: &GlType) -> String {
    match ty {
        GlType::Scalar(Scalar::Bool) => "false".into(),
        GlType::Scalar(Scalar::Uint) => "1u".into(),
        GlType::Scalar(Scalar::Int) => "1".into(),
        GlType::Scalar(Scalar::Double) => "1.0lf".into(),
        GlType::Scalar(_) => "0.5".into(),
        other => format!("{other}(1)"),
    }
}

/// The first component of a value of `ty` named `name`, as a float.
fn first_component(ty: &GlType, name: &str) -> Option<String> {
    match ty {
        GlType::Scalar(_) => Some(format!("float({name})")),
        GlType::Vector(..) => Some(format!("float({name}.x)")),
        GlType::Matrix { .. } => Some(format!("float({name}[0].x)")),
        _ => None,
    }
}

/// The program that calls overload `sig` of `name` in `stage`.
fn program(name: &str, sig: &Sig, stage: Stage) -> String {
    let version = sig.since.max(110);
    let mut globals = String::new();
    let mut locals = String::new();
    let mut args = Vec::new();
    for (k, p) in sig.params.iter().enumerate() {
        let arg = format!("p{k}");
        if p.is_sampler() {
            globals.push_str(&format!("uniform {p} {arg};\n"));
        } else if sig.outs & (1 << k) != 0 {
            locals.push_str(&format!("    {p} {arg};\n"));
        } else {
            locals.push_str(&format!("    const {p} {arg} = {};\n", constant_of(p)));
        }
        args.push(arg);
    }
    let call = format!("{name}({})", args.join(", "));
    let (out_decl, out_name) = match (stage, version >= 130) {
        (Stage::Vertex, _) => ("", "gl_Position"),
        (Stage::Fragment, true) => ("out vec4 glsl_run_test_colour;\n", "glsl_run_test_colour"),
        (Stage::Fragment, false) => ("", "gl_FragColor"),
    };
    let body = match (sig.ret == GlType::Void, first_component(&sig.ret, "r")) {
        (true, _) | (false, None) => format!("    {call};\n    {out_name} = vec4(0.0);\n"),
        (false, Some(first)) => format!("    {} r = {call};\n    {out_name} = vec4({first});\n", sig.ret),
    };
    format!("#version {version}\n{out_decl}{globals}void main()\n{{\n{locals}{body}}}\n")
}

#[test]
fn every_builtin_overload_translates_or_is_refused_before_naga() {
    let mut names: Vec<(&str, &[Sig])> = functions().collect();
    names.sort_by_key(|(name, _)| *name);
    let (mut translated, mut refused) = (0, 0);
    let mut leaks = Vec::new();
    for (name, sigs) in names {
        for (sig, stage) in sigs.iter().flat_map(|sig| match sig.stage {
            Some(only) => vec![(sig, only)],
            None => vec![(sig, Stage::Vertex), (sig, Stage::Fragment)],
        }) {
            let text = program(name, sig, stage);
            let files = [SourceFile::new("call.glsl".to_string(), text.clone())];
            match crate::translate(&files, &[(stage, 0)]) {
                Ok(t) => {
                    translated += 1;
                    // The WGSL must read back as wgpu reads it (naga's writer can write
                    // functions WGSL does not have).
                    for out in &t.stages {
                        let read = crate::pipeline::wgsl_reads_back(&out.wgsl);
                        if let Err(e) = read {
                            leaks.push(format!("{stage} {name}: the WGSL written does not read back: {e}\n{text}"));
                        }
                    }
                }
                Err(f) if f.naga_glsl.is_empty() => {
                    refused += 1;
                    if std::env::var_os("GLSL_RUN_LIST_REFUSED").is_some() {
                        let first = f.diagnostics.iter().find(|d| d.is_error()).map(|d| d.message.clone()).unwrap_or_default();
                        println!("refused: {stage} {name}: {first}");
                    }
                }
                Err(f) => {
                    let first = f.diagnostics.iter().find(|d| d.is_error()).map(|d| d.message.clone()).unwrap_or_default();
                    leaks.push(format!(
                        "{stage} {name}({}): naga refused it: {first}\n{text}",
                        sig.params.iter().map(ToString::to_string).collect::<Vec<_>>().join(", ")
                    ));
                }
            }
        }
    }
    println!("built-in overloads: {translated} translate, {refused} refused by glsl-run's checks, {} reached naga and failed", leaks.len());
    assert!(translated > 500, "only {translated} overloads translate");
    assert!(leaks.is_empty(), "{} overloads failed in naga:\n{}", leaks.len(), leaks.join("\n"));
}
