//! Scenes: what a picture needs, read from a TOML file, and how a program's uniforms and
//! attributes are filled from it by name.
//!
//! [`Scene::parse`] reads the file (unknown keys and bad values are errors naming the file, the
//! key and the line); [`Scene::default_scene`] is the built-in lit sphere. [`fill`] turns a scene
//! into values for a program's active uniforms and [`attributes`] into vertex data, both by the
//! naming conventions of `conventions/*.toml` (the lecture's, the cookbook's, LearnOpenGL's,
//! ogldev's, opengl-tutorial.org's) and the scene's own `conventions` file. This crate knows the
//! reflection, not the GPU.
//!
//! Scenes come from people who may be hostile: everything that sizes an allocation (window,
//! textures, mesh tessellation, `.obj` files) is bounded when the scene is parsed or the file is
//! loaded, with checked arithmetic, and every float must be finite (TOML has `inf` and `nan`).

mod conventions;
mod fill;
pub mod mesh;

pub use conventions::{Conventions, Family, MAX_CONVENTIONS_BYTES, Space, Stream, shipped as shipped_conventions};
pub use fill::{FillReport, Filled, Unfilled, Value, attributes, fill, mesh_of};

use glam::{Mat3, Mat4, Vec3, Vec4};
use serde::Deserialize;
use std::path::{Path, PathBuf};

#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    #[error("cannot read scene {path}: {source}")]
    Read { path: String, source: std::io::Error },
    #[error("{path}: {message}")]
    Invalid { path: String, message: String },
    #[error("internal error: {0}")]
    Internal(String),
}

/// The largest window or texture width or height: WebGPU's default `max_texture_dimension_2d`,
/// the largest window glsl-run opens.
pub const MAX_SIZE: u32 = 8192;

/// The most vertices a mesh may have, built-in or `.obj`.
pub const MAX_VERTICES: u64 = 4_194_304;

/// Texture units a scene may fill, 0..31 (the values a sampler uniform may take).
pub const TEXTURE_UNITS: u32 = 32;

/// The tessellation a built-in mesh gets when the scene gives none.
pub(crate) const DEFAULT_SEGMENTS: u32 = 64;
/// Segments along a torus knot when the scene gives none (it winds around several times).
pub(crate) const KNOT_SEGMENTS: u32 = 256;
pub(crate) const DEFAULT_RINGS: u32 = 32;
pub(crate) const DEFAULT_SUBDIVISIONS: u32 = 1;

fn d_size() -> [u32; 2] {
    [512, 512]
}
fn d_clear() -> [f32; 4] {
    [0.1, 0.1, 0.12, 1.0]
}
fn one() -> f32 {
    1.0
}
fn d_true() -> bool {
    true
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Window {
    #[serde(default = "d_size")]
    pub size: [u32; 2],
    #[serde(default = "d_clear")]
    pub clear: [f32; 4],
    #[serde(default)]
    pub samples: Option<u32>,
    #[serde(default = "d_true")]
    pub depth_test: bool,
    #[serde(default)]
    pub cull: Option<String>,
}

impl Default for Window {
    fn default() -> Self {
        Window { size: d_size(), clear: d_clear(), samples: None, depth_test: true, cull: None }
    }
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshSpec {
    /// triangle, quad, cube, uv-sphere, torus, torus-knot, plane or obj.
    pub kind: String,
    pub segments: Option<u32>,
    pub rings: Option<u32>,
    pub radius: Option<f32>,
    pub major_radius: Option<f32>,
    pub minor_radius: Option<f32>,
    /// For `torus-knot`: how often the tube winds around the axis (`p`) and through the hole (`q`).
    pub p: Option<u32>,
    pub q: Option<u32>,
    pub size: Option<f32>,
    pub subdivisions: Option<u32>,
    /// For `obj`: the file, relative to the scene file.
    pub path: Option<PathBuf>,
    #[serde(default)]
    pub translate: [f32; 3],
    /// Degrees about x, then y, then z.
    #[serde(default)]
    pub rotate: [f32; 3],
    #[serde(default = "unit_scale")]
    pub scale: [f32; 3],
}

impl MeshSpec {
    /// The vertices a built-in mesh will have (`None` for `obj`, known once loaded), counted with
    /// checked arithmetic; an error names the key that is out of range.
    pub fn built_in_vertices(&self) -> Result<Option<u64>, String> {
        let at_least = |key: &str, v: u32, min: u32| -> Result<u64, String> {
            if v < min {
                return Err(format!("`mesh.{key}` must be at least {min} for a {}, found {v}", self.kind));
            }
            Ok(u64::from(v))
        };
        let grid = |a: u64, b: u64| (a + 1).checked_mul(b + 1);
        let (segments, rings) = (self.segments.unwrap_or(DEFAULT_SEGMENTS), self.rings.unwrap_or(DEFAULT_RINGS));
        let n = match self.kind.as_str() {
            "triangle" => Some(3),
            "quad" => Some(4),
            "cube" => Some(24),
            // Pole to pole needs two rings; a ring around the axis needs three segments.
            "uv-sphere" => grid(at_least("segments", segments, 3)?, at_least("rings", rings, 2)?),
            // The tube's cross-section needs three rings to enclose anything.
            "torus" => grid(at_least("segments", segments, 3)?, at_least("rings", rings, 3)?),
            // Along the knot, enough segments for its turns; around the tube as a torus.
            "torus-knot" => {
                at_least("p", self.p.unwrap_or(2), 1)?;
                at_least("q", self.q.unwrap_or(3), 1)?;
                grid(at_least("segments", self.segments.unwrap_or(KNOT_SEGMENTS), 3)?, at_least("rings", rings, 3)?)
            }
            "plane" => {
                let n = at_least("subdivisions", self.subdivisions.unwrap_or(DEFAULT_SUBDIVISIONS), 1)?;
                grid(n, n)
            }
            _ => return Ok(None),
        };
        match n {
            Some(n) if n <= MAX_VERTICES => Ok(Some(n)),
            _ => {
                let keys = if self.kind == "plane" { "`mesh.subdivisions`" } else { "`mesh.segments` and `mesh.rings`" };
                let count = n.map_or_else(|| "more than 2^64".to_string(), |n| n.to_string());
                Err(format!("{keys} give a {} of {count} vertices; a built-in mesh may have at most {MAX_VERTICES} vertices", self.kind))
            }
        }
    }

    fn validate(&self) -> Result<(), String> {
        match self.kind.as_str() {
            "triangle" | "quad" | "cube" | "plane" | "uv-sphere" | "torus" | "torus-knot" => {}
            "obj" => {
                if self.path.is_none() {
                    return Err("`mesh.path` is required for `kind = \"obj\"`".into());
                }
            }
            k => return Err(format!("`mesh.kind` = \"{k}\" is not one of triangle, quad, cube, uv-sphere, torus, torus-knot, plane, obj")),
        }
        self.built_in_vertices().map(|_| ())
    }
}

fn unit_scale() -> [f32; 3] {
    [1.0; 3]
}

impl Default for MeshSpec {
    fn default() -> Self {
        MeshSpec {
            kind: "uv-sphere".into(),
            segments: Some(64),
            rings: Some(32),
            radius: Some(1.0),
            major_radius: None,
            minor_radius: None,
            p: None,
            q: None,
            size: None,
            subdivisions: None,
            path: None,
            translate: [0.0; 3],
            rotate: [0.0; 3],
            scale: [1.0; 3],
        }
    }
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Camera {
    /// perspective or orthographic.
    #[serde(default = "d_persp")]
    pub kind: String,
    #[serde(default = "d_eye")]
    pub eye: [f32; 3],
    #[serde(default)]
    pub target: [f32; 3],
    #[serde(default = "d_up")]
    pub up: [f32; 3],
    /// Vertical field of view in degrees (perspective).
    #[serde(default = "d_fov")]
    pub fov: f32,
    /// Height of the view volume (orthographic).
    #[serde(default = "d_height")]
    pub height: f32,
    #[serde(default = "d_near")]
    pub near: f32,
    #[serde(default = "d_far")]
    pub far: f32,
}

fn d_persp() -> String {
    "perspective".into()
}
fn d_eye() -> [f32; 3] {
    [0.0, 0.0, 3.0]
}
fn d_up() -> [f32; 3] {
    [0.0, 1.0, 0.0]
}
fn d_fov() -> f32 {
    45.0
}
fn d_height() -> f32 {
    2.5
}
fn d_near() -> f32 {
    0.1
}
fn d_far() -> f32 {
    100.0
}

impl Default for Camera {
    fn default() -> Self {
        Camera { kind: d_persp(), eye: d_eye(), target: [0.0; 3], up: d_up(), fov: d_fov(), height: d_height(), near: d_near(), far: d_far() }
    }
}

/// A light with the lecture's parameters (positions and directions in world space).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Light {
    /// directional, point or spot.
    pub kind: String,
    #[serde(default = "d_true")]
    pub enabled: bool,
    #[serde(default = "white")]
    pub color: [f32; 3],
    #[serde(default)]
    pub ambient: [f32; 3],
    /// Directional lights: the direction *toward* the light.
    pub direction: Option<[f32; 3]>,
    /// Point and spot lights.
    pub position: Option<[f32; 3]>,
    #[serde(default = "one")]
    pub constant: f32,
    #[serde(default)]
    pub linear: f32,
    #[serde(default)]
    pub quadratic: f32,
    /// Spot lights: the direction the cone points (from the light).
    pub spot_direction: Option<[f32; 3]>,
    /// Spot lights: half-angle of the cone in degrees.
    pub spot_cutoff: Option<f32>,
    #[serde(default)]
    pub spot_exponent: f32,
}

fn white() -> [f32; 3] {
    [1.0; 3]
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    #[serde(default = "d_ambient")]
    pub ambient: [f32; 3],
    /// k_d; also the per-vertex colour (`VertexColor`) of built-in meshes.
    #[serde(default = "d_diffuse")]
    pub diffuse: [f32; 4],
    #[serde(default = "white")]
    pub specular: [f32; 3],
    #[serde(default = "d_shininess")]
    pub shininess: f32,
    #[serde(default = "one")]
    pub strength: f32,
}

fn d_ambient() -> [f32; 3] {
    [0.15, 0.15, 0.15]
}
fn d_diffuse() -> [f32; 4] {
    [0.8, 0.35, 0.25, 1.0]
}
fn d_shininess() -> f32 {
    32.0
}

impl Default for Material {
    fn default() -> Self {
        Material { ambient: d_ambient(), diffuse: d_diffuse(), specular: white(), shininess: d_shininess(), strength: 1.0 }
    }
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fog {
    /// linear, exp or exp2.
    pub mode: String,
    #[serde(default = "d_density")]
    pub density: f32,
    #[serde(default = "one")]
    pub start: f32,
    #[serde(default = "d_end")]
    pub end: f32,
    #[serde(default = "d_fog_color")]
    pub color: [f32; 3],
}

fn d_density() -> f32 {
    0.35
}
fn d_end() -> f32 {
    5.0
}
fn d_fog_color() -> [f32; 3] {
    [0.6, 0.6, 0.65]
}

/// A texture for a unit: a checkerboard or a PNG file; a cube map of six PNG files or a
/// generated sky.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TextureSpec {
    pub unit: u32,
    /// checkerboard, png, cube (six `paths`: +X, -X, +Y, -Y, +Z, -Z) or sky.
    pub kind: String,
    pub path: Option<PathBuf>,
    /// For `cube`: the six faces, square PNGs of one size, each read top row first (row 0 at
    /// t = 0, as GL and WebGPU address cube faces, and as skybox images are drawn).
    pub paths: Option<Vec<PathBuf>>,
    pub size: Option<[u32; 2]>,
    pub squares: Option<u32>,
    pub colors: Option<[[f32; 4]; 2]>,
    #[serde(default)]
    pub linear: bool,
    #[serde(default)]
    pub mipmaps: bool,
}

#[derive(Clone, Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    #[serde(default)]
    pub window: Window,
    #[serde(default)]
    pub mesh: MeshSpec,
    #[serde(default)]
    pub camera: Camera,
    #[serde(default, rename = "light")]
    pub lights: Vec<Light>,
    #[serde(default)]
    pub material: Material,
    pub fog: Option<Fog>,
    #[serde(default, rename = "texture")]
    pub textures: Vec<TextureSpec>,
    /// Any uniform by GL name; overrides everything else.
    #[serde(default)]
    pub uniforms: toml::Table,
    /// Vertex attributes the mesh cannot name by convention: a stream (`aSplat = "normal"`) or
    /// a value every vertex gets (`aTangent = [1, 0, 0]`, `MaterialId = 2`).
    #[serde(default)]
    pub attributes: toml::Table,
    /// A course's own naming conventions (a file, or several, relative to the scene), searched
    /// before the shipped ones: `conventions = "my-course.toml"`.
    #[serde(default)]
    pub conventions: Option<OneOrMore>,
    /// The `conventions` files, read when the scene is.
    #[serde(skip)]
    pub conventions_loaded: Vec<Family>,
    /// Uniforms from the command line (`--set NAME=VALUE`), over `[uniforms]`.
    #[serde(skip)]
    pub set: toml::Table,
    /// The file had no `[[light]]`: it has the built-in scene's light.
    #[serde(skip)]
    pub light_defaulted: bool,
    /// Where the scene came from (for messages) and what relative paths are relative to.
    #[serde(skip)]
    pub source: Option<PathBuf>,
}

/// One path or a list of them.
#[derive(Clone, Debug, Deserialize)]
#[serde(untagged)]
pub enum OneOrMore {
    One(PathBuf),
    More(Vec<PathBuf>),
}

impl OneOrMore {
    pub fn paths(&self) -> &[PathBuf] {
        match self {
            OneOrMore::One(p) => std::slice::from_ref(p),
            OneOrMore::More(v) => v,
        }
    }
}

/// The built-in scene's texture: a checkerboard on unit 0.
pub fn default_texture() -> TextureSpec {
    TextureSpec {
        unit: 0,
        kind: "checkerboard".into(),
        path: None,
        paths: None,
        size: Some([256, 256]),
        squares: Some(16),
        colors: Some([[0.95, 0.95, 0.9, 1.0], [0.25, 0.3, 0.55, 1.0]]),
        linear: true,
        mipmaps: true,
    }
}

/// The sky a cube sampler reads when the scene gives its unit no cube map: blue overhead, pale at
/// the horizon, brown below, tinted red toward +x and blue toward +z (so a mirrored lookup shows).
pub fn default_sky(unit: u32) -> TextureSpec {
    TextureSpec {
        unit,
        kind: "sky".into(),
        path: None,
        paths: None,
        size: Some([64, 64]),
        squares: None,
        colors: Some([[0.25, 0.45, 0.85, 1.0], [0.85, 0.9, 0.95, 1.0]]),
        linear: true,
        mipmaps: false,
    }
}

/// The built-in scene's light: white, directional, from the upper right front.
pub fn default_light() -> Light {
    Light { enabled: true, color: [1.0, 1.0, 1.0], ambient: [0.15, 0.15, 0.15], direction: Some([0.5, 0.6, 1.0]), ..off_light() }
}

/// What a light the scene does not have reads as: off, no colour, and an attenuation that
/// divides by 1 (not by 0, which would write NaNs where the program adds the light in anyway).
pub(crate) fn off_light() -> Light {
    Light {
        kind: "directional".into(),
        enabled: false,
        color: [0.0; 3],
        ambient: [0.0; 3],
        direction: Some([0.0; 3]),
        position: None,
        constant: 1.0,
        linear: 0.0,
        quadratic: 0.0,
        spot_direction: None,
        spot_cutoff: None,
        spot_exponent: 0.0,
    }
}

impl Scene {
    /// The built-in scene: a lit sphere, one directional light, a camera.
    pub fn default_scene() -> Scene {
        Scene {
            lights: vec![default_light()],
            // Texture unit 0 holds a checkerboard, so textured programs show their texturing.
            textures: vec![default_texture()],
            ..Scene::default()
        }
    }

    pub fn name(&self) -> String {
        self.source.as_ref().map_or_else(|| "the built-in scene".to_string(), |p| p.display().to_string())
    }

    pub fn load(path: &Path) -> Result<Scene, SceneError> {
        let text = std::fs::read_to_string(path).map_err(|e| SceneError::Read { path: path.display().to_string(), source: e })?;
        Scene::parse(&text, path)
    }

    /// Parses scene TOML; `path` names it in errors and anchors relative paths. A scene without
    /// `[[light]]` gets the built-in scene's light; its `conventions` files are read here.
    pub fn parse(text: &str, path: &Path) -> Result<Scene, SceneError> {
        let invalid = |message: String| SceneError::Invalid { path: path.display().to_string(), message };
        let mut s: Scene = toml::from_str(text).map_err(|e| invalid(e.to_string().trim_end().to_string()))?;
        s.source = Some(path.to_path_buf());
        s.validate().map_err(invalid)?;
        if s.lights.is_empty() {
            s.lights.push(default_light());
            s.light_defaulted = true;
        }
        for rel in s.conventions.as_ref().map(OneOrMore::paths).unwrap_or_default() {
            let family = Family::load(&s.resolve(rel)).map_err(|e| invalid(format!("`conventions` = \"{}\": {e}", rel.display())))?;
            s.conventions_loaded.push(family);
        }
        Ok(s)
    }

    fn validate(&self) -> Result<(), String> {
        self.check_finite()?;
        let w = &self.window;
        if w.size.iter().any(|d| !(1..=MAX_SIZE).contains(d)) {
            return Err(format!(
                "`window.size` must be 1..={MAX_SIZE} pixels in each direction ({MAX_SIZE}, WebGPU's max_texture_dimension_2d, is the largest window glsl-run opens), found {:?}",
                w.size
            ));
        }
        if let Some(s) = w.samples
            && s != 1
            && s != 4
        {
            return Err(format!("`window.samples` must be 1 or 4, found {s}"));
        }
        if let Some(c) = &w.cull
            && !["none", "back", "front"].contains(&c.as_str())
        {
            return Err(format!("`window.cull` must be none, back or front, found \"{c}\""));
        }
        self.mesh.validate()?;
        let c = &self.camera;
        if !["perspective", "orthographic"].contains(&c.kind.as_str()) {
            return Err(format!("`camera.kind` = \"{}\" is not perspective or orthographic", c.kind));
        }
        if c.kind == "orthographic" && c.height <= 0.0 {
            return Err(format!("`camera.height` must be > 0, found {}", c.height));
        }
        if !(c.near > 0.0 && c.far > c.near) {
            return Err(format!("`camera.near` must be > 0 and `camera.far` > near, found near {} far {}", c.near, c.far));
        }
        if !(c.fov > 0.0 && c.fov < 180.0) {
            return Err(format!("`camera.fov` must be between 0 and 180 degrees, found {}", c.fov));
        }
        if Vec3::from(c.eye) == Vec3::from(c.target) {
            return Err("`camera.eye` and `camera.target` are the same point".into());
        }
        for (i, l) in self.lights.iter().enumerate() {
            match l.kind.as_str() {
                "directional" if l.direction.is_none() => return Err(format!("`light[{i}].direction` is required for a directional light")),
                "point" | "spot" if l.position.is_none() => return Err(format!("`light[{i}].position` is required for a {} light", l.kind)),
                "spot" if l.spot_direction.is_none() || l.spot_cutoff.is_none() => {
                    return Err(format!("`light[{i}].spot_direction` and `light[{i}].spot_cutoff` are required for a spot light"));
                }
                "directional" | "point" | "spot" => {}
                k => return Err(format!("`light[{i}].kind` = \"{k}\" is not directional, point or spot")),
            }
        }
        if let Some(f) = &self.fog
            && !["linear", "exp", "exp2"].contains(&f.mode.as_str())
        {
            return Err(format!("`fog.mode` = \"{}\" is not linear, exp or exp2", f.mode));
        }
        for (i, t) in self.textures.iter().enumerate() {
            match t.kind.as_str() {
                "checkerboard" | "sky" => {}
                "png" if t.path.is_none() => return Err(format!("`texture[{i}].path` is required for a png texture")),
                "png" => {}
                "cube" if t.paths.as_ref().is_none_or(|p| p.len() != 6) => {
                    return Err(format!("`texture[{i}].paths` must name six PNG files for a cube texture (+X, -X, +Y, -Y, +Z, -Z)"));
                }
                "cube" => {}
                k => return Err(format!("`texture[{i}].kind` = \"{k}\" is not checkerboard, png, cube or sky")),
            }
            if let (Some([w, h]), "sky") = (t.size, t.kind.as_str())
                && w != h
            {
                return Err(format!("`texture[{i}].size` of a sky must be square (a cube map's faces are), found [{w}, {h}]"));
            }
            if t.unit >= TEXTURE_UNITS {
                return Err(format!("`texture[{i}].unit` must be 0..{}, found {}", TEXTURE_UNITS - 1, t.unit));
            }
            if let Some(size) = t.size
                && size.iter().any(|d| !(1..=MAX_SIZE).contains(d))
            {
                return Err(format!("`texture[{i}].size` must be 1..={MAX_SIZE} texels in each direction (WebGPU's max_texture_dimension_2d), found {size:?}"));
            }
            if let Some(n) = t.squares
                && !(1..=MAX_SIZE).contains(&n)
            {
                return Err(format!("`texture[{i}].squares` must be 1..={MAX_SIZE}, found {n}"));
            }
        }
        Ok(())
    }

    /// Every float of the scene's own tables is a finite number (TOML allows `inf` and `nan`;
    /// they would reach sizes, matrices and counts). `[uniforms]` and `[attributes]` are checked
    /// where they are used.
    fn check_finite(&self) -> Result<(), String> {
        let mut floats: Vec<(String, &[f32])> = Vec::new();
        let w = &self.window;
        floats.push(("window.clear".into(), &w.clear));
        let m = &self.mesh;
        for (k, v) in [("radius", &m.radius), ("major_radius", &m.major_radius), ("minor_radius", &m.minor_radius), ("size", &m.size)] {
            if let Some(v) = v {
                floats.push((format!("mesh.{k}"), std::slice::from_ref(v)));
            }
        }
        floats.extend([("mesh.translate".into(), &m.translate[..]), ("mesh.rotate".into(), &m.rotate[..]), ("mesh.scale".into(), &m.scale[..])]);
        let c = &self.camera;
        floats.extend([("camera.eye".into(), &c.eye[..]), ("camera.target".into(), &c.target[..]), ("camera.up".into(), &c.up[..])]);
        for (k, v) in [("fov", &c.fov), ("height", &c.height), ("near", &c.near), ("far", &c.far)] {
            floats.push((format!("camera.{k}"), std::slice::from_ref(v)));
        }
        for (i, l) in self.lights.iter().enumerate() {
            floats.extend([(format!("light[{i}].color"), &l.color[..]), (format!("light[{i}].ambient"), &l.ambient[..])]);
            for (k, v) in [("direction", &l.direction), ("position", &l.position), ("spot_direction", &l.spot_direction)] {
                if let Some(v) = v {
                    floats.push((format!("light[{i}].{k}"), &v[..]));
                }
            }
            for (k, v) in [("constant", &l.constant), ("linear", &l.linear), ("quadratic", &l.quadratic), ("spot_exponent", &l.spot_exponent)] {
                floats.push((format!("light[{i}].{k}"), std::slice::from_ref(v)));
            }
            if let Some(v) = &l.spot_cutoff {
                floats.push((format!("light[{i}].spot_cutoff"), std::slice::from_ref(v)));
            }
        }
        let mt = &self.material;
        floats.extend([
            ("material.ambient".into(), &mt.ambient[..]),
            ("material.diffuse".into(), &mt.diffuse[..]),
            ("material.specular".into(), &mt.specular[..]),
        ]);
        floats.extend([("material.shininess".into(), std::slice::from_ref(&mt.shininess)), ("material.strength".into(), std::slice::from_ref(&mt.strength))]);
        if let Some(f) = &self.fog {
            floats.push(("fog.color".into(), &f.color[..]));
            for (k, v) in [("density", &f.density), ("start", &f.start), ("end", &f.end)] {
                floats.push((format!("fog.{k}"), std::slice::from_ref(v)));
            }
        }
        for (i, t) in self.textures.iter().enumerate() {
            if let Some([a, b]) = &t.colors {
                floats.extend([(format!("texture[{i}].colors"), &a[..]), (format!("texture[{i}].colors"), &b[..])]);
            }
        }
        match floats.iter().find_map(|(k, v)| v.iter().find(|x| !x.is_finite()).map(|x| (k, x))) {
            Some((k, x)) => Err(format!("`{k}` must be finite, found {x}")),
            None => Ok(()),
        }
    }

    /// `--set NAME=VALUE`: a uniform by its GL name (`Lights[2].color=1,0,0`, `Shininess=64`,
    /// `useTexture=true`, a sampler's unit `tex=1`), over `[uniforms]`. A value is numbers or
    /// booleans separated by commas, optionally in brackets.
    pub fn set_uniform(&mut self, assignment: &str) -> Result<(), String> {
        let (name, value) = assignment.split_once('=').ok_or_else(|| format!("--set {assignment}: expected NAME=VALUE, e.g. Lights[2].color=1,0,0"))?;
        let name = name.trim();
        if name.is_empty() {
            return Err(format!("--set {assignment}: the uniform's name is empty"));
        }
        let inner = value.trim().trim_start_matches('[').trim_end_matches(']');
        let mut items = Vec::new();
        for item in inner.split(',').map(str::trim) {
            let v = match item {
                "true" => toml::Value::Boolean(true),
                "false" => toml::Value::Boolean(false),
                _ => match (item.parse::<i64>(), item.parse::<f64>()) {
                    (Ok(i), _) => toml::Value::Integer(i),
                    (_, Ok(f)) if f.is_finite() => toml::Value::Float(f),
                    _ => return Err(format!("--set {assignment}: `{item}` is not a finite number or a boolean")),
                },
            };
            items.push(v);
        }
        let value = if items.len() == 1 { items.remove(0) } else { toml::Value::Array(items) };
        self.set.insert(name.to_string(), value);
        Ok(())
    }

    /// The textures a program is drawn with, and what was given by default: the scene's
    /// `[[texture]]`s; a scene with none gives unit 0 the built-in scene's checkerboard when only
    /// float 2D samplers read it (any other would not sample it); a unit only cube samplers read
    /// that holds no texture, or the built-in checkerboard, gets a generated sky.
    pub fn textures_for(&self, r: &glsl_run_front::Reflection) -> (Vec<TextureSpec>, Vec<String>) {
        // The unit a sampler reads: its value in [uniforms] or --set, else the program's.
        let unit_of = |t: &glsl_run_front::Texture| {
            let given = self.set.get(&t.name).or_else(|| self.uniforms.get(&t.name)).and_then(toml::Value::as_integer);
            given.and_then(|u| u32::try_from(u).ok()).unwrap_or(t.unit)
        };
        let readers = |unit: u32| r.textures.iter().filter(move |t| unit_of(t) == unit);
        let float = |t: &glsl_run_front::Texture, dim: &str| t.dimension == dim && t.sample_type == "float" && !t.multisampled;
        let mut specs = self.textures.clone();
        let mut notes = Vec::new();
        if specs.is_empty() && readers(0).next().is_some() && readers(0).all(|t| float(t, "2d")) {
            specs.push(default_texture());
            notes.push("unit 0 holds the built-in scene's checkerboard (the scene has no [[texture]])".to_string());
        }
        let mut units: Vec<u32> = r.textures.iter().map(unit_of).collect();
        units.sort_unstable();
        units.dedup();
        for unit in units {
            if !readers(unit).all(|t| float(t, "cube")) {
                continue;
            }
            let here = specs.iter().position(|s| s.unit == unit);
            if here.is_some_and(|i| specs[i] != default_texture()) {
                continue;
            }
            specs.retain(|s| s.unit != unit);
            specs.push(default_sky(unit));
            let names: Vec<&str> = readers(unit).map(|t| t.name.as_str()).collect();
            notes.push(format!("unit {unit} holds a generated sky for `{}` (no cube map on that unit)", names.join("`, `")));
        }
        (specs, notes)
    }

    /// A path from the scene file, made relative to the scene's folder.
    pub fn resolve(&self, p: &Path) -> PathBuf {
        match self.source.as_ref().and_then(|s| s.parent()) {
            Some(dir) if p.is_relative() => dir.join(p),
            _ => p.to_path_buf(),
        }
    }

    /// The rotation part of the model matrix (`mesh.rotate`).
    pub fn model_rotation(&self) -> Mat4 {
        let r = Vec3::from(self.mesh.rotate) * (std::f32::consts::PI / 180.0);
        Mat4::from_rotation_z(r.z) * Mat4::from_rotation_y(r.y) * Mat4::from_rotation_x(r.x)
    }

    /// Model, view and projection matrices (GL conventions: right-handed, clip z in [-1, 1]).
    pub fn matrices(&self, width: u32, height: u32) -> (Mat4, Mat4, Mat4) {
        let m = &self.mesh;
        let r = Vec3::from(m.rotate) * (std::f32::consts::PI / 180.0);
        let model = Mat4::from_translation(m.translate.into())
            * Mat4::from_rotation_z(r.z)
            * Mat4::from_rotation_y(r.y)
            * Mat4::from_rotation_x(r.x)
            * Mat4::from_scale(m.scale.into());
        let c = &self.camera;
        let view = Mat4::look_at_rh(c.eye.into(), c.target.into(), c.up.into());
        let aspect = width as f32 / height as f32;
        let proj = if c.kind == "orthographic" {
            let h = c.height / 2.0;
            Mat4::orthographic_rh_gl(-h * aspect, h * aspect, -h, h, c.near, c.far)
        } else {
            Mat4::perspective_rh_gl(c.fov.to_radians(), aspect, c.near, c.far)
        };
        (model, view, proj)
    }
}

/// The inverse transpose of the upper 3×3 of `m` (the normal matrix).
pub fn normal_matrix(m: Mat4) -> Mat3 {
    Mat3::from_mat4(m).inverse().transpose()
}

/// A direction transformed by the rotation part of `view`, normalized.
pub fn eye_direction(view: Mat4, d: [f32; 3]) -> Vec3 {
    (view * Vec4::from((Vec3::from(d), 0.0))).truncate().normalize_or_zero()
}

#[cfg(test)]
// Tests stop at the first surprise: `unwrap` is how they say so.
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn errors_name_the_key_and_line() {
        let e = Scene::parse("[window]\nsize = [64, 64]\ncolour = 1\n", Path::new("s.toml")).unwrap_err().to_string();
        assert!(e.contains("s.toml") && e.contains("colour") && e.contains("line 3"), "{e}");
        let e = Scene::parse("[mesh]\nkind = \"teapot\"\n", Path::new("s.toml")).unwrap_err().to_string();
        assert!(e.contains("mesh.kind") && e.contains("teapot"), "{e}");
        let e = Scene::parse("[camera]\nnear = -1.0\n", Path::new("s.toml")).unwrap_err().to_string();
        assert!(e.contains("camera.near"), "{e}");
        let e = Scene::parse("[[light]]\nkind = \"spot\"\nposition = [0, 1, 0]\n", Path::new("s.toml")).unwrap_err().to_string();
        assert!(e.contains("light[0].spot_direction"), "{e}");
    }

    #[test]
    fn default_scene_is_valid() {
        assert!(Scene::default_scene().validate().is_ok());
    }

    fn error(text: &str) -> String {
        match Scene::parse(text, Path::new("s.toml")) {
            Ok(_) => format!("accepted:\n{text}"),
            Err(e) => e.to_string(),
        }
    }

    #[test]
    fn window_sizes_and_samples_are_bounded() {
        for size in ["[0, 64]", "[64, 0]", "[8193, 64]", "[64, 8193]", "[16384, 16384]", "[4294967295, 1]"] {
            let e = error(&format!("[window]\nsize = {size}\n"));
            assert!(e.contains("`window.size`") && e.contains("1..=8192") && e.contains("largest window"), "{size}: {e}");
        }
        assert!(Scene::parse("[window]\nsize = [8192, 1]\nsamples = 4\n", Path::new("s.toml")).is_ok());
        for samples in ["0", "2", "8", "4294967295"] {
            let e = error(&format!("[window]\nsamples = {samples}\n"));
            assert!(e.contains("`window.samples` must be 1 or 4"), "{samples}: {e}");
        }
        // Out of u32's range, negative or a float: TOML's own error names the key and line.
        for size in ["[4294967296, 1]", "[-1, 64]", "[inf, 64]", "[nan, 64]", "[64.5, 64]"] {
            let e = error(&format!("[window]\nsize = {size}\n"));
            assert!(e.contains("s.toml") && e.contains("line 2") && e.contains("size"), "{size}: {e}");
        }
    }

    #[test]
    fn mesh_tessellation_is_bounded() {
        let e = error("[mesh]\nkind = \"uv-sphere\"\nsegments = 8192\nrings = 8192\n");
        assert!(e.contains("`mesh.segments` and `mesh.rings`") && e.contains("67125249 vertices") && e.contains("at most 4194304"), "{e}");
        let e = error("[mesh]\nkind = \"torus\"\nsegments = 4294967295\nrings = 4294967295\n");
        assert!(e.contains("more than 2^64") && e.contains("at most 4194304"), "{e}");
        // The default rings (32) count too.
        let e = error("[mesh]\nkind = \"uv-sphere\"\nsegments = 200000\n");
        assert!(e.contains("6600033 vertices"), "{e}");
        assert!(error("[mesh]\nkind = \"uv-sphere\"\nsegments = 100000\n").starts_with("accepted"));
        // A plane of 2047² quads has 2048² = 4194304 vertices: the most there may be.
        assert!(error("[mesh]\nkind = \"plane\"\nsubdivisions = 2047\n").starts_with("accepted"));
        let e = error("[mesh]\nkind = \"plane\"\nsubdivisions = 2048\n");
        assert!(e.contains("`mesh.subdivisions`") && e.contains("4198401 vertices"), "{e}");
        for (text, key) in [
            ("kind = \"uv-sphere\"\nsegments = 2", "`mesh.segments` must be at least 3"),
            ("kind = \"uv-sphere\"\nrings = 1", "`mesh.rings` must be at least 2"),
            ("kind = \"torus\"\nsegments = 0", "`mesh.segments` must be at least 3"),
            ("kind = \"torus-knot\"\np = 0", "`mesh.p` must be at least 1"),
            ("kind = \"torus-knot\"\nrings = 2", "`mesh.rings` must be at least 3"),
            ("kind = \"torus\"\nrings = 2", "`mesh.rings` must be at least 3"),
            ("kind = \"plane\"\nsubdivisions = 0", "`mesh.subdivisions` must be at least 1"),
        ] {
            let e = error(&format!("[mesh]\n{text}\n"));
            assert!(e.contains(key), "{text}: {e}");
        }
        // A scene made in code is checked when its mesh is built.
        let mut s = Scene::default_scene();
        s.mesh.segments = Some(8192);
        s.mesh.rings = Some(8192);
        let e = mesh_of(&s).map(|m| m.positions.len()).unwrap_err().to_string();
        assert!(e.contains("at most 4194304"), "{e}");
    }

    #[test]
    fn floats_must_be_finite() {
        for (text, key) in [
            ("[camera]\nfar = inf", "`camera.far`"),
            ("[camera]\nnear = nan", "`camera.near`"),
            ("[camera]\nkind = \"orthographic\"\nheight = inf", "`camera.height`"),
            ("[camera]\neye = [0, 0, -inf]", "`camera.eye`"),
            ("[mesh]\nkind = \"uv-sphere\"\nradius = nan", "`mesh.radius`"),
            ("[mesh]\nkind = \"plane\"\nsize = inf", "`mesh.size`"),
            ("[mesh]\nkind = \"cube\"\nscale = [1, nan, 1]", "`mesh.scale`"),
            ("[window]\nclear = [0, 0, 0, nan]", "`window.clear`"),
            ("[[light]]\nkind = \"point\"\nposition = [0, inf, 0]", "`light[0].position`"),
            ("[[light]]\nkind = \"point\"\nposition = [0, 1, 0]\nquadratic = -inf", "`light[0].quadratic`"),
            ("[material]\nshininess = nan", "`material.shininess`"),
            ("[fog]\nmode = \"linear\"\nend = inf", "`fog.end`"),
            ("[[texture]]\nunit = 0\nkind = \"checkerboard\"\ncolors = [[1, 1, 1, 1], [0, 0, 0, nan]]", "`texture[0].colors`"),
        ] {
            let e = error(&format!("{text}\n"));
            assert!(e.contains(key) && e.contains("finite"), "{text}: {e}");
        }
        let e = error("[camera]\nkind = \"orthographic\"\nheight = 0\n");
        assert!(e.contains("`camera.height` must be > 0"), "{e}");
    }

    #[test]
    fn cube_textures_need_six_faces_and_cube_samplers_get_a_sky() {
        let e = error("[[texture]]\nunit = 0\nkind = \"cube\"\npaths = [\"a.png\"]\n");
        assert!(e.contains("`texture[0].paths` must name six PNG files"), "{e}");
        let e = error("[[texture]]\nunit = 0\nkind = \"sky\"\nsize = [64, 32]\n");
        assert!(e.contains("must be square"), "{e}");
        let e = error("[[texture]]\nunit = 0\nkind = \"skybox\"\n");
        assert!(e.contains("is not checkerboard, png, cube or sky"), "{e}");
        let reflect = |fs: &str| {
            let vs = "#version 330\nin vec3 p;\nout vec3 d;\nvoid main() { d = p; gl_Position = vec4(p, 1.0); }\n";
            let files = [glsl_run_front::SourceFile::new("t.vert", vs.to_string()), glsl_run_front::SourceFile::new("t.frag", fs.to_string())];
            glsl_run_front::translate(&files, &[(glsl_run_front::Stage::Vertex, 0), (glsl_run_front::Stage::Fragment, 1)]).map(|t| t.reflection).unwrap()
        };
        let cube = reflect("#version 330\nin vec3 d;\nuniform samplerCube sky;\nout vec4 c;\nvoid main() { c = texture(sky, d); }\n");
        // The built-in scene's checkerboard on unit 0 makes way for a sky; a scene's cube map stays.
        let (specs, notes) = Scene::default_scene().textures_for(&cube);
        assert_eq!(specs, [default_sky(0)]);
        assert!(notes[0].contains("generated sky for `sky`"), "{notes:?}");
        let given = Scene::parse("[[texture]]\nunit = 0\nkind = \"sky\"\nsize = [8, 8]\n", Path::new("s.toml")).unwrap();
        assert_eq!(given.textures_for(&cube), (given.textures.clone(), vec![]));
        // A 2D sampler on a scene without textures gets the checkerboard; a cube on unit 3 a sky.
        let both = reflect(
            "#version 330\nin vec3 d;\nuniform sampler2D a;\nuniform samplerCube b;\nout vec4 c;\nvoid main() { c = texture(a, d.xy) + texture(b, d); }\n",
        );
        let mut s = Scene::parse("", Path::new("s.toml")).unwrap();
        s.set_uniform("b=3").unwrap();
        let (specs, notes) = s.textures_for(&both);
        assert_eq!(specs, [default_texture(), default_sky(3)], "{notes:?}");
    }

    #[test]
    fn textures_are_bounded() {
        for (text, key) in [
            ("unit = 32\nkind = \"checkerboard\"", "`texture[0].unit` must be 0..31"),
            ("unit = 0\nkind = \"checkerboard\"\nsize = [65536, 65537]", "`texture[0].size` must be 1..=8192"),
            ("unit = 0\nkind = \"checkerboard\"\nsize = [0, 4]", "`texture[0].size` must be 1..=8192"),
            ("unit = 0\nkind = \"checkerboard\"\nsquares = 0", "`texture[0].squares` must be 1..=8192"),
            ("unit = 0\nkind = \"checkerboard\"\nsquares = 4294967295", "`texture[0].squares` must be 1..=8192"),
        ] {
            let e = error(&format!("[[texture]]\n{text}\n"));
            assert!(e.contains(key), "{text}: {e}");
        }
        assert!(error("[[texture]]\nunit = 31\nkind = \"checkerboard\"\nsize = [8192, 8192]\nsquares = 8192\n").starts_with("accepted"));
    }
}
