//! GLSL types as OpenGL sees them (`bool`, `mat2`, `sampler2D`, structs by name) and the std140
//! layout OpenGL gives them in a uniform block.
//!
//! These are the types the reflection reports and the runtime writes by; naga's types are what
//! the generated WGSL holds. `ir.rs` builds the second from the first and checks that the two
//! agree byte for byte.

use rustc_hash::FxHashMap;
use std::fmt;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Scalar {
    Bool,
    Int,
    Uint,
    Float,
    Double,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Dim {
    D1,
    D2,
    D3,
    Cube,
    /// A rectangle texture (`sampler2DRect`): 2D, one level, addressed in texels. glsl-run
    /// binds it as a 2D texture and divides its lookups' coordinates by its size.
    Rect,
}

/// What a texture's texels read as.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SampleKind {
    Float,
    Int,
    Uint,
    Depth,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct SamplerType {
    pub kind: SampleKind,
    pub dim: Dim,
    pub array: bool,
    pub multisampled: bool,
}

/// The language whose rules apply: the `#version`, and whether doubles exist (GLSL 4.00, or
/// `GL_ARB_gpu_shader_fp64` enabled, which adds them and their conversions to earlier versions).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Lang {
    pub version: u32,
    pub doubles: bool,
    /// `GL_ARB_shading_language_420pack`'s rules (GLSL 4.20): qualifiers in any order, and a
    /// returned value converted to the function's return type.
    pub pack420: bool,
    /// The cube-map array samplers (GLSL 4.00, or `GL_ARB_texture_cube_map_array`).
    pub cube_arrays: bool,
    /// `GL_EXT_texture_array`: the 1D and 2D array samplers before GLSL 1.30.
    pub texture_arrays: bool,
    /// `GL_ARB_gpu_shader5`: GLSL 4.00's gathers, integer functions,
    /// `fma`, `frexp`, `ldexp`, 8-bit packing, `int` to `uint` conversions and sampler arrays
    /// indexed at run time, in earlier versions.
    pub gpu_shader5: bool,
}

impl Lang {
    pub fn new(version: u32, extensions: &[&str]) -> Lang {
        Lang {
            version,
            doubles: version >= 400 || extensions.contains(&"GL_ARB_gpu_shader_fp64"),
            pack420: version >= 420 || extensions.contains(&"GL_ARB_shading_language_420pack"),
            // The extension asks for GLSL 1.30; Mesa provides it in every version.
            cube_arrays: version >= 400 || extensions.contains(&"GL_ARB_texture_cube_map_array"),
            texture_arrays: extensions.contains(&"GL_EXT_texture_array"),
            // The extension asks for GLSL 1.50; Mesa provides it in every version.
            gpu_shader5: extensions.contains(&"GL_ARB_gpu_shader5"),
        }
    }

    /// A version's language with no extension.
    #[cfg(test)]
    pub fn plain(version: u32) -> Lang {
        Lang::new(version, &[])
    }
}

#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum GlType {
    Void,
    Scalar(Scalar),
    Vector(Scalar, u8),
    /// `cols` columns of `rows`-component vectors (`mat2x3` has 2 columns of vec3).
    Matrix {
        cols: u8,
        rows: u8,
        double: bool,
    },
    Sampler(SamplerType),
    Struct(Name),
    Array(Box<GlType>, u32),
}

/// Lengths of the type keywords by first byte, as bit masks (`sampler2D`: bit 9 of `s`'s):
/// most identifiers are ruled out by two loads before any comparison of text.
const TYPE_KEYWORD_LENGTHS: [u32; 128] = {
    const fn range(from: u32, to: u32) -> u32 {
        (u32::MAX >> (31 - to)) & !((1u32 << from) - 1)
    }
    let mut t = [0u32; 128];
    t[b'v' as usize] = 1 << 4;
    t[b'b' as usize] = 1 << 4 | 1 << 5;
    t[b'f' as usize] = 1 << 5;
    t[b'd' as usize] = 1 << 5 | 1 << 6 | 1 << 7;
    t[b'm' as usize] = 1 << 4 | 1 << 6;
    // `int`, `ivec3`, `isampler1D` to `isampler2DMSArrayShadow` (refused later, with the reason); the same for `u`.
    t[b'i' as usize] = 1 << 3 | 1 << 5 | range(10, 23);
    t[b'u' as usize] = 1 << 4 | 1 << 5 | range(10, 23);
    // `sampler1D` to `samplerCubeArrayShadow`.
    t[b's' as usize] = range(9, 22);
    t
};

/// Whether `k` can be a type keyword at all (a filter on its first byte and length).
pub(crate) fn maybe_type_keyword(k: &str) -> bool {
    crate::lex::length_filter_admits(&TYPE_KEYWORD_LENGTHS, k)
}

impl GlType {
    pub const FLOAT: GlType = GlType::Scalar(Scalar::Float);
    pub const INT: GlType = GlType::Scalar(Scalar::Int);

    /// The type a built-in type keyword names (`vec3`, `sampler2DShadow`, ...).
    pub fn from_keyword(k: &str) -> Option<GlType> {
        use Scalar::*;
        // Type keywords start with one of these letters; most identifiers do not.
        if !matches!(k.as_bytes().first(), Some(b'v' | b'b' | b'i' | b'u' | b'f' | b'd' | b'm')) || k.len() > 7 {
            return None;
        }
        // Byte patterns, not string prefixes and number parsing: this runs for every type in
        // every declaration.
        let n = |c: u8| (b'2'..=b'4').contains(&c).then(|| c - b'0');
        let vector = |s: Scalar, c: u8| Some(GlType::Vector(s, n(c)?));
        let matrix = |c: u8, r: u8, double: bool| Some(GlType::Matrix { cols: n(c)?, rows: n(r)?, double });
        match k.as_bytes() {
            b"void" => Some(GlType::Void),
            b"bool" => Some(GlType::Scalar(Bool)),
            b"int" => Some(GlType::Scalar(Int)),
            b"uint" => Some(GlType::Scalar(Uint)),
            b"float" => Some(GlType::Scalar(Float)),
            b"double" => Some(GlType::Scalar(Double)),
            [b'v', b'e', b'c', c] => vector(Float, *c),
            [b'i', b'v', b'e', b'c', c] => vector(Int, *c),
            [b'u', b'v', b'e', b'c', c] => vector(Uint, *c),
            [b'b', b'v', b'e', b'c', c] => vector(Bool, *c),
            [b'd', b'v', b'e', b'c', c] => vector(Double, *c),
            [b'm', b'a', b't', c] => matrix(*c, *c, false),
            [b'm', b'a', b't', c, b'x', r] => matrix(*c, *r, false),
            [b'd', b'm', b'a', b't', c] => matrix(*c, *c, true),
            [b'd', b'm', b'a', b't', c, b'x', r] => matrix(*c, *r, true),
            _ => None,
        }
    }

    /// Whether `k` is a type keyword in GLSL `version` (a type keyword of a later version is an
    /// identifier before it: `float mat4x2;` is a variable in GLSL 1.10, `uint` a name in 1.20).
    /// [`GlType::is_type_keyword`] in `lang`: the double, cube-array and array sampler types
    /// also where an extension adds them.
    pub(crate) fn is_type_keyword_in(k: &str, lang: Lang) -> bool {
        if !maybe_type_keyword(k) {
            return false;
        }
        GlType::is_type_keyword(k, lang.version)
            || lang.doubles && GlType::from_keyword(k).is_some_and(|t| t.scalar() == Some(Scalar::Double))
            || lang.cube_arrays && k.strip_prefix(['i', 'u']).unwrap_or(k).starts_with("samplerCubeArray") && GlType::sampler_from_keyword(k).is_some()
            || lang.texture_arrays && matches!(k, "sampler1DArray" | "sampler2DArray" | "sampler1DArrayShadow" | "sampler2DArrayShadow")
    }

    pub fn is_type_keyword(k: &str, version: u32) -> bool {
        if !maybe_type_keyword(k) {
            return false;
        }
        if let Some(t) = GlType::from_keyword(k) {
            return match t {
                GlType::Scalar(Scalar::Uint) | GlType::Vector(Scalar::Uint, _) => version >= 130,
                GlType::Scalar(Scalar::Double) | GlType::Vector(Scalar::Double, _) | GlType::Matrix { double: true, .. } => version >= 400,
                // Non-square matrices, and the `matNxN` spellings, came with GLSL 1.20.
                GlType::Matrix { .. } => k.len() == 4 || version >= 120,
                _ => true,
            };
        }
        let Some(rest) = k.strip_prefix("sampler").or_else(|| k.strip_prefix("isampler")).or_else(|| k.strip_prefix("usampler")) else { return false };
        if GlType::sampler_from_keyword(k).is_none() {
            return false;
        }
        let integer = !k.starts_with('s');
        let since = if rest.contains("CubeArray") {
            400
        } else if rest.contains("MS") {
            150
        } else if rest.contains("Rect") && !integer {
            // GL_ARB_texture_rectangle, which Mesa enables in every desktop version (GLSL 1.40
            // made it core).
            110
        } else if rest.contains("Rect") || rest.contains("Buffer") {
            140
        } else if integer || rest.contains("Array") || rest == "CubeShadow" {
            130
        } else {
            110
        };
        version >= since
    }

    /// `sampler2D`-style keywords, and whether glsl-run supports them (with the reason if not).
    pub fn sampler_from_keyword(k: &str) -> Option<Result<SamplerType, &'static str>> {
        let (kind, rest) = if let Some(r) = k.strip_prefix("isampler") {
            (SampleKind::Int, r)
        } else if let Some(r) = k.strip_prefix("usampler") {
            (SampleKind::Uint, r)
        } else {
            (SampleKind::Float, k.strip_prefix("sampler")?)
        };
        let (rest, shadow) = match rest.strip_suffix("Shadow") {
            Some(r) => (r, true),
            None => (rest, false),
        };
        let (dim, array, ms) = match rest {
            "1D" => (Dim::D1, false, false),
            "1DArray" => (Dim::D1, true, false),
            "2D" => (Dim::D2, false, false),
            "2DArray" => (Dim::D2, true, false),
            "2DMS" => (Dim::D2, false, true),
            "3D" => (Dim::D3, false, false),
            "Cube" => (Dim::Cube, false, false),
            "CubeArray" => (Dim::Cube, true, false),
            "2DRect" => (Dim::Rect, false, false),
            "Buffer" => return Some(Err("buffer textures have no WebGPU equivalent")),
            "2DMSArray" => return Some(Err("multisampled array textures have no WebGPU equivalent")),
            _ => return None,
        };
        if shadow && (kind != SampleKind::Float || ms || dim == Dim::D3) {
            return None;
        }
        let kind = if shadow { SampleKind::Depth } else { kind };
        Some(Ok(SamplerType { kind, dim, array, multisampled: ms }))
    }

    pub fn is_sampler(&self) -> bool {
        matches!(self, GlType::Sampler(_))
    }

    /// The element type under any number of array dimensions.
    pub fn base(&self) -> &GlType {
        match self {
            GlType::Array(e, _) => e.base(),
            t => t,
        }
    }

    pub fn scalar(&self) -> Option<Scalar> {
        match self {
            GlType::Scalar(s) | GlType::Vector(s, _) => Some(*s),
            GlType::Matrix { double, .. } => Some(if *double { Scalar::Double } else { Scalar::Float }),
            GlType::Array(e, _) => e.scalar(),
            _ => None,
        }
    }

    /// Whether an interface variable of this type must be `flat` (integers and doubles).
    pub fn needs_flat(&self) -> bool {
        matches!(self.scalar(), Some(Scalar::Int | Scalar::Uint | Scalar::Double | Scalar::Bool))
    }

    /// Number of interface locations a vertex input or varying of this type takes.
    pub fn location_slots(&self, structs: &Structs) -> u32 {
        match self {
            GlType::Array(e, n) => e.location_slots(structs).saturating_mul(*n),
            // A double matrix's columns of 3 or 4 take two locations each, as dvec3/dvec4 do.
            GlType::Matrix { cols, rows, double: true } if *rows > 2 => u32::from(*cols) * 2,
            GlType::Matrix { cols, .. } => u32::from(*cols),
            GlType::Vector(Scalar::Double, n) if *n > 2 => 2,
            GlType::Struct(name) => structs.get(name).map_or(1, |s| s.slots),
            _ => 1,
        }
    }

    pub fn contains_sampler(&self, structs: &Structs) -> bool {
        match self {
            GlType::Sampler(_) => true,
            GlType::Array(e, _) => e.contains_sampler(structs),
            GlType::Struct(n) => structs.get(n).is_some_and(|s| s.has_sampler),
            _ => false,
        }
    }

    pub fn contains_bool(&self, structs: &Structs) -> bool {
        match self {
            GlType::Scalar(Scalar::Bool) | GlType::Vector(Scalar::Bool, _) => true,
            GlType::Array(e, _) => e.contains_bool(structs),
            GlType::Struct(n) => structs.get(n).is_some_and(|s| s.has_bool),
            _ => false,
        }
    }

    /// True for `mat2`, `mat3x2`, `mat4x2`: naga cannot lay these out in a std140 struct.
    pub fn contains_matcx2(&self, structs: &Structs) -> bool {
        match self {
            GlType::Matrix { rows: 2, .. } => true,
            GlType::Array(e, _) => e.contains_matcx2(structs),
            GlType::Struct(n) => structs.get(n).is_some_and(|s| s.has_matcx2),
            _ => false,
        }
    }

    pub fn contains_double(&self, structs: &Structs) -> bool {
        match self {
            GlType::Array(e, _) => e.contains_double(structs),
            GlType::Struct(n) => structs.get(n).is_some_and(|d| d.has_double),
            t => t.scalar() == Some(Scalar::Double),
        }
    }

    /// Number of scalar components in one value of this type (for defaults).
    pub fn component_count(&self, structs: &Structs) -> usize {
        match self {
            GlType::Void | GlType::Sampler(_) => 0,
            GlType::Scalar(_) => 1,
            GlType::Vector(_, n) => usize::from(*n),
            GlType::Matrix { cols, rows, .. } => usize::from(*cols) * usize::from(*rows),
            GlType::Array(e, n) => e.component_count(structs).saturating_mul(*n as usize),
            GlType::Struct(n) => structs.get(n).map_or(0, |s| s.components),
        }
    }
}

impl GlType {
    /// The type as GLSL writes it (`vec3`, `LightProperties`, `float[4]`), allocating only for
    /// what is not a basic type.
    pub fn name(&self) -> std::borrow::Cow<'static, str> {
        self.basic_name().map_or_else(|| self.to_string().into(), std::borrow::Cow::Borrowed)
    }

    /// The keyword of a scalar, vector or matrix type, without allocating.
    pub fn basic_name(&self) -> Option<&'static str> {
        const V: [[&str; 3]; 5] =
            [["bvec2", "bvec3", "bvec4"], ["ivec2", "ivec3", "ivec4"], ["uvec2", "uvec3", "uvec4"], ["vec2", "vec3", "vec4"], ["dvec2", "dvec3", "dvec4"]];
        const M: [[&str; 3]; 3] = [["mat2", "mat2x3", "mat2x4"], ["mat3x2", "mat3", "mat3x4"], ["mat4x2", "mat4x3", "mat4"]];
        const DM: [[&str; 3]; 3] = [["dmat2", "dmat2x3", "dmat2x4"], ["dmat3x2", "dmat3", "dmat3x4"], ["dmat4x2", "dmat4x3", "dmat4"]];
        let si = |s: &Scalar| match s {
            Scalar::Bool => 0,
            Scalar::Int => 1,
            Scalar::Uint => 2,
            Scalar::Float => 3,
            Scalar::Double => 4,
        };
        Some(match self {
            GlType::Scalar(s) => ["bool", "int", "uint", "float", "double"][si(s)],
            GlType::Vector(s, n) if (2..=4).contains(n) => V[si(s)][usize::from(*n) - 2],
            GlType::Matrix { cols, rows, double } if (2..=4).contains(cols) && (2..=4).contains(rows) => {
                let t = if *double { &DM } else { &M };
                t[usize::from(*cols) - 2][usize::from(*rows) - 2]
            }
            _ => return None,
        })
    }
}

impl fmt::Display for GlType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fn scalar_prefix(s: Scalar) -> &'static str {
            match s {
                Scalar::Bool => "b",
                Scalar::Int => "i",
                Scalar::Uint => "u",
                Scalar::Float => "",
                Scalar::Double => "d",
            }
        }
        match self {
            GlType::Void => f.write_str("void"),
            GlType::Scalar(s) => f.write_str(match s {
                Scalar::Bool => "bool",
                Scalar::Int => "int",
                Scalar::Uint => "uint",
                Scalar::Float => "float",
                Scalar::Double => "double",
            }),
            GlType::Vector(s, n) => write!(f, "{}vec{n}", scalar_prefix(*s)),
            GlType::Matrix { cols, rows, double } => {
                let p = if *double { "d" } else { "" };
                if cols == rows { write!(f, "{p}mat{cols}") } else { write!(f, "{p}mat{cols}x{rows}") }
            }
            GlType::Sampler(s) => f.write_str(&s.keyword()),
            GlType::Struct(n) => f.write_str(n),
            GlType::Array(e, n) => {
                // GLSL writes the outer dimension first: float[2][3] is an array of 2 float[3].
                let mut dims = vec![*n];
                let mut b: &GlType = e;
                while let GlType::Array(inner, m) = b {
                    dims.push(*m);
                    b = inner;
                }
                write!(f, "{b}")?;
                for d in dims {
                    write!(f, "[{d}]")?;
                }
                Ok(())
            }
        }
    }
}

impl SamplerType {
    /// The GL keyword (`sampler2D`, `usampler3D`, `sampler2DShadow`).
    pub fn keyword(&self) -> String {
        let prefix = match self.kind {
            SampleKind::Int => "i",
            SampleKind::Uint => "u",
            _ => "",
        };
        let dim = match self.dim {
            Dim::D1 => "1D",
            Dim::D2 => "2D",
            Dim::D3 => "3D",
            Dim::Cube => "Cube",
            Dim::Rect => "2DRect",
        };
        let ms = if self.multisampled { "MS" } else { "" };
        let arr = if self.array { "Array" } else { "" };
        let shadow = if self.kind == SampleKind::Depth { "Shadow" } else { "" };
        format!("{prefix}sampler{dim}{ms}{arr}{shadow}")
    }

    /// The combined sampler keyword naga is given: the GL keyword, with a rectangle texture's
    /// `2DRect` written `2D` (naga has no rectangle textures; glsl-run binds a 2D texture).
    pub fn naga_keyword(&self) -> String {
        let k = self.keyword();
        // WebGPU's 1D textures have no layers and no depth: a 2D texture of height 1 stands
        // for those (`lower::arg_wraps`).
        if self.dim == Dim::Rect {
            k.replace("2DRect", "2D")
        } else if self.dim == Dim::D1 && (self.array || self.kind == SampleKind::Depth) {
            k.replace("1D", "2D")
        } else {
            k
        }
    }

    /// naga's separate texture type keyword (`texture2D`, `itexture3D`), of the texture glsl-run
    /// binds.
    pub fn texture_keyword(&self) -> String {
        self.naga_keyword().replacen("sampler", "texture", 1).replace("Shadow", "")
    }

    /// naga's sampler type keyword.
    pub fn sampler_keyword(&self) -> &'static str {
        if self.kind == SampleKind::Depth { "samplerShadow" } else { "sampler" }
    }

    pub fn dimension_name(&self) -> &'static str {
        match (self.dim, self.array) {
            (Dim::D1, false) if self.kind != SampleKind::Depth => "1d",
            (Dim::D1, false) => "2d",
            (Dim::D1, true) => "2d-array",
            (Dim::D2 | Dim::Rect, false) => "2d",
            (Dim::D2 | Dim::Rect, true) => "2d-array",
            (Dim::D3, _) => "3d",
            (Dim::Cube, false) => "cube",
            (Dim::Cube, true) => "cube-array",
        }
    }
}

/// A struct member (GL type, name).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Member {
    pub name: Name,
    pub ty: GlType,
}

#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct StructDef {
    pub name: Name,
    pub members: Vec<Member>,
    /// std140 base alignment and size, computed once when the struct is declared (a struct of
    /// structs would otherwise be walked once per path to each leaf: exponential in depth).
    pub std140: (u32, u32),
    /// Alignment and size in WGSL's layout (what naga gives a local or private variable).
    pub natural: (u32, u32),
    /// Scalar components of one value.
    pub components: usize,
    /// Interface locations one value takes.
    pub slots: u32,
    /// Whether a member (at any depth) is a sampler, a `bool`, a `matCx2` or a double.
    pub has_sampler: bool,
    pub has_bool: bool,
    pub has_matcx2: bool,
    pub has_double: bool,
    /// Whether a member (at any depth) is an array, and an array of samplers.
    pub has_array: bool,
    pub has_sampler_array: bool,
    /// Uniform locations one value takes (one per leaf member and array element).
    pub uniform_locations: u32,
}

impl StructDef {
    /// A struct of these members; member structs must already be in `structs`. Sizes saturate
    /// at `u32::MAX` (the front end's limits refuse such types).
    pub fn new(name: Name, members: Vec<Member>, structs: &Structs) -> StructDef {
        let (mut off, mut align) = (0u32, 16u32);
        let (mut noff, mut nalign) = (0u32, 1u32);
        let mut components = 0usize;
        let mut slots = 0u32;
        let (mut has_sampler, mut has_bool, mut has_matcx2, mut has_double) = (false, false, false, false);
        let (mut has_array, mut has_sampler_array, mut uniform_locations) = (false, false, 0u32);
        for m in &members {
            let (mut t, mut elements) = (&m.ty, 1u32);
            while let GlType::Array(e, n) = t {
                has_array = true;
                has_sampler_array |= e.base().is_sampler();
                elements = elements.saturating_mul(*n);
                t = e;
            }
            let inner = match t {
                GlType::Struct(n) => structs.get(n.as_str()),
                _ => None,
            };
            has_array |= inner.is_some_and(|d| d.has_array);
            has_sampler_array |= inner.is_some_and(|d| d.has_sampler_array);
            uniform_locations = uniform_locations.saturating_add(elements.saturating_mul(inner.map_or(1, |d| d.uniform_locations)));
            slots = slots.saturating_add(m.ty.location_slots(structs));
            has_sampler |= m.ty.contains_sampler(structs);
            has_bool |= m.ty.contains_bool(structs);
            has_matcx2 |= m.ty.contains_matcx2(structs);
            has_double |= m.ty.contains_double(structs);
            let (a, s) = std140_align_size(&m.ty, structs);
            align = align.max(a);
            off = round_up(off, a).saturating_add(s);
            let (na, ns) = natural_align_size(&m.ty, structs);
            nalign = nalign.max(na);
            noff = round_up(noff, na).saturating_add(ns);
            components = components.saturating_add(m.ty.component_count(structs));
        }
        StructDef {
            name,
            members,
            // Aligned as its widest member rounded up to a vec4, and padded to that (a struct
            // holding a `dvec4` aligns to 32).
            std140: (round_up(align, 16), round_up(off, round_up(align, 16))),
            natural: (nalign, round_up(noff, nalign)),
            components,
            slots,
            has_sampler,
            has_bool,
            has_matcx2,
            has_double,
            has_array,
            has_sampler_array,
            uniform_locations,
        }
    }
}

/// The struct types one stage declares, by name.
pub type Structs = FxHashMap<Name, StructDef>;

/// A GLSL identifier as the front end keeps it: up to 24 bytes inline, which nearly every
/// name is, so parsing and linking do not allocate per name.
pub type Name = compact_str::CompactString;

/// Where one value sits in a std140 buffer, recursively.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Layout {
    /// A scalar, vector or matrix at `offset`; `size` bytes (a matrix: `cols` columns 16 apart).
    Leaf {
        offset: u32,
        size: u32,
        matrix_stride: u32,
    },
    Array {
        offset: u32,
        stride: u32,
        len: u32,
        elem: Box<Layout>,
    },
    Struct {
        offset: u32,
        size: u32,
        members: Vec<Layout>,
    },
}

impl Layout {
    pub fn offset(&self) -> u32 {
        match self {
            Layout::Leaf { offset, .. } | Layout::Array { offset, .. } | Layout::Struct { offset, .. } => *offset,
        }
    }
}

fn round_up(x: u32, a: u32) -> u32 {
    x.div_ceil(a).saturating_mul(a)
}

/// std140 base alignment and size of a type (GL 4.1 core, section 7.6.2.2, rules 1-10), without
/// placing it. Doubles are not supported in uniforms (see `check_uniform_type`).
pub fn std140_align_size(ty: &GlType, structs: &Structs) -> (u32, u32) {
    match ty {
        // Doubles take twice the room of floats (std140's rule 1-3 with N = 8 bytes).
        GlType::Scalar(Scalar::Double) => (8, 8),
        GlType::Vector(Scalar::Double, 2) => (16, 16),
        GlType::Vector(Scalar::Double, 3) => (32, 24),
        GlType::Vector(Scalar::Double, _) => (32, 32),
        GlType::Scalar(_) => (4, 4),
        GlType::Vector(_, 2) => (8, 8),
        GlType::Vector(_, 3) => (16, 12),
        GlType::Vector(_, _) => (16, 16),
        // Columns are arrays of vectors: stride their size rounded up to 16 (rule 5).
        GlType::Matrix { cols, rows, double: true } => {
            let (a, _) = std140_align_size(&GlType::Vector(Scalar::Double, *rows), structs);
            (a, a * u32::from(*cols))
        }
        GlType::Matrix { cols, .. } => (16, 16 * u32::from(*cols)),
        GlType::Array(e, n) => {
            let (a, s) = std140_align_size(e, structs);
            let stride = round_up(round_up(s, a), 16);
            (round_up(a, 16), stride.saturating_mul(*n))
        }
        GlType::Struct(name) => structs.get(name).map_or((16, 0), |def| def.std140),
        GlType::Void | GlType::Sampler(_) => (4, 0),
    }
}

/// Alignment and size in WGSL's layout (naga's `Layouter`: `vec3` aligned to 16, arrays of
/// their element's stride, no std140 rounding), which is what a local or private variable
/// takes. Saturates at `u32::MAX`.
pub fn natural_align_size(ty: &GlType, structs: &Structs) -> (u32, u32) {
    let scalar = |s: Scalar| if s == Scalar::Double { 8u32 } else { 4 };
    let vector = |s: Scalar, n: u8| {
        let w = scalar(s);
        match n {
            2 => (2 * w, 2 * w),
            3 => (4 * w, 3 * w),
            _ => (4 * w, 4 * w),
        }
    };
    match ty {
        GlType::Scalar(s) => (scalar(*s), scalar(*s)),
        GlType::Vector(s, n) => vector(*s, *n),
        GlType::Matrix { cols, rows, double } => {
            let (a, _) = vector(if *double { Scalar::Double } else { Scalar::Float }, *rows);
            (a, a * u32::from(*cols))
        }
        GlType::Array(e, n) => {
            let (a, s) = natural_align_size(e, structs);
            (a, round_up(s, a).saturating_mul(*n))
        }
        GlType::Struct(name) => structs.get(name).map_or((4, 0), |def| def.natural),
        GlType::Void | GlType::Sampler(_) => (4, 0),
    }
}

/// Places `ty` at the next std140 position after `cursor` and returns its layout.
pub fn std140_place(ty: &GlType, structs: &Structs, cursor: &mut u32) -> Layout {
    let (align, size) = std140_align_size(ty, structs);
    let offset = round_up(*cursor, align);
    let layout = match ty {
        GlType::Array(e, n) => {
            let (a, s) = std140_align_size(e, structs);
            let stride = round_up(round_up(s, a), 16);
            let mut c = 0;
            let elem = std140_place(e, structs, &mut c);
            Layout::Array { offset, stride, len: *n, elem: Box::new(elem) }
        }
        GlType::Struct(name) => {
            let mut c = 0;
            let members = structs
                .get(name)
                .map_or_else(Vec::new, |d| d.members.iter().filter(|m| !m.ty.is_sampler()).map(|m| std140_place(&m.ty, structs, &mut c)).collect());
            Layout::Struct { offset, size, members }
        }
        GlType::Matrix { cols, .. } => Layout::Leaf { offset, size, matrix_stride: size / u32::from((*cols).max(1)) },
        _ => Layout::Leaf { offset, size, matrix_stride: 0 },
    };
    *cursor = offset.saturating_add(size);
    layout
}

/// Float components of a colour output (`None`: an integer output, not checked).
pub(crate) fn output_components(ty: &GlType) -> Option<(u8, u32)> {
    match ty {
        GlType::Scalar(Scalar::Float) => Some((1, 1)),
        GlType::Vector(Scalar::Float, n) => Some((*n, 1)),
        GlType::Array(e, n) => output_components(e).map(|(c, _)| (c, *n)),
        _ => None,
    }
}

pub(crate) fn output_slots(ty: &GlType) -> u32 {
    match ty {
        GlType::Array(_, n) => *n,
        _ => 1,
    }
}

#[cfg(test)]
// Tests stop at the first surprise: `unwrap` is how they say so.
#[allow(clippy::unwrap_used)]
mod tests {
    /// The length filter keeps every type keyword: all names made of the scalar, vector, matrix
    /// and sampler spellings that `from_keyword` or `sampler_from_keyword` know.
    #[test]
    fn keyword_length_filter_keeps_every_type_keyword() {
        let mut names: Vec<String> = ["void", "bool", "int", "uint", "float", "double"].iter().map(|s| s.to_string()).collect();
        for n in 2..=4 {
            for p in ["", "i", "u", "b", "d"] {
                names.push(format!("{p}vec{n}"));
            }
            for m in 2..=4 {
                names.push(format!("mat{n}x{m}"));
                names.push(format!("dmat{n}x{m}"));
            }
            names.push(format!("mat{n}"));
            names.push(format!("dmat{n}"));
        }
        for p in ["", "i", "u"] {
            for d in ["1D", "1DArray", "2D", "2DArray", "2DMS", "2DMSArray", "3D", "Cube", "CubeArray", "2DRect", "Buffer"] {
                for s in ["", "Shadow"] {
                    names.push(format!("{p}sampler{d}{s}"));
                }
            }
        }
        let known = names.iter().filter(|n| GlType::from_keyword(n).is_some() || GlType::sampler_from_keyword(n).is_some()).count();
        assert!(known > 90, "{known}");
        for n in &names {
            if GlType::from_keyword(n).is_some() || GlType::sampler_from_keyword(n).is_some() {
                assert!(maybe_type_keyword(n), "{n}");
            }
        }
        assert!(!maybe_type_keyword("lightDirection") && !maybe_type_keyword("") && !maybe_type_keyword("é"));
    }

    use super::*;

    fn s(name: &str, members: &[(&str, &str)]) -> (Name, StructDef) {
        let members =
            members.iter().map(|(n, t)| Member { name: Name::from(*n), ty: GlType::from_keyword(t).unwrap_or(GlType::Struct(Name::from(*t))) }).collect();
        (Name::from(name), StructDef::new(Name::from(name), members, &Structs::default()))
    }

    #[test]
    fn keywords_round_trip() {
        for k in ["vec3", "ivec2", "bvec4", "mat2", "mat3x2", "float", "bool", "dmat4"] {
            assert_eq!(GlType::from_keyword(k).map(|t| t.to_string()).as_deref(), Some(k));
        }
        let s = GlType::sampler_from_keyword("sampler2DShadow");
        assert!(matches!(s, Some(Ok(SamplerType { kind: SampleKind::Depth, dim: Dim::D2, .. }))));
        assert_eq!(GlType::sampler_from_keyword("usampler3D").and_then(Result::ok).map(|s| s.texture_keyword()).as_deref(), Some("utexture3D"));
        let rect = GlType::sampler_from_keyword("sampler2DRectShadow").and_then(Result::ok);
        assert_eq!(
            rect.map(|s| (s.keyword(), s.naga_keyword(), s.texture_keyword())),
            Some(("sampler2DRectShadow".into(), "sampler2DShadow".into(), "texture2D".into()))
        );
        assert!(matches!(GlType::sampler_from_keyword("samplerBuffer"), Some(Err(_))));
    }

    #[test]
    fn lecture_light_struct_is_std140() {
        let structs: Structs = [s(
            "LightProperties",
            &[
                ("isEnabled", "bool"),
                ("isLocal", "bool"),
                ("isSpot", "bool"),
                ("ambient", "vec3"),
                ("color", "vec3"),
                ("position", "vec3"),
                ("halfVector", "vec3"),
                ("coneDirection", "vec3"),
                ("spotCosCutoff", "float"),
                ("spotExponent", "float"),
                ("constantAttenuation", "float"),
                ("linearAttenuation", "float"),
                ("quadraticAttenuation", "float"),
            ],
        )]
        .into_iter()
        .collect();
        let arr = GlType::Array(Box::new(GlType::Struct("LightProperties".into())), 10);
        let mut c = 0;
        let l = std140_place(&arr, &structs, &mut c);
        let Layout::Array { stride, elem, .. } = l else { panic!() };
        // bools 0,4,8; ambient 16; color 32; position 48; halfVector 64; coneDirection 80 (+12 = 92);
        // 5 floats from 92: 92, 96, 100, 104, 108 -> end 112.
        assert_eq!(stride, 112);
        let Layout::Struct { members, .. } = *elem else { panic!() };
        let offs: Vec<u32> = members.iter().map(Layout::offset).collect();
        assert_eq!(offs, [0, 4, 8, 16, 32, 48, 64, 80, 92, 96, 100, 104, 108]);
        assert_eq!(c, 1120);
    }

    #[test]
    fn rule_9_nested_struct_rounds_up() {
        let structs: Structs = [s("S", &[("a", "float")])].into_iter().collect();
        let mut c = 0;
        let x = std140_place(&GlType::FLOAT, &structs, &mut c);
        let st = std140_place(&GlType::Struct("S".into()), &structs, &mut c);
        let y = std140_place(&GlType::FLOAT, &structs, &mut c);
        assert_eq!((x.offset(), st.offset(), y.offset()), (0, 16, 32));
        let mut c = 0;
        let f = GlType::Array(Box::new(GlType::FLOAT), 5);
        let a = std140_place(&f, &structs, &mut c);
        assert!(matches!(a, Layout::Array { stride: 16, .. }));
        assert_eq!(c, 80);
        let mut c = 0;
        let m2 = GlType::from_keyword("mat2").unwrap();
        std140_place(&m2, &structs, &mut c);
        assert_eq!(c, 32);
    }
}
