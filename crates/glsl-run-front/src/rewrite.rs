//! One stage, from the user's GLSL to the GLSL 4.50 naga accepts, with OpenGL's meaning kept.
//!
//! [`emit`] writes a stage (as `analyze.rs` read it) again for naga, following the program's [`Plan`] (made by
//! `link.rs`): `#version 450 core`; `in`/`out` with the locations the plan gives; loose uniforms
//! gathered into one block; samplers split into texture + sampler bindings; legacy built-ins
//! declared; function bodies with their sampler uses and legacy calls rewritten; and, in the
//! vertex stage, a `main` that calls the user's and then applies GL's clip conventions.
//! Every written token maps back to a user token (see `emit.rs`).

use crate::analyze::StageSrc;
use crate::conventions::{
    DEFAULT_BLOCK_BINDING, FRAMEBUFFER_HEIGHT, NONFINITE_OUTPUT, NUM_SAMPLES, SAMPLE_MASK_IN, SAMPLE_MASK_LOCATION, SAMPLE_MASK_OUT, sampler_binding_names,
};
use crate::diag::Diagnostic;
use crate::emit::Out;
use crate::legacy;
use crate::link::Plan;
use crate::parse::{self, Interp, Item, Storage};
use crate::print::Printer;
use crate::source::{Span, Stage};
use crate::types::{GlType, Scalar};

/// The decimal text of a number, without allocating for small ones (locations, bindings).
fn num_text(n: u32) -> std::borrow::Cow<'static, str> {
    const N: [&str; 32] = [
        "0", "1", "2", "3", "4", "5", "6", "7", "8", "9", "10", "11", "12", "13", "14", "15", "16", "17", "18", "19", "20", "21", "22", "23", "24", "25", "26",
        "27", "28", "29", "30", "31",
    ];
    N.get(n as usize).map_or_else(|| n.to_string().into(), |s| std::borrow::Cow::Borrowed(*s))
}

/// Writes the stage for naga.
pub(crate) fn emit(src: &StageSrc<'_>, plan: &Plan, diags: &mut Vec<Diagnostic>) -> Out {
    let mut e = Emitter { p: Printer::new(src, plan, diags), lowered: Vec::new(), matrix_inputs: Vec::new(), wide_outputs: Vec::new() };
    e.p.out.main_span = src.parsed.items.iter().find_map(|i| match i {
        Item::Function { name, name_span, body: Some(_), .. } if name == "main" => Some(*name_span),
        _ => None,
    });
    e.stage();
    let mut out = e.p.out;
    out.sites = std::mem::take(&mut e.p.low.sites);
    out
}

struct Emitter<'s, 'a, 'p, 'd> {
    /// Writes tokens and function bodies.
    p: Printer<'s, 'a, 'p, 'd>,
    /// Varyings WGSL cannot pass as declared (matrices, blocks holding them): a private copy the
    /// shader uses, and interface variables the stage wrapper copies to or from.
    lowered: Vec<Lowered>,
    /// Matrix vertex inputs, assembled from their columns before the user's `main`.
    matrix_inputs: Vec<(String, Span)>,
    /// Narrow colour outputs written to their `vec4` outputs after `main` (see `narrow_output`).
    wide_outputs: Vec<(String, Span)>,
}

/// One interface variable standing for (part of) a lowered varying.
struct Lowered {
    /// The private value is stored wider than the interface variable (a `vec4` column of a
    /// `matCx4` standing for a `matCx2` member: `Widened` with 2 components; a widened array
    /// element): unpacked on the way out, packed on the way in.
    widen: Option<crate::lower::Stored>,
    /// The private value, as GLSL: `TBN`, `vs_out . FragPos`, `vs_out . TBN [ 1 ]`.
    private: String,
    /// The interface variable.
    io: String,
    /// The declaration it comes from.
    span: Span,
}

fn interp_word(i: Interp) -> &'static str {
    match i {
        Interp::Smooth => "smooth",
        Interp::Flat => "flat",
        Interp::NoPerspective => "noperspective",
    }
}

impl<'s, 'a, 'p, 'd> Emitter<'s, 'a, 'p, 'd> {
    fn stage(&mut self) {
        let src = self.p.src;
        let stage = src.stage;
        let vspan = src.version.span;
        self.p.out.ts("#version 450 core", vspan);
        self.p.out.nl();
        self.state_structs();
        // Declarations in order; functions after all of them (every global a function can use is
        // then declared before it, wherever the user put it).
        for item in &src.parsed.items {
            match item {
                Item::Raw(r) => {
                    // `precision highp sampler2D;` means nothing in desktop GL, and naga's
                    // GLSL front end refuses it.
                    let toks = &src.toks;
                    let sampler_precision =
                        toks.get(r.start).is_some_and(|t| t.is("precision")) && r.clone().any(|k| GlType::sampler_from_keyword(toks[k].text).is_some());
                    if !sampler_precision {
                        self.p.range(r.clone());
                        self.p.out.nl();
                    }
                }
                Item::Struct { name, span, members } => {
                    let structs = &src.parsed.structs;
                    let kept: Vec<_> = members.iter().filter(|m| m.ty.component_count(structs) > 0).collect();
                    if kept.is_empty() {
                        continue;
                    }
                    self.p.out.t("struct", *span);
                    self.p.out.t(name, *span);
                    self.p.out.t("{", *span);
                    for m in kept {
                        if let Some((unit, len)) = crate::lower::stored_member(&m.ty) {
                            // naga lays every struct out as std140: it refuses matCx2 members
                            // (gfx-rs/wgpu#4375) and gives `float a[2]` a 16-byte stride no
                            // float[2] value has. Stored as matCx4 / vec4 units, whose layout
                            // is std140's; the printer converts at each use (`lower::Stored`).
                            self.p.out.t(&unit.stored_type(), m.span);
                            self.p.ident(&m.name, m.span);
                            if let Some(n) = len {
                                self.p.out.ts(&format!("[ {n} ]"), m.span);
                            }
                        } else {
                            self.p.range(m.ty_range.clone());
                            self.p.ident(&m.name, m.span);
                            self.p.range(m.arr.clone());
                        }
                        self.p.out.t(";", m.span);
                    }
                    self.p.out.t("}", *span);
                    self.p.out.t(";", *span);
                    self.p.out.nl();
                }
                Item::Var { quals, ty_range, decls, range, .. } => match (quals.storage(), stage) {
                    (Some(Storage::Uniform), _) => {}
                    (Some(Storage::In | Storage::Attribute), Stage::Vertex) => {
                        for d in decls {
                            if let Some(a) = self.p.plan.attributes.iter().find(|a| a.name == d.name && !a.builtin) {
                                if matches!(d.ty, GlType::Scalar(Scalar::Double) | GlType::Vector(Scalar::Double, _)) {
                                    // WebGPU has no 64-bit vertex formats: the data arrives as
                                    // 32-bit floats (as a scene holds it), widened before `main`.
                                    self.p.range(ty_range.clone());
                                    self.p.ident(&d.name, d.span);
                                    self.p.out.t(";", d.span);
                                    self.p.out.nl();
                                    let private = if legacy::needs_rename(&d.name, self.p.src.lang()) { format!("{}_", d.name) } else { d.name.to_string() };
                                    let (single, double) = match d.ty {
                                        GlType::Vector(_, n) => (format!("vec{n}"), format!("dvec{n}")),
                                        _ => ("float".to_string(), "double".to_string()),
                                    };
                                    let io = format!("{}_glsl_run_f32", d.name);
                                    self.layout_location(a.location, d.span);
                                    self.p.out.ts(&format!("in {single} {io} ;"), d.span);
                                    self.p.out.nl();
                                    self.matrix_inputs.push((format!("{private} = {double} ( {io} ) ;"), d.span));
                                    continue;
                                }
                                if let GlType::Matrix { cols, rows, double } = d.ty {
                                    // WGSL takes no matrix as a vertex input: one vector per
                                    // column, at consecutive locations, assembled before `main`
                                    // (a double matrix's columns arrive as 32-bit floats).
                                    self.p.range(ty_range.clone());
                                    self.p.ident(&d.name, d.span);
                                    self.p.out.t(";", d.span);
                                    self.p.out.nl();
                                    let private = if legacy::needs_rename(&d.name, self.p.src.lang()) { format!("{}_", d.name) } else { d.name.to_string() };
                                    let mut columns = Vec::new();
                                    for c in 0..cols {
                                        let io = format!("{}_glsl_run_col{c}", d.name);
                                        self.layout_location(a.location + u32::from(c), d.span);
                                        self.p.out.t("in", d.span);
                                        self.p.out.t(&format!("vec{rows}"), d.span);
                                        self.p.out.t(&io, d.span);
                                        self.p.out.t(";", d.span);
                                        self.p.out.nl();
                                        columns.push(if double { format!("dvec{rows} ( {io} )") } else { io });
                                    }
                                    self.matrix_inputs.push((format!("{private} = {} ( {} ) ;", d.ty, columns.join(" , ")), d.span));
                                    continue;
                                }
                                if let GlType::Array(elem, n) = &d.ty {
                                    // WGSL takes no array as a vertex input: one input per
                                    // element (per column of a matrix element), at consecutive
                                    // locations, assembled before `main`.
                                    self.p.range(ty_range.clone());
                                    self.p.ident(&d.name, d.span);
                                    self.decl_dims(d);
                                    self.p.out.t(";", d.span);
                                    self.p.out.nl();
                                    let private = if legacy::needs_rename(&d.name, self.p.src.lang()) { format!("{}_", d.name) } else { d.name.to_string() };
                                    let (columns, rows) = match **elem {
                                        GlType::Matrix { cols, rows, .. } => (u32::from(cols), Some(rows)),
                                        _ => (1, None),
                                    };
                                    for k in 0..*n {
                                        let mut parts = Vec::new();
                                        for c in 0..columns {
                                            let io = format!("{}_glsl_run_elem{k}_{c}", d.name);
                                            self.layout_location(a.location + k * columns + c, d.span);
                                            self.p.out.t("in", d.span);
                                            match rows {
                                                Some(r) => self.p.out.t(&format!("vec{r}"), d.span),
                                                None => self.p.out.t(&elem.to_string(), d.span),
                                            }
                                            self.p.out.t(&io, d.span);
                                            self.p.out.t(";", d.span);
                                            self.p.out.nl();
                                            parts.push(io);
                                        }
                                        let value = if rows.is_some() { format!("{elem} ( {} )", parts.join(" , ")) } else { parts.join(" , ") };
                                        self.matrix_inputs.push((format!("{private} [ {k} ] = {value} ;"), d.span));
                                    }
                                    continue;
                                }
                                self.layout_location(a.location, d.span);
                                self.p.out.t("in", d.span);
                                self.p.range(ty_range.clone());
                                self.p.ident(&d.name, d.span);
                                self.decl_dims(d);
                                self.p.out.t(";", d.span);
                                self.p.out.nl();
                            }
                        }
                    }
                    (Some(Storage::Out), Stage::Fragment) => {
                        for d in decls {
                            if self.p.plan.dual_source.contains(&d.name) {
                                self.private_decl(ty_range.clone(), d);
                                continue;
                            }
                            if let Some(o) = self.p.plan.outputs.iter().find(|o| o.name == d.name) {
                                if let Some((comps @ 1..=3, elems)) = crate::types::output_components(&d.ty) {
                                    self.narrow_output(d, o.location, comps, elems, ty_range.clone());
                                    continue;
                                }
                                self.layout_location(o.location, d.span);
                                self.p.out.t("out", d.span);
                                self.p.range(ty_range.clone());
                                self.p.ident(&d.name, d.span);
                                self.decl_dims(d);
                                self.p.out.t(";", d.span);
                                self.p.out.nl();
                            }
                        }
                    }
                    (Some(s @ (Storage::In | Storage::Out | Storage::Varying)), _) => {
                        let dir = if stage == Stage::Vertex { "out" } else { "in" };
                        if (s == Storage::In && stage == Stage::Vertex) || (s == Storage::Out && stage == Stage::Fragment) {
                            continue;
                        }
                        for d in decls {
                            let Some(v) = self.p.plan.varying(stage, &d.name) else { continue };
                            if !self.p.plan.packed.is_empty() {
                                // Packed (see `packed_varyings`): a private value here.
                                self.private_decl(ty_range.clone(), d);
                                continue;
                            }
                            if let GlType::Matrix { cols, rows, double } = d.ty {
                                // WGSL passes no matrices between stages: one vector per column.
                                self.p.range(ty_range.clone());
                                self.p.ident(&d.name, d.span);
                                self.p.out.t(";", d.span);
                                self.p.out.nl();
                                let base = d.name.clone();
                                self.lowered_columns(v, v.location, &base, &base, cols, rows, double, dir, d.span);
                                continue;
                            }
                            if matches!(d.ty.base(), GlType::Struct(_) | GlType::Matrix { .. }) {
                                // A struct varying (or an array of structs or matrices): a private
                                // value, and one interface variable per leaf, copied in the wrappers.
                                self.p.range(ty_range.clone());
                                self.p.ident(&d.name, d.span);
                                self.decl_dims(d);
                                self.p.out.t(";", d.span);
                                self.p.out.nl();
                                let mut loc = v.location;
                                let private = if legacy::needs_rename(&d.name, self.p.src.lang()) { format!("{}_", d.name) } else { d.name.to_string() };
                                self.leaf_varyings(v, None, &private, &format!("{}_glsl_run", d.name), &d.ty.clone(), &mut loc, dir, d.span);
                                continue;
                            }
                            if matches!(d.ty.base(), GlType::Matrix { .. }) {
                                let e = Diagnostic::error(format!("varying `{}` is an array of matrices, which is not supported", d.name)).at(
                                    self.p.src.file,
                                    d.span,
                                    "pass the columns as vec varyings",
                                );
                                self.p.diags.push(e);
                                continue;
                            }
                            self.layout_location(v.location, d.span);
                            self.varying_quals(v, d.span);
                            self.p.out.t(dir, d.span);
                            self.p.range(ty_range.clone());
                            self.p.ident(&d.name, d.span);
                            self.decl_dims(d);
                            self.p.out.t(";", d.span);
                            self.p.out.nl();
                        }
                    }
                    (Some(Storage::Attribute), Stage::Fragment) => {}
                    // Several names with array dimensions are written one by one too: naga
                    // gives the dimensions of one to the next (`vec4 a[5], b[3];`).
                    // So is a declaration that declares its struct type too (`struct S { ... } s;`,
                    // the struct written above as an item of its own).
                    (None | Some(Storage::Const), _)
                        if decls.iter().any(|d| self.declarator_rewritten(d))
                            || (decls.len() > 1 && decls.iter().any(|d| !d.arr.is_empty()))
                            || range.clone().any(|k| self.p.src.toks[k].is("struct") || self.p.src.toks[k].is("{")) =>
                    {
                        // Written declarator by declarator: initializers that are not constant
                        // run at the start of `main` (and constants naga cannot hold, infinities
                        // and NaNs, become variables); sizes taken from uses or initializers
                        // are written out; initializers the printer rewrites go through it.
                        let storage = quals.storage();
                        for d in decls {
                            let moved = d.init_expr.is_some_and(|e| self.p.low.moved_inits.contains(&e));
                            if storage == Some(Storage::Const) && !moved {
                                self.p.out.t("const", d.span);
                            }
                            self.p.range(ty_range.clone());
                            self.p.ident(&d.name, d.span);
                            self.decl_dims(d);
                            if let Some(e) = d.init_expr.filter(|_| !moved) {
                                self.p.out.t("=", d.span);
                                self.p.initializer(e);
                            }
                            self.p.out.t(";", d.span);
                            self.p.out.nl();
                        }
                    }
                    (Some(Storage::Const) | None, _) => {
                        self.p.range(range.clone());
                        self.p.out.nl();
                    }
                },
                Item::Block { quals, name, name_span, members, instance, span } => {
                    if name == "gl_PerVertex" {
                        continue;
                    }
                    let span = *span;
                    match quals.storage() {
                        Some(Storage::Uniform) if instance.as_ref().is_some_and(|i| !i.arr.is_empty()) => {
                            if let Some(inst) = instance {
                                self.block_elements(name, members, inst, span);
                            }
                            continue;
                        }
                        Some(Storage::Uniform) => {
                            let Some(b) = self.p.plan.blocks.iter().find(|b| b.name == *name) else { continue };
                            if !b.stages.contains(&stage) {
                                continue;
                            }
                            self.p.out.ts("layout ( std430 , binding =", span);
                            self.p.out.t(&num_text(b.binding), span);
                            self.p.out.t(")", span);
                            self.p.out.t("uniform", span);
                        }
                        _ => {
                            let Some(v) = self.p.plan.varying(stage, name) else { continue };
                            // Matrices and arrays: naga gives each block member one location, so
                            // members that take several are declared one by one.
                            let array_of_blocks = instance.as_ref().is_some_and(|i| !i.arr.is_empty());
                            if array_of_blocks
                                || members.iter().any(|m| {
                                    matches!(m.ty.base(), GlType::Matrix { .. } | GlType::Struct(_)) || matches!(m.ty, GlType::Array(..)) || m.interp.is_some()
                                })
                            {
                                self.lowered_block(v, name, members, instance.as_ref(), span);
                                continue;
                            }
                            self.layout_location(v.location, span);
                            self.varying_quals(v, span);
                            self.p.out.t(if stage == Stage::Vertex { "out" } else { "in" }, span);
                        }
                    }
                    self.p.out.t(name, *name_span);
                    self.p.out.t("{", span);
                    self.member_decls(members);
                    self.p.out.t("}", span);
                    if let Some(inst) = instance {
                        self.p.ident(&inst.name, inst.span);
                        self.p.range(inst.arr.clone());
                    }
                    self.p.out.t(";", span);
                    self.p.out.nl();
                }
                Item::Function { .. } | Item::Ignored => {}
            }
        }
        self.default_block();
        self.samplers();
        self.legacy_decls();
        self.packed_varyings();
        let main_span = self.p.out.main_span.unwrap_or_default();
        self.p.helpers(main_span);
        let wrapped_main = stage == Stage::Vertex || !self.lowered.is_empty() || !self.wide_outputs.is_empty() || self.p.plan.nonfinite.is_some();
        self.p.functions(wrapped_main);
        match stage {
            Stage::Vertex => self.vertex_wrapper(),
            Stage::Fragment if wrapped_main => self.fragment_wrapper(),
            Stage::Fragment => {}
        }
    }

    /// The elements of an array of uniform blocks, each a block of its own at its own binding:
    /// `uniform Block { ... } b[2];` as `glsl_run_Block_0 { ... } glsl_run_b_0;` and
    /// `glsl_run_Block_1 { ... } glsl_run_b_1;` (the printer writes `b[1]` as `glsl_run_b_1`).
    fn block_elements(&mut self, name: &str, members: &[parse::MemberDecl], inst: &parse::Declarator, span: Span) {
        let stage = self.p.src.stage;
        let plan = self.p.plan;
        let elements = plan.blocks.iter().filter(|b| b.base_name() == name && b.stages.contains(&stage)).filter_map(|b| Some((b, b.element?)));
        for (b, k) in elements {
            let (block_name, instance_name) = crate::conventions::block_element_names(name, &inst.name, k);
            self.p.out.ts("layout ( std430 , binding =", span);
            self.p.out.t(&num_text(b.binding), span);
            self.p.out.t(")", span);
            self.p.out.t("uniform", span);
            self.p.out.t(&block_name, span);
            self.p.out.t("{", span);
            self.member_decls(members);
            self.p.out.t("}", span);
            self.p.out.t(&instance_name, inst.span);
            self.p.out.t(";", span);
            self.p.out.nl();
        }
    }

    /// `d` declared as a private variable of its own type (`ty_range` holds the type's tokens).
    fn private_decl(&mut self, ty_range: std::ops::Range<usize>, d: &parse::Declarator) {
        self.p.range(ty_range);
        self.p.ident(&d.name, d.span);
        self.decl_dims(d);
        self.p.out.t(";", d.span);
        self.p.out.nl();
    }

    /// A colour output narrower than the RGBA colour buffer (`out vec3 color;`): WebGPU wants
    /// the output as wide as the target's format, GL writes the components there are to the
    /// buffer's first ones (GLSL 1.30 section 4.3.4) and leaves the rest undefined; Mesa
    /// stores 0 in them (measured on llvmpipe: an `out vec3` gives alpha 0). The user's name
    /// stays a private variable of its own type; a `vec4` output at its location is written
    /// from it, the rest 0, after `main`.
    fn narrow_output(&mut self, d: &parse::Declarator, location: u32, comps: u8, elems: u32, ty_range: std::ops::Range<usize>) {
        self.private_decl(ty_range, d);
        let private = if legacy::needs_rename(&d.name, self.p.src.lang()) { format!("{}_", d.name) } else { d.name.to_string() };
        let wide = format!("{}_glsl_run_wide", d.name);
        let array = matches!(d.ty, GlType::Array(..));
        self.layout_location(location, d.span);
        self.p.out.t("out", d.span);
        self.p.out.t("vec4", d.span);
        self.p.out.t(&wide, d.span);
        if array {
            self.p.out.ts(&format!("[ {elems} ]"), d.span);
        }
        self.p.out.t(";", d.span);
        self.p.out.nl();
        let zeros = vec!["0.0"; usize::from(4 - comps)].join(" , ");
        for e in 0..elems {
            let index = if array { format!(" [ {e} ]") } else { String::new() };
            self.wide_outputs.push((format!("{wide}{index} = vec4 ( {private}{index} , {zeros} ) ;"), d.span));
        }
    }

    /// Declares the column vectors of a matrix varying and records the copies.
    #[allow(clippy::too_many_arguments)]
    #[allow(clippy::too_many_arguments)]
    fn lowered_columns(&mut self, v: &crate::link::PVarying, loc: u32, private: &str, io_stem: &str, cols: u8, rows: u8, double: bool, dir: &str, span: Span) {
        for c in 0..cols {
            let io = format!("{io_stem}_col{c}");
            self.layout_location(loc + u32::from(c), span);
            self.varying_quals(v, span);
            self.p.out.t(dir, span);
            self.p.out.t(&format!("{}vec{rows}", if double { "d" } else { "" }), span);
            self.p.out.t(&io, span);
            self.p.out.t(";", span);
            self.p.out.nl();
            self.lowered.push(Lowered { widen: None, private: format!("{private} [ {c} ]"), io, span });
        }
    }

    /// An interface block with matrix members: a private struct instance, one interface
    /// variable per member (per column for matrices).
    /// The members of a struct or block as declared: `type name[dims];` each.
    fn member_decls(&mut self, members: &[parse::MemberDecl]) {
        for m in members {
            self.p.range(m.ty_range.clone());
            self.p.ident(&m.name, m.span);
            self.member_dims(m);
            self.p.out.t(";", m.span);
        }
    }

    /// A member's array dimensions as written, or its size where it was declared `[]`.
    fn member_dims(&mut self, m: &parse::MemberDecl) {
        self.p.dims(m.arr.clone(), &m.ty, m.span);
    }

    fn lowered_block(&mut self, v: &crate::link::PVarying, name: &str, members: &[parse::MemberDecl], instance: Option<&parse::Declarator>, span: Span) {
        let stage = self.p.src.stage;
        let dir = if stage == Stage::Vertex { "out" } else { "in" };
        // An array of blocks: its elements one after another.
        let elements = match instance.map(|i| &i.ty) {
            Some(GlType::Array(_, n)) => Some(*n),
            _ => None,
        };
        if let Some(inst) = instance {
            self.p.out.t("struct", span);
            self.p.out.t(name, span);
            self.p.out.t("{", span);
            self.member_decls(members);
            self.p.out.ts("} ;", span);
            self.p.out.t(name, span);
            self.p.ident(&inst.name, span);
            if let Some(n) = elements {
                self.p.out.ts(&format!("[ {n} ]"), span);
            }
            self.p.out.t(";", span);
            self.p.out.nl();
        } else {
            for m in members {
                self.p.range(m.ty_range.clone());
                self.p.ident(&m.name, m.span);
                self.member_dims(m);
                self.p.out.t(";", m.span);
                self.p.out.nl();
            }
        }
        let mut loc = v.location;
        let element_paths: Vec<(String, String)> = match (instance, elements) {
            (Some(i), Some(n)) => (0..n).map(|k| (format!("{} [ {k} ]", i.name), format!("{}_{k}", i.name))).collect(),
            (Some(i), None) => vec![(i.name.to_string(), i.name.to_string())],
            (None, _) => vec![(String::new(), name.to_string())],
        };
        for (path, stem_base) in &element_paths {
            self.lowered_members(v, members, path, stem_base, &mut loc, dir);
        }
    }

    /// The interface variables of one block (or one element of an array of blocks) whose
    /// members are at `path` (`inst`, `inst [ 1 ]`; empty for an unnamed block).
    fn lowered_members(&mut self, v: &crate::link::PVarying, members: &[parse::MemberDecl], path: &str, stem_base: &str, loc: &mut u32, dir: &str) {
        for m in members {
            let private = if path.is_empty() { m.name.to_string() } else { format!("{path} . {}", m.name) };
            let stem = format!("{stem_base}_{}", m.name);
            self.leaf_varyings(v, m.interp, &private, &stem, &m.ty, loc, dir, m.span);
        }
    }

    /// One interface variable per leaf of a lowered block member (scalars and vectors; matrix
    /// columns; array elements and struct members one by one), each at the next location, and
    /// the copies between it and the member's private value.
    #[allow(clippy::too_many_arguments)]
    fn leaf_varyings(
        &mut self,
        v: &crate::link::PVarying,
        interp: Option<Interp>,
        private: &str,
        stem: &str,
        ty: &GlType,
        loc: &mut u32,
        dir: &str,
        span: Span,
    ) {
        match ty {
            GlType::Matrix { cols, rows, double } => {
                self.lowered_columns(v, *loc, private, stem, *cols, *rows, *double, dir, span);
                *loc += u32::from(*cols);
            }
            GlType::Array(elem, n) => {
                for k in 0..*n {
                    self.leaf_varyings(v, interp, &format!("{private} [ {k} ]"), &format!("{stem}_{k}"), elem, loc, dir, span);
                }
            }
            GlType::Struct(name) => {
                let members: Vec<(crate::types::Name, GlType)> =
                    self.p.src.parsed.structs.get(name).map(|d| d.members.iter().map(|m| (m.name.clone(), m.ty.clone())).collect()).unwrap_or_default();
                for (mname, mty) in members {
                    let (mprivate, mstem) = (format!("{private} . {mname}"), format!("{stem}_{mname}"));
                    if let Some((unit, len)) = crate::lower::stored_member(&mty) {
                        // Stored differently (see `Item::Struct`): each element (a matrix by
                        // its columns) through an interface variable of the GL type.
                        let elements: Vec<(String, String)> = match len {
                            Some(n) => (0..n).map(|k| (format!("{mprivate} [ {k} ]"), format!("{mstem}_{k}"))).collect(),
                            None => vec![(mprivate.clone(), mstem.clone())],
                        };
                        let (units, io_type, widen): (Vec<(String, String)>, String, crate::lower::Stored) = match unit {
                            crate::lower::Stored::Matrix { cols } => (
                                elements.iter().flat_map(|(p, st)| (0..cols).map(move |c| (format!("{p} [ {c} ]"), format!("{st}_col{c}")))).collect(),
                                "vec2".into(),
                                crate::lower::Stored::Widened { scalar: crate::types::Scalar::Float, comps: 2 },
                            ),
                            w => (elements, w.gl_type(), w),
                        };
                        for (p, io) in units {
                            self.layout_location(*loc, span);
                            if io_type.starts_with('i') || io_type.starts_with('u') {
                                self.p.out.t("flat", span);
                            } else {
                                self.varying_quals(v, span);
                            }
                            self.p.out.t(dir, span);
                            self.p.out.t(&io_type, span);
                            self.p.out.t(&io, span);
                            self.p.out.t(";", span);
                            self.p.out.nl();
                            self.lowered.push(Lowered { widen: Some(widen), private: p, io, span });
                            *loc += 1;
                        }
                        continue;
                    }
                    self.leaf_varyings(v, interp, &mprivate, &mstem, &mty, loc, dir, span);
                }
            }
            t => {
                self.layout_location(*loc, span);
                // A bool (a member: Mesa passes them, flat) travels as a `uint`.
                let bools = match t {
                    GlType::Scalar(Scalar::Bool) => Some(("uint", "bool")),
                    GlType::Vector(Scalar::Bool, n) => {
                        Some((["uvec2", "uvec3", "uvec4"][usize::from(*n).clamp(2, 4) - 2], ["bvec2", "bvec3", "bvec4"][usize::from(*n).clamp(2, 4) - 2]))
                    }
                    _ => None,
                };
                match interp {
                    _ if bools.is_some() => self.p.out.t("flat", span),
                    // The member's own qualifier (the other stage's must be the same).
                    Some(i) if i != Interp::Smooth => self.p.out.t(interp_word(i), span),
                    Some(_) => {}
                    None if t.needs_flat() => self.p.out.t("flat", span),
                    None => self.varying_quals(v, span),
                }
                self.p.out.t(dir, span);
                let lowered = match bools {
                    Some((io_type, gl_type)) => {
                        self.p.out.t(io_type, span);
                        if dir == "out" {
                            Lowered { widen: None, private: format!("{io_type} ( {private} )"), io: stem.to_string(), span }
                        } else {
                            Lowered { widen: None, private: private.to_string(), io: format!("{gl_type} ( {stem} )"), span }
                        }
                    }
                    None => {
                        self.p.out.t(&t.to_string(), span);
                        Lowered { widen: None, private: private.to_string(), io: stem.to_string(), span }
                    }
                };
                self.p.out.t(stem, span);
                self.p.out.t(";", span);
                self.p.out.nl();
                self.lowered.push(lowered);
                *loc += 1;
            }
        }
    }

    /// The fragment stage's `main` when inputs were lowered (fill the private copies, then run
    /// the user's `main`) or outputs are checked for NaN and infinity (after the user's `main`,
    /// look at the bits of every float output component).
    fn fragment_wrapper(&mut self) {
        let Some(span) = self.p.out.main_span else { return };
        if self.p.plan.nonfinite.is_some() {
            // Exponent all ones: an infinity (mantissa 0) or a NaN.
            self.p.out.ts(
                "vec2 glsl_run_bad ( float x ) { uint b = floatBitsToUint ( x ) ; bool e = ( b & 2139095040u ) == 2139095040u ; bool m = ( b & 8388607u ) != 0u ; return vec2 ( ( e && m ) ? 1.0 : 0.0 , ( e && ! m ) ? 1.0 : 0.0 ) ; }",
                span,
            );
            self.p.out.nl();
        }
        self.p.out.ts("void main ( ) {", span);
        for l in &self.lowered {
            self.p.out.ts(&l.private, l.span);
            self.p.out.t("=", l.span);
            if let Some(unit) = l.widen {
                let (before, after) = unit.pack();
                self.p.out.ts(&format!("{before} {} {after}", l.io), l.span);
            } else {
                self.p.out.t(&l.io, l.span);
            }
            self.p.out.t(";", l.span);
        }
        self.p.out.ts("glsl_run_main ( ) ;", span);
        for (assign, aspan) in &self.wide_outputs {
            self.p.out.ts(assign, *aspan);
        }
        if self.p.plan.nonfinite.is_some() {
            self.p.out.ts("vec2 glsl_run_nf = vec2 ( 0.0 ) ;", span);
            for o in self.p.plan.outputs.iter().filter(|o| o.name != NONFINITE_OUTPUT) {
                let Some((comps, elems)) = crate::types::output_components(&o.ty) else { continue };
                let base = if o.builtin || !legacy::needs_rename(&o.name, self.p.src.lang()) { o.name.to_string() } else { format!("{}_", o.name) };
                for e in 0..elems {
                    let var = if matches!(o.ty, GlType::Array(..)) { format!("{base} [ {e} ]") } else { base.clone() };
                    for c in 0..comps {
                        let x = if comps == 1 { var.clone() } else { format!("{var} . {}", ["x", "y", "z", "w"][c as usize]) };
                        self.p.out.ts(&format!("glsl_run_nf = max ( glsl_run_nf , glsl_run_bad ( {x} ) ) ;"), span);
                    }
                }
            }
            self.p.out.ts(&format!("{NONFINITE_OUTPUT} = vec4 ( glsl_run_nf , 0.0 , 1.0 ) ;"), span);
        }
        self.p.out.ts("}", span);
        self.p.out.nl();
    }

    /// Whether a global's declarator is written piece by piece (see the `Item::Var` case).
    fn declarator_rewritten(&self, d: &parse::Declarator) -> bool {
        d.implicit_size
            || self.written_unsized(d)
            || d.init_expr.is_some_and(|e| self.p.low.moved_inits.contains(&e) || self.p.low.expr_has(e, crate::lower::NEEDS))
    }

    /// Declared with `[]` (sized by its initializer or its uses).
    fn written_unsized(&self, d: &parse::Declarator) -> bool {
        let toks = &self.p.src.toks;
        d.arr.clone().any(|k| toks[k].is("[") && toks.get(k + 1).is_some_and(|t| t.is("]")))
    }

    /// The array dimensions after a declared name: as written, or the sizes of an array
    /// declared `[]` (from its initializer or its uses).
    fn decl_dims(&mut self, d: &parse::Declarator) {
        let named = d.arr.clone().any(|k| self.p.src.toks[k].kind == crate::lex::Kind::Ident);
        if d.implicit_size || self.written_unsized(d) || named {
            let mut dims = String::new();
            let mut t = &d.ty;
            // The type's own dimensions (`float[2] a[3]`) are in its tokens.
            let own = d.arr.clone().filter(|&k| self.p.src.toks[k].is("[")).count();
            let mut k = 0;
            while let GlType::Array(e, n) = t {
                if k < own {
                    dims.push_str(&format!("[ {n} ] "));
                }
                k += 1;
                t = e;
            }
            self.p.out.ts(dims.trim_end(), d.span);
        } else {
            self.p.range(d.arr.clone());
        }
    }

    fn layout_location(&mut self, loc: u32, span: Span) {
        self.p.out.ts("layout ( location =", span);
        self.p.out.t(&num_text(loc), span);
        self.p.out.t(")", span);
    }

    fn varying_quals(&mut self, v: &crate::link::PVarying, span: Span) {
        if v.interp != Interp::Smooth {
            self.p.out.t(interp_word(v.interp), span);
        }
        match v.sampling {
            "centroid" => self.p.out.t("centroid", span),
            "sample" => self.p.out.t("sample", span),
            _ => {}
        }
    }

    /// The struct types of the fixed-function state this stage's uniforms hold
    /// (`gl_LightSourceParameters`, ...), and `gl_DepthRangeParameters` where `gl_DepthRange`
    /// is read, before anything uses them.
    fn state_structs(&mut self) {
        let stage = self.p.src.stage;
        if let Some(&span) = self.p.src.builtins_used.get("gl_DepthRange") {
            self.state_struct("gl_DepthRangeParameters", span);
        }
        let mut written: smallvec::SmallVec<[&str; 4]> = smallvec::SmallVec::new();
        for u in self.p.plan.stage_uniforms(stage).filter(|u| u.builtin) {
            let element = match &u.ty {
                GlType::Array(e, _) => &**e,
                t => t,
            };
            let GlType::Struct(name) = element else { continue };
            if written.contains(&name.as_str()) {
                continue;
            }
            written.push(name.as_str());
            let span = self.p.src.builtins_used.get(u.name.as_str()).copied().unwrap_or_default();
            self.state_struct(name, span);
        }
        // The built-in struct types the program names itself (`gl_LightSourceParameters ls`).
        for name in &self.p.src.parsed.builtin_structs {
            if name != "gl_DepthRangeParameters" && !written.contains(&name.as_str()) {
                written.push(name.as_str());
                self.state_struct(name, Span::default());
            }
        }
        if !self.p.src.builtins_used.contains_key("gl_DepthRange") && self.p.src.parsed.builtin_structs.iter().any(|n| n == "gl_DepthRangeParameters") {
            self.state_struct("gl_DepthRangeParameters", Span::default());
        }
    }

    /// One struct type of the built-in state, from `legacy::STATE_STRUCTS`.
    fn state_struct(&mut self, name: &str, span: Span) {
        let Some(def) = legacy::state_struct(name) else { return };
        let fields: String = def.members.iter().map(|m| format!("{} {} ; ", m.ty.name(), m.name)).collect();
        self.p.out.ts(&format!("struct {name} {{ {fields}}} ;"), span);
        self.p.out.nl();
    }

    fn default_block(&mut self) {
        let stage = self.p.src.stage;
        let members: Vec<_> = self.p.plan.stage_uniforms(stage).collect();
        if members.is_empty() {
            return;
        }
        let span = members[0].decl(stage).map_or(Span::default(), |d| d.span);
        self.p.out.ts("layout ( std430 , binding =", span);
        self.p.out.t(&num_text(DEFAULT_BLOCK_BINDING[stage as usize]), span);
        self.p.out.ts(") uniform", span);
        self.p.out.t(&format!("GlslRunUnusedBlock_{}", stage.short()), span);
        self.p.out.t("{", span);
        self.p.out.nl();
        for u in members {
            if u.builtin {
                let span = self.p.src.builtins_used.get(u.name.as_str()).copied().unwrap_or_default();
                let (element, len) = match &u.ty {
                    GlType::Array(e, n) => (&**e, Some(*n)),
                    t => (t, None),
                };
                self.p.out.t(&element.name(), span);
                self.p.out.t(&u.name, span);
                if let Some(n) = len {
                    self.p.out.ts(&format!("[ {n} ]"), span);
                }
                self.p.out.t(";", span);
            } else if let Some(d) = u.decl(stage) {
                self.p.range(d.ty_range.clone());
                self.p.ident(&u.name, d.span);
                // Declared `[]` (sized by its uses) or with a constant expression: the size.
                self.p.dims(d.arr.clone(), &u.ty, d.span);
                self.p.out.t(";", d.span);
            }
            self.p.out.nl();
        }
        self.p.out.t("}", span);
        self.p.out.t(";", span);
        self.p.out.nl();
    }

    fn samplers(&mut self) {
        let stage = self.p.src.stage;
        for s in &self.p.plan.samplers {
            if !s.stages.contains(&stage) {
                continue;
            }
            let span = s.decl(stage).unwrap_or_default();
            let (tex, smp) = sampler_binding_names(&s.flat);
            self.p.out.ts("layout ( binding =", span);
            self.p.out.t(&num_text(s.texture_binding), span);
            self.p.out.ts(") uniform", span);
            self.p.out.t(&s.ty.texture_keyword(), span);
            self.p.out.t(&tex, span);
            self.p.out.t(";", span);
            if !s.ty.multisampled {
                self.p.out.ts("layout ( binding =", span);
                self.p.out.t(&num_text(s.sampler_binding), span);
                self.p.out.ts(") uniform", span);
                self.p.out.t(s.ty.sampler_keyword(), span);
                self.p.out.t(&smp, span);
                self.p.out.t(";", span);
            }
            self.p.out.nl();
        }
    }

    fn legacy_decls(&mut self) {
        let src = self.p.src;
        let stage = src.stage;
        let use_span = |n: &str| src.builtins_used.get(n).copied().unwrap_or_default();
        if stage == Stage::Vertex {
            for a in self.p.plan.attributes.iter().filter(|a| a.builtin) {
                let span = use_span(&a.name);
                self.layout_location(a.location, span);
                self.p.out.t("in", span);
                self.p.out.t(&a.ty.name(), span);
                self.p.out.t(&a.name, span);
                self.p.out.t(";", span);
                self.p.out.nl();
            }
            // Fragment inputs no vertex output writes (see `link::varyings`): an output at the
            // same location that nothing writes, so the stages' interfaces match.
            for v in self.p.plan.varyings.iter().filter(|v| !v.builtin && v.vs.is_none()) {
                let Some(fs_side) = &v.fs else { continue };
                let span = fs_side.span;
                self.interface_varying(v, "out", &format!("glsl_run_unwritten_{}", v.name), span);
            }
            for name in legacy::IGNORED_VS_OUTPUTS {
                if src.builtins_used.contains_key(name) {
                    let span = use_span(name);
                    self.p.out.t("vec4", span);
                    self.p.out.t(name, span);
                    self.p.out.t(";", span);
                    self.p.out.nl();
                }
            }
        }
        for v in self.p.plan.varyings.iter().filter(|v| v.builtin) {
            let name = if stage == Stage::Vertex { v.name.clone() } else { v.fs_name.clone() };
            let span = use_span(&name);
            self.interface_varying(v, if stage == Stage::Vertex { "out" } else { "in" }, &name, span);
        }
        if stage == Stage::Fragment {
            for o in self.p.plan.outputs.iter().filter(|o| o.builtin) {
                let span = use_span(&o.name);
                self.layout_location(o.location, span);
                self.p.out.t("out", span);
                if let GlType::Array(e, n) = &o.ty {
                    self.p.out.t(&e.to_string(), span);
                    self.p.out.t(&o.name, span);
                    self.p.out.ts(&format!("[ {n} ]"), span);
                } else {
                    self.p.out.t(&o.ty.name(), span);
                    self.p.out.t(&o.name, span);
                }
                self.p.out.t(";", span);
                self.p.out.nl();
            }
        }
        let declares = |name: &str| src.parsed.items.iter().any(|i| matches!(i, Item::Var { decls, .. } if decls.iter().any(|d| d.name == name)));
        // GL clips by gl_ClipDistance[i] only while GL_CLIP_DISTANCEi is enabled, which the
        // renderer never does: the vertex stage's writes go to a private array, or to a varying
        // when the fragment stage reads them. Where a stage declares it, it is that declaration
        // (a varying when both stages declare it); where not, `link::varyings` gives its size.
        let clip_varying = self.p.plan.varying(stage, "gl_ClipDistance").filter(|_| !declares("gl_ClipDistance"));
        if let Some(v) = clip_varying {
            let span = v.fs.as_ref().filter(|_| stage == Stage::Fragment).or(v.vs.as_ref()).map_or(Span::default(), |s| s.span);
            if self.p.plan.packed.is_empty() {
                self.interface_varying(v, if stage == Stage::Vertex { "out" } else { "in" }, "gl_ClipDistance", span);
            } else {
                // Packed (see `packed_varyings`): a private value here.
                let n = if let GlType::Array(_, n) = &v.ty { *n } else { 1 };
                self.p.out.ts(&format!("float gl_ClipDistance [ {n} ] ;"), span);
                self.p.out.nl();
            }
        } else if src.builtins_used.contains_key("gl_ClipDistance") && !declares("gl_ClipDistance") {
            let span = use_span("gl_ClipDistance");
            let n = src.clip_distance_len.clamp(1, 8);
            self.p.out.ts(&format!("float gl_ClipDistance [ {n} ] ;"), span);
            self.p.out.nl();
        }
        if stage == Stage::Fragment {
            self.sample_decls();
        }
        if src.builtins_used.contains_key("gl_PointSize") {
            // GL ignores gl_PointSize unless GL_PROGRAM_POINT_SIZE is enabled; WebGPU points are
            // always one pixel. Writes go to a private variable.
            let span = use_span("gl_PointSize");
            self.p.out.ts("float glsl_run_PointSize ;", span);
            self.p.out.nl();
        }
    }

    /// The fragment stage's sample built-ins (GLSL 4.00 section 7.1), which naga's GLSL front end
    /// does not have. `gl_SampleMaskIn` and `gl_SampleMask` are private arrays filled from and
    /// copied to an interface variable at [`SAMPLE_MASK_LOCATION`] that the std140 pass makes
    /// WGSL's `sample_mask` (`ir::sample_mask_builtins`). A single-sampled framebuffer has no
    /// multisample operations in GL (GL 4.6 section 14.9.3), so the written mask is ignored
    /// there, where WebGPU would apply it to the one sample. `gl_SamplePosition` is where the
    /// sample lies in the pixel (`conventions::SAMPLE_POSITIONS_4`); its use makes the shader
    /// run per sample, as GL's does, through `gl_SampleID`.
    fn sample_decls(&mut self) {
        let src = self.p.src;
        if let Some(&span) = src.builtins_used.get("gl_SampleMaskIn") {
            self.layout_location(SAMPLE_MASK_LOCATION, span);
            self.p.out.ts(&format!("flat in uint {SAMPLE_MASK_IN} ; int glsl_run_SampleMaskIn [ 1 ] ;"), span);
            self.p.out.nl();
            self.lowered.push(Lowered { widen: None, private: "glsl_run_SampleMaskIn [ 0 ]".into(), io: format!("int ( {SAMPLE_MASK_IN} )"), span });
        }
        if let Some(&span) = src.builtins_used.get("gl_SampleMask") {
            self.layout_location(SAMPLE_MASK_LOCATION, span);
            self.p.out.ts(&format!("out uint {SAMPLE_MASK_OUT} ; int glsl_run_SampleMask [ 1 ] ;"), span);
            self.p.out.nl();
            // Samples the shader leaves unwritten are kept (GL leaves them undefined).
            self.lowered.push(Lowered { widen: None, private: "glsl_run_SampleMask [ 0 ]".into(), io: "-1".into(), span });
            let copy = format!("{SAMPLE_MASK_OUT} = {NUM_SAMPLES} == 1 ? 4294967295u : uint ( glsl_run_SampleMask [ 0 ] ) ;");
            self.wide_outputs.push((copy, span));
        }
        if src.frag_coord.is_lowered() {
            // A private copy in the redeclared convention, filled before `main`: naga's
            // `gl_FragCoord` is GL's default (the rows are stored GL's way up).
            let span = src.builtins_used.get("gl_FragCoord").copied().unwrap_or_default();
            self.p.out.ts("vec4 glsl_run_FragCoord ;", span);
            self.p.out.nl();
            let centre = if src.frag_coord.integer_centre { " - 0.5" } else { "" };
            let y = if src.frag_coord.upper_left { format!("{FRAMEBUFFER_HEIGHT} - gl_FragCoord . y{centre}") } else { format!("gl_FragCoord . y{centre}") };
            let io = format!("vec4 ( gl_FragCoord . x{centre} , {y} , gl_FragCoord . z , gl_FragCoord . w )");
            self.lowered.push(Lowered { widen: None, private: "glsl_run_FragCoord".into(), io, span });
        }
        if let Some(&span) = src.builtins_used.get("gl_SamplePosition") {
            let f = format!("vec2 glsl_run_SamplePosition ( ) {{ int s = int ( gl_SampleID ) ; return {} ; }}", crate::conventions::sample_position_text("s"));
            self.p.out.ts(&f, span);
            self.p.out.nl();
        }
    }

    /// The packed varying slots (`link::pack_varyings`): one `vec4`/`uvec4` interface variable
    /// per slot, and per piece a copy from (vertex stage, after `main`) or to (fragment stage,
    /// before it) the private value, flat values through their bits.
    fn packed_varyings(&mut self) {
        let stage = self.p.src.stage;
        let dir = if stage == Stage::Vertex { "out" } else { "in" };
        let slots = self.p.plan.packed.clone();
        for slot in &slots {
            let Some(first) = slot.parts.first().and_then(|p| self.p.plan.varyings.get(p.varying)) else { continue };
            let side = if stage == Stage::Vertex { first.vs.as_ref() } else { first.fs.as_ref() };
            let span = side.map_or(Span::default(), |s| s.span);
            let io = format!("{}_{}", crate::conventions::PACKED_VARYING, slot.location);
            self.layout_location(slot.location, span);
            if slot.bits {
                self.p.out.t("flat", span);
            } else {
                if slot.interp != Interp::Smooth {
                    self.p.out.t(interp_word(slot.interp), span);
                }
                if slot.sampling != "center" {
                    self.p.out.t(slot.sampling, span);
                }
            }
            self.p.out.t(dir, span);
            self.p.out.t(if slot.bits { "uvec4" } else { "vec4" }, span);
            self.p.out.t(&io, span);
            self.p.out.t(";", span);
            self.p.out.nl();
            for part in &slot.parts {
                let Some(v) = self.p.plan.varyings.get(part.varying) else { continue };
                let name = if stage == Stage::Vertex { v.name.as_str() } else { v.fs_name.as_str() };
                let base = if legacy::needs_rename(name, self.p.src.lang()) { format!("{name}_") } else { name.to_string() };
                let private = match part.element {
                    Some(k) => format!("{base} [ {k} ]"),
                    None => base,
                };
                let piece = format!("{io} . {}", &"xyzw"[part.offset as usize..(part.offset + part.comps) as usize]);
                let n = part.comps;
                let (to_bits, from_bits) = match (slot.bits, part.scalar) {
                    (false, _) | (true, crate::types::Scalar::Uint) => (String::new(), String::new()),
                    (true, crate::types::Scalar::Float) => ("floatBitsToUint".into(), "uintBitsToFloat".into()),
                    (true, crate::types::Scalar::Int) => {
                        (if n == 1 { "uint".into() } else { format!("uvec{n}") }, if n == 1 { "int".into() } else { format!("ivec{n}") })
                    }
                    (true, _) => (String::new(), String::new()),
                };
                let wrap = |f: &str, x: &str| if f.is_empty() { x.to_string() } else { format!("{f} ( {x} )") };
                if stage == Stage::Vertex {
                    self.lowered.push(Lowered { widen: None, private: wrap(&to_bits, &private), io: piece, span });
                } else {
                    self.lowered.push(Lowered { widen: None, private, io: wrap(&from_bits, &piece), span });
                }
            }
        }
    }

    /// `layout(location = L) [qualifiers] in|out T name[N];` for a varying the plan placed.
    fn interface_varying(&mut self, v: &crate::link::PVarying, dir: &str, name: &str, span: Span) {
        self.layout_location(v.location, span);
        self.varying_quals(v, span);
        self.p.out.t(dir, span);
        if let GlType::Array(e, n) = &v.ty {
            self.p.out.t(&e.to_string(), span);
            self.p.out.t(name, span);
            self.p.out.ts(&format!("[ {n} ]"), span);
        } else {
            self.p.out.t(&v.ty.name(), span);
            self.p.out.t(name, span);
        }
        self.p.out.t(";", span);
        self.p.out.nl();
    }

    fn vertex_wrapper(&mut self) {
        let src = self.p.src;
        let span = src.parsed.items.iter().find_map(|i| match i {
            Item::Function { name, name_span, body: Some(_), .. } if name == "main" => Some(*name_span),
            _ => None,
        });
        let Some(span) = span else { return };
        // GL clip space to WebGPU's: y negated (framebuffer row 0 is GL's bottom row; the
        // pipeline's front face is Cw to compensate) and z from [-w, w] to [0, w].
        self.p.out.ts("void main ( ) {", span);
        for (assign, aspan) in &self.matrix_inputs {
            self.p.out.ts(assign, *aspan);
        }
        self.p.out.ts("glsl_run_main ( ) ;", span);
        for l in &self.lowered {
            self.p.out.t(&l.io, l.span);
            self.p.out.t("=", l.span);
            match l.widen {
                Some(unit) => {
                    let (before, after) = unit.unpack();
                    self.p.out.ts(&format!("{before} {} {after}", l.private), l.span);
                }
                None => self.p.out.ts(&l.private, l.span),
            }
            self.p.out.t(";", l.span);
        }
        self.p.out.ts("gl_Position . y = - gl_Position . y ; gl_Position . z = ( gl_Position . z + gl_Position . w ) * 0.5 ; }", span);
        self.p.out.nl();
    }
}
