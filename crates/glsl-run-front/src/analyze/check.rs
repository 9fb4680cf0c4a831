//! The semantic analysis of a stage: every name resolved in its scope (locals hide functions,
//! types and globals, as GLSL says), the type of every expression, GLSL's implicit conversions
//! of the stage's version, overloads of user and built-in functions resolved, l-values and
//! constant expressions checked, and the version and stage of every built-in honoured.
//!
//! Errors are reported in GLSL's words at the user's line and column, every one of a stage; an
//! expression whose type could not be found has no type (`None`), and nothing built on it is
//! reported again. The results ([`Checked`]) are what lowering and printing need: each
//! expression's type and what each name, call and field refers to.

use super::builtins::{self, Sig};
use super::ops;
use crate::ast::{Ast, BinOp, Callee, Cond, ExprId, ExprKind, List, StmtId, StmtKind, TypeBase, TypeSpec, UnOp};
use crate::consteval::{Num, Value};
use crate::diag::{Diagnostic, FileId};
use crate::parse::{Item, Parsed, Storage};
use crate::pp::Tok;
use crate::source::{Span, Stage};
use crate::types::{Dim, GlType, Member, Name, SampleKind, Scalar, StructDef, Structs};
use rustc_hash::{FxHashMap as HashMap, FxHashSet as HashSet};
use std::collections::BTreeMap;

/// What a name, call or field refers to.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) enum Ref {
    #[default]
    None,
    /// A local variable (index in `Checked::locals`).
    Local(u32),
    /// A parameter of the function being checked.
    Param(u16),
    /// A global variable (by the identifier's text).
    Global,
    /// A built-in variable or constant.
    Builtin,
    /// A call of a user function (index of its item).
    UserCall(u32),
    /// A call of a built-in function.
    BuiltinCall(&'static Sig),
    /// A constructor (the type is the expression's).
    Construct,
    /// A struct or block member, by index.
    Member(u16),
    /// A swizzle: the component indices, and how many.
    Swizzle([u8; 4], u8),
}

/// A local variable.
#[derive(Clone, Debug)]
#[allow(dead_code, reason = "name and span are for the printer's renames")]
pub(crate) struct Local<'a> {
    pub name: &'a str,
    pub ty: GlType,
    pub is_const: bool,
    pub value: Option<Value>,
    pub span: Span,
}

/// A parameter's direction.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Dir {
    In,
    ConstIn,
    Out,
    InOut,
}

/// What writes an l-value, in the words of an error about it.
#[derive(Clone, Copy)]
enum Written<'n> {
    Assignment,
    /// `++` or `--`.
    Step(UnOp),
    OutArgument(&'n str),
}

impl std::fmt::Display for Written<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Written::Assignment => f.write_str("an assignment"),
            Written::Step(op) => write!(f, "`{}`", op.text()),
            Written::OutArgument(name) => write!(f, "an `out` argument of `{name}`"),
        }
    }
}

/// The results of checking a stage.
#[derive(Debug, Default)]
pub(crate) struct Checked<'a> {
    pub expr_ty: Vec<Option<GlType>>,
    pub refs: Vec<Ref>,
    pub locals: Vec<Local<'a>>,
    /// Per declaration (index in `Ast::decls`), the id of its first local (its names follow).
    pub decl_locals: Vec<u32>,
    /// The local a condition declares, by the loop statement.
    pub cond_locals: HashMap<StmtId, u32>,
    /// Global variables read or written by functions.
    pub globals_used: HashSet<&'a str>,
    /// Built-in variables used, with their first use.
    pub builtins_used: BTreeMap<&'a str, Span>,
    /// Structs declared in function bodies.
    pub local_structs: Structs,
    /// (caller item, callee item).
    pub calls: Vec<(u32, u32)>,
    /// Largest constant index + 1 used on `gl_TexCoord` / `gl_FragData` (8 for a dynamic one).
    pub tex_coord_len: u32,
    pub frag_data_len: u32,
    /// Per function item, the direction of each parameter.
    pub param_dirs: HashMap<u32, Vec<Dir>>,
    /// The values of global initializers that are constant expressions.
    pub init_values: HashMap<ExprId, Value>,
    /// Locals declared `T a[];` (sized by the largest constant index used, or by a later
    /// redeclaration): their type holds the size found.
    pub implicit_locals: HashSet<u32>,
    /// Redeclarations of such a local in its scope (`float a[] = float[](0, 1);`): the
    /// redeclaring local's id, and the local it sizes (its uses refer to that one).
    pub redeclared: HashMap<u32, u32>,
    /// Branches a constant condition skips that call a function never defined: written as
    /// `{ }` (GL folds them away before linking).
    pub dead_branches: HashSet<StmtId>,
    /// Constant expressions whose value holds an infinity or a NaN (`inversesqrt(0.0)`,
    /// `1.0 / 0.0`, the initializers of such constants), and integer ones GLSL leaves undefined
    /// (`1 / 0`, `1 << 40`): GL folds them to a value, naga refuses to, so they are written as
    /// their values (floats as bits).
    pub nonfinite: HashMap<ExprId, Value>,
    /// The offsets of `*Offset` lookups (constant expressions), by expression: naga takes
    /// only literals there, so they are written as their values.
    pub offsets: HashMap<ExprId, Value>,
    /// `textureGather*` calls, with the component each gathers.
    pub gathers: HashMap<ExprId, u8>,
    /// `b[k]` on an array of uniform blocks, with its element `k` (a constant: each element is
    /// a block of its own, `conventions::block_element_names`).
    pub block_elements: HashMap<ExprId, u32>,
    /// The value of each `case` label.
    pub case_values: HashMap<ExprId, i64>,
    /// `s[i]` on an array of `n` samplers with an index that is not constant (GLSL 1.10 and 1.20,
    /// and from 4.00 a dynamically uniform one, as Mesa takes them), with `n`: WebGPU binds each
    /// texture on its own, so a lookup through it is made on every element and the one `i`
    /// names kept (`print.rs`, `glsl_run_pick`).
    pub sampler_picks: HashMap<ExprId, u32>,
    /// Returned values of another type than the function's, with the function's return type:
    /// GLSL 4.20 (and GL_ARB_shading_language_420pack) converts them, naga converts none, so
    /// they are written converted (`return float(1);`).
    pub converted_returns: HashMap<ExprId, GlType>,
    /// `b[i].m`, a member of an element of an array of uniform blocks chosen at run time
    /// (GLSL 4.00, GL_ARB_gpu_shader5): the field expression, with the array's length. Each
    /// element is a buffer of its own (`rewrite.rs`), so the member is read from the one `i`
    /// names by a function of its own (`print.rs`, `glsl_run_pick_b_m`).
    pub block_picks: HashMap<ExprId, u32>,
    /// The first `interpolateAtSample` call: it reads `gl_NumSamples` (`link.rs`).
    pub sample_interpolation: Option<Span>,
    /// Globals written somewhere in the stage (assigned, incremented, passed as `out`), dead
    /// code included, as Mesa's `assigned` flag counts them (`link.rs`: GLSL 1.10 and 1.20
    /// refuse a varying the fragment stage reads and the vertex stage never writes).
    pub globals_written: HashSet<&'a str>,
}

/// A struct (at any depth of `ty`) with an array of samplers as a member.
fn sampler_array_in_struct(ty: &GlType, structs: &Structs) -> bool {
    match ty.base() {
        GlType::Struct(n) => structs.get(n.as_str()).is_some_and(|d| d.has_sampler_array),
        _ => false,
    }
}

/// Built-in arrays GLSL declares without a size (`gl_TexCoord[]`, `gl_ClipDistance[]`): until a
/// redeclaration gives one, only constant indices, and no `.length()`.
fn unsized_builtin(name: &str) -> bool {
    matches!(name, "gl_TexCoord" | "gl_ClipDistance")
}

/// The argument of a `*Offset` lookup that is its offset.
fn offset_argument(name: &str) -> Option<usize> {
    match name {
        "textureOffset" | "textureProjOffset" => Some(2),
        "textureLodOffset" | "textureProjLodOffset" | "texelFetchOffset" => Some(3),
        "textureGradOffset" | "textureProjGradOffset" => Some(4),
        _ => None,
    }
}

/// The struct types of the built-in state (`gl_DepthRangeParameters`, `gl_LightSourceParameters`,
/// ...), built once.
fn state_struct(name: &str) -> Option<&'static StructDef> {
    static STATE: std::sync::OnceLock<Vec<StructDef>> = std::sync::OnceLock::new();
    if !name.starts_with("gl_") {
        return None;
    }
    let all = STATE.get_or_init(|| crate::legacy::STATE_STRUCTS.iter().filter_map(|(n, _)| crate::legacy::state_struct(n)).collect());
    all.iter().find(|d| d.name == name)
}

/// The GLSL 4.00 built-in functions `GL_ARB_gpu_shader5` brings to earlier versions.
const GPU_SHADER5_FUNCTIONS: [&str; 25] = [
    "packUnorm2x16",
    "unpackUnorm2x16",
    "textureGather",
    "textureGatherOffset",
    "textureGatherOffsets",
    "bitfieldExtract",
    "bitfieldInsert",
    "bitfieldReverse",
    "bitCount",
    "findLSB",
    "findMSB",
    "uaddCarry",
    "usubBorrow",
    "umulExtended",
    "imulExtended",
    "fma",
    "frexp",
    "ldexp",
    "packUnorm4x8",
    "packSnorm4x8",
    "unpackUnorm4x8",
    "unpackSnorm4x8",
    "interpolateAtCentroid",
    "interpolateAtSample",
    "interpolateAtOffset",
];

/// Lookups that sample (filter) rather than fetch a texel.
fn filtered_lookup(name: &str) -> bool {
    name.starts_with("texture") && !matches!(name, "textureSize" | "textureQueryLevels" | "textureSamples")
}

/// Whether a constant holds an infinity or a NaN.
pub(crate) fn is_nonfinite(v: &Value) -> bool {
    v.data.iter().any(|n| matches!(n, Num::F(x) if !x.is_finite()))
}

impl Checked<'_> {
    pub fn ty(&self, e: ExprId) -> Option<&GlType> {
        self.expr_ty.get(e as usize).and_then(Option::as_ref)
    }
    pub fn reference(&self, e: ExprId) -> Ref {
        self.refs.get(e as usize).copied().unwrap_or_default()
    }
}

struct GlobalVar<'p> {
    ty: GlType,
    storage: Option<Storage>,
    item: usize,
    value: Option<&'p Value>,
    /// Read or written by a function.
    used: bool,
}

struct UserFn<'p> {
    item: usize,
    params: Vec<(GlType, Dir)>,
    ret: &'p GlType,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Sym {
    Local(u32),
    Param(u16),
    /// A struct type declared in a body.
    Type,
}

pub(crate) struct Checker<'s, 'a, 'd> {
    toks: &'s [Tok<'a>],
    ast: &'s Ast,
    parsed: &'s Parsed,
    stage: Stage,
    version: u32,
    /// The version's rules with the extensions that change them (doubles).
    lang: ops::Lang,
    compat: bool,
    /// `GL_ARB_shader_bit_encoding` is enabled: its functions before GLSL 3.30.
    bit_encoding: bool,
    /// `GL_ARB_texture_gather`: `textureGather` without a component and `textureGatherOffset`
    /// on non-shadow samplers from GLSL 1.30.
    texture_gather: bool,
    /// The extensions the stage enables (`#extension ...: enable`).
    extensions: &'s [&'static str],
    file: FileId,
    diags: &'d mut Vec<Diagnostic>,
    out: Checked<'a>,
    globals: HashMap<&'a str, GlobalVar<'s>>,
    functions: HashMap<&'a str, Vec<UserFn<'s>>>,
    /// Members of interface blocks by block name (as struct definitions), and of unnamed
    /// uniform blocks by member name (their block's name).
    blocks: Structs,
    /// The interface blocks declared so far, with their storage (a name may be used once per
    /// storage: a uniform block and an output block may share one).
    block_storages: Vec<(Name, Option<Storage>)>,
    /// Items visible to the code being checked (those before it).
    visible_items: usize,
    scope: Vec<(&'a str, Sym)>,
    marks: Vec<usize>,
    params: Vec<(&'a str, GlType, Dir)>,
    current_fn: Option<u32>,
    ret: Option<GlType>,
    loops: u32,
    switches: u32,
    /// Errors already reported at these spans (an expression is reported once).
    reported: HashSet<Span>,
    /// `return` statements seen in the function being checked.
    returns: u32,
    /// Calls of functions only declared so far (item, span): an error unless defined later.
    prototype_calls: Vec<(usize, Span, Option<StmtId>)>,
    /// The outermost branch being checked that a constant condition skips (`if (false)`).
    dead_branch: Option<StmtId>,
    /// Each subroutine uniform, and the function item its calls call.
    subroutine_choice: HashMap<&'a str, usize>,
    /// `b[i]` on an array of uniform blocks with an index not constant, and the array's length,
    /// until a member read takes it (`Checked::block_picks`).
    dynamic_block_elements: Vec<(ExprId, u32)>,
}

fn dir_of(toks: &[Tok<'_>], quals: &std::ops::Range<usize>) -> Dir {
    let mut out = false;
    let mut inn = false;
    let mut konst = false;
    for t in &toks[quals.clone()] {
        match t.text {
            "out" => out = true,
            "inout" => {
                out = true;
                inn = true;
            }
            "in" => inn = true,
            "const" => konst = true,
            _ => {}
        }
    }
    match (inn, out, konst) {
        (true, true, _) => Dir::InOut,
        (false, true, _) => Dir::Out,
        (_, false, true) => Dir::ConstIn,
        _ => Dir::In,
    }
}

/// What a stage is written in: its stage, `#version`, profile and extensions.
pub(crate) struct Dialect<'e> {
    pub stage: Stage,
    pub version: u32,
    /// The compatibility profile (or GLSL 1.10–1.30).
    pub compat: bool,
    pub extensions: &'e [&'static str],
    /// The function each subroutine uniform calls (by names), as the scene chose them.
    pub subroutines: &'e [(String, String)],
}

fn interp_name(i: crate::parse::Interp) -> &'static str {
    match i {
        crate::parse::Interp::Smooth => "smooth",
        crate::parse::Interp::Flat => "flat",
        crate::parse::Interp::NoPerspective => "noperspective",
    }
}

/// Runs the analysis of one stage.
pub(crate) fn check<'a>(toks: &[Tok<'a>], parsed: &Parsed, dialect: &Dialect<'_>, file: FileId, diags: &mut Vec<Diagnostic>) -> Checked<'a> {
    let Dialect { stage, version, compat, extensions, subroutines } = *dialect;
    let ast = &parsed.ast;
    let mut c = Checker {
        toks,
        ast,
        parsed,
        stage,
        version,
        lang: ops::Lang::new(version, extensions),
        compat,
        bit_encoding: extensions.contains(&"GL_ARB_shader_bit_encoding"),
        texture_gather: extensions.contains(&"GL_ARB_texture_gather"),
        extensions,
        file,
        diags,
        out: Checked {
            expr_ty: vec![None; ast.exprs.len()],
            refs: vec![Ref::None; ast.exprs.len()],
            decl_locals: vec![0; ast.decls.len()],
            ..Checked::default()
        },
        globals: HashMap::default(),
        functions: HashMap::default(),
        blocks: Structs::default(),
        block_storages: Vec::new(),
        visible_items: 0,
        scope: Vec::new(),
        marks: Vec::new(),
        params: Vec::new(),
        current_fn: None,
        ret: None,
        loops: 0,
        switches: 0,
        reported: HashSet::default(),
        returns: 0,
        prototype_calls: Vec::new(),
        dead_branch: None,
        subroutine_choice: HashMap::default(),
        dynamic_block_elements: Vec::new(),
    };
    c.subroutine_choices(subroutines);
    c.qualifier_gates();
    c.items();
    c.unread_block_elements();
    c.array_of_array_rules();
    c.undefined_functions();
    c.recursion();
    let used = c.globals.values().filter(|g| g.used).count();
    if used > 0 {
        c.out.globals_used = HashSet::with_capacity_and_hasher(used, Default::default());
        c.out.globals_used.extend(c.globals.iter().filter(|(_, g)| g.used).map(|(name, _)| *name));
    }
    c.out
}

impl<'s, 'a, 'd> Checker<'s, 'a, 'd> {
    fn text(&self, tok: u32) -> &'a str {
        self.toks[tok as usize].text
    }
    fn tok_span(&self, tok: u32) -> Span {
        self.toks[tok as usize].span
    }
    fn span(&self, e: ExprId) -> Span {
        self.ast.expr(e).span
    }

    fn error(&mut self, span: Span, msg: impl Into<String>, label: impl Into<String>) {
        if self.reported.insert(span) {
            let d = Diagnostic::error(msg).at(self.file, span, label);
            self.diags.push(d);
        }
    }

    /// An error on a use of an unsized built-in array ([`unsized_builtin`]), with its fix.
    fn unsized_builtin_error(&mut self, span: Span, msg: String, label: &str, name: &str) {
        if self.reported.insert(span) {
            let decl = match (name, self.stage) {
                ("gl_TexCoord", _) if self.version < 130 => "varying vec4 gl_TexCoord[N];".to_string(),
                ("gl_TexCoord", Stage::Vertex) => "out vec4 gl_TexCoord[N];".to_string(),
                ("gl_TexCoord", Stage::Fragment) => "in vec4 gl_TexCoord[N];".to_string(),
                (_, Stage::Vertex) => format!("out float {name}[N];"),
                (_, Stage::Fragment) => format!("in float {name}[N];"),
            };
            let d = Diagnostic::error(msg).at(self.file, span, label).note(format!("redeclare it with a size: `{decl}`"));
            self.diags.push(d);
        }
    }

    /// Records `e`'s type and reference; `Some(())` when it has a type (read it from
    /// `out.expr_ty`: the type is stored, not copied for the caller).
    fn set(&mut self, e: ExprId, ty: Option<GlType>, r: Ref) -> Option<()> {
        let found = ty.is_some().then_some(());
        self.out.expr_ty[e as usize] = ty;
        self.out.refs[e as usize] = r;
        found
    }

    fn struct_def(&self, name: &str) -> Option<&StructDef> {
        self.out.local_structs.get(name).or_else(|| self.parsed.structs.get(name)).or_else(|| self.blocks.get(name)).or_else(|| state_struct(name))
    }

    /// Globals, functions and blocks from the items, in order; functions checked once their
    /// declarations before them are known.
    fn items(&mut self) {
        let items = &self.parsed.items;
        for (k, item) in items.iter().enumerate() {
            self.visible_items = k;
            match item {
                Item::Var { quals, decls, .. } => {
                    for d in decls {
                        if let Some(init) = d.init_expr {
                            let want = d.ty.clone();
                            let got = self.expr(init);
                            if let Some(got) = got {
                                self.convert_to(init, &got, &want, || format!("the initializer of `{}`", d.name));
                                if quals.storage() == Some(Storage::Const) && !self.is_constant(init) {
                                    let why = if self.version < 120 { " (before GLSL 1.20 a built-in function call is not one)" } else { "" };
                                    self.error(
                                        self.span(init),
                                        format!("the initializer of const `{}` is not a constant expression{why}", d.name),
                                        "not constant",
                                    );
                                }
                            }
                            if let Some(v) = self.const_value(init) {
                                if is_nonfinite(&v) {
                                    self.out.nonfinite.insert(init, v.clone());
                                }
                                self.out.init_values.insert(init, v);
                            }
                            if quals.storage() == Some(Storage::Uniform) && self.version < 120 {
                                self.error(self.span(init), "uniform initializers need GLSL 1.20", "initializer");
                            }
                        }
                        let value = self.parsed.consts.get(d.name.as_str());
                        let name: &'a str = self.intern(&d.name, d.span);
                        self.global_name_rules(name, &d.ty, d.span);
                        if d.ty.contains_sampler(&self.parsed.structs) && quals.storage() != Some(Storage::Uniform) {
                            self.error(
                                d.span,
                                format!("`{name}` holds a sampler, and is not a uniform: samplers are uniforms or function parameters"),
                                "sampler",
                            );
                        } else if quals.storage() == Some(Storage::Uniform) && sampler_array_in_struct(&d.ty, &self.parsed.structs) {
                            self.error(d.span, format!("`{name}`: arrays of samplers inside a struct are not supported"), "sampler array member");
                        }
                        if let GlType::Array(e, _) = &d.ty
                            && matches!(**e, GlType::Array(..))
                        {
                            self.error(d.span, format!("`{name}`: arrays of arrays need GLSL 4.30 (or GL_ARB_arrays_of_arrays)"), "array of arrays");
                        }
                        self.insert_global(name, GlobalVar { ty: d.ty.clone(), storage: quals.storage(), item: k, value, used: false });
                    }
                }
                Item::Block { quals, name, name_span, members, instance, .. } => {
                    // A uniform block's members and instance are uniforms: read-only.
                    let storage = quals.storage();
                    self.block_name_rules(name, *name_span, storage, members, instance.as_ref());
                    if self.block_storages.iter().any(|(n, st)| n == name && *st == storage) {
                        self.error(*name_span, format!("interface block `{name}` is declared twice"), "declared again here");
                    }
                    // Each storage has its own block names (`uniform V { ... }` and `out V { ... }`
                    // in one shader, as Mesa takes them): a block named like an earlier block of
                    // another storage is typed by its storage and name (`out V`), which no
                    // identifier spells.
                    let type_name = match storage {
                        Some(st) if self.block_storages.iter().any(|(n, other)| n == name && *other != storage) => {
                            Name::from(format!("{} {name}", st.keyword()))
                        }
                        _ => name.clone(),
                    };
                    self.block_storages.push((name.clone(), storage));
                    let def = StructDef::new(
                        type_name.clone(),
                        members.iter().map(|m| Member { name: m.name.clone(), ty: m.ty.clone() }).collect(),
                        &self.parsed.structs,
                    );
                    self.blocks.insert(type_name.clone(), def);
                    match instance {
                        Some(i) => {
                            if let GlType::Array(e, _) = &i.ty
                                && matches!(**e, GlType::Array(..))
                            {
                                self.error(i.span, format!("`{}`: arrays of arrays need GLSL 4.30 (or GL_ARB_arrays_of_arrays)", i.name), "array of arrays");
                            }
                            if self.version < 150 {
                                self.error(i.span, format!("an instance name (`{}`) for an interface block needs GLSL 1.50", i.name), "instance name");
                            }
                            let iname: &'a str = self.intern(&i.name, i.span);
                            if self.globals.contains_key(iname) || self.functions.contains_key(iname) {
                                self.error(i.span, format!("`{iname}` is already declared at global scope"), "an instance of the same name");
                            }
                            let ty = match &i.ty {
                                GlType::Array(_, n) => GlType::Array(Box::new(GlType::Struct(type_name.clone())), *n),
                                _ => GlType::Struct(type_name),
                            };
                            self.insert_global(iname, GlobalVar { ty, storage, item: k, value: None, used: false });
                        }
                        None => {
                            for m in members {
                                let mname: &'a str = self.intern(&m.name, m.span);
                                // A block without an instance name puts its members in the global scope.
                                if self.globals.contains_key(mname) {
                                    self.error(
                                        m.span,
                                        format!("`{mname}` is already declared at global scope (members of a block without an instance name are globals)"),
                                        "declared again",
                                    );
                                }
                                self.insert_global(mname, GlobalVar { ty: m.ty.clone(), storage, item: k, value: None, used: false });
                            }
                        }
                    }
                }
                Item::Function { name, params, block, ret_ty, name_span, .. } => {
                    let dirs: Vec<Dir> = params.iter().map(|p| dir_of(self.toks, &p.quals)).collect();
                    for p in params {
                        let quals = &self.toks[p.quals.clone()];
                        if quals.iter().any(|t| t.text == "const") && quals.iter().any(|t| matches!(t.text, "out" | "inout")) {
                            let span = p.name.as_ref().map_or(*name_span, |n| n.1);
                            self.error(span, "`const` may not be applied to `out` or `inout` parameters", "const out parameter");
                        }
                    }
                    let fname: &'a str = self.intern(name, *name_span);
                    if fname.starts_with("gl_") {
                        self.error(*name_span, format!("`{fname}`: names starting with `gl_` are reserved"), "reserved name");
                    } else if self.blocks.contains_key(fname) {
                        self.error(*name_span, format!("`{fname}` is already declared as an interface block"), "a function of the same name");
                    } else if self.parsed.structs.contains_key(fname) {
                        self.error(*name_span, format!("`{fname}` is already declared as a struct"), "a function of the same name");
                    } else if self.globals.contains_key(fname) {
                        self.error(*name_span, format!("`{fname}` is already declared as a variable"), "a function of the same name");
                    }
                    // A definition repeats its prototype's parameter qualifiers.
                    if block.is_some()
                        && let Some(proto) =
                            self.functions.get(fname).and_then(|l| l.iter().find(|f| f.params.iter().map(|p| &p.0).eq(params.iter().map(|p| &p.ty))))
                        && proto.params.iter().map(|p| p.1).ne(dirs.iter().copied())
                    {
                        self.error(
                            *name_span,
                            format!("the parameters of `{fname}` have other qualifiers than in its prototype"),
                            "in/out/inout as declared before",
                        );
                    }
                    // One definition per signature, one return type per signature (GLSL 1.10
                    // section 6.1: no overloading by return type), and `void main()` itself.
                    let same_params = |f: &UserFn| f.params.iter().map(|p| &p.0).eq(params.iter().map(|p| &p.ty));
                    if let Some(earlier) = self.functions.get(fname).and_then(|l| l.iter().find(|f| same_params(f))) {
                        let earlier_ret = earlier.ret.clone();
                        let earlier_defined = matches!(self.parsed.items.get(earlier.item), Some(Item::Function { block: Some(_), .. }));
                        if earlier_ret != *ret_ty {
                            self.error(*name_span, format!("`{fname}` is declared before with the same parameters and returns `{earlier_ret}`, not `{ret_ty}` (functions cannot be overloaded by their return type)"), "another return type");
                        } else if earlier_defined && block.is_some() {
                            self.error(*name_span, format!("`{fname}` is already defined with these parameters"), "defined twice");
                        }
                    }
                    if fname == "main" && (*ret_ty != GlType::Void || !params.is_empty()) {
                        self.error(*name_span, "`main` takes no parameters and returns `void`", "write `void main()`");
                    }
                    let mut seen: smallvec::SmallVec<[&str; 8]> = smallvec::SmallVec::new();
                    for p in params {
                        if let Some((pname, pspan)) = &p.name {
                            if seen.contains(&pname.as_str()) {
                                self.error(*pspan, format!("parameter `{pname}` is declared twice"), "again");
                            }
                            seen.push(pname.as_str());
                        }
                    }
                    let sig: Vec<(GlType, Dir)> = params.iter().zip(&dirs).map(|(p, d)| (p.ty.clone(), *d)).collect();
                    let list = self.functions.entry(fname).or_default();
                    if !list.iter().any(|f| f.params.iter().map(|p| &p.0).eq(sig.iter().map(|p| &p.0))) {
                        list.push(UserFn { item: k, params: sig, ret: ret_ty });
                    }
                    if let Some(b) = block {
                        self.visible_items = k + 1;
                        self.function(k, params, ret_ty, *b, &dirs);
                    }
                    self.out.param_dirs.insert(k as u32, dirs);
                }
                _ => {}
            }
        }
    }

    /// GLSL has no recursion (GLSL 1.10 section 6.1: "recursion is not allowed, not even
    /// statically"): a function that can reach itself through calls is an error at its name.
    fn recursion(&mut self) {
        let items = &self.parsed.items;
        // A call of a prototype is a call of its definition.
        let definition = |k: u32| -> u32 {
            match items.get(k as usize) {
                Some(Item::Function { name, params, block: None, .. }) => items
                    .iter()
                    .position(|i| {
                        matches!(i, Item::Function { name: n, params: p, block: Some(_), .. }
                            if n == name && p.len() == params.len() && p.iter().zip(params).all(|(a, b)| a.ty == b.ty))
                    })
                    .map_or(k, |d| d as u32),
                _ => k,
            }
        };
        let edges: Vec<(u32, u32)> = self.out.calls.iter().map(|&(a, b)| (a, definition(b))).collect();
        let mut reported = Vec::new();
        for &(start, _) in &edges {
            if reported.contains(&start) {
                continue;
            }
            // Depth-first from `start`'s callees: does a path come back to it?
            let mut stack: Vec<u32> = edges.iter().filter(|e| e.0 == start).map(|e| e.1).collect();
            let mut seen: Vec<u32> = Vec::new();
            let mut cycle = false;
            while let Some(f) = stack.pop() {
                if f == start {
                    cycle = true;
                    break;
                }
                if seen.contains(&f) {
                    continue;
                }
                seen.push(f);
                stack.extend(edges.iter().filter(|e| e.0 == f).map(|e| e.1));
            }
            if cycle && let Some(Item::Function { name, name_span, .. }) = items.get(start as usize) {
                reported.push(start);
                let (name, span) = (name.clone(), *name_span);
                self.error(span, format!("`{name}` calls itself, directly or through other functions: GLSL does not allow recursion"), "recursive");
            }
        }
    }

    /// Calls of functions declared by a prototype and never defined (OpenGL's linker refuses
    /// them).
    fn undefined_functions(&mut self) {
        let items = &self.parsed.items;
        let calls = std::mem::take(&mut self.prototype_calls);
        for (callee, span, dead) in calls {
            let Some(Item::Function { name, params, .. }) = items.get(callee) else { continue };
            let defined = items.iter().any(|i| match i {
                Item::Function { name: n, params: p, block: Some(_), .. } => {
                    n == name && p.len() == params.len() && p.iter().zip(params).all(|(a, b)| a.ty == b.ty)
                }
                _ => false,
            });
            if !defined && let Some(branch) = dead {
                // Code a constant condition skips is folded away before GL links (Mesa
                // measured): the call is no error, and the branch is written empty.
                self.out.dead_branches.insert(branch);
            } else if !defined {
                self.error(span, format!("`{name}` is declared but never defined"), "called here");
            }
        }
    }

    /// A name from the parsed program as a token's text (the same bytes, with the stage's
    /// lifetime): the first identifier token spelled so.
    /// The version (or extension) each global declaration's qualifiers need, as Mesa gates
    /// them: global `in`/`out` from 1.30 (`attribute`/`varying` before), interpolation
    /// qualifiers from 1.30, `centroid` and `invariant` from 1.20, layout qualifiers from 1.40,
    /// `layout(location)` on vertex inputs and fragment outputs from 3.30 (or
    /// GL_ARB_explicit_attrib_location), `layout(binding)` from 4.20 (or
    /// GL_ARB_shading_language_420pack), `origin_upper_left`/`pixel_center_integer` from 1.50
    /// (or GL_ARB_fragment_coord_conventions), uniform blocks from 1.40 (or
    /// GL_ARB_uniform_buffer_object), `in`/`out` blocks from 1.50.
    fn qualifier_gates(&mut self) {
        let v = self.version;
        let has = |e: &str| self.extensions.contains(&e);
        let (explicit_location, pack420, coord_conventions, ubo) = (
            v >= 330 || has("GL_ARB_explicit_attrib_location") || has("GL_ARB_separate_shader_objects"),
            v >= 420 || has("GL_ARB_shading_language_420pack"),
            v >= 150 || has("GL_ARB_fragment_coord_conventions"),
            v >= 140 || has("GL_ARB_uniform_buffer_object"),
        );
        let mut errors: Vec<(Span, String, &'static str)> = Vec::new();
        for item in &self.parsed.items {
            let (quals, block) = match item {
                Item::Var { quals, .. } => (quals, false),
                Item::Block { quals, .. } => (quals, true),
                _ => continue,
            };
            let whole = quals.span.unwrap_or_default();
            let storage = quals.storage();
            if let Some((s, span)) = quals.storage
                && matches!(s, Storage::In | Storage::Out)
                && v < 130
            {
                errors.push((
                    span,
                    format!("a global `{}` needs GLSL 1.30", if s == Storage::In { "in" } else { "out" }),
                    "use `attribute` or `varying` before 1.30",
                ));
            }
            if block {
                match storage {
                    Some(Storage::Uniform) if !ubo => errors.push((whole, "uniform blocks need GLSL 1.40".into(), "or GL_ARB_uniform_buffer_object")),
                    Some(Storage::In | Storage::Out) if v < 150 => errors.push((whole, "`in`/`out` interface blocks need GLSL 1.50".into(), "interface block")),
                    _ => {}
                }
            }
            if let Some((i, span)) = quals.interp
                && v < 130
            {
                errors.push((span, format!("`{}` needs GLSL 1.30", interp_name(i)), "interpolation qualifier"));
            }
            if quals.centroid && v < 120 {
                errors.push((whole, "`centroid` needs GLSL 1.20".into(), "qualifier"));
            }
            if quals.invariant && v < 120 {
                errors.push((whole, "`invariant` needs GLSL 1.20".into(), "qualifier"));
            }
            for l in &quals.layout {
                let name = l.name.as_str();
                let allowed = match name {
                    // A uniform block takes no location at all (`analyze::layout_rules` says so).
                    "location" if block && storage == Some(Storage::Uniform) => true,
                    "location" => {
                        let interface = matches!((self.stage, storage), (Stage::Vertex, Some(Storage::In)) | (Stage::Fragment, Some(Storage::Out)));
                        if interface {
                            explicit_location
                        } else if storage == Some(Storage::Uniform) {
                            // Mesa: the extension, with explicit attribute locations (or 3.30).
                            v >= 430 || (has("GL_ARB_explicit_uniform_location") && explicit_location)
                        } else {
                            v >= 410 || has("GL_ARB_separate_shader_objects")
                        }
                    }
                    "binding" => pack420,
                    "origin_upper_left" | "pixel_center_integer" => coord_conventions,
                    // Dual-source blending (GLSL 3.30 section 4.3.8.2): fragment outputs; Mesa
                    // takes it on any stage's outputs (with a location) and ignores it there,
                    // and wherever explicit locations are (GL_ARB_explicit_attrib_location).
                    "index" => storage == Some(Storage::Out) && (explicit_location || has("GL_ARB_blend_func_extended")),
                    _ => v >= 140 || ubo || explicit_location,
                };
                if !allowed {
                    let need = match name {
                        "location" if matches!((self.stage, storage), (Stage::Vertex, Some(Storage::In)) | (Stage::Fragment, Some(Storage::Out))) => {
                            "GLSL 3.30 (or GL_ARB_explicit_attrib_location)"
                        }
                        "location" if storage == Some(Storage::Uniform) => "GLSL 4.30 (or GL_ARB_explicit_uniform_location, with GLSL 3.30)",
                        "location" => "GLSL 4.10 (or GL_ARB_separate_shader_objects)",
                        "binding" => "GLSL 4.20 (or GL_ARB_shading_language_420pack)",
                        "origin_upper_left" | "pixel_center_integer" => "GLSL 1.50 (or GL_ARB_fragment_coord_conventions)",
                        "index" if storage == Some(Storage::Out) => "GLSL 3.30 (or GL_ARB_blend_func_extended, or GL_ARB_explicit_attrib_location)",
                        "index" => "a shader output (it chooses a fragment output's blend source)",
                        _ => "GLSL 1.40",
                    };
                    errors.push((l.span, format!("`layout({name})` here needs {need}"), "layout qualifier"));
                } else if name == "index" && self.stage != Stage::Fragment && quals.layout("location").is_none() {
                    // A fragment output's is checked with its location (`link::outputs`).
                    errors.push((l.span, "an output with an explicit `index` needs an explicit `location` too".into(), "layout qualifier"));
                }
            }
        }
        for (span, message, label) in errors {
            self.error(span, message, label);
        }
    }

    /// GLSL 4.00's subroutines, lowered as the program will run them: each subroutine uniform
    /// calls one function of its type, the one the scene names (`choices`), or the first of
    /// that type the program declares (with a warning: GL leaves an unset one undefined).
    /// Functions declared with a subroutine type must have its signature.
    fn subroutine_choices(&mut self, choices: &[(String, String)]) {
        let subs = &self.parsed.subroutines;
        let items = &self.parsed.items;
        let signature = |item: usize| match items.get(item) {
            Some(Item::Function { params, ret_ty, .. }) => Some((params.iter().map(|p| p.ty.clone()).collect::<Vec<_>>(), ret_ty.clone())),
            _ => None,
        };
        let fn_name = |item: usize| match items.get(item) {
            Some(Item::Function { name, name_span, .. }) => Some((name.clone(), *name_span)),
            _ => None,
        };
        for (item, types) in &subs.functions {
            for t in types {
                let Some(&(_, type_item)) = subs.types.iter().find(|(n, _)| n == t) else {
                    if let Some((_, span)) = fn_name(*item) {
                        self.error(span, format!("`{t}` is not a subroutine type declared before"), "unknown subroutine type");
                    }
                    continue;
                };
                if signature(*item) != signature(type_item)
                    && let Some((name, span)) = fn_name(*item)
                {
                    self.error(span, format!("`{name}` does not have the signature of subroutine type `{t}`"), "parameters and return type must match");
                }
            }
        }
        for u in &subs.uniforms {
            let of_type: Vec<usize> = subs.functions.iter().filter(|(_, ts)| ts.contains(&u.ty)).map(|(i, _)| *i).collect();
            let wanted = choices.iter().find(|(un, _)| *un == u.name.as_str()).map(|(_, f)| f.as_str());
            let chosen = match wanted {
                Some(f) => match of_type.iter().find(|&&i| fn_name(i).is_some_and(|(n, _)| n == f)) {
                    Some(&i) => Some(i),
                    None => {
                        let names: Vec<String> = of_type.iter().filter_map(|&i| fn_name(i).map(|(n, _)| format!("`{n}`"))).collect();
                        self.error(
                            u.span,
                            format!("`{f}` is not a function of subroutine type `{}`, which `{}` has", u.ty, u.name),
                            format!("choose one of {}", if names.is_empty() { "none: no function has that type".to_string() } else { names.join(", ") }),
                        );
                        // Calls still resolve (to the first), so nothing else is reported.
                        of_type.first().copied()
                    }
                },
                None => {
                    let first = of_type.first().copied();
                    match first.and_then(fn_name) {
                        Some((n, _)) => {
                            let w = Diagnostic::warning(format!(
                                "subroutine uniform `{}` is not set: it calls `{n}`, the first function of type `{}`",
                                u.name, u.ty
                            ))
                            .at(self.file, u.span, "no function chosen")
                            .note("GL leaves an unset subroutine uniform undefined; choose one in the scene's [subroutines] table");
                            self.diags.push(w);
                        }
                        None => self.error(u.span, format!("no function has subroutine type `{}`", u.ty), "declare one with `subroutine(T)`"),
                    }
                    first
                }
            };
            if let Some(i) = chosen {
                let n: &'a str = self.intern(&u.name, u.span);
                self.subroutine_choice.insert(n, i);
            }
        }
    }

    /// The stage's own text of `name`, declared at `at`: found from the tokens at that position
    /// (tokens are in source order), or by a scan of all tokens where a macro made the name.
    fn intern(&self, name: &str, at: Span) -> &'a str {
        let from = self.toks.partition_point(|t| t.span.start < at.start);
        let near = self.toks[from..].iter().take(4).find(|t| t.text == name);
        near.or_else(|| self.toks.iter().find(|t| t.text == name)).map_or("", |t| t.text)
    }

    fn function(&mut self, item: usize, params: &[crate::parse::Param], ret: &GlType, body: StmtId, dirs: &[Dir]) {
        self.params.clear();
        for (p, d) in params.iter().zip(dirs) {
            if let Some((n, at)) = &p.name {
                let n: &'a str = self.intern(n, *at);
                self.params.push((n, p.ty.clone(), *d));
            }
        }
        self.current_fn = Some(item as u32);
        self.ret = Some(ret.clone());
        self.scope.clear();
        self.marks.clear();
        self.returns = 0;
        let first_local = self.out.locals.len();
        self.stmt(body);
        // Implicitly sized locals that nothing sized.
        let unsized_locals: Vec<(String, Span)> = (first_local..self.out.locals.len())
            .filter(|&i| self.out.implicit_locals.contains(&(i as u32)))
            .filter_map(|i| self.out.locals.get(i).filter(|l| matches!(l.ty, GlType::Array(_, 0))).map(|l| (l.name.to_string(), l.span)))
            .collect();
        for (name, span) in unsized_locals {
            self.error(span, format!("`{name}` needs an array size (or an initializer that gives one)"), "unsized array, never indexed with a constant");
        }
        if *ret != GlType::Void && self.returns == 0 {
            let (name, span) = match &self.parsed.items[item] {
                Item::Function { name, name_span, .. } => (name.to_string(), *name_span),
                _ => (String::new(), Span::default()),
            };
            // Mesa refuses this one (falling off some path is allowed).
            self.error(span, format!("function `{name}` returns `{ret}` but has no `return` statement"), "no return");
        }
        self.current_fn = None;
        self.ret = None;
    }

    fn open(&mut self) {
        self.marks.push(self.scope.len());
    }
    fn close(&mut self) {
        if let Some(m) = self.marks.pop() {
            self.scope.truncate(m);
        }
    }

    fn declare(&mut self, name: &'a str, sym: Sym, span: Span) {
        let start = self.marks.last().copied().unwrap_or(0);
        if self.scope[start..].iter().any(|(n, _)| *n == name) {
            self.error(span, format!("`{name}` is already declared in this scope"), "declared again here");
        } else if self.marks.len() == 1 && self.params.iter().any(|(n, _, _)| *n == name) {
            // A function's parameters and the top of its body are one scope (GLSL 1.30
            // section 4.2; Mesa applies it to every version).
            self.error(span, format!("`{name}` is a parameter of this function"), "declared again here");
        }
        if name.starts_with("gl_") {
            self.error(span, format!("`{name}`: names starting with `gl_` are reserved"), "reserved name");
        }
        self.scope.push((name, sym));
    }

    /// An interface block's names (GLSL 1.50 section 4.3.7): the block's, not another name of
    /// the global scope (its instance's and members' neither), none starting with `gl_` but
    /// `gl_PerVertex` and its members.
    fn block_name_rules(
        &mut self,
        name: &str,
        span: Span,
        storage: Option<Storage>,
        members: &[crate::parse::MemberDecl],
        instance: Option<&crate::parse::Declarator>,
    ) {
        // GLSL 1.50 section 4.3.7: no input block in a vertex shader, no output block in a
        // fragment shader; no opaque types in a block.
        match (self.stage, storage) {
            (Stage::Vertex, Some(Storage::In)) => self.error(span, format!("`in` block `{name}`: a vertex shader has no input blocks"), "input block"),
            (Stage::Fragment, Some(Storage::Out)) => self.error(span, format!("`out` block `{name}`: a fragment shader has no output blocks"), "output block"),
            _ => {}
        }
        if storage != Some(Storage::Uniform)
            && let Some(m) = members.iter().find(|m| m.ty.base().is_sampler())
        {
            self.error(m.span, format!("member `{}` of block `{name}` is a sampler: blocks hold no samplers", m.name), "sampler member");
        }
        if name == "gl_PerVertex" {
            // Redeclared as the vertex shader's output block, without an instance name, with
            // some of its members, of their types (GLSL 1.50 section 7.1).
            if self.stage != Stage::Vertex || storage != Some(Storage::Out) {
                self.error(span, "`gl_PerVertex` can be redeclared only as the vertex shader's `out` block", "gl_PerVertex");
            }
            if let Some(i) = instance {
                self.error(i.span, "the redeclared `gl_PerVertex` block cannot have an instance name", "instance name");
            }
            for m in members {
                match builtins::variable(&m.name, Stage::Vertex, 8)
                    .filter(|_| matches!(m.name.as_str(), "gl_Position" | "gl_PointSize" | "gl_ClipDistance" | "gl_ClipVertex"))
                {
                    None => self.error(m.span, format!("`{}` is not a member of `gl_PerVertex`", m.name), "not a built-in output"),
                    Some(b) if b.ty.base() != m.ty.base() || matches!(b.ty, GlType::Array(..)) != matches!(m.ty, GlType::Array(..)) => {
                        self.error(m.span, format!("`{}` is redeclared as `{}`; it is `{}`", m.name, m.ty, b.ty), "another type")
                    }
                    Some(_) => {}
                }
            }
            return;
        }
        if name.starts_with("gl_") {
            self.error(span, format!("`{name}`: names starting with `gl_` are reserved"), "reserved name");
        } else if self.functions.contains_key(name) {
            self.error(span, format!("`{name}` is already declared as a function"), "a block of the same name");
        } else if self.globals.contains_key(name) {
            self.error(span, format!("`{name}` is already declared at global scope"), "a block of the same name");
        } else if self.parsed.structs.contains_key(name) {
            self.error(span, format!("`{name}` is already declared as a struct"), "a block of the same name");
        }
        for m in members {
            if m.name.starts_with("gl_") {
                self.error(m.span, format!("`{}`: names starting with `gl_` are reserved", m.name), "reserved name");
            } else if m.name == name {
                self.error(m.span, format!("block member `{name}` has the block's name"), "the block's name");
            }
        }
        if let Some(i) = instance
            && i.name == name
        {
            self.error(i.span, format!("the instance of block `{name}` has the block's name"), "the block's name");
        }
    }

    /// A global's name: not another global's, a function's or a struct's of the stage, and not
    /// starting with `gl_` unless it redeclares that built-in with its own type.
    fn global_name_rules(&mut self, name: &'a str, ty: &GlType, span: Span) {
        if name.starts_with("gl_") {
            // An array built-in (`gl_TexCoord`, `gl_ClipDistance`) is redeclared with its
            // element type and a size up to its `gl_Max*` (8 for both).
            match builtins::variable(name, self.stage, 8) {
                Some(b) if b.ty.base() != ty.base() || matches!(b.ty, GlType::Array(..)) != matches!(ty, GlType::Array(..)) => {
                    let was = match &b.ty {
                        GlType::Array(e, _) => format!("an array of `{e}`"),
                        t => format!("`{t}`"),
                    };
                    self.error(span, format!("`{name}` is redeclared as `{ty}`; it is {was}"), "another type");
                }
                Some(b) => {
                    if let (GlType::Array(_, max), GlType::Array(_, n)) = (&b.ty, ty)
                        && n > max
                    {
                        self.error(span, format!("`{name}` is redeclared with {n} elements; it has at most {max}"), "too many elements");
                    }
                }
                None => self.error(span, format!("`{name}`: names starting with `gl_` are reserved"), "reserved name"),
            }
            return;
        }
        if self.globals.contains_key(name) {
            self.error(span, format!("`{name}` is already declared at global scope"), "declared again here");
        } else if self.functions.contains_key(name) {
            self.error(span, format!("`{name}` is already declared as a function"), "a variable of the same name");
        } else if self.parsed.structs.contains_key(name) {
            self.error(span, format!("`{name}` is already declared as a struct"), "a variable of the same name");
        } else if self.blocks.contains_key(name) {
            self.error(span, format!("`{name}` is already declared as an interface block"), "a variable of the same name");
        }
    }

    fn stmt(&mut self, s: StmtId) {
        let ast: &'s Ast = self.ast;
        let st = ast.stmt(s);
        match st.kind {
            StmtKind::Expr(e) => {
                self.visit(e);
            }
            StmtKind::Decl(d) => self.decl(d),
            StmtKind::Block(list) => {
                self.open();
                self.stmts(list);
                self.close();
            }
            StmtKind::If { cond, then, els } => {
                self.condition_expr(cond, "`if`");
                let constant = match self.const_value(cond).and_then(|v| v.data.first().copied()) {
                    Some(Num::B(b)) => Some(b),
                    _ => None,
                };
                let outer = self.dead_branch;
                if constant == Some(false) && outer.is_none() {
                    self.dead_branch = Some(then);
                }
                self.open();
                self.stmt(then);
                self.close();
                self.dead_branch = outer;
                if let Some(e) = els {
                    if constant == Some(true) && outer.is_none() {
                        self.dead_branch = Some(e);
                    }
                    self.open();
                    self.stmt(e);
                    self.close();
                    self.dead_branch = outer;
                }
            }
            StmtKind::Switch { selector, body } => {
                if self.version < 130 {
                    self.error(st.span, "`switch` needs GLSL 1.30", "switch statement");
                }
                let ty = self.expr(selector);
                if let Some(t) = &ty
                    && !matches!(t, GlType::Scalar(Scalar::Int | Scalar::Uint))
                {
                    self.error(self.span(selector), format!("a `switch` selector is an `int` or a `uint`, found `{t}`"), "selector");
                }
                self.switches += 1;
                self.open();
                let mut labels: Vec<(i64, Span)> = Vec::new();
                let mut default: Option<Span> = None;
                if let Some(&first) = self.ast.list(body).first()
                    && !matches!(self.ast.stmt(first).kind, StmtKind::Case(_) | StmtKind::Default)
                {
                    self.error(self.ast.stmt(first).span, "a statement in a `switch` comes after a `case` or `default` label", "before any label");
                }
                if let Some(&last) = self.ast.list(body).last()
                    && matches!(self.ast.stmt(last).kind, StmtKind::Case(_) | StmtKind::Default)
                {
                    self.error(
                        self.ast.stmt(last).span,
                        "the last `case` or `default` label of a `switch` must be followed by a statement",
                        "no statement after it",
                    );
                }
                for &c in self.ast.list(body) {
                    let cs = *self.ast.stmt(c);
                    match cs.kind {
                        StmtKind::Case(e) => {
                            let t = self.expr(e);
                            if self.version < 400
                                && let (Some(lt), Some(st)) = (&t, &ty)
                                && lt != st
                                && matches!(lt, GlType::Scalar(Scalar::Int | Scalar::Uint))
                            {
                                self.error(
                                    self.span(e),
                                    format!("a `case` label of type `{lt}` in a `switch` on `{st}` (the types must match before GLSL 4.00)"),
                                    "label type",
                                );
                            }
                            let label = match self.const_value(e).and_then(|v| v.data.first().copied()) {
                                Some(Num::I(v)) => Some(v),
                                Some(Num::U(v)) => Some(v as i64),
                                _ => None,
                            };
                            if let Some(v) = label {
                                self.out.case_values.insert(e, v);
                            }
                            match label {
                                Some(v) if matches!(t, Some(GlType::Scalar(Scalar::Int | Scalar::Uint))) => {
                                    if let Some((_, prev)) = labels.iter().find(|(x, _)| *x == v) {
                                        let prev = *prev;
                                        let d = Diagnostic::error(format!("`case {v}` appears twice in this `switch`"))
                                            .at(self.file, cs.span, "again here")
                                            .also(self.file, prev, "first here");
                                        self.diags.push(d);
                                    }
                                    labels.push((v, cs.span));
                                }
                                _ => self.error(self.span(e), "a `case` label is a constant integer expression", "not a constant integer"),
                            }
                        }
                        StmtKind::Default => {
                            if let Some(prev) = default {
                                let d = Diagnostic::error("`default` appears twice in this `switch`").at(self.file, cs.span, "again here").also(
                                    self.file,
                                    prev,
                                    "first here",
                                );
                                self.diags.push(d);
                            }
                            default = Some(cs.span);
                        }
                        _ => self.stmt(c),
                    }
                }
                self.close();
                self.switches -= 1;
            }
            StmtKind::Case(_) | StmtKind::Default => self.error(st.span, "a `case` or `default` label outside a `switch`", "label"),
            StmtKind::While { cond, body } => {
                self.open();
                self.cond(s, cond, "`while`");
                self.loops += 1;
                self.stmts_sharing_scope(body);
                self.loops -= 1;
                self.close();
            }
            StmtKind::DoWhile { body, cond } => {
                self.loops += 1;
                self.open();
                self.stmt(body);
                self.close();
                self.loops -= 1;
                self.condition_expr(cond, "`do`-`while`");
            }
            StmtKind::For { init, cond, step, body } => {
                self.open();
                if let Some(i) = init {
                    self.stmt(i);
                }
                if let Some(c) = cond {
                    self.cond(s, c, "`for`");
                }
                if let Some(e) = step {
                    self.expr(e);
                }
                self.loops += 1;
                self.stmts_sharing_scope(body);
                self.loops -= 1;
                self.close();
            }
            StmtKind::Break => {
                if self.loops == 0 && self.switches == 0 {
                    self.error(st.span, "`break` outside a loop or a `switch`", "break");
                }
            }
            StmtKind::Continue => {
                if self.loops == 0 {
                    self.error(st.span, "`continue` outside a loop", "continue");
                }
            }
            StmtKind::Discard => {
                if self.stage != Stage::Fragment {
                    self.error(st.span, "`discard` is only allowed in fragment shaders", "in a vertex shader");
                }
            }
            StmtKind::Return(value) => {
                self.returns += 1;
                let ret = self.ret.clone().unwrap_or(GlType::Void);
                match (value, &ret) {
                    (None, GlType::Void) => {}
                    (None, t) => self.error(st.span, format!("this function returns `{t}`: `return` needs a value"), "return without a value"),
                    (Some(e), GlType::Void) => {
                        // Not even a call of a `void` function (Mesa refuses `return f();`).
                        if self.expr(e).is_some() {
                            self.error(self.span(e), "a `void` function cannot return a value", "value")
                        }
                    }
                    (Some(e), t) => {
                        // GLSL 1.10-4.10 convert no returned value: the type must be the
                        // function's. 4.20 (and GL_ARB_shading_language_420pack) converts it
                        // as an assignment does (GLSL 4.20 section 6.4).
                        if let Some(got) = self.expr(e)
                            && got != *t
                        {
                            if self.lang.pack420 {
                                let t = t.clone();
                                if self.convert_to(e, &got, &t, || "the returned value".to_string()) {
                                    self.out.converted_returns.insert(e, t);
                                }
                                return;
                            }
                            let t = t.clone();
                            self.error(
                                self.span(e),
                                format!("the function returns `{t}`, but this value is a `{got}` (GLSL {} converts no returned value)", self.version_text()),
                                format!("`{got}`"),
                            );
                        }
                    }
                }
            }
            StmtKind::Empty => {}
        }
    }

    fn stmts(&mut self, list: List) {
        for &s in self.ast.list(list) {
            self.stmt(s);
        }
    }

    fn condition_expr(&mut self, e: ExprId, what: &str) {
        if self.visit(e).is_some()
            && let Some(t) = self.out.ty(e)
            && *t != GlType::Scalar(Scalar::Bool)
        {
            let msg = format!("the condition of {what} must be a `bool`, found `{t}`");
            self.error(self.span(e), msg, "condition");
        }
    }

    fn cond(&mut self, stmt: StmtId, c: Cond, what: &str) {
        match c {
            Cond::Expr(e) => self.condition_expr(e, what),
            Cond::Decl { ty, name, init, span } => {
                let Some(t) = self.resolve_type(&ty) else { return };
                let got = self.expr(init);
                if let Some(g) = got {
                    self.convert_to(init, &g, &t, || "the initializer".to_string());
                }
                if t != GlType::Scalar(Scalar::Bool) {
                    self.error(span, format!("the condition of {what} must be a `bool`, found `{t}`"), "condition");
                }
                let n = self.text(name);
                let id = self.out.locals.len() as u32;
                self.out.locals.push(Local { name: n, ty: t, is_const: false, value: None, span: self.tok_span(name) });
                self.out.cond_locals.insert(stmt, id);
                self.declare(n, Sym::Local(id), self.tok_span(name));
            }
        }
    }

    /// A type as written, with its array sizes evaluated.
    fn resolve_type(&mut self, ty: &TypeSpec) -> Option<GlType> {
        let base = match ty.base {
            TypeBase::Keyword(t) => {
                let text = self.text(t);
                match GlType::from_keyword(text) {
                    Some(g) => g,
                    None => match GlType::sampler_from_keyword(text) {
                        Some(Ok(s)) => GlType::Sampler(s),
                        Some(Err(why)) => {
                            self.error(self.tok_span(t), format!("`{text}` is not supported"), why);
                            return None;
                        }
                        None => return None,
                    },
                }
            }
            TypeBase::Named(t) => GlType::Struct(Name::new(self.text(t))),
            TypeBase::Struct(k) => {
                let ast: &'s Ast = self.ast;
                let sd = &ast.structs[k as usize];
                let mut members = Vec::new();
                for (mty, mname, mdims) in &sd.members {
                    let mt = self.resolve_type(mty)?;
                    let mt = self.apply_dims(mt, mdims, None, self.tok_span(*mname))?;
                    if matches!(mt.base(), GlType::Matrix { rows: 2, .. }) {
                        // Global structs' `matCx2` members are stored padded (`rewrite.rs`);
                        // one declared in a body is printed as written, which naga refuses.
                        self.error(
                            self.tok_span(*mname),
                            format!("`{}` member `{}` of a struct declared in a function is not supported", mt.base(), self.text(*mname)),
                            "declare the struct at global scope",
                        );
                    }
                    members.push(Member { name: Name::new(self.text(*mname)), ty: mt });
                }
                let name = sd.name.map_or_else(|| format!("glsl_run_struct{k}"), |n| self.text(n).to_string());
                let def = StructDef::new(Name::new(&name), members, &self.parsed.structs);
                self.out.local_structs.insert(Name::new(&name), def);
                if let Some(n) = sd.name {
                    let text = self.text(n);
                    self.declare(text, Sym::Type, self.tok_span(n));
                }
                GlType::Struct(Name::new(&name))
            }
        };
        let at = match ty.base {
            TypeBase::Keyword(t) | TypeBase::Named(t) => self.tok_span(t),
            TypeBase::Struct(k) => {
                let sd = &self.ast.structs[k as usize];
                sd.name.or(sd.members.first().map(|m| m.1)).map_or(Span::default(), |t| self.tok_span(t))
            }
        };
        self.apply_dims(base, &ty.dims, None, at)
    }

    /// `base` with the dimensions `dims` (outermost first); an unsized one takes `size`. An
    /// array of arrays is an error at `at` (GLSL 4.30, which glsl-run does not take).
    fn apply_dims(&mut self, base: GlType, dims: &List, size: Option<u32>, at: Span) -> Option<GlType> {
        let mut t = base;
        let ast: &'s Ast = self.ast;
        let dims = ast.dims(*dims);
        if dims.len() > 1 || (!dims.is_empty() && matches!(t, GlType::Array(..))) {
            self.error(at, "arrays of arrays need GLSL 4.30 (or GL_ARB_arrays_of_arrays)", "array of arrays");
            return None;
        }
        for d in dims.iter().rev() {
            let n = match d {
                Some(e) => self.array_size(*e)?,
                None => match size {
                    Some(n) => n,
                    None => return Some(GlType::Array(Box::new(t), 0)),
                },
            };
            t = GlType::Array(Box::new(t), n);
        }
        Some(t)
    }

    /// Arrays of arrays in the global declarations other than variables (struct and block
    /// members, parameters, return types): GLSL 4.30's, as for variables (`items`).
    fn array_of_array_rules(&mut self) {
        let aoa = |t: &GlType| matches!(t, GlType::Array(e, _) if matches!(**e, GlType::Array(..)));
        let mut found: Vec<(Span, String)> = Vec::new();
        for item in &self.parsed.items {
            match item {
                Item::Struct { members, .. } | Item::Block { members, .. } => {
                    found.extend(members.iter().filter(|m| aoa(&m.ty)).map(|m| (m.span, m.name.to_string())));
                }
                Item::Function { name, name_span, params, ret_ty, .. } => {
                    if aoa(ret_ty) {
                        found.push((*name_span, format!("{name}'s return type")));
                    }
                    found.extend(
                        params
                            .iter()
                            .filter(|p| aoa(&p.ty))
                            .map(|p| p.name.as_ref().map_or((*name_span, format!("a parameter of {name}")), |(n, sp)| (*sp, n.to_string()))),
                    );
                }
                _ => {}
            }
        }
        for (span, what) in found {
            self.error(span, format!("`{what}`: arrays of arrays need GLSL 4.30 (or GL_ARB_arrays_of_arrays)"), "array of arrays");
        }
    }

    fn array_size(&mut self, e: ExprId) -> Option<u32> {
        let t = self.expr(e);
        // GLSL's constant expressions (built-in calls only from 1.20), not just what folds.
        let v = self.const_value(e).filter(|_| self.is_constant(e));
        let n = match (t, v.as_ref().and_then(|v| v.data.first())) {
            (Some(GlType::Scalar(Scalar::Int)), Some(Num::I(n))) => *n,
            (Some(GlType::Scalar(Scalar::Uint)), Some(Num::U(n))) => *n as i64,
            (Some(_), _) => {
                self.error(self.span(e), "an array size is a constant integer expression", "not a constant integer");
                return None;
            }
            (None, _) => return None,
        };
        if n <= 0 {
            self.error(self.span(e), format!("an array size must be greater than zero, found {n}"), "array size");
            return None;
        }
        Some(n.min(i64::from(u32::MAX)) as u32)
    }

    fn decl(&mut self, d: u32) {
        let ast: &'s Ast = self.ast;
        let decl = &ast.decls[d as usize];
        self.out.decl_locals[d as usize] = self.out.locals.len() as u32;
        let Some(base) = self.resolve_type(&decl.ty) else {
            // Still declare the names, so their uses are not reported as unknown.
            for v in &decl.vars {
                let id = self.out.locals.len() as u32;
                let n = self.text(v.name);
                self.out.locals.push(Local { name: n, ty: GlType::Void, is_const: false, value: None, span: v.span });
                self.declare(n, Sym::Local(id), self.tok_span(v.name));
            }
            return;
        };
        if base.contains_sampler(&self.parsed.structs) {
            let span = decl.vars.first().map_or(Span::default(), |v| v.span);
            self.error(span, format!("a local cannot be a sampler (`{base}`): samplers are uniforms or function parameters"), "sampler local");
        }
        for v in &decl.vars {
            let n = self.text(v.name);
            let init_ty = v.init.and_then(|e| self.expr(e));
            // `float a[] = float[](...)`: the size comes from the initializer.
            let init_len = match &init_ty {
                Some(GlType::Array(_, n)) => Some(*n),
                _ => None,
            };
            let ty = self.apply_dims(base.clone(), &v.dims, init_len, v.span);
            let mut implicit = false;
            let ty = match ty {
                Some(GlType::Array(e, 0)) => match init_len {
                    Some(k) => Some(GlType::Array(e, k)),
                    // GLSL 1.10 section 4.1.9: an array declared without a size is sized by
                    // the constant indices it is used with, or by a redeclaration.
                    None if !decl.is_const && !matches!(*e, GlType::Array(..)) => {
                        implicit = true;
                        Some(GlType::Array(e, 0))
                    }
                    None => {
                        self.error(v.span, format!("`{n}` needs an array size (or an initializer that gives one)"), "unsized array");
                        Some(GlType::Array(e, 1))
                    }
                },
                t => t,
            };
            let mut value = None;
            if let (Some(ty), Some(init), Some(got)) = (&ty, v.init, &init_ty) {
                self.convert_to(init, got, ty, || format!("the initializer of `{n}`"));
                if decl.is_const {
                    if !self.is_constant(init) {
                        let why = if self.version < 120 { " (before GLSL 1.20 a built-in function call is not one)" } else { "" };
                        self.error(self.span(init), format!("the initializer of const `{n}` is not a constant expression{why}"), "not constant");
                    } else {
                        value = self.const_value(init).and_then(|v| crate::consteval::convert_implicit(&v, ty, &self.parsed.structs));
                        if let Some(v) = value.as_ref().filter(|v| is_nonfinite(v)) {
                            self.out.nonfinite.insert(init, v.clone());
                        }
                    }
                }
            }
            if decl.is_const && v.init.is_none() {
                self.error(v.span, format!("const `{n}` needs an initializer"), "no initializer");
            }
            if let Some(GlType::Void) = ty {
                self.error(v.span, format!("`{n}` cannot have type `void`"), "void variable");
            }
            let id = self.out.locals.len() as u32;
            let ty = ty.unwrap_or(GlType::Void);
            // A redeclaration of an implicitly sized local in its own scope gives its size.
            let start = self.marks.last().copied().unwrap_or(0);
            let earlier = self.scope[start..].iter().rev().find(|(name, _)| *name == n).map(|(_, sym)| *sym);
            if let Some(Sym::Local(prev)) = earlier
                && self.out.implicit_locals.contains(&prev)
                && let (GlType::Array(new_elem, size), Some(GlType::Array(old_elem, used))) = (&ty, self.out.locals.get(prev as usize).map(|l| &l.ty))
                && new_elem == old_elem
                && *size > 0
            {
                if *size < *used {
                    self.error(v.span, format!("`{n}` is redeclared with {size} elements, but element {} is used", used - 1), "too small");
                }
                let sized = ty.clone();
                self.out.locals.push(Local { name: n, ty, is_const: decl.is_const, value, span: v.span });
                self.out.locals[prev as usize].ty = sized;
                self.out.implicit_locals.remove(&prev);
                self.out.redeclared.insert(id, prev);
                continue;
            }
            if implicit {
                self.out.implicit_locals.insert(id);
            }
            self.out.locals.push(Local { name: n, ty, is_const: decl.is_const, value, span: v.span });
            self.declare(n, Sym::Local(id), self.tok_span(v.name));
        }
    }

    /// Reports a value of type `got` that does not convert to `want`.
    /// `what` names the value in the error, formatted only when there is one.
    fn convert_to(&mut self, e: ExprId, got: &GlType, want: &GlType, what: impl FnOnce() -> String) -> bool {
        if ops::converts(got, want, self.lang) {
            return true;
        }
        let what = what();
        let hint = if got.scalar() == Some(Scalar::Int) && want.scalar() == Some(Scalar::Float) && self.version < 120 {
            format!(" (GLSL {} has no implicit conversions: write `{}(...)` or a float literal)", self.version_text(), want)
        } else {
            String::new()
        };
        self.error(self.span(e), format!("{what} has type `{got}`, but `{want}` is needed{hint}"), format!("`{got}`"));
        false
    }

    fn version_text(&self) -> String {
        format!("{}.{:02}", self.version / 100, self.version % 100)
    }

    fn lookup(&self, name: &str) -> Option<Sym> {
        if let Some((_, s)) = self.scope.iter().rev().find(|(n, _)| *n == name) {
            return Some(*s);
        }
        self.params.iter().position(|(n, _, _)| *n == name).map(|i| Sym::Param(i as u16))
    }

    /// Declares a global (a later declaration of the name replaces the earlier one, which keeps
    /// its uses).
    fn insert_global(&mut self, name: &'a str, mut var: GlobalVar<'s>) {
        var.used = self.globals.get(name).is_some_and(|g| g.used);
        self.globals.insert(name, var);
    }

    /// `e`'s type, checked (a copy of what `out.expr_ty` records).
    fn expr(&mut self, e: ExprId) -> Option<GlType> {
        self.visit(e)?;
        self.out.expr_ty[e as usize].clone()
    }

    /// Checks `e`, recording its type in `out.expr_ty`; `Some(())` when it has one.
    fn visit(&mut self, e: ExprId) -> Option<()> {
        // Read in place (the AST outlives the checker's borrows), not copied.
        let ast: &'s Ast = self.ast;
        let ex = ast.expr(e);
        match ex.kind {
            ExprKind::Int { value, unsigned } => {
                // Mesa takes the `u` suffix in every version (GLSL adds it in 1.30).
                let _ = value;
                self.set(e, Some(GlType::Scalar(if unsigned { Scalar::Uint } else { Scalar::Int })), Ref::None)
            }
            ExprKind::Float { double, value } => {
                if double && !self.lang.doubles {
                    self.error(ex.span, "the `lf` suffix needs GLSL 4.00 (or `#extension GL_ARB_gpu_shader_fp64 : enable`)", "double literal");
                }
                // The literal's own token (its range includes parentheses around it).
                if let Some(t) = self.toks.get(ex.toks.0 as usize..ex.toks.1 as usize).and_then(|ts| ts.iter().find(|t| t.kind == crate::lex::Kind::Float))
                    && !t.text.contains(['.', 'e', 'E'])
                {
                    self.error(ex.span, format!("`{}` is no number: a float suffix needs a point or an exponent", t.text), "write `1.0` or `1.0f`");
                }
                let t = self.set(e, Some(GlType::Scalar(if double { Scalar::Double } else { Scalar::Float })), Ref::None);
                // `1e39` is +∞ as a float.
                if !double && (value as f32).is_infinite() {
                    self.note_nonfinite(e);
                }
                t
            }
            ExprKind::Bool(_) => self.set(e, Some(GlType::Scalar(Scalar::Bool)), Ref::None),
            ExprKind::Ident(tok) => self.ident(e, tok),
            ExprKind::Unary(op, a) => {
                self.visit(a)?;
                if op.is_step() {
                    self.lvalue(a, Written::Step(op));
                }
                let t = self.out.ty(a)?;
                match ops::unary(op, t, self.lang) {
                    Ok(r) => self.set(e, Some(r), Ref::None),
                    Err(m) => {
                        let label = format!("`{t}`");
                        self.error(ex.span, m, label);
                        self.set(e, None, Ref::None)
                    }
                }
            }
            ExprKind::Binary(op, a, b) => {
                let found_a = self.visit(a);
                let found_b = self.visit(b);
                found_a?;
                found_b?;
                let (Some(ta), Some(tb)) = (self.out.ty(a), self.out.ty(b)) else { return None };
                match ops::binary(op, ta, tb, self.lang) {
                    Ok(r) => {
                        let r = self.set(e, Some(r), Ref::None);
                        // `1.0 / 0.0`.
                        if op == BinOp::Div && self.literal_like(a) && self.literal_like(b) {
                            self.note_nonfinite(e);
                        }
                        self.note_undefined_integer_fold(e, op, b);
                        r
                    }
                    Err(m) => {
                        self.error(ex.span, m, "here");
                        self.set(e, None, Ref::None)
                    }
                }
            }
            ExprKind::Assign { op, lhs, rhs } => {
                let tl = self.expr(lhs);
                let tr = self.expr(rhs);
                self.lvalue(lhs, Written::Assignment);
                let (tl, tr) = (tl?, tr?);
                if matches!(tl, GlType::Array(..)) && self.version < 120 {
                    self.error(ex.span, "assigning a whole array needs GLSL 1.20", "array assignment");
                }
                match op {
                    None => {
                        self.convert_to(rhs, &tr, &tl, || "the assigned value".to_string());
                    }
                    Some(op) => match ops::binary(op, &tl, &tr, self.lang) {
                        Ok(r) if ops::converts(&r, &tl, self.lang) => {}
                        Ok(r) => self.error(ex.span, format!("`{}=`: `{tl} {} {tr}` is `{r}`, which cannot be stored in `{tl}`", op.text(), op.text()), "here"),
                        Err(m) => self.error(ex.span, m, "here"),
                    },
                }
                self.set(e, Some(tl), Ref::None)
            }
            ExprKind::Ternary(c, a, b) => {
                self.condition_expr(c, "`?:`");
                let ta = self.expr(a);
                let tb = self.expr(b);
                let (ta, tb) = (ta?, tb?);
                if ta.is_sampler() {
                    self.error(ex.span, "`?:` cannot choose between samplers", "samplers are not values");
                    return self.set(e, None, Ref::None);
                }
                let r = if ta == tb {
                    ta
                } else if ops::converts(&ta, &tb, self.lang) {
                    tb
                } else if ops::converts(&tb, &ta, self.lang) {
                    ta
                } else {
                    self.error(ex.span, format!("the two sides of `?:` have types `{ta}` and `{tb}`"), "here");
                    return self.set(e, None, Ref::None);
                };
                self.set(e, Some(r), Ref::None)
            }
            ExprKind::Comma(a, b) => {
                self.visit(a);
                let t = self.expr(b);
                self.set(e, t, Ref::None)
            }
            ExprKind::Call { callee, args } => {
                let t = self.call(e, callee, args);
                // `inversesqrt(0.0)`, `log(0.0)`: folded by GL to a value naga refuses.
                if let (Callee::Name(tok), Ref::BuiltinCall(_)) = (callee, self.out.reference(e))
                    && matches!(self.text(tok), "inversesqrt" | "log" | "log2" | "pow" | "exp" | "exp2" | "sqrt" | "asin" | "acos" | "tan" | "normalize")
                    && self.ast.list(args).iter().all(|&a| self.literal_like(a))
                {
                    self.note_nonfinite(e);
                }
                t
            }
            ExprKind::Index(base, index) => self.index(e, base, index),
            ExprKind::Field { base, name } => self.field(e, base, name),
            ExprKind::Length(base) => {
                let t = self.expr(base)?;
                if self.version < 120 {
                    self.error(ex.span, "`.length()` needs GLSL 1.20", "length");
                }
                if let Ref::Local(id) = self.out.reference(base)
                    && self.out.implicit_locals.contains(&id)
                {
                    self.error(ex.span, "`.length()` of an array declared without a size", "its size is not known here: declare it with one");
                }
                if self.out.reference(base) == Ref::Builtin
                    && let ExprKind::Ident(t) = self.ast.expr(base).kind
                    && unsized_builtin(self.text(t))
                {
                    let name = self.text(t);
                    self.unsized_builtin_error(
                        ex.span,
                        format!("`.length()` of `{name}`, which is declared without a size"),
                        "its size is not known here",
                        name,
                    );
                }
                match t {
                    GlType::Array(..) => self.set(e, Some(GlType::INT), Ref::None),
                    other => {
                        self.error(ex.span, format!("`.length()` applies to arrays, not `{other}`"), "length");
                        self.set(e, None, Ref::None)
                    }
                }
            }
        }
    }

    /// A literal, maybe negated: an operand naga folds with its operator.
    fn literal_like(&self, e: ExprId) -> bool {
        match self.ast.expr(e).kind {
            ExprKind::Int { .. } | ExprKind::Float { .. } => true,
            ExprKind::Unary(UnOp::Neg | UnOp::Plus, x) => self.literal_like(x),
            _ => false,
        }
    }

    /// A constant integer `/` or `%` by zero, or a shift by a negative amount or past the
    /// width: GLSL leaves the value undefined and naga refuses to fold it; the value Mesa's
    /// folding gives (0 for a division, the count's low five bits for a shift) is written.
    fn note_undefined_integer_fold(&mut self, e: ExprId, op: BinOp, rhs: ExprId) {
        if !matches!(op, BinOp::Div | BinOp::Mod | BinOp::Shl | BinOp::Shr) {
            return;
        }
        let Some(count) = self.const_value(rhs) else { return };
        let undefined = count.data.iter().any(|n| match (op, n) {
            (BinOp::Div | BinOp::Mod, Num::I(0) | Num::U(0)) => true,
            (BinOp::Shl | BinOp::Shr, Num::I(k)) => !(0..32).contains(k),
            (BinOp::Shl | BinOp::Shr, Num::U(k)) => *k >= 32,
            _ => false,
        });
        if !undefined {
            return;
        }
        let Some(v) = self.const_value(e) else { return };
        let (what, given) = match op {
            BinOp::Div | BinOp::Mod => ("an integer division by zero", "0"),
            _ => ("a shift by a negative count or one past the width", "the shift by the count's low five bits"),
        };
        let span = self.span(e);
        let d = Diagnostic::warning(format!("{what} in a constant expression: GLSL leaves the value undefined; glsl-run gives {given}, as Mesa does")).at(
            self.file,
            span,
            "undefined",
        );
        self.diags.push(d);
        self.out.nonfinite.insert(e, v);
    }

    fn note_nonfinite(&mut self, e: ExprId) {
        if let Some(v) = self.const_value(e).filter(is_nonfinite) {
            self.out.nonfinite.insert(e, v);
        }
    }

    fn ident(&mut self, e: ExprId, tok: u32) -> Option<()> {
        let name = self.text(tok);
        let span = self.tok_span(tok);
        match self.lookup(name) {
            Some(Sym::Local(id)) => {
                let t = self.out.locals[id as usize].ty.clone();
                // A local whose declaration was an error (its type unknown, kept as `void`):
                // its uses are not reported again.
                let t = (t != GlType::Void).then_some(t);
                return self.set(e, t, Ref::Local(id));
            }
            Some(Sym::Param(i)) => {
                let t = self.params[i as usize].1.clone();
                return self.set(e, Some(t), Ref::Param(i));
            }
            Some(Sym::Type) => {
                self.error(span, format!("`{name}` is a type, not a value"), "a type");
                return self.set(e, None, Ref::None);
            }
            None => {}
        }
        let (visible, in_function) = (self.visible_items, self.current_fn.is_some());
        if let Some(g) = self.globals.get_mut(name).filter(|g| g.item < visible || !in_function && g.item <= visible) {
            let t = g.ty.clone();
            // Marked here, gathered into `globals_used` once at the end (not hashed again per use).
            g.used |= in_function;
            return self.set(e, Some(t), Ref::Global);
        }
        if let Some(b) = builtins::variable(name, self.stage, 8) {
            // A redeclared `out gl_PerVertex` block declares only the members it lists.
            if self.stage == Stage::Vertex
                && matches!(name, "gl_Position" | "gl_PointSize" | "gl_ClipDistance" | "gl_ClipVertex")
                && let Some(Item::Block { members, .. }) = self
                    .parsed
                    .items
                    .iter()
                    .find(|i| matches!(i, Item::Block { name, quals, .. } if name == "gl_PerVertex" && quals.storage() == Some(Storage::Out)))
                && !members.iter().any(|m| m.name == name)
            {
                self.error(span, format!("`{name}` is not declared: the redeclared `gl_PerVertex` block leaves it out"), "not a member of gl_PerVertex");
                return self.set(e, Some(b.ty), Ref::Builtin);
            }
            // GL_ARB_sample_shading gives the sample built-ins of GLSL 4.00 to GLSL 1.30 and later.
            let by_extension = matches!(name, "gl_SampleID" | "gl_SamplePosition" | "gl_SampleMaskIn" | "gl_SampleMask" | "gl_NumSamples")
                && self.version >= 130
                && self.extensions.contains(&"GL_ARB_sample_shading");
            if b.since > self.version && !by_extension {
                self.error(span, format!("`{name}` needs GLSL {}.{:02}", b.since / 100, b.since % 100), "built-in variable");
            }
            // Deduplicated by the empty span at the name's start, so that an error at the name
            // itself (writing it) is still reported.
            if matches!(name, "gl_VertexIndex" | "gl_InstanceIndex") && self.reported.insert(Span::new(span.start, span.start)) {
                let gl_name = if name == "gl_VertexIndex" { "gl_VertexID" } else { "gl_InstanceID" };
                let d = Diagnostic::warning(format!("`{name}` is Vulkan GLSL's name (GL_KHR_vulkan_glsl); OpenGL rejects it"))
                    .at(self.file, span, "Vulkan built-in")
                    .note(format!("OpenGL's name is `{gl_name}`"));
                self.diags.push(d);
            }
            self.out.builtins_used.entry(name).or_insert(span);
            return self.set(e, Some(b.ty), Ref::Builtin);
        }
        if self.globals.contains_key(name) {
            self.error(span, format!("`{name}` is used before its declaration"), "declared later");
            return self.set(e, None, Ref::None);
        }
        if let Some(why) = crate::legacy::unsupported(name) {
            // Reported, with its reason, by the scan of built-ins.
            let _ = why;
            self.out.builtins_used.entry(name).or_insert(span);
            return self.set(e, None, Ref::Builtin);
        }
        let hint = self.closest(name).map(|c| format!(" (did you mean `{c}`?)")).unwrap_or_default();
        self.error(span, format!("`{name}` is not declared{hint}"), "unknown name");
        self.set(e, None, Ref::None)
    }

    /// The visible name closest to `name` (for "did you mean"), if one is close.
    fn closest(&self, name: &str) -> Option<&'a str> {
        let lower = name.to_ascii_lowercase();
        let mut best: Option<(usize, &'a str)> = None;
        let candidates = self.scope.iter().map(|(n, _)| *n).chain(self.params.iter().map(|p| p.0)).chain(self.globals.keys().copied());
        for c in candidates {
            let d = if c.to_ascii_lowercase() == lower { 0 } else { edit_distance(&lower, &c.to_ascii_lowercase()) };
            if d <= 2.max(name.len() / 4) && best.is_none_or(|(bd, _)| d < bd) {
                best = Some((d, c));
            }
        }
        best.map(|b| b.1)
    }

    fn lvalue(&mut self, e: ExprId, what: Written<'_>) {
        let ex = *self.ast.expr(e);
        match ex.kind {
            ExprKind::Ident(tok) => {
                let name = self.text(tok);
                if self.out.reference(e) == Ref::Global {
                    self.out.globals_written.insert(name);
                }
                let why = match self.out.reference(e) {
                    Ref::Local(id) if self.out.locals[id as usize].is_const => Some("it is `const`"),
                    Ref::Param(i) if self.params[i as usize].2 == Dir::ConstIn => Some("it is a `const` parameter"),
                    Ref::Global => match self.globals.get(name).and_then(|g| g.storage) {
                        Some(Storage::Uniform) => Some("it is a uniform"),
                        Some(Storage::Const) => Some("it is `const`"),
                        Some(Storage::In | Storage::Attribute) => Some("it is an input"),
                        Some(Storage::Varying) if self.stage == Stage::Fragment => Some("it is an input"),
                        _ => None,
                    },
                    Ref::Builtin => match builtins::variable(name, self.stage, 8) {
                        Some(b) if !b.writable => Some(if b.constant.is_some() {
                            "it is a constant"
                        } else if b.uniform {
                            "it is a uniform"
                        } else {
                            "it is an input"
                        }),
                        _ => None,
                    },
                    _ => None,
                };
                if let Some(why) = why {
                    self.error(ex.span, format!("`{name}` cannot be written in {what}: {why}"), "not writable");
                }
            }
            ExprKind::Index(base, _) => self.lvalue(base, what),
            ExprKind::Field { base, .. } => {
                if let Ref::Swizzle(c, n) = self.out.reference(e) {
                    let comps = &c[..n as usize];
                    if comps.iter().enumerate().any(|(i, x)| comps[..i].contains(x)) {
                        self.error(
                            ex.span,
                            format!("the swizzle `{}` names a component twice and cannot be written", self.text(self.field_tok(e))),
                            "repeated component",
                        );
                    }
                }
                self.lvalue(base, what)
            }
            _ => {
                if self.out.ty(e).is_some() {
                    self.error(ex.span, format!("{what} needs something it can write to (a variable, an element or a member)"), "not an l-value");
                }
            }
        }
    }

    fn field_tok(&self, e: ExprId) -> u32 {
        match self.ast.expr(e).kind {
            ExprKind::Field { name, .. } => name,
            _ => 0,
        }
    }

    fn index(&mut self, e: ExprId, base: ExprId, index: ExprId) -> Option<()> {
        let found_base = self.visit(base);
        let found_index = self.visit(index);
        if found_index.is_some()
            && let Some(ti) = self.out.ty(index)
            && !matches!(ti, GlType::Scalar(Scalar::Int | Scalar::Uint))
        {
            let msg = format!("an index is an `int` or a `uint`, found `{ti}`");
            self.error(self.span(index), msg, "index");
        }
        found_base?;
        let shape = match self.out.ty(base) {
            Some(GlType::Array(el, n)) => Ok(((**el).clone(), *n)),
            Some(GlType::Vector(s, n)) => Ok((GlType::Scalar(*s), u32::from(*n))),
            Some(GlType::Matrix { cols, rows, double }) => Ok((GlType::Vector(if *double { Scalar::Double } else { Scalar::Float }, *rows), u32::from(*cols))),
            Some(other) => Err(format!("`{other}` cannot be indexed")),
            None => return None,
        };
        let (elem, len) = match shape {
            Ok(shape) => shape,
            Err(msg) => {
                self.error(self.span(e), msg, "not an array, vector or matrix");
                return self.set(e, None, Ref::None);
            }
        };
        let constant = self.const_value(index).and_then(|v| match v.data.first() {
            Some(Num::I(k)) => Some(*k),
            Some(Num::U(k)) => Some(*k as i64),
            _ => None,
        });
        // `gl_TexCoord` and `gl_FragData` are sized by the largest index used.
        if let ExprKind::Ident(t) = self.ast.expr(base).kind {
            let name = self.text(t);
            // Unsized built-in arrays (not redeclared with a size: then they are globals) take
            // constant indices only (GLSL 1.20 section 4.1.9; Mesa from 1.10 on).
            if self.out.reference(base) == Ref::Builtin && unsized_builtin(name) && constant.is_none() {
                let msg = format!("`{name}` is declared without a size: it can be indexed only with a constant integral expression");
                self.unsized_builtin_error(self.span(index), msg, "not constant", name);
            }
            if self.out.reference(base) == Ref::Builtin && (name == "gl_TexCoord" || name == "gl_FragData") {
                let n = constant.map_or(8, |k| (k.clamp(0, 7) + 1) as u32);
                let slot = if name == "gl_TexCoord" { &mut self.out.tex_coord_len } else { &mut self.out.frag_data_len };
                *slot = (*slot).max(n);
            }
        }
        // An implicitly sized local grows to the largest constant index used on it.
        if let Ref::Local(id) = self.out.reference(base)
            && self.out.implicit_locals.contains(&id)
        {
            match constant {
                Some(k) if (0..65536).contains(&k) => {
                    if let Some(GlType::Array(el, n)) = self.out.locals.get_mut(id as usize).map(|l| &mut l.ty) {
                        let _ = el;
                        *n = (*n).max(k as u32 + 1);
                    }
                }
                Some(k) => self.error(self.span(index), format!("index {k} is out of bounds"), "out of bounds"),
                None => self.error(
                    self.span(index),
                    "an array declared without a size can be indexed only with a constant integral expression",
                    "not constant: give the array a size",
                ),
            }
            return self.set(e, Some(elem), Ref::None);
        }
        if let Some(k) = constant
            && (k < 0 || (len > 0 && k >= i64::from(len)))
        {
            let tb = self.out.ty(base).map(ToString::to_string).unwrap_or_default();
            self.error(self.span(index), format!("index {k} is out of bounds: `{tb}` has {len} elements"), "out of bounds");
        }
        if matches!(elem, GlType::Sampler(_)) && constant.is_none() && len > 0 {
            if self.version < 130 || self.version >= 400 || self.lang.gpu_shader5 {
                self.out.sampler_picks.insert(e, len);
            } else {
                let at = self.span(index);
                if self.reported.insert(at) {
                    let d = Diagnostic::error("samplers can only be indexed with constant expressions in GLSL 1.30 to 3.30")
                        .at(self.file, at, "not a constant index")
                        .note("GLSL 4.00 (or GL_ARB_gpu_shader5) takes a dynamically uniform index; GLSL 1.10 and 1.20 any index");
                    self.diags.push(d);
                }
            }
        }
        if self.is_uniform_block_array(base, &elem) {
            match constant {
                Some(k) if (0..i64::from(len)).contains(&k) => {
                    self.out.block_elements.insert(e, k as u32);
                }
                Some(_) => {}
                None if self.version < 400 && !self.lang.gpu_shader5 => {
                    self.error(self.span(index), "an array of uniform blocks is indexed with a constant integral expression before GLSL 4.00", "not constant")
                }
                // Taken where a member is read (`field`).
                None => {
                    if !self.dynamic_block_elements.iter().any(|(x, _)| *x == e) {
                        self.dynamic_block_elements.push((e, len));
                    }
                }
            }
        }
        self.set(e, Some(elem), Ref::None)
    }

    /// Whether `base` names an array of uniform blocks (`uniform Block { ... } b[2];`), whose
    /// elements are of type `elem`.
    fn is_uniform_block_array(&self, base: ExprId, elem: &GlType) -> bool {
        let (ExprKind::Ident(t), GlType::Struct(block)) = (self.ast.expr(base).kind, elem) else { return false };
        self.out.reference(base) == Ref::Global
            && self.blocks.contains_key(block.as_str())
            && self.globals.get(self.text(t)).is_some_and(|g| g.storage == Some(Storage::Uniform))
    }

    /// The elements of arrays of uniform blocks chosen at run time that are not read through a
    /// member (`b[i]` as a whole value): glsl-run reads those members one by one.
    fn unread_block_elements(&mut self) {
        for (e, _) in std::mem::take(&mut self.dynamic_block_elements) {
            let ExprKind::Index(_, index) = self.ast.expr(e).kind else { continue };
            self.error(
                self.span(index),
                "glsl-run reads an element of an array of uniform blocks chosen at run time only through its members (`b[i].member`)",
                "not constant",
            );
        }
    }

    fn field(&mut self, e: ExprId, base: ExprId, name: u32) -> Option<()> {
        self.visit(base)?;
        if let Some(k) = self.dynamic_block_elements.iter().position(|(x, _)| *x == base) {
            let (_, len) = self.dynamic_block_elements.swap_remove(k);
            self.out.block_picks.insert(e, len);
        }
        let field = self.text(name);
        let span = self.tok_span(name);
        let tb = self.out.ty(base)?;
        match tb {
            GlType::Struct(sname) => {
                let Some(def) = self.struct_def(sname) else { return self.set(e, None, Ref::None) };
                match def.members.iter().position(|m| m.name == field) {
                    Some(i) => {
                        let t = def.members[i].ty.clone();
                        self.set(e, Some(t), Ref::Member(i as u16))
                    }
                    None => {
                        let names: Vec<String> = def.members.iter().map(|m| format!("`{}`", m.name)).collect();
                        self.error(span, format!("`{sname}` has no member `{field}` (it has {})", names.join(", ")), "unknown member");
                        self.set(e, None, Ref::None)
                    }
                }
            }
            GlType::Vector(s, n) => match ops::swizzle(field, *n) {
                Ok((c, len)) => {
                    let t = if len == 1 { GlType::Scalar(*s) } else { GlType::Vector(*s, len) };
                    self.set(e, Some(t), Ref::Swizzle(c, len))
                }
                Err(m) => {
                    self.error(span, m, "swizzle");
                    self.set(e, None, Ref::None)
                }
            },
            GlType::Scalar(_) => {
                self.error(span, format!("`.{field}` on a scalar `{tb}`: swizzling a scalar needs GLSL 4.20"), "scalar");
                self.set(e, None, Ref::None)
            }
            other => {
                self.error(span, format!("`{other}` has no members"), "no member");
                self.set(e, None, Ref::None)
            }
        }
    }

    fn call(&mut self, e: ExprId, callee: Callee, args: List) -> Option<()> {
        let arg_ids: &[ExprId] = self.ast.list(args);
        let arg_tys: smallvec::SmallVec<[Option<GlType>; 4]> = arg_ids.iter().map(|a| self.expr(*a)).collect();
        let span = self.span(e);
        let target = match callee {
            Callee::Type(t) => {
                let spec = self.ast.types[t as usize];
                let ty = self.resolve_type(&spec)?;
                if let GlType::Array(el, 0) = ty { GlType::Array(el, arg_ids.len() as u32) } else { ty }
            }
            Callee::Name(tok) => {
                let name = self.text(tok);
                // GLSL 1.10 keeps functions apart from variables (1.20 section 4.2.2 has a
                // local hide the functions of its name): `float f; f(1.0);` calls `f`, as
                // Mesa's 1.10 does.
                let variable_hides = self.version > 110;
                if let Some(sym) = self.lookup(name).filter(|s| variable_hides || *s == Sym::Type) {
                    if sym != Sym::Type {
                        self.error(
                            self.tok_span(tok),
                            format!("`{name}` is a variable here, not a function (a local of that name hides it)"),
                            "not a function",
                        );
                        return self.set(e, None, Ref::None);
                    }
                    GlType::Struct(Name::new(name))
                } else if self.struct_def(name).is_some() && !self.blocks.contains_key(name) {
                    GlType::Struct(Name::new(name))
                } else {
                    if arg_tys.iter().any(Option::is_none) {
                        return self.set(e, None, Ref::None);
                    }
                    let tys: smallvec::SmallVec<[GlType; 4]> = arg_tys.into_iter().flatten().collect();
                    return self.function_call(e, tok, arg_ids, &tys);
                }
            }
        };
        if arg_tys.iter().any(Option::is_none) {
            return self.set(e, Some(target), Ref::Construct);
        }
        let tys: smallvec::SmallVec<[GlType; 4]> = arg_tys.into_iter().flatten().collect();
        if let Err(m) = self.constructor(&target, arg_ids, &tys) {
            self.error(span, m, format!("`{target}` constructor"));
        }
        self.set(e, Some(target), Ref::Construct)
    }

    /// GLSL's constructor rules for `target` from arguments of types `tys`.
    fn constructor(&mut self, target: &GlType, args: &[ExprId], tys: &[GlType]) -> Result<(), String> {
        if tys.is_empty() {
            return Err(format!("`{target}(...)` needs arguments"));
        }
        let basic = |t: &GlType| matches!(t, GlType::Scalar(_) | GlType::Vector(..) | GlType::Matrix { .. });
        match target {
            GlType::Scalar(_) => {
                if tys.len() > 1 {
                    return Err(format!("`{target}(...)` takes one argument, {} given", tys.len()));
                }
                if !basic(&tys[0]) {
                    return Err(format!("a `{target}` cannot be constructed from `{}`", tys[0]));
                }
                Ok(())
            }
            GlType::Vector(_, n) | GlType::Matrix { cols: n, .. } => {
                let want = ops::components(target).unwrap_or(0);
                if tys.len() == 1 && matches!(tys[0], GlType::Scalar(_)) {
                    return Ok(());
                }
                let is_matrix = matches!(target, GlType::Matrix { .. });
                if is_matrix && tys.len() == 1 && matches!(tys[0], GlType::Matrix { .. }) {
                    if self.version < 120 {
                        return Err("constructing a matrix from a matrix needs GLSL 1.20".into());
                    }
                    return Ok(());
                }
                let _ = n;
                let mut have = 0u32;
                for (k, t) in tys.iter().enumerate() {
                    if !basic(t) {
                        return Err(format!("argument {} of `{target}(...)` is a `{t}`: constructors take scalars, vectors and matrices", k + 1));
                    }
                    if is_matrix && matches!(t, GlType::Matrix { .. }) {
                        return Err(format!("a matrix argument to `{target}(...)` must be its only argument"));
                    }
                    if have >= want {
                        let _ = args;
                        return Err(format!("`{target}(...)` has too many arguments: {want} components are filled before argument {}", k + 1));
                    }
                    have += ops::components(t).unwrap_or(0);
                }
                if have < want {
                    return Err(format!("`{target}(...)` needs {want} components, the arguments give {have}"));
                }
                Ok(())
            }
            GlType::Struct(name) => {
                let Some(def) = self.struct_def(name) else { return Err(format!("unknown struct `{name}`")) };
                let members: Vec<GlType> = def.members.iter().map(|m| m.ty.clone()).collect();
                if members.len() != tys.len() {
                    return Err(format!("`{name}(...)` takes {} arguments (one per member), {} given", members.len(), tys.len()));
                }
                for (k, (m, t)) in members.iter().zip(tys).enumerate() {
                    if !ops::converts(t, m, self.lang) {
                        return Err(format!("argument {} of `{name}(...)` is a `{t}`, but the member is a `{m}`", k + 1));
                    }
                }
                Ok(())
            }
            GlType::Array(el, n) => {
                if self.version < 120 {
                    return Err("array constructors need GLSL 1.20".into());
                }
                if *n as usize != tys.len() {
                    return Err(format!("`{target}(...)` takes {n} arguments, {} given", tys.len()));
                }
                for (k, t) in tys.iter().enumerate() {
                    if !ops::converts(t, el, self.lang) {
                        return Err(format!("argument {} of `{target}(...)` is a `{t}`, but the elements are `{el}`", k + 1));
                    }
                }
                Ok(())
            }
            GlType::Sampler(_) => Err("samplers cannot be constructed".into()),
            GlType::Void => Err("`void` cannot be constructed".into()),
        }
    }

    /// A call of a user or built-in function: the best overload for the argument types.
    fn function_call(&mut self, e: ExprId, tok: u32, args: &[ExprId], tys: &[GlType]) -> Option<()> {
        let name = self.text(tok);
        let span = self.span(e);
        // (exact, conversions, ret, reference, directions)
        // (cost in conversions, return type, what it calls); the directions are found once, for
        // the one chosen.
        let mut candidates: smallvec::SmallVec<[(usize, &GlType, Ref); 4]> = smallvec::SmallVec::new();
        let mut arity_ok = false;
        let visible = self.visible_items;
        // A subroutine uniform calls the function chosen for it (wherever it is declared).
        if let Some(&item) = self.subroutine_choice.get(name)
            && let Some(Item::Function { params, ret_ty, .. }) = self.parsed.items.get(item)
        {
            let dirs: Vec<Dir> = params.iter().map(|p| dir_of(self.toks, &p.quals)).collect();
            if params.len() == tys.len()
                && let Some(c) = cost(tys, params.iter().map(|p| &p.ty).zip(dirs.iter().copied()), self.lang)
            {
                candidates.push((c, ret_ty, Ref::UserCall(item as u32)));
                arity_ok = true;
            } else {
                let want: Vec<String> = params.iter().map(|p| p.ty.to_string()).collect();
                self.error(span, format!("subroutine `{name}` takes ({}), and is called with other arguments", want.join(", ")), "wrong arguments");
                return self.set(e, None, Ref::None);
            }
        }
        // A user function hides every built-in of its name (GLSL 1.20 section 6.1, as Mesa
        // resolves calls in desktop GLSL): once the program declares `sin(float, float)`,
        // `sin(float)` is no longer there.
        let mut user_declared = false;
        if let Some(list) = self.functions.get(name) {
            for f in list.iter().filter(|f| f.item < visible) {
                user_declared = true;
                if f.params.len() != tys.len() {
                    continue;
                }
                arity_ok = true;
                if let Some(cost) = cost(tys, f.params.iter().map(|p| (&p.0, p.1)), self.lang) {
                    candidates.push((cost, f.ret, Ref::UserCall(f.item as u32)));
                }
            }
        }
        let mut builtin_known = false;
        let mut gated: Option<String> = None;
        if let Some(sigs) = builtins::lookup(name).filter(|_| !user_declared) {
            builtin_known = true;
            // What depends on the name alone, found once rather than per signature.
            // GL_ARB_shader_bit_encoding's bit casts and GL_ARB_texture_gather's gathers
            // come to GLSL 1.30.
            let bit_cast = self.bit_encoding && matches!(name, "floatBitsToInt" | "floatBitsToUint" | "intBitsToFloat" | "uintBitsToFloat");
            let gather_name = self.texture_gather && matches!((name, tys.len()), ("textureGather", 2) | ("textureGatherOffset", 3));
            let gpu_shader5 = self.lang.gpu_shader5 && GPU_SHADER5_FUNCTIONS.contains(&name);
            // GL_ARB_shader_texture_lod brings the 1.10 `*Lod` lookups to the fragment stage.
            let lod_extension =
                self.stage == Stage::Fragment && name.ends_with("Lod") && self.version < 130 && self.extensions.contains(&"GL_ARB_shader_texture_lod");
            // User candidates are all found above.
            let user_candidate = candidates.iter().any(|(_, _, r)| matches!(r, Ref::UserCall(_)));
            for s in sigs {
                if s.params.len() != tys.len() {
                    continue;
                }
                arity_ok = true;
                if !shapes_match(tys, &s.params) {
                    continue;
                }
                let dirs = (0..s.params.len()).map(|k| if s.outs & (1 << k) != 0 { Dir::Out } else { Dir::In });
                let Some(c) = cost(tys, s.params.iter().zip(dirs), self.lang) else { continue };
                let gather = gather_name && matches!(s.params.first(), Some(GlType::Sampler(st)) if st.kind != SampleKind::Depth);
                // GL_ARB_texture_cube_map_array brings the cube-array lookups to earlier versions.
                let cube_array = self.lang.cube_arrays && matches!(s.params.first(), Some(GlType::Sampler(st)) if st.dim == Dim::Cube && st.array);
                let since = if cube_array && s.since == 400 && name != "textureGather" {
                    110
                } else if bit_cast || gather {
                    130
                } else if gpu_shader5 && s.since == 400 {
                    110
                } else if self.lang.doubles
                    && s.since == 400
                    && (s.ret.scalar() == Some(Scalar::Double) || s.params.iter().any(|p| p.scalar() == Some(Scalar::Double)))
                {
                    // GL_ARB_gpu_shader_fp64 brings the double overloads to GLSL 1.50.
                    150
                } else {
                    s.since
                };
                if since > self.version {
                    // The first reason is kept: formatted once, not for every gated overload.
                    gated.get_or_insert_with(|| format!("`{name}` with these arguments needs GLSL {}.{:02}", s.since / 100, s.since % 100));
                    continue;
                }
                if s.stage.is_some_and(|st| st != self.stage) && !lod_extension {
                    gated
                        .get_or_insert_with(|| format!("`{name}` with these arguments is only available in the {} shader", s.stage.map_or("", |st| st.name())));
                    continue;
                }

                if user_candidate && c == 0 {
                    continue;
                }
                // `clamp(genType, genType, genType)` and `clamp(genType, float, float)` are
                // one function when genType is `float`: the table lists it twice.
                if candidates.iter().any(|(_, _, r)| matches!(r, Ref::BuiltinCall(o) if o.params == s.params)) {
                    continue;
                }
                candidates.push((c, &s.ret, Ref::BuiltinCall(s)));
            }
        }
        if candidates.is_empty() {
            let list: Vec<String> = tys.iter().map(|t| t.to_string()).collect();
            let msg = if let Some(g) = gated {
                g
            } else if !builtin_known && !self.functions.contains_key(name) {
                let hint = self.closest_function(name).map(|c| format!(" (did you mean `{c}`?)")).unwrap_or_default();
                format!("no function `{name}` is declared{hint}")
            } else if self.functions.get(name).is_some_and(|l| l.iter().all(|f| f.item >= visible)) && !builtin_known {
                format!("`{name}` is called before it is declared (declare a prototype before the call)")
            } else if !arity_ok {
                format!("no overload of `{name}` takes {} arguments", tys.len())
            } else {
                format!("no overload of `{name}` takes ({})", list.join(", "))
            };
            self.error(span, msg, "call");
            return self.set(e, None, Ref::None);
        }
        let best = candidates.iter().map(|c| c.0).min().unwrap_or(0);
        let tied = candidates.iter().filter(|c| c.0 == best).count();
        if tied > 1 && best > 0 && self.version < 400 {
            self.error(span, format!("the call of `{name}` is ambiguous: more than one overload takes these arguments after conversions"), "ambiguous");
        }
        // GLSL 4.00 section 6.1: a function is a better match than another when no argument
        // converts worse for it and one converts better. Of two conversions of an argument, an
        // exact match beats any conversion, float to double beats any other conversion, and int
        // or uint to float beats int or uint to double; no other two compare (int to float and
        // int to uint are equally good: a call needing either is ambiguous). The call is
        // ambiguous unless one function is better than every other.
        let mut chosen = None;
        if self.version >= 400 && candidates.len() > 1 && best > 0 {
            let params_of = |r: &Ref| -> Vec<&GlType> {
                match r {
                    Ref::BuiltinCall(s) => s.params.iter().collect(),
                    Ref::UserCall(item) => self
                        .functions
                        .get(name)
                        .and_then(|l| l.iter().find(|f| f.item == *item as usize))
                        .map(|f| f.params.iter().map(|p| &p.0).collect())
                        .unwrap_or_default(),
                    _ => Vec::new(),
                }
            };
            let params: Vec<Vec<&GlType>> = candidates.iter().map(|c| params_of(&c.2)).collect();
            let converts_better = |a: &GlType, p: &GlType, q: &GlType| -> bool {
                let (sa, sp, sq) = (a.scalar(), p.scalar(), q.scalar());
                let to_double = |s: Option<Scalar>| s == Some(Scalar::Double);
                let from_integer = matches!(sa, Some(Scalar::Int | Scalar::Uint));
                (a == p && a != q)
                    || (a != p && a != q && sa == Some(Scalar::Float) && to_double(sp) && !to_double(sq))
                    || (a != p && a != q && from_integer && sp == Some(Scalar::Float) && to_double(sq))
            };
            let better = |i: usize, j: usize| {
                let pairs = || tys.iter().zip(params[i].iter().zip(params[j].iter()));
                pairs().any(|(a, (p, q))| converts_better(a, p, q)) && !pairs().any(|(a, (p, q))| converts_better(a, q, p))
            };
            let one_best = (0..candidates.len()).find(|&i| (0..candidates.len()).all(|j| i == j || better(i, j)));
            chosen = one_best;
            if one_best.is_none() {
                let list: Vec<String> = tys.iter().map(|t| t.to_string()).collect();
                self.error(
                    span,
                    format!("the call `{name}({})` is ambiguous: no overload is a better match than every other (GLSL 4.00 section 6.1)", list.join(", ")),
                    "ambiguous",
                );
            }
        }
        let Some(&(_, ret, r)) = chosen.and_then(|i| candidates.get(i)).or_else(|| candidates.iter().find(|c| c.0 == best)) else {
            return self.set(e, None, Ref::None);
        };
        let ret = ret.clone();
        let dirs: smallvec::SmallVec<[Dir; 4]> = match r {
            Ref::BuiltinCall(s) => (0..s.params.len()).map(|k| if s.outs & (1 << k) != 0 { Dir::Out } else { Dir::In }).collect(),
            Ref::UserCall(item) => match self.parsed.items.get(item as usize) {
                Some(Item::Function { params, .. }) => params.iter().map(|p| dir_of(self.toks, &p.quals)).collect(),
                _ => smallvec::SmallVec::new(),
            },
            _ => smallvec::SmallVec::new(),
        };
        // Deprecated in GLSL 1.30, removed from the core profile only in 4.20 (Mesa compiles
        // them under `#version 330 core`): a warning.
        if let Ref::BuiltinCall(s) = r
            && s.compat
            && !self.compat
            && self.reported.insert(self.tok_span(tok))
        {
            let d = Diagnostic::warning(format!("`{name}` is deprecated in GLSL {} core", self.version_text()))
                .at(self.file, self.tok_span(tok), "deprecated built-in")
                .note("use the GLSL 1.30 names (`texture`, `textureProj`, `textureLod`, ...)");
            self.diags.push(d);
        }
        if let Ref::BuiltinCall(s) = r {
            self.builtin_limits(e, name, s, args, tok);
        }
        for (a, d) in args.iter().zip(&dirs) {
            if matches!(d, Dir::Out | Dir::InOut) {
                self.lvalue(*a, Written::OutArgument(name));
            }
        }
        if let (Ref::UserCall(callee), Some(caller)) = (r, self.current_fn) {
            self.out.calls.push((caller, callee));
        }
        if let Ref::UserCall(callee) = r
            && matches!(self.parsed.items.get(callee as usize), Some(Item::Function { block: None, .. }))
        {
            self.prototype_calls.push((callee as usize, span, self.dead_branch));
        }
        self.set(e, Some(ret), r)
    }

    /// `textureGather`, `textureGatherOffset` and `textureGatherOffsets` (GLSL 4.00 section
    /// 8.9.3): the component must be a constant integral expression (0 to 3, or a warning), and the
    /// offset (each of the four offsets) a constant expression within WGSL's range (GLSL 4.00 also allows a varying one; WGSL
    /// does not). The lookup is written for naga as a level-0 one and made a gather in its
    /// module (`ir::make_gathers`).
    fn gather(&mut self, call: ExprId, name: &str, shadow: bool, args: &[ExprId]) {
        let mut component = 0u8;
        let component_arg = match (shadow, name) {
            (true, _) => None,
            (false, "textureGather") => args.get(2),
            (false, _) => args.get(3),
        };
        if let Some(&c) = component_arg {
            let span = self.ast.expr(c).span;
            match self.is_constant(c).then(|| self.const_value(c)).flatten().and_then(|v| v.data.first().copied()) {
                Some(Num::I(k)) if (0..=3).contains(&k) => component = k as u8,
                Some(Num::I(k)) => {
                    // Mesa compiles it (its lookups keep the component's two low bits).
                    component = (k & 3) as u8;
                    let d = Diagnostic::warning(format!("the component of `{name}` is {k}, outside 0 to 3: OpenGL leaves the result undefined"))
                        .at(self.file, span, "component out of range")
                        .note(format!("glsl-run gathers component {component} (the two low bits, as Mesa does)"));
                    self.diags.push(d);
                }
                _ => self.error(span, format!("the component of `{name}` must be a constant integral expression"), "not a constant expression"),
            }
        }
        if matches!(name, "textureGatherOffset" | "textureGatherOffsets")
            && let Some(&offset) = args.get(if shadow { 3 } else { 2 })
        {
            let span = self.ast.expr(offset).span;
            match self.is_constant(offset).then(|| self.const_value(offset)).flatten() {
                Some(v) if v.data.iter().all(|n| matches!(n, Num::I(k) if (-8..=7).contains(k))) => {
                    self.out.offsets.insert(offset, v);
                }
                Some(_) => {
                    let d = Diagnostic::error(format!("`{name}` offset out of range"))
                        .at(self.file, span, "each component must be from -8 to 7")
                        .note("WGSL gathers with offsets from -8 to 7 (OpenGL's smallest gl_MinProgramTexelGatherOffset and gl_MaxProgramTexelGatherOffset)");
                    self.diags.push(d);
                }
                None => {
                    let d = Diagnostic::error(format!("the offset of `{name}` must be a constant expression"))
                        .at(self.file, span, "not a constant expression")
                        .note("GLSL 4.00 allows a varying gather offset; WGSL takes only constant ones");
                    self.diags.push(d);
                }
            }
        }
        self.out.gathers.insert(call, component);
    }

    /// Built-in calls GL compiles that WGSL (or naga, which glsl-run translates through) cannot
    /// run, refused here in GLSL's words; and the offsets of the `*Offset` lookups, which must
    /// be constant expressions and which naga takes only as literals (`offsets` holds their
    /// values, written in their place).
    fn builtin_limits(&mut self, call: ExprId, name: &str, sig: &Sig, args: &[ExprId], tok: u32) {
        let at = self.tok_span(tok);
        if matches!(name, "textureGather" | "textureGatherOffset" | "textureGatherOffsets")
            && let Some(GlType::Sampler(st)) = sig.params.first()
        {
            self.gather(call, name, st.kind == SampleKind::Depth, args);
            return;
        }
        if let Some(k) = offset_argument(name)
            && let Some(&offset) = args.get(k)
        {
            let span = self.ast.expr(offset).span;
            if !self.is_constant(offset) {
                self.error(span, format!("the offset of `{name}` must be a constant expression"), "not a constant expression");
            } else if let Some(v) = self.const_value(offset) {
                self.out.offsets.insert(offset, v);
            }
        }
        let array_lookup = matches!(
            name,
            "texture1DArray" | "texture1DArrayLod" | "texture2DArray" | "texture2DArrayLod" | "shadow1DArray" | "shadow1DArrayLod" | "shadow2DArray"
        );
        let needs = if array_lookup && !self.extensions.contains(&"GL_EXT_texture_array") {
            Some("`#extension GL_EXT_texture_array : enable` (GLSL 1.30 names it `texture`)")
        } else if name.ends_with("GradARB") && !self.extensions.contains(&"GL_ARB_shader_texture_lod") {
            Some("`#extension GL_ARB_shader_texture_lod : enable`")
        } else {
            None
        };
        if let Some(extension) = needs {
            let d = Diagnostic::error(format!("no function `{name}` is declared"))
                .at(self.file, at, "unknown function")
                .note(format!("`{name}` comes with {extension}"));
            if self.reported.insert(at) {
                self.diags.push(d);
            }
            return;
        }
        if let ("interpolateAtCentroid" | "interpolateAtSample" | "interpolateAtOffset", Some(&interpolant)) = (name, args.first()) {
            self.interpolant(name, interpolant);
            if name == "interpolateAtSample" {
                self.out.sample_interpolation.get_or_insert(at);
            }
            return;
        }
        let why = match (name, sig.params.first()) {
            ("textureQueryLod" | "textureQueryLOD", _) => "WGSL has no query of the level of detail a lookup would use",
            ("packDouble2x32" | "unpackDouble2x32", _) => "naga, which glsl-run translates through, has no 64-bit bit casts",
            (_, Some(GlType::Sampler(st)))
                if matches!(st.kind, SampleKind::Int | SampleKind::Uint)
                    && filtered_lookup(name)
                    && builtins::integer_nearest(name, &sig.params.iter().map(Some).collect::<Vec<_>>()).is_none() =>
            {
                "WGSL reads integer textures only with `texelFetch` and gathers, and gathers only 2D textures: glsl-run makes the nearest-texel lookup GL makes from a gather on 2D integer textures, not on 1D, 3D or cube ones"
            }
            _ => return,
        };
        let d = Diagnostic::error(format!("`{name}` is not supported by glsl-run")).at(self.file, at, "not supported").note(why);
        if self.reported.insert(at) {
            self.diags.push(d);
        }
    }

    /// The first argument of `interpolateAt*` must be a fragment input, or an element or member
    /// of one (GLSL 4.00 section 8.13, as Mesa reads it: through indices and members to the
    /// variable; a swizzle is refused).
    fn interpolant(&mut self, name: &str, interpolant: ExprId) {
        let mut root = interpolant;
        while let ExprKind::Index(b, _) | ExprKind::Field { base: b, .. } = self.ast.expr(root).kind {
            if let Ref::Swizzle(..) = self.out.reference(root) {
                self.error(self.span(interpolant), format!("the first argument of `{name}` must not be swizzled"), "a swizzle");
                return;
            }
            root = b;
        }
        let input = match self.ast.expr(root).kind {
            ExprKind::Ident(t) if self.out.reference(root) == Ref::Global => {
                self.globals.get(self.text(t)).is_some_and(|g| matches!(g.storage, Some(Storage::In | Storage::Varying)))
            }
            _ => false,
        };
        if !input {
            self.error(self.span(interpolant), format!("the first argument of `{name}` must be a fragment shader input"), "not an input");
        }
    }

    /// A loop's body in the scope of the loop's own declarations (the `for` initializer, a
    /// condition that declares a variable): GLSL 4.10 section 6.3, a compound body starts no new
    /// scope, so `for (int i; ...) { int i; }` redeclares `i`.
    fn stmts_sharing_scope(&mut self, body: StmtId) {
        match self.ast.stmt(body).kind {
            StmtKind::Block(list) => self.stmts(list),
            _ => self.stmt(body),
        }
    }

    fn closest_function(&self, name: &str) -> Option<&'a str> {
        self.functions.keys().copied().filter(|c| edit_distance(name, c) <= 2).min_by_key(|c| edit_distance(name, c))
    }

    /// Whether `e` is a constant expression (GLSL 4.10 §4.3.3).
    pub fn is_constant(&self, e: ExprId) -> bool {
        let ex = self.ast.expr(e);
        match ex.kind {
            ExprKind::Int { .. } | ExprKind::Float { .. } | ExprKind::Bool(_) => true,
            ExprKind::Ident(tok) => match self.out.reference(e) {
                Ref::Local(id) => self.out.locals[id as usize].is_const,
                Ref::Global => self.globals.get(self.text(tok)).is_some_and(|g| g.storage == Some(Storage::Const)),
                Ref::Builtin => builtins::constant(self.text(tok)).is_some(),
                _ => false,
            },
            ExprKind::Unary(op, a) => !op.is_step() && self.is_constant(a),
            ExprKind::Binary(_, a, b) => self.is_constant(a) && self.is_constant(b),
            ExprKind::Ternary(c, a, b) => self.is_constant(c) && self.is_constant(a) && self.is_constant(b),
            ExprKind::Index(a, i) => self.is_constant(a) && self.is_constant(i),
            ExprKind::Field { base, .. } => self.is_constant(base),
            ExprKind::Length(base) => matches!(self.out.ty(base), Some(GlType::Array(..))),
            ExprKind::Call { args, .. } => {
                let ok_callee = match self.out.reference(e) {
                    Ref::Construct => true,
                    Ref::BuiltinCall(_) => {
                        let ExprKind::Call { callee: Callee::Name(t), .. } = ex.kind else { return false };
                        let n = self.text(t);
                        self.version >= 120
                            && !n.starts_with("texture")
                            && !n.starts_with("shadow")
                            && !matches!(n, "noise1" | "noise2" | "noise3" | "noise4" | "ftransform")
                    }
                    _ => false,
                };
                ok_callee && self.ast.list(args).iter().all(|a| self.is_constant(*a))
            }
            ExprKind::Assign { .. } | ExprKind::Comma(..) => false,
        }
    }

    /// The value of a constant expression, where glsl-run can compute it.
    pub fn const_value(&self, e: ExprId) -> Option<Value> {
        super::fold::value(self, e)
    }

    pub(super) fn struct_def_pub(&self, name: &str) -> Option<&StructDef> {
        self.struct_def(name)
    }
    pub(super) fn structs(&self) -> &Structs {
        &self.parsed.structs
    }
    pub(super) fn ast(&self) -> &Ast {
        self.ast
    }
    pub(super) fn checked(&self) -> &Checked<'a> {
        &self.out
    }
    pub(super) fn global_value(&self, name: &str) -> Option<&Value> {
        self.globals.get(name).and_then(|g| g.value)
    }
    pub(super) fn token_text(&self, t: u32) -> &'a str {
        self.text(t)
    }
}

/// The cost of calling a signature with these argument types: the number of implicit
/// conversions (`None`: it does not apply). Out parameters convert the other way.
fn cost<'t>(args: &[GlType], params: impl Iterator<Item = (&'t GlType, Dir)>, lang: ops::Lang) -> Option<usize> {
    let mut n = 0;
    for (a, (p, d)) in args.iter().zip(params) {
        if a == p {
            continue;
        }
        let ok = match d {
            Dir::In | Dir::ConstIn => ops::converts(a, p, lang),
            Dir::Out => ops::converts(p, a, lang),
            Dir::InOut => false,
        };
        if !ok {
            return None;
        }
        n += 1;
    }
    Some(n)
}

/// Whether arguments of types `args` can be given to parameters of types `params` as far as
/// their shapes go: an implicit conversion changes only the scalar kind of a scalar, vector or
/// matrix, so a parameter of another shape takes no such argument (other types are left to
/// [`cost`]). A cheap test before [`cost`], for the many overloads of a built-in.
fn shapes_match(args: &[GlType], params: &[GlType]) -> bool {
    args.iter().zip(params).all(|(a, p)| match (a, p) {
        (GlType::Scalar(_), GlType::Scalar(_)) => true,
        (GlType::Vector(_, n), GlType::Vector(_, m)) => n == m,
        (GlType::Matrix { cols: c1, rows: r1, .. }, GlType::Matrix { cols: c2, rows: r2, .. }) => c1 == c2 && r1 == r2,
        (GlType::Scalar(_) | GlType::Vector(..) | GlType::Matrix { .. }, GlType::Scalar(_) | GlType::Vector(..) | GlType::Matrix { .. }) => false,
        _ => true,
    })
}

/// Levenshtein distance (for "did you mean").
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            cur[j + 1] = (prev[j] + usize::from(ca != *cb)).min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}
