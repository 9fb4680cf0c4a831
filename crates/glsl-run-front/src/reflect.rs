//! The reflection of a linked program: what a runtime needs to feed it, by OpenGL names.
//!
//! Written to `<name>.reflect.json` by `glsl-run translate -o`, and read by the runtime to lay
//! out vertex buffers (attributes by name and location), to write uniforms at their std140
//! offsets by GL name (`Lights[2].color`), and to bind textures per texture unit.

mod build;

pub(crate) use build::build_reflection;

use crate::source::Stage;
use serde::{Deserialize, Serialize};
use std::borrow::Cow;

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Reflection {
    /// `#version` of the sources (110 when absent).
    pub glsl_version: u32,
    pub stages: Vec<Stage>,
    /// Every active uniform (samplers excluded; they are in `textures`), by GL name.
    pub uniforms: Vec<Uniform>,
    /// Uniforms that are declared but never used (OpenGL calls them inactive).
    pub inactive_uniforms: Vec<String>,
    pub uniform_buffers: Vec<UniformBuffer>,
    pub attributes: Vec<Attribute>,
    pub varyings: Vec<Varying>,
    pub fragment_outputs: Vec<FragmentOutput>,
    pub textures: Vec<Texture>,
    pub conventions: Conventions,
    /// With `check_nonfinite`: the location of the extra fragment output recording, per pixel,
    /// whether the program's colour outputs held a NaN (red = 1) or an infinity (green = 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nonfinite_output: Option<u32>,
    /// With `check_nonfinite`: the sites where the program may compute a NaN or an infinity,
    /// each recording per pixel (or vertex) into one storage buffer.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub site_trace: Option<SiteTrace>,
}

/// The storage buffer the sites of `Options::check_nonfinite` record into, and the sites.
///
/// The buffer is `u32` words: a header of `header_words` the host writes (target width, height,
/// vertices recorded, words per bit plane `P` = sites / 32 rounded up, the first word of the
/// fragment records, the first word of the vertex records), then per pixel (`y * width + x`, GL's
/// bottom-left origin) two bit planes of `P` words: bit `id` of the first is set where site `id`'s
/// own condition held (the fault starts there), of the second where a NaN or an infinity entered
/// it; then the same per vertex (by `gl_VertexID`).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct SiteTrace {
    pub group: u32,
    pub binding: u32,
    /// The stages that record (a vertex stage needs writable storage in vertex shaders).
    pub stages: Vec<Stage>,
    pub header_words: u32,
    pub sites: Vec<TracedSite>,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct TracedSite {
    pub id: u32,
    pub stage: Stage,
    /// Where it is in the user's file (line and column from 1).
    pub file: String,
    pub line: u32,
    pub column: u32,
    /// `/`, `pow`, `normalize`, ...
    pub what: String,
    /// The expression as the user wrote it (white space collapsed).
    pub text: String,
    /// When GLSL leaves it undefined.
    pub why: String,
    /// Whether its value can reach an output (a colour, `gl_Position`, a varying the fragment
    /// stage reads, a `discard`): where not, a NaN there cannot change the picture.
    pub reaches_output: bool,
}

/// The places of one uniform, one per stage that uses it.
pub type Locations = arrayvec::ArrayVec<UniformLocation, 2>;

/// Where one uniform lives in one stage's buffer.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, Eq)]
pub struct UniformLocation {
    pub stage: Stage,
    pub group: u32,
    pub binding: u32,
    /// Byte offset of element 0 in the buffer.
    pub offset: u32,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Uniform {
    /// The GL name, as `glGetActiveUniform` reports it: `Shininess`, `Lights[2].color`, `w[0]`
    /// (an array of a basic type is one entry of `array_size` elements). Names of up to 24
    /// bytes, nearly all of them, are stored inline (a program has one per struct-array leaf).
    pub name: compact_str::CompactString,
    /// GL type of one element: `float`, `vec3`, `bool`, `mat2`...
    #[serde(rename = "type")]
    pub gl_type: Cow<'static, str>,
    /// How each component is stored: `f32`, `i32` or `u32` (bools are `u32`, 0 or 1).
    pub storage: Cow<'static, str>,
    pub array_size: u32,
    /// Bytes between array elements (0 when not an array).
    pub array_stride: u32,
    /// Bytes between matrix columns (0 when not a matrix).
    pub matrix_stride: u32,
    /// Bytes one element occupies (a `mat3` is 48: three columns of 16).
    pub size: u32,
    /// The uniform block, for members of a declared `uniform Block { ... }`.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub block: Option<String>,
    /// A legacy built-in such as `gl_ModelViewMatrix`, for the runtime to fill.
    #[serde(skip_serializing_if = "std::ops::Not::not", default)]
    pub builtin: bool,
    /// One entry per stage that uses the uniform (each stage has its own buffer; a program has
    /// at most two stages, so the list lives inline).
    pub locations: Locations,
    /// The declared initializer, components flattened (matrices column-major).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub default: Option<serde_json::Value>,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, Eq)]
pub struct UniformBuffer {
    /// `vertex default block`, `fragment default block`, or the declared block name.
    pub name: String,
    pub group: u32,
    pub binding: u32,
    pub size: u32,
    pub stages: Vec<Stage>,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, Eq)]
pub struct Attribute {
    pub name: String,
    #[serde(rename = "type")]
    pub gl_type: String,
    pub location: u32,
    #[serde(skip_serializing_if = "std::ops::Not::not", default)]
    pub builtin: bool,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, Eq)]
pub struct Varying {
    /// The name both stages use (for a built-in, the vertex stage's: `gl_FrontColor`).
    pub name: String,
    #[serde(rename = "type")]
    pub gl_type: String,
    pub location: u32,
    /// Locations taken (arrays and blocks take several).
    pub slots: u32,
    /// `smooth`, `flat` or `noperspective`.
    pub interpolation: String,
    /// `center`, `centroid` or `sample`.
    pub sampling: String,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, Eq)]
pub struct FragmentOutput {
    pub name: String,
    #[serde(rename = "type")]
    pub gl_type: String,
    pub location: u32,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, Eq)]
pub struct Texture {
    /// GL name of the sampler uniform: `img`, `material.diffuse`, `shadowMaps[1]`.
    pub name: String,
    #[serde(rename = "type")]
    pub gl_type: String,
    /// `1d`, `2d`, `2d-array`, `3d`, `cube`, `cube-array`.
    pub dimension: String,
    /// `float`, `int`, `uint` or `depth` (a shadow sampler: compare sampling).
    pub sample_type: String,
    pub multisampled: bool,
    pub group: u32,
    pub texture_binding: u32,
    pub sampler_binding: u32,
    /// The texture unit the sampler reads until the program sets it (GL's default: 0).
    pub unit: u32,
    pub stages: Vec<Stage>,
}

/// How the generated WGSL keeps OpenGL's conventions; a runtime must do its part.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, Eq)]
pub struct Conventions {
    /// The vertex stage maps GL clip depth [-w, w] to WebGPU's [0, w]: `z' = (z + w) / 2`.
    pub depth_remapped: bool,
    /// The vertex stage negates clip y, so framebuffer row 0 is GL's bottom row, `gl_FragCoord`
    /// and derivatives are GL's, and read-back images are bottom-up as from `glReadPixels`.
    pub y_flipped: bool,
    /// The front-face winding the pipeline must use so `gl_FrontFacing` and culling match GL's
    /// counter-clockwise default after the y flip: `cw`.
    pub pipeline_front_face: String,
}
