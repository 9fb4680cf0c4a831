//! The whole translation of a program, stage by stage: analyze (preprocess, parse, scan), check
//! the limits, link, write each stage for naga, then naga's parse, the std140 pass, validation
//! and the WGSL writer; the reflection is built from the link plan and the std140 layouts.

use crate::analyze::{self, StageSrc};
use crate::conventions::FIRST_BLOCK_BINDING;
use crate::conventions::FRAGMENT_PRELUDE;
use crate::diag::{Diagnostic, FileId};
use crate::ir::block_fixes;
use crate::naga_diag::{map_error, parse_message, validation_diagnostic};
use crate::nonfinite::{MAX_SITES, SITE_HEADER_WORDS, Suspect, suspects};
use crate::reflect::Reflection;
use crate::reflect::build_reflection;
use crate::reflect::{SiteTrace, TracedSite};
use crate::source::{MAX_SOURCE_BYTES, SourceFile, Span, Stage};
use crate::types::{GlType, Scalar, output_components, output_slots};
use crate::{conventions, emit, ir, limits, link, parse, rewrite};
use std::time::Duration;
// `std::time::Instant` panics on wasm32-unknown-unknown (glsl-run-web); web-time's reads the page's clock.
#[cfg(not(target_arch = "wasm32"))]
use std::time::Instant;
#[cfg(target_arch = "wasm32")]
use web_time::Instant;

/// One translated stage.
#[derive(Debug)]
pub struct StageOutput {
    pub stage: Stage,
    pub file: FileId,
    /// The WGSL module (valid under naga's validator with WebGPU's capabilities, and 64-bit
    /// floats where the program uses `double`: see [`StageOutput::uses_double`]).
    pub wgsl: String,
    pub module: naga::Module,
    pub info: naga::valid::ModuleInfo,
    /// The GLSL 4.50 text glsl-run gave naga (for `--emit-glsl` and debugging).
    pub naga_glsl: String,
}

/// Where the time of a translation went.
#[derive(Clone, Copy, Debug, Default)]
pub struct Timings {
    /// Preprocess, parse, link, write the naga GLSL, and build the reflection (glsl-run's own
    /// work).
    pub rewrite: Duration,
    /// naga's GLSL parse.
    pub naga_parse: Duration,
    /// The std140 pass on naga's module (glsl-run's own work).
    pub fixup: Duration,
    /// naga's validation.
    pub naga_validate: Duration,
    /// naga's WGSL writer.
    pub naga_write: Duration,
}

impl Timings {
    pub fn ours(&self) -> Duration {
        self.rewrite + self.fixup
    }
    pub fn nagas(&self) -> Duration {
        self.naga_parse + self.naga_validate + self.naga_write
    }
}

/// A linked, translated program.
#[derive(Debug)]
pub struct Translation {
    pub stages: Vec<StageOutput>,
    pub reflection: Reflection,
    /// Warnings (inactive uniforms and attributes, ignored extensions).
    pub warnings: Vec<Diagnostic>,
    pub timings: Timings,
    /// With `check_nonfinite`: where the program may compute a NaN or an infinity.
    pub suspects: Vec<Suspect>,
}

impl StageOutput {
    /// Whether the stage computes with `double`s (WGSL's `f64`, which WebGPU lacks: an adapter
    /// needs wgpu's `SHADER_F64` to run it).
    pub fn uses_double(&self) -> bool {
        self.module.types.iter().any(|(_, t)| match t.inner {
            naga::TypeInner::Scalar(s) | naga::TypeInner::Vector { scalar: s, .. } | naga::TypeInner::Matrix { scalar: s, .. } => {
                s.kind == naga::ScalarKind::Float && s.width == 8
            }
            _ => false,
        })
    }

    /// Whether the stage reads or writes WGSL's `sample_mask` (`gl_SampleMaskIn`,
    /// `gl_SampleMask`).
    pub fn uses_sample_mask(&self) -> bool {
        let mask = |b: &Option<naga::Binding>| matches!(b, Some(naga::Binding::BuiltIn(naga::BuiltIn::SampleMask)));
        self.module.entry_points.iter().any(|ep| {
            ep.function.arguments.iter().any(|a| mask(&a.binding))
                || ep.function.result.as_ref().is_some_and(|r| {
                    mask(&r.binding)
                        || matches!(&self.module.types[r.ty].inner, naga::TypeInner::Struct { members, .. } if members.iter().any(|m| mask(&m.binding)))
                })
        })
    }
}

impl Translation {
    pub fn stage(&self, stage: Stage) -> Option<&StageOutput> {
        self.stages.iter().find(|s| s.stage == stage)
    }
}

/// Translation failed; `diagnostics` holds every error (and the warnings found on the way).
#[derive(Debug, Default)]
pub struct Failed {
    pub diagnostics: Vec<Diagnostic>,
    /// The GLSL handed to naga for each stage that got that far, when naga refused it (for
    /// `translate --emit-glsl`, and for reporting the bug such an error is).
    pub naga_glsl: Vec<(Stage, String)>,
}

/// Stages whose statements, nesting or `else if` chains exceed these are handed to naga on a
/// thread with a large stack: naga's parser, validator and writer recurse once per nested
/// expression or statement. Ordinary shaders stay on the caller's thread.
const SMALL_STATEMENT: usize = 400;
const SMALL_NESTING: usize = 24;
const BIG_STACK_BYTES: usize = 1 << 30;

/// What a translation adds to the user's program.
#[derive(Clone, Debug, Default)]
pub struct Options {
    /// Add a fragment output (at the location after the program's last) that records whether
    /// the colour outputs held a NaN or an infinity before being written; see
    /// [`Reflection::nonfinite_output`] and [`Translation::suspects`].
    pub check_nonfinite: bool,
    /// The function each subroutine uniform calls, by names (`shadeModel` → `phongModel`);
    /// one not named here calls the first function of its type, with a warning.
    pub subroutines: Vec<(String, String)>,
}

/// Translates a program: `stages` names each stage's file in `files` (at most one per stage).
pub fn translate(files: &[SourceFile], stages: &[(Stage, FileId)]) -> Result<Translation, Failed> {
    translate_with(files, stages, Options::default())
}

/// [`translate`] with [`Options`].
pub fn translate_with(files: &[SourceFile], stages: &[(Stage, FileId)], options: Options) -> Result<Translation, Failed> {
    translate_here(files, stages, options).map_err(|f| Failed { diagnostics: capped(f.diagnostics), naga_glsl: f.naga_glsl })
}

/// Most errors (and, separately, warnings) a failed translation reports; a file of a million
/// stray characters gives the first ones and a count of the rest.
pub const MAX_ERRORS: usize = 100;

fn capped(diags: Vec<Diagnostic>) -> Vec<Diagnostic> {
    let errors = diags.iter().filter(|d| d.is_error()).count();
    let warnings = diags.len() - errors;
    if errors <= MAX_ERRORS && warnings <= MAX_ERRORS {
        return diags;
    }
    let (mut kept_errors, mut kept_warnings) = (0, 0);
    let mut out: Vec<Diagnostic> = diags
        .into_iter()
        .filter(|d| {
            let kept = if d.is_error() { &mut kept_errors } else { &mut kept_warnings };
            *kept += 1;
            *kept <= MAX_ERRORS
        })
        .collect();
    let left = errors.saturating_sub(MAX_ERRORS) + warnings.saturating_sub(MAX_ERRORS);
    out.push(
        Diagnostic::error(format!("too many diagnostics: {left} more not shown"))
            .note(format!("only the first {MAX_ERRORS} errors and {MAX_ERRORS} warnings are reported")),
    );
    out
}

fn translate_here(files: &[SourceFile], stages: &[(Stage, FileId)], options: Options) -> Result<Translation, Failed> {
    let t0 = Instant::now();
    let mut diags = Vec::new();
    let mut timings = Timings::default();
    for (k, (st, f)) in stages.iter().enumerate() {
        if *f >= files.len() {
            return Err(Failed { diagnostics: vec![Diagnostic::error(format!("internal error: no file {f} for the {st} stage"))], ..Failed::default() });
        }
        if let Some((_, g)) = stages[..k].iter().find(|(s2, _)| s2 == st) {
            let d = Diagnostic::error(format!("two {st} shaders given: {} and {}", files[*g].name, files[*f].name))
                .note("a program has at most one vertex and one fragment shader");
            return Err(Failed { diagnostics: vec![d], ..Failed::default() });
        }
        if files[*f].text.len() > MAX_SOURCE_BYTES {
            let d = Diagnostic::error(format!("{} is larger than {} MiB", files[*f].name, MAX_SOURCE_BYTES >> 20));
            return Err(Failed { diagnostics: vec![d], ..Failed::default() });
        }
    }
    let mut order: Vec<(Stage, FileId)> = stages.to_vec();
    order.sort_by_key(|s| s.0);
    // Texts of the tokens the preprocessor makes (`__LINE__`, `a ## b`); most programs have none.
    let arena = bumpalo::Bump::new();
    let srcs: Vec<StageSrc<'_>> = order.iter().map(|(st, f)| analyze::analyze(&files[*f], &arena, *f, *st, &options.subroutines, &mut diags)).collect();
    // A chosen subroutine for a uniform no stage declares is a mistake in the choice.
    for (uniform, _) in &options.subroutines {
        if !srcs.iter().any(|s| s.parsed.subroutines.uniforms.iter().any(|u| u.name == uniform.as_str())) {
            diags.push(Diagnostic::error(format!("a function is chosen for subroutine uniform `{uniform}`, which the program does not declare")));
        }
    }
    for s in &srcs {
        limits::check_globals(&s.parsed.items, &s.parsed.structs, s.file, &mut diags);
        let bodies = s.parsed.items.iter().filter_map(|i| match i {
            parse::Item::Function { body: Some(b), .. } => Some(b.clone()),
            _ => None,
        });
        limits::check_body_brackets(&s.toks, bodies, &s.parsed.consts, &s.parsed.structs, s.file, &mut diags);
        for item in &s.parsed.items {
            if let parse::Item::Block { quals, name, members, .. } = item
                && quals.storage() == Some(parse::Storage::Uniform)
            {
                let members: Vec<(&str, &GlType, Span)> = members.iter().map(|m| (m.name.as_str(), &m.ty, m.span)).collect();
                limits::check_uniform_block(&format!("the members of uniform block `{name}`"), &members, &s.parsed.structs, s.file, &mut diags);
            }
        }
    }
    for s in &srcs {
        if !s.has_main() && !diags.iter().any(|d| d.is_error() && d.labels.iter().any(|l| l.file == s.file)) {
            let end = files[s.file].text.len() as u32;
            diags.push(Diagnostic::error(format!("the {} has no `main` function", stage_word(s.stage))).at(
                s.file,
                Span::new(end, end),
                "expected `void main() { ... }`",
            ));
        }
    }
    if diags.iter().any(Diagnostic::is_error) {
        return Err(Failed { diagnostics: diags, ..Failed::default() });
    }
    let mut plan = link::link(&srcs, &mut diags);
    if diags.iter().any(Diagnostic::is_error) {
        return Err(Failed { diagnostics: diags, ..Failed::default() });
    }
    if options.check_nonfinite && srcs.iter().any(|s| s.stage == Stage::Fragment) {
        let floats = plan.outputs.iter().any(|o| output_components(&o.ty).is_some());
        if floats {
            let next = plan.outputs.iter().map(|o| o.location + output_slots(&o.ty)).max().unwrap_or(0);
            plan.nonfinite = Some(next);
            plan.outputs.push(link::POutput {
                name: conventions::NONFINITE_OUTPUT.into(),
                ty: GlType::Vector(Scalar::Float, 4),
                location: next,
                builtin: true,
            });
        }
    }
    for s in &srcs {
        let members: Vec<(&str, &GlType, Span)> = plan.stage_uniforms(s.stage).filter_map(|u| Some((u.name.as_str(), &u.ty, u.decl(s.stage)?.span))).collect();
        let what = match s.stage {
            Stage::Vertex => "the uniforms of the vertex shader",
            Stage::Fragment => "the uniforms of the fragment shader",
        };
        limits::check_uniform_block(what, &members, &s.parsed.structs, s.file, &mut diags);
    }
    if diags.iter().any(Diagnostic::is_error) {
        return Err(Failed { diagnostics: diags, ..Failed::default() });
    }
    if options.check_nonfinite {
        // After every binding the link gave (uniform blocks, then textures and samplers).
        let last = plan.blocks.iter().map(|b| b.binding).chain(plan.samplers.iter().map(|s| s.sampler_binding)).max();
        plan.site_binding = Some(last.map_or(FIRST_BLOCK_BINDING, |b| b + 1));
    }
    let mut outs: Vec<emit::Out> = Vec::with_capacity(srcs.len());
    for s in &srcs {
        plan.site_base = outs.iter().map(|o| o.sites.len() as u32).sum();
        outs.push(rewrite::emit(s, &plan, &mut diags));
    }
    let site_count: usize = outs.iter().map(|o| o.sites.len()).sum();
    if site_count >= MAX_SITES {
        diags.push(Diagnostic::warning(format!("the NaN/infinity check records the first {MAX_SITES} sites of the program; the others run unchecked")));
    }
    if diags.iter().any(Diagnostic::is_error) {
        return Err(Failed { diagnostics: diags, ..Failed::default() });
    }
    // The std140 layouts come from the GL types alone: the reflection is built from them here,
    // and the std140 pass gives naga's module the same layouts.
    let fixes: Vec<Vec<ir::BlockFix<'_>>> = srcs.iter().map(|s| block_fixes(s, &plan)).collect();
    let layouts: Vec<(Stage, Vec<ir::BlockLayout>)> = srcs.iter().zip(&fixes).map(|(s, f)| (s.stage, ir::block_layouts(f))).collect();
    let version = srcs.iter().map(|s| s.version.number).max().unwrap_or(110);
    let mut reflection = build_reflection(&srcs, &plan, &layouts, version);
    if let Some(binding) = plan.site_binding.filter(|_| site_count > 0) {
        reflection.site_trace = Some(site_trace(&srcs, &outs, files, binding));
    }
    timings.rewrite = t0.elapsed();

    let big = srcs.iter().any(|s| s.parsed.complexity.max_statement > SMALL_STATEMENT || s.parsed.complexity.max_nesting > SMALL_NESTING);
    let (stage_outs, failed) = if big {
        let run = || naga_half(&srcs, &outs, &plan, &fixes, &layouts, files, &mut diags, &mut timings);
        std::thread::scope(|scope| match std::thread::Builder::new().name("glsl-run-naga".into()).stack_size(BIG_STACK_BYTES).spawn_scoped(scope, run) {
            Ok(h) => h.join().map_err(|_| "the naga thread panicked".to_string()),
            Err(e) => Err(format!("cannot start a thread for naga: {e}")),
        })
        .map_err(|m| Failed { diagnostics: vec![Diagnostic::error(format!("internal error: {m}"))], ..Failed::default() })?
    } else {
        naga_half(&srcs, &outs, &plan, &fixes, &layouts, files, &mut diags, &mut timings)
    };
    if failed {
        let naga_glsl = srcs.iter().zip(outs).map(|(s, o)| (s.stage, o.text)).collect();
        return Err(Failed { diagnostics: diags, naga_glsl });
    }
    let mut stage_outs = stage_outs;
    for (so, out) in stage_outs.iter_mut().zip(outs) {
        so.naga_glsl = out.text;
    }
    let suspects = if options.check_nonfinite { suspects(&srcs) } else { Vec::new() };
    Ok(Translation { stages: stage_outs, reflection, warnings: diags, timings, suspects })
}

/// The sites the program records (`nonfinite.rs`), for the reflection: where each is in the
/// user's files, and whether its value can reach an output.
fn site_trace(srcs: &[StageSrc<'_>], outs: &[emit::Out], files: &[SourceFile], binding: u32) -> SiteTrace {
    let mut sites = Vec::new();
    let mut stages = Vec::new();
    for (s, out) in srcs.iter().zip(outs) {
        if !out.sites.is_empty() {
            stages.push(s.stage);
        }
        let reaching = crate::analyze::live::reaching_sites(s, &out.sites.iter().map(|f| f.expr).collect::<Vec<_>>());
        for (k, site) in out.sites.iter().enumerate() {
            let file = &files[s.file];
            let ast = &s.parsed.ast;
            let span = ast.expr(site.expr).span;
            // An operator's site is at the operator (`a / b / c` has two), a call's at its name.
            let at = match ast.expr(site.expr).kind {
                crate::ast::ExprKind::Binary(_, l, _) | crate::ast::ExprKind::Assign { lhs: l, .. } => {
                    s.toks.get(ast.expr(l).toks.1 as usize).map_or(span.start, |t| t.span.start)
                }
                _ => span.start,
            };
            let (line, column) = file.line_col(at);
            sites.push(TracedSite {
                id: sites.len() as u32,
                stage: s.stage,
                file: file.name.clone(),
                line: line as u32,
                column: column as u32,
                what: site.kind.what().to_string(),
                text: without_outer_parentheses(&file.text.get(span.range()).unwrap_or("").split_whitespace().collect::<Vec<_>>().join(" ")).to_string(),
                why: site.kind.why().to_string(),
                reaches_output: reaching.get(k).copied().unwrap_or(true),
            });
        }
    }
    SiteTrace { group: 0, binding, stages, header_words: SITE_HEADER_WORDS, sites }
}

/// `(a / b)` as `a / b` (an expression's span holds the parentheses around it), once or more.
fn without_outer_parentheses(text: &str) -> &str {
    let mut t = text.trim();
    while let Some(inner) = t.strip_prefix('(').and_then(|x| x.strip_suffix(')')) {
        // The first `(` must close at the last `)`: `(a) / (b)` keeps its parentheses.
        let mut depth = 0i32;
        let closes_at_end = inner.chars().all(|c| {
            depth += match c {
                '(' => 1,
                ')' => -1,
                _ => 0,
            };
            depth >= 0
        });
        if !closes_at_end || depth != 0 {
            break;
        }
        t = inner.trim();
    }
    t
}

type NagaHalf = (Vec<StageOutput>, bool);

/// naga's part of a translation: parse, the std140 pass, validate, write WGSL.
#[allow(clippy::too_many_arguments)]
fn naga_half(
    srcs: &[StageSrc<'_>],
    outs: &[emit::Out],
    plan: &link::Plan,
    fixes: &[Vec<ir::BlockFix<'_>>],
    layouts: &[(Stage, Vec<ir::BlockLayout>)],
    files: &[SourceFile],
    diags: &mut Vec<Diagnostic>,
    timings: &mut Timings,
) -> NagaHalf {
    let mut stage_outs = Vec::with_capacity(srcs.len());
    let mut failed = false;
    for (((s, out), fixes), (_, lay)) in srcs.iter().zip(outs).zip(fixes).zip(layouts) {
        let t = Instant::now();
        // The frontend is dropped inside the timing: tearing down its tables is part of naga's parse.
        // naga can panic on text it should refuse or take (a bug of its own): that is an
        // internal error of this stage, never a crash of the caller.
        let parsed = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            naga::front::glsl::Frontend::default().parse(&naga::front::glsl::Options::from(s.stage.naga()), &out.text)
        }));
        timings.naga_parse += t.elapsed();
        let Ok(parsed) = parsed else {
            diags.push(naga_panicked(s, out, "GLSL front end"));
            failed = true;
            continue;
        };
        let mut module = match parsed {
            Ok(m) => m,
            Err(errs) => {
                for e in errs.errors {
                    let found = e
                        .meta
                        .to_range()
                        .and_then(|r| out.original(r.start as u32, r.end as u32))
                        .map(|sp| files[s.file].text.get(sp.range()).unwrap_or("").to_string());
                    diags.push(map_error(parse_message(&e.kind, found.as_deref()), e.meta, &[], s.file, out));
                }
                failed = true;
                continue;
            }
        };
        if let Some((function, bytes, span)) = limits::oversized_locals(&module) {
            diags.push(map_error(limits::oversized_message(&function, bytes), span, &[], s.file, out));
            failed = true;
            continue;
        }
        let t = Instant::now();
        match ir::fix_uniform_blocks(&mut module, fixes, lay).and_then(|()| ir::atomic_site_words(&mut module)) {
            Ok(()) => {}
            Err(msg) => {
                let span = plan.stage_uniforms(s.stage).next().and_then(|u| u.decl(s.stage)).map_or(Span::default(), |d| d.span);
                let d = Diagnostic::error(format!("internal error in glsl-run's uniform layout: {msg}"))
                    .at(s.file, span, "while laying out this stage's uniforms")
                    .note("please report this with the shader");
                diags.push(d);
                failed = true;
                continue;
            }
        };
        if let Err(msg) = ir::make_gathers(&mut module, &out.gathers) {
            let d = Diagnostic::error(format!("internal error in glsl-run's texture gathers: {msg}"))
                .at(s.file, out.main_span.unwrap_or_default(), "in this stage")
                .note("please report this with the shader");
            diags.push(d);
            failed = true;
            continue;
        }
        if s.stage == Stage::Fragment {
            ir::sample_mask_builtins(&mut module);
        } else {
            ir::vertex_base_level(&mut module);
        }
        ir::natural_layouts(&mut module);
        timings.fixup += t.elapsed();
        let t = Instant::now();
        // What the renderer checks the adapter for (`glsl-run-gpu`: doubles, cube-map arrays).
        let caps = naga::valid::Capabilities::MULTISAMPLED_SHADING
            | naga::valid::Capabilities::PRIMITIVE_INDEX
            | naga::valid::Capabilities::FLOAT64
            | naga::valid::Capabilities::CUBE_ARRAY_TEXTURES;
        let validated = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            naga::valid::Validator::new(naga::valid::ValidationFlags::all(), caps).validate(&module).map_err(Box::new)
        }));
        let Ok(validated) = validated else {
            timings.naga_validate += t.elapsed();
            diags.push(naga_panicked(s, out, "validator"));
            failed = true;
            continue;
        };
        let info = match validated {
            Ok(i) => i,
            Err(e) => {
                timings.naga_validate += t.elapsed();
                diags.push(validation_diagnostic(&e, s.file, out));
                failed = true;
                continue;
            }
        };
        timings.naga_validate += t.elapsed();
        let t = Instant::now();
        // OpenGL has no uniformity rule for implicit derivatives (texture(), dFdx) in
        // non-uniform control flow, and course shaders sample inside `if`s; WGSL's default makes
        // that an error in Tint. naga's writer does not write module diagnostics, so the
        // directive is put first. (`write_string` is naga's own entry point, so the writer is
        // naga's code as naga's crate compiles it.)
        let written =
            std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| naga::back::wgsl::write_string(&module, &info, naga::back::wgsl::WriterFlags::empty())));
        timings.naga_write += t.elapsed();
        let Ok(written) = written else {
            diags.push(naga_panicked(s, out, "WGSL writer"));
            failed = true;
            continue;
        };
        let wgsl = match written {
            Ok(mut w) if s.stage == Stage::Fragment => {
                // In place: the writer's string usually has the room, so this is one move of the
                // text and no second buffer.
                w.insert_str(0, FRAGMENT_PRELUDE);
                w
            }
            Ok(w) => w,
            Err(e) => {
                diags.push(Diagnostic::error(format!("naga could not write WGSL for the {}: {e}", stage_word(s.stage))).at(
                    s.file,
                    Span::default(),
                    "in this shader",
                ));
                failed = true;
                continue;
            }
        };
        stage_outs.push(StageOutput { stage: s.stage, file: s.file, wgsl, module, info, naga_glsl: String::new() });
    }
    (stage_outs, failed)
}

/// The error for a panic inside naga's `part` on a stage.
fn naga_panicked(s: &StageSrc<'_>, out: &emit::Out, part: &str) -> Diagnostic {
    Diagnostic::error(format!("internal error: naga's {part} failed on the {}", stage_word(s.stage)))
        .at(s.file, out.main_span.unwrap_or_default(), "in this shader")
        .note("naga stopped on a bug of its own; please report this with the shader")
}

fn stage_word(s: Stage) -> &'static str {
    match s {
        Stage::Vertex => "vertex shader",
        Stage::Fragment => "fragment shader",
    }
}

/// Whether WGSL a translation wrote reads back and validates as wgpu reads it (naga's WGSL
/// front end, every capability): naga's writer can write what its reader refuses (tests only).
#[cfg(test)]
pub(crate) fn wgsl_reads_back(wgsl: &str) -> Result<(), String> {
    let module = naga::front::wgsl::parse_str(wgsl).map_err(|e| e.message().to_string())?;
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::all())
        .validate(&module)
        .map(|_| ())
        .map_err(|e| e.as_inner().to_string())
}

#[cfg(test)]
mod phase_timings {
    //! `cargo test --release -p glsl-run-front phase_timings -- --ignored --nocapture`: where the
    //! front end's own time goes, per phase, for one lecture program.
    use super::*;
    use crate::{lex, pp};

    fn time<T>(n: u32, mut f: impl FnMut() -> T) -> f64 {
        let t = Instant::now();
        for _ in 0..n {
            std::hint::black_box(f());
        }
        t.elapsed().as_secs_f64() * 1e6 / f64::from(n)
    }

    #[test]
    #[ignore]
    fn phase_timings() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../shaders-glsl/lecture/");
        for stem in ["multi-light", "blinn-phong"] {
            let files: Vec<SourceFile> = ["vert", "frag"]
                .iter()
                .map(|e| SourceFile::new(format!("{stem}.{e}"), std::fs::read_to_string(format!("{dir}{stem}.{e}")).unwrap_or_default()))
                .collect();
            let n = 2000;
            let mut d = Vec::new();
            let arena = bumpalo::Bump::new();
            let lex = time(n, || lex::lex(&files[1].text, 1, &mut d));
            let pp = time(n, || pp::preprocess(&files[1], &arena, 1, &mut d));
            let pre = pp::preprocess(&files[1], &arena, 1, &mut d);
            let parse = time(n, || parse::parse(&pre.toks, 1, crate::types::Lang::new(pre.version.number, &pre.extensions), true, &mut d));
            let analyze = time(n, || analyze::analyze(&files[1], &arena, 1, Stage::Fragment, &[], &mut d));
            let srcs =
                vec![analyze::analyze(&files[0], &arena, 0, Stage::Vertex, &[], &mut d), analyze::analyze(&files[1], &arena, 1, Stage::Fragment, &[], &mut d)];
            let link = time(n, || link::link(&srcs, &mut d));
            let plan = link::link(&srcs, &mut d);
            let emit = time(n, || rewrite::emit(&srcs[1], &plan, &mut d));
            let out = rewrite::emit(&srcs[1], &plan, &mut d);
            let naga_parse =
                time(n, || naga::front::glsl::Frontend::default().parse(&naga::front::glsl::Options::from(naga::ShaderStage::Fragment), &out.text));
            let module =
                naga::front::glsl::Frontend::default().parse(&naga::front::glsl::Options::from(naga::ShaderStage::Fragment), &out.text).expect("parse");
            let fixes = block_fixes(&srcs[1], &plan);
            let lay_fs = ir::block_layouts(&fixes);
            let ir = time(n, || {
                let mut m = module.clone();
                ir::fix_uniform_blocks(&mut m, &fixes, &lay_fs)
            });
            let clone = time(n, || module.clone());
            let lay_vs = ir::block_layouts(&block_fixes(&srcs[0], &plan));
            let layouts = vec![(Stage::Vertex, lay_vs), (Stage::Fragment, lay_fs.clone())];
            let refl = time(n, || build_reflection(&srcs, &plan, &layouts, 330));
            println!("reflection {refl:.1} µs");
            let whole = time(n, || translate(&files, &[(Stage::Vertex, 0), (Stage::Fragment, 1)]));
            let t = translate(&files, &[(Stage::Vertex, 0), (Stage::Fragment, 1)]).expect("translate");
            println!(
                "{stem} (fragment): lex {lex:.1} pp {pp:.1} parse {parse:.1} analyze {analyze:.1} | link(both) {link:.1} emit {emit:.1} | naga parse {naga_parse:.1} ir {:.1} | whole(both) {whole:.1} µs; {:?}",
                ir - clone,
                t.timings
            );
        }
    }
}
