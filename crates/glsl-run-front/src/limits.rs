//! The sizes glsl-run accepts, checked before naga sees a stage and again on naga's module, so
//! that a hostile or mistaken shader ends in an error at its own line instead of a panic, an
//! allocation of gigabytes or a driver that compiles for minutes.
//!
//! GLSL sets no limit on local arrays or struct sizes; the numbers here are WebGPU's where it
//! has one (65 535 elements per array dimension, Tint's limit; 64 KiB per uniform buffer,
//! wgpu's and WebGPU's default `max_uniform_buffer_binding_size`) and glsl-run's own otherwise.

use crate::consteval::{self, Env, MAX_ARRAY_ELEMENTS};
use crate::diag::{Diagnostic, FileId};
use crate::lex::Kind;
use crate::parse::{Item, Storage};
use crate::pp::Tok;
use crate::source::Span;
use crate::types::{GlType, Structs, natural_align_size, std140_align_size};

/// Largest struct type, in WGSL's layout.
pub(crate) const MAX_STRUCT_BYTES: u64 = 64 << 10;
/// Largest global variable that is not a uniform or an input/output, and the most the local
/// variables and parameters of one function may hold together.
pub(crate) const MAX_VARIABLE_BYTES: u64 = 1 << 20;
/// Largest uniform block (the loose uniforms of a stage are one block), in std140.
pub(crate) const MAX_UNIFORM_BLOCK_BYTES: u64 = 64 << 10;

fn kib(bytes: u64) -> String {
    if bytes >= 1 << 20 && bytes.is_multiple_of(1 << 20) { format!("{} MiB", bytes >> 20) } else { format!("{} KiB", bytes.div_ceil(1024)) }
}

/// Struct sizes and global variable sizes, from the parsed global scope.
pub(crate) fn check_globals(items: &[Item], structs: &Structs, file: FileId, diags: &mut Vec<Diagnostic>) {
    // Structs already reported: a struct holding one is too large for the same reason.
    let mut reported: Vec<&str> = Vec::new();
    for item in items {
        match item {
            Item::Struct { name, span, members } => {
                let Some(def) = structs.get(name) else { continue };
                let bytes = u64::from(def.natural.1);
                let holds_reported = members.iter().any(|m| matches!(m.ty.base(), GlType::Struct(n) if reported.contains(&n.as_str())));
                if bytes > MAX_STRUCT_BYTES && !holds_reported {
                    reported.push(name);
                    let d = Diagnostic::error(format!(
                        "struct `{name}` is too large: {} (glsl-run allows structs of up to {})",
                        size_words(bytes),
                        kib(MAX_STRUCT_BYTES)
                    ))
                    .at(file, *span, "declared here");
                    diags.push(d);
                } else if holds_reported {
                    reported.push(name);
                }
            }
            Item::Var { quals, decls, .. } => {
                if matches!(quals.storage(), Some(Storage::Uniform | Storage::In | Storage::Out | Storage::Attribute | Storage::Varying)) {
                    continue;
                }
                for d in decls {
                    let bytes = u64::from(natural_align_size(&d.ty, structs).1);
                    if bytes > MAX_VARIABLE_BYTES {
                        let diag = Diagnostic::error(format!(
                            "`{}` is too large: {} (glsl-run allows global variables of up to {})",
                            d.name,
                            size_words(bytes),
                            kib(MAX_VARIABLE_BYTES)
                        ))
                        .at(file, d.span, format!("a {}", d.ty));
                        diags.push(diag);
                    }
                }
            }
            _ => {}
        }
    }
}

fn size_words(bytes: u64) -> String {
    if bytes >= u64::from(u32::MAX) { "more than 4 GiB".into() } else { format!("{bytes} bytes") }
}

/// Array sizes and constant indices written in function bodies: every `[N]` whose contents
/// are a constant expression, and every run of them (`[N][M]`), holds at most
/// [`MAX_ARRAY_ELEMENTS`]. A constant index that large is out of bounds of any array glsl-run
/// accepts, so this refuses nothing GL would compile.
pub(crate) fn check_body_brackets(
    toks: &[Tok<'_>],
    bodies: impl Iterator<Item = std::ops::Range<usize>>,
    env: &Env,
    structs: &Structs,
    file: FileId,
    diags: &mut Vec<Diagnostic>,
) {
    // Local `const`s size arrays too (`const int N = 8; float a[N];`): they are added to a copy
    // of the global constants as they are met (scopes ignored: a later local may only hide one).
    let mut local_env: Option<Env> = None;
    for body in bodies {
        let mut open: Vec<usize> = Vec::new();
        // (end of the last closed top-level `[...]` group, product of the run so far)
        let mut run: Option<(usize, u64)> = None;
        for i in body.clone() {
            let t = &toks[i];
            if t.kind == Kind::Ident && t.text == "const" {
                let env_now = local_env.get_or_insert_with(|| env.clone());
                local_consts(&toks[i + 1..body.end], env_now, structs);
                continue;
            }
            if t.kind != Kind::Punct {
                continue;
            }
            let env = local_env.as_ref().unwrap_or(env);
            match t.text {
                "[" => open.push(i),
                "]" => {
                    let Some(start) = open.pop() else { continue };
                    let inner = &toks[start + 1..i];
                    // Only constant contents can be sized here; a variable index is naga's.
                    let value = match inner {
                        [] => None,
                        // An index by a variable (`Lights[i]`), the common case: no constant.
                        [one] if one.kind == Kind::Ident && !one.text.starts_with("gl_") && !env.contains_key(one.text) => None,
                        _ if inner.iter().any(|t| t.text == "[") => None,
                        _ => consteval::eval(inner, env, structs).ok(),
                    };
                    let n = value.and_then(|v| match v.data.first() {
                        Some(consteval::Num::I(n)) => Some(u64::try_from(*n).unwrap_or(0)),
                        Some(consteval::Num::U(n)) => Some(*n),
                        _ => None,
                    });
                    let span = toks[start].span.to(t.span);
                    let Some(n) = n else {
                        run = None;
                        continue;
                    };
                    let product = match run {
                        Some((end, p)) if end + 1 == start => p.saturating_mul(n),
                        _ => n,
                    };
                    run = Some((i, product));
                    if n > MAX_ARRAY_ELEMENTS || product > MAX_ARRAY_ELEMENTS {
                        let what = if n > MAX_ARRAY_ELEMENTS { format!("{n}") } else { format!("{product} in all dimensions") };
                        let d = Diagnostic::error(format!(
                            "array size or index {what} is too large (glsl-run allows arrays of up to {MAX_ARRAY_ELEMENTS} elements)"
                        ))
                        .at(file, span, "here");
                        diags.push(d);
                        return;
                    }
                }
                _ => {}
            }
        }
    }
}

/// After a `const` in a function body: `TYPE NAME = EXPR, NAME = EXPR;` added to `env` where
/// the type is a scalar type and the value is constant.
fn local_consts(toks: &[Tok<'_>], env: &mut Env, structs: &Structs) {
    let mut k = 0;
    while toks.get(k).is_some_and(|t| matches!(t.text, "highp" | "mediump" | "lowp")) {
        k += 1;
    }
    let Some(ty) = toks.get(k).and_then(|t| GlType::from_keyword(t.text)) else { return };
    k += 1;
    loop {
        let (Some(name), Some(eq)) = (toks.get(k), toks.get(k + 1)) else { return };
        if !name.is_ident() || eq.text != "=" {
            return;
        }
        let start = k + 2;
        let mut depth = 0i32;
        let mut end = start;
        while let Some(t) = toks.get(end) {
            match t.text {
                "(" | "[" | "{" => depth += 1,
                ")" | "]" | "}" => depth -= 1,
                ";" | "," if depth <= 0 => break,
                _ => {}
            }
            if depth < 0 {
                return;
            }
            end += 1;
        }
        if let Ok(v) = consteval::eval(&toks[start..end], env, structs)
            && let Some(v) = consteval::convert_implicit(&v, &ty, structs)
        {
            env.insert(crate::types::Name::new(name.text), v);
        }
        if toks.get(end).is_none_or(|t| t.text != ",") {
            return;
        }
        k = end + 1;
    }
}

/// Each uniform block's std140 size, the stage's loose uniforms (its default block) included.
/// `members` are one block's (name, type, declaration span).
pub(crate) fn check_uniform_block(what: &str, members: &[(&str, &GlType, Span)], structs: &Structs, file: FileId, diags: &mut Vec<Diagnostic>) -> bool {
    let mut cursor: u64 = 0;
    for (name, ty, span) in members {
        let (align, size) = std140_align_size(ty, structs);
        let align = u64::from(align.max(1));
        cursor = cursor.div_ceil(align) * align + u64::from(size);
        if cursor > MAX_UNIFORM_BLOCK_BYTES {
            let d = Diagnostic::error(format!("{what} take more than {} in std140 from `{name}` on", kib(MAX_UNIFORM_BLOCK_BYTES)))
                .at(file, *span, format!("`{name}` ends at byte {cursor}"))
                .note("a uniform block is one WebGPU uniform buffer, and WebGPU guarantees 64 KiB per buffer");
            diags.push(d);
            return false;
        }
    }
    true
}

/// The local variables (and arguments) of each function in naga's module, in WGSL's layout.
/// Returns (function name, bytes, naga span of the variable that crossed the limit).
pub(crate) fn oversized_locals(module: &naga::Module) -> Option<(String, u64, naga::Span)> {
    let gctx = module.to_ctx();
    let functions = module.functions.iter().map(|(_, f)| f).chain(module.entry_points.iter().map(|e| &e.function));
    for f in functions {
        let mut total: u64 = f.arguments.iter().map(|a| u64::from(module.types[a.ty].inner.size(gctx))).sum();
        for (h, local) in f.local_variables.iter() {
            total += u64::from(module.types[local.ty].inner.size(gctx));
            if total > MAX_VARIABLE_BYTES {
                return Some((f.name.clone().unwrap_or_default(), total, f.local_variables.get_span(h)));
            }
        }
        if total > MAX_VARIABLE_BYTES {
            return Some((f.name.clone().unwrap_or_default(), total, naga::Span::default()));
        }
    }
    None
}

/// The message for [`oversized_locals`].
pub(crate) fn oversized_message(function: &str, bytes: u64) -> String {
    let function = if function == "glsl_run_main" || function == "main" { "main" } else { function };
    format!("the local variables of `{function}` take {} (glsl-run allows up to {} per function)", size_words(bytes), kib(MAX_VARIABLE_BYTES))
}
