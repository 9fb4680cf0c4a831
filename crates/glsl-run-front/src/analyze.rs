//! One stage, preprocessed and parsed, with what its function bodies use: the input of linking
//! and of writing the stage for naga.
//!
//! [`analyze`] runs the preprocessor and the parser and scans the bodies: which identifiers and
//! `gl_*` built-ins they name, how far they index `gl_TexCoord` and `gl_FragData`, which user
//! functions take samplers, which uniforms hold samplers or bools (their reads are written
//! differently), and the errors a body can show at this level.

pub(crate) mod builtins;
pub(crate) mod check;
mod fold;
pub(crate) mod live;
pub(crate) mod ops;

use crate::diag::{Diagnostic, FileId};
use crate::legacy;
use crate::lex::Kind;
use crate::parse::{self, Item, Parsed, Storage};
use crate::pp::{self, Profile, Tok, Version};
use crate::source::{SourceFile, Span, Stage};
use crate::types::{GlType, Name, Scalar};
use rustc_hash::{FxHashMap as HashMap, FxHashSet as HashSet};
use std::collections::BTreeMap;
use std::ops::Range;

/// One stage after preprocessing and parsing.
pub(crate) struct StageSrc<'a> {
    pub stage: Stage,
    pub file: FileId,
    /// The user's text (runs of tokens written as they are are copied from it).
    pub text: &'a str,
    pub version: Version,
    /// The extensions the stage enables.
    pub extensions: Vec<&'static str>,
    pub toks: Vec<Tok<'a>>,
    pub parsed: Parsed,
    /// Identifiers that occur in function bodies: what GL would call active, to a first
    /// approximation.
    pub used: HashSet<&'a str>,
    /// `gl_*` names used in function bodies, with their first use.
    pub builtins_used: BTreeMap<&'a str, Span>,
    /// Elements of `gl_TexCoord` / `gl_FragData` / `gl_ClipDistance` the stage indexes (8 for
    /// a dynamic index).
    pub tex_coord_len: u32,
    pub frag_data_len: u32,
    pub clip_distance_len: u32,
    /// For each user function that takes a sampler, which parameters are samplers.
    pub fn_samplers: HashMap<Name, Vec<bool>>,
    /// Uniforms (by name) whose type holds samplers, with that type.
    pub sampler_roots: HashMap<Name, GlType>,
    /// Uniforms (by name) whose type holds `bool`s (and no samplers), with that type, unless a
    /// declaration in a function body or a parameter may hide the name: reads of their bools are
    /// written as `bool(...)` (see `Emitter::bool_read`).
    pub bool_roots: HashMap<Name, GlType>,
    /// Lengths and first bytes (mod 64) of the `bool_roots` names: most identifiers are not one,
    /// and this says so without hashing them.
    pub bool_filter: (u64, u64),
    /// Names, types and references of every expression (see `check.rs`).
    pub checked: check::Checked<'a>,
    /// `#pragma STDGL invariant(all)`: every output is invariant (GLSL 1.20 section 4.6.1).
    pub invariant_all: bool,
    /// `gl_FragCoord` redeclared `layout(origin_upper_left)` / `layout(pixel_center_integer)`
    /// (GLSL 1.50 section 4.3.8.1): which of the two.
    pub frag_coord: FragCoord,
    /// The version with the extensions that change the rules (asked per identifier written).
    lang: crate::types::Lang,
}

impl StageSrc<'_> {
    pub fn is_used(&self, name: &str) -> bool {
        self.used.contains(name)
    }

    /// False when `name` cannot be one of `bool_roots` (see `bool_filter`).
    pub fn maybe_bool_root(&self, name: &str) -> bool {
        let (lens, firsts) = self.bool_filter;
        name.as_bytes().first().is_some_and(|&b| (lens >> name.len().min(63)) & 1 == 1 && (firsts >> (b & 63)) & 1 == 1)
    }

    /// The stage's language: its version with the extensions that change the rules.
    pub fn lang(&self) -> crate::types::Lang {
        self.lang
    }

    pub fn compat(&self) -> bool {
        has_compatibility(&self.version)
    }

    pub fn has_main(&self) -> bool {
        self.parsed.items.iter().any(|i| matches!(i, Item::Function { name, body: Some(_), .. } if name == "main"))
    }
}

/// Whether a `#version` line gives the compatibility profile's built-ins (1.30 and older, or
/// `compatibility` from 1.50).
fn has_compatibility(v: &Version) -> bool {
    v.number <= 130 || v.profile == Profile::Compatibility && v.number >= 150
}

/// Preprocesses, parses and scans one stage.
pub(crate) fn analyze<'a>(
    src: &'a SourceFile,
    arena: &'a bumpalo::Bump,
    file: FileId,
    stage: Stage,
    subroutines: &[(String, String)],
    diags: &mut Vec<Diagnostic>,
) -> StageSrc<'a> {
    let before = diags.iter().filter(|d| d.is_error()).count();
    let pre = pp::preprocess(src, arena, file, diags);
    // After a preprocessor error the token stream is incomplete: parsing it would only add
    // errors that are consequences of the first.
    let pp_failed = diags.iter().filter(|d| d.is_error()).count() > before;
    reserved_words(&pre, file, diags);
    let lang = crate::types::Lang::new(pre.version.number, &pre.extensions);
    let compat = has_compatibility(&pre.version);
    let parsed = if pp_failed { parse::parse(&[], file, lang, compat, diags) } else { parse::parse(&pre.toks, file, lang, compat, diags) };
    let mut s = StageSrc {
        stage,
        file,
        text: &src.text,
        version: pre.version,
        extensions: pre.extensions,
        toks: pre.toks,
        parsed,
        used: HashSet::default(),
        builtins_used: BTreeMap::new(),
        tex_coord_len: 0,
        frag_data_len: 0,
        clip_distance_len: 0,
        fn_samplers: HashMap::default(),
        sampler_roots: HashMap::default(),
        bool_roots: HashMap::default(),
        bool_filter: (0, 0),
        checked: check::Checked::default(),
        invariant_all: false,
        frag_coord: FragCoord::default(),
        lang,
    };
    // Type-checking a stage whose syntax is broken would only report consequences.
    let syntax_failed = diags.iter().filter(|d| d.is_error()).count() > before;
    if !syntax_failed {
        let compat = s.compat();
        let dialect = check::Dialect { stage, version: s.version.number, compat, extensions: &s.extensions, subroutines };
        s.checked = check::check(&s.toks, &s.parsed, &dialect, file, diags);
    }
    if !syntax_failed {
        qualifier_rules(&s, diags);
    }
    if !syntax_failed {
        redeclared_after_use(&s, diags);
        layout_rules(&s, diags);
    }
    // Most shaders have no #pragma: the lines are read only when one may be there.
    if src.text.contains("pragma") {
        pragma_rules(&mut s, diags);
    }
    scan(&mut s, diags);
    if s.stage == Stage::Fragment && s.builtins_used.contains_key("gl_FragCoord") {
        s.frag_coord = frag_coord_convention(&s.parsed.items);
    }
    s
}

/// Where `gl_FragCoord` puts the origin and the pixel centre (GLSL 1.50 section 4.3.8.1):
/// GL's default is the lower left corner and centres at half-integers.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct FragCoord {
    pub upper_left: bool,
    pub integer_centre: bool,
}

impl FragCoord {
    /// Not GL's default convention, which is the only one naga's `gl_FragCoord` has.
    pub fn is_lowered(self) -> bool {
        self.upper_left || self.integer_centre
    }
}

fn frag_coord_convention(items: &[Item]) -> FragCoord {
    let quals = items.iter().find_map(|i| match i {
        Item::Var { quals, decls, .. } if decls.iter().any(|d| d.name == "gl_FragCoord") => Some(quals),
        _ => None,
    });
    quals.map_or(FragCoord::default(), |q| FragCoord {
        upper_left: q.layout("origin_upper_left").is_some(),
        integer_centre: q.layout("pixel_center_integer").is_some(),
    })
}

/// A built-in redeclared after the shader used it: `invariant gl_Position;` ("before any use
/// of the variables being declared as invariant", GLSL 1.20 section 4.6.1) and
/// `layout(origin_upper_left) in vec4 gl_FragCoord;` (its first redeclaration "must appear
/// before any use of gl_FragCoord", GLSL 1.50 section 4.3.8.1).
fn redeclared_after_use(s: &StageSrc<'_>, diags: &mut Vec<Diagnostic>) {
    let toks = &s.toks;
    // Earlier redeclarations are not uses.
    let mut redeclarations: Vec<Range<usize>> = Vec::new();
    let used_before =
        |name: &str, k: usize, skip: &[Range<usize>]| toks[..k].iter().enumerate().any(|(i, t)| t.text == name && !skip.iter().any(|r| r.contains(&i)));
    for item in &s.parsed.items {
        match item {
            Item::Ignored | Item::Raw(_) => {}
            Item::Var { decls, range, .. } => {
                for d in decls.iter().filter(|d| d.name.starts_with("gl_")) {
                    if used_before(&d.name, range.start, &redeclarations) {
                        let d = Diagnostic::error(format!("`{}` is redeclared after its first use", d.name))
                            .at(s.file, d.span, "redeclared here")
                            .note("a built-in's redeclaration comes before any use of it (GLSL 1.50 section 4.3.8.1)");
                        diags.push(d);
                    }
                }
                if decls.iter().any(|d| d.name.starts_with("gl_")) {
                    redeclarations.push(range.clone());
                }
            }
            // `out gl_PerVertex { ... };` comes before any use of its members (GLSL 1.50
            // section 7.1).
            Item::Block { name, members, span, .. } if name == "gl_PerVertex" => {
                let start = toks.iter().position(|t| t.span.start >= span.start).unwrap_or(0);
                if let Some(m) = members.iter().find(|m| used_before(&m.name, start, &redeclarations)) {
                    let d = Diagnostic::error(format!("`gl_PerVertex` is redeclared after a use of its member `{}`", m.name))
                        .at(s.file, m.span, "redeclared here")
                        .note("a built-in block's redeclaration comes before any use of its members (GLSL 1.50 section 7.1)");
                    diags.push(d);
                }
            }
            _ => {}
        }
    }
    // `invariant NAME;` of a built-in (the parse keeps no item for it).
    if !s.text.contains("invariant") {
        return;
    }
    for (k, t) in toks.iter().enumerate() {
        if t.text == "invariant"
            && let (Some(n), Some(semi)) = (toks.get(k + 1), toks.get(k + 2))
            && n.is_ident()
            && semi.text == ";"
            && used_before(n.text, k, &redeclarations)
        {
            let d = Diagnostic::error(format!("`{}` is declared `invariant` after its first use", n.text))
                .at(s.file, n.span, "invariant here")
                .note("`invariant` comes before any use of the variable (GLSL 1.20 section 4.6.1)");
            diags.push(d);
        }
    }
}

/// The words of a `#pragma` line after `pragma`, joined (`STDGLinvariant(all)`,
/// `optimize(off)`), or `None` for another line.
fn pragma_words(line: &str) -> Option<String> {
    let rest = line.trim_start().strip_prefix('#').map(str::trim_start).and_then(|r| r.strip_prefix("pragma"))?;
    rest.starts_with(char::is_whitespace).then(|| rest.split_whitespace().collect::<String>())
}

/// `#pragma STDGL invariant(all)` makes a vertex shader's outputs invariant and is an error in
/// a fragment shader from GLSL 1.20 (section 4.6.1, as Mesa); `#pragma optimize` and `debug`
/// "can only be used outside function definitions" (GLSL 1.10 section 3.3).
fn pragma_rules(s: &mut StageSrc<'_>, diags: &mut Vec<Diagnostic>) {
    let bodies: Vec<(u32, u32)> = s
        .parsed
        .items
        .iter()
        .filter_map(|i| match i {
            Item::Function { body: Some(b), .. } => Some((s.toks.get(b.start)?.span.start, s.toks.get(b.end.checked_sub(1)?)?.span.end)),
            _ => None,
        })
        .collect();
    let mut offset = 0u32;
    for line in s.text.split_inclusive('\n') {
        let start = offset;
        offset += line.len() as u32;
        let Some(words) = pragma_words(line) else { continue };
        let span = Span::new(start, start + line.trim_end().len() as u32);
        if words == "STDGLinvariant(all)" {
            s.invariant_all = true;
            if s.stage == Stage::Fragment && s.version.number >= 120 {
                diags.push(Diagnostic::error("`#pragma STDGL invariant(all)` cannot be used in a fragment shader").at(s.file, span, "in a fragment shader"));
            }
        } else if (words.starts_with("optimize(") || words.starts_with("debug(")) && bodies.iter().any(|&(a, b)| a <= start && start < b) {
            let which = if words.starts_with("optimize") { "optimize" } else { "debug" };
            diags.push(Diagnostic::error(format!("`#pragma {which}` can only be used outside function definitions")).at(s.file, span, "inside a function"));
        }
    }
}

/// Words GLSL reserves for future use (`lex::reserved_word`) may not appear in a shader: as
/// Mesa's lexer does, the first use of each is an error.
fn reserved_words(pre: &pp::Preprocessed<'_>, file: FileId, diags: &mut Vec<Diagnostic>) {
    let mut seen: smallvec::SmallVec<[&str; 4]> = smallvec::SmallVec::new();
    let precise_qualifier = pre.version.number >= 400 || pre.extensions.contains(&"GL_ARB_gpu_shader5");
    for (k, t) in pre.toks.iter().enumerate().filter(|(_, t)| t.is_ident()) {
        // `precise` before a type or qualifier is the qualifier (GLSL 4.00 section 4.9), a name
        // in earlier versions.
        if t.text == "precise"
            && !precise_qualifier
            && pre.toks.get(k + 1).is_some_and(|n| {
                n.is_ident()
                    && (crate::types::GlType::from_keyword(n.text).is_some()
                        || matches!(
                            n.text,
                            "in" | "out" | "uniform" | "const" | "flat" | "smooth" | "noperspective" | "centroid" | "invariant" | "highp" | "mediump" | "lowp"
                        ))
            })
        {
            let d = Diagnostic::error("the `precise` qualifier needs GLSL 4.00 or GL_ARB_gpu_shader5")
                .at(file, t.span, "precise")
                .note(format!("in GLSL {} `precise` is a name", pre.version.number));
            diags.push(d);
        }
        if crate::lex::reserved_word(t.text, pre.version.number, &pre.extensions) && !seen.contains(&t.text) {
            seen.push(t.text);
            let d = Diagnostic::error(format!("illegal use of reserved word `{}`", t.text))
                .at(file, t.span, "reserved")
                .note(format!("GLSL {} reserves `{}` for future use: choose another name", pre.version.number, t.text));
            diags.push(d);
        }
    }
}

/// Where GLSL allows each qualifier on a global (GLSL 4.10 sections 4.3.4, 4.5 and 4.6, as Mesa
/// checks them): `invariant` only on what passes between stages, interpolation and `centroid`
/// or `sample` only on a vertex shader's outputs and a fragment shader's inputs, and, in GLSL
/// 1.10, vertex inputs of float types only (Mesa takes integer ones from 1.20).
fn qualifier_rules(s: &StageSrc<'_>, diags: &mut Vec<Diagnostic>) {
    for item in &s.parsed.items {
        let Item::Var { quals, decls, .. } = item else { continue };
        let storage = quals.storage();
        let between_stages = match s.stage {
            Stage::Vertex => matches!(storage, Some(Storage::Out | Storage::Varying)),
            Stage::Fragment => matches!(storage, Some(Storage::In | Storage::Varying)),
        };
        let at = quals.span.unwrap_or_else(|| decls.first().map_or(Span::default(), |d| d.span));
        let name = decls.first().map_or("", |d| d.name.as_str());
        if let (Some((Storage::Attribute, span)), Stage::Fragment) = (quals.storage, s.stage) {
            let d = Diagnostic::error(format!("`attribute` variables may only be declared in the vertex shader (`{name}`)"))
                .at(s.file, span, "attribute in a fragment shader")
                .note("a fragment shader reads what the vertex shader passes it: declare `varying` (or `in` from GLSL 1.30) here, `attribute` in the vertex shader");
            diags.push(d);
            continue;
        }
        if let (Some((interp, span)), Some(Storage::Varying)) = (quals.interp, storage) {
            let d = Diagnostic::error(format!("`{}` cannot qualify a `varying`: declare it `in` or `out` (GLSL 1.30)", interp.word())).at(
                s.file,
                span,
                "interpolation qualifier",
            );
            diags.push(d);
        }
        // Inputs and outputs take no initializer (GLSL 1.30 section 4.3.4/4.3.6).
        if matches!(storage, Some(Storage::In | Storage::Out | Storage::Varying | Storage::Attribute))
            && let Some(d) = decls.iter().find(|d| d.init.is_some())
        {
            let what =
                if matches!(storage, Some(Storage::Out)) || (storage == Some(Storage::Varying) && s.stage == Stage::Vertex) { "an output" } else { "an input" };
            diags.push(Diagnostic::error(format!("`{}` is {what} of the stage, which cannot have an initializer", d.name)).at(s.file, d.span, "initializer"));
        }
        let mut refuse = |message: String, label: &str| diags.push(Diagnostic::error(message).at(s.file, at, label));
        if quals.invariant && !between_stages {
            refuse(format!("`{name}` cannot be `invariant`: only what passes between shader stages can"), "invariant");
        }
        let vertex_input = s.stage == Stage::Vertex && matches!(storage, Some(Storage::In | Storage::Attribute));
        if let Some((interp, _)) = quals.interp
            && !between_stages
        {
            let word = interp.word();
            let what = if vertex_input { "a vertex shader input" } else { "this variable" };
            refuse(format!("the interpolation qualifier `{word}` cannot be applied to {what} (`{name}`)"), "interpolation qualifier");
        }
        if (quals.centroid || quals.sample) && !between_stages {
            let word = if quals.centroid { "centroid" } else { "sample" };
            refuse(format!("`{word}` may only qualify what passes between shader stages (`{name}`)"), word);
        }
        // Block layouts qualify blocks (and `layout(std140) uniform;` sets the default), not
        // variables (GLSL 1.40 section 4.3.7).
        if let Some(l) = quals.layout.iter().find(|l| matches!(l.name.as_str(), "std140" | "std430" | "packed" | "shared"))
            && !decls.is_empty()
        {
            let d = Diagnostic::error(format!("the block layout `{}` qualifies uniform blocks, not variables (`{name}`)", l.name)).at(
                s.file,
                l.span,
                "block layout",
            );
            diags.push(d);
        }
        if vertex_input && s.version.number < 120 {
            for d in decls {
                if matches!(d.ty.scalar(), Some(Scalar::Int | Scalar::Uint)) {
                    let msg = format!("vertex shader input `{}` cannot have type {} in GLSL 1.10", d.name, d.ty);
                    diags.push(Diagnostic::error(msg).at(s.file, d.span, "attributes are floats in GLSL 1.10"));
                }
            }
        }
    }
}

/// Where each layout qualifier may stand and what it takes (GLSL 1.40 to 4.10 section 4.3.8,
/// as Mesa checks them): the names GLSL has, a value for `location`/`index`/`binding` and none
/// for the others, an integer literal as the value (constant expressions are GLSL 4.40's), each
/// name once and one `layout(...)` per declaration (more need GLSL 4.20), the block layouts
/// and matrix layouts on uniform blocks and default `uniform` declarations only, `binding` on
/// uniform blocks and samplers only, the coordinate conventions on `gl_FragCoord` only, and
/// locations and bindings within GL's limits.
fn layout_rules(s: &StageSrc<'_>, diags: &mut Vec<Diagnostic>) {
    let v = s.version.number;
    let has = |e: &str| s.extensions.contains(&e);
    let pack420 = v >= 420 || has("GL_ARB_shading_language_420pack");
    let mut errors: Vec<(Span, String, String)> = Vec::new();
    let limit = |name: &str| crate::consteval::gl_constant(name).map_or(16, |c| c.0);
    // (qualifiers, what is declared: `None` for a default declaration, the block flag, the
    // declared names and types)
    type Declared<'s> = Option<(bool, Vec<(&'s str, &'s GlType, Span)>)>;
    let mut decls: Vec<(&parse::Quals, Declared<'_>)> = s.parsed.defaults.iter().map(|q| (q, None)).collect();
    for item in &s.parsed.items {
        match item {
            // Only declarations with a `layout(...)` are checked here.
            Item::Var { quals, .. } | Item::Block { quals, .. } if quals.layout.is_empty() => {}
            Item::Var { quals, decls: ds, .. } => decls.push((quals, Some((false, ds.iter().map(|d| (d.name.as_str(), &d.ty, d.span)).collect())))),
            Item::Block { quals, name, name_span, instance, .. } => {
                let ty = instance.as_ref().map(|i| &i.ty);
                decls.push((quals, Some((true, vec![(name.as_str(), ty.unwrap_or(&GlType::Void), *name_span)]))));
            }
            _ => {}
        }
    }
    for (quals, what) in decls {
        if quals.layout.is_empty() {
            continue;
        }
        let storage = quals.storage();
        if quals.layout_groups > 1 && !pack420 {
            let span = quals.layout.get(1).map_or(Span::default(), |l| l.span);
            errors.push((span, "only one `layout(...)` may qualify a declaration before GLSL 4.20".into(), "put the qualifiers in one `layout(...)`".into()));
        }
        for (k, l) in quals.layout.iter().enumerate() {
            let name = l.name.as_str();
            let takes_value = match name {
                "location" | "index" | "binding" => Some(true),
                "std140" | "shared" | "packed" | "row_major" | "column_major" | "origin_upper_left" | "pixel_center_integer" => Some(false),
                // Mesa takes it before 4.20 too (measured in 4.10).
                "early_fragment_tests" => Some(false),
                "depth_any" | "depth_greater" | "depth_less" | "depth_unchanged" if v >= 420 || has("GL_ARB_conservative_depth") => Some(false),
                _ => None,
            };
            match (takes_value, l.value.is_some()) {
                (None, _) => {
                    errors.push((l.span, format!("`{name}` is not a layout qualifier of GLSL {}", s.version.number), "unknown layout qualifier".into()));
                    continue;
                }
                (Some(true), false) => errors.push((l.span, format!("`layout({name})` needs a value: `{name} = N`"), "no value".into())),
                (Some(false), true) => errors.push((l.span, format!("`layout({name})` takes no value"), "a value".into())),
                _ => {}
            }
            if l.value.is_some() && !l.literal {
                errors.push((
                    l.span,
                    format!("the value of `layout({name})` must be an integer literal before GLSL 4.40"),
                    "a constant expression (a negative number is one too)".into(),
                ));
            }
            if quals.layout[..k].iter().any(|p| p.name == l.name) && !pack420 {
                errors.push((l.span, format!("`{name}` is given twice in one `layout(...)`"), "repeated".into()));
            }
            let block = what.as_ref().map(|w| w.0);
            let var_names = what.as_ref().map(|w| &w.1);
            let place_error = |errors: &mut Vec<(Span, String, String)>, msg: String, label: &str| errors.push((l.span, msg, label.to_string()));
            match name {
                "std140" | "shared" | "packed" | "row_major" | "column_major" => {
                    // On uniform blocks, their members (checked by the parser) and `uniform;`;
                    // block layouts are refused on variables by `qualifier_rules`.
                    let on_uniform_block = storage == Some(Storage::Uniform) && block != Some(false);
                    let matrix = matches!(name, "row_major" | "column_major");
                    if !on_uniform_block && (matrix || block != Some(false)) {
                        let what = match (block, storage) {
                            (Some(true), _) => "an `in`/`out` block",
                            (None, Some(Storage::In)) => "the default input declaration",
                            (None, Some(Storage::Out)) => "the default output declaration",
                            _ => "a variable outside a uniform block",
                        };
                        place_error(&mut errors, format!("`layout({name})` cannot qualify {what}: it lays out uniform blocks"), "layout qualifier");
                    }
                }
                "binding" if what.is_none() && storage == Some(Storage::Uniform) => {}
                "binding" => {
                    let opaque = var_names.is_some_and(|ns| ns.iter().all(|(_, t, _)| t.base().is_sampler()));
                    let ok = storage == Some(Storage::Uniform) && (block == Some(true) || (block == Some(false) && opaque));
                    if !ok {
                        place_error(&mut errors, "`layout(binding)` qualifies uniform blocks and samplers only".into(), "binding");
                    } else if let Some(b) = l.value {
                        let elements = var_names.and_then(|ns| ns.first()).map_or(1, |(_, t, _)| match t {
                            GlType::Array(_, n) => i64::from(*n),
                            _ => 1,
                        });
                        // GL's MAX_UNIFORM_BUFFER_BINDINGS is at least 36; the texture units are gl_MaxCombinedTextureImageUnits.
                        let max = if block == Some(true) { 36 } else { limit("gl_MaxCombinedTextureImageUnits") };
                        if b >= 0 && b + elements > max {
                            place_error(&mut errors, format!("`layout(binding = {b})` is past the last binding point ({})", max - 1), "binding");
                        }
                    }
                }
                "depth_any" | "depth_greater" | "depth_less" | "depth_unchanged" => {
                    let frag_depth = s.stage == Stage::Fragment && var_names.is_some_and(|ns| ns.iter().all(|(n, _, _)| *n == "gl_FragDepth"));
                    if !frag_depth {
                        place_error(&mut errors, format!("`layout({name})` qualifies only the fragment shader's `gl_FragDepth`"), "depth layout");
                    }
                }
                "origin_upper_left" | "pixel_center_integer" => {
                    let frag_coord = s.stage == Stage::Fragment && var_names.is_some_and(|ns| ns.iter().all(|(n, _, _)| *n == "gl_FragCoord"));
                    if !frag_coord {
                        place_error(&mut errors, format!("`layout({name})` qualifies only the fragment shader's `gl_FragCoord`"), "coordinate convention");
                    }
                }
                "location" if what.is_none() => {}
                "location" => {
                    if block == Some(true) && storage == Some(Storage::Uniform) {
                        place_error(&mut errors, "a uniform block cannot have a location".into(), "location");
                    }
                    let vertex_input = s.stage == Stage::Vertex && matches!(storage, Some(Storage::In | Storage::Attribute)) && block == Some(false);
                    if vertex_input && let Some(loc) = l.value {
                        let slots = var_names.and_then(|ns| ns.first()).map_or(1, |(_, t, _)| i64::from(t.location_slots(&s.parsed.structs)));
                        let max = limit("gl_MaxVertexAttribs");
                        if loc >= 0 && loc + slots > max {
                            place_error(&mut errors, format!("`layout(location = {loc})` is past the last vertex attribute ({})", max - 1), "location");
                        }
                    }
                }
                _ => {}
            }
        }
        // What a default declaration may set: the uniform blocks' layouts; a fragment shader's
        // `early_fragment_tests`.
        if what.is_none() {
            for l in &quals.layout {
                let ok = match storage {
                    // Mesa lets every other qualifier through on `uniform;` (measured: `binding`,
                    // `location`), where it sets nothing.
                    Some(Storage::Uniform) => true,
                    Some(Storage::In) => s.stage == Stage::Fragment && l.name == "early_fragment_tests",
                    _ => false,
                };
                if !ok && !errors.iter().any(|e| e.0 == l.span) {
                    let dir = match storage {
                        Some(Storage::In) => "input",
                        Some(Storage::Out) => "output",
                        _ => "uniform",
                    };
                    errors.push((l.span, format!("`layout({})` cannot be the default of every {dir} of this stage", l.name), "default declaration".into()));
                }
            }
        }
    }
    for (span, msg, label) in errors {
        diags.push(Diagnostic::error(msg).at(s.file, span, label));
    }
}

fn scan<'a>(s: &mut StageSrc<'a>, diags: &mut Vec<Diagnostic>) {
    let file = s.file;
    let mut bodies: smallvec::SmallVec<[Range<usize>; 8]> = smallvec::SmallVec::new();
    let mut hidden: Vec<Name> = Vec::new();
    for item in &s.parsed.items {
        match item {
            Item::Function { name, params, body, .. } => {
                // Only functions that take a sampler need their calls rewritten.
                if params.iter().any(|p| p.ty.is_sampler()) {
                    s.fn_samplers.insert(name.clone(), params.iter().map(|p| p.ty.is_sampler()).collect());
                }
                for p in params {
                    if let GlType::Array(e, _) = &p.ty
                        && e.contains_sampler(&s.parsed.structs)
                    {
                        let span = p.name.as_ref().map_or(Span::default(), |n| n.1);
                        diags.push(Diagnostic::error("arrays of samplers cannot be function parameters").at(file, span, "pass one sampler"));
                    } else if matches!(p.ty, GlType::Struct(_)) && p.ty.contains_sampler(&s.parsed.structs) {
                        let span = p.name.as_ref().map_or(Span::default(), |n| n.1);
                        let d = Diagnostic::error("a struct holding samplers cannot be a function parameter").at(file, span, "pass the sampler member itself");
                        diags.push(d);
                    }
                }
                if let Some(b) = body {
                    bodies.push(b.clone());
                }
                for p in params {
                    if let Some((n, _)) = &p.name {
                        hidden.push(n.clone());
                    }
                }
            }
            // Initializers of globals that are not constant run in `main` (print.rs): what they
            // read is used like what a body reads.
            Item::Var { quals, decls, .. } if quals.storage().is_none() => {
                for d in decls {
                    if let Some(init) = &d.init {
                        bodies.push(init.clone());
                    }
                }
            }
            Item::Var { quals, decls, .. } if quals.storage() == Some(Storage::Uniform) => {
                for d in decls {
                    if d.ty.contains_sampler(&s.parsed.structs) {
                        s.sampler_roots.insert(d.name.clone(), d.ty.clone());
                    } else if d.ty.contains_bool(&s.parsed.structs) {
                        if let Some(&b) = d.name.as_bytes().first() {
                            s.bool_filter.0 |= 1u64 << d.name.len().min(63);
                            s.bool_filter.1 |= 1u64 << (b & 63);
                        }
                        s.bool_roots.insert(d.name.clone(), d.ty.clone());
                    }
                }
            }
            _ => {}
        }
    }
    // `is_used` is asked only about names declared at global scope (and `gl_` built-ins):
    // body identifiers are filtered by length and first byte before going into the set.
    let mut len_mask = 0u64;
    let mut first = [false; 256];
    let mut noted = 0usize;
    let mut note = |n: &str| {
        if let Some(&b) = n.as_bytes().first() {
            len_mask |= 1u64 << n.len().min(63);
            first[b as usize] = true;
            noted += 1;
        }
    };
    for item in &s.parsed.items {
        match item {
            Item::Var { decls, .. } => decls.iter().for_each(|d| note(&d.name)),
            Item::Block { members, instance, .. } => {
                members.iter().for_each(|m| note(&m.name));
                if let Some(i) = instance {
                    note(&i.name);
                }
            }
            _ => {}
        }
    }
    // Mostly the globals used, and a few built-ins: sized once.
    s.used.reserve(noted + 8);
    for b in bodies {
        let toks = &s.toks[b.clone()];
        for (k, t) in toks.iter().enumerate() {
            if t.kind != Kind::Ident {
                continue;
            }
            let name = t.text;
            let candidate = (len_mask >> name.len().min(63)) & 1 == 1 && first[name.as_bytes()[0] as usize];
            if s.maybe_bool_root(name) && s.bool_roots.contains_key(name) && k > 0 && may_declare(toks, k) {
                hidden.push(Name::from(name));
            }
            if name == "discard" && s.stage != Stage::Fragment {
                diags.push(Diagnostic::error("`discard` is only allowed in fragment shaders").at(file, t.span, "in a vertex shader"));
            }
            let builtin = name.starts_with("gl_");
            if candidate || builtin {
                s.used.insert(t.text);
            }
            if builtin {
                if !s.builtins_used.contains_key(name) {
                    s.builtins_used.insert(t.text, t.span);
                }
                if name == "gl_TexCoord" || name == "gl_FragData" || name == "gl_ClipDistance" {
                    let n = match (toks.get(k + 1), toks.get(k + 2), toks.get(k + 3)) {
                        (Some(o), Some(i), Some(c)) if o.is("[") && i.kind == Kind::Int && c.is("]") => {
                            i.text.trim_end_matches(['u', 'U']).parse::<u32>().map_or(8, |v| v + 1)
                        }
                        _ => 8,
                    };
                    let slot = match name {
                        "gl_TexCoord" => &mut s.tex_coord_len,
                        "gl_FragData" => &mut s.frag_data_len,
                        _ => &mut s.clip_distance_len,
                    };
                    *slot = (*slot).max(n.min(8));
                }
            } else if name == "ftransform" {
                s.used.insert("gl_Vertex");
                s.builtins_used.entry("gl_Vertex").or_insert(t.span);
                s.builtins_used.entry("gl_ModelViewProjectionMatrix").or_insert(t.span);
            }
        }
    }
    for h in hidden {
        s.bool_roots.remove(&h);
    }
    // Built-ins that need the compatibility profile, or that glsl-run does not model.
    let compat = s.compat();
    for (&name, span) in &s.builtins_used {
        if let Some(why) = legacy::unsupported(name) {
            diags.push(Diagnostic::error(format!("`{name}` is not supported")).at(file, *span, why));
            continue;
        }
        let is_legacy = legacy::matrix_type(name).is_some()
            || (s.stage == Stage::Vertex && legacy::attribute_type(name).is_some())
            || legacy::VARYINGS.iter().any(|v| (s.stage == Stage::Vertex && v.0 == name) || (s.stage == Stage::Fragment && v.1 == name))
            || legacy::IGNORED_VS_OUTPUTS.contains(&name)
            || legacy::COMPAT_CONSTANTS.contains(&name)
            || legacy::state(name).is_some();
        if is_legacy && !compat {
            let v = s.version.number;
            let d = Diagnostic::error(format!("`{name}` is not available in GLSL {v} core"))
                .at(file, *span, "compatibility-profile built-in")
                .note(format!("use `#version {v} compatibility` (or 1.30 and older), or declare your own variable"));
            diags.push(d);
        }
    }
    // The struct types of the fixed-function state the stage reads, for its layout and text.
    if compat {
        let state_types: Vec<Name> = s
            .builtins_used
            .keys()
            .filter_map(|n| match legacy::state(n)?.ty {
                GlType::Struct(t) => Some(t),
                GlType::Array(e, _) => match *e {
                    GlType::Struct(t) => Some(t),
                    _ => None,
                },
                _ => None,
            })
            .collect();
        for t in state_types {
            if let Some(def) = legacy::state_struct(&t) {
                s.parsed.structs.entry(t).or_insert(def);
            }
        }
    }
    if s.builtins_used.contains_key("gl_FragColor") && s.builtins_used.contains_key("gl_FragData") {
        let span = s.builtins_used["gl_FragData"];
        diags.push(Diagnostic::error("a shader cannot write both `gl_FragColor` and `gl_FragData`").at(file, span, "second kind of output"));
    }
}

/// Whether the identifier at `k` (in a function body) may be a name being declared: it follows a
/// type (`T name`), or a `,` in a statement that starts like a declaration (`T a, name`).
fn may_declare(toks: &[Tok<'_>], k: usize) -> bool {
    let prev = &toks[k - 1];
    if prev.is_ident() {
        return true;
    }
    if !prev.is(",") {
        return false;
    }
    let start = toks[..k].iter().rposition(|t| t.is(";") || t.is("{") || t.is("}")).map_or(0, |p| p + 1);
    let mut j = start;
    while toks.get(j).is_some_and(|t| matches!(t.text, "else" | "const" | "highp" | "mediump" | "lowp" | "precise")) {
        j += 1;
    }
    let keyword = |t: &Tok<'_>| matches!(t.text, "return" | "if" | "while" | "for" | "do" | "switch" | "case" | "default" | "discard");
    matches!((toks.get(j), toks.get(j + 1)), (Some(a), Some(b)) if a.is_ident() && b.is_ident() && !keyword(a))
}
