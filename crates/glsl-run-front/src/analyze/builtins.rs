//! GLSL's built-in functions (GLSL 4.10 chapter 8, and the compatibility profile's), each
//! signature with the version that introduced it, the stage it is limited to and whether only
//! the compatibility profile has it. Built once per process (the texture lookups apart, when a
//! program first calls one) from the table below, in GLSL's own notation with its generic
//! types expanded: `T` genType (float, vec2–4), `I` genIType, `U` genUType, `B` genBType, `D`
//! genDType, `V` a float vector (vec2–4), `IV`, `UV`, `BV` likewise, `M` every float matrix;
//! one letter stands for one size within a signature. Texture functions are generated per
//! sampler type.
//!
//! Where Mesa differs from the specification, the table follows Mesa (measured with real GL
//! on llvmpipe): the integer `abs`, `sign`, `min`, `max` and `clamp` compile from GLSL 1.10,
//! though GLSL adds them in 1.30.

use crate::source::Stage;
use crate::types::{Dim, GlType, SampleKind, SamplerType, Scalar};
use rustc_hash::FxHashMap;
use std::sync::OnceLock;

/// Signatures by function name.
type Table = FxHashMap<&'static str, Vec<Sig>>;

/// One overload of a built-in function.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Sig {
    pub params: Vec<GlType>,
    /// Bit `k`: parameter `k` is `out`.
    pub outs: u8,
    pub ret: GlType,
    /// First GLSL version that has it.
    pub since: u32,
    /// The stage it is limited to.
    pub stage: Option<Stage>,
    /// Only in the compatibility profile (and GLSL 1.10–1.30): the pre-1.30 texture names,
    /// `ftransform`.
    pub compat: bool,
}

/// A filtered lookup on an integer texture that glsl-run makes from gathers: GL reads the
/// nearest texel (an integer texture is complete only with nearest filtering), which is one of
/// the four a gather of the same coordinate returns, chosen by the coordinate's fraction
/// (`print.rs`, `glsl_run_nearest`), at the base level, with the sampler's wrapping. WGSL
/// gathers 2D textures (arrays too, and the 2D textures standing for 1D arrays and rectangles),
/// not 1D, 3D or cube ones. The result: the projective coordinate's size, if any, and where the
/// offset argument is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct NearestLookup {
    pub proj: Option<u8>,
    pub offset_at: Option<usize>,
}

pub(crate) fn integer_nearest(name: &str, arg_types: &[Option<&GlType>]) -> Option<NearestLookup> {
    let Some(Some(GlType::Sampler(st))) = arg_types.first() else { return None };
    let integer = matches!(st.kind, SampleKind::Int | SampleKind::Uint) && !st.multisampled;
    let gathered = matches!(st.dim, Dim::D2 | Dim::Rect) || st.dim == Dim::D1 && st.array;
    if !integer || !gathered {
        return None;
    }
    let base = name.strip_prefix("texture")?;
    let (proj, rest) = match base.strip_prefix("Proj") {
        Some(r) => (true, r),
        None => (false, base),
    };
    let offset = rest.ends_with("Offset");
    let rest = rest.strip_suffix("Offset").unwrap_or(rest);
    let offset_at = match rest {
        "" => offset.then_some(2),
        "Lod" => offset.then_some(3),
        "Grad" => offset.then_some(4),
        _ => return None,
    };
    let proj = if proj {
        match arg_types.get(1) {
            Some(Some(GlType::Vector(_, n @ (3 | 4)))) => Some(*n),
            _ => return None,
        }
    } else {
        None
    };
    Some(NearestLookup { proj, offset_at })
}

/// Built-in functions by name, but the texture lookups: the table below and the matrix
/// functions.
fn general() -> &'static Table {
    static GENERAL: OnceLock<Table> = OnceLock::new();
    GENERAL.get_or_init(build)
}

/// The texture lookups (and queries) by name, built apart from [`general`]: most programs call
/// none, and they are most of the signatures.
fn lookups() -> &'static Table {
    static LOOKUPS: OnceLock<Table> = OnceLock::new();
    LOOKUPS.get_or_init(|| {
        let mut t = Table::default();
        textures(&mut t);
        t
    })
}

/// A name of the texture lookups' table: every one of theirs starts so, and no other built-in
/// function's does.
fn is_lookup_name(name: &str) -> bool {
    name.starts_with("texture") || name.starts_with("texel") || name.starts_with("shadow")
}

/// Both tables (for the tests that go through every overload).
#[cfg(test)]
pub(crate) fn functions() -> impl Iterator<Item = (&'static str, &'static [Sig])> {
    general().iter().chain(lookups().iter()).map(|(name, sigs)| (*name, sigs.as_slice()))
}

/// The signatures of `name`, if it is a built-in function.
pub(crate) fn lookup(name: &str) -> Option<&'static [Sig]> {
    let table = if is_lookup_name(name) { lookups() } else { general() };
    table.get(name).map(Vec::as_slice)
}

/// The table: `since stage? compat? RET name(PARAMS)` per line.
const TABLE: &str = "
110 T radians(T)
110 T degrees(T)
110 T sin(T)
110 T cos(T)
110 T tan(T)
110 T asin(T)
110 T acos(T)
110 T atan(T, T)
110 T atan(T)
130 T sinh(T)
130 T cosh(T)
130 T tanh(T)
130 T asinh(T)
130 T acosh(T)
130 T atanh(T)
110 T pow(T, T)
110 T exp(T)
110 T log(T)
110 T exp2(T)
110 T log2(T)
110 T sqrt(T)
400 D sqrt(D)
110 T inversesqrt(T)
400 D inversesqrt(D)
110 T abs(T)
110 I abs(I)
400 D abs(D)
110 T sign(T)
110 I sign(I)
400 D sign(D)
110 T floor(T)
400 D floor(D)
130 T trunc(T)
400 D trunc(D)
130 T round(T)
400 D round(D)
130 T roundEven(T)
400 D roundEven(D)
110 T ceil(T)
400 D ceil(D)
110 T fract(T)
400 D fract(D)
110 T mod(T, float)
110 T mod(T, T)
400 D mod(D, double)
400 D mod(D, D)
130 T modf(T, out T)
400 D modf(D, out D)
110 T min(T, T)
110 T min(T, float)
110 I min(I, I)
110 I min(I, int)
130 U min(U, U)
130 U min(U, uint)
400 D min(D, D)
400 D min(D, double)
110 T max(T, T)
110 T max(T, float)
110 I max(I, I)
110 I max(I, int)
130 U max(U, U)
130 U max(U, uint)
400 D max(D, D)
400 D max(D, double)
110 T clamp(T, T, T)
110 T clamp(T, float, float)
110 I clamp(I, I, I)
110 I clamp(I, int, int)
130 U clamp(U, U, U)
130 U clamp(U, uint, uint)
400 D clamp(D, D, D)
400 D clamp(D, double, double)
110 T mix(T, T, T)
110 T mix(T, T, float)
130 T mix(T, T, B)
400 D mix(D, D, D)
400 D mix(D, D, double)
400 D mix(D, D, B)
110 T step(T, T)
110 T step(float, T)
110 T smoothstep(T, T, T)
110 T smoothstep(float, float, T)
130 B isnan(T)
130 B isinf(T)
400 B isnan(D)
400 B isinf(D)
330 I floatBitsToInt(T)
330 U floatBitsToUint(T)
330 T intBitsToFloat(I)
330 T uintBitsToFloat(U)
400 T fma(T, T, T)
400 D fma(D, D, D)
400 T frexp(T, out I)
400 T ldexp(T, I)
400 uint packUnorm2x16(vec2)
400 uint packUnorm4x8(vec4)
400 uint packSnorm4x8(vec4)
400 vec2 unpackUnorm2x16(uint)
400 vec4 unpackUnorm4x8(uint)
400 vec4 unpackSnorm4x8(uint)
400 double packDouble2x32(uvec2)
400 uvec2 unpackDouble2x32(double)
110 float length(T)
400 double length(D)
110 float distance(T, T)
400 double distance(D, D)
110 float dot(T, T)
400 double dot(D, D)
110 vec3 cross(vec3, vec3)
400 dvec3 cross(dvec3, dvec3)
110 T normalize(T)
400 D normalize(D)
110 vs compat vec4 ftransform()
110 T faceforward(T, T, T)
400 D faceforward(D, D, D)
110 T reflect(T, T)
400 D reflect(D, D)
110 T refract(T, T, float)
400 D refract(D, D, double)
110 BV lessThan(V, V)
110 BV lessThan(IV, IV)
130 BV lessThan(UV, UV)
110 BV lessThanEqual(V, V)
110 BV lessThanEqual(IV, IV)
130 BV lessThanEqual(UV, UV)
110 BV greaterThan(V, V)
110 BV greaterThan(IV, IV)
130 BV greaterThan(UV, UV)
110 BV greaterThanEqual(V, V)
110 BV greaterThanEqual(IV, IV)
130 BV greaterThanEqual(UV, UV)
110 BV equal(V, V)
110 BV equal(IV, IV)
130 BV equal(UV, UV)
110 BV equal(BV, BV)
110 BV notEqual(V, V)
110 BV notEqual(IV, IV)
130 BV notEqual(UV, UV)
110 BV notEqual(BV, BV)
110 bool any(BV)
110 bool all(BV)
110 BV not(BV)
400 U uaddCarry(U, U, out U)
400 U usubBorrow(U, U, out U)
400 void umulExtended(U, U, out U, out U)
400 void imulExtended(I, I, out I, out I)
400 I bitfieldExtract(I, int, int)
400 U bitfieldExtract(U, int, int)
400 I bitfieldInsert(I, I, int, int)
400 U bitfieldInsert(U, U, int, int)
400 I bitfieldReverse(I)
400 U bitfieldReverse(U)
400 I bitCount(I)
400 I bitCount(U)
400 I findLSB(I)
400 I findLSB(U)
400 I findMSB(I)
400 I findMSB(U)
110 fs T dFdx(T)
110 fs T dFdy(T)
110 fs T fwidth(T)
400 fs T interpolateAtCentroid(T)
400 fs T interpolateAtSample(T, int)
400 fs T interpolateAtOffset(T, vec2)
110 float noise1(T)
110 vec2 noise2(T)
110 vec3 noise3(T)
110 vec4 noise4(T)
";

fn scalar_ty(s: Scalar) -> GlType {
    GlType::Scalar(s)
}

fn vec_of(s: Scalar, n: u8) -> GlType {
    if n == 1 { scalar_ty(s) } else { GlType::Vector(s, n) }
}

/// A type in the table's notation at size `n` (1–4 for the generic letters).
fn table_type(word: &str, n: u8) -> Option<GlType> {
    Some(match word {
        "T" => vec_of(Scalar::Float, n),
        "I" => vec_of(Scalar::Int, n),
        "U" => vec_of(Scalar::Uint, n),
        "B" => vec_of(Scalar::Bool, n),
        "D" => vec_of(Scalar::Double, n),
        "V" => GlType::Vector(Scalar::Float, n),
        "IV" => GlType::Vector(Scalar::Int, n),
        "UV" => GlType::Vector(Scalar::Uint, n),
        "BV" => GlType::Vector(Scalar::Bool, n),
        w => GlType::from_keyword(w)?,
    })
}

fn build() -> Table {
    // Room for the table's hundred or so names: the map is not regrown as it fills.
    let mut t = Table::with_capacity_and_hasher(100, Default::default());
    for line in TABLE.lines().map(str::trim).filter(|l| !l.is_empty()) {
        // Slices of the table itself, whose words are one space apart: the names are
        // `'static` as they are, not copied.
        let Some((since, mut rest)) = line.split_once(' ') else { continue };
        let since: u32 = since.parse().unwrap_or(110);
        let mut stage = None;
        let mut compat = false;
        loop {
            let (word, after) = rest.split_once(' ').unwrap_or((rest, ""));
            match word {
                "vs" => stage = Some(Stage::Vertex),
                "fs" => stage = Some(Stage::Fragment),
                "compat" => compat = true,
                _ => break,
            }
            rest = after;
        }
        let Some((head, params)) = rest.split_once('(') else { continue };
        let Some((ret, name)) = head.trim().rsplit_once(' ') else { continue };
        let params: smallvec::SmallVec<[(bool, &str); 4]> = params
            .trim_end_matches(')')
            .split(',')
            .map(str::trim)
            .filter(|p| !p.is_empty())
            .map(|p| match p.strip_prefix("out ") {
                Some(q) => (true, q.trim()),
                None => (false, p),
            })
            .collect();
        let generic = |w: &str| matches!(w, "T" | "I" | "U" | "B" | "D" | "V" | "IV" | "UV" | "BV");
        let any_generic = generic(ret) || params.iter().any(|(_, p)| generic(p));
        let only_vectors = [ret].iter().chain(params.iter().map(|(_, p)| p)).any(|w| matches!(*w, "V" | "IV" | "UV" | "BV"));
        let sizes: &[u8] = if !any_generic {
            &[1]
        } else if only_vectors {
            &[2, 3, 4]
        } else {
            &[1, 2, 3, 4]
        };
        let name: &'static str = name.trim();
        for &n in sizes {
            let Some(ret) = table_type(ret, n) else { continue };
            let mut ps = Vec::with_capacity(params.len());
            let mut outs = 0u8;
            for (k, (out, p)) in params.iter().enumerate() {
                let Some(ty) = table_type(p, n) else { continue };
                if *out {
                    outs |= 1 << k;
                }
                ps.push(ty);
            }
            // Room for the line's other sizes too (one growth of the list, not one per size).
            let list = t.entry(name).or_default();
            list.reserve(sizes.len());
            list.push(Sig { params: ps, outs, ret, since, stage, compat });
        }
    }
    matrices(&mut t);
    t
}

fn add(t: &mut Table, name: &'static str, params: Vec<GlType>, ret: GlType, since: u32, stage: Option<Stage>, compat: bool) {
    t.entry(name).or_default().push(Sig { params, outs: 0, ret, since, stage, compat });
}

fn matrices(t: &mut Table) {
    let mat = |c: u8, r: u8| GlType::Matrix { cols: c, rows: r, double: false };
    for c in 2..=4u8 {
        for r in 2..=4u8 {
            let since = if c == r { 110 } else { 120 };
            add(t, "matrixCompMult", vec![mat(c, r), mat(c, r)], mat(c, r), since, None, false);
            // outerProduct(c, r): `c` the column, `r` the row: a matrix of r.len() columns.
            add(t, "outerProduct", vec![GlType::Vector(Scalar::Float, r), GlType::Vector(Scalar::Float, c)], mat(c, r), 120, None, false);
            add(t, "transpose", vec![mat(c, r)], mat(r, c), 120, None, false);
        }
        // GLSL 1.50 section 8.5; Mesa has it from 1.20, as `inverse` (1.40) is not.
        add(t, "determinant", vec![mat(c, c)], GlType::FLOAT, 120, None, false);
        add(t, "inverse", vec![mat(c, c)], mat(c, c), 140, None, false);
    }
}

/// The coordinate components a sampler's lookups take (array layer included, shadow
/// reference not), and the size `textureSize` gives.
fn coord_size(s: &SamplerType) -> u8 {
    let base = match s.dim {
        Dim::D1 => 1,
        Dim::D2 | Dim::Rect => 2,
        Dim::D3 | Dim::Cube => 3,
    };
    base + u8::from(s.array)
}

fn size_size(s: &SamplerType) -> u8 {
    let base = match s.dim {
        Dim::D1 => 1,
        Dim::D2 | Dim::Cube | Dim::Rect => 2,
        Dim::D3 => 3,
    };
    base + u8::from(s.array)
}

/// The components of a lookup's offset, of its gradients (`textureGrad`) and of
/// `textureQueryLod`'s coordinate: a cube's gradients are 3D (cubes take no offset).
fn offset_size(s: &SamplerType) -> u8 {
    match s.dim {
        Dim::D1 => 1,
        Dim::D2 | Dim::Rect => 2,
        Dim::D3 | Dim::Cube => 3,
    }
}

/// Every sampler type a keyword names (supported or not: the declaration reports those).
fn sampler_types() -> Vec<(String, SamplerType)> {
    let mut out = Vec::new();
    for prefix in ["", "i", "u"] {
        for dim in ["1D", "1DArray", "2D", "2DArray", "2DMS", "3D", "Cube", "CubeArray"] {
            for shadow in ["", "Shadow"] {
                let k = format!("{prefix}sampler{dim}{shadow}");
                let st = match GlType::sampler_from_keyword(&k) {
                    Some(Ok(s)) => s,
                    Some(Err(_)) => {
                        // Declarations of these are refused with a reason; their lookups still
                        // type-check so that the reason is the one error shown.
                        let kind = match (prefix, shadow) {
                            (_, "Shadow") => SampleKind::Depth,
                            ("i", _) => SampleKind::Int,
                            ("u", _) => SampleKind::Uint,
                            _ => SampleKind::Float,
                        };
                        let (d, array) = match dim {
                            "1D" => (Dim::D1, false),
                            "1DArray" => (Dim::D1, true),
                            "2D" | "2DMS" => (Dim::D2, false),
                            "2DArray" => (Dim::D2, true),
                            "3D" => (Dim::D3, false),
                            "Cube" => (Dim::Cube, false),
                            _ => (Dim::Cube, true),
                        };
                        SamplerType { kind, dim: d, array, multisampled: dim == "2DMS" }
                    }
                    None => continue,
                };
                out.push((k, st));
            }
        }
    }
    out
}

fn textures(t: &mut Table) {
    let f = |n: u8| vec_of(Scalar::Float, n);
    let i = |n: u8| vec_of(Scalar::Int, n);
    for (keyword, s) in sampler_types() {
        // GLSL 1.30's lookup functions, from the version the sampler type exists in.
        let since = [130, 140, 150, 330, 400].into_iter().find(|&v| GlType::is_type_keyword(&keyword, v)).unwrap_or(400);
        let st = GlType::Sampler(s);
        let shadow = s.kind == SampleKind::Depth;
        let texel = match s.kind {
            SampleKind::Float | SampleKind::Depth => GlType::Vector(Scalar::Float, 4),
            SampleKind::Int => GlType::Vector(Scalar::Int, 4),
            SampleKind::Uint => GlType::Vector(Scalar::Uint, 4),
        };
        let result = if shadow { GlType::FLOAT } else { texel.clone() };
        let n = coord_size(&s);
        let fs = Some(Stage::Fragment);
        if s.multisampled {
            add(t, "textureSize", vec![st.clone()], i(size_size(&s)), 150, None, false);
            add(t, "texelFetch", vec![st.clone(), i(2), GlType::INT], texel.clone(), 150, None, false);
            continue;
        }
        add(t, "textureSize", vec![st.clone(), GlType::INT], i(size_size(&s)), since, None, false);
        // The lookup coordinate: shadow samplers append the reference, except cube arrays
        // (their reference is a separate argument).
        let cube_array_shadow = shadow && s.dim == Dim::Cube && s.array;
        let two_d_array_shadow = shadow && s.array && s.dim == Dim::D2;
        // A 1D shadow coordinate is a vec3 (its second component unused, GLSL 1.30 section 8.7).
        let p = if shadow && s.dim == Dim::D1 && !s.array {
            f(3)
        } else if shadow && !cube_array_shadow {
            f(n + 1)
        } else {
            f(n)
        };
        if cube_array_shadow {
            add(t, "texture", vec![st.clone(), f(4), GlType::FLOAT], result.clone(), 400, None, false);
        } else {
            add(t, "texture", vec![st.clone(), p.clone()], result.clone(), since, None, false);
            // No bias for sampler2DArrayShadow (GLSL 4.10 section 8.9.2 lists none);
            // sampler1DArrayShadow has one.
            if !two_d_array_shadow {
                add(t, "texture", vec![st.clone(), p.clone(), GlType::FLOAT], result.clone(), since, fs, false);
            }
        }
        let projectable = !s.array && s.dim != Dim::Cube;
        if projectable {
            let proj = if shadow || s.dim == Dim::D3 { vec![f(4)] } else { vec![f(n + 1), f(4)] };
            for pp in proj {
                add(t, "textureProj", vec![st.clone(), pp.clone()], result.clone(), since, None, false);
                add(t, "textureProj", vec![st.clone(), pp.clone(), GlType::FLOAT], result.clone(), since, fs, false);
                add(t, "textureProjLod", vec![st.clone(), pp.clone(), GlType::FLOAT], result.clone(), since, None, false);
                add(t, "textureProjGrad", vec![st.clone(), pp.clone(), f(offset_size(&s)), f(offset_size(&s))], result.clone(), since, None, false);
                if s.dim != Dim::Cube {
                    let o = i(offset_size(&s));
                    add(t, "textureProjOffset", vec![st.clone(), pp.clone(), o.clone()], result.clone(), since, None, false);
                    add(t, "textureProjOffset", vec![st.clone(), pp.clone(), o.clone(), GlType::FLOAT], result.clone(), since, fs, false);
                    add(t, "textureProjLodOffset", vec![st.clone(), pp.clone(), GlType::FLOAT, o.clone()], result.clone(), since, None, false);
                    add(
                        t,
                        "textureProjGradOffset",
                        vec![st.clone(), pp.clone(), f(offset_size(&s)), f(offset_size(&s)), o],
                        result.clone(),
                        since,
                        None,
                        false,
                    );
                }
            }
        }
        if !(cube_array_shadow || shadow && s.array && s.dim == Dim::D2 || shadow && s.dim == Dim::Cube) {
            add(t, "textureLod", vec![st.clone(), p.clone(), GlType::FLOAT], result.clone(), since, None, false);
        }
        if !cube_array_shadow {
            add(t, "textureGrad", vec![st.clone(), p.clone(), f(offset_size(&s)), f(offset_size(&s))], result.clone(), since, None, false);
        }
        if s.dim != Dim::Cube {
            let o = i(offset_size(&s));
            add(t, "textureOffset", vec![st.clone(), p.clone(), o.clone()], result.clone(), since, None, false);
            if !two_d_array_shadow {
                add(t, "textureOffset", vec![st.clone(), p.clone(), o.clone(), GlType::FLOAT], result.clone(), since, fs, false);
            }
            if !two_d_array_shadow {
                add(t, "textureLodOffset", vec![st.clone(), p.clone(), GlType::FLOAT, o.clone()], result.clone(), since, None, false);
            }
            add(t, "textureGradOffset", vec![st.clone(), p.clone(), f(offset_size(&s)), f(offset_size(&s)), o.clone()], result.clone(), since, None, false);
            if !shadow {
                add(t, "texelFetch", vec![st.clone(), i(n), GlType::INT], texel.clone(), since, None, false);
                add(t, "texelFetchOffset", vec![st.clone(), i(n), GlType::INT, o], texel.clone(), since, None, false);
            }
        }
        if s.dim == Dim::D2 || s.dim == Dim::Cube {
            // GLSL 4.00 section 8.7 (texture gather): the four texels bilinear filtering would
            // read, one component of each (`comp`, 0 unless given), or each compared with `refZ`.
            let gathered = if shadow { GlType::Vector(Scalar::Float, 4) } else { texel.clone() };
            let with_ref = |mut v: Vec<GlType>| {
                if shadow {
                    v.push(GlType::FLOAT);
                }
                v
            };
            add(t, "textureGather", with_ref(vec![st.clone(), f(n)]), gathered.clone(), 400, None, false);
            if !shadow {
                add(t, "textureGather", vec![st.clone(), f(n), GlType::INT], gathered.clone(), 400, None, false);
            }
            if s.dim == Dim::D2 {
                let mut offset = with_ref(vec![st.clone(), f(n)]);
                offset.push(i(2));
                add(t, "textureGatherOffset", offset.clone(), gathered.clone(), 400, None, false);
                if !shadow {
                    offset.push(GlType::INT);
                    add(t, "textureGatherOffset", offset, gathered.clone(), 400, None, false);
                }
                // One offset per texel, a constant array of four.
                let mut offsets = with_ref(vec![st.clone(), f(n)]);
                offsets.push(GlType::Array(Box::new(i(2)), 4));
                add(t, "textureGatherOffsets", offsets.clone(), gathered.clone(), 400, None, false);
                if !shadow {
                    offsets.push(GlType::INT);
                    add(t, "textureGatherOffsets", offsets, gathered.clone(), 400, None, false);
                }
            }
        }
        add(t, "textureQueryLod", vec![st.clone(), f(offset_size(&s))], f(2), 400, fs, false);
    }
    rect_textures(t);
    array_extension_textures(t);
    legacy_textures(t);
}

/// GL_EXT_texture_array's lookups (`check.rs` asks for the extension): each returns a `vec4`
/// (a compared lookup's result in every component but the last, 1); the bias forms in the
/// fragment stage (`shadow2DArray` too, which has no level form), the level forms in the
/// vertex stage (as GLSL 1.10's `*Lod`).
fn array_extension_textures(t: &mut Table) {
    let f = |n: u8| vec_of(Scalar::Float, n);
    let v4 = GlType::Vector(Scalar::Float, 4);
    let array = |dim: Dim, kind: SampleKind| GlType::Sampler(SamplerType { kind, dim, array: true, multisampled: false });
    let fs = Some(Stage::Fragment);
    let vs = Some(Stage::Vertex);
    let families: [(&'static str, &'static str, Dim, SampleKind, u8); 3] = [
        ("texture1DArray", "texture1DArrayLod", Dim::D1, SampleKind::Float, 2),
        ("texture2DArray", "texture2DArrayLod", Dim::D2, SampleKind::Float, 3),
        ("shadow1DArray", "shadow1DArrayLod", Dim::D1, SampleKind::Depth, 3),
    ];
    for (name, lod, dim, kind, n) in families {
        let s = array(dim, kind);
        add(t, name, vec![s.clone(), f(n)], v4.clone(), 110, None, false);
        add(t, name, vec![s.clone(), f(n), GlType::FLOAT], v4.clone(), 110, fs, false);
        add(t, lod, vec![s.clone(), f(n), GlType::FLOAT], v4.clone(), 110, vs, false);
    }
    add(t, "shadow2DArray", vec![array(Dim::D2, SampleKind::Depth), f(4)], v4.clone(), 110, None, false);
    add(t, "shadow2DArray", vec![array(Dim::D2, SampleKind::Depth), f(4), GlType::FLOAT], v4, 110, fs, false);
}

/// The lookups of rectangle textures (GLSL 1.40 section 8.7; GL_ARB_texture_rectangle's
/// `texture2DRect*` and `shadow2DRect*`): one level, so no level, bias or level query, and
/// `textureSize` and `texelFetch` without a level.
fn rect_textures(t: &mut Table) {
    let f = |n: u8| vec_of(Scalar::Float, n);
    let i = |n: u8| vec_of(Scalar::Int, n);
    let v4 = GlType::Vector(Scalar::Float, 4);
    for kind in [SampleKind::Float, SampleKind::Int, SampleKind::Uint, SampleKind::Depth] {
        let s = SamplerType { kind, dim: Dim::Rect, array: false, multisampled: false };
        let st = GlType::Sampler(s);
        let shadow = kind == SampleKind::Depth;
        // Integer rectangle samplers came with GLSL 1.40; the others with the extension.
        let since = if matches!(kind, SampleKind::Int | SampleKind::Uint) { 140 } else { 110 };
        let texel = match kind {
            SampleKind::Int => GlType::Vector(Scalar::Int, 4),
            SampleKind::Uint => GlType::Vector(Scalar::Uint, 4),
            _ => v4.clone(),
        };
        let result = if shadow { GlType::FLOAT } else { texel.clone() };
        let p = if shadow { f(3) } else { f(2) };
        // GLSL 1.30's lookup functions take them from 1.30 (Mesa; GLSL 1.40 has them core).
        let modern = since.max(130);
        add(t, "textureSize", vec![st.clone()], i(2), modern, None, false);
        add(t, "texture", vec![st.clone(), p.clone()], result.clone(), modern, None, false);
        add(t, "textureOffset", vec![st.clone(), p.clone(), i(2)], result.clone(), modern, None, false);
        add(t, "textureGrad", vec![st.clone(), p.clone(), f(2), f(2)], result.clone(), modern, None, false);
        add(t, "textureGradOffset", vec![st.clone(), p.clone(), f(2), f(2), i(2)], result.clone(), modern, None, false);
        let projs = if shadow { vec![f(4)] } else { vec![f(3), f(4)] };
        for pp in projs {
            add(t, "textureProj", vec![st.clone(), pp.clone()], result.clone(), modern, None, false);
            add(t, "textureProjOffset", vec![st.clone(), pp.clone(), i(2)], result.clone(), modern, None, false);
            add(t, "textureProjGrad", vec![st.clone(), pp.clone(), f(2), f(2)], result.clone(), modern, None, false);
            add(t, "textureProjGradOffset", vec![st.clone(), pp.clone(), f(2), f(2), i(2)], result.clone(), modern, None, false);
            // GL_ARB_shader_texture_lod's gradient forms (`check.rs` asks for the extension).
            if kind == SampleKind::Float {
                add(t, "texture2DRectProj", vec![st.clone(), pp.clone()], v4.clone(), 110, None, false);
                add(t, "texture2DRectProjGradARB", vec![st.clone(), pp.clone(), f(2), f(2)], v4.clone(), 110, None, false);
            }
            if shadow {
                add(t, "shadow2DRectProj", vec![st.clone(), pp.clone()], v4.clone(), 110, None, false);
                add(t, "shadow2DRectProjGradARB", vec![st.clone(), pp.clone(), f(2), f(2)], v4.clone(), 110, None, false);
            }
        }
        if shadow {
            add(t, "shadow2DRect", vec![st.clone(), f(3)], v4.clone(), 110, None, false);
            add(t, "shadow2DRectGradARB", vec![st.clone(), f(3), f(2), f(2)], v4.clone(), 110, None, false);
            add(t, "textureGather", vec![st.clone(), f(2), GlType::FLOAT], v4.clone(), 400, None, false);
            add(t, "textureGatherOffset", vec![st.clone(), f(2), GlType::FLOAT, i(2)], v4.clone(), 400, None, false);
            add(t, "textureGatherOffsets", vec![st.clone(), f(2), GlType::FLOAT, GlType::Array(Box::new(i(2)), 4)], v4.clone(), 400, None, false);
        } else {
            add(t, "texelFetch", vec![st.clone(), i(2)], texel.clone(), modern, None, false);
            add(t, "texelFetchOffset", vec![st.clone(), i(2), i(2)], texel.clone(), modern, None, false);
            add(t, "textureGather", vec![st.clone(), f(2)], texel.clone(), 400, None, false);
            add(t, "textureGather", vec![st.clone(), f(2), GlType::INT], texel.clone(), 400, None, false);
            add(t, "textureGatherOffset", vec![st.clone(), f(2), i(2)], texel.clone(), 400, None, false);
            add(t, "textureGatherOffset", vec![st.clone(), f(2), i(2), GlType::INT], texel.clone(), 400, None, false);
            add(t, "textureGatherOffsets", vec![st.clone(), f(2), GlType::Array(Box::new(i(2)), 4)], texel.clone(), 400, None, false);
            add(t, "textureGatherOffsets", vec![st.clone(), f(2), GlType::Array(Box::new(i(2)), 4), GlType::INT], texel.clone(), 400, None, false);
        }
        if kind == SampleKind::Float {
            add(t, "texture2DRect", vec![st.clone(), f(2)], v4.clone(), 110, None, false);
            add(t, "texture2DRectGradARB", vec![st.clone(), f(2), f(2), f(2)], v4.clone(), 110, None, false);
        }
    }
}

/// The GLSL 1.10–1.20 texture functions (compatibility only from 1.40 on).
fn legacy_textures(t: &mut Table) {
    let f = |n: u8| vec_of(Scalar::Float, n);
    let v4 = GlType::Vector(Scalar::Float, 4);
    // `sampler1DShadow` is refused where it is declared (WebGPU has no 1D depth textures); its
    // lookups still type-check, so that the declaration's reason is the one error shown.
    let sampler = |k: &str| match GlType::sampler_from_keyword(k) {
        Some(Ok(s)) => GlType::Sampler(s),
        _ => GlType::Sampler(SamplerType { kind: SampleKind::Depth, dim: Dim::D1, array: false, multisampled: false }),
    };
    let fs = Some(Stage::Fragment);
    let vs = Some(Stage::Vertex);
    // (name, sampler, coordinate sizes, takes a bias (fragment) / a lod (vertex in 1.10))
    let families: [(&'static str, &str, &[u8]); 4] =
        [("1D", "sampler1D", &[1]), ("2D", "sampler2D", &[2]), ("3D", "sampler3D", &[3]), ("Cube", "samplerCube", &[3])];
    for (suffix, skw, sizes) in families {
        let s = sampler(skw);
        let name: &'static str = Box::leak(format!("texture{suffix}").into_boxed_str());
        let lod: &'static str = Box::leak(format!("texture{suffix}Lod").into_boxed_str());
        for &n in sizes {
            add(t, name, vec![s.clone(), f(n)], v4.clone(), 110, None, true);
            add(t, name, vec![s.clone(), f(n), GlType::FLOAT], v4.clone(), 110, fs, true);
            add(t, lod, vec![s.clone(), f(n), GlType::FLOAT], v4.clone(), 110, vs, true);
        }
        if suffix != "Cube" {
            let proj: &'static str = Box::leak(format!("texture{suffix}Proj").into_boxed_str());
            let proj_lod: &'static str = Box::leak(format!("texture{suffix}ProjLod").into_boxed_str());
            let proj_sizes: &[u8] = if suffix == "3D" {
                &[4]
            } else if suffix == "1D" {
                &[2, 4]
            } else {
                &[3, 4]
            };
            for &n in proj_sizes {
                add(t, proj, vec![s.clone(), f(n)], v4.clone(), 110, None, true);
                add(t, proj, vec![s.clone(), f(n), GlType::FLOAT], v4.clone(), 110, fs, true);
                add(t, proj_lod, vec![s.clone(), f(n), GlType::FLOAT], v4.clone(), 110, vs, true);
            }
        }
    }
    for (suffix, skw) in [("1D", "sampler1DShadow"), ("2D", "sampler2DShadow")] {
        let s = sampler(skw);
        let name: &'static str = Box::leak(format!("shadow{suffix}").into_boxed_str());
        let proj: &'static str = Box::leak(format!("shadow{suffix}Proj").into_boxed_str());
        let lod: &'static str = Box::leak(format!("shadow{suffix}Lod").into_boxed_str());
        let proj_lod: &'static str = Box::leak(format!("shadow{suffix}ProjLod").into_boxed_str());
        add(t, name, vec![s.clone(), f(3)], v4.clone(), 110, None, true);
        add(t, name, vec![s.clone(), f(3), GlType::FLOAT], v4.clone(), 110, fs, true);
        add(t, proj, vec![s.clone(), f(4)], v4.clone(), 110, None, true);
        add(t, proj, vec![s.clone(), f(4), GlType::FLOAT], v4.clone(), 110, fs, true);
        add(t, lod, vec![s.clone(), f(3), GlType::FLOAT], v4.clone(), 110, vs, true);
        add(t, proj_lod, vec![s.clone(), f(4), GlType::FLOAT], v4.clone(), 110, vs, true);
    }
    // ARB_shader_texture_lod's gradient lookup (only where the extension is enabled: checked at
    // the call), and texture2DLod in the fragment stage, as course shaders use it.
    let s2 = sampler("sampler2D");
    add(t, "texture2DGradARB", vec![s2.clone(), f(2), f(2), f(2)], v4.clone(), 110, None, true);
    for n in [3, 4] {
        add(t, "texture2DProjGradARB", vec![s2.clone(), f(n), f(2), f(2)], v4.clone(), 110, None, true);
    }
    add(t, "texture1DGradARB", vec![sampler("sampler1D"), GlType::FLOAT, GlType::FLOAT, GlType::FLOAT], v4.clone(), 110, None, true);
    add(t, "texture3DGradARB", vec![sampler("sampler3D"), f(3), f(3), f(3)], v4.clone(), 110, None, true);
    add(t, "texture3DProjGradARB", vec![sampler("sampler3D"), f(4), f(3), f(3)], v4.clone(), 110, None, true);
    add(t, "textureCubeGradARB", vec![sampler("samplerCube"), f(3), f(3), f(3)], v4.clone(), 110, None, true);
    add(t, "shadow2DGradARB", vec![sampler("sampler2DShadow"), f(3), f(2), f(2)], v4.clone(), 110, None, true);
    add(t, "shadow2DProjGradARB", vec![sampler("sampler2DShadow"), f(4), f(2), f(2)], v4.clone(), 110, None, true);
    add(t, "texture2DLod", vec![s2, f(2), GlType::FLOAT], v4, 110, fs, true);
}

#[cfg(test)]
mod every_builtin;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generic_signatures_expand() {
        let pow = lookup("pow").map(|s| s.len());
        assert_eq!(pow, Some(4));
        let min = lookup("min").unwrap_or_default();
        assert!(min.iter().any(|s| s.params == [GlType::Vector(Scalar::Int, 3), GlType::INT] && s.since == 110));
        assert!(min.iter().any(|s| s.params == [GlType::Vector(Scalar::Uint, 3), GlType::Scalar(Scalar::Uint)] && s.since == 130));
        let modf = lookup("modf").unwrap_or_default();
        assert_eq!(modf[0].outs, 0b10);
        let lt = lookup("lessThan").unwrap_or_default();
        assert!(lt.iter().all(|s| matches!(s.ret, GlType::Vector(Scalar::Bool, _))));
        let tex = lookup("texture").unwrap_or_default();
        assert!(tex.iter().any(|s| matches!(&s.params[0], GlType::Sampler(st) if st.dim == Dim::D2 && st.kind == SampleKind::Depth)
            && s.params[1] == GlType::Vector(Scalar::Float, 3)
            && s.ret == GlType::FLOAT));
        let outer = lookup("outerProduct").unwrap_or_default();
        assert!(
            outer.iter().any(|s| s.params == [GlType::Vector(Scalar::Float, 3), GlType::Vector(Scalar::Float, 2)]
                && s.ret == GlType::Matrix { cols: 2, rows: 3, double: false })
        );
        assert!(lookup("texture2D").is_some_and(|s| s.iter().all(|x| x.compat)));
    }

    #[test]
    fn lookups_are_apart_by_name() {
        assert!(lookups().keys().all(|name| is_lookup_name(name)));
        assert!(general().keys().all(|name| !is_lookup_name(name)));
    }
}

/// A built-in variable (or constant) of a stage.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct BuiltinVar {
    pub ty: GlType,
    /// An output (or other variable the shader may write).
    pub writable: bool,
    /// A uniform of GL's state (`gl_ModelViewMatrix`, `gl_DepthRange`).
    pub uniform: bool,
    /// A constant (`gl_MaxDrawBuffers`): its value.
    pub constant: Option<i64>,
    pub since: u32,
    /// Only in the compatibility profile (and GLSL 1.10–1.30).
    pub compat: bool,
}

/// The value of a `gl_Max*` constant (and the version it came with).
pub(crate) fn constant(name: &str) -> Option<(i64, u32)> {
    crate::consteval::gl_constant(name)
}

fn var(ty: GlType, writable: bool, since: u32, compat: bool) -> BuiltinVar {
    BuiltinVar { ty, writable, uniform: false, constant: None, since, compat }
}

/// The built-in variable `name` of `stage`, if there is one. `tex_coords` sizes `gl_TexCoord`
/// (implicitly sized: by the largest constant index the program uses).
pub(crate) fn variable(name: &str, stage: Stage, tex_coords: u32) -> Option<BuiltinVar> {
    if !name.starts_with("gl_") {
        return None;
    }
    let v4 = GlType::Vector(Scalar::Float, 4);
    let arr = |t: GlType, n: u32| GlType::Array(Box::new(t), n);
    if let Some((value, since)) = constant(name) {
        return Some(BuiltinVar { ty: GlType::INT, writable: false, uniform: false, constant: Some(value), since, compat: false });
    }
    if let Some(m) = crate::legacy::matrix_type(name) {
        return Some(BuiltinVar { ty: m, writable: false, uniform: true, constant: None, since: 110, compat: true });
    }
    if let Some(state) = crate::legacy::state(name) {
        return Some(BuiltinVar { ty: state.ty, writable: false, uniform: true, constant: None, since: 110, compat: true });
    }
    if name == "gl_DepthRange" {
        return Some(BuiltinVar {
            ty: GlType::Struct("gl_DepthRangeParameters".into()),
            writable: false,
            uniform: true,
            constant: None,
            since: 110,
            compat: false,
        });
    }
    // Built only for `gl_TexCoord` (a box each time is an allocation for every built-in use).
    let tex_coord = || arr(GlType::Vector(Scalar::Float, 4), tex_coords.max(1));
    Some(match (stage, name) {
        (Stage::Vertex, "gl_Position") => var(v4, true, 110, false),
        (Stage::Vertex, "gl_PointSize") => var(GlType::FLOAT, true, 110, false),
        (_, "gl_ClipDistance") => var(arr(GlType::FLOAT, 8), stage == Stage::Vertex, 130, false),
        (Stage::Vertex, "gl_VertexID") => var(GlType::INT, false, 130, false),
        (Stage::Vertex, "gl_InstanceID") => var(GlType::INT, false, 140, false),
        // Vulkan GLSL's names (GL_KHR_vulkan_glsl), which OpenGL does not have: accepted with
        // a warning, as tutorials written for both APIs use them.
        (Stage::Vertex, "gl_VertexIndex" | "gl_InstanceIndex") => var(GlType::INT, false, 140, false),
        (Stage::Vertex, "gl_ClipVertex") => var(v4, true, 110, true),
        (Stage::Vertex, "gl_FrontColor" | "gl_BackColor" | "gl_FrontSecondaryColor" | "gl_BackSecondaryColor") => var(v4, true, 110, true),
        (Stage::Vertex, "gl_FogFragCoord") => var(GlType::FLOAT, true, 110, true),
        (Stage::Vertex, "gl_TexCoord") => var(tex_coord(), true, 110, true),
        (Stage::Vertex, "gl_FogCoord") => var(GlType::FLOAT, false, 110, true),
        (Stage::Vertex, n) if crate::legacy::attribute_type(n).is_some() => var(crate::legacy::attribute_type(n)?, false, 110, true),
        (Stage::Fragment, "gl_FragCoord") => var(v4, false, 110, false),
        (Stage::Fragment, "gl_FrontFacing") => var(GlType::Scalar(Scalar::Bool), false, 110, false),
        (Stage::Fragment, "gl_PointCoord") => var(GlType::Vector(Scalar::Float, 2), false, 120, false),
        (Stage::Fragment, "gl_FragColor") => var(v4, true, 110, true),
        (Stage::Fragment, "gl_FragData") => var(arr(v4, 8), true, 110, true),
        (Stage::Fragment, "gl_FragDepth") => var(GlType::FLOAT, true, 110, false),
        (Stage::Fragment, "gl_PrimitiveID") => var(GlType::INT, false, 150, false),
        (Stage::Fragment, "gl_SampleID") => var(GlType::INT, false, 400, false),
        (Stage::Fragment, "gl_SamplePosition") => var(GlType::Vector(Scalar::Float, 2), false, 400, false),
        (Stage::Fragment, "gl_SampleMaskIn") => var(arr(GlType::INT, 1), false, 400, false),
        (Stage::Fragment, "gl_SampleMask") => var(arr(GlType::INT, 1), true, 400, false),
        // A built-in uniform of GLSL 4.00 (section 7.4); Mesa declares it in every stage.
        (_, "gl_NumSamples") => var(GlType::INT, false, 400, false),
        (Stage::Fragment, "gl_Color" | "gl_SecondaryColor") => var(v4, false, 110, true),
        (Stage::Fragment, "gl_TexCoord") => var(tex_coord(), false, 110, true),
        (Stage::Fragment, "gl_FogFragCoord") => var(GlType::FLOAT, false, 110, true),
        _ => return None,
    })
}
