//! OpenGL's built-in names from the compatibility profile (GLSL 1.10-1.30 and `compatibility`):
//! attributes such as `gl_Vertex`, varyings such as `gl_FrontColor`/`gl_TexCoord`, the
//! fixed-function matrices, and the ones glsl-run refuses with a reason.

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
pub(crate) const IGNORED_VS_OUTPUTS: [&str; 2] = ["gl_BackColor", "gl_BackSecondaryColor"];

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
        "gl_LightSource" | "gl_LightModel" | "gl_FrontLightModelProduct" | "gl_BackLightModelProduct" | "gl_FrontLightProduct" | "gl_BackLightProduct" => {
            "fixed-function lighting state is not modelled; declare your own light uniforms"
        }
        "gl_FrontMaterial" | "gl_BackMaterial" => "fixed-function material state is not modelled; declare your own uniforms",
        "gl_Fog" => "fixed-function fog state is not modelled; declare your own fog uniforms",
        "gl_TextureMatrix" | "gl_TextureMatrixInverse" | "gl_TextureMatrixTranspose" | "gl_TextureMatrixInverseTranspose" => {
            "texture matrices are not modelled; declare a mat4 uniform"
        }
        "gl_ClipVertex" | "gl_ClipPlane" | "gl_CullDistance" => "user clip planes are not supported",
        "gl_Point" => "point parameters are not modelled (WebGPU points are one pixel)",
        "gl_NormalScale" | "gl_TextureEnvColor" | "gl_EyePlaneS" | "gl_EyePlaneT" | "gl_EyePlaneR" | "gl_EyePlaneQ" | "gl_ObjectPlaneS" | "gl_ObjectPlaneT"
        | "gl_ObjectPlaneR" | "gl_ObjectPlaneQ" => "this fixed-function state is not modelled; declare your own uniform",
        "gl_SecondaryColor" => return None,
        _ => return None,
    })
}

/// Built-in constants of the fixed-function pipeline, which the core profile removed (GLSL 1.40
/// section 7.4: deprecated in 1.30).
pub(crate) const COMPAT_CONSTANTS: [&str; 4] = ["gl_MaxLights", "gl_MaxClipPlanes", "gl_MaxTextureUnits", "gl_MaxTextureCoords"];

/// Calls from older GLSL with their modern names: (old, new, wrap in `vec4(vec3(..), 1.0)`).
pub(crate) fn texture_call(name: &str) -> Option<(&'static str, bool)> {
    Some(match name {
        "texture1D" | "texture2D" | "texture3D" | "textureCube" => ("texture", false),
        "texture1DProj" | "texture2DProj" | "texture3DProj" => ("textureProj", false),
        "texture1DLod" | "texture2DLod" | "texture3DLod" | "textureCubeLod" => ("textureLod", false),
        "texture1DProjLod" | "texture2DProjLod" | "texture3DProjLod" => ("textureProjLod", false),
        "texture2DGradARB" => ("textureGrad", false),
        "shadow2D" => ("texture", true),
        "shadow2DProj" => ("textureProj", true),
        "shadow2DLod" => ("textureLod", true),
        "shadow2DProjLod" => ("textureProjLod", true),
        _ => return None,
    })
}

/// User identifiers that naga's GLSL 4.50 reserves but older GLSL does not, by the first GLSL
/// version that reserves them (`sampler` and `samplerShadow` none). A user declaration with such
/// a name is renamed to `name_`.
pub(crate) fn needs_rename(name: &str, lang: Lang) -> bool {
    let version = lang.version;
    // Type keywords of later versions (`mat4x2`, `uint` are names in GLSL 1.10).
    if (GlType::from_keyword(name).is_some() || GlType::sampler_from_keyword(name).is_some()) && !GlType::is_type_keyword_in(name, lang) {
        return true;
    }
    let reserved_from = match name {
        "lowp" | "mediump" | "highp" | "precision" | "flat" | "smooth" | "noperspective" => 130,
        "layout" => 140,
        "texture" => 130,
        "sampler" | "samplerShadow" => u32::MAX,
        "sample" | "subroutine" | "patch" | "precise" => 400,
        "coherent" | "volatile" | "restrict" | "readonly" | "writeonly" => 420,
        "buffer" | "shared" => 430,
        _ => return false,
    };
    version < reserved_from
}
