//! Linking, as `glLinkProgram` does it: the program-wide decisions both stages' rewrites follow.
//!
//! A uniform declared in both stages is one uniform (its types must agree); varyings are matched
//! by name and get one location for both stages; attributes and fragment outputs get locations
//! (explicit `layout(location)` first, then declaration order); samplers and uniform blocks get
//! bindings. The result is a [`Plan`]; errors name both declarations involved.

use crate::analyze::StageSrc;
use crate::analyze::live::{self, Liveness, Outputs};
use crate::consteval::{self, Value};
use crate::conventions::{self, FIRST_BLOCK_BINDING};
use crate::diag::{Diagnostic, FileId};
use crate::legacy;
use crate::parse::{Interp, Item, Storage};
use crate::source::{Span, Stage};
use crate::types::{GlType, Member, Name, SamplerType, Scalar, Structs};
use std::ops::Range;

/// Bindings (group 0) of the per-stage default uniform blocks, indexed by `Stage as usize`.
/// WebGPU's guaranteed minimum of sampled textures per stage.
const MAX_SAMPLERS: usize = 16;

#[derive(Clone, Debug)]
pub(crate) struct UDecl {
    pub stage: Stage,
    pub file: FileId,
    pub span: Span,
    pub ty_range: Range<usize>,
    pub arr: Range<usize>,
    /// Named in the stage's code: declared in the generated shader.
    pub referenced: bool,
    /// Active as GL decides: read by code that reaches an output (see `analyze/live.rs`).
    pub active: bool,
}

/// A uniform of a default block (data part only; samplers are in [`PSampler`]).
#[derive(Clone, Debug)]
pub(crate) struct PUniform {
    pub name: Name,
    pub ty: GlType,
    pub builtin: bool,
    /// One per stage that declares it (inline: a program has two stages).
    pub decls: smallvec::SmallVec<[UDecl; 2]>,
    pub default: Option<Value>,
    /// Index (in the stages given to `link`) of the stage whose structs the type names.
    pub structs_of: usize,
}

impl PUniform {
    pub fn decl(&self, stage: Stage) -> Option<&UDecl> {
        self.decls.iter().find(|d| d.stage == stage)
    }
    pub fn active_in(&self, stage: Stage) -> bool {
        self.decl(stage).is_some_and(|d| d.active)
    }
    pub fn referenced_in(&self, stage: Stage) -> bool {
        self.decl(stage).is_some_and(|d| d.referenced)
    }
}

#[derive(Clone, Debug)]
pub(crate) struct PSampler {
    /// GL name: `img`, `material.diffuse`, `maps[1]`.
    pub gl_name: String,
    /// Identifier stem in the generated code: `img`, `material_diffuse`, `maps_1`.
    pub flat: String,
    pub ty: SamplerType,
    pub texture_binding: u32,
    pub sampler_binding: u32,
    pub stages: Vec<Stage>,
    pub decls: Vec<(Stage, FileId, Span)>,
}

impl PSampler {
    pub fn decl(&self, stage: Stage) -> Option<Span> {
        self.decls.iter().find(|d| d.0 == stage).map(|d| d.2)
    }
}

/// A declared `uniform Block { ... }`.
#[derive(Clone, Debug)]
pub(crate) struct PBlock {
    /// GL's name of the block: `Block`, or `Block[2]` for element 2 of an array of blocks.
    pub name: Name,
    pub instance: Option<Name>,
    /// The element of an array of blocks (`uniform Block { ... } b[3];`) this is: each element is
    /// a block of its own, with its own buffer, as in GL.
    pub element: Option<u32>,
    pub members: Vec<Member>,
    pub binding: u32,
    pub stages: Vec<Stage>,
    pub structs_of: usize,
    /// What the declaration says of the block's layout, which every stage's declaration must
    /// say alike (GLSL 1.40 section 4.3.7, as Mesa links): the packing, the matrix layout, an
    /// explicit binding, and whether it has an instance name.
    pub shape: BlockShape,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct BlockShape {
    pub packing: &'static str,
    pub row_major: bool,
    pub binding: Option<i64>,
    pub instance: bool,
    /// Each member's matrix layout (its own, else the block's).
    pub members_row_major: Vec<bool>,
}

/// A uniform block's [`BlockShape`]: its own qualifiers over the stage's defaults
/// (`layout(std140) uniform;`), GL's defaults (`shared`, `column_major`) under those.
fn block_shape(s: &StageSrc<'_>, quals: &crate::parse::Quals, members: &[crate::parse::MemberDecl], instance: bool) -> BlockShape {
    let mut shape = BlockShape { packing: "shared", row_major: false, binding: None, instance, members_row_major: Vec::new() };
    let defaults = s.parsed.defaults.iter().filter(|q| q.storage() == Some(Storage::Uniform));
    for l in defaults.flat_map(|q| q.layout.iter()).chain(quals.layout.iter()) {
        match l.name.as_str() {
            "std140" => shape.packing = "std140",
            "shared" => shape.packing = "shared",
            "packed" => shape.packing = "packed",
            "row_major" => shape.row_major = true,
            "column_major" => shape.row_major = false,
            _ => {}
        }
    }
    shape.binding = quals.layout("binding").and_then(|l| l.value);
    shape.members_row_major = members.iter().map(|m| m.row_major.unwrap_or(shape.row_major)).collect();
    shape
}

impl PBlock {
    /// The block's name as declared (`Block` for every element of `Block[3]`).
    pub fn base_name(&self) -> &str {
        match self.element {
            Some(_) => self.name.split_once('[').map_or(self.name.as_str(), |(base, _)| base),
            None => &self.name,
        }
    }
}

#[derive(Clone, Debug)]
pub(crate) struct PAttr {
    pub name: Name,
    pub ty: GlType,
    pub location: u32,
    pub builtin: bool,
}

#[derive(Clone, Debug)]
pub(crate) struct Side {
    pub name: Name,
    pub file: FileId,
    pub span: Span,
    pub interp: Option<Interp>,
    pub location: Option<u32>,
    pub centroid: bool,
    pub sample: bool,
    pub invariant: bool,
}

#[derive(Clone, Debug)]
pub(crate) struct PVarying {
    /// Vertex-stage name (the key varyings are matched by).
    pub name: Name,
    /// Fragment-stage name (differs only for built-ins: `gl_FrontColor` is read as `gl_Color`).
    pub fs_name: Name,
    pub ty: GlType,
    pub location: u32,
    pub slots: u32,
    pub interp: Interp,
    pub sampling: &'static str,
    pub builtin: bool,
    pub is_block: bool,
    pub vs: Option<Side>,
    pub fs: Option<Side>,
}

/// One location of packed varyings: a `vec4` (or, for flat values, a `uvec4` holding their
/// bits), and the pieces in it.
#[derive(Clone, Debug)]
pub(crate) struct PackedSlot {
    pub location: u32,
    /// Flat, any scalar kind, as `uvec4` bits; else `vec4` with this interpolation.
    pub bits: bool,
    pub interp: Interp,
    pub sampling: &'static str,
    pub parts: Vec<PackedPart>,
}

/// A varying (or one element of an array varying) in a packed slot.
#[derive(Clone, Debug)]
pub(crate) struct PackedPart {
    /// Index in `Plan::varyings`.
    pub varying: usize,
    pub element: Option<u32>,
    /// First component in the slot, and how many.
    pub offset: u8,
    pub comps: u8,
    pub scalar: Scalar,
}

#[derive(Clone, Debug)]
pub(crate) struct POutput {
    pub name: Name,
    pub ty: GlType,
    pub location: u32,
    pub builtin: bool,
}

#[derive(Default, Debug)]
pub(crate) struct Plan {
    /// The location of the NaN/infinity check output (`Options::check_nonfinite`).
    pub nonfinite: Option<u32>,
    /// `Options::check_nonfinite`: the binding of the storage buffer the sites record into
    /// (`nonfinite.rs`), and the id of the first site of the stage being written.
    pub site_binding: Option<u32>,
    pub site_base: u32,
    pub uniforms: Vec<PUniform>,
    pub samplers: Vec<PSampler>,
    pub blocks: Vec<PBlock>,
    pub attributes: Vec<PAttr>,
    pub varyings: Vec<PVarying>,
    /// Varyings packed into vec4 slots (empty: each varying has locations of its own).
    pub packed: Vec<PackedSlot>,
    pub outputs: Vec<POutput>,
    /// Fragment outputs with `layout(index = 1)` (dual-source blending's second colour): private
    /// variables, written and never read.
    pub dual_source: Vec<Name>,
    pub inactive: Vec<String>,
}

impl Plan {
    /// The varying a stage declares under `name` (a variable or an interface block).
    pub fn varying(&self, stage: Stage, name: &str) -> Option<&PVarying> {
        self.varyings.iter().find(|v| {
            !v.builtin
                && match stage {
                    Stage::Vertex => v.vs.as_ref().is_some_and(|s| s.name == name),
                    Stage::Fragment => v.fs.as_ref().is_some_and(|s| s.name == name),
                }
        })
    }

    /// Members of a stage's default uniform block, in order: every uniform its code names,
    /// active or not (an inactive one is read only by code whose result no output uses; it
    /// keeps its initializer or zero, and is not in the reflection).
    pub fn stage_uniforms(&self, stage: Stage) -> impl Iterator<Item = &PUniform> {
        self.uniforms.iter().filter(move |u| u.referenced_in(stage))
    }
}

/// Whether two types (each with its stage's structs) are the same GL type.
pub(crate) fn same_type(a: &GlType, sa: &Structs, b: &GlType, sb: &Structs) -> bool {
    same_type_once(a, sa, b, sb, &mut Vec::new())
}

/// [`same_type`], comparing each struct name once (`equal`: the ones already found equal), so
/// that a struct holding the same struct twice, at every level, is not compared once per path.
fn same_type_once<'t>(a: &'t GlType, sa: &'t Structs, b: &'t GlType, sb: &'t Structs, equal: &mut Vec<&'t str>) -> bool {
    match (a, b) {
        (GlType::Struct(x), GlType::Struct(y)) => {
            if x != y {
                return false;
            }
            if equal.contains(&x.as_str()) {
                return true;
            }
            let same = match (sa.get(x), sb.get(y)) {
                (Some(dx), Some(dy)) => {
                    dx.members.len() == dy.members.len()
                        && dx.members.iter().zip(&dy.members).all(|(m, n)| m.name == n.name && same_type_once(&m.ty, sa, &n.ty, sb, equal))
                }
                _ => false,
            };
            if same {
                equal.push(x);
            }
            same
        }
        (GlType::Array(x, n), GlType::Array(y, m)) => n == m && same_type_once(x, sa, y, sb, equal),
        _ => a == b,
    }
}

/// Enumerates the samplers inside a uniform of type `ty`: (GL name, flat name, type).
fn sampler_leaves(gl: &str, flat: &str, ty: &GlType, structs: &Structs, out: &mut Vec<(String, String, SamplerType)>) {
    match ty {
        GlType::Sampler(s) => out.push((gl.to_string(), flat.to_string(), *s)),
        GlType::Array(e, n) if e.contains_sampler(structs) => {
            for k in 0..*n {
                sampler_leaves(&format!("{gl}[{k}]"), &format!("{flat}_{k}"), e, structs, out);
                if out.len() > 4 * MAX_SAMPLERS {
                    return;
                }
            }
        }
        GlType::Struct(n) => {
            if let Some(d) = structs.get(n) {
                for m in &d.members {
                    if m.ty.contains_sampler(structs) {
                        sampler_leaves(&format!("{gl}.{}", m.name), &format!("{flat}_{}", m.name), &m.ty, structs, out);
                    }
                }
            }
        }
        _ => {}
    }
}

pub(crate) fn link(stages: &[StageSrc<'_>], diags: &mut Vec<Diagnostic>) -> Plan {
    let mut plan = Plan::default();
    let live = live_per_stage(stages);
    uniforms(stages, &live, &mut plan, diags);
    bindings(&mut plan, stages, diags);
    if let Some(vs) = stages.iter().find(|s| s.stage == Stage::Vertex) {
        attributes(vs, &mut plan, diags);
    }
    varyings(stages, &mut plan, diags);
    if let Some(fs) = stages.iter().find(|s| s.stage == Stage::Fragment) {
        outputs(fs, &mut plan, diags);
    }
    unwritten(stages, &live, &plan, diags);
    plan
}

/// Warnings, as GL compilers give them, for outputs no code writes: `gl_Position` (nothing
/// may be drawn), vertex outputs the fragment stage reads, fragment outputs. Their values
/// are undefined in GL (glsl-run's are 0).
fn unwritten(stages: &[StageSrc<'_>], live: &[Option<Liveness<'_>>], plan: &Plan, diags: &mut Vec<Diagnostic>) {
    for (s, l) in stages.iter().zip(live) {
        let Some(l) = l else { continue };
        let main_span = s.parsed.items.iter().find_map(|i| match i {
            Item::Function { name, name_span, block: Some(_), .. } if name == "main" => Some(*name_span),
            _ => None,
        });
        match s.stage {
            Stage::Vertex => {
                if let Some(span) = main_span
                    && !l.is_written("gl_Position")
                {
                    // Before GLSL 1.40 the position must be written: Mesa's linker refuses the
                    // program (as GLSL 1.30 section 7.1 says "must write"); from 1.40 it is
                    // undefined.
                    let d = if s.version.number < 140 {
                        Diagnostic::error("the vertex shader never writes `gl_Position`")
                            .at(s.file, span, "no path through `main` writes it")
                            .note(format!("GLSL {} requires the vertex shader to write it", s.version.number))
                    } else {
                        Diagnostic::warning("the vertex shader never writes `gl_Position`")
                            .at(s.file, span, "no path through `main` writes it")
                            .note("OpenGL leaves the position undefined: the draw may show nothing")
                    };
                    diags.push(d);
                }
                for v in plan.varyings.iter().filter(|v| !v.builtin && !v.is_block && v.fs.is_some()) {
                    let Some(side) = &v.vs else { continue };
                    // Before GLSL 1.30 one no code writes is an error (`varyings`).
                    let refused = s.version.number < 130 && !s.checked.globals_written.contains(side.name.as_str());
                    if !refused && !l.is_written(side.name.as_str()) {
                        let w = Diagnostic::warning(format!("vertex shader output `{}` is read by the fragment shader but never written", side.name))
                            .at(side.file, side.span, "no code writes it")
                            .note("its value is undefined in OpenGL (glsl-run gives 0)");
                        diags.push(w);
                    }
                }
            }
            Stage::Fragment => {
                for item in &s.parsed.items {
                    let Item::Var { quals, decls, .. } = item else { continue };
                    if quals.storage() != Some(Storage::Out) {
                        continue;
                    }
                    for d in decls.iter().filter(|d| !l.is_written(d.name.as_str())) {
                        let w = Diagnostic::warning(format!("fragment shader output `{}` is never written", d.name))
                            .at(s.file, d.span, "no code writes it")
                            .note("its value is undefined in OpenGL (glsl-run gives 0)");
                        diags.push(w);
                    }
                }
            }
        }
    }
}

fn stage_word(s: Stage) -> &'static str {
    match s {
        Stage::Vertex => "vertex shader",
        Stage::Fragment => "fragment shader",
    }
}

/// Per stage (in the order given), the globals its outputs depend on, as GL's linker finds
/// them, and those it writes: the fragment stage first, whose live inputs decide which vertex
/// outputs count. `None` for a stage that could not be analysed (nothing is then dropped).
fn live_per_stage<'s>(stages: &'s [StageSrc<'_>]) -> Vec<Option<Liveness<'s>>> {
    let fs = stages.iter().position(|s| s.stage == Stage::Fragment);
    let mut fs_live = fs.and_then(|i| live::liveness(&stages[i], &Outputs::All));
    let mut out: Vec<Option<Liveness<'s>>> = Vec::with_capacity(stages.len());
    for (i, s) in stages.iter().enumerate() {
        let l = match s.stage {
            Stage::Fragment if Some(i) == fs => fs_live.take(),
            Stage::Fragment => live::liveness(s, &Outputs::All),
            Stage::Vertex => match fs {
                None => live::liveness(s, &Outputs::All),
                Some(f) => {
                    // The fragment stage's analysis, in its place in `out` or still to come.
                    let read = if f < i { out[f].as_ref() } else { fs_live.as_ref() };
                    match read {
                        Some(read) => live::liveness(s, &Outputs::ReadByFragment(read)),
                        None => None,
                    }
                }
            },
        };
        out.push(l);
    }
    out
}

fn uniforms(stages: &[StageSrc<'_>], live: &[Option<Liveness<'_>>], plan: &mut Plan, diags: &mut Vec<Diagnostic>) {
    // Room for every declared uniform (fewer when both stages declare one).
    let declared: usize = stages
        .iter()
        .flat_map(|s| &s.parsed.items)
        .map(|i| match i {
            Item::Var { quals, decls, .. } if quals.storage() == Some(Storage::Uniform) => decls.len(),
            _ => 0,
        })
        .sum();
    plan.uniforms.reserve(declared);
    for (si, s) in stages.iter().enumerate() {
        let live_here = live.get(si).and_then(Option::as_ref);
        let structs = &s.parsed.structs;
        for item in &s.parsed.items {
            match item {
                Item::Var { quals, ty_range, decls, .. } if quals.storage() == Some(Storage::Uniform) => {
                    for d in decls {
                        let active = s.is_used(&d.name);
                        let data_active = active && live_here.is_none_or(|l| l.is_live(d.name.as_str()));
                        // The sampler part.
                        let mut leaves = Vec::new();
                        sampler_leaves(&d.name, &d.name, &d.ty, structs, &mut leaves);
                        for (gl, flat, st) in leaves {
                            match plan.samplers.iter_mut().find(|x| x.gl_name == gl) {
                                Some(x) => {
                                    if x.ty != st {
                                        let prev = x.decls[0];
                                        let e = Diagnostic::error(format!("sampler `{gl}` has different types in the two shaders"))
                                            .at(s.file, d.span, format!("{} here", st.keyword()))
                                            .also(prev.1, prev.2, format!("{} in the {}", x.ty.keyword(), stage_word(prev.0)));
                                        diags.push(e);
                                    }
                                    x.decls.push((s.stage, s.file, d.span));
                                    if active {
                                        x.stages.push(s.stage);
                                    }
                                }
                                None => plan.samplers.push(PSampler {
                                    gl_name: gl,
                                    flat,
                                    ty: st,
                                    texture_binding: 0,
                                    sampler_binding: 0,
                                    stages: if active { vec![s.stage] } else { Vec::new() },
                                    decls: vec![(s.stage, s.file, d.span)],
                                }),
                            }
                        }
                        if d.init.is_some() && d.ty.contains_sampler(structs) {
                            let e = Diagnostic::error(format!("sampler uniform `{}` cannot have an initializer", d.name)).at(
                                s.file,
                                d.span,
                                "set its texture unit from the application",
                            );
                            diags.push(e);
                        }
                        // The data part.
                        if d.ty.component_count(structs) == 0 {
                            continue;
                        }
                        let default = match &d.init {
                            Some(r) => match consteval::eval(&s.toks[r.clone()], &s.parsed.consts, structs) {
                                Ok(v) => match consteval::convert_implicit(&v, &d.ty, structs) {
                                    Some(v) => Some(v),
                                    None => {
                                        let span = s.toks[r.start].span.to(s.toks[r.end - 1].span);
                                        let e =
                                            Diagnostic::error(format!("initializer of uniform `{}` has type {}, but the uniform is {}", d.name, v.ty, d.ty))
                                                .at(s.file, span, "wrong type")
                                                .also(s.file, d.span, "uniform declared here");
                                        diags.push(e);
                                        None
                                    }
                                },
                                Err((span, msg)) => {
                                    let e =
                                        Diagnostic::error(format!("uniform initializer must be a constant expression: {msg}")).at(s.file, span, "not constant");
                                    diags.push(e);
                                    None
                                }
                            },
                            None => None,
                        };
                        let decl = UDecl {
                            stage: s.stage,
                            file: s.file,
                            span: d.span,
                            ty_range: ty_range.clone(),
                            arr: d.arr.clone(),
                            referenced: active,
                            active: data_active,
                        };
                        match plan.uniforms.iter_mut().find(|u| u.name == d.name) {
                            Some(u) => {
                                let prev = u.decls[0].clone();
                                if !same_type(&u.ty, &stages[u.structs_of].parsed.structs, &d.ty, structs) {
                                    let e = Diagnostic::error(format!("uniform `{}` is declared with different types", d.name))
                                        .at(s.file, d.span, format!("{} in the {}", d.ty, stage_word(s.stage)))
                                        .also(prev.file, prev.span, format!("{} in the {}", u.ty, stage_word(prev.stage)))
                                        .note("a uniform declared in both stages is one uniform: its declarations must match");
                                    diags.push(e);
                                    continue;
                                }
                                match (&u.default, &default) {
                                    (Some(a), Some(b)) if a != b => {
                                        let e = Diagnostic::error(format!("uniform `{}` has different initializers", d.name))
                                            .at(s.file, d.span, format!("in the {}", stage_word(s.stage)))
                                            .also(prev.file, prev.span, format!("in the {}", stage_word(prev.stage)));
                                        diags.push(e);
                                    }
                                    (None, Some(_)) => u.default = default,
                                    _ => {}
                                }
                                u.decls.push(decl);
                            }
                            None => plan.uniforms.push(PUniform {
                                name: d.name.clone(),
                                ty: d.ty.clone(),
                                builtin: false,
                                decls: smallvec::smallvec![decl],
                                default,
                                structs_of: si,
                            }),
                        }
                    }
                }
                Item::Block { quals, name, name_span, members, instance, .. } if quals.storage() == Some(Storage::Uniform) => {
                    // An array of blocks is one block per element (GLSL 1.50 section 4.3.7).
                    let elements = match instance.as_ref().map(|i| &i.ty) {
                        Some(GlType::Array(_, 0)) => {
                            let e = Diagnostic::error(format!("the array of uniform blocks `{name}` has no size")).at(
                                s.file,
                                *name_span,
                                "give the instance array a size",
                            );
                            diags.push(e);
                            continue;
                        }
                        Some(GlType::Array(inner, _)) if matches!(**inner, GlType::Array(..)) => {
                            let e = Diagnostic::error(format!("arrays of arrays of uniform blocks (`{name}`) are not supported")).at(
                                s.file,
                                *name_span,
                                "array of arrays",
                            );
                            diags.push(e);
                            continue;
                        }
                        Some(GlType::Array(_, n)) => Some(*n),
                        _ => None,
                    };
                    let mems: Vec<Member> = members.iter().map(|m| Member { name: m.name.clone(), ty: m.ty.clone() }).collect();
                    if let Some(m) = members.iter().find(|m| m.ty.contains_sampler(structs)) {
                        let e = Diagnostic::error(format!("member `{}` of uniform block `{name}` cannot be used in a block", m.name)).at(
                            s.file,
                            m.span,
                            "samplers cannot be in uniform blocks",
                        );
                        diags.push(e);
                        continue;
                    }
                    let active = match instance {
                        Some(i) => s.is_used(&i.name),
                        None => members.iter().any(|m| s.is_used(&m.name)),
                    };
                    let element_names: Vec<(Name, Option<u32>)> = match elements {
                        Some(n) => (0..n).map(|k| (Name::from(format!("{name}[{k}]")), Some(k))).collect(),
                        None => vec![(name.clone(), None)],
                    };
                    // Declared in the other stage too: with the same number of elements.
                    let earlier: Vec<Option<u32>> = plan.blocks.iter().filter(|b| b.base_name() == name.as_str()).map(|b| b.element).collect();
                    if !earlier.is_empty() && !earlier.iter().eq(element_names.iter().map(|(_, k)| k)) {
                        let e = Diagnostic::error(format!("uniform block `{name}` is declared differently in the two shaders"))
                            .at(s.file, *name_span, "this declaration differs")
                            .note("an array of blocks has the same number of elements in every stage that declares it");
                        diags.push(e);
                        continue;
                    }
                    let shape = block_shape(s, quals, members, instance.is_some());
                    for (gl_name, element) in element_names {
                        match plan.blocks.iter_mut().find(|b| b.name == gl_name) {
                            Some(b) => {
                                if b.shape != shape {
                                    let what = if b.shape.instance != shape.instance {
                                        "an instance name in one shader and none in the other".to_string()
                                    } else if b.shape.binding != shape.binding {
                                        "different explicit bindings".to_string()
                                    } else if b.shape.packing != shape.packing {
                                        format!("the `{}` layout in one shader, `{}` in the other", b.shape.packing, shape.packing)
                                    } else {
                                        "different matrix layouts (`row_major`, `column_major`)".to_string()
                                    };
                                    let e = Diagnostic::error(format!("uniform block `{name}` is declared differently in the two shaders: {what}"))
                                        .at(s.file, *name_span, "this declaration differs")
                                        .note(
                                            "a uniform block's declarations in the stages of a program match in members, layout qualifiers and instance name",
                                        );
                                    diags.push(e);
                                    break;
                                }
                                let same = b.element == element
                                    && b.members.len() == mems.len()
                                    && b.members
                                        .iter()
                                        .zip(&mems)
                                        .all(|(x, y)| x.name == y.name && same_type(&x.ty, &stages[b.structs_of].parsed.structs, &y.ty, structs));
                                if !same {
                                    let e = Diagnostic::error(format!("uniform block `{name}` is declared differently in the two shaders")).at(
                                        s.file,
                                        *name_span,
                                        "this declaration differs",
                                    );
                                    diags.push(e);
                                }
                                if active {
                                    b.stages.push(s.stage);
                                }
                            }
                            None => plan.blocks.push(PBlock {
                                name: gl_name,
                                instance: instance.as_ref().map(|i| i.name.clone()),
                                element,
                                members: mems.clone(),
                                binding: 0,
                                stages: if active { vec![s.stage] } else { Vec::new() },
                                structs_of: si,
                                shape: shape.clone(),
                            }),
                        }
                    }
                }
                _ => {}
            }
        }
        // Fixed-function state the stage reads: built-in uniforms holding OpenGL's initial state.
        for (name, span) in &s.builtins_used {
            let Some(legacy::State { ty, initial }) = legacy::state(name).filter(|_| s.compat()) else { continue };
            let decl = UDecl { stage: s.stage, file: s.file, span: *span, ty_range: 0..0, arr: 0..0, referenced: true, active: true };
            match plan.uniforms.iter_mut().find(|u| u.name == *name) {
                Some(u) => u.decls.push(decl),
                None => {
                    let default = Some(crate::consteval::Value { ty: ty.clone(), data: initial().into_iter().map(crate::consteval::Num::F).collect() });
                    plan.uniforms.push(PUniform { name: Name::from(*name), ty, builtin: true, decls: smallvec::smallvec![decl], default, structs_of: si })
                }
            }
        }
        // Fixed-function matrices the stage uses.
        for name in s.builtins_used.keys() {
            let Some(ty) = legacy::matrix_type(name) else { continue };
            if !s.compat() {
                continue;
            }
            let decl = UDecl { stage: s.stage, file: s.file, span: s.builtins_used[name], ty_range: 0..0, arr: 0..0, referenced: true, active: true };
            match plan.uniforms.iter_mut().find(|u| u.name == *name) {
                Some(u) => u.decls.push(decl),
                None => {
                    plan.uniforms.push(PUniform { name: Name::from(*name), ty, builtin: true, decls: smallvec::smallvec![decl], default: None, structs_of: si })
                }
            }
        }
        // `gl_FragCoord` with its origin at the upper left needs the framebuffer's height.
        if s.frag_coord.upper_left {
            let span = s.builtins_used.get("gl_FragCoord").copied().unwrap_or_default();
            let decl = UDecl { stage: s.stage, file: s.file, span, ty_range: 0..0, arr: 0..0, referenced: true, active: true };
            let default = Some(crate::consteval::Value { ty: GlType::FLOAT, data: vec![crate::consteval::Num::F(0.0)] });
            let name = Name::from(conventions::FRAMEBUFFER_HEIGHT);
            plan.uniforms.push(PUniform { name, ty: GlType::FLOAT, builtin: true, decls: smallvec::smallvec![decl], default, structs_of: si });
        }
        // `gl_NumSamples` (GLSL 4.00 section 7.4): the framebuffer's sample count, a built-in
        // uniform the renderer sets for each target (1, a single-sampled one's, until it does).
        // `gl_SamplePosition`, `gl_SampleMask` (`rewrite::sample_decls`) and `interpolateAtSample`
        // (`print.rs`) depend on it too.
        let sample_use = [conventions::NUM_SAMPLES, "gl_SamplePosition", "gl_SampleMask"].iter().find_map(|n| s.builtins_used.get(n)).copied();
        if let Some(span) = sample_use.or(s.checked.sample_interpolation) {
            let decl = UDecl { stage: s.stage, file: s.file, span, ty_range: 0..0, arr: 0..0, referenced: true, active: true };
            match plan.uniforms.iter_mut().find(|u| u.name == conventions::NUM_SAMPLES) {
                Some(u) => u.decls.push(decl),
                None => {
                    let default = Some(crate::consteval::Value { ty: GlType::INT, data: vec![crate::consteval::Num::I(1)] });
                    let name = Name::from(conventions::NUM_SAMPLES);
                    plan.uniforms.push(PUniform { name, ty: GlType::INT, builtin: true, decls: smallvec::smallvec![decl], default, structs_of: si })
                }
            }
        }
    }
    explicit_uniform_locations(stages, diags);
    // A name is a member of a uniform block without an instance name in one stage and a
    // loose uniform in the other (Mesa refuses the link).
    for b in plan.blocks.iter().filter(|b| b.instance.is_none()) {
        for m in &b.members {
            if let Some(u) = plan.uniforms.iter().find(|u| u.name == m.name && !u.builtin)
                && let Some(d) = u.decls.first()
            {
                let e = Diagnostic::error(format!(
                    "uniform `{}` is a member of uniform block `{}` in one shader and outside any block in the other",
                    m.name, b.name
                ))
                .at(d.file, d.span, "declared outside a block here");
                diags.push(e);
            }
        }
    }
    // Inactive uniforms: a warning, as GL drivers print.
    for u in &plan.uniforms {
        if !u.decls.iter().any(|d| d.active) {
            let d0 = &u.decls[0];
            let w = if u.decls.iter().any(|d| d.referenced) {
                Diagnostic::warning(format!("uniform `{}` is read only by code whose result no output uses", u.name)).at(
                    d0.file,
                    d0.span,
                    "inactive: OpenGL's linker removes that code, drops the uniform and reports no location for it",
                )
            } else {
                Diagnostic::warning(format!("uniform `{}` is declared but never used", u.name)).at(
                    d0.file,
                    d0.span,
                    "inactive: OpenGL drops it and reports no location for it",
                )
            };
            diags.push(w);
            plan.inactive.push(u.name.to_string());
        }
    }
    for sm in &plan.samplers {
        if sm.stages.is_empty() {
            let d0 = sm.decls[0];
            let w = Diagnostic::warning(format!("sampler `{}` is declared but never used", sm.gl_name)).at(d0.1, d0.2, "inactive: it gets no texture binding");
            diags.push(w);
            plan.inactive.push(sm.gl_name.clone());
        }
    }
    plan.samplers.retain(|s| !s.stages.is_empty());
}

fn bindings(plan: &mut Plan, stages: &[StageSrc<'_>], diags: &mut Vec<Diagnostic>) {
    let mut next = FIRST_BLOCK_BINDING;
    for b in plan.blocks.iter_mut() {
        b.binding = next;
        next += 1;
    }
    for s in plan.samplers.iter_mut() {
        s.texture_binding = next;
        s.sampler_binding = next + 1;
        next += 2;
    }
    for st in stages {
        let n = plan.samplers.iter().filter(|s| s.stages.contains(&st.stage)).count();
        if n > MAX_SAMPLERS {
            let span = plan.samplers.iter().filter(|s| s.stages.contains(&st.stage)).nth(MAX_SAMPLERS).and_then(|s| s.decl(st.stage));
            let e = Diagnostic::error(format!("the {} uses {n} samplers; WebGPU guarantees {MAX_SAMPLERS}", stage_word(st.stage))).at(
                st.file,
                span.unwrap_or_default(),
                "one too many",
            );
            diags.push(e);
        }
    }
}

/// First free run of `slots` locations, marking them used.
fn allocate(used: &mut Vec<bool>, slots: u32) -> u32 {
    let slots = slots.max(1) as usize;
    let mut start = 0;
    loop {
        if start + slots > used.len() {
            used.resize(start + slots, false);
        }
        if used[start..start + slots].iter().all(|u| !u) {
            for u in &mut used[start..start + slots] {
                *u = true;
            }
            return start as u32;
        }
        start += 1;
    }
}

fn reserve(used: &mut Vec<bool>, at: u32, slots: u32) -> bool {
    let (a, n) = (at as usize, slots.max(1) as usize);
    if used.len() < a + n {
        used.resize(a + n, false);
    }
    let free = used[a..a + n].iter().all(|u| !u);
    for u in &mut used[a..a + n] {
        *u = true;
    }
    free
}

fn attributes(vs: &StageSrc<'_>, plan: &mut Plan, diags: &mut Vec<Diagnostic>) {
    let structs = &vs.parsed.structs;
    // (name, type, explicit location and its span, declaration span)
    type Pending = (Name, GlType, Option<(u32, Span)>, Span);
    let mut pending: Vec<Pending> = Vec::with_capacity(8);
    for item in &vs.parsed.items {
        let Item::Var { quals, decls, .. } = item else { continue };
        if !matches!(quals.storage(), Some(Storage::In | Storage::Attribute)) {
            continue;
        }
        for d in decls {
            let bad = match &d.ty {
                // GLSL 1.50 section 4.3.4: vertex inputs can be arrays (not of arrays or structs).
                GlType::Array(..) if vs.version.number < 150 => Some("vertex inputs can be arrays from GLSL 1.50"),
                GlType::Array(e, _) if matches!(**e, GlType::Array(..) | GlType::Struct(_)) => Some("a vertex input array holds scalars, vectors or matrices"),
                GlType::Array(e, _) if matches!(e.scalar(), Some(Scalar::Bool)) => Some("vertex inputs cannot be bool"),
                GlType::Array(e, _) if matches!(e.scalar(), Some(Scalar::Double)) => Some("double-precision attributes are not supported"),
                GlType::Struct(_) => Some("vertex inputs cannot be structs"),
                GlType::Scalar(Scalar::Bool) | GlType::Vector(Scalar::Bool, _) => Some("vertex inputs cannot be bool"),
                // Double scalars, vectors and matrices (GLSL 4.10) take 32-bit data (`rewrite.rs`).
                t if t.scalar() == Some(Scalar::Double) && vs.version.number < 410 => Some("double-precision vertex inputs need GLSL 4.10"),
                _ => None,
            };
            if let Some(why) = bad {
                diags.push(Diagnostic::error(format!("attribute `{}` has an unsupported type {}", d.name, d.ty)).at(vs.file, d.span, why));
                continue;
            }
            if !vs.is_used(&d.name) {
                let w = Diagnostic::warning(format!("attribute `{}` is declared but never used", d.name)).at(
                    vs.file,
                    d.span,
                    "inactive: OpenGL gives it no location",
                );
                diags.push(w);
                continue;
            }
            let explicit = quals.layout("location").and_then(|l| l.value.map(|v| (v.max(0) as u32, l.span)));
            pending.push((d.name.clone(), d.ty.clone(), explicit, d.span));
        }
    }
    let _ = structs;
    // A matrix takes one location per column (GL 3.3 section 2.8.1), an array one per element.
    fn slots(t: &GlType) -> u32 {
        match t {
            GlType::Matrix { cols, .. } => u32::from(*cols),
            GlType::Array(e, n) => slots(e).saturating_mul(*n),
            _ => 1,
        }
    }
    let mut used = Vec::new();
    for (name, ty, ex, span) in &pending {
        if let Some((loc, lspan)) = ex
            && !reserve(&mut used, *loc, slots(ty))
        {
            let e = Diagnostic::error(format!("attribute `{name}` shares location {loc} with another attribute"))
                .at(vs.file, *lspan, "location used twice")
                .also(vs.file, *span, "this attribute");
            diags.push(e);
        }
    }
    plan.attributes.reserve(pending.len());
    for (name, ty, ex, _) in pending {
        let location = match ex {
            Some((l, _)) => l,
            None => allocate(&mut used, slots(&ty)),
        };
        plan.attributes.push(PAttr { name, ty, location, builtin: false });
    }
    if vs.compat() {
        let mut names: Vec<&str> = legacy::ATTRIBUTES.iter().map(|a| a.0).collect();
        names.push("gl_FogCoord");
        for n in names {
            if vs.builtins_used.contains_key(n)
                && let Some(ty) = legacy::attribute_type(n)
            {
                let location = allocate(&mut used, 1);
                plan.attributes.push(PAttr { name: n.into(), ty, location, builtin: true });
            }
        }
    }
    plan.attributes.sort_by_key(|a| a.location);
}

fn side_of(s: &StageSrc<'_>, name: &str, span: Span, quals: &crate::parse::Quals) -> Side {
    Side {
        name: name.into(),
        file: s.file,
        span,
        interp: quals.interp.map(|i| i.0),
        location: quals.layout("location").and_then(|l| l.value).map(|v| v.max(0) as u32),
        centroid: quals.centroid,
        sample: quals.sample,
        invariant: quals.invariant || (s.stage == Stage::Vertex && s.invariant_all) || s.parsed.invariant_names.iter().any(|n| n == name),
    }
}

/// GL's MAX_UNIFORM_LOCATIONS is at least 1024 (GL 4.3 table 23.53).
const MAX_UNIFORM_LOCATIONS: i64 = 1024;

/// How many uniform locations a uniform of type `ty` takes: one per element of an array and
/// per member of a struct, one for anything else (a matrix included).
fn uniform_locations(ty: &GlType, structs: &Structs) -> i64 {
    match ty {
        GlType::Array(e, n) => i64::from(*n).saturating_mul(uniform_locations(e, structs)),
        GlType::Struct(name) => structs.get(name.as_str()).map_or(1, |d| i64::from(d.uniform_locations)),
        _ => 1,
    }
}

/// `layout(location = N) uniform ...` (GLSL 4.30, GL_ARB_explicit_uniform_location): within GL's
/// MAX_UNIFORM_LOCATIONS, no two uniforms on one location, and one uniform on the same
/// location in every stage that gives it one.
fn explicit_uniform_locations(stages: &[StageSrc<'_>], diags: &mut Vec<Diagnostic>) {
    // (name, first location, count, file, span)
    let mut placed: Vec<(&str, i64, i64, FileId, Span)> = Vec::new();
    for s in stages {
        for item in &s.parsed.items {
            let Item::Var { quals, decls, .. } = item else { continue };
            let Some(loc) = quals.layout("location").and_then(|l| l.value).filter(|_| quals.storage() == Some(Storage::Uniform)) else { continue };
            for d in decls {
                let n = uniform_locations(&d.ty, &s.parsed.structs);
                if loc < 0 || loc + n > MAX_UNIFORM_LOCATIONS {
                    let e = Diagnostic::error(format!("uniform `{}` takes locations past the last one ({})", d.name, MAX_UNIFORM_LOCATIONS - 1)).at(
                        s.file,
                        d.span,
                        format!("location {loc}"),
                    );
                    diags.push(e);
                    continue;
                }
                let clash = placed
                    .iter()
                    .find(|p| (p.0 == d.name.as_str()) != (p.1 == loc && p.2 == n) || (p.0 != d.name.as_str() && loc < p.1 + p.2 && p.1 < loc + n));
                match clash {
                    Some(p) if p.0 == d.name.as_str() => {
                        let e = Diagnostic::error(format!("uniform `{}` has location {} in one shader and {loc} in the other", d.name, p.1))
                            .at(s.file, d.span, format!("location {loc}"))
                            .also(p.3, p.4, format!("location {}", p.1));
                        diags.push(e);
                    }
                    Some(p) => {
                        let e = Diagnostic::error(format!("uniform `{}` takes a location uniform `{}` has", d.name, p.0))
                            .at(s.file, d.span, format!("locations {loc} to {}", loc + n - 1))
                            .also(p.3, p.4, format!("locations {} to {}", p.1, p.1 + p.2 - 1));
                        diags.push(e);
                    }
                    None => placed.push((d.name.as_str(), loc, n, s.file, d.span)),
                }
            }
        }
    }
}

const CLIP_DISTANCE: &str = "gl_ClipDistance";

/// A redeclared built-in input or output (`in vec4 gl_FragCoord;`, `flat in vec4 gl_Color;`):
/// not a varying of the program's own (`gl_ClipDistance` is linked as one, see
/// `varyings`).
fn redeclared_builtin(stage: Stage, name: &str) -> bool {
    match stage {
        Stage::Vertex => legacy::VARYINGS.iter().any(|v| v.0 == name) || legacy::IGNORED_VS_OUTPUTS.contains(&name),
        Stage::Fragment => name == "gl_FragCoord" || legacy::VARYINGS.iter().any(|v| v.1 == name),
    }
}

/// The stage's global redeclaration of built-in `name`, with its qualifiers.
fn redeclaration<'s>(s: &'s StageSrc<'_>, name: &str) -> Option<(&'s crate::parse::Declarator, &'s crate::parse::Quals)> {
    s.parsed.items.iter().find_map(|i| match i {
        Item::Var { quals, decls, .. } => decls.iter().find(|d| d.name == name).map(|d| (d, quals)),
        _ => None,
    })
}

/// Where a stage uses `gl_ClipDistance` without declaring it (implicitly sized).
pub(crate) fn undeclared_clip_distance<'s>(s: &'s StageSrc<'_>) -> Option<&'s Span> {
    let declared = s.parsed.items.iter().any(|i| matches!(i, Item::Var { decls, .. } if decls.iter().any(|d| d.name == CLIP_DISTANCE)));
    s.builtins_used.get(CLIP_DISTANCE).filter(|_| !declared)
}

fn varyings(stages: &[StageSrc<'_>], plan: &mut Plan, diags: &mut Vec<Diagnostic>) {
    let vs = stages.iter().find(|s| s.stage == Stage::Vertex);
    let fs = stages.iter().find(|s| s.stage == Stage::Fragment);
    let mut list: Vec<PVarying> = Vec::new();
    let new = |name: &str, ty: GlType, slots: u32, is_block: bool| PVarying {
        name: name.into(),
        fs_name: name.into(),
        ty,
        location: 0,
        slots,
        interp: Interp::Smooth,
        sampling: "center",
        builtin: false,
        is_block,
        vs: None,
        fs: None,
    };
    // (stage, declared name, type, slots, is_block, side, block members with their
    // interpolation and sampling qualifiers)
    type Decl = (Stage, Name, GlType, u32, bool, Side, Option<(Vec<Member>, Vec<(Option<Interp>, bool)>)>);
    // Room for every declared input and output (and `gl_ClipDistance`).
    let declared: usize = stages
        .iter()
        .flat_map(|s| &s.parsed.items)
        .map(|i| match i {
            Item::Var { quals, decls, .. } if matches!(quals.storage(), Some(Storage::In | Storage::Out | Storage::Varying)) => decls.len(),
            Item::Block { .. } => 1,
            _ => 0,
        })
        .sum();
    let mut decls: Vec<Decl> = Vec::with_capacity(declared + 2);
    for s in stages {
        let dir_ok = |st: Option<Storage>| match s.stage {
            Stage::Vertex => matches!(st, Some(Storage::Out | Storage::Varying)),
            Stage::Fragment => matches!(st, Some(Storage::In | Storage::Varying)),
        };
        for item in &s.parsed.items {
            match item {
                Item::Var { quals, decls: ds, .. } if dir_ok(quals.storage()) => {
                    for d in ds.iter().filter(|d| !redeclared_builtin(s.stage, &d.name)) {
                        if let GlType::Struct(_) = d.ty.base()
                            && s.version.number < 150
                        {
                            let e = Diagnostic::error(format!("varying `{}` is a struct, which needs GLSL 1.50", d.name)).at(
                                s.file,
                                d.span,
                                "struct inputs and outputs are GLSL 1.50's",
                            );
                            diags.push(e);
                            continue;
                        }
                        // A struct holding a bool passes (GLSL 1.50 section 4.3.4 forbids it;
                        // Mesa takes it, flat, and so does glsl-run: `rewrite.rs` sends each
                        // bool as a `uint`). A bool itself does not, in Mesa either.
                        if d.ty.base() == &GlType::Scalar(Scalar::Bool) || matches!(d.ty.base(), GlType::Vector(Scalar::Bool, _)) {
                            diags.push(Diagnostic::error(format!("varying `{}` cannot be bool", d.name)).at(s.file, d.span, "GLSL forbids bool varyings"));
                            continue;
                        }
                        let slots = d.ty.location_slots(&s.parsed.structs);
                        decls.push((s.stage, d.name.clone(), d.ty.clone(), slots, false, side_of(s, &d.name, d.span, quals), None));
                    }
                }
                Item::Block { quals, name, name_span, members, instance, .. } if dir_ok(quals.storage()) && name != "gl_PerVertex" => {
                    // An array of blocks (`} ifc[2];`) takes the block's locations per element.
                    let elements = match instance.as_ref().map(|i| &i.ty) {
                        Some(GlType::Array(_, n)) => *n,
                        _ => 1,
                    };
                    let slots = members.iter().map(|m| m.ty.location_slots(&s.parsed.structs)).sum::<u32>() * elements;
                    let mems: Vec<Member> = members.iter().map(|m| Member { name: m.name.clone(), ty: m.ty.clone() }).collect();
                    // GLSL 1.50 section 4.3.4: an integer fragment input is `flat`. A bool
                    // member passes, flat, as Mesa takes it (the section forbids bools between
                    // stages; `rewrite.rs` sends each as a `uint`).
                    for m in members {
                        if s.stage == Stage::Fragment && m.ty.needs_flat() && m.interp != Some(Interp::Flat) {
                            let e = Diagnostic::error(format!("integer member `{}` of fragment input block `{name}` must be declared `flat`", m.name)).at(
                                s.file,
                                m.span,
                                "integers cannot be interpolated",
                            );
                            diags.push(e);
                        }
                    }
                    let needs_flat = members.iter().any(|m| m.ty.needs_flat());
                    let mut side = side_of(s, name, *name_span, quals);
                    if needs_flat && side.interp.is_none() {
                        side.interp = Some(Interp::Flat);
                    }
                    let quals_of: Vec<(Option<Interp>, bool)> = members.iter().map(|m| (m.interp, m.centroid)).collect();
                    decls.push((s.stage, name.clone(), GlType::Struct(name.clone()), slots, true, side, Some((mems, quals_of))));
                }
                _ => {}
            }
        }
    }
    // `gl_ClipDistance` read by the fragment stage (GLSL 1.30 section 7.2): declared or
    // implicitly sized, it holds the interpolated values the vertex stage wrote. Each
    // stage that does not declare it stands for `in`/`out float gl_ClipDistance[N]`, N the
    // declared size where a stage declares one, else the larger size the uses give; a vertex
    // stage that never writes it has an output nothing writes (GL leaves the values undefined).
    if let Some(f) = fs
        && let Some(&fs_span) = f.builtins_used.get(CLIP_DISTANCE)
    {
        let declared = decls.iter().find(|d| d.1 == CLIP_DISTANCE).and_then(|d| match &d.2 {
            GlType::Array(_, n) => Some(*n),
            _ => None,
        });
        let used = stages.iter().filter(|s| undeclared_clip_distance(s).is_some()).map(|s| s.clip_distance_len).max().unwrap_or(1);
        let n = declared.unwrap_or(used).clamp(1, 8);
        let ty = GlType::Array(Box::new(GlType::FLOAT), n);
        let quals = crate::parse::Quals::default();
        if let Some(v) = vs
            && !decls.iter().any(|d| d.0 == Stage::Vertex && d.1 == CLIP_DISTANCE)
        {
            let span = v.builtins_used.get(CLIP_DISTANCE).copied().unwrap_or(fs_span);
            let first_fs = decls.iter().position(|d| d.0 == Stage::Fragment).unwrap_or(decls.len());
            decls.insert(first_fs, (Stage::Vertex, CLIP_DISTANCE.into(), ty.clone(), n, false, side_of(v, CLIP_DISTANCE, span, &quals), None));
        }
        if undeclared_clip_distance(f).is_some() {
            decls.push((Stage::Fragment, CLIP_DISTANCE.into(), ty, n, false, side_of(f, CLIP_DISTANCE, fs_span, &quals), None));
        }
    }
    // (block name, members with their qualifiers, locations taken)
    type BlockDecl = (Name, (Vec<Member>, Vec<(Option<Interp>, bool)>), u32);
    let mut block_members: Vec<BlockDecl> = Vec::new();
    list.reserve(decls.len());
    for (stage, name, ty, slots, is_block, side, mems) in decls {
        match stage {
            Stage::Vertex => {
                let mut v = new(&name, ty, slots, is_block);
                v.vs = Some(side);
                if let Some(m) = mems {
                    block_members.push((name.clone(), m, slots));
                }
                list.push(v);
            }
            // Both stages giving a location: they match by location (GLSL 4.10 section 4.4.1),
            // whatever the names; else by name.
            Stage::Fragment => match list
                .iter()
                .position(|v| {
                    side.location.is_some() && !is_block && !v.is_block && v.fs.is_none() && v.vs.as_ref().is_some_and(|s| s.location == side.location)
                })
                .or_else(|| list.iter().position(|v| v.vs.is_some() && v.name == name && v.is_block == is_block))
                .map(|k| &mut list[k])
            {
                Some(v) => {
                    let vsd = v.vs.as_ref().map_or((0, Span::default()), |s| (s.file, s.span));
                    let types_match = if is_block {
                        // The same members, of the same types, with the same qualifiers, and
                        // the same number of block elements (GLSL 1.50 section 4.3.7).
                        let vb = block_members.iter().find(|b| b.0 == name);
                        vb.is_some_and(|(_, (vm, vq), vslots)| {
                            let (fm, fq) = mems.as_ref().map_or((&[][..], &[][..]), |(m, q)| (m.as_slice(), q.as_slice()));
                            vm.len() == fm.len() && vm.iter().zip(fm).all(|(a, b)| a.name == b.name && a.ty == b.ty) && vq.as_slice() == fq && *vslots == slots
                        })
                    } else if let Some(vst) = vs {
                        // Struct varyings match member by member (names and types).
                        same_type(&v.ty, &vst.parsed.structs, &ty, fs.map_or(&vst.parsed.structs, |f| &f.parsed.structs))
                    } else {
                        v.ty == ty
                    };
                    if !types_match && is_block {
                        let e = Diagnostic::error(format!("interface block `{name}` is declared differently in the two shaders"))
                            .at(side.file, side.span, "in the fragment shader")
                            .also(vsd.0, vsd.1, "in the vertex shader")
                            .note("the blocks match in members, their types and qualifiers, and the number of elements (GLSL 1.50 section 4.3.7)");
                        diags.push(e);
                    } else if !types_match {
                        let e = Diagnostic::error(format!("varying `{name}` has different types in the two shaders"))
                            .at(side.file, side.span, format!("{ty} in the fragment shader"))
                            .also(vsd.0, vsd.1, format!("{} in the vertex shader", v.ty));
                        diags.push(e);
                    }
                    // GLSL 1.10 and 1.20 (Mesa's linker): a varying the fragment stage reads
                    // is one the vertex stage writes somewhere (1.30 on leave it undefined).
                    if let (Some(vst), Some(fst)) = (vs, fs)
                        && vst.version.number < 130
                        && !is_block
                        && fst.is_used(&name)
                        && !vst.checked.globals_written.contains(v.name.as_str())
                    {
                        let e = Diagnostic::error(format!("fragment shader varying `{name}` is not written by the vertex shader"))
                            .at(side.file, side.span, "read here, never written")
                            .also(vsd.0, vsd.1, "declared by the vertex shader, which never writes it")
                            .note(format!("GLSL {}.{:02} (as Mesa links it) refuses a varying the fragment shader reads and the vertex shader never writes; from GLSL 1.30 its value is undefined", vst.version.number / 100, vst.version.number % 100));
                        diags.push(e);
                    }
                    v.fs = Some(side);
                }
                None => {
                    // GL 4.1 / ARB_separate_shader_objects: both sides with the same explicit
                    // location match whatever their names.
                    let by_loc = side.location.and_then(|l| {
                        list.iter_mut().find(|v| v.fs.is_none() && !v.is_block && !is_block && v.vs.as_ref().is_some_and(|s| s.location == Some(l)))
                    });
                    if let Some(v) = by_loc {
                        if v.ty != ty {
                            let vsd = v.vs.as_ref().map_or((0, Span::default()), |s| (s.file, s.span));
                            let e = Diagnostic::error(format!("varying at location {} has different types in the two shaders", side.location.unwrap_or(0)))
                                .at(side.file, side.span, format!("{ty} in the fragment shader"))
                                .also(vsd.0, vsd.1, format!("{} in the vertex shader", v.ty));
                            diags.push(e);
                        }
                        v.fs_name = name.clone();
                        v.fs = Some(side);
                        continue;
                    }
                    if vs.is_some() {
                        // GL links a program whose fragment stage reads an input no vertex
                        // output writes (Mesa, GLSL 1.30-4.10: the value is undefined), but
                        // that is a typo or a missing geometry or tessellation stage, whose
                        // values glsl-run cannot know: refused. One that is never read is
                        // accepted (an output nothing writes stands for it).
                        let read = fs.is_some_and(|f| f.is_used(&name));
                        if read || is_block || matches!(ty.base(), GlType::Matrix { .. }) {
                            let link_rule = if side.location.is_some() {
                                "OpenGL links varyings by name, or by `layout(location)` when both shaders give one: no vertex output has either"
                            } else {
                                "OpenGL links varyings by name: a vertex shader `out` with the same name and type writes it"
                            };
                            let e = Diagnostic::error(format!("fragment shader input `{name}` is not written by the vertex shader"))
                                .at(side.file, side.span, "no vertex shader output has this name")
                                .note(link_rule)
                                .note("glsl-run runs the vertex and fragment stages only: if a geometry or tessellation shader writes it, that stage is missing here");
                            diags.push(e);
                            continue;
                        }
                    }
                    let mut v = new(&name, ty, slots, is_block);
                    v.fs = Some(side);
                    list.push(v);
                }
            },
        }
    }
    // Built-in varyings of the compatibility profile, used or redeclared (`flat out vec4
    // gl_FrontColor;`, `varying vec4 gl_TexCoord[4];`): a redeclaration gives the qualifiers and
    // the size, and each stage's qualifiers are compared as a user varying's are.
    for (vs_name, fs_name, _) in legacy::VARYINGS {
        let vs_decl = vs.filter(|s| s.compat()).and_then(|s| redeclaration(s, vs_name));
        let fs_decl = fs.filter(|s| s.compat()).and_then(|s| redeclaration(s, fs_name));
        let in_vs = vs.is_some_and(|s| s.compat() && s.builtins_used.contains_key(vs_name)) || vs_decl.is_some();
        let in_fs = fs.is_some_and(|s| s.compat() && s.builtins_used.contains_key(fs_name)) || fs_decl.is_some();
        if !in_vs && !in_fs {
            continue;
        }
        let declared = [vs_decl, fs_decl].into_iter().flatten().filter_map(|(d, _)| match &d.ty {
            GlType::Array(_, n) => Some(*n),
            _ => None,
        });
        let n = stages.iter().map(|s| s.tex_coord_len).chain(declared).max().unwrap_or(1);
        let Some(ty) = legacy::varying_type(vs_name, n) else { continue };
        let slots = ty.location_slots(&Structs::default());
        let mut v = new(vs_name, ty, slots, false);
        v.fs_name = fs_name.into();
        v.builtin = true;
        let side = |st: &StageSrc<'_>, name: &str, decl: Option<(&crate::parse::Declarator, &crate::parse::Quals)>| match decl {
            Some((d, q)) => side_of(st, name, d.span, q),
            None => side_of(st, name, st.builtins_used.get(name).copied().unwrap_or_default(), &crate::parse::Quals::default()),
        };
        v.vs = vs.filter(|_| in_vs).map(|st| side(st, vs_name, vs_decl));
        v.fs = fs.filter(|_| in_fs).map(|st| side(st, fs_name, fs_decl));
        list.push(v);
    }
    // Interpolation, as GL 3.30/4.10 requires: the same qualifier in both stages, and `flat`
    // for integer fragment inputs. Before GLSL 4.40 the qualifiers are compared as written, so
    // `smooth` and none differ (measured: Mesa refuses `smooth out` with a plain `in`); the
    // members of blocks only when both give one.
    let written = |i: Option<Interp>| i.map_or_else(|| "no interpolation qualifier".to_string(), |i| format!("`{}`", interp_name(i)));
    for v in &mut list {
        let (vi, fi) = (v.vs.as_ref().and_then(|s| s.interp), v.fs.as_ref().and_then(|s| s.interp));
        let differ = if v.is_block { vi.is_some() && fi.is_some() && vi != fi } else { vi != fi };
        // An integer input without `flat` gets the error that says so (below), not this one.
        let differ = differ && !(v.ty.needs_flat() && fi != Some(Interp::Flat));
        if differ && let (Some(vsd), Some(fsd)) = (&v.vs, &v.fs) {
            let e = Diagnostic::error(format!(
                "varying `{}` has different interpolation qualifiers in the two shaders: the vertex shader output specifies {}, the fragment shader input {} (before GLSL 4.40 they must be the same)",
                v.name,
                written(vi),
                written(fi)
            ))
            .at(fsd.file, fsd.span, format!("{} in the fragment shader", written(fi)))
            .also(vsd.file, vsd.span, format!("{} in the vertex shader", written(vi)));
            diags.push(e);
        }
        // `sample` (GLSL 4.00 section 4.3.4, as Mesa links) and `invariant` (GLSL 4.10
        // section 4.6.1: "the invariance of outputs and inputs must match"; Mesa from 1.10 on)
        // are on both sides or on neither.
        if let (Some(vsd), Some(fsd)) = (&v.vs, &v.fs)
            && !v.builtin
        {
            for (word, in_vs, in_fs) in [("sample", vsd.sample, fsd.sample), ("invariant", vsd.invariant, fsd.invariant)] {
                if in_vs == in_fs {
                    continue;
                }
                let (with, without) = if in_vs { ("vertex shader output", "fragment shader input") } else { ("fragment shader input", "vertex shader output") };
                let e = Diagnostic::error(format!("varying `{}` is `{word}` as the {with} but not as the {without}", v.name))
                    .at(fsd.file, fsd.span, "in the fragment shader")
                    .also(vsd.file, vsd.span, "in the vertex shader")
                    .note(format!("declare it `{word}` in both shaders, or in neither"));
                diags.push(e);
            }
        }
        v.interp = fi.or(vi).unwrap_or(Interp::Smooth);
        if v.ty.needs_flat() && (v.interp != Interp::Flat || (v.fs.is_some() && fi != Some(Interp::Flat))) {
            if let Some(fsd) = v.fs.as_ref().filter(|_| !v.is_block) {
                let (what, why) = if v.ty.scalar() == Some(Scalar::Double) {
                    ("double-precision", "doubles are not interpolated")
                } else {
                    ("integer", "integers cannot be interpolated")
                };
                let e = Diagnostic::error(format!("{what} fragment shader input `{}` must be declared `flat`", v.name)).at(fsd.file, fsd.span, why);
                diags.push(e);
            }
            v.interp = Interp::Flat;
        }
        let sides = [&v.vs, &v.fs];
        if sides.iter().any(|s| s.as_ref().is_some_and(|s| s.sample)) {
            v.sampling = "sample";
        } else if sides.iter().any(|s| s.as_ref().is_some_and(|s| s.centroid)) {
            v.sampling = "centroid";
        }
    }
    // Locations: explicit ones first, then in declaration order.
    let mut used = Vec::new();
    for v in &mut list {
        let (a, b) = (v.vs.as_ref().and_then(|s| s.location), v.fs.as_ref().and_then(|s| s.location));
        if let (Some(x), Some(y)) = (a, b)
            && x != y
            && let Some(fsd) = &v.fs
        {
            let e = Diagnostic::error(format!("varying `{}` has location {x} in the vertex shader and {y} in the fragment shader", v.name)).at(
                fsd.file,
                fsd.span,
                "locations differ",
            );
            diags.push(e);
        }
        if let Some(l) = a.or(b) {
            v.location = l;
            if !reserve(&mut used, l, v.slots)
                && let Some(side) = v.fs.as_ref().or(v.vs.as_ref())
            {
                let e =
                    Diagnostic::error(format!("varying `{}` overlaps another varying's location", v.name)).at(side.file, side.span, format!("location {l}"));
                diags.push(e);
            }
        }
    }
    for v in &mut list {
        if v.vs.as_ref().and_then(|s| s.location).or(v.fs.as_ref().and_then(|s| s.location)).is_none() {
            v.location = allocate(&mut used, v.slots);
        }
    }
    plan.packed = pack_varyings(&list);
    plan.varyings = list;
}

/// GL packs varyings into vec4s (GLSL 4.10 section 4.3.4's "shared" components; the 64
/// components GL 3.x guarantees), WebGPU gives each its own locations, of which an adapter
/// need have only 16. A program that needs more is packed here: each scalar or vector (each
/// element of an array) goes to the first slot of its kind with room — smooth, noperspective
/// or centroid floats per interpolation, and every flat value as the bits of a `uvec4`.
/// Programs with blocks, matrices, structs, built-in varyings or explicit locations keep
/// their locations (no packing).
fn pack_varyings(list: &[PVarying]) -> Vec<PackedSlot> {
    let needed = list.iter().map(|v| v.location + v.slots).max().unwrap_or(0);
    let explicit = |v: &PVarying| v.vs.as_ref().and_then(|s| s.location).or(v.fs.as_ref().and_then(|s| s.location)).is_some();
    let leaf = |t: &GlType| match t {
        GlType::Scalar(s) if *s != Scalar::Bool && *s != Scalar::Double => Some((*s, 1u8)),
        GlType::Vector(s, n) if *s != Scalar::Bool && *s != Scalar::Double => Some((*s, *n)),
        _ => None,
    };
    let packable = |v: &PVarying| {
        !v.builtin
            && !v.is_block
            && !explicit(v)
            && v.vs.is_some()
            && v.fs.is_some()
            && leaf(match &v.ty {
                GlType::Array(e, _) => e,
                t => t,
            })
            .is_some()
    };
    if needed <= crate::conventions::INTER_STAGE_LOCATIONS || !list.iter().all(packable) {
        return Vec::new();
    }
    let mut slots: Vec<PackedSlot> = Vec::new();
    let mut used: Vec<u8> = Vec::new();
    for (k, v) in list.iter().enumerate() {
        let (elem, count) = match &v.ty {
            GlType::Array(e, n) => (&**e, Some(*n)),
            t => (t, None),
        };
        let Some((scalar, comps)) = leaf(elem) else { return Vec::new() };
        let bits = v.interp == Interp::Flat;
        for element in count.map_or(vec![None], |n| (0..n).map(Some).collect()) {
            let fits = |s: &PackedSlot, u: u8| s.bits == bits && s.interp == v.interp && s.sampling == v.sampling && u + comps <= 4;
            let at = match slots.iter().zip(&used).position(|(s, &u)| fits(s, u)) {
                Some(i) => i,
                None => {
                    slots.push(PackedSlot { location: slots.len() as u32, bits, interp: v.interp, sampling: v.sampling, parts: Vec::new() });
                    used.push(0);
                    slots.len() - 1
                }
            };
            slots[at].parts.push(PackedPart { varying: k, element, offset: used[at], comps, scalar });
            used[at] += comps;
        }
    }
    slots
}

fn interp_name(i: Interp) -> &'static str {
    i.word()
}

fn outputs(fs: &StageSrc<'_>, plan: &mut Plan, diags: &mut Vec<Diagnostic>) {
    let mut pending = Vec::with_capacity(4);
    for item in &fs.parsed.items {
        let Item::Var { quals, decls, .. } = item else { continue };
        if quals.storage() != Some(Storage::Out) {
            continue;
        }
        for d in decls {
            // GLSL 4.10 section 4.3.6: float, int and uint scalars and vectors, and arrays of them.
            let element = match &d.ty {
                GlType::Array(e, _) => e.as_ref(),
                t => t,
            };
            let allowed =
                matches!(element, GlType::Scalar(Scalar::Float | Scalar::Int | Scalar::Uint) | GlType::Vector(Scalar::Float | Scalar::Int | Scalar::Uint, _));
            if !allowed {
                let e = Diagnostic::error(format!("fragment shader output `{}` cannot have type {}", d.name, d.ty))
                    .at(fs.file, d.span, format!("type {}", d.ty))
                    .note("a fragment output is a float, int or uint scalar or vector, or an array of them");
                diags.push(e);
                continue;
            }
            let explicit = quals.layout("location").and_then(|l| l.value).map(|v| v.max(0) as u32);
            // `layout(location = 0, index = 1)`: the second colour of dual-source blending
            // (GLSL 3.30 section 4.3.8.2). It reaches no colour buffer: with blending off (the
            // only way glsl-run draws) GL ignores it, and it stays a private variable here.
            if let Some(index) = quals.layout("index") {
                let bad = match (index.value, explicit) {
                    (_, None) => Some("an output with an explicit `index` needs an explicit `location` too".to_string()),
                    (Some(0), _) => None,
                    (Some(1), Some(0)) => {
                        plan.dual_source.push(d.name.clone());
                        continue;
                    }
                    (Some(1), Some(l)) => Some(format!("a second blend source (`index = 1`) is at location 0 (GL_MAX_DUAL_SOURCE_DRAW_BUFFERS is 1), not {l}")),
                    _ => Some("`index` is 0 or 1".to_string()),
                };
                if let Some(m) = bad {
                    diags.push(Diagnostic::error(m).at(fs.file, index.span, "index"));
                    continue;
                }
            }
            pending.push((d.name.clone(), d.ty.clone(), explicit, d.span));
        }
    }
    let legacy_color = fs.builtins_used.get("gl_FragColor").copied();
    let legacy_data = fs.builtins_used.get("gl_FragData").copied();
    // Only an output the shader uses clashes with the built-ins (Mesa takes a declared,
    // unused `out` beside gl_FragColor).
    if let (Some((name, _, _, span)), Some(lspan)) = (pending.iter().find(|p| fs.is_used(&p.0)), legacy_color.or(legacy_data)) {
        let e = Diagnostic::error(format!("the shader writes both `out {name}` and a gl_FragColor/gl_FragData built-in"))
            .at(fs.file, lspan, "built-in output")
            .also(fs.file, *span, "declared output");
        diags.push(e);
    }
    if legacy_color.or(legacy_data).is_some() {
        // The unused outputs beside the built-ins are not written to naga's text at all.
        pending.retain(|p| fs.is_used(&p.0));
    }
    let mut used = Vec::new();
    for (name, ty, ex, span) in &pending {
        if let Some(l) = ex
            && !reserve(&mut used, *l, ty.location_slots(&fs.parsed.structs))
        {
            diags.push(Diagnostic::error(format!("fragment output `{name}` overlaps another output at location {l}")).at(
                fs.file,
                *span,
                "location used twice",
            ));
        }
    }
    // GL_MAX_DRAW_BUFFERS colour outputs (8, GL 3.3's minimum and gl_MaxDrawBuffers).
    let draw_buffers = crate::consteval::gl_constant("gl_MaxDrawBuffers").map_or(8, |(v, _)| v as u32);
    plan.outputs.reserve(pending.len() + 1);
    for (name, ty, ex, span) in pending {
        let slots = ty.location_slots(&fs.parsed.structs);
        let location = match ex {
            Some(l) => l,
            None => allocate(&mut used, slots),
        };
        if location + slots > draw_buffers {
            let what = if ex.is_some() { format!("at location {location}") } else { format!("of {slots} locations") };
            diags.push(Diagnostic::error(format!("fragment output `{name}` {what} is past the {draw_buffers} colour outputs GL has (gl_MaxDrawBuffers)")).at(
                fs.file,
                span,
                "too many colour outputs",
            ));
            continue;
        }
        plan.outputs.push(POutput { name, ty, location, builtin: false });
    }
    if legacy_color.is_some() {
        plan.outputs.push(POutput { name: "gl_FragColor".into(), ty: legacy::vec(4), location: 0, builtin: true });
    } else if legacy_data.is_some() {
        let n = fs.frag_data_len.max(1);
        plan.outputs.push(POutput { name: "gl_FragData".into(), ty: GlType::Array(Box::new(legacy::vec(4)), n), location: 0, builtin: true });
    }
}
