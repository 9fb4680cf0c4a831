//! OpenGL's built-in names from the compatibility profile (GLSL 1.10-1.30 and `compatibility`):
//! attributes such as `gl_Vertex`, varyings such as `gl_FrontColor`/`gl_TexCoord`, the
//! fixed-function matrices, the rest of the fixed-function state (lights, material, fog, ...)
//! with OpenGL's initial values, and the ones glsl-run refuses with a reason.

use crate::types::{GlType, Lang, Scalar};

pub(crate) fn vec(n: u8) -> GlType {
    GlType::Vector(Scalar::Float, n)
}

/// Built-in vertex attributes, in the order glsl-run gives them locations.
pub(crate) const ATTRIBUTES: [(&str, u8); 12] = [
    ("gl_Vertex", 4),
    ("gl_Normal", 3),
    ("gl_Color", 4),
    ("gl_SecondaryColor", 4),
    ("gl_MultiTexCoord0", 4),
    ("gl_MultiTexCoord1", 4),
    ("gl_MultiTexCoord2", 4),
    ("gl_MultiTexCoord3", 4),
    ("gl_MultiTexCoord4", 4),
    ("gl_MultiTexCoord5", 4),
    ("gl_MultiTexCoord6", 4),
    ("gl_MultiTexCoord7", 4),
];

pub(crate) fn attribute_type(name: &str) -> Option<GlType> {
    if name == "gl_FogCoord" {
        return Some(GlType::FLOAT);
    }
    ATTRIBUTES.iter().find(|a| a.0 == name).map(|a| vec(a.1))
}

/// Built-in varyings: (vertex-stage name, fragment-stage name, type). `gl_TexCoord` is an array
/// sized by the largest index the program uses.
pub(crate) const VARYINGS: [(&str, &str, u8); 4] = [
    ("gl_FrontColor", "gl_Color", 4),
    ("gl_FrontSecondaryColor", "gl_SecondaryColor", 4),
    ("gl_TexCoord", "gl_TexCoord", 4),
    ("gl_FogFragCoord", "gl_FogFragCoord", 1),
];

pub(crate) fn varying_type(vs_name: &str, tex_coords: u32) -> Option<GlType> {
    let v = VARYINGS.iter().find(|v| v.0 == vs_name)?;
    let t = if v.2 == 1 { GlType::FLOAT } else { vec(v.2) };
    Some(if vs_name == "gl_TexCoord" { GlType::Array(Box::new(t), tex_coords.max(1)) } else { t })
}

/// `gl_BackColor` and friends: GL uses them only with two-sided lighting, which is off by default.
/// `gl_ClipVertex` likewise only with a user clip plane enabled, and none is.
pub(crate) const IGNORED_VS_OUTPUTS: [&str; 3] = ["gl_BackColor", "gl_BackSecondaryColor", "gl_ClipVertex"];

/// Fixed-function matrices the runtime fills from the scene.
pub(crate) const MATRICES: [(&str, u8); 13] = [
    ("gl_ModelViewMatrix", 4),
    ("gl_ProjectionMatrix", 4),
    ("gl_ModelViewProjectionMatrix", 4),
    ("gl_NormalMatrix", 3),
    ("gl_ModelViewMatrixInverse", 4),
    ("gl_ProjectionMatrixInverse", 4),
    ("gl_ModelViewProjectionMatrixInverse", 4),
    ("gl_ModelViewMatrixTranspose", 4),
    ("gl_ProjectionMatrixTranspose", 4),
    ("gl_ModelViewProjectionMatrixTranspose", 4),
    ("gl_ModelViewMatrixInverseTranspose", 4),
    ("gl_ProjectionMatrixInverseTranspose", 4),
    ("gl_ModelViewProjectionMatrixInverseTranspose", 4),
];

pub(crate) fn matrix_type(name: &str) -> Option<GlType> {
    MATRICES.iter().find(|m| m.0 == name).map(|m| GlType::Matrix { cols: m.1, rows: m.1, double: false })
}

/// Compatibility-profile state glsl-run does not model, with what to do instead.
pub(crate) fn unsupported(name: &str) -> Option<&'static str> {
    Some(match name {
        "gl_CullDistance" => "cull distances are not supported",
        _ => return None,
    })
}

/// The struct types of the built-in state (GLSL 1.20 section 7.5), member by member:
/// `gl_DepthRange`'s (every profile) and the fixed-function state's.
pub(crate) const STATE_STRUCTS: [(&str, &[(&str, u8)]); 8] = [
    ("gl_DepthRangeParameters", &[("near", 1), ("far", 1), ("diff", 1)]),
    (
        "gl_PointParameters",
        &[
            ("size", 1),
            ("sizeMin", 1),
            ("sizeMax", 1),
            ("fadeThresholdSize", 1),
            ("distanceConstantAttenuation", 1),
            ("distanceLinearAttenuation", 1),
            ("distanceQuadraticAttenuation", 1),
        ],
    ),
    ("gl_MaterialParameters", &[("emission", 4), ("ambient", 4), ("diffuse", 4), ("specular", 4), ("shininess", 1)]),
    (
        "gl_LightSourceParameters",
        &[
            ("ambient", 4),
            ("diffuse", 4),
            ("specular", 4),
            ("position", 4),
            ("halfVector", 4),
            ("spotDirection", 3),
            ("spotExponent", 1),
            ("spotCutoff", 1),
            ("spotCosCutoff", 1),
            ("constantAttenuation", 1),
            ("linearAttenuation", 1),
            ("quadraticAttenuation", 1),
        ],
    ),
    ("gl_LightModelParameters", &[("ambient", 4)]),
    ("gl_LightModelProducts", &[("sceneColor", 4)]),
    ("gl_LightProducts", &[("ambient", 4), ("diffuse", 4), ("specular", 4)]),
    ("gl_FogParameters", &[("color", 4), ("density", 1), ("start", 1), ("end", 1), ("scale", 1)]),
];

/// The members of a built-in state struct, as the front end's struct definition.
pub(crate) fn state_struct(name: &str) -> Option<crate::types::StructDef> {
    let (n, members) = STATE_STRUCTS.iter().find(|s| s.0 == name)?;
    let members = members.iter().map(|(m, k)| crate::types::Member { name: (*m).into(), ty: if *k == 1 { GlType::FLOAT } else { vec(*k) } }).collect();
    Some(crate::types::StructDef::new((*n).into(), members, &crate::types::Structs::default()))
}

/// One piece of the fixed-function state: its type, and how to make its initial value (only
/// the link asks for it; the checker asks for the type at every use).
pub(crate) struct State {
    pub ty: GlType,
    pub initial: fn() -> Vec<f64>,
}

/// The value of a `gl_Max*` constant, which sizes the state's arrays (`consteval.rs` holds them).
fn max_of(name: &str) -> u32 {
    crate::consteval::gl_constant(name).map_or(1, |(v, _)| v as u32)
}

/// `n` copies of `one`.
fn repeat(one: &[f64], n: u32) -> Vec<f64> {
    (0..n).flat_map(|_| one.iter().copied()).collect()
}

/// Light `i`: light 0 is white, the others black; each shines along -z from the eye's +z
/// (directional). `halfVector` is derived only while GL_LIGHTING is enabled: Mesa gives zeros
/// until then; `spotCosCutoff` of the 180-degree cutoff is 0 in Mesa (it admits no negative
/// cosine).
fn light(i: u32) -> [f64; 29] {
    let c = if i == 0 { 1.0 } else { 0.0 };
    [0.0, 0.0, 0.0, 1.0, c, c, c, 1.0, c, c, c, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 180.0, 0.0, 1.0, 0.0, 0.0]
}

/// The products of light `i`'s colours and the default material's, component by component.
fn light_product(i: u32) -> [f64; 12] {
    let c = if i == 0 { 0.8 } else { 0.0 };
    [0.0, 0.0, 0.0, 1.0, c, c, c, 1.0, 0.0, 0.0, 0.0, 1.0]
}

/// The fixed-function state a compatibility shader reads as built-in uniforms (GLSL 1.20
/// section 7.5): its type, and OpenGL's initial value (the GL 2.1 state tables; the derived
/// members, products and `halfVector`, as Mesa computes them from the initial state), which
/// the program reads unless the scene sets it. Components are flattened as uniform
/// initializers are: structs member by member, arrays element by element, matrices by column.
pub(crate) fn state(name: &str) -> Option<State> {
    // Only names of the state pass this (most built-ins a program uses do not).
    if !matches!(name.as_bytes().get(3), Some(b'L' | b'F' | b'B' | b'P' | b'N' | b'C' | b'T' | b'E' | b'O')) {
        return None;
    }
    let array = |t: GlType, n: u32| GlType::Array(Box::new(t), n);
    let st = |n: &str| GlType::Struct(n.into());
    let mat4 = GlType::Matrix { cols: 4, rows: 4, double: false };
    let (ty, initial): (GlType, fn() -> Vec<f64>) = match name {
        "gl_LightSource" => (array(st("gl_LightSourceParameters"), max_of("gl_MaxLights")), || (0..max_of("gl_MaxLights")).flat_map(light).collect()),
        "gl_FrontLightProduct" | "gl_BackLightProduct" => {
            (array(st("gl_LightProducts"), max_of("gl_MaxLights")), || (0..max_of("gl_MaxLights")).flat_map(light_product).collect())
        }
        "gl_FrontMaterial" | "gl_BackMaterial" => {
            (st("gl_MaterialParameters"), || vec![0.0, 0.0, 0.0, 1.0, 0.2, 0.2, 0.2, 1.0, 0.8, 0.8, 0.8, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0])
        }
        "gl_LightModel" => (st("gl_LightModelParameters"), || vec![0.2, 0.2, 0.2, 1.0]),
        // The emission plus the material's ambient times the model's; alpha the diffuse alpha.
        "gl_FrontLightModelProduct" | "gl_BackLightModelProduct" => (st("gl_LightModelProducts"), || vec![0.04, 0.04, 0.04, 1.0]),
        "gl_Fog" => (st("gl_FogParameters"), || vec![0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0]),
        "gl_Point" => (st("gl_PointParameters"), || vec![1.0, 0.0, 255.0, 1.0, 1.0, 0.0, 0.0]),
        "gl_NormalScale" => (GlType::FLOAT, || vec![1.0]),
        "gl_ClipPlane" => (array(vec(4), max_of("gl_MaxClipPlanes")), || vec![0.0; 4 * max_of("gl_MaxClipPlanes") as usize]),
        "gl_TextureEnvColor" => (array(vec(4), max_of("gl_MaxTextureUnits")), || vec![0.0; 4 * max_of("gl_MaxTextureUnits") as usize]),
        "gl_EyePlaneS" | "gl_ObjectPlaneS" => (array(vec(4), max_of("gl_MaxTextureCoords")), || repeat(&[1.0, 0.0, 0.0, 0.0], max_of("gl_MaxTextureCoords"))),
        "gl_EyePlaneT" | "gl_ObjectPlaneT" => (array(vec(4), max_of("gl_MaxTextureCoords")), || repeat(&[0.0, 1.0, 0.0, 0.0], max_of("gl_MaxTextureCoords"))),
        "gl_EyePlaneR" | "gl_ObjectPlaneR" | "gl_EyePlaneQ" | "gl_ObjectPlaneQ" => {
            (array(vec(4), max_of("gl_MaxTextureCoords")), || vec![0.0; 4 * max_of("gl_MaxTextureCoords") as usize])
        }
        "gl_TextureMatrix" | "gl_TextureMatrixInverse" | "gl_TextureMatrixTranspose" | "gl_TextureMatrixInverseTranspose" => {
            (array(mat4, max_of("gl_MaxTextureCoords")), || {
                repeat(&[1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0], max_of("gl_MaxTextureCoords"))
            })
        }
        _ => return None,
    };
    Some(State { ty, initial })
}

/// Built-in constants of the fixed-function pipeline, which the core profile removed (GLSL 1.40
/// section 7.4: deprecated in 1.30).
pub(crate) const COMPAT_CONSTANTS: [&str; 4] = ["gl_MaxLights", "gl_MaxClipPlanes", "gl_MaxTextureUnits", "gl_MaxTextureCoords"];

/// Calls from older GLSL with their modern names: (old, new, wrap in `vec4(vec3(..), 1.0)`).
pub(crate) fn texture_call(name: &str) -> Option<(&'static str, bool)> {
    // Every name below starts `texture` or `shadow` (most calls are of neither).
    if name.len() < 8 || !matches!(name.as_bytes()[0], b't' | b's') {
        return None;
    }
    Some(match name {
        "texture1D" | "texture2D" | "texture3D" | "textureCube" => ("texture", false),
        "texture1DProj" | "texture2DProj" | "texture3DProj" => ("textureProj", false),
        "texture1DLod" | "texture2DLod" | "texture3DLod" | "textureCubeLod" => ("textureLod", false),
        "texture1DProjLod" | "texture2DProjLod" | "texture3DProjLod" => ("textureProjLod", false),
        "texture1DGradARB" | "texture2DGradARB" | "texture3DGradARB" | "textureCubeGradARB" => ("textureGrad", false),
        "texture2DProjGradARB" | "texture3DProjGradARB" => ("textureProjGrad", false),
        "shadow2DGradARB" => ("textureGrad", true),
        "shadow2DProjGradARB" => ("textureProjGrad", true),
        "shadow1D" | "shadow2D" => ("texture", true),
        "shadow1DProj" => ("textureProj", true),
        "shadow1DLod" => ("textureLod", true),
        "shadow1DProjLod" => ("textureProjLod", true),
        "shadow2DProj" => ("textureProj", true),
        "shadow2DLod" => ("textureLod", true),
        "shadow2DProjLod" => ("textureProjLod", true),
        // GL_EXT_texture_array's.
        "texture1DArray" | "texture2DArray" => ("texture", false),
        "texture1DArrayLod" | "texture2DArrayLod" => ("textureLod", false),
        "shadow1DArray" | "shadow2DArray" => ("texture", true),
        "shadow1DArrayLod" => ("textureLod", true),
        "texture2DRect" => ("texture", false),
        "texture2DRectGradARB" => ("textureGrad", false),
        "texture2DRectProjGradARB" => ("textureProjGrad", false),
        "shadow2DRectGradARB" => ("textureGrad", true),
        "shadow2DRectProjGradARB" => ("textureProjGrad", true),
        "texture2DRectProj" => ("textureProj", false),
        "shadow2DRect" => ("texture", true),
        "shadow2DRectProj" => ("textureProj", true),
        _ => return None,
    })
}

/// User identifiers that naga's GLSL 4.50 reserves but older GLSL does not, by the first GLSL
/// version that reserves them (`sampler` and `samplerShadow` none). A user declaration with such
/// a name is renamed to `name_`.
/// The words [`needs_rename`] answers for besides the type keywords, as lengths by first byte
/// (bit masks): most identifiers are ruled out by two loads.
const RENAMED_WORD_LENGTHS: [u32; 128] = crate::lex::length_masks(&[
    "lowp",
    "mediump",
    "highp",
    "precision",
    "flat",
    "smooth",
    "noperspective",
    "layout",
    "texture",
    "sampler",
    "samplerShadow",
    "sample",
    "subroutine",
    "patch",
    "precise",
    "coherent",
    "volatile",
    "restrict",
    "readonly",
    "writeonly",
    "buffer",
    "shared",
]);

/// Whether `name` has the first byte and length of a type keyword or of a word
/// [`needs_rename`] knows.
fn may_need_rename(name: &str) -> bool {
    crate::types::maybe_type_keyword(name) || crate::lex::length_filter_admits(&RENAMED_WORD_LENGTHS, name)
}

pub(crate) fn needs_rename(name: &str, lang: Lang) -> bool {
    let version = lang.version;
    let Some(&first) = name.as_bytes().first() else { return false };
    if !may_need_rename(name) {
        return false;
    }
    // GLSL 1.10's own types, keywords in every version: the identifiers met here most often,
    // answered by bytes (no `GlType` built, twice, as below).
    if matches!(name.as_bytes(), [b'v', b'e', b'c', b'2'..=b'4'] | [b'm', b'a', b't', b'2'..=b'4'] | [b'f', b'l', b'o', b'a', b't'] | [b'i', b'n', b't']) {
        return false;
    }
    // Type keywords of later versions (`mat4x2`, `uint` are names in GLSL 1.10).
    if let Some(t) = GlType::from_keyword(name) {
        // `GlType::is_type_keyword_in` without its sampler clauses (which no such name meets).
        return !(GlType::is_type_keyword(name, version) || lang.doubles && t.scalar() == Some(Scalar::Double));
    }
    if matches!(first, b's' | b'i' | b'u') && GlType::sampler_from_keyword(name).is_some() {
        return !GlType::is_type_keyword_in(name, lang);
    }
    // By the first byte, so that a name meets at most a few of the words (this runs for every
    // identifier written).
    let reserved_from = match (first, name) {
        (b'l', "lowp") | (b'm', "mediump") | (b'h', "highp") | (b'p', "precision") | (b'f', "flat") | (b's', "smooth") | (b'n', "noperspective") => 130,
        (b'l', "layout") => 140,
        (b't', "texture") => 130,
        (b's', "sampler" | "samplerShadow") => u32::MAX,
        (b's', "sample" | "subroutine") | (b'p', "patch" | "precise") => 400,
        (b'c', "coherent") | (b'v', "volatile") | (b'r', "restrict" | "readonly") | (b'w', "writeonly") => 420,
        (b'b', "buffer") | (b's', "shared") => 430,
        _ => return false,
    };
    version < reserved_from
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The length filter keeps every word `needs_rename` can answer `true` for: the words of
    /// its table and the type keywords of later versions.
    #[test]
    fn rename_filter_keeps_every_renamed_word() {
        let words = "lowp mediump highp precision flat smooth noperspective layout texture sampler samplerShadow sample subroutine patch precise \
                     coherent volatile restrict readonly writeonly buffer shared uint uvec2 mat2x3 mat4x2 dvec4 dmat3 double \
                     isampler1D usampler2DArray samplerCubeArray isampler2DMSArray samplerBuffer";
        for w in words.split_whitespace() {
            assert!(may_need_rename(w), "{w}");
            assert!([110, 120, 130, 140, 150, 330, 400, 410].iter().any(|&v| needs_rename(w, Lang::new(v, &[]))), "{w} is renamed in some version");
        }
        assert!(!may_need_rename("lightDirection") && !may_need_rename("") && !may_need_rename("é"));
    }
}
