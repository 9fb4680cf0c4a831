//! Where a program may compute a NaN or an infinity, site by site, for `Options::check_nonfinite`.
//!
//! A **site** is an operation GLSL leaves undefined for some arguments, or that loses all
//! precision for them: `/` and `%` by zero, `normalize`/`length`/`distance` of a vector whose
//! squared length is zero, denormal or overflows, `pow(x, y)` with `x < 0` or `x == 0 && y <= 0`,
//! `sqrt`/`inversesqrt`/`log`/`log2` outside their domains, `acos`/`asin` outside [-1, 1],
//! `exp`/`exp2` past the largest float, `atan(0, 0)`, `mod(x, 0)`. [`site_kind`] finds them on
//! the checked AST (`lower.rs` marks each, `print.rs` writes it as a call of one function per
//! site); [`site_function`] is that function's GLSL: it computes the user's operation exactly as
//! written and returns it unchanged, and records for the pixel (or vertex) whether the site's
//! condition held (the **origin** of a fault: decided from the arguments alone, so the same on
//! every driver), or a NaN or an infinity entered it. `rewrite.rs` declares the storage buffer
//! the records go to; `ir.rs` makes its words atomic and the record an `atomicOr`.
//!
//! [`suspects`] is the older, static list: every such call in a stage's tokens.

use crate::analyze::StageSrc;
use crate::analyze::check::Ref;
use crate::ast::{BinOp, Callee, ExprId, ExprKind};
use crate::diag::FileId;
use crate::source::Span;
use crate::types::{GlType, Scalar};

/// The storage buffer the site records go to (an interface block of one runtime array).
pub(crate) const SITE_BLOCK: &str = "glsl_run_sites_block";
pub(crate) const SITE_WORDS: &str = "glsl_run_site_words";
/// The function whose one store `ir.rs` turns into an `atomicOr`.
pub(crate) const SITE_OR: &str = "glsl_run_site_or";
/// The most sites one program is instrumented at (the rest run unchecked, with a warning).
pub const MAX_SITES: usize = 256;

/// The words of the site buffer before the records, written by the host: the target's width
/// and height, the number of vertices recorded, the words of one bit plane (sites / 32,
/// rounded up), where the fragment records start, where the vertex records start.
pub const SITE_HEADER_WORDS: u32 = 8;

/// What a site computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum SiteKind {
    /// `a / b` (or `a /= b`) on floats.
    Divide,
    /// `a / b` or `a % b` on integers.
    IntegerDivide(BinOp),
    Normalize,
    /// `length(v)` or `distance(a, b)`.
    Length(&'static str),
    Pow,
    Sqrt,
    InverseSqrt,
    Log(&'static str),
    InverseTrig(&'static str),
    Exp,
    Exp2,
    /// `atan(y, x)`.
    Atan2,
    /// `mod(x, y)`.
    Mod,
}

impl SiteKind {
    /// What the site is, as written: `/`, `pow`, ...
    pub fn what(self) -> &'static str {
        match self {
            SiteKind::Divide => "/",
            SiteKind::IntegerDivide(op) => op.text(),
            SiteKind::Normalize => "normalize",
            SiteKind::Length(n) | SiteKind::Log(n) | SiteKind::InverseTrig(n) => n,
            SiteKind::Pow => "pow",
            SiteKind::Sqrt => "sqrt",
            SiteKind::InverseSqrt => "inversesqrt",
            SiteKind::Exp => "exp",
            SiteKind::Exp2 => "exp2",
            SiteKind::Atan2 => "atan",
            SiteKind::Mod => "mod",
        }
    }

    /// When GLSL leaves it undefined (or it loses all precision).
    pub fn why(self) -> &'static str {
        match self {
            SiteKind::Divide => "a division by zero gives an infinity, 0.0/0.0 a NaN",
            SiteKind::IntegerDivide(_) => "an integer division or remainder by zero is undefined",
            SiteKind::Normalize => "normalize(v) of a zero vector divides by zero; a vector whose squared length is denormal or overflows loses its direction",
            SiteKind::Length(_) => "the squared length underflows to a denormal or zero, or overflows to infinity",
            SiteKind::Pow => "pow(x, y) is undefined for x < 0, and for x = 0 with y <= 0",
            SiteKind::Sqrt => "sqrt(x) is undefined for x < 0",
            SiteKind::InverseSqrt => "inversesqrt(x) is undefined for x <= 0",
            SiteKind::Log(_) => "log(x) and log2(x) are undefined for x <= 0",
            SiteKind::InverseTrig(_) => "acos(x) and asin(x) are undefined for |x| > 1",
            SiteKind::Exp => "exp(x) overflows to infinity for x > 88.72",
            SiteKind::Exp2 => "exp2(x) overflows to infinity for x >= 128",
            SiteKind::Atan2 => "atan(y, x) is undefined for x = y = 0",
            SiteKind::Mod => "mod(x, y) divides by y: y = 0 gives a NaN",
        }
    }

    /// The site's condition in GLSL, on its parameters `a` (and `b`), of type `ty` (the first
    /// argument's); a `bool`.
    fn condition(self, ty: &GlType, ty_b: Option<&GlType>) -> String {
        let n = match ty {
            GlType::Vector(_, n) => *n,
            _ => 1,
        };
        // Component-wise `a OP c` reduced with any(): `a` a float or vector of `ty`.
        let any = |x: &str, op: &str, c: &str| -> String {
            if n == 1 {
                format!("( {x} {op} {c} )")
            } else {
                let f = match op {
                    "<" => "lessThan",
                    "<=" => "lessThanEqual",
                    ">" => "greaterThan",
                    ">=" => "greaterThanEqual",
                    _ => "equal",
                };
                format!("any ( {f} ( {x} , {ty} ( {c} ) ) )")
            }
        };
        // The largest component's magnitude of a vector (or the float itself).
        let max_abs = |x: &str| -> String {
            match n {
                1 => format!("abs ( {x} )"),
                2 => format!("max ( abs ( {x} . x ) , abs ( {x} . y ) )"),
                3 => format!("max ( max ( abs ( {x} . x ) , abs ( {x} . y ) ) , abs ( {x} . z ) )"),
                _ => format!("max ( max ( abs ( {x} . x ) , abs ( {x} . y ) ) , max ( abs ( {x} . z ) , abs ( {x} . w ) ) )"),
            }
        };
        // sqrt(FLT_MIN) and sqrt(FLT_MAX): below, the squared length is denormal or zero;
        // above, it overflows.
        const TINY: &str = "1.0842022e-19";
        const HUGE: &str = "1.8446743e19";
        match self {
            SiteKind::Divide | SiteKind::Mod => {
                let divisor_ty = ty_b.unwrap_or(ty);
                let m = match divisor_ty {
                    GlType::Vector(_, m) => *m,
                    _ => 1,
                };
                if m == 1 { "( b == 0.0 )".to_string() } else { format!("any ( equal ( b , {divisor_ty} ( 0.0 ) ) )") }
            }
            SiteKind::IntegerDivide(_) => {
                let divisor_ty = ty_b.unwrap_or(ty);
                let zero = if divisor_ty.scalar() == Some(Scalar::Uint) { "0u" } else { "0" };
                match divisor_ty {
                    GlType::Vector(_, _) => format!("any ( equal ( b , {divisor_ty} ( {zero} ) ) )"),
                    _ => format!("( b == {zero} )"),
                }
            }
            SiteKind::Normalize => format!("( {m} < {TINY} || {m} > {HUGE} )", m = max_abs("a")),
            SiteKind::Length(name) => {
                let v = if name == "distance" { "( a - b )".to_string() } else { "a".to_string() };
                format!("( ( {m} < {TINY} && {m} != 0.0 ) || {m} > {HUGE} )", m = max_abs(&v))
            }
            // x == 0 && y <= 0, component by component: |x| + max(y, 0) == 0.
            SiteKind::Pow => format!("( {} || {} )", any("a", "<", "0.0"), any(&format!("abs ( a ) + max ( b , {ty} ( 0.0 ) )"), "==", "0.0")),
            SiteKind::Sqrt => any("a", "<", "0.0"),
            SiteKind::InverseSqrt | SiteKind::Log(_) => any("a", "<=", "0.0"),
            SiteKind::InverseTrig(_) => any("abs ( a )", ">", "1.0"),
            SiteKind::Exp => any("a", ">", "88.72283"),
            SiteKind::Exp2 => any("a", ">=", "128.0"),
            SiteKind::Atan2 => any("abs ( a ) + abs ( b )", "==", "0.0"),
        }
    }
}

/// A float scalar or vector (the types the checks are written for).
fn float_type(t: Option<&GlType>) -> bool {
    matches!(t, Some(GlType::Scalar(Scalar::Float) | GlType::Vector(Scalar::Float, _)))
}

fn int_type(t: Option<&GlType>) -> bool {
    matches!(t, Some(GlType::Scalar(Scalar::Int | Scalar::Uint) | GlType::Vector(Scalar::Int | Scalar::Uint, _)))
}

/// The site expression `e` is, if any. `a /= b` is a site of its own (`/`).
pub(crate) fn site_kind(src: &StageSrc<'_>, e: ExprId) -> Option<SiteKind> {
    let ast = &src.parsed.ast;
    let ty = |x: ExprId| src.checked.ty(x);
    match ast.expr(e).kind {
        ExprKind::Binary(op @ (BinOp::Div | BinOp::Mod), l, r) | ExprKind::Assign { op: Some(op @ (BinOp::Div | BinOp::Mod)), lhs: l, rhs: r } => {
            if op == BinOp::Div && float_type(ty(l)) && float_type(ty(r)) {
                Some(SiteKind::Divide)
            } else if int_type(ty(l)) && int_type(ty(r)) {
                Some(SiteKind::IntegerDivide(op))
            } else {
                None
            }
        }
        ExprKind::Call { callee: Callee::Name(tok), args } => {
            if !matches!(src.checked.reference(e), Ref::BuiltinCall(_)) {
                return None;
            }
            let args = ast.list(args);
            let first = args.first().and_then(|&a| ty(a));
            if !args.iter().all(|&a| float_type(ty(a))) {
                return None;
            }
            let name = src.toks[tok as usize].text;
            let vector = matches!(first, Some(GlType::Vector(..)));
            Some(match (name, args.len()) {
                // normalize of a float is written by a helper (naga has none); its one
                // undefined value, normalize(0.0), is rare enough to leave unchecked.
                ("normalize", 1) if vector => SiteKind::Normalize,
                ("length", 1) => SiteKind::Length("length"),
                ("distance", 2) => SiteKind::Length("distance"),
                ("pow", 2) => SiteKind::Pow,
                ("sqrt", 1) => SiteKind::Sqrt,
                ("inversesqrt", 1) => SiteKind::InverseSqrt,
                ("log", 1) => SiteKind::Log("log"),
                ("log2", 1) => SiteKind::Log("log2"),
                ("acos", 1) => SiteKind::InverseTrig("acos"),
                ("asin", 1) => SiteKind::InverseTrig("asin"),
                ("exp", 1) => SiteKind::Exp,
                ("exp2", 1) => SiteKind::Exp2,
                ("atan", 2) => SiteKind::Atan2,
                ("mod", 2) => SiteKind::Mod,
                _ => return None,
            })
        }
        _ => None,
    }
}

/// The GLSL of a type for a parameter or a return (never a struct or array here).
fn type_text(t: &GlType) -> String {
    t.to_string()
}

/// Whether a float (or vector) holds a NaN or an infinity: its exponent bits all ones. Bits
/// rather than `isnan`/`isinf`, which a driver's optimiser may fold to false.
pub(crate) fn bad_functions() -> String {
    let mut out = String::from("bool glsl_run_site_bad ( float x ) { return ( floatBitsToUint ( x ) & 2139095040u ) == 2139095040u ; }\n");
    for n in 2..=4 {
        out.push_str(&format!(
            "bool glsl_run_site_bad ( vec{n} x ) {{ return any ( equal ( floatBitsToUint ( x ) & uvec{n} ( 2139095040u ) , uvec{n} ( 2139095040u ) ) ) ; }}\n"
        ));
    }
    out
}

/// The function that records one site's findings for the invocation: `slot` is the pixel
/// (`uint ( gl_FragCoord . y ) * width + uint ( gl_FragCoord . x )`) or the vertex.
pub(crate) fn note_function(fragment: bool) -> String {
    let slot = if fragment {
        "uint slot = uint ( gl_FragCoord . y ) * glsl_run_site_words [ 0 ] + uint ( gl_FragCoord . x ) ; uint base = glsl_run_site_words [ 4 ] ;"
    } else {
        "uint slot = uint ( gl_VertexIndex ) ; if ( slot >= glsl_run_site_words [ 2 ] ) { return ; } uint base = glsl_run_site_words [ 5 ] ;"
    };
    format!(
        "void {SITE_OR} ( uint word , uint bits ) {{ {SITE_WORDS} [ word ] = bits ; }}\n\
         void glsl_run_site_note ( uint site , bool origin , bool entered ) {{ if ( ! ( origin || entered ) ) {{ return ; }} {slot} \
         uint planes = glsl_run_site_words [ 3 ] ; uint word = base + slot * 2u * planes + site / 32u ; uint bit = 1u << ( site % 32u ) ; \
         if ( origin ) {{ {SITE_OR} ( word , bit ) ; }} if ( entered ) {{ {SITE_OR} ( word + planes , bit ) ; }} }}\n"
    )
}

/// The function standing for site `id`: parameters of the argument types, the user's
/// operation on them (returned unchanged; `folded`: the value GL folds it to, returned
/// instead), and the record.
pub(crate) fn site_function(id: u32, kind: SiteKind, args: &[&GlType], result: &GlType, folded: Option<&str>) -> String {
    let params: Vec<String> = args.iter().zip(["a", "b"]).map(|(t, n)| format!("{} {n}", type_text(t))).collect();
    let operation = match kind {
        SiteKind::Divide => "a / b".to_string(),
        // naga takes `%` between a vector and a scalar only with the scalar made a vector.
        SiteKind::IntegerDivide(op) => match (args[0], args.get(1)) {
            (GlType::Vector(..), Some(GlType::Scalar(_))) if op == BinOp::Mod => format!("a % {} ( b )", args[0]),
            (GlType::Scalar(_), Some(v @ GlType::Vector(..))) if op == BinOp::Mod => format!("{v} ( a ) % b"),
            _ => format!("a {} b", op.text()),
        },
        _ if args.len() == 2 => format!("{} ( a , b )", kind.what()),
        _ => format!("{} ( a )", kind.what()),
    };
    let operation = folded.map_or(operation, str::to_string);
    let floats = !matches!(kind, SiteKind::IntegerDivide(_));
    let entered = if floats {
        args.iter().zip(["a", "b"]).map(|(_, n)| format!("glsl_run_site_bad ( {n} )")).collect::<Vec<_>>().join(" || ")
    } else {
        "false".to_string()
    };
    let leaving = if floats { "|| ( ! entered && glsl_run_site_bad ( r ) )" } else { "" };
    format!(
        "{ret} glsl_run_site_{id} ( {params} ) {{ {ret} r = {operation} ; bool entered = {entered} ; bool origin = {cond} {leaving} ; glsl_run_site_note ( {id}u , origin , entered ) ; return r ; }}\n",
        ret = type_text(result),
        params = params.join(" , "),
        cond = kind.condition(args[0], args.get(1).copied()),
    )
}

/// A site for the report: where it is and what it is.
#[derive(Clone, Debug)]
pub(crate) struct FoundSite {
    pub expr: ExprId,
    pub kind: SiteKind,
}

/// Where a program may compute a NaN or an infinity: a call GLSL leaves undefined for some
/// arguments, a division, the lecture's half vector.
#[derive(Clone, Debug)]
pub struct Suspect {
    pub file: FileId,
    pub span: Span,
    /// What is written there: `pow`, `normalize`, `/`, `HalfVector`.
    pub what: String,
    /// When it is undefined.
    pub why: &'static str,
}

/// Why a call or operator may give a NaN or an infinity (GLSL leaves these undefined).
fn suspect_why(name: &str) -> Option<&'static str> {
    Some(match name {
        "pow" => SiteKind::Pow.why(),
        "normalize" => "normalize(v) of a zero vector divides by zero",
        "inversesqrt" => SiteKind::InverseSqrt.why(),
        "sqrt" => SiteKind::Sqrt.why(),
        "log" | "log2" => SiteKind::Log("log").why(),
        "acos" | "asin" => SiteKind::InverseTrig("acos").why(),
        "atan" => SiteKind::Atan2.why(),
        "/" => SiteKind::Divide.why(),
        "inverse" => "inverse(m) of a singular matrix is undefined",
        "HalfVector" | "halfVector" | "halfvector" | "half_vector" => {
            "the half vector normalize(l + v) has no direction when the light and view directions cancel"
        }
        _ => return None,
    })
}

pub(crate) fn suspects(srcs: &[StageSrc<'_>]) -> Vec<Suspect> {
    let mut out = Vec::new();
    for s in srcs {
        for (i, t) in s.toks.iter().enumerate() {
            let text: &str = t.text;
            let call = t.is_ident() && s.toks.get(i + 1).is_some_and(|n| n.is("("));
            let hit = match text {
                "/" | "/=" => Some("/"),
                "HalfVector" | "halfVector" | "halfvector" | "half_vector" => Some(text),
                _ if call => suspect_why(text).map(|_| text),
                _ => None,
            };
            if let Some(what) = hit
                && let Some(why) = suspect_why(what)
                && !out.iter().any(|o: &Suspect| o.span == t.span && o.file == s.file)
            {
                out.push(Suspect { file: s.file, span: t.span, what: what.to_string(), why });
            }
        }
    }
    out
}
