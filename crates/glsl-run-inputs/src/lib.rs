//! What a draw reads, independent of the API that draws it: vertex data by attribute name,
//! uniform values, RGBA8 textures, and OpenGL's render state. glsl-run's wgpu runtime
//! (`glsl-run-gpu`) and its OpenGL reference (`glsl-run-gl`) take the same inputs, so a scene or
//! a `.shader_test` script can be replayed on both and the pictures compared.

/// Components of a value, flattened (matrices column by column).
#[derive(Clone, Debug, PartialEq)]
pub enum UniformValue {
    Float(Vec<f32>),
    /// `double`s (GLSL 4.00), kept at full precision.
    Double(Vec<f64>),
    Int(Vec<i32>),
    Uint(Vec<u32>),
    Bool(Vec<bool>),
}

impl UniformValue {
    pub fn len(&self) -> usize {
        match self {
            UniformValue::Float(v) => v.len(),
            UniformValue::Double(v) => v.len(),
            UniformValue::Int(v) => v.len(),
            UniformValue::Uint(v) => v.len(),
            UniformValue::Bool(v) => v.len(),
        }
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    pub fn f32_at(&self, i: usize) -> f32 {
        match self {
            UniformValue::Float(v) => v[i],
            UniformValue::Double(v) => v[i] as f32,
            UniformValue::Int(v) => v[i] as f32,
            UniformValue::Uint(v) => v[i] as f32,
            UniformValue::Bool(v) => f32::from(u8::from(v[i])),
        }
    }
    pub fn f64_at(&self, i: usize) -> f64 {
        match self {
            UniformValue::Float(v) => f64::from(v[i]),
            UniformValue::Double(v) => v[i],
            UniformValue::Int(v) => f64::from(v[i]),
            UniformValue::Uint(v) => f64::from(v[i]),
            UniformValue::Bool(v) => f64::from(u8::from(v[i])),
        }
    }
    pub fn i32_at(&self, i: usize) -> i32 {
        match self {
            UniformValue::Float(v) => v[i] as i32,
            UniformValue::Double(v) => v[i] as i32,
            UniformValue::Int(v) => v[i],
            UniformValue::Uint(v) => v[i] as i32,
            UniformValue::Bool(v) => i32::from(v[i]),
        }
    }
    pub fn u32_at(&self, i: usize) -> u32 {
        match self {
            UniformValue::Float(v) => v[i] as u32,
            UniformValue::Double(v) => v[i] as u32,
            UniformValue::Int(v) => v[i] as u32,
            UniformValue::Uint(v) => v[i],
            UniformValue::Bool(v) => u32::from(v[i]),
        }
    }
    pub fn truthy(&self, i: usize) -> bool {
        match self {
            UniformValue::Float(v) => v[i] != 0.0,
            UniformValue::Double(v) => v[i] != 0.0,
            UniformValue::Int(v) => v[i] != 0,
            UniformValue::Uint(v) => v[i] != 0,
            UniformValue::Bool(v) => v[i],
        }
    }
}

/// GL primitive modes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Topology {
    Points,
    Lines,
    LineStrip,
    LineLoop,
    Triangles,
    TriangleStrip,
    TriangleFan,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Cull {
    #[default]
    None,
    Back,
    Front,
}

/// Render state (OpenGL's defaults: depth test off, no culling).
#[derive(Clone, Copy, Debug, Default)]
pub struct DrawState {
    pub depth_test: bool,
    pub cull: Cull,
}

#[derive(Clone, Debug)]
pub enum VertexValues {
    F32(Vec<f32>),
    I32(Vec<i32>),
    U32(Vec<u32>),
}

impl VertexValues {
    pub fn len(&self) -> usize {
        match self {
            VertexValues::F32(v) => v.len(),
            VertexValues::I32(v) => v.len(),
            VertexValues::U32(v) => v.len(),
        }
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// One attribute's data: `components` values per vertex.
#[derive(Clone, Debug)]
pub struct VertexAttribute {
    pub name: String,
    pub components: u32,
    pub values: VertexValues,
}

/// What a draw call reads.
#[derive(Clone, Debug)]
pub struct VertexInput {
    pub topology: Topology,
    /// Vertices (without indices) or indices to draw.
    pub count: u32,
    pub attributes: Vec<VertexAttribute>,
    pub indices: Option<Vec<u32>>,
    /// Attributes with no data read GL's current value (0, 0, 0, 1) instead of failing (as
    /// `.shader_test` files expect; scenes want the error).
    pub constant_missing: bool,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Filter {
    #[default]
    Nearest,
    Linear,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Wrap {
    #[default]
    ClampToEdge,
    Repeat,
    MirroredRepeat,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum TextureDim {
    D1,
    #[default]
    D2,
    D2Array,
    D3,
    Cube,
    /// A 1D array texture (`height` 1, `layers` layers); WebGPU holds it as a 2D array texture
    /// of height 1.
    D1Array,
    /// A rectangle texture (GL_TEXTURE_RECTANGLE: one level, read by `sampler2DRect` in
    /// texel coordinates); WebGPU holds it as a 2D texture.
    Rect,
}

/// An RGBA8 texture to upload. `data` holds `width × height × layers` texels, row 0 first: row 0
/// is texture coordinate t = 0, GL's bottom row (texel addressing is the same in GL and WebGPU,
/// so no flip is needed). Cube maps have 6 layers (+X, −X, +Y, −Y, +Z, −Z).
#[derive(Clone, Debug)]
pub struct TextureDesc {
    pub width: u32,
    pub height: u32,
    pub layers: u32,
    pub dim: TextureDim,
    pub data: Vec<u8>,
    pub filter: Filter,
    pub wrap: Wrap,
    /// Build a full mip chain (box filter) and sample it with the filter between levels.
    pub mipmaps: bool,
}

/// The next mip level of an RGBA8 image: half the size, box-filtered (odd edges clamp). Both
/// runtimes upload these same levels, so mipmapped sampling reads the same texels.
pub fn downsample(data: &[u8], w: u32, h: u32, layers: u32) -> (Vec<u8>, u32, u32) {
    let (nw, nh) = ((w / 2).max(1), (h / 2).max(1));
    let mut out = vec![0u8; (nw * nh * layers * 4) as usize];
    for l in 0..layers {
        for y in 0..nh {
            for x in 0..nw {
                for c in 0..4 {
                    let mut sum = 0u32;
                    for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                        let sx = (2 * x + dx).min(w - 1);
                        let sy = (2 * y + dy).min(h - 1);
                        sum += u32::from(data[(((l * h + sy) * w + sx) * 4 + c) as usize]);
                    }
                    out[(((l * nh + y) * nw + x) * 4 + c) as usize] = ((sum + 2) / 4) as u8;
                }
            }
        }
    }
    (out, nw, nh)
}
