//! Writes function bodies (and the tokens of declarations) for naga, from the user's tokens
//! where nothing changes and from the checked AST where `lower.rs` marked a rewrite.
//!
//! The **token path** ([`Printer::range`]) copies the user's tokens, runs of them verbatim
//! (byte-mapped back to the user's file), with the rewrites a token can carry on its own:
//! samplers split into texture and sampler, reads of `bool` uniforms converted from their `u32`
//! storage, legacy texture calls renamed, octal literals in decimal, renamed names.
//!
//! The **AST path** ([`Printer::stmt`], [`Printer::expr`]) writes a marked statement node by
//! node: temporaries for hoisted expressions before their statement (`&&`/`||`/`?:` with
//! side effects as `if`s, `out` arguments through copies), lowered `switch`, `do`-`while` and
//! loop conditions, the built-ins naga lacks, and every child no rewrite touches through the
//! token path again. Every written token maps back to the user's token it stands for.

use crate::analyze::StageSrc;
use crate::analyze::check::{Dir, Ref};
use crate::ast::{Ast, BinOp, Callee, Cond, ExprId, ExprKind, List, StmtId, StmtKind, TypeBase, UnOp};
use crate::consteval;
use crate::conventions::sampler_binding_names;
use crate::diag::Diagnostic;
use crate::emit::Out;
use crate::legacy;
use crate::lex::Kind;
use crate::link::Plan;
use crate::lower::{
    self, ArgWrap, EFFECTS, HAS_HOIST, HOIST, Helper, LOWER_DO, LOWER_LOOP, LOWER_STEP, LOWER_SWITCH, Lowering, NEEDS, STMT_HOISTS, SWITCH_CONTINUES,
};
use crate::nonfinite::{self, SITE_BLOCK, SITE_WORDS};
use crate::parse::{self, Item, Storage};
use crate::pp::Tok;
use crate::source::Span;
use crate::types::{Dim, GlType, Name, SampleKind, SamplerType, Scalar};
use rustc_hash::FxHashMap as HashMap;
use std::ops::Range;

/// An octal integer literal (`017`): naga's lexer would read it as decimal.
fn is_octal(digits: &str) -> bool {
    digits.len() > 1 && digits.starts_with('0') && !digits.starts_with("0x") && !digits.starts_with("0X")
}

/// An open parenthesis in a function body.
#[derive(Clone, Copy)]
pub(crate) struct Frame<'a> {
    /// The user function this `(` calls, if any (its name's token text).
    callee: Option<&'a str>,
    /// Index of the argument being written.
    arg: usize,
    /// Written after the matching `)`.
    suffix: &'static str,
}

/// The open parentheses of a range being written, inline: a range nests a few calls at most.
type Frames<'a> = smallvec::SmallVec<[Frame<'a>; 6]>;

/// The value a swizzle of a matrix column is written with.
enum Stored {
    Expr(ExprId),
    Temp(String),
}

/// A loop or `switch` around the statement being written.
enum Breakable {
    Loop,
    /// A `switch`; lowered ones have the flag a `continue` inside them sets.
    Switch {
        continue_flag: Option<String>,
    },
}

pub(crate) struct Printer<'s, 'a, 'p, 'd> {
    pub src: &'s StageSrc<'a>,
    pub plan: &'p Plan,
    pub low: Lowering,
    pub out: Out,
    pub diags: &'d mut Vec<Diagnostic>,
    /// The sampler parameters of the function being written.
    sampler_params: HashMap<Name, SamplerType>,
    /// Arguments of texture lookups written for the texture glsl-run binds (`lower::arg_wraps`),
    /// with the lookup's sampler argument.
    wrapped_args: HashMap<ExprId, (ArgWrap, ExprId)>,
    /// While a lookup on a sampler array element chosen at run time is written for one element
    /// (`Checked::sampler_picks`): the `s[i]` expression and the element written for it.
    picked: Option<(ExprId, u32)>,
    /// Hoisted expressions and the temporaries holding them (`""` for a `void` one).
    hoisted: HashMap<ExprId, String>,
    /// `out` arguments written through a copy, and the copy.
    arg_temps: HashMap<ExprId, String>,
    temps: u32,
    breakables: Vec<Breakable>,
}

impl<'s, 'a, 'p, 'd> Printer<'s, 'a, 'p, 'd> {
    pub fn new(src: &'s StageSrc<'a>, plan: &'p Plan, diags: &'d mut Vec<Diagnostic>) -> Self {
        Printer {
            src,
            plan,
            low: lower::plan(src, plan.site_binding.map(|_| plan.site_base)),
            out: Out::with_capacity(src.toks.len() * 8 + 512),
            diags,
            sampler_params: HashMap::default(),
            wrapped_args: HashMap::default(),
            picked: None,
            hoisted: HashMap::default(),
            arg_temps: HashMap::default(),
            temps: 0,
            breakables: Vec::new(),
        }
    }

    fn ast(&self) -> &'s Ast {
        &self.src.parsed.ast
    }

    fn text(&self, tok: u32) -> &'a str {
        self.src.toks[tok as usize].text
    }

    fn ty(&self, e: ExprId) -> Option<&'s GlType> {
        self.src.checked.ty(e)
    }

    fn temp(&mut self, what: &str) -> String {
        self.temps += 1;
        format!("glsl_run_{what}{}", self.temps)
    }

    /// Writes a user identifier, renamed if naga reserves it.
    pub fn ident(&mut self, name: &str, span: Span) {
        if legacy::needs_rename(name, self.src.lang()) {
            self.out.t(&format!("{name}_"), span);
        } else {
            self.out.t(name, span);
        }
    }

    /// A type as naga reads it (struct names renamed as their declarations are).
    fn type_text(&self, ty: &GlType) -> String {
        match ty {
            GlType::Struct(n) if legacy::needs_rename(n, self.src.lang()) => format!("{n}_"),
            GlType::Array(e, n) => format!("{}[{n}]", self.type_text(e)),
            t => t.to_string(),
        }
    }

    // ---------------------------------------------------------------------------------------
    // Functions

    /// Helper functions for the built-ins naga lacks, before the user's functions.
    pub fn helpers(&mut self, span: Span) {
        for h in self.low.helpers.clone() {
            let text = self.helper_text(&h);
            self.out.ts(&text, span);
            self.out.nl();
        }
        if !self.src.checked.block_picks.is_empty() {
            self.block_pick_functions(span);
        }
        self.site_functions(span);
    }

    /// `Options::check_nonfinite`: the storage buffer the sites record into, the record
    /// itself, and one function per site (`nonfinite.rs`).
    fn site_functions(&mut self, span: Span) {
        let Some(binding) = self.plan.site_binding.filter(|_| !self.low.sites.is_empty()) else { return };
        let mut text = format!("layout ( std430 , set = 0 , binding = {binding} ) buffer {SITE_BLOCK} {{ uint {SITE_WORDS} [ ] ; }} ;\n");
        text.push_str(&nonfinite::bad_functions());
        text.push_str(&nonfinite::note_function(self.src.stage == crate::source::Stage::Fragment));
        for site in &self.low.sites {
            let ast = self.ast();
            let e = site.expr;
            let args: Vec<ExprId> = match ast.expr(e).kind {
                ExprKind::Binary(_, l, r) | ExprKind::Assign { lhs: l, rhs: r, .. } => vec![l, r],
                ExprKind::Call { args, .. } => ast.list(args).to_vec(),
                _ => continue,
            };
            let types: Option<Vec<&GlType>> = args.iter().map(|&a| self.ty(a)).collect();
            let result = match ast.expr(e).kind {
                ExprKind::Assign { lhs, .. } => self.ty(lhs),
                _ => self.ty(e),
            };
            let (Some(types), Some(result), Some(&id)) = (types, result, self.low.site_ids.get(&e)) else { continue };
            // A site GL folds to an infinity or a NaN returns that value (as its bits).
            let folded = self.src.checked.nonfinite.get(&e).and_then(value_text);
            text.push_str(&nonfinite::site_function(id, site.kind, &types, result, folded.as_deref()));
        }
        for line in text.lines() {
            self.out.ts(line, span);
            self.out.nl();
        }
    }

    /// A site of the NaN/infinity trace, as a call of its function: `a / b` as
    /// `glsl_run_site_N ( a , b )`, `a /= b` as `( a = glsl_run_site_N ( a , b ) )`.
    fn site_call(&mut self, e: ExprId, id: u32) {
        let ast = self.ast();
        let ex = *ast.expr(e);
        let span = ex.span;
        let name = format!("glsl_run_site_{id}");
        let args: Vec<ExprId> = match ex.kind {
            ExprKind::Binary(_, l, r) | ExprKind::Assign { lhs: l, rhs: r, .. } => vec![l, r],
            ExprKind::Call { args, .. } => ast.list(args).to_vec(),
            _ => Vec::new(),
        };
        if let ExprKind::Assign { lhs, .. } = ex.kind {
            self.out.t("(", span);
            self.expr(lhs);
            self.out.t("=", span);
        }
        self.out.t(&name, span);
        self.out.t("(", span);
        for (k, &a) in args.iter().enumerate() {
            if k > 0 {
                self.out.t(",", span);
            }
            self.expr_top(a);
        }
        self.out.t(")", span);
        if matches!(ex.kind, ExprKind::Assign { .. }) {
            self.out.t(")", span);
        }
    }

    fn helper_text(&self, h: &Helper) -> String {
        let t = self.type_text(&h.ty);
        let n = match &h.ty {
            GlType::Vector(_, n) => *n,
            _ => 1,
        };
        let comps = ["x", "y", "z", "w"];
        match h.builtin {
            "modf" => format!("{t} glsl_run_modf ( {t} x , out {t} i ) {{ i = trunc ( x ) ; return x - i ; }}"),
            "opaque" => format!("{t} glsl_run_opaque ( {t} x ) {{ return x ; }}"),
            "layer" if n == 4 => "vec4 glsl_run_layer ( vec4 p ) { return vec4 ( p . xy , floor ( p . z + 0.5 ) , p . w ) ; }".to_string(),
            "layer" => "vec3 glsl_run_layer ( vec3 p ) { return vec3 ( p . xy , floor ( p . z + 0.5 ) ) ; }".to_string(),
            "cube_layer" => "vec4 glsl_run_cube_layer ( vec4 p ) { return vec4 ( p . xyz , floor ( p . w + 0.5 ) ) ; }".to_string(),
            "1d_array" if n == 3 => "vec4 glsl_run_1d_array ( vec3 p ) { return vec4 ( p . x , 0.5 , floor ( p . y + 0.5 ) , p . z ) ; }".to_string(),
            "1d_array" => "vec3 glsl_run_1d_array ( vec2 p ) { return vec3 ( p . x , 0.5 , floor ( p . y + 0.5 ) ) ; }".to_string(),
            "1d_shadow" if n == 4 => "vec4 glsl_run_1d_shadow ( vec4 p ) { return vec4 ( p . x , 0.5 * p . w , p . z , p . w ) ; }".to_string(),
            "1d_shadow" => "vec3 glsl_run_1d_shadow ( vec3 p ) { return vec3 ( p . x , 0.5 , p . z ) ; }".to_string(),
            "1d_fetch" => "ivec3 glsl_run_1d_fetch ( ivec2 p ) { return ivec3 ( p . x , 0 , p . y ) ; }".to_string(),
            // The nearest of a gather's four texels, (u_min, v_max), (u_max, v_max), (u_max, v_min),
            // (u_min, v_min), by the fraction `f` of the coordinate in texels less a half.
            "nearest" => format!(
                "{t} glsl_run_nearest ( {t} r , {t} g , {t} b , {t} a , vec2 f ) {{ int k = f . y >= 0.5 ? ( f . x >= 0.5 ? 1 : 0 ) : ( f . x >= 0.5 ? 2 : 3 ) ; return {t} ( r [ k ] , g [ k ] , b [ k ] , a [ k ] ) ; }}"
            ),
            "pick" => {
                let count = match &h.ty2 {
                    Some(GlType::Array(_, count)) => *count,
                    _ => 1,
                };
                let params: Vec<String> = (0..count).map(|k| format!(", {t} v{k}")).collect();
                let mut body = "v0".to_string();
                for k in (1..count).rev() {
                    body = format!("i == {k} ? v{k} : ( {body} )");
                }
                format!("{t} glsl_run_pick ( int i {} ) {{ return {body} ; }}", params.join(" "))
            }
            "rect" => match n {
                3 => "vec3 glsl_run_rect ( vec3 p , vec2 size ) { return vec3 ( p . xy / size , p . z ) ; }".to_string(),
                4 => "vec4 glsl_run_rect ( vec4 p , vec2 size ) { return vec4 ( p . xy / size , p . zw ) ; }".to_string(),
                _ => "vec2 glsl_run_rect ( vec2 p , vec2 size ) { return p / size ; }".to_string(),
            },
            "frexp" => {
                let it = if n == 1 { "int".to_string() } else { format!("ivec{n}") };
                if n == 1 {
                    // Normal numbers from the bits; subnormals scaled into the normal range first.
                    "float glsl_run_frexp ( float x , out int e ) { uint b = floatBitsToUint ( x ) ; if ( ( b & 2147483647u ) == 0u || ( b & 2139095040u ) == 2139095040u ) { e = 0 ; return x ; } int bias = 0 ; if ( ( b & 2139095040u ) == 0u ) { x = x * 18446744073709551616.0 ; bias = 64 ; b = floatBitsToUint ( x ) ; } e = int ( ( b >> 23 ) & 255u ) - 126 - bias ; return uintBitsToFloat ( ( b & 2155872255u ) | 1056964608u ) ; }".to_string()
                } else {
                    // Components go through locals: WGSL takes no pointer to one.
                    let calls: String = (0..n as usize).map(|k| format!("int e{k} ; float r{k} = glsl_run_frexp ( x . {} , e{k} ) ; ", comps[k])).collect();
                    let es: Vec<String> = (0..n).map(|k| format!("e{k}")).collect();
                    let rs: Vec<String> = (0..n).map(|k| format!("r{k}")).collect();
                    format!("{t} glsl_run_frexp ( {t} x , out {it} e ) {{ {calls}e = {it} ( {} ) ; return {t} ( {} ) ; }}", es.join(" , "), rs.join(" , "))
                }
            }
            "matrixCompMult" => {
                let cols = match h.ty {
                    GlType::Matrix { cols, .. } => cols,
                    _ => 1,
                };
                let parts: Vec<String> = (0..cols).map(|c| format!("a [ {c} ] * b [ {c} ]")).collect();
                format!("{t} glsl_run_matrixCompMult ( {t} a , {t} b ) {{ return {t} ( {} ) ; }}", parts.join(" , "))
            }
            "outerProduct" => {
                let r = h.ty2.as_ref().map_or(1, |t| match t {
                    GlType::Vector(_, n) => *n,
                    _ => 1,
                });
                let t2 = h.ty2.as_ref().map_or_else(|| "float".to_string(), |t| t.to_string());
                let m = GlType::Matrix { cols: r, rows: n, double: false };
                let parts: Vec<String> = (0..r as usize).map(|k| format!("c * r . {}", comps[k])).collect();
                format!("{m} glsl_run_outerProduct ( {t} c , {t2} r ) {{ return {m} ( {} ) ; }}", parts.join(" , "))
            }
            // On `float` and `double` (GLSL's genType includes them; naga's takes vectors only),
            // and `refract` on double vectors (naga has none).
            "normalize" => format!("{t} glsl_run_normalize ( {t} x ) {{ return x / abs ( x ) ; }}"),
            "reflect" => format!("{t} glsl_run_reflect ( {t} i , {t} n ) {{ return i - {t} ( 2.0 ) * n * i * n ; }}"),
            // The value `o` pixels from the centre: exact where the input is affine in window
            // coordinates (a flat input's derivatives are 0).
            "interpolateAtOffset" => {
                format!("{t} glsl_run_interpolateAtOffset ( {t} v , vec2 o ) {{ return v + dFdxFine ( v ) * o . x + dFdyFine ( v ) * o . y ; }}")
            }
            "interpolateAtSample" => format!(
                "{t} glsl_run_interpolateAtSample ( {t} v , int s ) {{ return glsl_run_interpolateAtOffset ( v , ( {} ) - vec2 ( 0.5 ) ) ; }}",
                crate::conventions::sample_position_text("s")
            ),
            "refract" => {
                let s = if h.ty.scalar() == Some(Scalar::Double) { "double" } else { "float" };
                let d = if n == 1 { "n * i" } else { "dot ( n , i )" };
                format!(
                    "{t} glsl_run_refract ( {t} i , {t} n , {s} eta ) {{ {s} d = {d} ; {s} k = {s} ( 1.0 ) - eta * eta * ( {s} ( 1.0 ) - d * d ) ; if ( k < {s} ( 0.0 ) ) {{ return {t} ( 0.0 ) ; }} return eta * i - ( eta * d + sqrt ( k ) ) * n ; }}"
                )
            }
            "faceforward" => format!("{t} glsl_run_faceforward ( {t} n , {t} i , {t} nref ) {{ return nref * i < {t} ( 0.0 ) ? n : - n ; }}"),
            // On doubles (naga has no 64-bit bit casts): by comparisons with the largest double,
            // which a NaN fails both ways.
            "isnan" | "isinf" => {
                let max = double_literal(f64::MAX);
                if n == 1 {
                    let test = if h.builtin == "isinf" { format!("abs ( x ) > {max}") } else { format!("! ( abs ( x ) <= {max} ) && ! ( abs ( x ) > {max} )") };
                    format!("bool glsl_run_{} ( double x ) {{ return {test} ; }}", h.builtin)
                } else {
                    let parts: Vec<String> = (0..n as usize).map(|k| format!("glsl_run_{} ( x . {} )", h.builtin, comps[k])).collect();
                    format!("bvec{n} glsl_run_{} ( {t} x ) {{ return bvec{n} ( {} ) ; }}", h.builtin, parts.join(" , "))
                }
            }
            "uaddCarry" => {
                let c = if n == 1 { "uint ( s < x )".to_string() } else { format!("uvec{n} ( lessThan ( s , x ) )") };
                format!("{t} glsl_run_uaddCarry ( {t} x , {t} y , out {t} carry ) {{ {t} s = x + y ; carry = {c} ; return s ; }}")
            }
            "usubBorrow" => {
                let c = if n == 1 { "uint ( x < y )".to_string() } else { format!("uvec{n} ( lessThan ( x , y ) )") };
                format!("{t} glsl_run_usubBorrow ( {t} x , {t} y , out {t} borrow ) {{ borrow = {c} ; return x - y ; }}")
            }
            "umulExtended" | "imulExtended" => {
                let signed = h.builtin == "imulExtended";
                let name = h.builtin;
                if n == 1 {
                    let body = "uint ux = uint ( x ) ; uint uy = uint ( y ) ; uint a = ux & 65535u ; uint b = ux >> 16 ; uint c = uy & 65535u ; uint d = uy >> 16 ; \
                                uint ac = a * c ; uint ad = a * d ; uint bc = b * c ; uint bd = b * d ; \
                                uint mid = ( ac >> 16 ) + ( ad & 65535u ) + ( bc & 65535u ) ; \
                                uint hi = bd + ( ad >> 16 ) + ( bc >> 16 ) + ( mid >> 16 ) ;";
                    let fix = if signed { "if ( x < 0 ) { hi = hi - uy ; } if ( y < 0 ) { hi = hi - ux ; }" } else { "" };
                    format!("void glsl_run_{name} ( {t} x , {t} y , out {t} msb , out {t} lsb ) {{ {body} {fix} msb = {t} ( hi ) ; lsb = {t} ( ux * uy ) ; }}")
                } else {
                    let scalar = if signed { "int" } else { "uint" };
                    let calls: String = (0..n as usize)
                        .map(|k| format!("{scalar} h{k} , l{k} ; glsl_run_{name} ( x . {c} , y . {c} , h{k} , l{k} ) ; ", c = comps[k]))
                        .collect();
                    let hs: Vec<String> = (0..n).map(|k| format!("h{k}")).collect();
                    let ls: Vec<String> = (0..n).map(|k| format!("l{k}")).collect();
                    format!(
                        "void glsl_run_{name} ( {t} x , {t} y , out {t} msb , out {t} lsb ) {{ {calls}msb = {t} ( {} ) ; lsb = {t} ( {} ) ; }}",
                        hs.join(" , "),
                        ls.join(" , ")
                    )
                }
            }
            "==" => match &h.ty {
                GlType::Struct(sname) => {
                    let def = self.src.checked.local_structs.get(sname.as_str()).or_else(|| self.src.parsed.structs.get(sname.as_str()));
                    let members: Vec<(Name, GlType)> = def.map(|d| d.members.iter().map(|m| (m.name.clone(), m.ty.clone())).collect()).unwrap_or_default();
                    let parts: Vec<String> = members.iter().map(|(m, mt)| self.equal_part(&format!("a . {m}"), &format!("b . {m}"), mt)).collect();
                    format!("bool {} ( {t} a , {t} b ) {{ return {} ; }}", equal_name(&h.ty), all_of(&parts))
                }
                GlType::Array(e, len) => {
                    let (base, dims) = split_array(&h.ty);
                    let parts: Vec<String> = (0..*len).map(|k| self.equal_part(&format!("a [ {k} ]"), &format!("b [ {k} ]"), e)).collect();
                    let base = self.type_text(&base);
                    format!("bool {} ( {base} a {dims} , {base} b {dims} ) {{ return {} ; }}", equal_name(&h.ty), all_of(&parts))
                }
                _ => String::new(),
            },
            _ => String::new(),
        }
    }

    /// The text naga reads for a block value: its instance name, or the element `b[1]` of an
    /// array of blocks is.
    fn block_value_text(&self, e: ExprId) -> Option<String> {
        let ast = self.ast();
        match ast.expr(e).kind {
            ExprKind::Ident(t) => {
                let name = self.text(t);
                Some(if legacy::needs_rename(name, self.src.lang()) { format!("{name}_") } else { name.to_string() })
            }
            ExprKind::Index(..) => self.block_element_text(e),
            _ => None,
        }
    }

    /// The instance naga reads for `b[k]`, element `k` of an array of uniform blocks
    /// (`Checked::block_elements`); `None` for any other expression.
    fn block_element_text(&self, e: ExprId) -> Option<String> {
        let k = *self.src.checked.block_elements.get(&e)?;
        let ExprKind::Index(b, _) = self.ast().expr(e).kind else { return None };
        let ExprKind::Ident(t) = self.ast().expr(b).kind else { return None };
        let Some(GlType::Array(el, _)) = self.ty(b) else { return None };
        let GlType::Struct(block) = &**el else { return None };
        Some(crate::conventions::block_element_names(block, self.text(t), k).1)
    }

    /// `b[i].m` read from the element of an array of uniform blocks chosen at run time
    /// (`Checked::block_picks`): the function reading member `m` of element `i`.
    fn block_pick(&self, e: ExprId) -> Option<BlockPick> {
        if self.src.checked.block_picks.is_empty() {
            return None;
        }
        let len = *self.src.checked.block_picks.get(&e)?;
        let ast = self.ast();
        let ExprKind::Field { base, name } = ast.expr(e).kind else { return None };
        let ExprKind::Index(array, index) = ast.expr(base).kind else { return None };
        let ExprKind::Ident(t) = ast.expr(array).kind else { return None };
        let Some(GlType::Array(el, _)) = self.ty(array) else { return None };
        let GlType::Struct(block) = &**el else { return None };
        let (instance, member) = (self.text(t), self.text(name));
        Some(BlockPick {
            function: format!("glsl_run_pick_{instance}_{member}"),
            elements: (0..len).map(|k| crate::conventions::block_element_names(block, instance, k).1).collect(),
            member: member.to_string(),
            ty: self.ty(e).cloned().unwrap_or(GlType::FLOAT),
            index,
        })
    }

    /// The functions of `block_pick`, one per array and member read: `T glsl_run_pick_b_m (
    /// int k ) { if ( k == 1 ) return glsl_run_b_1 . m ; return glsl_run_b_0 . m ; }` (an index
    /// out of range reads element 0; GL leaves it undefined).
    fn block_pick_functions(&mut self, span: Span) {
        let mut picks: Vec<ExprId> = self.src.checked.block_picks.keys().copied().collect();
        picks.sort_unstable();
        let mut written: Vec<String> = Vec::new();
        for e in picks {
            let Some(pick) = self.block_pick(e) else { continue };
            if written.contains(&pick.function) {
                continue;
            }
            let (base, dims) = split_array(&pick.ty);
            let mut text = format!("{} {dims} {} ( int k ) {{", self.type_text(&base), pick.function);
            for (k, element) in pick.elements.iter().enumerate().skip(1).rev() {
                text.push_str(&format!(" if ( k == {k} ) return {element} . {} ;", pick.member));
            }
            text.push_str(&format!(" return {} . {} ; }}", pick.elements[0], pick.member));
            self.out.ts(&text, span);
            self.out.nl();
            written.push(pick.function);
        }
    }

    /// `a == b` for values of type `ty` inside a helper: structs through their helper, arrays
    /// element by element (naga matches no array argument taken from a struct member).
    fn equal_part(&self, a: &str, b: &str, ty: &GlType) -> String {
        match ty {
            GlType::Struct(_) => format!("{} ( {a} , {b} )", equal_name(ty)),
            GlType::Array(e, n) => {
                let parts: Vec<String> = (0..*n).map(|k| self.equal_part(&format!("{a} [ {k} ]"), &format!("{b} [ {k} ]"), e)).collect();
                format!("( {} )", all_of(&parts))
            }
            _ => format!("{a} == {b}"),
        }
    }

    /// The functions of the stage, each after the functions it calls; prototypes are not
    /// written (naga needs none then).
    pub fn functions(&mut self, wrapped_main: bool) {
        let items = &self.src.parsed.items;
        for k in self.low.fn_order.clone() {
            if let Item::Function { ret, name, name_span, params, body: Some(body), block, ret_ty, .. } = &items[k] {
                self.function(k, ret.clone(), name, *name_span, params, body.clone(), *block, ret_ty, wrapped_main);
            }
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn function(
        &mut self,
        item: usize,
        ret: Range<usize>,
        name: &str,
        name_span: Span,
        params: &[parse::Param],
        body: Range<usize>,
        block: Option<StmtId>,
        ret_ty: &GlType,
        wrapped_main: bool,
    ) {
        self.sampler_params.clear();
        self.range(ret);
        if name == "main" && wrapped_main {
            self.out.t("glsl_run_main", name_span);
        } else if let Some(renamed) = lower::overload_rename(self.src, item) {
            self.out.t(&renamed, name_span);
        } else {
            self.ident(name, name_span);
        }
        self.out.t("(", name_span);
        let mut sampler_params: HashMap<Name, SamplerType> = HashMap::default();
        for (k, p) in params.iter().enumerate() {
            if k > 0 {
                self.out.t(",", name_span);
            }
            if let GlType::Sampler(st) = &p.ty {
                let (pname, pspan) = p.name.clone().unwrap_or_else(|| (format!("glsl_run_unnamed{k}").into(), name_span));
                let (tex, smp) = sampler_binding_names(&pname);
                self.out.t(&st.texture_keyword(), pspan);
                self.out.t(&tex, pspan);
                self.out.t(",", pspan);
                self.out.t(st.sampler_keyword(), pspan);
                self.out.t(&smp, pspan);
                sampler_params.insert(pname, *st);
            } else {
                // `const` parameters: naga's grammar has no `const in`; the analysis checked
                // that nothing writes them.
                // Nor precision qualifiers (desktop GL ignores them).
                for q in p.quals.clone() {
                    let t = self.src.toks[q];
                    if !matches!(t.text, "const" | "highp" | "mediump" | "lowp") {
                        self.range(q..q + 1);
                    }
                }
                self.range(p.ty_range.clone());
                if let Some((n, s)) = &p.name {
                    self.ident(n, *s);
                }
                self.dims(p.arr.clone(), &p.ty, name_span);
            }
        }
        self.out.t(")", name_span);
        self.sampler_params = sampler_params;
        let is_main = name == "main";
        let moved = is_main && !self.low.moved_inits.is_empty();
        let add_return = self.low.add_return.contains(&item);
        match block {
            Some(b) if self.low.stmt_has(b, NEEDS) || moved || add_return => {
                let StmtKind::Block(list) = self.ast().stmt(b).kind else { return };
                let span = self.ast().stmt(b).span;
                self.out.t("{", span);
                if moved {
                    self.moved_initializers();
                }
                for &s in self.ast().list(list) {
                    self.stmt(s);
                }
                if add_return {
                    let z = self.zero(ret_ty);
                    self.out.ts(&format!("return {z} ;"), Span::new(span.end.saturating_sub(1), span.end));
                }
                self.out.t("}", Span::new(span.end.saturating_sub(1), span.end));
            }
            _ => self.range(body),
        }
        self.out.nl();
        self.sampler_params.clear();
    }

    /// Global initializers that are not constant, as assignments at the start of `main`.
    fn moved_initializers(&mut self) {
        let src = self.src;
        for item in &src.parsed.items {
            let Item::Var { quals, decls, .. } = item else { continue };
            if quals.storage() == Some(Storage::Uniform) {
                continue;
            }
            for d in decls {
                let Some(init) = d.init_expr.filter(|e| self.low.moved_inits.contains(e)) else { continue };
                self.pre(init);
                self.ident(&d.name, d.span);
                self.out.t("=", d.span);
                self.expr_top(init);
                self.out.t(";", d.span);
            }
        }
    }

    /// A global's initializer (from its tokens, or node by node when rewritten).
    pub fn initializer(&mut self, e: ExprId) {
        self.pre(e);
        self.expr_top(e);
    }

    /// The zero value of a type (what a function that falls off its end returns here).
    fn zero(&self, ty: &GlType) -> String {
        match ty {
            GlType::Scalar(Scalar::Bool) => "false".into(),
            GlType::Scalar(Scalar::Int) => "0".into(),
            GlType::Scalar(Scalar::Uint) => "0u".into(),
            GlType::Scalar(_) => "0.0".into(),
            GlType::Vector(s, _) => format!("{ty} ( {} )", self.zero(&GlType::Scalar(*s))),
            GlType::Matrix { .. } => format!("{ty} ( 0.0 )"),
            GlType::Struct(n) => {
                let def = self.src.checked.local_structs.get(n.as_str()).or_else(|| self.src.parsed.structs.get(n.as_str()));
                let parts: Vec<String> = def.map(|d| d.members.iter().map(|m| self.zero(&m.ty)).collect()).unwrap_or_default();
                format!("{} ( {} )", self.type_text(ty), parts.join(" , "))
            }
            GlType::Array(e, n) => {
                let z = self.zero(e);
                format!("{} ( {} )", self.type_text(ty), vec![z; *n as usize].join(" , "))
            }
            GlType::Void | GlType::Sampler(_) => String::new(),
        }
    }

    // ---------------------------------------------------------------------------------------
    // Statements

    /// Writes a statement: from its tokens, or node by node when something in it is rewritten.
    pub fn stmt(&mut self, s: StmtId) {
        let ast = self.ast();
        let st = *ast.stmt(s);
        if !self.low.stmt_has(s, NEEDS) {
            self.range(st.toks.0 as usize..st.toks.1 as usize);
            return;
        }
        let span = st.span;
        if self.src.checked.dead_branches.contains(&s) {
            self.out.ts("{ }", span);
            return;
        }
        let braced = self.low.stmt_has(s, STMT_HOISTS) && !matches!(st.kind, StmtKind::Decl(_));
        if braced {
            self.out.t("{", span);
        }
        match st.kind {
            StmtKind::Expr(e) => {
                self.pre(e);
                if let ExprKind::Assign { op, lhs, rhs } = ast.expr(e).kind
                    && !self.hoisted.contains_key(&e)
                    && lower::column_swizzle(ast, &self.src.checked, lhs).is_some_and(|c| c.2 > 1)
                {
                    self.column_store(lhs, op, Stored::Expr(rhs));
                } else if !self.hoisted.contains_key(&e) {
                    self.expr_top(e);
                    self.out.t(";", span);
                }
            }
            StmtKind::Decl(d) => self.decl(d),
            StmtKind::Block(list) => {
                self.out.t("{", span);
                for &c in ast.list(list) {
                    self.stmt(c);
                }
                self.out.t("}", end_of(span));
            }
            StmtKind::If { cond, then, els } => {
                self.pre(cond);
                self.out.t("if", span);
                self.out.t("(", span);
                self.expr_top(cond);
                self.out.t(")", span);
                self.sub(then);
                if let Some(e) = els {
                    self.out.t("else", span);
                    self.sub(e);
                }
            }
            StmtKind::Switch { selector, body } => {
                if self.low.stmt_has(s, LOWER_SWITCH) {
                    self.lowered_switch(s, selector, body);
                } else {
                    self.pre(selector);
                    let unsigned = self.switch_converts_to_uint(selector, body);
                    self.out.t("switch", span);
                    self.out.t("(", span);
                    if unsigned {
                        self.out.t("uint", span);
                        self.out.t("(", span);
                    }
                    self.expr_top(selector);
                    if unsigned {
                        self.out.t(")", span);
                    }
                    self.out.t(")", span);
                    self.out.t("{", span);
                    self.breakables.push(Breakable::Switch { continue_flag: None });
                    for &c in ast.list(body) {
                        match ast.stmt(c).kind {
                            StmtKind::Case(e) => {
                                let cs = ast.stmt(c).span;
                                self.out.t("case", cs);
                                self.case_label(e, unsigned);
                                self.out.t(":", cs);
                            }
                            StmtKind::Default => self.out.ts("default :", ast.stmt(c).span),
                            _ => self.stmt(c),
                        }
                    }
                    self.breakables.pop();
                    self.out.t("}", end_of(span));
                }
            }
            StmtKind::Case(_) | StmtKind::Default => {}
            StmtKind::While { cond, body } => {
                self.breakables.push(Breakable::Loop);
                if self.low.stmt_has(s, LOWER_LOOP) {
                    self.out.ts("while ( true ) {", span);
                    self.cond_test(s, cond, span);
                    self.stmt(body);
                    self.out.t("}", end_of(span));
                } else {
                    let Cond::Expr(c) = cond else { return };
                    self.out.t("while", span);
                    self.out.t("(", span);
                    self.expr_top(c);
                    self.out.t(")", span);
                    self.sub(body);
                }
                self.breakables.pop();
            }
            StmtKind::DoWhile { body, cond } => {
                self.breakables.push(Breakable::Loop);
                if self.low.stmt_has(s, LOWER_DO) {
                    // The condition at the top of every pass but the first: `continue` in the
                    // body then tests it, as GLSL says.
                    let first = self.temp("first");
                    self.out.ts(&format!("{{ bool {first} = true ; while ( true ) {{ if ( ! {first} ) {{"), span);
                    self.pre(cond);
                    self.out.ts("if ( ! (", span);
                    self.expr_top(cond);
                    self.out.ts(") ) break ; }", span);
                    self.out.ts(&format!("{first} = false ;"), span);
                    self.stmt(body);
                    self.out.ts("} }", end_of(span));
                } else {
                    self.out.t("do", span);
                    self.sub(body);
                    self.out.t("while", span);
                    self.out.t("(", span);
                    self.expr_top(cond);
                    self.out.ts(") ;", span);
                }
                self.breakables.pop();
            }
            StmtKind::For { init, cond, step, body } => self.for_loop(s, init, cond, step, body, span),
            StmtKind::Break => self.out.ts("break ;", span),
            StmtKind::Continue => self.continue_stmt(span),
            StmtKind::Discard => self.out.ts("discard ;", span),
            StmtKind::Return(v) => {
                if let Some(e) = v {
                    self.pre(e);
                }
                self.out.t("return", span);
                if let Some(e) = v {
                    match self.src.checked.converted_returns.get(&e) {
                        Some(ty) => {
                            self.out.t(&ty.to_string(), span);
                            self.out.t("(", span);
                            self.expr_top(e);
                            self.out.t(")", span);
                        }
                        None => self.expr_top(e),
                    }
                }
                self.out.t(";", span);
            }
            StmtKind::Empty => self.out.t(";", span),
        }
        if braced {
            self.out.t("}", end_of(span));
        }
    }

    /// The statement of an `if`, `else` or loop.
    fn sub(&mut self, s: StmtId) {
        self.stmt(s);
    }

    fn for_loop(&mut self, s: StmtId, init: Option<StmtId>, cond: Option<Cond>, step: Option<ExprId>, body: StmtId, span: Span) {
        self.breakables.push(Breakable::Loop);
        if !self.low.stmt_has(s, LOWER_LOOP) {
            self.out.t("for", span);
            self.out.t("(", span);
            match init {
                Some(i) => self.stmt(i),
                None => self.out.t(";", span),
            }
            if let Some(Cond::Expr(c)) = cond {
                self.expr_top(c);
            }
            self.out.t(";", span);
            if let Some(e) = step {
                self.expr_top(e);
            }
            self.out.t(")", span);
            self.sub(body);
            self.breakables.pop();
            return;
        }
        // `{ init; for (;;) { [step after the first pass]; test; body } }`.
        self.out.t("{", span);
        if let Some(i) = init {
            self.stmt(i);
        }
        let step_first = self.low.stmt_has(s, LOWER_STEP);
        let first = if step_first { Some(self.temp("first")) } else { None };
        if let Some(f) = &first {
            self.out.ts(&format!("bool {f} = true ;"), span);
        }
        self.out.ts("for ( ; ;", span);
        if !step_first && let Some(e) = step {
            self.expr_top(e);
        }
        self.out.ts(") {", span);
        if let (Some(f), Some(e)) = (&first, step) {
            self.out.ts(&format!("if ( ! {f} ) {{"), span);
            self.pre(e);
            if !self.hoisted.contains_key(&e) {
                self.expr_top(e);
                self.out.t(";", span);
            }
            self.out.ts(&format!("}} {f} = false ;"), span);
        }
        if let Some(c) = cond {
            self.cond_test(s, c, span);
        }
        self.stmt(body);
        self.out.ts("} }", end_of(span));
        self.breakables.pop();
    }

    /// A loop condition tested at the top of the body: `if (!(c)) break;`, after its hoisted
    /// parts; a declaration (`while (bool b = f())`) is declared there first.
    fn cond_test(&mut self, s: StmtId, cond: Cond, span: Span) {
        match cond {
            Cond::Expr(e) => {
                self.pre(e);
                self.out.ts("if ( ! (", span);
                self.expr_top(e);
                self.out.ts(") ) break ;", span);
            }
            Cond::Decl { name, init, span: dspan, .. } => {
                self.pre(init);
                let local = self.src.checked.cond_locals.get(&s).copied();
                let ty = local.and_then(|l| self.src.checked.locals.get(l as usize)).map(|l| l.ty.clone()).unwrap_or(GlType::Scalar(Scalar::Bool));
                let (base, dims) = split_array(&ty);
                self.out.t(&self.type_text(&base), dspan);
                let n = self.name_of(name);
                self.out.t(&n, self.src.toks[name as usize].span);
                if !dims.is_empty() {
                    self.out.ts(&dims, dspan);
                }
                self.out.t("=", dspan);
                self.expr_top(init);
                self.out.t(";", dspan);
                self.out.ts(&format!("if ( ! {n} ) break ;"), dspan);
            }
        }
    }

    /// `continue`: inside a lowered `switch`, its flag and a `break` out of the switch's loop.
    fn continue_stmt(&mut self, span: Span) {
        match self.breakables.last() {
            Some(Breakable::Switch { continue_flag: Some(f) }) => {
                let f = f.clone();
                self.out.ts(&format!("{{ {f} = true ; break ; }}"), span);
            }
            _ => self.out.ts("continue ;", span),
        }
    }

    /// A local declaration written node by node: sizes as numbers, hoisted initializers before
    /// it (one declaration per name then, so each sees the ones before).
    fn decl(&mut self, d: u32) {
        let ast = self.ast();
        let decl = &ast.decls[d as usize];
        let first = self.src.checked.decl_locals.get(d as usize).copied().unwrap_or(0);
        if (0..decl.vars.len() as u32).any(|k| self.src.checked.redeclared.contains_key(&(first + k))) {
            self.decl_with_redeclarations(d);
            return;
        }
        let inline_struct = matches!(decl.ty.base, TypeBase::Struct(_));
        let span = decl.span;
        // One declaration per name also when several are arrays: naga gives the dimensions
        // of one to the next (`vec4 a[5], b[5];` declares `b` as `vec4[5][5]`).
        let several_arrays = decl.vars.len() > 1 && decl.vars.iter().any(|v| !ast.dims(v.dims).is_empty());
        let separate = !inline_struct && (several_arrays || decl.vars.iter().any(|v| v.init.is_some_and(|i| self.low.expr_has(i, HAS_HOIST))));
        let mut started = false;
        for (k, v) in decl.vars.iter().enumerate() {
            if let Some(i) = v.init {
                self.pre(i);
            }
            if separate || !started {
                // A constant holding an infinity or a NaN is written as a variable: naga takes
                // no bit cast in a constant.
                let nonfinite = decl.vars.iter().any(|v| v.init.is_some_and(|i| self.src.checked.nonfinite.contains_key(&i)));
                if decl.is_const && !nonfinite {
                    self.out.t("const", span);
                }
                match decl.ty.base {
                    TypeBase::Struct(_) => self.range(decl.ty.toks.0 as usize..decl.ty.toks.1 as usize),
                    TypeBase::Keyword(t) | TypeBase::Named(t) => self.range(t as usize..t as usize + 1),
                }
                started = true;
            } else {
                self.out.t(",", v.span);
            }
            let local = self.src.checked.locals.get(first as usize + k);
            let n = self.name_of(v.name);
            self.out.t(&n, self.src.toks[v.name as usize].span);
            // Dimensions from the checked type (type and declarator dimensions together; the
            // inline struct keeps its own dimensions in its tokens).
            if let Some(l) = local {
                let ty_dims = if inline_struct { ast.dims(decl.ty.dims).len() } else { 0 };
                let dims = array_dims(&l.ty);
                let text: String = dims.iter().skip(ty_dims).map(|n| format!("[ {n} ]")).collect::<Vec<_>>().join(" ");
                if !text.is_empty() {
                    self.out.ts(&text, v.span);
                }
            }
            if let Some(i) = v.init {
                self.out.t("=", v.span);
                self.expr_top(i);
            }
            if separate {
                self.out.t(";", v.span);
            }
        }
        if !separate {
            self.out.t(";", span);
        }
    }

    /// The name a declaration's name token is written with.
    fn name_of(&self, tok: u32) -> String {
        if let Some(n) = self.low.tok_renames.get(&tok) {
            return n.to_string();
        }
        let t = self.text(tok);
        if legacy::needs_rename(t, self.src.lang()) { format!("{t}_") } else { t.to_string() }
    }

    /// A `switch` as GLSL runs it (fall-through, `default` anywhere, declarations and
    /// `continue` in its body): the segment to start at, then every segment from there on in
    /// one pass of a loop that `break` leaves.
    fn lowered_switch(&mut self, s: StmtId, selector: ExprId, body: List) {
        let ast = self.ast();
        let span = ast.stmt(s).span;
        let sel = self.temp("selector");
        let seg = self.temp("segment");
        let continue_flag = self.low.stmt_has(s, SWITCH_CONTINUES).then(|| self.temp("continue"));
        // Segments: the statements after each group of labels.
        let mut segments: Vec<Vec<StmtId>> = Vec::new();
        let mut labels: Vec<(Option<ExprId>, usize)> = Vec::new();
        let mut open = false;
        for &c in ast.list(body) {
            match ast.stmt(c).kind {
                StmtKind::Case(e) => {
                    if !open {
                        segments.push(Vec::new());
                        open = true;
                    }
                    labels.push((Some(e), segments.len() - 1));
                }
                StmtKind::Default => {
                    if !open {
                        segments.push(Vec::new());
                        open = true;
                    }
                    labels.push((None, segments.len() - 1));
                }
                _ => {
                    if segments.is_empty() {
                        segments.push(Vec::new()); // statements before any label never run
                    }
                    open = false;
                    if let Some(last) = segments.last_mut() {
                        last.push(c);
                    }
                }
            }
        }
        let none = segments.len();
        let default = labels.iter().find(|l| l.0.is_none()).map_or(none, |l| l.1);
        self.out.t("{", span);
        self.pre(selector);
        let unsigned = self.switch_converts_to_uint(selector, body);
        let sel_ty = if unsigned { "uint".to_string() } else { self.ty(selector).map_or_else(|| "int".to_string(), |t| t.to_string()) };
        self.out.ts(&format!("{sel_ty} {sel} ="), span);
        if unsigned {
            self.out.ts("uint (", span);
        }
        self.expr_top(selector);
        if unsigned {
            self.out.t(")", span);
        }
        self.out.t(";", span);
        self.out.ts(&format!("int {seg} = {default} ;"), span);
        let mut first_label = true;
        for (label, index) in &labels {
            let Some(e) = label else { continue };
            if !first_label {
                self.out.t("else", span);
            }
            first_label = false;
            self.out.ts(&format!("if ( {sel} =="), ast.expr(*e).span);
            self.case_label(*e, unsigned);
            self.out.ts(&format!(") {seg} = {index} ;"), ast.expr(*e).span);
        }
        // Declarations at the switch's top level are visible in every later segment: declared
        // before the loop, assigned where they were.
        for seg_stmts in &segments {
            for &c in seg_stmts {
                if let StmtKind::Decl(d) = ast.stmt(c).kind
                    && !ast.decls[d as usize].is_const
                {
                    self.declare_only(d);
                }
            }
        }
        if let Some(f) = &continue_flag {
            self.out.ts(&format!("bool {f} = false ;"), span);
        }
        self.out.ts("while ( true ) {", span);
        self.breakables.push(Breakable::Switch { continue_flag: continue_flag.clone() });
        for (k, seg_stmts) in segments.iter().enumerate() {
            self.out.ts(&format!("if ( {seg} <= {k} ) {{"), span);
            for &c in seg_stmts {
                match ast.stmt(c).kind {
                    StmtKind::Decl(d) if !ast.decls[d as usize].is_const => self.assign_only(d),
                    _ => self.stmt(c),
                }
            }
            self.out.t("}", span);
        }
        self.out.ts("break ; }", end_of(span));
        self.breakables.pop();
        if let Some(f) = &continue_flag {
            self.out.ts(&format!("if ( {f} )"), end_of(span));
            self.continue_stmt(end_of(span));
        }
        self.out.t("}", end_of(span));
    }

    /// A declaration that redeclares an implicitly sized local (`float a[] = float[](0, 1);`,
    /// GLSL 1.20 section 4.1.9): that name's initializer is an assignment to the local
    /// declared before (whose declaration has the size); other names are declared one by one.
    fn decl_with_redeclarations(&mut self, d: u32) {
        let ast = self.ast();
        let decl = &ast.decls[d as usize];
        let first = self.src.checked.decl_locals.get(d as usize).copied().unwrap_or(0);
        for (k, v) in decl.vars.iter().enumerate() {
            let id = first + k as u32;
            if let Some(i) = v.init {
                self.pre(i);
            }
            let n = self.name_of(v.name);
            if !self.src.checked.redeclared.contains_key(&id) {
                let Some(l) = self.src.checked.locals.get(id as usize) else { continue };
                let (base, dims) = split_array(&l.ty);
                self.out.t(&self.type_text(&base), v.span);
                self.out.t(&n, v.span);
                if !dims.is_empty() {
                    self.out.ts(&dims, v.span);
                }
            } else if v.init.is_some() {
                self.out.t(&n, v.span);
            }
            if let Some(i) = v.init {
                self.out.t("=", v.span);
                self.expr_top(i);
            }
            if v.init.is_some() || !self.src.checked.redeclared.contains_key(&id) {
                self.out.t(";", v.span);
            }
        }
    }

    /// `T name[N];` for each name of a declaration (its initializers written by `assign_only`).
    fn declare_only(&mut self, d: u32) {
        let ast = self.ast();
        let decl = &ast.decls[d as usize];
        let first = self.src.checked.decl_locals.get(d as usize).copied().unwrap_or(0);
        for (k, v) in decl.vars.iter().enumerate() {
            let Some(l) = self.src.checked.locals.get(first as usize + k) else { continue };
            let (base, dims) = split_array(&l.ty);
            self.out.t(&self.type_text(&base), v.span);
            let n = self.name_of(v.name);
            self.out.t(&n, v.span);
            if !dims.is_empty() {
                self.out.ts(&dims, v.span);
            }
            self.out.t(";", v.span);
        }
    }

    fn assign_only(&mut self, d: u32) {
        let ast = self.ast();
        let decl = &ast.decls[d as usize];
        for v in &decl.vars {
            let Some(i) = v.init else { continue };
            self.pre(i);
            let n = self.name_of(v.name);
            self.out.t(&n, v.span);
            self.out.t("=", v.span);
            self.expr_top(i);
            self.out.t(";", v.span);
        }
    }

    // ---------------------------------------------------------------------------------------
    // Hoisting

    /// Writes, before the statement, the temporaries of the hoisted expressions in `e`, in
    /// GLSL's order of evaluation.
    fn pre(&mut self, e: ExprId) {
        if !self.low.expr_has(e, HAS_HOIST) || self.hoisted.contains_key(&e) {
            return;
        }
        let ast = self.ast();
        let ex = *ast.expr(e);
        let span = ex.span;
        let hoist = self.low.expr_has(e, HOIST);
        match ex.kind {
            ExprKind::Binary(op @ (BinOp::And | BinOp::Or), l, r) if hoist => {
                self.pre(l);
                let t = self.temp("t");
                self.out.ts(&format!("bool {t} ="), span);
                self.expr_top(l);
                self.out.t(";", span);
                let test = if op == BinOp::And { format!("if ( {t} ) {{") } else { format!("if ( ! {t} ) {{") };
                self.out.ts(&test, span);
                self.pre(r);
                self.out.ts(&format!("{t} ="), span);
                self.expr_top(r);
                self.out.ts("; }", span);
                self.hoisted.insert(e, t);
            }
            ExprKind::Ternary(c, a, b) if hoist => {
                self.pre(c);
                let void = self.ty(e).is_none_or(|t| *t == GlType::Void);
                let t = if void { String::new() } else { self.temp("t") };
                if !void {
                    let (base, dims) = split_array(self.ty(e).unwrap_or(&GlType::FLOAT));
                    self.out.ts(&format!("{} {t} {dims} ;", self.type_text(&base)), span);
                }
                self.out.ts("if (", span);
                self.expr_top(c);
                self.out.ts(") {", span);
                for (k, branch) in [a, b].into_iter().enumerate() {
                    if k == 1 {
                        self.out.ts("} else {", span);
                    }
                    self.pre(branch);
                    if void {
                        if !self.hoisted.contains_key(&branch) {
                            self.expr_top(branch);
                            self.out.t(";", span);
                        }
                    } else {
                        self.out.ts(&format!("{t} ="), span);
                        self.expr_top(branch);
                        self.out.t(";", span);
                    }
                }
                self.out.t("}", span);
                self.hoisted.insert(e, t);
            }
            ExprKind::Call { args, .. } if hoist => {
                let args_l: Vec<ExprId> = ast.list(args).to_vec();
                for &a in &args_l {
                    self.pre(a);
                }
                let dirs = self.arg_dirs(e);
                let mut copies: Vec<(ExprId, String)> = Vec::new();
                for (&a, d) in args_l.iter().zip(&dirs) {
                    if matches!(d, Dir::Out | Dir::InOut) && !self.whole_variable(a) {
                        let at = self.temp("arg");
                        let ty = self.ty(a).cloned().unwrap_or(GlType::FLOAT);
                        let (base, dims) = split_array(&ty);
                        self.out.ts(&format!("{} {at} {dims}", self.type_text(&base)), self.ast().expr(a).span);
                        if *d == Dir::InOut {
                            self.out.t("=", span);
                            self.expr_top(a);
                        }
                        self.out.t(";", span);
                        self.arg_temps.insert(a, at.clone());
                        copies.push((a, at));
                    }
                }
                let void = self.ty(e).is_none_or(|t| *t == GlType::Void);
                let t = if void { String::new() } else { self.temp("t") };
                if !void {
                    let (base, dims) = split_array(self.ty(e).unwrap_or(&GlType::FLOAT));
                    self.out.ts(&format!("{} {t} {dims} =", self.type_text(&base)), span);
                }
                self.call(e);
                self.out.t(";", span);
                for (a, at) in copies {
                    self.arg_temps.remove(&a);
                    if lower::column_swizzle(ast, &self.src.checked, a).is_some_and(|c| c.2 > 1) {
                        self.column_store(a, None, Stored::Temp(at));
                        continue;
                    }
                    self.expr_top(a);
                    self.out.t("=", span);
                    self.out.t(&at, span);
                    self.out.t(";", span);
                }
                self.hoisted.insert(e, t);
            }
            _ if hoist => {
                // A value evaluated before something hoisted after it.
                for c in children(ast, e) {
                    self.pre(c);
                }
                let t = self.temp("t");
                let (base, dims) = split_array(self.ty(e).unwrap_or(&GlType::FLOAT));
                self.out.ts(&format!("{} {t} {dims} =", self.type_text(&base)), span);
                self.expr_node(e, false);
                self.out.t(";", span);
                self.hoisted.insert(e, t);
            }
            _ => {
                for c in children(ast, e) {
                    self.pre(c);
                }
            }
        }
    }

    /// `m[i].yx op= value` as a statement: the value and the index once, then each component
    /// of the column (naga writes through no swizzle of a matrix column).
    fn column_store(&mut self, lhs: ExprId, op: Option<BinOp>, value: Stored) {
        let ast = self.ast();
        let span = ast.expr(lhs).span;
        let Some((column, comps, n)) = lower::column_swizzle(ast, &self.src.checked, lhs) else { return };
        let ExprKind::Index(matrix, index) = ast.expr(column).kind else { return };
        let scalar = self.ty(lhs).and_then(GlType::scalar).unwrap_or(Scalar::Float);
        self.out.t("{", span);
        let index_text = if let ExprKind::Int { value, .. } = ast.expr(index).kind {
            value.to_string()
        } else {
            let t = self.temp("index");
            self.out.ts(&format!("int {t} = int ("), span);
            self.expr_top(index);
            self.out.ts(") ;", span);
            t
        };
        let v = self.temp("value");
        self.out.ts(&format!("{} {v} =", GlType::Vector(scalar, n)), span);
        match value {
            Stored::Expr(e) => self.expr_top(e),
            Stored::Temp(t) => self.out.t(&t, span),
        }
        self.out.t(";", span);
        let op_text = op.map_or("=".to_string(), |o| format!("{}=", o.text()));
        for (k, c) in comps[..n as usize].iter().enumerate() {
            self.expr(matrix);
            self.out.ts(&format!("[ {index_text} ] [ {c} ] {op_text} {v} . {}", ["x", "y", "z", "w"][k]), span);
            self.out.t(";", span);
        }
        self.out.t("}", span);
    }

    fn arg_dirs(&self, e: ExprId) -> Vec<Dir> {
        match self.src.checked.reference(e) {
            Ref::UserCall(item) => self.src.checked.param_dirs.get(&item).cloned().unwrap_or_default(),
            Ref::BuiltinCall(sig) => (0..sig.params.len()).map(|k| if sig.outs & (1 << k) != 0 { Dir::Out } else { Dir::In }).collect(),
            _ => Vec::new(),
        }
    }

    fn whole_variable(&self, e: ExprId) -> bool {
        matches!(self.ast().expr(e).kind, ExprKind::Ident(_)) && matches!(self.src.checked.reference(e), Ref::Local(_) | Ref::Param(_) | Ref::Global)
    }

    // ---------------------------------------------------------------------------------------
    // Expressions

    /// An expression as a statement, initializer, condition or argument (no parentheses
    /// around it).
    fn expr_top(&mut self, e: ExprId) {
        self.expr_at(e, false);
    }

    /// An expression as an operand (parenthesized when written node by node).
    fn expr(&mut self, e: ExprId) {
        self.expr_at(e, true);
    }

    fn expr_at(&mut self, e: ExprId, operand: bool) {
        if let Some(t) = self.hoisted.get(&e) {
            let t = t.clone();
            let span = self.ast().expr(e).span;
            if !t.is_empty() {
                self.out.t(&t, span);
            }
            return;
        }
        if !self.low.expr_has(e, NEEDS) {
            let ex = self.ast().expr(e);
            self.range(ex.toks.0 as usize..ex.toks.1 as usize);
            return;
        }
        if !self.low.site_ids.contains_key(&e)
            && let Some(text) = self.src.checked.nonfinite.get(&e).or_else(|| self.src.checked.offsets.get(&e)).and_then(value_text)
        {
            self.out.ts(&text, self.ast().expr(e).span);
            return;
        }
        // A struct member stored differently (`lower::Stored`, declared so in `rewrite.rs`):
        // read as its GL value.
        if let Some(unit) = lower::stored_value(self.src, e) {
            let span = self.ast().expr(e).span;
            let (before, after) = unit.unpack();
            self.out.ts(&before, span);
            self.stored_place(e);
            self.out.ts(after, span);
            return;
        }
        if let Some((unit, n)) = lower::stored_array(self.src, e) {
            let span = self.ast().expr(e).span;
            self.array_by_element(&unit.gl_type(), n, unit.unpack(), |p| p.stored_place(e), span);
            return;
        }
        self.expr_node(e, operand);
    }

    /// `( args )` of a constructor of a struct with members stored differently, those
    /// arguments converted; false (nothing written) for any other call.
    fn stored_constructor_args(&mut self, e: ExprId, args: &[ExprId], span: Span) -> bool {
        let Some(members) = lower::stored_members(self.src, e) else { return false };
        self.out.t("(", span);
        for (k, &a) in args.iter().enumerate() {
            if k > 0 {
                self.out.t(",", span);
            }
            match members.get(k).copied().flatten() {
                Some((unit, None)) => {
                    let (before, after) = unit.pack();
                    self.out.ts(&before, span);
                    self.expr_top(a);
                    self.out.ts(after, span);
                }
                Some((unit, Some(n))) => self.packed_array(a, unit, n, span),
                None => self.expr_top(a),
            }
        }
        self.out.t(")", span);
        true
    }

    /// The GL array value `a` as a stored array member: `vec4[n](vec4(a[0], 0...), ...)`.
    fn packed_array(&mut self, a: ExprId, unit: lower::Stored, n: u32, span: Span) {
        self.array_by_element(&unit.stored_type(), n, unit.pack(), |p| p.expr(a), span);
    }

    /// `T[n](before array[0] after, ...)`: an array built element by element from another,
    /// `array` writing the other (an operand).
    fn array_by_element(&mut self, element_type: &str, n: u32, (before, after): (String, &str), array: impl Fn(&mut Self), span: Span) {
        self.out.ts(&format!("{element_type} [ {n} ] ("), span);
        for k in 0..n {
            if k > 0 {
                self.out.t(",", span);
            }
            self.out.ts(&before, span);
            array(self);
            self.out.ts(&format!("[ {k} ]"), span);
            self.out.ts(after, span);
        }
        self.out.t(")", span);
    }

    /// An l-value that is, or is inside, a struct member stored differently, written as the
    /// place itself (no conversion on the way down).
    fn stored_place(&mut self, e: ExprId) {
        let ast = self.ast();
        let ex = *ast.expr(e);
        match ex.kind {
            ExprKind::Field { base, name } if self.holds_stored(e) => {
                self.stored_place(base);
                self.out.t(".", ex.span);
                self.out.t(self.text(name), self.src.toks[name as usize].span);
            }
            ExprKind::Index(b, i) if self.holds_stored(e) => {
                self.stored_place(b);
                self.out.t("[", ex.span);
                self.expr_top(i);
                self.out.t("]", ex.span);
            }
            _ => self.expr_node(e, true),
        }
    }

    /// Whether `e` is a struct member stored differently, or an element, column or component
    /// of one.
    fn holds_stored(&self, e: ExprId) -> bool {
        let ast = self.ast();
        let mut x = e;
        loop {
            if lower::stored_value(self.src, x).is_some() || lower::stored_array(self.src, x).is_some() {
                return true;
            }
            match ast.expr(x).kind {
                ExprKind::Index(b, _) | ExprKind::Field { base: b, .. } => x = b,
                _ => return false,
            }
        }
    }

    /// `lhs op= rhs` where `lhs` is, or is inside, a struct member stored differently: a whole
    /// unit (matrix, array element) packed, a whole array packed element by element, a column
    /// of a stored matrix as a `vec4`, anything smaller (a component) as it is.
    fn stored_store(&mut self, lhs: ExprId, op: Option<BinOp>, rhs: ExprId, span: Span) {
        let ast = self.ast();
        let column_of = match ast.expr(lhs).kind {
            ExprKind::Index(b, _) => matches!(lower::stored_value(self.src, b), Some(lower::Stored::Matrix { .. })),
            _ => false,
        };
        self.out.t("(", span);
        self.stored_place(lhs);
        self.out.t("=", span);
        if let (Some((unit, n)), None) = (lower::stored_array(self.src, lhs), op) {
            self.packed_array(rhs, unit, n, span);
            self.out.t(")", span);
            return;
        }
        let value = |p: &mut Self| match op {
            None => p.expr(rhs),
            Some(o) => {
                p.out.t("(", span);
                p.expr(lhs);
                p.out.t(o.text(), span);
                p.expr(rhs);
                p.out.t(")", span);
            }
        };
        if let Some(unit) = lower::stored_value(self.src, lhs) {
            let (before, after) = unit.pack();
            self.out.ts(&before, span);
            value(self);
            self.out.ts(after, span);
        } else if column_of {
            self.out.ts("vec4 (", span);
            value(self);
            self.out.ts(", 0.0 , 0.0 )", span);
        } else {
            value(self);
        }
        self.out.t(")", span);
    }

    /// Writes expression `e` node by node.
    fn expr_node(&mut self, e: ExprId, operand: bool) {
        if let Some(&id) = self.low.site_ids.get(&e) {
            self.site_call(e, id);
            return;
        }
        let ast = self.ast();
        let ex = *ast.expr(e);
        let span = ex.span;
        let (open, close) = if operand { ("(", ")") } else { ("", "") };
        match ex.kind {
            ExprKind::Ident(tok) => {
                let name = self.text(tok);
                if matches!(self.src.checked.reference(e), Ref::Builtin)
                    && let Some((v, _)) = crate::analyze::builtins::constant(name)
                {
                    self.out.t(&v.to_string(), span);
                } else if name == "gl_DepthRange" {
                    // Its members are written as numbers (see `Field`); the struct as a whole
                    // as its value, WebGPU's fixed range [0, 1], which is GL's initial one (the
                    // struct type is declared at the top of the stage, `Emitter::state_structs`).
                    self.out.ts("gl_DepthRangeParameters ( 0.0 , 1.0 , 1.0 )", span);
                } else {
                    self.range(ex.toks.0 as usize..ex.toks.1 as usize);
                }
            }
            ExprKind::Int { .. } | ExprKind::Float { .. } | ExprKind::Bool(_) => self.range(ex.toks.0 as usize..ex.toks.1 as usize),
            ExprKind::Unary(op, x) => {
                self.out.ts(open, span);
                if op == UnOp::Neg && self.ty(e).is_some_and(|t| t.scalar() == Some(Scalar::Uint)) {
                    // naga has no unary minus on unsigned integers: 0 - x wraps the same way.
                    let zero = match self.ty(e) {
                        Some(GlType::Vector(_, n)) => format!("uvec{n} ( 0u )"),
                        _ => "0u".to_string(),
                    };
                    self.out.ts(&format!("( {zero} -"), span);
                    self.expr(x);
                    self.out.t(")", span);
                } else if matches!(op, UnOp::PostInc | UnOp::PostDec) {
                    self.expr(x);
                    self.out.t(op.text(), span);
                } else {
                    self.out.t(op.text(), span);
                    self.expr(x);
                }
                self.out.ts(close, span);
            }
            ExprKind::Binary(op, l, r) => {
                let (lt, rt) = (self.ty(l), self.ty(r));
                if matches!(op, BinOp::Eq | BinOp::Ne)
                    && let Some(GlType::Struct(block)) = lt
                    && let Some(members) = lower::block_members(self.src, block)
                    && let (Some(a), Some(b)) = (self.block_value_text(l), self.block_value_text(r))
                {
                    // Two blocks (elements of an array of blocks): member by member.
                    let parts: Vec<String> =
                        members.iter().map(|m| self.equal_part(&format!("{a} . {}", m.name), &format!("{b} . {}", m.name), &m.ty)).collect();
                    let not = if op == BinOp::Ne { "!" } else { "" };
                    self.out.ts(&format!("{not}( {} )", all_of(&parts)), span);
                    return;
                }
                if matches!(op, BinOp::Eq | BinOp::Ne) && matches!(lt, Some(GlType::Struct(_) | GlType::Array(..))) {
                    self.out.ts(open, span);
                    if op == BinOp::Ne {
                        self.out.t("!", span);
                    }
                    self.out.t(&equal_name(lt.unwrap_or(&GlType::Void)), span);
                    self.out.t("(", span);
                    self.expr_top(l);
                    self.out.t(",", span);
                    self.expr_top(r);
                    self.out.t(")", span);
                    self.out.ts(close, span);
                    return;
                }
                self.out.t("(", span);
                self.operand_splat(l, lt, rt, op);
                self.out.t(op.text(), span);
                if lower::zero_divisor(self.src, op, r) {
                    self.out.ts("glsl_run_opaque (", span);
                    self.expr_top(r);
                    self.out.t(")", span);
                } else {
                    self.operand_splat(r, rt, lt, op);
                }
                self.out.t(")", span);
            }
            ExprKind::Assign { op, lhs, rhs } if self.holds_stored(lhs) => self.stored_store(lhs, op, rhs, span),
            ExprKind::Assign { op, lhs, rhs } => {
                self.out.ts(open, span);
                self.expr(lhs);
                let text = match op {
                    None => "=".to_string(),
                    Some(o) => format!("{}=", o.text()),
                };
                self.out.t(&text, span);
                if op == Some(BinOp::Mod) {
                    let (lt, rt) = (self.ty(lhs), self.ty(rhs));
                    self.operand_splat(rhs, rt, lt, BinOp::Mod);
                } else {
                    self.expr_top(rhs);
                }
                self.out.ts(close, span);
            }
            ExprKind::Ternary(c, a, b) => {
                self.out.t("(", span);
                self.expr(c);
                self.out.t("?", span);
                self.expr(a);
                self.out.t(":", span);
                self.expr(b);
                self.out.t(")", span);
            }
            ExprKind::Comma(a, b) => {
                self.out.t("(", span);
                self.expr_top(a);
                self.out.t(",", span);
                self.expr_top(b);
                self.out.t(")", span);
            }
            ExprKind::Call { .. } => self.call(e),
            ExprKind::Index(b, i) => {
                if let Ref::Swizzle(comps, n) = self.src.checked.reference(b)
                    && let ExprKind::Field { base, .. } = ast.expr(b).kind
                {
                    // `v.zyx[i]`: the component of `v` itself (naga writes no indexed swizzle).
                    self.expr(base);
                    if let ExprKind::Int { value, .. } = ast.expr(i).kind
                        && (value as usize) < n as usize
                    {
                        self.out.t(".", span);
                        self.out.t(["x", "y", "z", "w"][comps[value as usize] as usize & 3], span);
                    } else {
                        let list: Vec<String> = comps[..n as usize].iter().map(|c| c.to_string()).collect();
                        self.out.ts(&format!("[ int[{n}] ( {} ) [", list.join(" , ")), span);
                        self.expr_top(i);
                        self.out.ts("] ]", span);
                    }
                    return;
                }
                if let Some(instance) = self.block_element_text(e) {
                    self.out.t(&instance, span);
                    return;
                }
                self.expr(b);
                self.out.t("[", span);
                self.expr_top(i);
                self.out.t("]", span);
            }
            ExprKind::Field { base, name } => {
                if let Some(pick) = self.block_pick(e) {
                    self.out.ts(&format!("{} ( int (", pick.function), span);
                    self.expr_top(pick.index);
                    self.out.ts(") )", span);
                    return;
                }
                if let ExprKind::Ident(t) = ast.expr(base).kind
                    && self.text(t) == "gl_DepthRange"
                {
                    // glDepthRange(0, 1), the default (and the only range glsl-run draws with).
                    let v = match self.text(name) {
                        "near" => "0.0",
                        _ => "1.0",
                    };
                    self.out.t(v, span);
                    return;
                }
                if let Some((column, comps, 1)) = lower::column_swizzle(ast, &self.src.checked, e) {
                    // `m[1].y` as `m[1][1]`.
                    self.expr(column);
                    self.out.ts(&format!("[ {} ]", comps[0]), span);
                    return;
                }
                self.expr(base);
                self.out.t(".", span);
                self.out.t(self.text(name), self.src.toks[name as usize].span);
            }
            ExprKind::Length(b) => {
                let n = match self.ty(b) {
                    Some(GlType::Array(_, n)) => *n,
                    Some(GlType::Vector(_, n)) => u32::from(*n),
                    Some(GlType::Matrix { cols, .. }) => u32::from(*cols),
                    _ => 0,
                };
                // `.length()` of something with side effects still evaluates it.
                if self.low.expr_has(b, EFFECTS) {
                    self.out.t("(", span);
                    self.expr_top(b);
                    self.out.ts(&format!(", {n} )"), span);
                } else {
                    self.out.t(&n.to_string(), span);
                }
            }
        }
    }

    /// An operand of `%` between a vector and a scalar: the scalar spread to the vector's type.
    fn operand_splat(&mut self, e: ExprId, ty: Option<&GlType>, other: Option<&GlType>, op: BinOp) {
        if op == BinOp::Mod
            && let (Some(GlType::Scalar(_)), Some(v @ GlType::Vector(..))) = (ty, other)
        {
            let v = v.to_string();
            self.out.t(&v, self.ast().expr(e).span);
            self.out.t("(", self.ast().expr(e).span);
            self.expr_top(e);
            self.out.t(")", self.ast().expr(e).span);
        } else {
            self.expr(e);
        }
    }

    /// The arguments of a vector constructor `svecN(...)` naga cannot compose as written: each
    /// piece converted to scalar kind `s`, a matrix's components in column-major order, as
    /// many as the vector still needs (GLSL 1.10 section 5.4.2).
    fn vector_pieces(&mut self, args: &[ExprId], s: Scalar, n: u8, span: Span) {
        let mut left = u32::from(n);
        let mut first = true;
        for &a in args {
            if left == 0 {
                break;
            }
            let ty = self.ty(a).cloned();
            let mut comma = |p: &mut Self| {
                if !first {
                    p.out.t(",", span);
                }
                first = false;
            };
            match ty {
                Some(GlType::Matrix { cols, rows, .. }) => {
                    'columns: for c in 0..cols {
                        for r in 0..rows {
                            if left == 0 {
                                break 'columns;
                            }
                            comma(self);
                            self.out.t(&GlType::Scalar(s).to_string(), span);
                            self.out.ts("( (", span);
                            self.expr_top(a);
                            self.out.ts(&format!(") [ {c} ] [ {r} ] )"), span);
                            left -= 1;
                        }
                    }
                }
                Some(t) => {
                    let count = match &t {
                        GlType::Vector(_, k) => u32::from(*k),
                        _ => 1,
                    };
                    comma(self);
                    let conv = match &t {
                        GlType::Vector(_, k) => GlType::Vector(s, *k),
                        _ => GlType::Scalar(s),
                    };
                    self.out.t(&conv.to_string(), span);
                    self.out.t("(", span);
                    self.expr_top(a);
                    self.out.t(")", span);
                    if count > left {
                        // The last piece's extra components are dropped.
                        self.out.ts(&format!(". {}", &"xyzw"[..left as usize]), span);
                    }
                    left = left.saturating_sub(count);
                }
                None => {
                    comma(self);
                    self.expr_top(a);
                }
            }
        }
    }

    /// A matrix constructor's arguments as scalars (`mat2(v)` as `mat2(float((v).x), ...)`);
    /// each argument is pure (written once per component).
    fn matrix_pieces(&mut self, args: &[ExprId], total: u32, span: Span) {
        let mut first = true;
        let mut left = total;
        for &a in args {
            let count = match self.ty(a) {
                Some(GlType::Vector(_, k)) => *k,
                _ => 1,
            };
            let vector = matches!(self.ty(a), Some(GlType::Vector(..)));
            for k in 0..count {
                // GLSL drops the components past the matrix's.
                if left == 0 {
                    return;
                }
                left -= 1;
                if !first {
                    self.out.t(",", span);
                }
                first = false;
                self.out.ts("float ( (", span);
                self.expr_top(a);
                self.out.t(")", span);
                if vector {
                    self.out.ts(&format!(". {}", ["x", "y", "z", "w"][k as usize]), span);
                }
                self.out.t(")", span);
            }
        }
    }

    /// A call written node by node: a constructor, a user function, a built-in (maybe
    /// rewritten).
    fn call(&mut self, e: ExprId) {
        let ast = self.ast();
        let ex = *ast.expr(e);
        let span = ex.span;
        let ExprKind::Call { callee, args } = ex.kind else { return };
        let args_l: Vec<ExprId> = ast.list(args).to_vec();
        match callee {
            Callee::Type(t) => {
                let spec = ast.types[t as usize];
                if ast.dims(spec.dims).iter().any(Option::is_none) {
                    let ty = self.ty(e).cloned().unwrap_or(GlType::Void);
                    self.out.t(&self.type_text(&ty), spec.span);
                } else {
                    self.range(spec.toks.0 as usize..spec.toks.1 as usize);
                }
                if self.stored_constructor_args(e, &args_l, span) {
                    return;
                }
                self.out.t("(", span);
                // A vector from one scalar of another kind: the scalar converted first.
                if args_l.len() == 1
                    && let (Some(GlType::Vector(s, _)), Some(GlType::Scalar(a))) = (self.ty(e), self.ty(args_l[0]))
                    && s != a
                {
                    self.out.t(&GlType::Scalar(*s).to_string(), span);
                    self.out.t("(", span);
                    self.expr_top(args_l[0]);
                    self.out.t(")", span);
                } else if let Some(keep) = lower::narrowing_conversion(self.ty(e), self.ty(args_l[0]), args_l.len()) {
                    // `float(bvec2)`, `vec2(bvec3)`: the components kept, then converted.
                    self.out.t("(", span);
                    self.expr_top(args_l[0]);
                    self.out.ts(&format!(") . {}", &"xyzw"[..keep as usize]), span);
                } else if args_l.len() == 1
                    && matches!(self.ty(e), Some(GlType::Matrix { .. }))
                    && matches!(self.ty(args_l[0]), Some(GlType::Scalar(Scalar::Bool)))
                {
                    // A matrix from one `bool`: its diagonal, the bool converted first.
                    self.out.ts("float (", span);
                    self.expr_top(args_l[0]);
                    self.out.t(")", span);
                } else if let Some(GlType::Matrix { cols, rows, .. }) = self.ty(e).cloned()
                    && (lower::matrix_from_pieces(&args_l.iter().map(|&a| self.ty(a)).collect::<Vec<_>>(), rows)
                        || lower::components_left_over(self.ty(e), &args_l.iter().map(|&a| self.ty(a)).collect::<Vec<_>>()))
                    && !args_l.iter().any(|&a| self.low.expr_has(a, EFFECTS))
                {
                    self.matrix_pieces(&args_l, u32::from(cols) * u32::from(rows), span);
                } else if let Some(GlType::Vector(s, n)) = self.ty(e).cloned()
                    && (args_l.iter().any(|&a| matches!(self.ty(a), Some(GlType::Matrix { .. })))
                        || (args_l.len() > 1 && args_l.iter().any(|&a| matches!(self.ty(a), Some(GlType::Vector(k, _)) if *k != s)))
                        || lower::components_left_over(self.ty(e), &args_l.iter().map(|&a| self.ty(a)).collect::<Vec<_>>()))
                {
                    self.vector_pieces(&args_l, s, n, span);
                } else {
                    self.args(&args_l, None, span);
                }
                self.out.t(")", span);
            }
            Callee::Name(tok) => {
                let name = self.text(tok);
                let name_span = self.src.toks[tok as usize].span;
                match self.src.checked.reference(e) {
                    Ref::BuiltinCall(_) => {
                        if let Some(&n) = args_l.first().and_then(|a| self.src.checked.sampler_picks.get(a))
                            && self.picked.is_none_or(|(p, _)| p != args_l[0])
                        {
                            self.sampler_pick(e, &args_l, n, span);
                            return;
                        }
                        let tys: Vec<Option<&GlType>> = args_l.iter().map(|&a| self.ty(a)).collect();
                        for (k, wrap) in lower::arg_wraps(name, &tys) {
                            if let Some(&a) = args_l.get(k) {
                                self.wrapped_args.insert(a, (wrap, args_l[0]));
                            }
                        }
                        if let Some(lookup) = crate::analyze::builtins::integer_nearest(name, &tys) {
                            self.integer_nearest(&args_l, lookup, name_span, span);
                            return;
                        }
                        if lower::rewritten_builtin(name, &tys) {
                            self.rewritten_builtin(e, name, &args_l, span);
                            return;
                        }
                        if let Some(&component) = self.src.checked.gathers.get(&e) {
                            self.gather(name, &args_l, component, name_span, span);
                            return;
                        }
                        if let Some(rw) = lower::lookup_rewrite(name, &tys, self.src.stage) {
                            if rw.wrap {
                                self.out.ts("vec4 ( vec3 (", name_span);
                            }
                            self.out.t(rw.name, name_span);
                            self.out.t("(", span);
                            let given = if rw.drop_bias { &args_l[..args_l.len() - 1] } else { &args_l[..] };
                            let kept: Vec<ExprId>;
                            let given = match rw.skip {
                                Some(k) if k < given.len() => {
                                    kept = given.iter().enumerate().filter(|(j, _)| *j != k).map(|(_, &a)| a).collect();
                                    &kept[..]
                                }
                                _ => given,
                            };
                            match rw.inserted {
                                Some((k, inserted)) if k <= given.len() => {
                                    self.args(&given[..k], None, span);
                                    self.out.t(",", span);
                                    self.out.ts(inserted, span);
                                    if k < given.len() {
                                        self.out.t(",", span);
                                        self.args(&given[k..], None, span);
                                    }
                                }
                                _ => self.args(given, None, span),
                            }
                            self.out.t(")", span);
                            if rw.wrap {
                                self.out.ts(") , 1.0 )", span);
                            }
                            if !rw.suffix.is_empty() {
                                self.out.ts(rw.suffix, span);
                            }
                            return;
                        }
                        if let Some((new, wrap)) = legacy::texture_call(name) {
                            if wrap {
                                self.out.ts("vec4 ( vec3 (", name_span);
                            }
                            self.out.t(new, name_span);
                            self.out.t("(", span);
                            self.args(&args_l, None, span);
                            self.out.t(")", span);
                            if wrap {
                                self.out.ts(") , 1.0 )", span);
                            }
                            return;
                        }
                        self.out.t(name, name_span);
                    }
                    // The function called (for a subroutine uniform, the one chosen for it).
                    Ref::UserCall(item) => match self.src.parsed.items.get(item as usize) {
                        Some(crate::parse::Item::Function { name: callee, .. }) => match lower::overload_rename(self.src, item as usize) {
                            Some(renamed) => self.out.t(&renamed, name_span),
                            None => self.ident(callee, name_span),
                        },
                        _ => self.ident(name, name_span),
                    },
                    _ => self.range(tok as usize..tok as usize + 1),
                }
                if self.stored_constructor_args(e, &args_l, span) {
                    return;
                }
                self.out.t("(", span);
                let callee_name = self.src.fn_samplers.contains_key(name).then_some(name);
                let conversions = match self.src.checked.reference(e) {
                    Ref::UserCall(item) => lower::overload_conversions(self.src, item, &args_l),
                    Ref::BuiltinCall(sig) => lower::builtin_uint_conversions(self.src, sig, &args_l),
                    _ => Vec::new(),
                };
                if conversions.is_empty() {
                    self.args(&args_l, callee_name, span);
                } else {
                    for (k, &a) in args_l.iter().enumerate() {
                        if k > 0 {
                            self.out.t(",", span);
                        }
                        match conversions.iter().find(|c| c.0 == k) {
                            Some((_, ty)) => {
                                self.out.t(&ty.to_string(), span);
                                self.out.t("(", span);
                                self.expr_top(a);
                                self.out.t(")", span);
                            }
                            None => self.args_from(&[a], k, callee_name, span),
                        }
                    }
                }
                self.out.t(")", span);
            }
        }
    }

    /// A lookup written several times for naga (`integer_nearest`, `sampler_pick`,
    /// `gather_offsets`) cannot repeat an argument's side effect: an error at the first such
    /// argument, `true` when there is one. `what` names the call, `how` what glsl-run does.
    fn refuse_repeated_effects(&mut self, args: &[ExprId], what: &str, how: &str) -> bool {
        let Some(&a) = args.iter().find(|&&a| self.low.expr_has(a, EFFECTS)) else { return false };
        let d = Diagnostic::error(format!("{what} has an argument with a side effect"))
            .at(self.src.file, self.ast().expr(a).span, "a side effect")
            .note(format!("glsl-run {how}, which would repeat it; compute the argument before the lookup"));
        self.diags.push(d);
        true
    }

    /// A filtered lookup on an integer texture (`builtins::integer_nearest`): four gathers of
    /// the coordinate, one per component, recorded in `Out::gathers` as `gather` records them,
    /// and the nearest texel of the four chosen by the coordinate's fraction in texels
    /// (`glsl_run_nearest`). A level, bias or gradients are left out (the base level is read).
    /// The coordinate is written once per gather: it cannot have side effects.
    fn integer_nearest(&mut self, args: &[ExprId], lookup: crate::analyze::builtins::NearestLookup, name_span: Span, span: Span) {
        if self.refuse_repeated_effects(
            &args[1..],
            "this lookup on an integer texture",
            "makes it from four gathers of the coordinate (WGSL filters no integer texture)",
        ) {
            return;
        }
        let coordinate = |p: &mut Self| match lookup.proj {
            Some(n) => {
                p.out.ts("( (", span);
                p.args(&args[1..2], None, span);
                p.out.ts(") . xy / (", span);
                p.args(&args[1..2], None, span);
                p.out.ts(if n == 3 { ") . z )" } else { ") . w )" }, span);
            }
            None => p.args(&args[1..2], None, span),
        };
        self.out.ts("glsl_run_nearest (", name_span);
        for component in 0..4u8 {
            if component > 0 {
                self.out.t(",", span);
            }
            let start = self.out.next_start();
            self.out.gathers.push((start, component));
            self.out.t(if lookup.offset_at.is_some() { "textureLodOffset" } else { "textureLod" }, name_span);
            self.out.t("(", span);
            self.args(&args[..1], None, span);
            self.out.t(",", span);
            coordinate(self);
            self.out.ts(", 0.0", span);
            if let Some(k) = lookup.offset_at.filter(|&k| k < args.len()) {
                self.out.t(",", span);
                self.args(&args[k..k + 1], None, span);
            }
            self.out.t(")", span);
        }
        self.out.ts(", fract ( (", span);
        coordinate(self);
        self.out.ts(") . xy * vec2 ( textureSize (", span);
        self.args(&args[..1], None, span);
        self.out.ts(", 0 ) . xy ) - 0.5 ) )", span);
    }

    /// A lookup on `s[i]`, an element of a sampler array chosen at run time
    /// (`Checked::sampler_picks`): the lookup on each element, all made where the user's is (so
    /// that implicit levels have their derivatives), and the one `i` names kept by
    /// `glsl_run_pick` (element 0 for an index out of range, which GL leaves undefined). The
    /// other arguments are written once per element: they cannot have side effects.
    fn sampler_pick(&mut self, e: ExprId, args: &[ExprId], n: u32, span: Span) {
        let ExprKind::Index(_, index) = self.ast().expr(args[0]).kind else { return };
        if self.refuse_repeated_effects(
            &args[1..],
            "this lookup, whose sampler is chosen at run time,",
            "makes the lookup on every element of the sampler array (WebGPU binds each texture on its own)",
        ) {
            return;
        }
        self.out.ts("glsl_run_pick ( int (", span);
        self.expr_top(index);
        self.out.t(")", span);
        let outer = self.picked;
        for k in 0..n {
            self.out.t(",", span);
            self.picked = Some((args[0], k));
            self.call(e);
        }
        self.picked = outer;
        self.out.t(")", span);
    }

    /// `textureGather` / `textureGatherOffset` (naga's GLSL front end has neither) as the
    /// level-0 lookup of the same texture, coordinate and offset, recorded in `Out::gathers` so
    /// that `ir::make_gathers` makes it a gather in naga's module. A shadow gather's reference
    /// joins the coordinate, as `texture` on a shadow sampler takes it.
    fn gather(&mut self, name: &str, args: &[ExprId], component: u8, name_span: Span, span: Span) {
        let Some(GlType::Sampler(st)) = args.first().and_then(|&a| self.ty(a)).cloned() else { return };
        let offset_at = if st.kind == SampleKind::Depth { 3 } else { 2 };
        match name {
            "textureGatherOffset" => self.gather_lookup(&st, args, component, args.get(offset_at).map(|&a| GatherOffset::Argument(a)), name_span, span),
            "textureGatherOffsets" => self.gather_offsets(&st, args, component, offset_at, name_span, span),
            _ => self.gather_lookup(&st, args, component, None, name_span, span),
        }
    }

    /// `textureGatherOffsets`: each texel from the gather at its own offset, the one at the
    /// footprint's (u_min, v_min) corner (GLSL 4.00 section 8.9.3): the `w` of four gathers.
    /// The coordinate is written once per gather: it cannot have side effects.
    fn gather_offsets(&mut self, st: &SamplerType, args: &[ExprId], component: u8, offset_at: usize, name_span: Span, span: Span) {
        if self.refuse_repeated_effects(
            &args[1..offset_at.min(args.len())],
            "this `textureGatherOffsets`",
            "makes it from four gathers (WGSL gathers with one offset each)",
        ) {
            return;
        }
        let values: Vec<i64> = args
            .get(offset_at)
            .and_then(|a| self.src.checked.offsets.get(a))
            .map(|v| v.data.iter().filter_map(|n| if let crate::consteval::Num::I(k) = n { Some(*k) } else { None }).collect())
            .unwrap_or_default();
        if values.len() != 8 {
            return;
        }
        let result = match st.kind {
            SampleKind::Int => "ivec4",
            SampleKind::Uint => "uvec4",
            _ => "vec4",
        };
        self.out.ts(&format!("{result} ("), name_span);
        for k in 0..4 {
            if k > 0 {
                self.out.t(",", span);
            }
            self.out.t("(", span);
            let offset = format!("ivec2 ( {} , {} )", values[2 * k], values[2 * k + 1]);
            self.gather_lookup(st, args, component, Some(GatherOffset::Text(offset)), name_span, span);
            self.out.ts(") . w", span);
        }
        self.out.t(")", span);
    }

    /// One gather, written as the level-0 lookup `ir::make_gathers` makes a gather of.
    fn gather_lookup(&mut self, st: &SamplerType, args: &[ExprId], component: u8, offset: Option<GatherOffset>, name_span: Span, span: Span) {
        let st = *st;
        let offset_text = |p: &mut Self, o: &GatherOffset| {
            p.out.t(",", span);
            match o {
                GatherOffset::Argument(a) => p.args(&[*a], None, span),
                GatherOffset::Text(t) => p.out.ts(t, span),
            }
        };
        if st.kind == SampleKind::Depth {
            // A `vec4` for naga, which types the lookup as a `float` (`ir::make_gathers` makes
            // the splat a plain read of the gathered `vec4`).
            self.out.ts("vec4 (", name_span);
            let start = self.out.next_start();
            self.out.gathers.push((start, component));
            self.out.t(if offset.is_some() { "textureOffset" } else { "texture" }, name_span);
            self.out.t("(", span);
            if st.dim == Dim::Cube && st.array {
                // A cube array's reference is an argument of its own (its coordinate has 4
                // components already).
                self.args(&args[..3.min(args.len())], None, span);
            } else {
                let n = 2 + u8::from(st.array || st.dim == Dim::Cube) + 1;
                self.args(&args[..1], None, span);
                self.out.ts(&format!(", vec{n} ("), span);
                self.args(&args[1..3.min(args.len())], None, span);
                self.out.t(")", span);
            }
            if let Some(o) = &offset {
                offset_text(self, o);
            }
            self.out.t(")", span);
        } else {
            let start = self.out.next_start();
            self.out.gathers.push((start, component));
            self.out.t(if offset.is_some() { "textureLodOffset" } else { "textureLod" }, name_span);
            self.out.t("(", span);
            self.args(&args[..2.min(args.len())], None, span);
            self.out.ts(", 0.0", span);
            if let Some(o) = &offset {
                offset_text(self, o);
            }
        }
        self.out.t(")", span);
    }

    fn args(&mut self, args: &[ExprId], callee: Option<&'a str>, span: Span) {
        self.args_from(args, 0, callee, span);
    }

    /// [`Printer::args`] for the arguments from the `first`-th of the call on (the index tells
    /// a user function's sampler parameters apart).
    fn args_from(&mut self, args: &[ExprId], first: usize, callee: Option<&'a str>, span: Span) {
        for (k, &a) in args.iter().enumerate() {
            if k > 0 {
                self.out.t(",", span);
            }
            let k = first + k;
            let wrap = if self.wrapped_args.is_empty() { None } else { self.wrapped_args.get(&a).copied() };
            match wrap {
                Some((ArgWrap::Helper(builtin), _)) => self.out.ts(&format!("glsl_run_{builtin} ("), span),
                Some((ArgWrap::Rect, _)) => self.out.ts("glsl_run_rect (", span),
                Some((ArgWrap::Widened { before, .. }, _)) => self.out.ts(before, span),
                None => {}
            }
            if let Some(t) = self.arg_temps.get(&a) {
                let t = t.clone();
                self.out.t(&t, self.ast().expr(a).span);
            } else if callee.is_some() && !self.low.expr_has(a, NEEDS) {
                // Through the token path, which splits a sampler passed to a user function.
                let ex = self.ast().expr(a);
                let frame = Frame { callee, arg: k, suffix: "" };
                self.range_in_call(ex.toks.0 as usize..ex.toks.1 as usize, Some(frame));
            } else {
                self.expr_top(a);
            }
            match wrap {
                Some((ArgWrap::Helper(_), _)) => self.out.t(")", span),
                Some((ArgWrap::Rect, sampler)) => {
                    self.out.ts(", vec2 ( textureSize (", span);
                    self.args(&[sampler], None, span);
                    self.out.ts(", 0 ) ) )", span);
                }
                Some((ArgWrap::Widened { after, .. }, _)) => self.out.ts(after, span),
                None => {}
            }
        }
    }

    /// The built-ins naga lacks: inline, or through the helper functions.
    fn rewritten_builtin(&mut self, e: ExprId, name: &str, args: &[ExprId], span: Span) {
        let first_ty = args.first().and_then(|&a| self.ty(a)).cloned();
        let n = match &first_ty {
            Some(GlType::Vector(_, n)) => Some(*n),
            _ => None,
        };
        match name {
            "isnan" | "isinf" if first_ty.as_ref().and_then(GlType::scalar) == Some(Scalar::Double) => {
                self.out.t(&format!("glsl_run_{name}"), span);
                self.out.t("(", span);
                self.args(args, None, span);
                self.out.t(")", span);
            }
            "isnan" | "isinf" => {
                // The bits: exponent all ones, and a mantissa (NaN) or none (infinity).
                let (cmp_scalar, cmp_vector) = if name == "isnan" { (">", "greaterThan") } else { ("==", "equal") };
                match n {
                    None => {
                        self.out.ts("( ( floatBitsToUint (", span);
                        self.expr_top(args[0]);
                        self.out.ts(&format!(") & 2147483647u ) {cmp_scalar} 2139095040u )"), span);
                    }
                    Some(n) => {
                        self.out.ts(&format!("{cmp_vector} ( floatBitsToUint ("), span);
                        self.expr_top(args[0]);
                        self.out.ts(&format!(") & uvec{n} ( 2147483647u ) , uvec{n} ( 2139095040u ) )"), span);
                    }
                }
            }
            // A rectangle texture's (no level: its one level is read).
            "texelFetchOffset" if args.len() == 3 => {
                self.out.t("texelFetch", span);
                self.out.t("(", span);
                self.args(&args[..1], None, span);
                self.out.ts(", (", span);
                self.args(&args[1..2], None, span);
                self.out.ts(") + (", span);
                self.args(&args[2..3], None, span);
                self.out.ts(") , 0 )", span);
            }
            "texelFetchOffset" if args.len() == 4 => {
                // A 1D array's coordinate becomes its 2D array's after the offset is added.
                let one_d = self.wrapped_args.remove(&args[1]).is_some();
                self.out.t("texelFetch", span);
                self.out.t("(", span);
                self.args(&args[..1], None, span);
                self.out.ts(if one_d { ", glsl_run_1d_fetch ( (" } else { ", (" }, span);
                self.args(&args[1..2], None, span);
                // An array's layer is not offset.
                let widen = match (self.ty(args[1]), self.ty(args[3])) {
                    (Some(GlType::Vector(_, p)), Some(GlType::Vector(_, o))) if p > o => Some(*p),
                    (Some(GlType::Vector(_, p)), Some(GlType::Scalar(_))) => Some(*p),
                    _ => None,
                };
                self.out.ts(") + (", span);
                if let Some(p) = widen {
                    self.out.ts(&format!("ivec{p} ("), span);
                }
                self.args(&args[3..4], None, span);
                if widen.is_some() {
                    self.out.ts(", 0 )", span);
                }
                self.out.ts(if one_d { ") ) ," } else { ") ," }, span);
                self.args(&args[2..3], None, span);
                self.out.t(")", span);
            }
            "bitCount" => {
                let to = match n {
                    Some(n) => format!("ivec{n}"),
                    None => "int".to_string(),
                };
                self.out.ts(&format!("{to} ( bitCount ("), span);
                self.expr_top(args[0]);
                self.out.ts(") )", span);
            }
            "dot" => {
                self.out.t("(", span);
                self.expr(args[0]);
                self.out.t("*", span);
                self.expr(args[1]);
                self.out.t(")", span);
            }
            // A single-sampled pixel is drawn where its centre is covered, the centroid of the
            // covered part; a multisampled one is read at its centre (the centroid where all its
            // samples are covered).
            "interpolateAtCentroid" => {
                self.out.t("(", span);
                self.expr_top(args[0]);
                self.out.t(")", span);
            }
            "noise1" | "noise2" | "noise3" | "noise4" => {
                // GL drivers return 0 (Mesa does); the argument is still evaluated.
                let zero = match name {
                    "noise1" => "0.0".to_string(),
                    _ => format!("vec{} ( 0.0 )", &name[5..]),
                };
                self.out.t("(", span);
                self.expr_top(args[0]);
                self.out.ts(&format!(", {zero} )"), span);
            }
            _ => {
                self.out.t(&format!("glsl_run_{name}"), span);
                self.out.t("(", span);
                self.args(args, None, span);
                self.out.t(")", span);
            }
        }
        let _ = e;
    }

    // ---------------------------------------------------------------------------------------
    // The token path

    /// Writes user tokens `r`, rewriting what naga needs rewritten. Every rewrite here (and in
    /// `ident_in_body`, `bool_read`) must also make [`Printer::plain`] answer false for its
    /// tokens, or they would be copied unchanged.
    /// Array dimensions written after a name (tokens `arr`), of a declaration of type `ty`: as
    /// written when they are literals, else the sizes `ty` holds, outermost first (`[]` sized
    /// by uses or an initializer, and sizes that are constant expressions: naga evaluates
    /// those at global scope wrongly when they index a constant).
    pub fn dims(&mut self, arr: Range<usize>, ty: &GlType, span: Span) {
        let toks = &self.src.toks;
        let written = arr.clone().filter(|&k| toks[k].is("[")).count();
        let computed = arr.clone().any(|k| toks[k].kind == Kind::Ident || (toks[k].is("[") && toks.get(k + 1).is_some_and(|t| t.is("]"))));
        if !computed {
            self.range(arr);
            return;
        }
        let mut t = ty;
        let mut text = String::new();
        for _ in 0..written {
            let GlType::Array(e, n) = t else { break };
            text.push_str(&format!("[ {n} ] "));
            t = e;
        }
        self.out.ts(text.trim_end(), span);
    }

    pub fn range(&mut self, r: Range<usize>) {
        self.range_in_call(r, None);
    }

    /// [`Printer::range`] for tokens that are an argument of a call (`frame`).
    fn range_in_call(&mut self, r: Range<usize>, frame: Option<Frame<'a>>) {
        let src = self.src;
        let toks = &src.toks;
        let mut frames: Frames<'a> = frame.into_iter().collect();
        let outer = frames.len();
        let mut pending_suffix: Option<&'static str> = None;
        // `)` to write before token `.0` (closing a `bool(` opened by `bool_read`), innermost last.
        let mut closes: Vec<(usize, Span)> = Vec::new();
        // Tokens written as they are, and touching (or one space apart) in the user's text, are
        // copied from it in one piece: `run` is the pending piece.
        let mut run: Option<(u32, u32)> = None;
        let mut i = r.start;
        while i < r.end {
            if closes.last().is_some_and(|c| c.0 <= i) {
                self.flush(&mut run);
                while closes.last().is_some_and(|c| c.0 <= i) {
                    if let Some((_, span)) = closes.pop() {
                        self.out.t(")", span);
                    }
                }
            }
            let t = &toks[i];
            if self.plain(t, i, r.end, &frames) {
                if t.kind == Kind::Punct && matches!(t.text.as_bytes(), [b'(' | b')' | b',']) {
                    self.track_call(i, r.start, &mut frames, &mut pending_suffix, outer);
                }
                let (a, b) = (t.span.start, t.span.end);
                run = match run {
                    Some((ra, rb)) if a == rb || (a == rb + 1 && src.text.as_bytes().get(rb as usize) == Some(&b' ')) => Some((ra, b)),
                    Some(_) => {
                        self.flush(&mut run);
                        Some((a, b))
                    }
                    None => Some((a, b)),
                };
                i += 1;
                continue;
            }
            self.flush(&mut run);
            match t.kind {
                Kind::Punct => {
                    match t.text {
                        "(" => {
                            self.track_call(i, r.start, &mut frames, &mut pending_suffix, outer);
                            self.out.t("(", t.span);
                        }
                        ")" => {
                            self.out.t(")", t.span);
                            if let Some(f) = self.track_call(i, r.start, &mut frames, &mut pending_suffix, outer) {
                                self.out.ts(f.suffix, t.span);
                            }
                        }
                        "," => {
                            self.track_call(i, r.start, &mut frames, &mut pending_suffix, outer);
                            self.out.t(",", t.span);
                        }
                        other => self.out.t(other, t.span),
                    }
                    i += 1;
                }
                Kind::Float => {
                    let s = t.text;
                    if let Some(body) = s.strip_suffix("lf").or_else(|| s.strip_suffix("LF")) {
                        self.out.ts(&double_literal(body.parse().unwrap_or(0.0)), t.span);
                    } else {
                        let s = if s.ends_with(['f', 'F']) { &s[..s.len() - 1] } else { s };
                        self.out.t(s, t.span);
                    }
                    i += 1;
                }
                Kind::Int => {
                    let s = t.text;
                    let digits = s.trim_end_matches(['u', 'U']);
                    match crate::lex::int_literal(s) {
                        // Octal (naga's lexer reads it as decimal), or wider than 32 bits
                        // (before GLSL 1.30: its low 32 bits, `parse::body`): in decimal.
                        Ok((v, _)) if is_octal(digits) || v > u64::from(u32::MAX) => {
                            let suffix = &s[digits.len()..];
                            self.out.t(&format!("{}{suffix}", v as u32), t.span);
                        }
                        _ => self.out.t(s, t.span),
                    }
                    i += 1;
                }
                Kind::Ident => {
                    if let Some((end, word)) = self.bool_read(i, r.start, r.end) {
                        self.out.t(word, t.span);
                        self.out.t("(", t.span);
                        closes.push((end, toks[end - 1].span));
                    }
                    i = self.ident_in_body(i, r.end, &mut frames, &mut pending_suffix);
                }
            }
        }
        self.flush(&mut run);
        while let Some((_, span)) = closes.pop() {
            self.out.t(")", span);
        }
    }

    /// Follows calls through the punctuator at `i`: `(` opens a frame (with the callee when it
    /// is a user function taking samplers, and the pending suffix), `,` moves to the next
    /// argument, `)` closes the frame (the full path writes its suffix itself). The `outer`
    /// frames are the caller's (an argument written alone): its `,` and `)` are not in `r`.
    fn track_call(&self, i: usize, start: usize, frames: &mut Frames<'a>, pending_suffix: &mut Option<&'static str>, outer: usize) -> Option<Frame<'a>> {
        let toks = &self.src.toks;
        // By bytes: this runs for every punctuator written.
        match toks[i].text.as_bytes() {
            [b'('] => {
                let prev = toks.get(i.wrapping_sub(1)).filter(|p| i > start && p.is_ident());
                let callee = prev.filter(|p| !self.src.fn_samplers.is_empty() && self.src.fn_samplers.contains_key(p.text)).map(|p| p.text);
                frames.push(Frame { callee, arg: 0, suffix: pending_suffix.take().unwrap_or("") });
                None
            }
            [b')'] if frames.len() > outer => frames.pop(),
            [b','] if frames.len() > outer => {
                if let Some(f) = frames.last_mut() {
                    f.arg += 1;
                }
                None
            }
            _ => None,
        }
    }

    /// Writes the pending run of user text.
    fn flush(&mut self, run: &mut Option<(u32, u32)>) {
        if let Some((a, b)) = run.take() {
            self.out.verbatim(self.src.text.get(a as usize..b as usize).unwrap_or(""), a);
        }
    }

    /// Whether token `i` is written exactly as the user wrote it (the rest of `range` then only
    /// tracks calls): it is the user's own text, and nothing below rewrites it. Anything this
    /// does not recognise takes the full path.
    fn plain(&self, t: &Tok<'_>, i: usize, end: usize, frames: &[Frame<'_>]) -> bool {
        let src = self.src;
        // The user's own text: a slice of the file at the token's span (not a macro's, nor one
        // the preprocessor made).
        let b = t.text;
        let own = b.len() == (t.span.end - t.span.start) as usize && std::ptr::eq(b.as_ptr(), src.text.as_ptr().wrapping_add(t.span.start as usize));
        if !own {
            return false;
        }
        let text = t.text;
        match t.kind {
            Kind::Punct => text.as_bytes() != [b')'] || frames.last().is_none_or(|f| f.suffix.is_empty()),
            Kind::Float => !text.ends_with(['f', 'F']),
            Kind::Int => {
                !is_octal(text.trim_end_matches(['u', 'U'])) && (text.len() < 10 || crate::lex::int_literal(text).is_ok_and(|(v, _)| v <= u64::from(u32::MAX)))
            }
            Kind::Ident => {
                let call = || i + 1 < end && src.toks.get(i + 1).is_some_and(|n| n.text.as_bytes() == [b'(']);
                !src.maybe_bool_root(text)
                    && !text.starts_with("gl_")
                    && !((legacy::texture_call(text).is_some() || text == "ftransform") && call())
                    && (src.sampler_roots.is_empty() || !src.sampler_roots.contains_key(text))
                    && (self.sampler_params.is_empty() || !self.sampler_params.contains_key(text))
                    && !legacy::needs_rename(text, src.lang())
                    && (self.low.tok_renames.is_empty() || !self.low.tok_renames.contains_key(&(i as u32)))
            }
        }
    }

    /// A read of a `bool` (or `bvecN`) held by a uniform, starting at the uniform's name at `i`:
    /// `Lights[i].isEnabled`, `useFog`. Returns the end of the access and the conversion to
    /// wrap it in. naga parses `bool(x)` as a conversion right on the load of `x`, which lets the
    /// std140 pass store the bool as `u32` without rebuilding the function (`ir::patch_in_place`).
    fn bool_read(&self, i: usize, start: usize, end: usize) -> Option<(usize, &'static str)> {
        let src = self.src;
        if !src.maybe_bool_root(src.toks[i].text) {
            return None;
        }
        let toks = &src.toks;
        let mut ty = src.bool_roots.get(toks[i].text)?;
        if i > start && matches!(toks[i - 1].text, "." | "++" | "--") {
            return None;
        }
        let structs = &src.parsed.structs;
        let mut j = i + 1;
        loop {
            match (ty, toks.get(j).filter(|_| j < end).map(|t| t.text)) {
                (GlType::Array(e, _), Some("[")) => {
                    let mut depth = 0usize;
                    let close = (j..end).find(|&k| {
                        match toks[k].text {
                            "[" => depth += 1,
                            "]" => depth -= 1,
                            _ => {}
                        }
                        depth == 0
                    })?;
                    ty = e;
                    j = close + 1;
                }
                (GlType::Struct(sname), Some(".")) => {
                    let m = toks.get(j + 1).filter(|_| j + 1 < end)?;
                    ty = &structs.get(sname)?.members.iter().find(|x| x.name == m.text)?.ty;
                    j += 2;
                }
                _ => break,
            }
        }
        let word = match ty {
            GlType::Scalar(Scalar::Bool) => "bool",
            GlType::Vector(Scalar::Bool, 2) => "bvec2",
            GlType::Vector(Scalar::Bool, 3) => "bvec3",
            GlType::Vector(Scalar::Bool, 4) => "bvec4",
            _ => return None,
        };
        let next = toks.get(j).filter(|_| j < end).map(|t| t.text);
        if matches!(next, Some("=" | "+=" | "-=" | "*=" | "/=" | "%=" | "<<=" | ">>=" | "&=" | "|=" | "^=" | "++" | "--" | "(")) {
            return None;
        }
        Some((j, word))
    }

    /// Writes the identifier at `i` (and whatever it takes with it); returns the next index.
    /// A new rewrite here needs its exclusion in [`Printer::plain`].
    fn ident_in_body(&mut self, i: usize, end: usize, frames: &mut [Frame<'_>], pending_suffix: &mut Option<&'static str>) -> usize {
        let src = self.src;
        let toks = &src.toks;
        let t = &toks[i];
        let name = t.text;
        if !self.low.tok_renames.is_empty()
            && let Some(n) = self.low.tok_renames.get(&(i as u32))
        {
            let n = n.clone();
            self.out.t(&n, t.span);
            return i + 1;
        }
        let next = toks.get(i + 1).filter(|_| i + 1 < end).map(|t| t.text);
        // Samplers: function parameters, then uniforms (maybe inside structs or arrays).
        if let Some(st) = self.sampler_params.get(name).copied() {
            let (tex, smp) = sampler_binding_names(name);
            self.sampler_use(i, i + 1, end, frames, &st, &tex, &smp);
            return i + 1;
        }
        if let Some(root_ty) = src.sampler_roots.get(name) {
            return self.sampler_path(i, end, frames, root_ty.clone());
        }
        if next == Some("(") {
            if let Some((new, wrap)) = legacy::texture_call(name) {
                if wrap {
                    self.out.ts("vec4 ( vec3 (", t.span);
                    *pending_suffix = Some(") , 1.0 )");
                }
                self.out.t(new, t.span);
                return i + 1;
            }
            if name == "ftransform" && toks.get(i + 2).is_some_and(|t| t.is(")")) {
                self.out.ts("( gl_ModelViewProjectionMatrix * gl_Vertex )", t.span.to(toks[i + 2].span));
                return i + 3;
            }
        }
        match name {
            "gl_VertexID" => self.out.ts("int ( gl_VertexIndex )", t.span),
            "gl_InstanceID" => self.out.ts("int ( gl_InstanceIndex )", t.span),
            "gl_PointSize" => self.out.t("glsl_run_PointSize", t.span),
            // naga's GLSL front end types these `uint` (WGSL's built-ins are u32); GLSL's are `int`.
            "gl_SampleID" => self.out.ts("int ( gl_SampleID )", t.span),
            "gl_VertexIndex" => self.out.ts("int ( gl_VertexIndex )", t.span),
            "gl_InstanceIndex" => self.out.ts("int ( gl_InstanceIndex )", t.span),
            "gl_PrimitiveID" => self.out.ts("int ( gl_PrimitiveID )", t.span),
            // Private values and a function the fragment stage declares (`rewrite::sample_decls`).
            "gl_SampleMaskIn" => self.out.t("glsl_run_SampleMaskIn", t.span),
            "gl_SampleMask" => self.out.t("glsl_run_SampleMask", t.span),
            "gl_SamplePosition" => self.out.ts("glsl_run_SamplePosition ( )", t.span),
            "gl_FragCoord" if self.src.frag_coord.is_lowered() => self.out.t("glsl_run_FragCoord", t.span),
            // Points are one pixel (GL without GL_PROGRAM_POINT_SIZE; WebGPU always): the
            // sprite coordinate of the single fragment is its centre.
            "gl_PointCoord" => self.out.ts("vec2 ( 0.5 , 0.5 )", t.span),
            _ if name.starts_with("gl_M") && consteval::gl_constant(name).is_some() => {
                let v = consteval::gl_constant(name).map_or(0, |c| c.0);
                self.out.t(&v.to_string(), t.span);
            }
            _ => self.ident(name, t.span),
        }
        i + 1
    }

    /// Writes a use of one sampler whose texture and sampler are named `tex`/`smp`. Tokens
    /// `i..after` are the user's expression for it.
    #[allow(clippy::too_many_arguments)]
    fn sampler_use(&mut self, i: usize, after: usize, end: usize, frames: &[Frame<'_>], st: &SamplerType, tex: &str, smp: &str) {
        let toks = &self.src.toks;
        let span = toks[i].span.to(toks[after - 1].span);
        let prev = (i > 0).then(|| toks[i - 1].text);
        let next = toks.get(after).filter(|_| after < end).map(|t| t.text);
        let in_outer_frame = after == end && frames.len() == 1;
        let direct_arg = matches!(prev, Some("(" | ",")) && (matches!(next, Some(")" | ",")) || in_outer_frame);
        let to_user_fn = direct_arg
            && frames.last().is_some_and(|f| f.callee.and_then(|c| self.src.fn_samplers.get(c)).is_some_and(|flags| flags.get(f.arg) == Some(&true)));
        if to_user_fn {
            self.out.t(tex, span);
            self.out.t(",", span);
            self.out.t(smp, span);
        } else if st.multisampled {
            // Multisampled textures are only read with texelFetch, which takes the texture.
            self.out.t(tex, span);
        } else {
            self.out.t(&st.naga_keyword(), span);
            self.out.t("(", span);
            self.out.t(tex, span);
            self.out.t(",", span);
            self.out.t(smp, span);
            self.out.t(")", span);
        }
    }

    /// Whether a `switch` mixes `int` and `uint` among its selector and labels (GLSL 4.00 takes
    /// them all as `uint`, its implicit conversion; naga's `switch` wants one type).
    fn switch_converts_to_uint(&self, selector: ExprId, body: crate::ast::List) -> bool {
        let ast = self.ast();
        let mut types = std::iter::once(selector).chain(ast.list(body).iter().filter_map(|&c| match ast.stmt(c).kind {
            StmtKind::Case(e) => Some(e),
            _ => None,
        }));
        let first = types.next().and_then(|e| self.ty(e));
        types.any(|e| self.ty(e) != first)
    }

    /// A `case` label: as written, or its value as a `uint` literal where the `switch` is on
    /// `uint` values ([`Printer::switch_converts_to_uint`]).
    fn case_label(&mut self, e: ExprId, unsigned: bool) {
        match self.src.checked.case_values.get(&e) {
            Some(&v) if unsigned => self.out.t(&format!("{}u", v as u32), self.ast().expr(e).span),
            _ => self.expr_top(e),
        }
    }

    /// A use of a uniform whose type holds samplers: `tex`, `material.diffuse`, `maps[1]`.
    fn sampler_path(&mut self, i: usize, end: usize, frames: &[Frame<'_>], root_ty: GlType) -> usize {
        let src = self.src;
        let toks = &src.toks;
        let structs = &src.parsed.structs;
        let mut ty = root_ty;
        let mut flat = toks[i].text.to_string();
        let mut j = i + 1;
        let mut dynamic: Option<Span> = None;
        loop {
            if let GlType::Sampler(st) = ty {
                if let Some(span) = dynamic {
                    let lang = src.lang();
                    let d = if lang.version < 130 || lang.version >= 400 || lang.gpu_shader5 {
                        Diagnostic::error("a sampler array element chosen at run time can only be read by a lookup")
                            .at(src.file, span, "not a constant index")
                            .note("glsl-run makes the lookup on every element and keeps the one the index names (WebGPU binds each texture on its own); it cannot pass such an element to a function: pass the array's elements, or do the lookup here")
                    } else {
                        Diagnostic::error("samplers can only be indexed with constant expressions")
                            .at(src.file, span, "not a constant index")
                            .note("GLSL 3.30 requires a constant index into sampler arrays; WebGPU has no arrays of bindings")
                    };
                    self.diags.push(d);
                }
                let (tex, smp) = sampler_binding_names(&flat);
                self.sampler_use(i, j, end, frames, &st, &tex, &smp);
                return j;
            }
            if !ty.contains_sampler(structs) {
                break;
            }
            match (&ty, toks.get(j).filter(|_| j < end).map(|t| t.text)) {
                (GlType::Array(e, _), Some("[")) => {
                    let close = (j..end).find(|&k| toks[k].is("]")).unwrap_or(end - 1);
                    let span = toks[j].span.to(toks[close].span);
                    match consteval::eval(&toks[j + 1..close], &src.parsed.consts, structs) {
                        Ok(v) => match v.data.first() {
                            Some(consteval::Num::I(k)) => flat.push_str(&format!("_{k}")),
                            Some(consteval::Num::U(k)) => flat.push_str(&format!("_{k}")),
                            _ => dynamic = Some(span),
                        },
                        // The element a run-time index is being written for (`sampler_pick`).
                        Err(_) if let Some((_, k)) = self.picked => flat.push_str(&format!("_{k}")),
                        Err(_) => dynamic = Some(span),
                    }
                    ty = (**e).clone();
                    j = close + 1;
                }
                (GlType::Struct(sname), Some(".")) => {
                    let Some(m) = toks.get(j + 1) else { break };
                    let member = structs.get(sname).and_then(|d| d.members.iter().find(|x| x.name == m.text));
                    let Some(member) = member else { break };
                    if !member.ty.contains_sampler(structs) {
                        break; // a data member: the struct in the uniform block has it
                    }
                    flat.push('_');
                    flat.push_str(&member.name);
                    ty = member.ty.clone();
                    j += 2;
                }
                _ => {
                    let span = toks[i].span.to(toks[j - 1].span);
                    let d = Diagnostic::error(format!("`{}` holds samplers and can only be used through them", toks[i].text))
                        .at(src.file, span, format!("this is a whole {ty}"))
                        .note("WebGPU binds each texture separately; name one sampler, e.g. `material.diffuse` or `maps[0]`");
                    self.diags.push(d);
                    return j;
                }
            }
        }
        // A data member of a struct that also holds samplers (or a data element): written as is.
        for t in &toks[i..j] {
            if t.kind == Kind::Ident { self.ident(t.text, t.span) } else { self.out.t(t.text, t.span) }
        }
        j
    }
}

/// The offset of one gather: the user's argument, or one of `textureGatherOffsets`'s four.
enum GatherOffset {
    Argument(ExprId),
    Text(String),
}

/// A double literal as naga's GLSL front end reads it: it has no 64-bit literals, but folds
/// `double(float)`, sums and products of doubles exactly. The value is its mantissa, the sum of
/// up to three floats (each the rounding of what the previous ones leave: 72 bits hold the
/// mantissa's 53), times powers of two that floats hold (2^-120 to 2^120 each), for a value
/// outside a float's range; an infinity or NaN is a float's, converted.
fn double_literal(value: f64) -> String {
    let float_text = |x: f32| {
        let s = format!("{x:?}");
        if s.contains(['.', 'e', 'E']) { s } else { format!("{s}.0") }
    };
    if !value.is_finite() {
        let bits = if value.is_nan() {
            0x7fc0_0000u32
        } else if value > 0.0 {
            0x7f80_0000
        } else {
            0xff80_0000
        };
        return format!("double ( uintBitsToFloat ( {bits}u ) )");
    }
    let (parts, factors) = double_pieces(value);
    let parts: Vec<String> = parts.iter().map(|p| format!("double ( {} )", float_text(*p))).collect();
    let mut text = if parts.len() == 1 { parts[0].clone() } else { format!("( {} )", parts.join(" + ")) };
    for f in factors {
        text = format!("( {text} * double ( {} ) )", float_text(f));
    }
    text
}

/// A finite double as (floats whose sum is its mantissa, powers of two to multiply it by).
fn double_pieces(value: f64) -> (Vec<f32>, Vec<f32>) {
    // value = mantissa * 2^exponent, with the exponent 0 when a float's range holds the value.
    let exponent = if value == 0.0 || (1e-30..1e30).contains(&value.abs()) { 0 } else { value.abs().log2().floor() as i32 };
    // In two steps: 2^1074 (a subnormal's scale) is no double.
    let mantissa = value * 2f64.powi(-exponent / 2) * 2f64.powi(-exponent - (-exponent / 2));
    let mut parts = Vec::new();
    let mut rest = mantissa;
    for _ in 0..3 {
        let part = rest as f32;
        parts.push(part);
        rest -= f64::from(part);
        if rest == 0.0 {
            break;
        }
    }
    let mut factors = Vec::new();
    let mut left = exponent;
    while left != 0 {
        let step = left.clamp(-120, 120);
        factors.push(2f32.powi(step));
        left -= step;
    }
    (parts, factors)
}

/// A constant as GLSL naga folds nothing of: infinities and NaNs by their bits
/// (`uintBitsToFloat(2139095040u)`), other floats as literals. `None` for structs.
fn value_text(v: &crate::consteval::Value) -> Option<String> {
    use crate::consteval::Num;
    let num = |n: &Num| -> String {
        match *n {
            Num::F(x) if x.is_finite() => {
                let s = format!("{:?}", x as f32);
                if s.contains(['.', 'e', 'E']) { s } else { format!("{s}.0") }
            }
            Num::F(x) => format!("uintBitsToFloat ( {}u )", (x as f32).to_bits()),
            Num::I(i) => i.to_string(),
            Num::U(u) => format!("{u}u"),
            Num::B(b) => b.to_string(),
        }
    };
    match &v.ty {
        GlType::Scalar(_) => v.data.first().map(num),
        GlType::Vector(..) | GlType::Matrix { .. } | GlType::Array(..) => {
            let (base, _) = split_array(&v.ty);
            if matches!(base, GlType::Struct(_)) {
                return None;
            }
            let parts: Vec<String> = v.data.iter().map(num).collect();
            Some(format!("{} ( {} )", v.ty, parts.join(" , ")))
        }
        _ => None,
    }
}

/// The `==` helper of a struct or array type, one name per type (naga's overloads do not
/// match array parameters): `glsl_run_equal_P`, `glsl_run_equal_float_3`.
/// A member read from an element of an array of uniform blocks chosen at run time
/// (`Printer::block_pick`).
struct BlockPick {
    /// `glsl_run_pick_<instance>_<member>`.
    function: String,
    /// What naga calls each element's instance.
    elements: Vec<String>,
    member: String,
    ty: GlType,
    /// The index expression.
    index: ExprId,
}

/// `a && b && ...` of comparisons; `true` for none.
fn all_of(parts: &[String]) -> String {
    if parts.is_empty() { "true".to_string() } else { parts.join(" && ") }
}

fn equal_name(ty: &GlType) -> String {
    let (base, _) = split_array(ty);
    let dims: String = array_dims(ty).iter().map(|n| format!("_{n}")).collect();
    format!("glsl_run_equal_{base}{dims}")
}

/// The last byte of a span (where a closing token stands).
fn end_of(span: Span) -> Span {
    Span::new(span.end.saturating_sub(1), span.end)
}

/// The element type under all array dimensions, and the dimensions as `[ N ] [ M ]`.
fn split_array(ty: &GlType) -> (GlType, String) {
    let dims = array_dims(ty);
    let mut base = ty;
    while let GlType::Array(e, _) = base {
        base = e;
    }
    (base.clone(), dims.iter().map(|n| format!("[ {n} ]")).collect::<Vec<_>>().join(" "))
}

/// Array dimensions, outermost first.
fn array_dims(ty: &GlType) -> Vec<u32> {
    let mut dims = Vec::new();
    let mut t = ty;
    while let GlType::Array(e, n) = t {
        dims.push(*n);
        t = e;
    }
    dims
}

/// The children of an expression in GLSL's order of evaluation.
fn children(ast: &Ast, e: ExprId) -> smallvec::SmallVec<[ExprId; 4]> {
    let mut c = smallvec::SmallVec::new();
    match ast.expr(e).kind {
        ExprKind::Ident(_) | ExprKind::Int { .. } | ExprKind::Float { .. } | ExprKind::Bool(_) => {}
        ExprKind::Unary(_, x) | ExprKind::Length(x) | ExprKind::Field { base: x, .. } => c.push(x),
        ExprKind::Binary(_, a, b) | ExprKind::Assign { lhs: a, rhs: b, .. } | ExprKind::Comma(a, b) | ExprKind::Index(a, b) => {
            c.push(a);
            c.push(b);
        }
        ExprKind::Ternary(a, b, d) => {
            c.push(a);
            c.push(b);
            c.push(d);
        }
        ExprKind::Call { args, .. } => c.extend(ast.list(args).iter().copied()),
    }
    c
}

#[cfg(test)]
mod tests {
    use crate::{SourceFile, Stage, translate};

    /// naga's GLSL front end types its index built-ins `uint` (WGSL's are u32); GLSL's are `int`,
    /// so `int` arithmetic on them must translate.
    #[test]
    fn index_builtins_are_ints() {
        let vert = "#version 400\nin vec4 p;\nflat out int k;\nvoid main() { k = gl_VertexID + gl_InstanceID + gl_VertexIndex + gl_InstanceIndex - 1; gl_Position = p; }\n";
        let frag = "#version 400\nflat in int k;\nout vec4 c;\nvoid main() { int s = gl_SampleID * 2 + gl_PrimitiveID % 3 + k; c = vec4(float(s)); }\n";
        let files = [SourceFile::new("t.vert", vert), SourceFile::new("t.frag", frag)];
        if let Err(f) = translate(&files, &[(Stage::Vertex, 0), (Stage::Fragment, 1)]) {
            panic!("{}", crate::render_text(&f.diagnostics, &files));
        }
    }

    #[test]
    fn double_literals_are_exact() {
        for v in [0.1, 1.0 / 3.0, -2.5, 0.0, 1e-300, -1e300, 5e-324, 2.2250738585072014e-308, f64::MAX, 123_456_789.123_456_78, 1e29, 3e-31] {
            let (parts, factors) = super::double_pieces(v);
            let mut x: f64 = parts.iter().map(|p| f64::from(*p)).sum();
            for f in factors {
                x *= f64::from(f);
            }
            assert_eq!(x, v, "{v:e} is written as {}", super::double_literal(v));
        }
    }
}
