//! What of a stage's function bodies the printer must write differently from the user's
//! tokens, decided on the checked AST before anything is written.
//!
//! naga's GLSL frontend compiles most of GLSL as OpenGL does, and the printer copies what it
//! compiles right as the user wrote it (the token path, byte-mapped). [`plan`] marks the rest:
//!
//! - **hoisted** expressions, evaluated into temporaries before their statement: `&&`, `||` and
//!   `?:` whose skipped side has side effects (naga evaluates both sides), calls whose `out` or
//!   `inout` argument is not a whole variable (the location is evaluated once, the value
//!   copied back after the call, as GLSL says), and side effects that come before one of those
//!   in GLSL's left-to-right order;
//! - **rewritten** expressions: built-ins naga lacks or computes differently (`modf`, `frexp`,
//!   `isnan`, `isinf`, `matrixCompMult`, `outerProduct`, the geometric functions on `float`,
//!   `noise*`, the extended-integer functions), unary minus on `uint`, `%` between a vector and a
//!   scalar, `==`/`!=` on structs and arrays, `.length()`, `gl_Max*` and `gl_DepthRange`,
//!   unsized array constructors, a swizzle indexed as an l-value, a vector built from one `bool`;
//! - **rewritten lookups**: a vertex shader's lookups without a level (`texture`, `texture2D`,
//!   `textureProj`, `textureOffset`: level 0, as GL reads there), the bias of 1D and depth
//!   lookups (their textures have one level here), `texelFetchOffset` (the offset added to the
//!   coordinate: naga drops it), `bitCount` of unsigned values (an `int`, as GLSL says), and
//!   lookup offsets that are constant expressions but not literals (written as their values);
//! - **lowered statements**: `switch` with fall-through, `default` before the end, declarations
//!   or `continue` in its body (an if-chain in a one-pass loop); `do`-`while` whose body
//!   continues (a first-pass flag); loops whose condition declares a variable or is hoisted;
//!   functions that can end without `return` (a zero value returned at the end);
//! - **renamed** locals that would collide in naga (a local hiding another local, a parameter, a
//!   struct type or a function);
//! - global initializers that are not constant expressions, run at the start of `main`;
//! - the order of functions (each after the functions it calls; prototypes dropped).
//!
//! A statement none of this touches is printed from its tokens; a marked one node by node.

use crate::analyze::StageSrc;
use crate::analyze::check::{Checked, Dir, Ref};
use crate::ast::{Ast, BinOp, Callee, Cond, ExprId, ExprKind, StmtId, StmtKind, UnOp};
use crate::nonfinite::{FoundSite, MAX_SITES, site_kind};
use crate::parse::{Item, Storage};
use crate::source::Stage;
use crate::types::{Dim, GlType, Name, SampleKind, SamplerType, Scalar, StructDef, Structs};
use rustc_hash::{FxHashMap as HashMap, FxHashSet as HashSet};

/// Expression flags.
pub(crate) const NEEDS: u8 = 1;
/// Has side effects (assignments, `++`/`--`, user calls, built-ins with `out` parameters).
pub(crate) const EFFECTS: u8 = 2;
/// Evaluated into a temporary before its statement.
pub(crate) const HOIST: u8 = 4;
/// Something inside is hoisted (or it is itself).
pub(crate) const HAS_HOIST: u8 = 8;

/// Statement flags (and `NEEDS` = 1).
pub(crate) const LOWER_SWITCH: u8 = 2;
pub(crate) const LOWER_DO: u8 = 4;
/// A `while`/`for` written as `while (true)`/`for (init; ; step)` with its condition tested in
/// the body (the condition declares a variable, or is hoisted).
pub(crate) const LOWER_LOOP: u8 = 8;
/// A `for` whose step is hoisted (a first-pass flag runs it at the top of the body).
pub(crate) const LOWER_STEP: u8 = 16;
/// A lowered `switch` whose body continues the loop around it.
pub(crate) const SWITCH_CONTINUES: u8 = 32;
/// Hoisted expressions directly in this statement (not in nested statements).
pub(crate) const STMT_HOISTS: u8 = 64;

/// A function written for a built-in naga lacks (or for `==` on a struct or array type), by
/// built-in and argument types.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(crate) struct Helper {
    /// The built-in's name, or `==`.
    pub builtin: &'static str,
    /// The type of the first argument.
    pub ty: GlType,
    /// `outerProduct`'s second argument.
    pub ty2: Option<GlType>,
}

pub(crate) struct Lowering {
    pub expr: Vec<u8>,
    pub stmt: Vec<u8>,
    /// New names of locals (index in `Checked::locals`).
    pub renames: HashMap<u32, Name>,
    /// The same, by the token that names the local (declarations and uses), for the token path.
    pub tok_renames: HashMap<u32, Name>,
    /// In the order they are written (a struct's `==` after its members').
    pub helpers: Vec<Helper>,
    /// Global initializers (expression ids) that run at the start of `main`.
    pub moved_inits: HashSet<ExprId>,
    /// Function items with a body, callees before callers.
    pub fn_order: Vec<usize>,
    /// Function items that need a `return` at the end of their body.
    pub add_return: HashSet<usize>,
    /// `Options::check_nonfinite`: the sites (`nonfinite.rs`) in the code that runs, in the
    /// order of their ids, and each site's id by its expression.
    pub sites: Vec<FoundSite>,
    pub site_ids: HashMap<ExprId, u32>,
}

impl Lowering {
    pub fn expr_has(&self, e: ExprId, flag: u8) -> bool {
        self.expr.get(e as usize).is_some_and(|f| f & flag != 0)
    }
    pub fn stmt_has(&self, s: StmtId, flag: u8) -> bool {
        self.stmt.get(s as usize).is_some_and(|f| f & flag != 0)
    }
}

/// Built-ins that naga has no GLSL name for, or writes no WGSL for: always through a helper
/// or an inline rewrite.
pub(crate) fn rewritten_builtin(name: &str, arg_types: &[Option<&GlType>]) -> bool {
    let first_scalar = matches!(arg_types.first(), Some(Some(GlType::Scalar(_))));
    match name {
        "modf" | "frexp" | "isnan" | "isinf" | "matrixCompMult" | "outerProduct" | "noise1" | "noise2" | "noise3" | "noise4" | "uaddCarry" | "usubBorrow"
        | "umulExtended" | "imulExtended" => true,
        // WGSL interpolates an input only where its declaration says: the value at another point
        // of the pixel is extrapolated from the centre's by the fine derivatives.
        "interpolateAtCentroid" | "interpolateAtSample" | "interpolateAtOffset" => true,
        "dot" | "normalize" | "reflect" | "faceforward" => first_scalar,
        "refract" => first_scalar || matches!(arg_types.first(), Some(Some(GlType::Vector(Scalar::Double, _)))),
        // naga drops `texelFetchOffset`'s offset (WGSL's `textureLoad` has none): the offset is
        // added to the coordinate, which is what GL's lookup does.
        "texelFetchOffset" => true,
        // GLSL's `bitCount` gives signed integers for unsigned arguments; naga's the argument's type.
        "bitCount" => matches!(arg_types.first(), Some(Some(t)) if t.scalar() == Some(Scalar::Uint)),
        _ => false,
    }
}

/// A texture lookup written for naga as another call than the user's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct LookupRewrite {
    /// The function naga is given.
    pub name: &'static str,
    /// `vec4(vec3(...), 1.0)` around it (the pre-1.30 `shadow2D*`, which return a `vec4`).
    pub wrap: bool,
    /// Arguments inserted before the user's argument `k`: a vertex shader's implicit lookups
    /// (`texture`, `texture2D`, `textureProj`, `textureOffset`) read the base level in GL
    /// (there are no derivatives outside the fragment stage), and WGSL allows only explicit
    /// levels there: level `0.0`, or zero gradients where naga has no explicit level
    /// (`sampler2DArrayShadow`, which it reads at level 0 for any gradient).
    pub inserted: Option<(usize, &'static str)>,
    /// The bias left out: WebGPU's 1D textures have one level, and so does every depth
    /// texture glsl-run binds, so a bias cannot change the level read; WGSL has no biased 1D
    /// or depth lookup.
    pub drop_bias: bool,
    /// Written after the call: the components of `textureSize` of the 2D texture that stands
    /// for a 1D array or 1D shadow texture (` . xz`, ` . x`).
    pub suffix: &'static str,
    /// The user's argument left out (a level that zero gradients stand for).
    pub skip: Option<usize>,
}

/// How the built-in lookup `name` with these argument types is written for naga, when not as
/// the user wrote it (beyond the renames of `legacy::texture_call`).
pub(crate) fn lookup_rewrite(name: &str, arg_types: &[Option<&GlType>], stage: Stage) -> Option<LookupRewrite> {
    let Some(Some(GlType::Sampler(st))) = arg_types.first() else { return None };
    // A rectangle texture has one level, which naga's 2D `textureSize` and `texelFetch` name.
    if st.dim == Dim::Rect {
        let at = match name {
            "textureSize" => 1,
            "texelFetch" => 2,
            _ => 0,
        };
        if at > 0 {
            let name = if at == 1 { "textureSize" } else { "texelFetch" };
            return Some(LookupRewrite { name, wrap: false, inserted: Some((at, "0")), drop_bias: false, suffix: "", skip: None });
        }
    }
    // naga's 2D array shadow lookups have no level; every depth texture glsl-run binds has
    // one, read with zero gradients.
    let (modern_name, legacy_wrap): (&str, bool) = crate::legacy::texture_call(name).map_or((name, false), |(m, w)| (m, w));
    if one_d_as_2d(st) && st.array && st.kind == SampleKind::Depth {
        // The level (argument 2) becomes zero gradients; an offset follows them.
        let gradient_form = match modern_name {
            "textureLod" => Some("textureGrad"),
            "textureLodOffset" => Some("textureGradOffset"),
            _ => None,
        };
        if let Some(name) = gradient_form {
            return Some(LookupRewrite {
                name,
                wrap: legacy_wrap,
                inserted: Some((2, "vec2 ( 0.0 ) , vec2 ( 0.0 )")),
                drop_bias: false,
                suffix: "",
                skip: Some(2),
            });
        }
    }
    if one_d_as_2d(st) && name == "textureSize" {
        let suffix = if st.array { " . xz" } else { " . x" };
        return Some(LookupRewrite { name: "textureSize", wrap: false, inserted: None, drop_bias: false, suffix, skip: None });
    }
    let (modern, wrap) = match crate::legacy::texture_call(name) {
        Some(renamed) => renamed,
        None => (static_lookup_name(name)?, false),
    };
    let depth = st.kind == SampleKind::Depth;
    // Arguments before the optional bias.
    let plain_arity = match modern {
        "texture" if depth && st.dim == Dim::Cube && st.array => return None,
        "texture" | "textureProj" => 2,
        "textureOffset" | "textureProjOffset" => 3,
        _ => return None,
    };
    let biased = arg_types.len() > plain_arity;
    if stage == Stage::Vertex && !biased {
        let array_depth = depth && st.array;
        let (explicit, inserted) = match (modern, array_depth) {
            ("texture", false) => ("textureLod", "0.0"),
            ("textureProj", false) => ("textureProjLod", "0.0"),
            ("textureOffset", false) => ("textureLodOffset", "0.0"),
            ("textureProjOffset", _) => ("textureProjLodOffset", "0.0"),
            ("texture", true) => ("textureGrad", "vec2 ( 0.0 ) , vec2 ( 0.0 )"),
            _ => ("textureGradOffset", "vec2 ( 0.0 ) , vec2 ( 0.0 )"),
        };
        return Some(LookupRewrite { name: explicit, wrap, inserted: Some((2, inserted)), drop_bias: false, suffix: "", skip: None });
    }
    (biased && (st.dim == Dim::D1 || depth)).then_some(LookupRewrite { name: modern, wrap, inserted: None, drop_bias: true, suffix: "", skip: None })
}

/// How the printer writes one argument of a texture lookup for the texture glsl-run binds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum ArgWrap {
    /// Through the helper `glsl_run_<builtin>` made for the argument's type ([`Helper`]).
    Helper(&'static str),
    /// A rectangle texture's texel coordinate, divided by the size of the texture (argument 0):
    /// `glsl_run_rect ( arg , vec2 ( textureSize ( s , 0 ) ) )`.
    Rect,
    /// A 1D offset or gradient as the 2D one of the 2D texture standing for a 1D array or
    /// 1D shadow texture: `ivec2 ( arg , 0 )`, `vec2 ( arg , 0.0 )`.
    Widened { before: &'static str, after: &'static str },
}

/// Whether a sampler is bound as a 2D texture of height 1 (a 1D array texture as a 2D array,
/// a 1D depth texture as a 2D one): WebGPU has neither; its 1D textures have no layers and
/// cannot be depth.
pub(crate) fn one_d_as_2d(st: &SamplerType) -> bool {
    st.dim == Dim::D1 && (st.array || st.kind == SampleKind::Depth)
}

/// The arguments of a built-in lookup the printer writes otherwise than the user did, and how
/// (empty for most calls):
/// - the layer of an array coordinate: GL reads layer `floor(z + 0.5)` of a 2D array
///   coordinate's `z` (GL 4.6 section 8.14.2) and of a cube-map array coordinate's `w`, naga's
///   GLSL front end the layer `int(z)`, which truncates (an interpolated `1.9999` reads layer 1):
///   `glsl_run_layer` (size 3, or 4 with a shadow reference) and `glsl_run_cube_layer` round it;
/// - a rectangle texture's coordinate and gradients, in texels, divided by its size;
/// - a 1D array or 1D shadow texture's coordinate, offset and gradients, as those of the 2D
///   texture of height 1 that stands for it (its `t` is 0.5, the one row's centre; a 1D array's
///   layer rounded as above).
pub(crate) fn arg_wraps(name: &str, arg_types: &[Option<&GlType>]) -> smallvec::SmallVec<[(usize, ArgWrap); 3]> {
    let mut out = smallvec::SmallVec::new();
    let Some(Some(GlType::Sampler(st))) = arg_types.first() else { return out };
    if st.multisampled || name == "textureSize" || name == "textureQueryLod" {
        return out;
    }
    let name = crate::legacy::texture_call(name).map_or(name, |(modern, _)| modern);
    let grad = name.contains("Grad");
    // Where the offset is: after the coordinate, the level or the gradients.
    let offset_at = if !name.ends_with("Offset") {
        None
    } else if grad {
        Some(4)
    } else if name.contains("Lod") {
        Some(3)
    } else {
        Some(2)
    };
    let coordinate = arg_types.get(1).copied().flatten();
    if one_d_as_2d(st) {
        if name.starts_with("texelFetch") {
            // `texelFetchOffset` adds its offset first (`print.rs`).
            out.push((1, ArgWrap::Helper("1d_fetch")));
            return out;
        }
        out.push((1, ArgWrap::Helper(if st.array { "1d_array" } else { "1d_shadow" })));
        if grad {
            out.push((2, ArgWrap::Widened { before: "vec2 (", after: ", 0.0 )" }));
            out.push((3, ArgWrap::Widened { before: "vec2 (", after: ", 0.0 )" }));
        }
        if let Some(k) = offset_at {
            out.push((k, ArgWrap::Widened { before: "ivec2 (", after: ", 0 )" }));
        }
        return out;
    }
    if st.dim == Dim::Rect {
        if !name.starts_with("texelFetch") {
            out.push((1, ArgWrap::Rect));
            if grad {
                out.push((2, ArgWrap::Rect));
                out.push((3, ArgWrap::Rect));
            }
        }
        return out;
    }
    let layered = matches!(
        name,
        "texture" | "textureLod" | "textureOffset" | "textureLodOffset" | "textureGrad" | "textureGradOffset" | "textureGather" | "textureGatherOffset"
    );
    if layered && st.array {
        match (st.dim, coordinate) {
            (Dim::D2, Some(GlType::Vector(Scalar::Float, 3 | 4))) => out.push((1, ArgWrap::Helper("layer"))),
            (Dim::Cube, Some(GlType::Vector(Scalar::Float, 4))) => out.push((1, ArgWrap::Helper("cube_layer"))),
            _ => {}
        }
    }
    out
}

fn static_lookup_name(name: &str) -> Option<&'static str> {
    ["texture", "textureProj", "textureOffset", "textureProjOffset"].into_iter().find(|n| *n == name)
}

/// A constructor of one argument that drops components and converts their kind (`float(bvec2)`,
/// `vec2(bvec3)`), which naga does not compile: how many components it keeps (written as a
/// swizzle of the argument before the conversion).
pub(crate) fn narrowing_conversion(result: Option<&GlType>, arg: Option<&GlType>, args: usize) -> Option<u8> {
    let (Some(result), Some(GlType::Vector(from, m))) = (result, arg) else { return None };
    let (to, n) = match result {
        GlType::Scalar(s) => (*s, 1),
        GlType::Vector(s, n) => (*s, *n),
        _ => return None,
    };
    (args == 1 && to != *from && n < *m).then_some(n)
}

/// Whether the built-in `name` needs a helper function (and is not rewritten inline).
fn helper_builtin(name: &str) -> bool {
    matches!(
        name,
        "modf"
            | "frexp"
            | "matrixCompMult"
            | "outerProduct"
            | "normalize"
            | "reflect"
            | "refract"
            | "faceforward"
            | "uaddCarry"
            | "usubBorrow"
            | "umulExtended"
            | "imulExtended"
            | "interpolateAtSample"
            | "interpolateAtOffset"
    )
}

struct Planner<'s, 'a> {
    src: &'s StageSrc<'a>,
    ast: &'s Ast,
    checked: &'s Checked<'a>,
    out: Lowering,
    /// Enclosing loops and switches while walking a function: `true` for a lowered switch.
    breakables: Vec<(StmtId, bool)>,
    /// `Options::check_nonfinite`: the id the stage's first site gets (ids are the program's),
    /// while walking code that runs (not constant expressions).
    trace: Option<u32>,
    tracing: bool,
    /// Some struct of the stage has a member stored differently (`stored_member`): else no
    /// expression needs the struct lookups of `stored_value` and its kin.
    stored: bool,
    /// What naga types otherwise than any other value of its GL type (`spaced_members`).
    spaced: Spaced,
}

/// Values naga's GLSL front end gives another type than any other value of their GL type
/// (`spaced_members`): empty in nearly every stage.
#[derive(Default)]
struct Spaced {
    /// Struct array members (the struct, the member's index) spaced by std140.
    members: Vec<(Name, u16)>,
    /// The structs holding such a member at any depth.
    structs: Vec<Name>,
    /// The uniforms (loose, block instances, members of blocks without one) of a type
    /// holding such a struct: naga lays a uniform block out by std430, which spaces those
    /// members as WGSL does, so their struct types are not the declared ones either.
    uniforms: Vec<Name>,
}

/// Decides what the printer rewrites in the stage.
pub(crate) fn plan(src: &StageSrc<'_>, trace: Option<u32>) -> Lowering {
    let ast = &src.parsed.ast;
    let mut p = Planner {
        src,
        ast,
        checked: &src.checked,
        out: Lowering {
            expr: vec![0; ast.exprs.len()],
            stmt: vec![0; ast.stmts.len()],
            renames: HashMap::default(),
            tok_renames: HashMap::default(),
            helpers: Vec::new(),
            moved_inits: HashSet::default(),
            fn_order: Vec::new(),
            add_return: HashSet::default(),
            sites: Vec::new(),
            site_ids: HashMap::default(),
        },
        breakables: Vec::new(),
        trace,
        tracing: false,
        stored: src.parsed.structs.values().any(|d| d.members.iter().any(|m| stored_member(&m.ty).is_some())),
        spaced: spaced_members(src),
    };
    // A struct type declared without a name: its `struct` keyword stands for the type in the
    // declarations that use it, written as the name the parser gave it.
    for (tok, name) in &src.parsed.anonymous_structs {
        p.out.tok_renames.insert(*tok, name.clone());
    }
    // `precise` (GLSL 4.00, GL_ARB_gpu_shader5): naga has no such qualifier; it is written as
    // nothing (it forbids reassociating the expressions it qualifies, which glsl-run leaves as
    // written in any case).
    if src.lang().version >= 400 || src.lang().gpu_shader5 {
        for (k, t) in src.toks.iter().enumerate() {
            if t.text == "precise" && t.is_ident() {
                p.out.tok_renames.insert(k as u32, Name::new(""));
            }
        }
    }
    // The checker did not run (the stage has errors): nothing is printed anyway.
    if src.checked.expr_ty.len() != ast.exprs.len() {
        return p.out;
    }
    p.renames();
    for (k, item) in src.parsed.items.iter().enumerate() {
        match item {
            Item::Function { block: Some(b), ret_ty, .. } => {
                p.tracing = trace.is_some();
                p.stmt(*b);
                p.tracing = false;
                if *ret_ty != GlType::Void && !ends_in_return(ast, *b) {
                    p.out.add_return.insert(k);
                }
            }
            Item::Var { quals, decls, .. } => {
                for d in decls {
                    if let Some(e) = d.init_expr {
                        p.expr(e);
                        let storage = quals.storage();
                        let moved = storage.is_none() && !src.checked.init_values.contains_key(&e)
                            || matches!(storage, None | Some(Storage::Const)) && src.checked.nonfinite.contains_key(&e)
                            || matches!(storage, None | Some(Storage::Const)) && naga_global_const_fails(src, d);
                        if moved || p.out.expr_has(e, HAS_HOIST) {
                            p.out.moved_inits.insert(e);
                        }
                    }
                }
            }
            _ => {}
        }
    }
    p.order_functions();
    p.out
}

/// Global constants naga's GLSL front end cannot evaluate at global scope (its evaluator then
/// indexes the wrong arena and panics, naga 30): an initializer that indexes a constant
/// (`const vec2 c = m[1];`), and a struct with an array inside. Their initializers run at the
/// start of `main` instead, where naga evaluates them; GL's values are the same.
fn naga_global_const_fails(src: &StageSrc<'_>, d: &crate::parse::Declarator) -> bool {
    let toks = &src.toks;
    let indexes = d.init.clone().is_some_and(|r| {
        r.clone().any(|k| {
            toks[k].is("[")
                && k > r.start
                && crate::types::GlType::from_keyword(toks[k - 1].text).is_none()
                && !src.parsed.structs.contains_key(toks[k - 1].text)
        })
    });
    indexes || struct_holds_array(&d.ty, &src.parsed.structs)
}

fn struct_holds_array(ty: &GlType, structs: &crate::types::Structs) -> bool {
    match ty.base() {
        GlType::Struct(n) => structs.get(n).is_some_and(|def| def.has_array),
        _ => false,
    }
}

/// Whether a matrix constructor's arguments (of these types) are pieces naga does not take:
/// vectors that are not whole columns of `rows` components, or vectors mixed with scalars
/// (`mat2(vec4)`, `mat3(vec2, float, vec3, vec3)`). One scalar (the diagonal), one matrix,
/// all columns or all scalars it takes.
/// Whether a constructor's arguments hold more components than its vector or matrix takes:
/// GLSL drops the rest of the last argument it uses (`vec3(1.0, v4)`, `mat2(a, b, c, v4)`),
/// naga refuses them.
pub(crate) fn components_left_over(target: Option<&GlType>, args: &[Option<&GlType>]) -> bool {
    let wanted = match target {
        Some(GlType::Vector(_, n)) => usize::from(*n),
        Some(GlType::Matrix { cols, rows, .. }) => usize::from(*cols) * usize::from(*rows),
        _ => return false,
    };
    let given: usize = args
        .iter()
        .map(|t| match t {
            Some(GlType::Vector(_, n)) => usize::from(*n),
            Some(GlType::Matrix { cols, rows, .. }) => usize::from(*cols) * usize::from(*rows),
            _ => 1,
        })
        .sum();
    args.len() > 1 && given > wanted
}

pub(crate) fn matrix_from_pieces(args: &[Option<&GlType>], rows: u8) -> bool {
    let vector = |t: &Option<&GlType>| matches!(t, Some(GlType::Vector(..)));
    let column = |t: &Option<&GlType>| matches!(t, Some(GlType::Vector(_, n)) if *n == rows);
    args.iter().any(vector) && !args.iter().all(column)
}

/// An integer `/` or `%` by a literal zero (`1 / 0`): GL leaves the value undefined, naga's
/// constant evaluator refuses it, so the divisor is written through a function
/// (`glsl_run_opaque`), which naga does not evaluate at compile time.
pub(crate) fn zero_divisor(src: &StageSrc<'_>, op: BinOp, r: ExprId) -> bool {
    matches!(op, BinOp::Div | BinOp::Mod)
        && matches!(src.parsed.ast.expr(r).kind, ExprKind::Int { value: 0, .. })
        && src.checked.ty(r).is_some_and(|t| matches!(t.scalar(), Some(Scalar::Int | Scalar::Uint)))
}

/// Whether every path through `s` ends in `return` or `discard` (so nothing falls off the end).
fn ends_in_return(ast: &Ast, s: StmtId) -> bool {
    match ast.stmt(s).kind {
        StmtKind::Return(_) | StmtKind::Discard => true,
        StmtKind::Block(list) => ast.list(list).last().is_some_and(|&l| ends_in_return(ast, l)),
        StmtKind::If { then, els: Some(e), .. } => ends_in_return(ast, then) && ends_in_return(ast, e),
        _ => false,
    }
}

/// Whether a statement ends a `switch` segment without falling into the next one.
impl<'a> Planner<'_, 'a> {
    fn ty(&self, e: ExprId) -> Option<&GlType> {
        self.checked.ty(e)
    }

    fn set(&mut self, e: ExprId, flag: u8) {
        self.out.expr[e as usize] |= flag;
    }

    fn has(&self, e: ExprId, flag: u8) -> bool {
        self.out.expr_has(e, flag)
    }

    /// Makes `e` a site of the NaN/infinity trace (written as a call of its own function) if it
    /// is one and runs. `a /= b` is one where `a` is a variable or a swizzle of one (written
    /// `a = site ( a , b )`).
    fn site(&mut self, e: ExprId) -> bool {
        let Some(base) = self.trace else { return false };
        if !self.tracing || base as usize + self.out.sites.len() >= MAX_SITES {
            return false;
        }
        let Some(kind) = site_kind(self.src, e) else { return false };
        if let ExprKind::Assign { lhs, .. } = self.ast.expr(e).kind {
            let plain = |x: ExprId| {
                matches!(self.ast.expr(x).kind, ExprKind::Ident(_)) && matches!(self.checked.reference(x), Ref::Local(_) | Ref::Param(_) | Ref::Global)
            };
            let place = match self.ast.expr(lhs).kind {
                ExprKind::Ident(_) => plain(lhs),
                ExprKind::Field { base, .. } => plain(base) && matches!(self.checked.reference(lhs), Ref::Swizzle(..)),
                _ => false,
            };
            if !place || self.stored && stored_value(self.src, lhs).is_some() {
                return false;
            }
        }
        self.out.site_ids.insert(e, base + self.out.sites.len() as u32);
        self.out.sites.push(FoundSite { expr: e, kind });
        true
    }

    /// Locals that naga would confuse: one hiding a local or parameter of an enclosing scope
    /// (naga's scopes of `do` and `switch` bodies differ from GLSL's), or named like a struct
    /// type or a function of the stage.
    fn renames(&mut self) {
        let src = self.src;
        // Sorted, for `binary_search` (no hashing for a handful of names).
        let mut type_or_fn: Vec<&str> = Vec::new();
        for item in &src.parsed.items {
            match item {
                Item::Struct { name, .. } | Item::Function { name, .. } => type_or_fn.push(name.as_str()),
                _ => {}
            }
        }
        type_or_fn.extend(self.checked.local_structs.keys().map(|s| s.as_str()));
        type_or_fn.sort_unstable();
        for item in &src.parsed.items {
            let Item::Function { block: Some(b), params, .. } = item else { continue };
            // Parameters by their tokens' text (the stage's lifetime).
            let mut scope: Vec<&'a str> = Vec::new();
            for p in params {
                if let Some((n, span)) = &p.name
                    && let Some(t) = src.toks.iter().find(|t| t.span == *span && t.text == n.as_str())
                {
                    scope.push(t.text);
                }
            }
            self.rename_walk(*b, &mut scope, &type_or_fn);
        }
        if self.out.renames.is_empty() {
            return;
        }
        // The tokens that name a renamed local: its declarations and every use.
        for (e, r) in self.checked.refs.iter().enumerate() {
            if let Ref::Local(l) = r
                && let Some(n) = self.out.renames.get(l)
                && let ExprKind::Ident(tok) = self.ast.exprs[e].kind
            {
                self.out.tok_renames.insert(tok, n.clone());
            }
        }
    }

    fn declare_local(&mut self, local: u32, tok: u32, scope: &mut Vec<&'a str>, type_or_fn: &[&str]) {
        let name = self.src.toks[tok as usize].text;
        if scope.contains(&name) || type_or_fn.binary_search(&name).is_ok() {
            let new = Name::from(format!("{name}_glsl_run{local}"));
            self.out.renames.insert(local, new.clone());
            self.out.tok_renames.insert(tok, new);
        }
        scope.push(name);
    }

    fn rename_walk(&mut self, s: StmtId, scope: &mut Vec<&'a str>, type_or_fn: &[&str]) {
        let ast = self.ast;
        let st = *ast.stmt(s);
        let mark = scope.len();
        match st.kind {
            StmtKind::Decl(d) => {
                let first = self.checked.decl_locals.get(d as usize).copied().unwrap_or(0);
                for (k, tok) in ast.decls[d as usize].vars.iter().map(|v| v.name).enumerate() {
                    let id = first + k as u32;
                    // A redeclaration that sizes an earlier local is that local.
                    if let Some(&earlier) = self.checked.redeclared.get(&id) {
                        if let Some(name) = self.out.renames.get(&earlier).cloned() {
                            self.out.tok_renames.insert(tok, name.clone());
                            self.out.renames.insert(id, name);
                        }
                        continue;
                    }
                    self.declare_local(id, tok, scope, type_or_fn);
                }
                return; // declared into the enclosing scope
            }
            StmtKind::Block(list) => {
                for &c in ast.list(list) {
                    self.rename_walk(c, scope, type_or_fn);
                }
            }
            StmtKind::If { then, els, .. } => {
                self.rename_walk(then, scope, type_or_fn);
                scope.truncate(mark);
                if let Some(e) = els {
                    self.rename_walk(e, scope, type_or_fn);
                }
            }
            StmtKind::Switch { body, .. } => {
                for &c in ast.list(body) {
                    self.rename_walk(c, scope, type_or_fn);
                }
            }
            StmtKind::While { cond, body } => {
                if let Cond::Decl { name, .. } = cond
                    && let Some(&l) = self.checked.cond_locals.get(&s)
                {
                    self.declare_local(l, name, scope, type_or_fn);
                }
                self.rename_walk(body, scope, type_or_fn);
            }
            StmtKind::DoWhile { body, .. } => self.rename_walk(body, scope, type_or_fn),
            StmtKind::For { init, cond, body, .. } => {
                if let Some(i) = init {
                    self.rename_walk(i, scope, type_or_fn);
                }
                if let Some(Cond::Decl { name, .. }) = cond
                    && let Some(&l) = self.checked.cond_locals.get(&s)
                {
                    self.declare_local(l, name, scope, type_or_fn);
                }
                self.rename_walk(body, scope, type_or_fn);
            }
            _ => {}
        }
        scope.truncate(mark);
    }

    /// Marks statement `s` and what is in it; returns whether it needs printing node by node.
    fn stmt(&mut self, s: StmtId) -> bool {
        let ast = self.ast;
        let st = *ast.stmt(s);
        if self.checked.dead_branches.contains(&s) {
            // Written as `{ }` (see `Checked::dead_branches`).
            self.out.stmt[s as usize] |= NEEDS;
            return true;
        }
        let mut flags = 0u8;
        let mut needs = false;
        let mut hoists = false;
        // An expression directly in the statement.
        let direct = |p: &mut Self, e: ExprId, needs: &mut bool, hoists: &mut bool| {
            *needs |= p.expr(e);
            *hoists |= p.has(e, HAS_HOIST);
        };
        match st.kind {
            StmtKind::Expr(e) => direct(self, e, &mut needs, &mut hoists),
            StmtKind::Decl(d) => {
                let decl = &ast.decls[d as usize];
                // A `const` initializer is a constant expression: nothing to trace in it.
                let tracing = self.tracing;
                self.tracing &= !decl.is_const;
                for v in &decl.vars {
                    if let Some(i) = v.init {
                        direct(self, i, &mut needs, &mut hoists);
                    }
                    // Sizes that are not literals (a local `const`): written as numbers.
                    needs |= ast.dims(v.dims).iter().chain(ast.dims(decl.ty.dims)).any(|d| d.is_none_or(|x| !matches!(ast.expr(x).kind, ExprKind::Int { .. })));
                }
                // Several names with array dimensions: one declaration each (see `print::decl`).
                needs |= decl.vars.len() > 1 && decl.vars.iter().any(|v| !ast.dims(v.dims).is_empty());
                // A redeclaration that sizes an earlier local is written as an assignment.
                let first = self.checked.decl_locals.get(d as usize).copied().unwrap_or(0);
                needs |= (0..decl.vars.len() as u32).any(|k| self.checked.redeclared.contains_key(&(first + k)));
                self.tracing = tracing;
            }
            StmtKind::Block(list) => {
                for &c in ast.list(list) {
                    needs |= self.stmt(c);
                }
            }
            StmtKind::If { cond, then, els } => {
                direct(self, cond, &mut needs, &mut hoists);
                needs |= self.stmt(then);
                if let Some(e) = els {
                    needs |= self.stmt(e);
                }
            }
            StmtKind::Switch { selector, body } => {
                direct(self, selector, &mut needs, &mut hoists);
                let lowered = self.switch_needs_lowering(body);
                if lowered {
                    flags |= LOWER_SWITCH;
                    needs = true;
                }
                self.breakables.push((s, lowered));
                for &c in ast.list(body) {
                    needs |= self.stmt(c);
                }
                self.breakables.pop();
                // `int` and `uint` labels mixed (GLSL 4.00): all written as `uint`.
                let label_types = ast.list(body).iter().filter_map(|&c| match ast.stmt(c).kind {
                    StmtKind::Case(e) => Some(self.checked.ty(e)),
                    _ => None,
                });
                needs |= std::iter::once(self.checked.ty(selector)).chain(label_types).collect::<Vec<_>>().windows(2).any(|w| w[0] != w[1]);
            }
            StmtKind::Case(e) => {
                let tracing = std::mem::replace(&mut self.tracing, false);
                self.expr(e);
                self.tracing = tracing;
            }
            StmtKind::Default | StmtKind::Break | StmtKind::Discard => {}
            // A precision statement (`precision highp float;`, which desktop GL ignores) is
            // written as `;`: naga's parser takes none inside a function.
            StmtKind::Empty => needs |= st.toks.1 > st.toks.0 + 1,
            StmtKind::Continue => {
                // A `continue` inside lowered switches: a flag and a `break` out of each.
                let mut through_switch = false;
                for &(b, lowered) in self.breakables.iter().rev() {
                    if matches!(ast.stmt(b).kind, StmtKind::Switch { .. }) {
                        if lowered {
                            self.out.stmt[b as usize] |= SWITCH_CONTINUES;
                            through_switch = true;
                        }
                    } else {
                        break;
                    }
                }
                needs |= through_switch;
            }
            StmtKind::Return(v) => {
                if let Some(e) = v {
                    direct(self, e, &mut needs, &mut hoists);
                    needs |= self.checked.converted_returns.contains_key(&e);
                }
            }
            StmtKind::While { cond, body } => {
                let c = self.cond(cond);
                if c.1 || matches!(cond, Cond::Decl { .. }) {
                    flags |= LOWER_LOOP;
                }
                needs |= c.0 || flags != 0;
                self.breakables.push((s, false));
                needs |= self.stmt(body);
                self.breakables.pop();
            }
            StmtKind::DoWhile { body, cond } => {
                self.breakables.push((s, false));
                needs |= self.stmt(body);
                self.breakables.pop();
                needs |= self.expr(cond);
                if self.has(cond, HAS_HOIST) || continues(ast, body) {
                    flags |= LOWER_DO;
                    needs = true;
                }
            }
            StmtKind::For { init, cond, step, body } => {
                if let Some(i) = init {
                    needs |= self.stmt(i);
                }
                if let Some(c) = cond {
                    let c2 = self.cond(c);
                    if c2.1 || matches!(c, Cond::Decl { .. }) {
                        flags |= LOWER_LOOP;
                    }
                    needs |= c2.0;
                }
                if let Some(e) = step {
                    needs |= self.expr(e);
                    if self.has(e, HAS_HOIST) {
                        flags |= LOWER_STEP | LOWER_LOOP;
                    }
                }
                needs |= flags != 0;
                self.breakables.push((s, false));
                needs |= self.stmt(body);
                self.breakables.pop();
            }
        }
        if hoists {
            flags |= STMT_HOISTS;
            needs = true;
        }
        if needs {
            flags |= NEEDS;
        }
        self.out.stmt[s as usize] |= flags;
        needs
    }

    /// (needs printing, hoists) for a loop condition.
    fn cond(&mut self, c: Cond) -> (bool, bool) {
        match c {
            Cond::Expr(e) => (self.expr(e), self.has(e, HAS_HOIST)),
            Cond::Decl { init, .. } => {
                self.expr(init);
                (true, self.has(init, HAS_HOIST))
            }
        }
    }

    /// A `switch` naga writes as GLSL means it: every segment but the last ends in a jump,
    /// `default` (if any) is last, no declaration at its top level, no `continue` inside.
    fn switch_needs_lowering(&self, body: crate::ast::List) -> bool {
        let ast = self.ast;
        let list = ast.list(body);
        let mut segment_len = 0usize;
        let mut last_stmt: Option<StmtId> = None;
        let mut default_seen = false;
        for (k, &c) in list.iter().enumerate() {
            match ast.stmt(c).kind {
                StmtKind::Case(_) | StmtKind::Default => {
                    if default_seen {
                        return true;
                    }
                    // naga takes a case that ends in anything but `break` (a `return`, a
                    // `discard`) for one falling through, which its WGSL writer refuses.
                    if segment_len > 0 && !last_stmt.is_some_and(|l| matches!(ast.stmt(l).kind, StmtKind::Break)) {
                        return true; // falls through into this label
                    }
                    if matches!(ast.stmt(c).kind, StmtKind::Default) {
                        default_seen = true;
                        // `default` must also be the last label.
                        if list[k + 1..].iter().any(|&x| matches!(ast.stmt(x).kind, StmtKind::Case(_))) {
                            return true;
                        }
                    }
                    segment_len = 0;
                    last_stmt = None;
                }
                StmtKind::Decl(_) => return true,
                _ => {
                    if continues(ast, c) {
                        return true;
                    }
                    segment_len += 1;
                    last_stmt = Some(c);
                }
            }
        }
        // The last case, too.
        last_stmt.is_some_and(|l| matches!(ast.stmt(l).kind, StmtKind::Return(_) | StmtKind::Discard))
    }

    /// Marks expression `e` and its children; returns whether it needs printing node by node.
    fn expr(&mut self, e: ExprId) -> bool {
        let ast = self.ast;
        let ex = *ast.expr(e);
        let mut needs = false;
        let mut effects = false;
        let mut has_hoist = false;
        // Children in evaluation order.
        let mut children: smallvec::SmallVec<[ExprId; 4]> = smallvec::SmallVec::new();
        // A constant GL folds to an infinity or a NaN: written as its bits.
        needs |= !self.checked.nonfinite.is_empty() && self.checked.nonfinite.contains_key(&e);
        needs |= !self.checked.offsets.is_empty() && self.checked.offsets.contains_key(&e);
        needs |= !self.checked.gathers.is_empty() && self.checked.gathers.contains_key(&e);
        match ex.kind {
            ExprKind::Ident(_) => {
                if let Ref::Builtin = self.checked.reference(e) {
                    let name = self.src.toks[ident_tok(ast, e) as usize].text;
                    needs |= crate::analyze::builtins::constant(name).is_some() || name == "gl_DepthRange";
                }
            }
            ExprKind::Int { .. } | ExprKind::Float { .. } | ExprKind::Bool(_) => {}
            ExprKind::Unary(op, x) => {
                children.push(x);
                effects |= op.is_step();
                needs |= op == UnOp::Neg && self.ty(e).is_some_and(|t| t.scalar() == Some(Scalar::Uint));
            }
            ExprKind::Binary(op, l, r) => {
                children.push(l);
                children.push(r);
                needs |= self.binary_needs(op, l, r);
                if zero_divisor(self.src, op, r) {
                    needs = true;
                    let ty = self.ty(r).cloned().unwrap_or(GlType::INT);
                    self.helper(Helper { builtin: "opaque", ty, ty2: None });
                }
                if matches!(op, BinOp::Eq | BinOp::Ne)
                    && let Some(t @ (GlType::Struct(_) | GlType::Array(..))) = self.ty(l)
                {
                    let t = t.clone();
                    self.equality_helper(&t);
                }
            }
            ExprKind::Assign { op, lhs, rhs } => {
                children.push(lhs);
                children.push(rhs);
                effects = true;
                needs |= column_swizzle(ast, self.checked, lhs).is_some();
                if op == Some(BinOp::Mod) {
                    needs |= self.binary_needs(BinOp::Mod, lhs, rhs);
                }
            }
            ExprKind::Ternary(c, a, b) => {
                children.push(c);
                children.push(a);
                children.push(b);
            }
            ExprKind::Comma(a, b) => {
                children.push(a);
                children.push(b);
            }
            ExprKind::Call { callee, args } => {
                children.extend(ast.list(args).iter().copied());
                // A struct with members stored differently: those arguments converted.
                needs |= self.stored && stored_members(self.src, e).is_some();
                match (callee, self.checked.reference(e)) {
                    (Callee::Name(tok), Ref::BuiltinCall(sig)) => {
                        let name = self.src.toks[tok as usize].text;
                        let tys: smallvec::SmallVec<[Option<&GlType>; 4]> = ast.list(args).iter().map(|&a| self.checked.ty(a)).collect();
                        needs |= lookup_rewrite(name, &tys, self.src.stage).is_some();
                        if crate::analyze::builtins::integer_nearest(name, &tys).is_some() {
                            needs = true;
                            let ty = self.checked.ty(e).cloned().unwrap_or(GlType::Void);
                            self.helper(Helper { builtin: "nearest", ty, ty2: None });
                        }
                        if let Some(&n) = ast.list(args).first().and_then(|a| self.checked.sampler_picks.get(a)) {
                            needs = true;
                            let ty = self.checked.ty(e).cloned().unwrap_or(GlType::Void);
                            self.helper(Helper { builtin: "pick", ty, ty2: Some(GlType::Array(Box::new(GlType::INT), n)) });
                        }
                        for (k, wrap) in arg_wraps(name, &tys) {
                            needs = true;
                            let builtin = match wrap {
                                ArgWrap::Helper(builtin) => builtin,
                                ArgWrap::Rect => "rect",
                                ArgWrap::Widened { .. } => continue,
                            };
                            let ty = tys.get(k).copied().flatten().cloned().unwrap_or(GlType::Vector(Scalar::Float, 2));
                            self.helper(Helper { builtin, ty, ty2: None });
                        }
                        if rewritten_builtin(name, &tys) {
                            needs = true;
                            let double_test =
                                matches!(name, "isnan" | "isinf") && tys.first().copied().flatten().and_then(GlType::scalar) == Some(Scalar::Double);
                            if helper_builtin(name) || double_test {
                                let ty = tys.first().copied().flatten().cloned().unwrap_or(GlType::Void);
                                let ty2 = if name == "outerProduct" { tys.get(1).copied().flatten().cloned() } else { None };
                                // `interpolateAtSample` moves to the sample by `interpolateAtOffset`.
                                if name == "interpolateAtSample" {
                                    self.helper(Helper { builtin: "interpolateAtOffset", ty: ty.clone(), ty2: None });
                                }
                                // The vector forms call the scalar one per component.
                                if let (true, GlType::Vector(sc, _)) = (matches!(name, "frexp" | "umulExtended" | "imulExtended") || double_test, &ty) {
                                    self.helper(Helper { builtin: static_name(name), ty: GlType::Scalar(*sc), ty2: None });
                                }
                                self.helper(Helper { builtin: static_name(name), ty, ty2 });
                            }
                        }
                        effects |= sig.outs != 0;
                        needs |= !builtin_uint_conversions(self.src, sig, ast.list(args)).is_empty();
                    }
                    (Callee::Name(tok), Ref::UserCall(item)) => {
                        effects = true;
                        // A subroutine uniform's call is written as a call of the chosen function.
                        needs |=
                            matches!(self.src.parsed.items.get(item as usize), Some(Item::Function { name, .. }) if name != self.src.toks[tok as usize].text);
                        needs |= !overload_conversions(self.src, item, ast.list(args)).is_empty();
                        needs |= overload_rename(self.src, item as usize).is_some();
                    }
                    (Callee::Type(t), _) => {
                        // `float[](...)` gets its size; `vec4(b)` from one bool converts it first.
                        let spec = ast.types[t as usize];
                        needs |= ast.dims(spec.dims).iter().any(Option::is_none);
                        let args_l = ast.list(args);
                        if args_l.len() == 1
                            && let (Some(GlType::Vector(s, _)), Some(GlType::Scalar(a))) = (self.ty(e), self.ty(args_l[0]))
                            && s != a
                        {
                            needs = true;
                        }
                        needs |= narrowing_conversion(self.ty(e), args_l.first().and_then(|&a| self.ty(a)), args_l.len()).is_some();
                        needs |= args_l.len() == 1
                            && matches!(self.ty(e), Some(GlType::Matrix { .. }))
                            && matches!(self.ty(args_l[0]), Some(GlType::Scalar(Scalar::Bool)));
                        // A matrix from vectors that are not its columns (`mat2(vec4)`): naga
                        // builds one from columns or from scalars only (written as scalars).
                        let tys: smallvec::SmallVec<[Option<&GlType>; 4]> = args_l.iter().map(|&a| self.ty(a)).collect();
                        if let Some(GlType::Matrix { rows, .. }) = self.ty(e) {
                            needs |= matrix_from_pieces(&tys, *rows);
                        }
                        needs |= components_left_over(self.ty(e), &tys);
                        // A vector from a matrix, or from pieces of another scalar kind: naga
                        // composes neither (each piece is converted, a matrix taken apart).
                        if let Some(GlType::Vector(s, _)) = self.ty(e) {
                            needs |= args_l.len() > 1 && args_l.iter().any(|&a| matches!(self.ty(a), Some(GlType::Vector(k, _)) if k != s));
                            needs |= args_l.iter().any(|&a| matches!(self.ty(a), Some(GlType::Matrix { .. })));
                        }
                    }
                    _ => {}
                }
            }
            ExprKind::Index(b, i) => {
                children.push(b);
                children.push(i);
                needs |= self.stored && stored_value(self.src, e).is_some();
                // `v.zyx[i]`: naga writes through no indexed swizzle (and reads are the same).
                needs |= matches!(self.checked.reference(b), Ref::Swizzle(..));
                // `b[1]` of an array of uniform blocks: the block of that element.
                needs |= !self.checked.block_elements.is_empty() && self.checked.block_elements.contains_key(&e);
            }
            ExprKind::Field { base, .. } => {
                children.push(base);
                // `b[i].m` on an array of uniform blocks: through the element's pick function.
                needs |= !self.checked.block_picks.is_empty() && self.checked.block_picks.contains_key(&e);
                // A struct member stored differently (`Stored`): converted at each use.
                needs |= self.stored && (stored_value(self.src, e).is_some() || stored_array(self.src, e).is_some());
                // One component of a matrix column (`m[1].y`): naga writes through none (it
                // reads them, and swizzles of several components are written by statements).
                needs |= column_swizzle(ast, self.checked, e).is_some_and(|c| c.2 == 1);
                if let ExprKind::Ident(tok) = ast.expr(base).kind
                    && self.src.toks[tok as usize].text == "gl_DepthRange"
                {
                    needs = true;
                }
            }
            ExprKind::Length(b) => {
                children.push(b);
                needs = true;
            }
        }
        for &c in &children {
            needs |= self.expr(c);
            effects |= self.has(c, EFFECTS);
            has_hoist |= self.has(c, HAS_HOIST);
        }
        needs |= self.site(e);
        // Hoisting.
        let mut hoist = false;
        match ex.kind {
            ExprKind::Binary(BinOp::And | BinOp::Or, _, r) => hoist = self.has(r, EFFECTS),
            // naga selects no arrays: an array `?:` is an `if` too.
            ExprKind::Ternary(_, a, b) => hoist = self.has(a, EFFECTS) || self.has(b, EFFECTS) || matches!(self.ty(e), Some(GlType::Void | GlType::Array(..))),
            ExprKind::Call { args, .. } => {
                let user = matches!(self.checked.reference(e), Ref::UserCall(_));
                for (k, &a) in ast.list(args).iter().enumerate() {
                    if self.writes_arg(e, k) && !self.whole_variable(a) {
                        hoist = true;
                        self.hoist_indices(a);
                        has_hoist = true;
                    } else if user && self.spaced_member(a) {
                        self.set(a, HOIST | HAS_HOIST | NEEDS);
                        has_hoist = true;
                    }
                }
            }
            // The equality helper is a call too.
            ExprKind::Binary(BinOp::Eq | BinOp::Ne, l, r) => {
                for x in [l, r] {
                    if self.spaced_member(x) {
                        self.set(x, HOIST | HAS_HOIST | NEEDS);
                        has_hoist = true;
                    }
                }
            }
            _ => {}
        }
        // A side effect evaluated before something hoisted is hoisted with it (GLSL's order).
        if has_hoist && !matches!(ex.kind, ExprKind::Binary(BinOp::And | BinOp::Or, ..) | ExprKind::Ternary(..) | ExprKind::Comma(..)) {
            let last_hoist = children.iter().rposition(|&c| self.has(c, HAS_HOIST));
            if let Some(k) = last_hoist {
                for &c in &children[..k] {
                    if self.has(c, EFFECTS) && !self.has(c, HAS_HOIST) && !matches!(ex.kind, ExprKind::Assign { .. }) {
                        self.set(c, HOIST | HAS_HOIST | NEEDS);
                    }
                }
            }
        }
        let mut flags = 0;
        if hoist {
            flags |= HOIST | HAS_HOIST;
            needs = true;
        }
        if has_hoist {
            flags |= HAS_HOIST;
            needs = true;
        }
        if effects {
            flags |= EFFECTS;
        }
        if needs {
            flags |= NEEDS;
        }
        self.set(e, flags);
        needs
    }

    fn helper(&mut self, h: Helper) {
        if !self.out.helpers.contains(&h) {
            self.out.helpers.push(h);
        }
    }

    /// `==` on a struct or array type, after the `==` of the types inside it.
    fn equality_helper(&mut self, ty: &GlType) {
        match ty {
            GlType::Struct(name) if let Some(members) = block_members(self.src, name) => {
                // Blocks are compared member by member where they are (`print.rs`): naga's
                // text has no type for an element of an array of blocks.
                for m in members {
                    self.equality_helper(&m.ty);
                }
                return;
            }
            GlType::Struct(name) => {
                let def = self.checked.local_structs.get(name.as_str()).or_else(|| self.src.parsed.structs.get(name.as_str()));
                let members: Vec<GlType> = def.map(|d| d.members.iter().map(|m| m.ty.clone()).collect()).unwrap_or_default();
                for m in &members {
                    self.equality_helper(m);
                }
            }
            GlType::Array(e, _) => self.equality_helper(e),
            _ => return,
        }
        self.helper(Helper { builtin: "==", ty: ty.clone(), ty2: None });
    }

    /// The directions of a call's parameters (`In` for constructors).
    /// Whether the call `e` writes through its `k`-th argument (`out` or `inout`).
    fn writes_arg(&self, e: ExprId, k: usize) -> bool {
        match self.checked.reference(e) {
            Ref::UserCall(item) => self.checked.param_dirs.get(&item).and_then(|d| d.get(k)).is_some_and(|d| matches!(d, Dir::Out | Dir::InOut)),
            Ref::BuiltinCall(sig) => k < sig.params.len() && sig.outs & (1 << k) != 0,
            _ => false,
        }
    }

    /// A whole local, parameter or global: an `out` argument naga passes as it is.
    /// Whether `e` is a value of `spaced`: a spaced struct member, or a uniform holding a
    /// struct with one, or a part of such a uniform holding one. naga's GLSL front end matches
    /// it to no parameter of its GL type, so it is passed as a copy (a hoisted temporary, whose
    /// type is the parameter's).
    fn spaced_member(&self, e: ExprId) -> bool {
        let spaced = &self.spaced;
        if spaced.members.is_empty() {
            return false;
        }
        let ast = self.ast;
        if let ExprKind::Field { base, .. } = ast.expr(e).kind
            && let (Ref::Member(k), Some(GlType::Struct(name))) = (self.checked.reference(e), self.checked.ty(base))
            && spaced.members.iter().any(|(n, i)| n == name && *i == k)
        {
            return true;
        }
        let holds = |ty: &GlType| matches!(ty.base(), GlType::Struct(n) if spaced.structs.contains(n));
        if spaced.uniforms.is_empty() || !self.checked.ty(e).is_some_and(holds) {
            return false;
        }
        let mut root = e;
        while let ExprKind::Index(b, _) | ExprKind::Field { base: b, .. } = ast.expr(root).kind {
            root = b;
        }
        let ExprKind::Ident(tok) = ast.expr(root).kind else { return false };
        self.checked.reference(root) == Ref::Global && spaced.uniforms.iter().any(|u| u == self.src.toks[tok as usize].text)
    }

    fn whole_variable(&self, e: ExprId) -> bool {
        matches!(self.ast.expr(e).kind, ExprKind::Ident(_)) && matches!(self.checked.reference(e), Ref::Local(_) | Ref::Param(_) | Ref::Global)
    }

    /// The indices in an l-value that are not constants: evaluated once, into temporaries,
    /// before the call that writes through it.
    /// Returns whether one was hoisted (the path to it is marked as holding one).
    fn hoist_indices(&mut self, e: ExprId) -> bool {
        let hoisted = match self.ast.expr(e).kind {
            ExprKind::Index(b, i) => {
                let own = !matches!(self.ast.expr(i).kind, ExprKind::Int { .. });
                if own {
                    self.set(i, HOIST | HAS_HOIST | NEEDS);
                }
                self.hoist_indices(b) || own
            }
            ExprKind::Field { base, .. } => self.hoist_indices(base),
            _ => false,
        };
        if hoisted {
            self.set(e, HAS_HOIST | NEEDS);
        }
        hoisted
    }

    fn binary_needs(&self, op: BinOp, l: ExprId, r: ExprId) -> bool {
        let (Some(lt), Some(rt)) = (self.ty(l), self.ty(r)) else { return false };
        match op {
            // naga has no `%` between a vector and a scalar.
            BinOp::Mod => matches!((lt, rt), (GlType::Vector(..), GlType::Scalar(_)) | (GlType::Scalar(_), GlType::Vector(..))),
            BinOp::Eq | BinOp::Ne => matches!(lt, GlType::Struct(_) | GlType::Array(..)),
            _ => false,
        }
    }

    /// Function items with bodies, each after the functions it calls.
    fn order_functions(&mut self) {
        let items = &self.src.parsed.items;
        // Sorted vectors rather than maps: a stage has few functions and calls. The sorts are
        // stable, so overloads stay in item order and a caller's calls in the checker's.
        let mut by_name: Vec<(&str, usize)> = Vec::new();
        for (k, item) in items.iter().enumerate() {
            if let Item::Function { name, block: Some(_), .. } = item {
                by_name.push((name.as_str(), k));
            }
        }
        by_name.sort_by_key(|b| b.0);
        // Calls by caller item, as callee names (a prototype's item stands for its definition).
        let mut calls: Vec<(usize, &str)> = Vec::with_capacity(self.checked.calls.len());
        for &(caller, callee) in &self.checked.calls {
            if let Some(Item::Function { name, .. }) = items.get(callee as usize) {
                calls.push((caller as usize, name.as_str()));
            }
        }
        calls.sort_by_key(|c| c.0);
        // Moved global initializers run in `main`: its callees include theirs.
        let mut seen = vec![false; items.len()];
        let mut order = Vec::new();
        for (k, item) in items.iter().enumerate() {
            if let Item::Function { block: Some(_), .. } = item {
                visit(k, &by_name, &calls, &mut seen, &mut order);
            }
        }
        self.out.fn_order = order;

        fn visit(k: usize, by_name: &[(&str, usize)], calls: &[(usize, &str)], seen: &mut [bool], order: &mut Vec<usize>) {
            if seen[k] {
                return; // done, or on the stack (recursion, which GLSL forbids)
            }
            seen[k] = true;
            let first = calls.partition_point(|c| c.0 < k);
            for &(_, n) in calls[first..].iter().take_while(|c| c.0 == k) {
                let from = by_name.partition_point(|b| b.0 < n);
                for &(_, callee) in by_name[from..].iter().take_while(|b| b.0 == n) {
                    visit(callee, by_name, calls, seen, order);
                }
            }
            order.push(k);
        }
    }
}

/// `m[i].yx`, a swizzle of a matrix column: the column (the `Index` expression), the
/// components and how many.
/// How a struct member that naga cannot hold as GL lays it out is stored in the text naga gets
/// (naga's GLSL frontend lays every struct out as std140: it refuses `matCx2` members, and gives
/// scalar and 2-vector array members a 16-byte stride no value of their type has).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Stored {
    /// `matCx2` as `matCx4` (std140's 16-byte columns).
    Matrix { cols: u8 },
    /// A scalar or 2-vector array element as a 4-vector (`float a[2]` as `vec4 a[2]`).
    Widened { scalar: Scalar, comps: u8 },
}

impl Stored {
    /// The type naga is given for one stored unit.
    pub fn stored_type(self) -> String {
        match self {
            Stored::Matrix { cols } => format!("mat{cols}x4"),
            Stored::Widened { scalar: Scalar::Int, .. } => "ivec4".into(),
            Stored::Widened { scalar: Scalar::Uint, .. } => "uvec4".into(),
            Stored::Widened { .. } => "vec4".into(),
        }
    }

    /// The GL type of one unit.
    pub fn gl_type(self) -> String {
        match self {
            Stored::Matrix { cols } => format!("mat{cols}x2"),
            Stored::Widened { scalar, comps: 1 } => GlType::Scalar(scalar).to_string(),
            Stored::Widened { scalar, comps } => GlType::Vector(scalar, comps).to_string(),
        }
    }

    /// What is written before and after a stored value to read the GL value.
    pub fn unpack(self) -> (String, &'static str) {
        match self {
            Stored::Matrix { cols } => (format!("mat{cols}x2 ("), ")"),
            Stored::Widened { comps: 1, .. } => ("(".into(), ") . x"),
            Stored::Widened { .. } => ("(".into(), ") . xy"),
        }
    }

    /// What is written before and after a GL value to store it (the padding 0).
    pub fn pack(self) -> (String, &'static str) {
        match self {
            Stored::Matrix { cols } => (format!("mat{cols}x4 ("), ")"),
            Stored::Widened { scalar, comps } => {
                let suffix = match (scalar, comps) {
                    (Scalar::Int, 1) => ", 0 , 0 , 0 )",
                    (Scalar::Int, _) => ", 0 , 0 )",
                    (Scalar::Uint, 1) => ", 0u , 0u , 0u )",
                    (Scalar::Uint, _) => ", 0u , 0u )",
                    (_, 1) => ", 0.0 , 0.0 , 0.0 )",
                    _ => ", 0.0 , 0.0 )",
                };
                (format!("{} (", self.stored_type()), suffix)
            }
        }
    }
}

/// How a struct member is stored: the unit, and the array length if it is an array of them.
pub(crate) type StoredMember = (Stored, Option<u32>);

/// How a struct member of GL type `ty` is stored (`None`: as written).
pub(crate) fn stored_member(ty: &GlType) -> Option<StoredMember> {
    let unit = |t: &GlType| match t {
        GlType::Matrix { cols, rows: 2, double: false } => Some(Stored::Matrix { cols: *cols }),
        _ => None,
    };
    match ty {
        GlType::Array(e, n) => match &**e {
            GlType::Scalar(s @ (Scalar::Float | Scalar::Int | Scalar::Uint)) => Some((Stored::Widened { scalar: *s, comps: 1 }, Some(*n))),
            GlType::Vector(s @ (Scalar::Float | Scalar::Int | Scalar::Uint), 2) => Some((Stored::Widened { scalar: *s, comps: 2 }, Some(*n))),
            t => unit(t).map(|u| (u, Some(*n))),
        },
        t => unit(t).map(|u| (u, None)),
    }
}

/// The array members of the stage's structs that naga's GLSL front end spaces otherwise than
/// WGSL's layout, and so otherwise than every other array of their type: it lays a struct out
/// by std140 rules of its own (an array member aligned to 16 bytes, its stride rounded up to
/// that; no struct rounded up), which space `Inner { vec2 c; }`, `bool` and `double` elements
/// 16 bytes apart where an `Inner[2]` value has them 8 apart. naga's validator refuses to mix
/// the two types, and `ir::natural_layouts` gives them one layout; its front end's overloads
/// (naga matches call arguments before that) take no such member as an argument.
fn spaced_members(src: &StageSrc<'_>) -> Spaced {
    let (structs, locals) = (&src.parsed.structs, &src.checked.local_structs);
    let maybe = |d: &StructDef| {
        d.has_array
            && d.members.iter().any(|m| {
                matches!(&m.ty, GlType::Array(e, _) if matches!(**e, GlType::Struct(_) | GlType::Scalar(Scalar::Bool | Scalar::Double) | GlType::Vector(Scalar::Bool, _)))
            })
    };
    let mut spaced = Spaced::default();
    if !structs.values().chain(locals.values()).any(maybe) {
        return spaced;
    }
    let mut layouts: HashMap<Name, (u32, u32)> = HashMap::default();
    for d in structs.values().chain(locals.values()).filter(|d| maybe(d)) {
        for (k, m) in d.members.iter().enumerate() {
            if let (GlType::Array(e, _), None) = (&m.ty, stored_member(&m.ty)) {
                let (align, size) = naga_std140_layout(e, structs, locals, &mut layouts);
                if size.div_ceil(align.max(16)) * align.max(16) != size.div_ceil(align) * align {
                    spaced.members.push((d.name.clone(), k as u16));
                    if !spaced.structs.contains(&d.name) {
                        spaced.structs.push(d.name.clone());
                    }
                }
            }
        }
    }
    // The structs holding those, to a fixed point (a struct holds only structs declared before it).
    loop {
        let before = spaced.structs.len();
        for d in structs.values().chain(locals.values()) {
            if !spaced.structs.contains(&d.name) && d.members.iter().any(|m| matches!(m.ty.base(), GlType::Struct(n) if spaced.structs.contains(n))) {
                spaced.structs.push(d.name.clone());
            }
        }
        if spaced.structs.len() == before {
            break;
        }
    }
    let holds = |ty: &GlType| matches!(ty.base(), GlType::Struct(n) if spaced.structs.contains(n));
    let mut uniforms = Vec::new();
    for item in &src.parsed.items {
        match item {
            Item::Var { quals, decls, .. } if quals.storage() == Some(Storage::Uniform) => {
                uniforms.extend(decls.iter().filter(|d| holds(&d.ty)).map(|d| d.name.clone()));
            }
            Item::Block { quals, members, instance, .. } if quals.storage() == Some(Storage::Uniform) && members.iter().any(|m| holds(&m.ty)) => match instance
            {
                Some(i) => uniforms.push(i.name.clone()),
                None => uniforms.extend(members.iter().map(|m| m.name.clone())),
            },
            _ => {}
        }
    }
    spaced.uniforms = uniforms;
    spaced
}

/// Alignment and size of GL type `ty` as naga's GLSL front end lays out a struct member (see
/// `spaced_members`), members stored differently (`stored_member`) as stored; `layouts` keeps
/// each struct's, so that nested structs are walked once.
fn naga_std140_layout(ty: &GlType, structs: &Structs, locals: &Structs, layouts: &mut HashMap<Name, (u32, u32)>) -> (u32, u32) {
    let vector = |width: u32, n: u8| (width * if n == 3 { 4 } else { u32::from(n) }, width * u32::from(n));
    let width = |s: Scalar| match s {
        Scalar::Bool => 1,
        Scalar::Double => 8,
        _ => 4,
    };
    match stored_member(ty) {
        Some((Stored::Matrix { cols }, len)) => return (16, (16 * u32::from(cols)).saturating_mul(len.unwrap_or(1))),
        Some((Stored::Widened { .. }, len)) => return (16, 16u32.saturating_mul(len.unwrap_or(1))),
        None => {}
    }
    match ty {
        GlType::Scalar(s) => (width(*s), width(*s)),
        GlType::Vector(s, n) => vector(width(*s), *n),
        GlType::Matrix { cols, rows, double } => {
            let align = vector(if *double { 8 } else { 4 }, *rows).0.max(16);
            (align, align * u32::from(*cols))
        }
        GlType::Array(e, n) => {
            let (align, size) = naga_std140_layout(e, structs, locals, layouts);
            let align = align.max(16);
            (align, (size.div_ceil(align) * align).saturating_mul(*n))
        }
        GlType::Struct(name) => {
            if let Some(&l) = layouts.get(name) {
                return l;
            }
            let Some(def) = locals.get(name).or_else(|| structs.get(name)) else { return (4, 0) };
            let (mut at, mut align) = (0u32, 1u32);
            for m in &def.members {
                let (a, s) = naga_std140_layout(&m.ty, structs, locals, layouts);
                at = (at.div_ceil(a) * a).saturating_add(s);
                align = align.max(a);
            }
            let l = (align, at.div_ceil(align).saturating_mul(align));
            layouts.insert(name.clone(), l);
            l
        }
        _ => (4, 4),
    }
}

/// The member a field expression names, when it is stored differently (`stored_member`).
fn stored_field(src: &StageSrc<'_>, e: ExprId) -> Option<StoredMember> {
    let ExprKind::Field { base, .. } = src.parsed.ast.expr(e).kind else { return None };
    let Ref::Member(k) = src.checked.reference(e) else { return None };
    let Some(GlType::Struct(name)) = src.checked.ty(base) else { return None };
    stored_member(&src.parsed.structs.get(name)?.members.get(usize::from(k))?.ty)
}

/// `e` is one stored unit: a `matCx2` member, or an element of a stored array member.
pub(crate) fn stored_value(src: &StageSrc<'_>, e: ExprId) -> Option<Stored> {
    match src.parsed.ast.expr(e).kind {
        ExprKind::Field { .. } => match stored_field(src, e)? {
            (u, None) => Some(u),
            _ => None,
        },
        ExprKind::Index(b, _) => match stored_field(src, b)? {
            (u, Some(_)) => Some(u),
            _ => None,
        },
        _ => None,
    }
}

/// `e` is a whole stored array member: its unit and length.
pub(crate) fn stored_array(src: &StageSrc<'_>, e: ExprId) -> Option<(Stored, u32)> {
    match stored_field(src, e)? {
        (u, Some(n)) => Some((u, n)),
        _ => None,
    }
}

/// A constructor of a struct that has stored members: how each argument is converted.
pub(crate) fn stored_members(src: &StageSrc<'_>, e: ExprId) -> Option<Vec<Option<StoredMember>>> {
    let Some(GlType::Struct(name)) = src.checked.ty(e) else { return None };
    if src.checked.reference(e) != Ref::Construct {
        return None;
    }
    let def = src.parsed.structs.get(name)?;
    let members: Vec<Option<StoredMember>> = def.members.iter().map(|m| stored_member(&m.ty)).collect();
    members.iter().any(Option::is_some).then_some(members)
}

pub(crate) fn column_swizzle(ast: &Ast, checked: &Checked<'_>, e: ExprId) -> Option<(ExprId, [u8; 4], u8)> {
    let ExprKind::Field { base, .. } = ast.expr(e).kind else { return None };
    let Ref::Swizzle(comps, n) = checked.reference(e) else { return None };
    let ExprKind::Index(m, _) = ast.expr(base).kind else { return None };
    matches!(checked.ty(m), Some(GlType::Matrix { .. })).then_some((base, comps, n))
}

/// The identifier token of an `Ident` expression.
fn ident_tok(ast: &Ast, e: ExprId) -> u32 {
    match ast.expr(e).kind {
        ExprKind::Ident(t) => t,
        _ => 0,
    }
}

/// Whether `s` contains a `continue` of the loop around it (not one of a loop inside it).
fn continues(ast: &Ast, s: StmtId) -> bool {
    match ast.stmt(s).kind {
        StmtKind::Continue => true,
        StmtKind::Block(list) => ast.list(list).iter().any(|&c| continues(ast, c)),
        StmtKind::If { then, els, .. } => continues(ast, then) || els.is_some_and(|e| continues(ast, e)),
        StmtKind::Switch { body, .. } => ast.list(body).iter().any(|&c| continues(ast, c)),
        _ => false,
    }
}

/// The built-in names the planner stores, with a static lifetime.
fn static_name(name: &str) -> &'static str {
    const NAMES: [&str; 16] = [
        "modf",
        "isnan",
        "isinf",
        "frexp",
        "matrixCompMult",
        "outerProduct",
        "normalize",
        "reflect",
        "refract",
        "faceforward",
        "uaddCarry",
        "usubBorrow",
        "umulExtended",
        "imulExtended",
        "interpolateAtSample",
        "interpolateAtOffset",
    ];
    NAMES.iter().find(|n| **n == name).copied().unwrap_or("")
}

/// The members of interface block `name` (a block's values have the block's name as their
/// struct type), or `None` when `name` is no block of the stage.
pub(crate) fn block_members<'s>(src: &'s StageSrc<'_>, name: &str) -> Option<&'s [crate::parse::MemberDecl]> {
    src.parsed.items.iter().find_map(|i| match i {
        crate::parse::Item::Block { name: n, members, .. } if n == name => Some(members.as_slice()),
        _ => None,
    })
}

/// The arguments of a call of the overloaded user function at `item` that GLSL converts
/// implicitly (`f(i)` calling `f(float)` beside `f(uint)`), with the parameter's type: naga
/// resolves overloads with GLSL 4.50's conversions, which can find another function or none,
/// so these are written converted (`f(float(i))`). Empty for a function of one overload.
/// A user function written under a name of its own: its parameters are another overload's to
/// naga, which binds `sampler2D` and `sampler2DRect` (or `sampler1DArray` and `sampler2DArray`)
/// each as a `texture2D` and a `sampler`, and would take the two for one function defined
/// twice. The overload whose signature comes first keeps its name; the others are
/// `glsl_run_<name>_<parameter types>`.
pub(crate) fn overload_rename(src: &StageSrc<'_>, item: usize) -> Option<String> {
    let items = &src.parsed.items;
    let Some(Item::Function { name, params, .. }) = items.get(item) else { return None };
    if !params.iter().any(|p| p.ty.is_sampler()) {
        return None;
    }
    let naga_key = |ps: &[crate::parse::Param]| -> Vec<String> {
        ps.iter()
            .map(|p| match &p.ty {
                GlType::Sampler(st) => format!("{} {}", st.texture_keyword(), st.sampler_keyword()),
                t => t.to_string(),
            })
            .collect()
    };
    let mine = naga_key(params);
    let first = items.iter().find_map(|i| match i {
        Item::Function { name: n, params: ps, .. } if n == name && naga_key(ps) == mine => Some(ps),
        _ => None,
    })?;
    if first.iter().map(|p| &p.ty).eq(params.iter().map(|p| &p.ty)) {
        return None;
    }
    let types: Vec<String> = params.iter().map(|p| p.ty.to_string().replace(|c: char| !c.is_ascii_alphanumeric(), "_")).collect();
    Some(format!("glsl_run_{name}_{}", types.join("_")))
}

/// The arguments of a built-in call converted from `int` to `uint` (GLSL 4.00, or
/// GL_ARB_gpu_shader5): written as conversions, since naga's overload resolution finds
/// `max(uvec2, ivec2)` ambiguous where GLSL's picks `max(uvec2, uvec2)`.
pub(crate) fn builtin_uint_conversions(src: &StageSrc<'_>, sig: &crate::analyze::builtins::Sig, args: &[ExprId]) -> Vec<(usize, GlType)> {
    args.iter()
        .zip(&sig.params)
        .enumerate()
        .filter(|(k, _)| sig.outs & (1 << k) == 0)
        .filter_map(|(k, (&a, p))| {
            let given = src.checked.ty(a)?;
            (given.scalar() == Some(Scalar::Int) && p.scalar() == Some(Scalar::Uint) && !p.is_sampler()).then(|| (k, p.clone()))
        })
        .collect()
}

pub(crate) fn overload_conversions(src: &StageSrc<'_>, item: u32, args: &[ExprId]) -> Vec<(usize, GlType)> {
    let items = &src.parsed.items;
    let Some(Item::Function { name, params, .. }) = items.get(item as usize) else { return Vec::new() };
    let overloads = items.iter().filter(|i| matches!(i, Item::Function { name: n, block: Some(_), .. } if n == name)).count();
    if overloads < 2 {
        return Vec::new();
    }
    let basic = |t: &GlType| matches!(t, GlType::Scalar(_) | GlType::Vector(..) | GlType::Matrix { .. });
    args.iter()
        .zip(params)
        .enumerate()
        .filter_map(|(k, (&a, p))| {
            let given = src.checked.ty(a)?;
            let input = !src.toks[p.quals.clone()].iter().any(|t| matches!(t.text, "out" | "inout"));
            (input && given != &p.ty && basic(given) && basic(&p.ty)).then(|| (k, p.ty.clone()))
        })
        .collect()
}
