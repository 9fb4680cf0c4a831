//! Scenes: what a picture needs, read from a TOML file, and how a program's uniforms and
//! attributes are filled from it by name.
//!
//! [`Scene::parse`] reads the file (unknown keys and bad values are errors naming the file, the
//! key and the line); [`Scene::default_scene`] is the built-in lit sphere. [`fill`] turns a scene
//! into values for a program's active uniforms (by the conventions of the lecture's programs and
//! of legacy GLSL) and [`attributes`] into vertex data (by the usual attribute names). This crate
//! knows the reflection, not the GPU.

pub mod mesh;
mod fill;

pub use fill::{Filled, FillReport, Value, attributes, fill, mesh_of};

use glam::{Mat3, Mat4, Vec3, Vec4};
use serde::Deserialize;
use std::path::{Path, PathBuf};

#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    #[error("cannot read scene {path}: {source}")]
    Read { path: String, source: std::io::Error },
    #[error("{path}: {message}")]
    Invalid { path: String, message: String },
}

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
    /// triangle, quad, cube, uv-sphere, torus, plane or obj.
    pub kind: String,
    pub segments: Option<u32>,
    pub rings: Option<u32>,
    pub radius: Option<f32>,
    pub major_radius: Option<f32>,
    pub minor_radius: Option<f32>,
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

/// A texture for a unit: a checkerboard or a PNG file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TextureSpec {
    pub unit: u32,
    /// checkerboard or png.
    pub kind: String,
    pub path: Option<PathBuf>,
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
    /// Where the scene came from (for messages) and what relative paths are relative to.
    #[serde(skip)]
    pub source: Option<PathBuf>,
}

impl Scene {
    /// The built-in scene: a lit sphere, one directional light, a camera.
    pub fn default_scene() -> Scene {
        Scene {
            lights: vec![Light {
                kind: "directional".into(),
                enabled: true,
                color: [1.0, 1.0, 1.0],
                ambient: [0.15, 0.15, 0.15],
                direction: Some([0.5, 0.6, 1.0]),
                position: None,
                constant: 1.0,
                linear: 0.0,
                quadratic: 0.0,
                spot_direction: None,
                spot_cutoff: None,
                spot_exponent: 0.0,
            }],
            // Texture unit 0 holds a checkerboard, so textured programs show their texturing.
            textures: vec![TextureSpec {
                unit: 0,
                kind: "checkerboard".into(),
                path: None,
                size: Some([256, 256]),
                squares: Some(16),
                colors: Some([[0.95, 0.95, 0.9, 1.0], [0.25, 0.3, 0.55, 1.0]]),
                linear: true,
                mipmaps: true,
            }],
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

    /// Parses scene TOML; `path` names it in errors and anchors relative paths.
    pub fn parse(text: &str, path: &Path) -> Result<Scene, SceneError> {
        let invalid = |message: String| SceneError::Invalid { path: path.display().to_string(), message };
        let mut s: Scene = toml::from_str(text).map_err(|e| invalid(e.to_string().trim_end().to_string()))?;
        s.source = Some(path.to_path_buf());
        s.validate().map_err(invalid)?;
        Ok(s)
    }

    fn validate(&self) -> Result<(), String> {
        let w = &self.window;
        if w.size[0] == 0 || w.size[1] == 0 || w.size[0] > 16384 || w.size[1] > 16384 {
            return Err(format!("`window.size` must be between 1 and 16384 pixels, found {:?}", w.size));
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
        let m = &self.mesh;
        match m.kind.as_str() {
            "triangle" | "quad" | "cube" | "plane" => {}
            "uv-sphere" | "torus" => {
                if m.segments.is_some_and(|s| !(3..=8192).contains(&s)) || m.rings.is_some_and(|r| !(2..=8192).contains(&r)) {
                    return Err("`mesh.segments` must be 3..=8192 and `mesh.rings` 2..=8192".into());
                }
            }
            "obj" => {
                if m.path.is_none() {
                    return Err("`mesh.path` is required for `kind = \"obj\"`".into());
                }
            }
            k => return Err(format!("`mesh.kind` = \"{k}\" is not one of triangle, quad, cube, uv-sphere, torus, plane, obj")),
        }
        let c = &self.camera;
        if !["perspective", "orthographic"].contains(&c.kind.as_str()) {
            return Err(format!("`camera.kind` = \"{}\" is not perspective or orthographic", c.kind));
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
                "checkerboard" => {}
                "png" if t.path.is_none() => return Err(format!("`texture[{i}].path` is required for a png texture")),
                "png" => {}
                k => return Err(format!("`texture[{i}].kind` = \"{k}\" is not checkerboard or png")),
            }
        }
        Ok(())
    }

    /// A path from the scene file, made relative to the scene's folder.
    pub fn resolve(&self, p: &Path) -> PathBuf {
        match self.source.as_ref().and_then(|s| s.parent()) {
            Some(dir) if p.is_relative() => dir.join(p),
            _ => p.to_path_buf(),
        }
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
}
