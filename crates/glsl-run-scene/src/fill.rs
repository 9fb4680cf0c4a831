//! Filling a program from a scene, by name: uniforms by the naming conventions of
//! `conventions.rs` (the lecture's `MVPMatrix`, the cookbook's `Light.Ld`, LearnOpenGL's
//! `lightPos`, ogldev's `gWVP`, ...), then the scene's `[uniforms]` table and `--set` over them;
//! attributes by the same tables (`VertexPosition`, `aPos`, `vertexUV`, ...) from the mesh's
//! streams, tangents included.
//!
//! Positions and directions are given in the space the program works in: world space when it
//! has a model matrix (`model`, `gWorld`, `M`), eye space when it has a model-view or normal matrix
//! and no model matrix (the lecture's, the cookbook's), the mesh's own space otherwise; a rule may
//! name its space instead (`LightPosition_worldspace`, `gCameraLocalPos`).

use crate::conventions::{
    Candidate, Conventions, FogValue, LightValue, MaterialValue, Matrix, MatrixOp, Pick, Quantity, STREAMS, Source, Space, Stream, first_index,
};
use crate::mesh::{self, Mesh};
use crate::{DEFAULT_RINGS, DEFAULT_SEGMENTS, DEFAULT_SUBDIVISIONS, Fog, Light, Scene, SceneError, eye_direction, normal_matrix};
use glam::{Mat3, Mat4, Vec3, Vec4};
use glsl_run_front::{Reflection, Uniform};
use glsl_run_inputs::{VertexAttribute, VertexValues};

/// A uniform value: components flattened, matrices column by column.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Float(Vec<f32>),
    Int(Vec<i32>),
    Bool(Vec<bool>),
}

impl Value {
    fn extend(&mut self, other: Value) -> Option<()> {
        match (self, other) {
            (Value::Float(a), Value::Float(b)) => a.extend(b),
            (Value::Int(a), Value::Int(b)) => a.extend(b),
            (Value::Bool(a), Value::Bool(b)) => a.extend(b),
            _ => return None,
        }
        Some(())
    }
}

/// One uniform filled, and where the value came from.
#[derive(Clone, Debug)]
pub struct Filled {
    pub name: String,
    pub value: Value,
    /// What the value is and which convention gave it: `light 0 (directional): direction toward
    /// the light, eye space [lecture: LightDirection]`, `[uniforms] in scene.toml`.
    pub source: String,
    /// A member of a light the scene does not have: written as a light that is off (zero
    /// colours, constant attenuation 1), listed in [`FillReport::lights_off`] rather than shown.
    pub light_off: bool,
}

/// An active uniform no convention fills.
#[derive(Clone, Debug, PartialEq)]
pub struct Unfilled {
    pub name: String,
    /// The closest name a convention knows, and its family, when it looks like a misspelling.
    pub closest: Option<(String, String)>,
}

#[derive(Clone, Debug)]
pub struct FillReport {
    pub filled: Vec<Filled>,
    /// Active uniforms that got no value (GL leaves them at zero) and have no initializer.
    pub unfilled: Vec<Unfilled>,
    /// `[uniforms]` keys naming uniforms the program declares but never uses (ignored).
    pub inactive: Vec<String>,
    /// Light-array elements and light structs the scene has no light for: they are off.
    pub lights_off: Vec<String>,
    /// The space positions and directions are given in, and why.
    pub space: Space,
    pub space_why: String,
    /// The scene has no `[fog]` and the program reads fog values: the default fog gave them.
    pub default_fog: bool,
    /// The scene's model-view and projection matrices (column-major): what a compatibility
    /// context's fixed-function matrix stacks hold for the same scene.
    pub modelview: [f32; 16],
    pub projection: [f32; 16],
}

/// Components a GL type holds (a double type as many as its single-precision twin).
fn components(gl_type: &str) -> usize {
    let gl_type = gl_type.strip_prefix('d').filter(|t| t.starts_with("mat") || t.starts_with("vec")).unwrap_or(gl_type);
    match gl_type {
        "mat2" => 4,
        "mat3" => 9,
        "mat4" => 16,
        "mat2x3" | "mat3x2" => 6,
        "mat2x4" | "mat4x2" => 8,
        "mat3x4" | "mat4x3" => 12,
        t if t.ends_with("vec2") => 2,
        t if t.ends_with("vec3") => 3,
        t if t.ends_with("vec4") => 4,
        _ => 1,
    }
}

/// A quantity before it takes the uniform's type.
enum Raw {
    Vec(Vec4),
    Scalar(f32),
    Int(i32),
    Bool(bool),
    Mat(Mat4),
    Mat3(Mat3),
}

/// `raw` as a value of the uniform's GL type, when it converts (a vector to its first
/// components, a matrix to its upper-left 3×3; never a vector to a matrix).
fn typed(raw: Raw, gl_type: &str) -> Option<Value> {
    let int = matches!(gl_type, "int" | "uint");
    Some(match raw {
        Raw::Vec(v) => {
            let a = v.to_array();
            Value::Float(match gl_type {
                "vec4" => a.to_vec(),
                "vec3" => a[..3].to_vec(),
                "vec2" => a[..2].to_vec(),
                "float" => a[..1].to_vec(),
                _ => return None,
            })
        }
        Raw::Scalar(x) if gl_type == "float" => Value::Float(vec![x]),
        Raw::Scalar(x) if int => Value::Int(vec![x as i32]),
        Raw::Int(i) if int => Value::Int(vec![i]),
        Raw::Int(i) if gl_type == "float" => Value::Float(vec![i as f32]),
        Raw::Int(i) if gl_type == "bool" => Value::Bool(vec![i != 0]),
        Raw::Bool(b) if gl_type == "bool" => Value::Bool(vec![b]),
        Raw::Bool(b) if int => Value::Int(vec![i32::from(b)]),
        Raw::Bool(b) if gl_type == "float" => Value::Float(vec![f32::from(u8::from(b))]),
        Raw::Mat(m) if gl_type == "mat4" => Value::Float(m.to_cols_array().to_vec()),
        Raw::Mat(m) if gl_type == "mat3" => Value::Float(Mat3::from_mat4(m).to_cols_array().to_vec()),
        Raw::Mat3(m) if gl_type == "mat3" => Value::Float(m.to_cols_array().to_vec()),
        _ => return None,
    })
}

/// A constant of a rule as one element of the uniform.
fn constant_value(c: &[f64], u: &Uniform) -> Option<Value> {
    if c.len() != components(&u.gl_type) {
        return None;
    }
    Some(match u.storage.as_ref() {
        "i32" => Value::Int(c.iter().map(|x| *x as i32).collect()),
        "u32" if u.gl_type.starts_with('b') => Value::Bool(c.iter().map(|x| *x != 0.0).collect()),
        "u32" => Value::Int(c.iter().map(|x| *x as i32).collect()),
        _ => Value::Float(c.iter().map(|x| *x as f32).collect()),
    })
}

fn mean(v: [f32; 3]) -> f32 {
    (v[0] + v[1] + v[2]) / 3.0
}

/// Whether a light is one a pick takes.
fn qualifies(l: &Light, p: Pick) -> bool {
    match p {
        Pick::Any => true,
        Pick::On => l.enabled,
        Pick::Directional => l.enabled && l.kind == "directional",
        Pick::Point => l.enabled && l.kind == "point",
        Pick::Spot => l.enabled && l.kind == "spot",
        Pick::Local => l.enabled && l.kind != "directional",
    }
}

/// The fog a program reading fog values gets when the scene has none.
fn default_fog() -> Fog {
    Fog { mode: "linear".into(), density: 0.35, start: 1.0, end: 5.0, color: [0.6, 0.6, 0.65] }
}

struct Ctx<'s> {
    scene: &'s Scene,
    model: Mat4,
    view: Mat4,
    proj: Mat4,
    width: u32,
    height: u32,
    fog: Fog,
}

impl Ctx<'_> {
    fn mv(&self) -> Mat4 {
        self.view * self.model
    }

    fn matrix(&self, m: Matrix, op: MatrixOp) -> Mat4 {
        let x = match m {
            Matrix::Model => self.model,
            Matrix::View => self.view,
            Matrix::Projection => self.proj,
            Matrix::ModelView => self.mv(),
            Matrix::Mvp => self.proj * self.mv(),
            Matrix::ViewProjection => self.proj * self.view,
        };
        match op {
            MatrixOp::None => x,
            MatrixOp::Inverse => x.inverse(),
            MatrixOp::Transpose => x.transpose(),
            MatrixOp::InverseTranspose => x.inverse().transpose(),
        }
    }

    /// A world-space point in `space`.
    fn point_in(&self, p: Vec3, space: Space) -> Vec3 {
        match space {
            Space::World => p,
            Space::Eye => (self.view * Vec4::from((p, 1.0))).truncate(),
            Space::Object => (self.model.inverse() * Vec4::from((p, 1.0))).truncate(),
        }
    }

    /// A world-space direction in `space`, normalized.
    fn direction_in(&self, d: Vec3, space: Space) -> Vec3 {
        match space {
            Space::World => d.normalize_or_zero(),
            Space::Eye => eye_direction(self.view, d.to_array()),
            Space::Object => (self.model.inverse() * Vec4::from((d, 0.0))).truncate().normalize_or_zero(),
        }
    }

    fn target(&self) -> Vec3 {
        Vec3::from(self.scene.camera.target)
    }

    fn to_viewer(&self, space: Space) -> Vec3 {
        match space {
            Space::Eye => Vec3::Z,
            s => self.direction_in(Vec3::from(self.scene.camera.eye) - self.target(), s),
        }
    }

    /// Direction toward the light (for a point or spot light: from the origin of the space).
    fn to_light(&self, l: &Light, space: Space) -> Vec3 {
        match l.kind.as_str() {
            "directional" => self.direction_in(Vec3::from(l.direction.unwrap_or([0.0, 0.0, 1.0])), space),
            _ => self.point_in(Vec3::from(l.position.unwrap_or_default()), space).normalize_or_zero(),
        }
    }

    /// A point for the light: its position, or for a directional light a lamp along its
    /// direction from the camera's target, twice as far as the camera.
    fn lamp(&self, l: &Light) -> Vec3 {
        match l.kind.as_str() {
            "directional" => {
                let distance = (Vec3::from(self.scene.camera.eye) - self.target()).length() * 2.0;
                self.target() + Vec3::from(l.direction.unwrap_or([0.0, 0.0, 1.0])).normalize_or_zero() * distance
            }
            _ => Vec3::from(l.position.unwrap_or_default()),
        }
    }

    fn light_value(&self, v: LightValue, l: &Light, space: Space) -> Raw {
        let local = l.kind != "directional";
        let cutoff = l.spot_cutoff.unwrap_or(180.0);
        match v {
            LightValue::Position if local => Raw::Vec(Vec4::from((self.point_in(Vec3::from(l.position.unwrap_or_default()), space), 1.0))),
            LightValue::Position => Raw::Vec(Vec4::from((self.to_light(l, space), 0.0))),
            LightValue::Point => Raw::Vec(Vec4::from((self.point_in(self.lamp(l), space), 1.0))),
            LightValue::ToLight => Raw::Vec(Vec4::from((self.to_light(l, space), 0.0))),
            LightValue::Direction => {
                let d = match l.kind.as_str() {
                    "spot" => self.direction_in(Vec3::from(l.spot_direction.unwrap_or([0.0, -1.0, 0.0])), space),
                    "directional" => -self.to_light(l, space),
                    _ => self.direction_in(self.target() - Vec3::from(l.position.unwrap_or_default()), space),
                };
                Raw::Vec(Vec4::from((d, 0.0)))
            }
            LightValue::HalfVector => Raw::Vec(Vec4::from(((self.to_light(l, space) + self.to_viewer(space)).normalize_or_zero(), 0.0))),
            LightValue::Color | LightValue::Specular => Raw::Vec(Vec4::from((Vec3::from(l.color), 1.0))),
            LightValue::Ambient => Raw::Vec(Vec4::from((Vec3::from(l.ambient), 1.0))),
            LightValue::AmbientIntensity => Raw::Scalar(mean(l.ambient)),
            LightValue::DiffuseIntensity => Raw::Scalar(if l.enabled { 1.0 } else { 0.0 }),
            LightValue::Constant => Raw::Scalar(l.constant),
            LightValue::Linear => Raw::Scalar(l.linear),
            LightValue::Quadratic => Raw::Scalar(l.quadratic),
            LightValue::Enabled => Raw::Bool(l.enabled),
            LightValue::Local => Raw::Bool(local),
            LightValue::Spot => Raw::Bool(l.kind == "spot"),
            LightValue::SpotCosCutoff => Raw::Scalar(cutoff.to_radians().cos()),
            LightValue::SpotCosInnerCutoff => Raw::Scalar((cutoff - 5.0).max(0.0).to_radians().cos()),
            LightValue::SpotCutoffDegrees => Raw::Scalar(cutoff),
            LightValue::SpotCutoffRadians => Raw::Scalar(cutoff.to_radians()),
            LightValue::SpotExponent => Raw::Scalar(l.spot_exponent),
            // Counted by the caller.
            LightValue::Count => Raw::Int(0),
        }
    }

    /// The light a rule takes: the N-th light a pick accepts for an indexed name, else the first
    /// light of the first pick that finds one.
    fn pick(&self, picks: &[Pick], index: Option<usize>) -> Option<(usize, &Light)> {
        let picks = if picks.is_empty() { &[Pick::Any][..] } else { picks };
        let lights = self.scene.lights.iter().enumerate();
        match index {
            Some(i) => lights.filter(|(_, l)| picks.iter().any(|p| qualifies(l, *p))).nth(i),
            None => picks.iter().find_map(|p| self.scene.lights.iter().enumerate().find(|(_, l)| qualifies(l, *p))),
        }
    }

    /// One element's value of a quantity, its description, and whether it is of a missing light.
    fn quantity(&self, q: Quantity, rule_light: &[Pick], gl_type: &str, space: Space, index: Option<usize>) -> Option<(Value, String, bool)> {
        let sp = format!(", {} space", space.word());
        let spatial = |d: &str| format!("{d}{sp}");
        let (raw, what, missing) = match q {
            Quantity::Matrix(m, op) => (Raw::Mat(self.matrix(m, op)), q.describe(), false),
            Quantity::ModelRotation => (Raw::Mat(self.scene.model_rotation()), q.describe(), false),
            Quantity::NormalMatrix => {
                let of = match space {
                    Space::Eye => self.mv(),
                    Space::World => self.model,
                    Space::Object => Mat4::IDENTITY,
                };
                let raw = match gl_type {
                    "mat3" => Raw::Mat3(normal_matrix(of)),
                    _ => Raw::Mat(of.inverse().transpose()),
                };
                (raw, spatial("normal matrix"), false)
            }
            Quantity::CameraPosition => {
                let p = match space {
                    Space::Eye => Vec3::ZERO,
                    s => self.point_in(Vec3::from(self.scene.camera.eye), s),
                };
                (Raw::Vec(Vec4::from((p, 1.0))), spatial("camera position"), false)
            }
            Quantity::ToViewer => (Raw::Vec(Vec4::from((self.to_viewer(space), 0.0))), spatial(&q.describe()), false),
            Quantity::WindowSize => (Raw::Vec(Vec4::new(self.width as f32, self.height as f32, 0.0, 0.0)), q.describe(), false),
            Quantity::Light(LightValue::Count) => {
                let picks = if rule_light.is_empty() { &[Pick::Any][..] } else { rule_light };
                let n = self.scene.lights.iter().filter(|l| picks.iter().any(|p| qualifies(l, *p))).count();
                (Raw::Int(n as i32), format!("{n} light(s) of the scene"), false)
            }
            Quantity::Light(v) => {
                let off = crate::off_light();
                let (what, l, missing) = match self.pick(rule_light, index) {
                    Some((i, l)) => (format!("light {i} ({})", l.kind), l, false),
                    None => ("no such light in the scene: off".to_string(), &off, true),
                };
                let spatial_value =
                    matches!(v, LightValue::Position | LightValue::Point | LightValue::ToLight | LightValue::Direction | LightValue::HalfVector);
                let d = match v {
                    LightValue::Position | LightValue::Point if l.kind != "directional" => "position".to_string(),
                    LightValue::Position => "direction toward the light (w = 0: a directional light's position)".to_string(),
                    LightValue::Point => "a lamp far along its direction".to_string(),
                    _ => q.describe(),
                };
                (self.light_value(v, l, space), if spatial_value { format!("{what}: {}", spatial(&d)) } else { format!("{what}: {d}") }, missing)
            }
            Quantity::Material(v) => {
                let m = &self.scene.material;
                let raw = match v {
                    MaterialValue::Ambient => Raw::Vec(Vec4::from((Vec3::from(m.ambient), 1.0))),
                    MaterialValue::Diffuse => Raw::Vec(Vec4::from(m.diffuse)),
                    MaterialValue::Specular => Raw::Vec(Vec4::from((Vec3::from(m.specular), 1.0))),
                    MaterialValue::Shininess => Raw::Scalar(m.shininess),
                    MaterialValue::Strength => Raw::Scalar(m.strength),
                    MaterialValue::SpecularIntensity => Raw::Scalar(mean(m.specular)),
                };
                (raw, q.describe(), false)
            }
            Quantity::Fog(v) => {
                let f = &self.fog;
                let raw = match v {
                    FogValue::Color => Raw::Vec(Vec4::from((Vec3::from(f.color), 1.0))),
                    FogValue::Density => Raw::Scalar(f.density),
                    FogValue::Start => Raw::Scalar(f.start),
                    FogValue::End => Raw::Scalar(f.end),
                    FogValue::Mode => Raw::Int(match f.mode.as_str() {
                        "linear" => 0,
                        "exp" => 1,
                        _ => 2,
                    }),
                };
                let what = if self.scene.fog.is_some() { q.describe() } else { format!("{} (the scene has no [fog]: the default fog)", q.describe()) };
                (raw, what, false)
            }
        };
        Some((typed(raw, gl_type)?, what, missing))
    }

    /// A candidate rule's value for a uniform (every element of an array), its source, and the
    /// light elements it found missing; `None` when the rule does not apply to the uniform's type.
    fn apply(&self, c: &Candidate, u: &Uniform, program_space: Space) -> Option<(Value, String, Vec<String>)> {
        let ty = u.gl_type.as_ref();
        if !c.rule.types.is_empty() && !c.rule.types.iter().any(|t| t == ty) {
            return None;
        }
        let space = c.rule.space.unwrap_or(program_space);
        // An array of a basic type (`lightPositions[0]`, 4 elements): element N takes light N.
        let per_element = u.array_size > 1 && u.name.matches('[').count() == 1;
        let elements = if u.array_size > 1 { u.array_size as usize } else { 1 };
        let mut value: Option<Value> = None;
        let mut what = String::new();
        let mut off = Vec::new();
        for e in 0..elements {
            let index = if per_element { Some(e) } else { first_index(&u.name) };
            let (v, w, missing) = match &c.rule.value {
                Source::Constant(k) => (constant_value(k, u)?, format!("constant {k:?}"), false),
                Source::Quantity(q) => self.quantity(*q, &c.rule.light, ty, space, index)?,
            };
            if missing {
                off.push(light_element(&u.name, per_element.then_some(e)));
            }
            match &mut value {
                None => {
                    value = Some(v);
                    what = w;
                }
                Some(all) => all.extend(v)?,
            }
        }
        let source = format!("{what} [{}: {}]", c.family.name, c.pattern);
        Some((value?, source, off))
    }
}

/// How a missing light is named: `Lights[3]`, `dirLight`, `lightPositions[2]`.
fn light_element(name: &str, element: Option<usize>) -> String {
    if let Some(e) = element {
        return format!("{}[{e}]", name.split('[').next().unwrap_or(name));
    }
    match name.find(']') {
        Some(close) if name.find('.').is_none_or(|dot| close < dot) => name[..=close].to_string(),
        _ => name.split('.').next().unwrap_or(name).to_string(),
    }
}

/// The space the program works in, from its matrices: world with a model matrix, eye with a
/// model-view or normal matrix and no model matrix, the mesh's own space otherwise.
pub(crate) fn program_space(r: &Reflection, conventions: &Conventions) -> (Space, String) {
    let mut eye: Option<&str> = None;
    for u in &r.uniforms {
        if !matches!(u.gl_type.as_ref(), "mat3" | "mat4") {
            continue;
        }
        let Some(c) = conventions.candidates(&u.name).into_iter().find(|c| c.rule.types.is_empty() || c.rule.types.iter().any(|t| *t == u.gl_type)) else {
            continue;
        };
        match c.rule.value {
            Source::Quantity(Quantity::Matrix(Matrix::Model, _)) => {
                return (Space::World, format!("the program has a model matrix, `{}`", u.name));
            }
            Source::Quantity(Quantity::Matrix(Matrix::ModelView, _) | Quantity::NormalMatrix) => {
                eye.get_or_insert(&u.name);
            }
            _ => {}
        }
    }
    match eye {
        Some(n) => (Space::Eye, format!("the program has `{n}` and no model matrix")),
        None => (Space::Object, "the program has no model, model-view or normal matrix".into()),
    }
}

/// Converts a `[uniforms]` entry to the uniform's type; `Err` says what was expected.
fn table_value(v: &toml::Value, u: &Uniform, elements: usize) -> Result<Value, String> {
    let mut flat = Vec::new();
    fn walk(v: &toml::Value, out: &mut Vec<f64>) -> Result<(), String> {
        match v {
            toml::Value::Integer(i) => out.push(*i as f64),
            toml::Value::Float(f) => out.push(*f),
            toml::Value::Boolean(b) => out.push(if *b { 1.0 } else { 0.0 }),
            toml::Value::Array(a) => {
                for x in a {
                    walk(x, out)?;
                }
            }
            other => return Err(format!("a {} is not a uniform value", other.type_str())),
        }
        Ok(())
    }
    walk(v, &mut flat)?;
    let want = components(&u.gl_type);
    if flat.is_empty() || flat.len() % want != 0 || flat.len() / want > elements {
        let what = if u.array_size > 1 { format!("{} (up to {} of them)", u.gl_type, elements) } else { u.gl_type.to_string() };
        return Err(format!("the uniform is a {what}: expected {want} number(s) per element, found {}", flat.len()));
    }
    Ok(match u.storage.as_ref() {
        "i32" => Value::Int(flat.iter().map(|x| *x as i32).collect()),
        "u32" if u.gl_type.starts_with('b') => Value::Bool(flat.iter().map(|x| *x != 0.0).collect()),
        "u32" => Value::Int(flat.iter().map(|x| *x as i32).collect()),
        _ => Value::Float(flat.iter().map(|x| *x as f32).collect()),
    })
}

/// Values for the program's active uniforms from the scene.
pub fn fill(r: &Reflection, scene: &Scene, width: u32, height: u32) -> Result<FillReport, SceneError> {
    let conventions = Conventions::new(&scene.conventions_loaded)?;
    let (model, view, proj) = scene.matrices(width, height);
    let ctx = Ctx { scene, model, view, proj, width, height, fog: scene.fog.clone().unwrap_or_else(default_fog) };
    let (space, space_why) = program_space(r, &conventions);
    let mut report = FillReport {
        filled: Vec::new(),
        unfilled: Vec::new(),
        inactive: Vec::new(),
        lights_off: Vec::new(),
        space,
        space_why,
        default_fog: false,
        modelview: ctx.mv().to_cols_array(),
        projection: proj.to_cols_array(),
    };
    let mut done: Vec<&str> = Vec::new();
    // [uniforms], then --set, over the conventions (a key both give takes --set's value).
    let table_source = format!("[uniforms] in {}", scene.name());
    let given = scene.uniforms.iter().filter(|(k, _)| !scene.set.contains_key(*k)).map(|(k, v)| (k, v, table_source.as_str()));
    let given: Vec<_> = given.chain(scene.set.iter().map(|(k, v)| (k, v, "--set on the command line"))).collect();
    for (key, v, source) in given {
        let what = if source == table_source { format!("`uniforms.{key}`") } else { format!("--set {key}") };
        let invalid = |m: String| SceneError::Invalid { path: scene.name(), message: format!("{what}: {m}") };
        // `weights[2]`: element 2 of the array `weights`.
        let (base, index) = match key.strip_suffix(']').and_then(|k| k.rsplit_once('[')) {
            Some((b, i)) => (b.to_string(), i.parse::<u32>().ok()),
            None => (key.clone(), None),
        };
        let exact = r.uniforms.iter().find(|u| u.name == *key);
        let array = r.uniforms.iter().find(|u| u.array_size > 1 && (u.name == format!("{key}[0]") || (index.is_some() && u.name == format!("{base}[0]"))));
        let texture = r.textures.iter().find(|t| t.name == *key);
        let (u, first) = match (exact, array, texture) {
            (Some(u), _, _) => (u, 0),
            (None, Some(u), _) => (u, index.unwrap_or(0)),
            (None, None, Some(_)) => {
                let unit =
                    v.as_integer().filter(|i| (0..32).contains(i)).ok_or_else(|| invalid("a sampler's value is its texture unit, an integer 0..31".into()))?;
                report.filled.push(Filled { name: key.clone(), value: Value::Int(vec![unit as i32]), source: source.to_string(), light_off: false });
                continue;
            }
            _ => {
                if r.inactive_uniforms.iter().any(|n| n == key || *n == base) {
                    report.inactive.push(key.clone());
                    continue;
                }
                let names: Vec<&str> = r.uniforms.iter().map(|u| u.name.as_str()).take(12).collect();
                return Err(invalid(format!("the program has no uniform of this name (its uniforms: {})", names.join(", "))));
            }
        };
        if first >= u.array_size {
            return Err(invalid(format!("`{}` has {} elements", u.name, u.array_size)));
        }
        let value = table_value(v, u, (u.array_size - first) as usize).map_err(invalid)?;
        let name = if u.array_size > 1 { format!("{}[{first}]", u.name.trim_end_matches("[0]")) } else { u.name.to_string() };
        report.filled.push(Filled { name, value, source: source.to_string(), light_off: false });
        done.push(u.name.as_str());
    }
    for u in &r.uniforms {
        if done.contains(&u.name.as_str()) {
            continue;
        }
        // The fixed-function state (`gl_LightSource[0].diffuse`, ...) keeps OpenGL's initial
        // value unless the scene sets it by name: no naming convention guesses it.
        if u.builtin && u.default.is_some() {
            continue;
        }
        let found = conventions.candidates(&u.name).iter().find_map(|c| ctx.apply(c, u, space).map(|x| (x, c.rule.value.clone())));
        match found {
            Some(((value, source, off), rule_value)) => {
                if scene.fog.is_none() && matches!(rule_value, Source::Quantity(Quantity::Fog(_))) {
                    report.default_fog = true;
                }
                let light_off = !off.is_empty();
                for e in off {
                    if !report.lights_off.contains(&e) {
                        report.lights_off.push(e);
                    }
                }
                report.filled.push(Filled { name: u.name.to_string(), value, source, light_off });
            }
            None if u.default.is_some() => {}
            None => report.unfilled.push(Unfilled { name: u.name.to_string(), closest: conventions.closest(&u.name).map(|(n, f)| (n, f.to_string())) }),
        }
    }
    Ok(report)
}

/// The scene's mesh (built-in or `.obj`). The tessellation is checked here too (a scene built in
/// code is not parsed): a built-in mesh has at most [`crate::MAX_VERTICES`] vertices.
pub fn mesh_of(scene: &Scene) -> Result<Mesh, SceneError> {
    let m = &scene.mesh;
    m.built_in_vertices().map_err(|message| SceneError::Invalid { path: scene.name(), message })?;
    Ok(match m.kind.as_str() {
        "triangle" => mesh::triangle(),
        "quad" => mesh::quad(),
        "cube" => mesh::cube(m.size.unwrap_or(1.0)),
        "uv-sphere" => mesh::uv_sphere(m.radius.unwrap_or(1.0), m.segments.unwrap_or(DEFAULT_SEGMENTS), m.rings.unwrap_or(DEFAULT_RINGS)),
        "torus" => {
            mesh::torus(m.major_radius.unwrap_or(0.7), m.minor_radius.unwrap_or(0.3), m.segments.unwrap_or(DEFAULT_SEGMENTS), m.rings.unwrap_or(DEFAULT_RINGS))
        }
        "torus-knot" => mesh::torus_knot(
            m.major_radius.unwrap_or(0.55),
            m.minor_radius.unwrap_or(0.18),
            m.p.unwrap_or(2),
            m.q.unwrap_or(3),
            m.segments.unwrap_or(crate::KNOT_SEGMENTS),
            m.rings.unwrap_or(DEFAULT_RINGS),
        ),
        "plane" => mesh::plane(m.size.unwrap_or(2.0), m.subdivisions.unwrap_or(DEFAULT_SUBDIVISIONS)),
        _ => {
            let rel = m.path.clone().unwrap_or_default();
            let p = scene.resolve(&rel);
            mesh::obj(&p).map_err(|why| SceneError::Invalid {
                path: scene.name(),
                message: format!("`mesh.path` = \"{}\": cannot load {}: {why}", rel.display(), p.display()),
            })?
        }
    })
}

/// The stream a scene's `[attributes]` string names: a stream's name or one of its words.
fn named_stream(s: &str, conventions: &Conventions) -> Option<Stream> {
    STREAMS.iter().find(|(n, _)| *n == s).map(|x| x.1).or_else(|| conventions.stream(s).map(|x| x.0))
}

fn stream_names() -> String {
    STREAMS.iter().map(|s| format!("\"{}\"", s.0)).collect::<Vec<_>>().join(", ")
}

/// Vertex data for the program's attributes, by name: the scene's `[attributes]` first, then the
/// naming conventions (`VertexPosition`, `aNormal`, `gl_MultiTexCoord0`, `VertexTangent`, ...).
pub fn attributes(r: &Reflection, mesh: &Mesh, scene: &Scene) -> Result<Vec<VertexAttribute>, SceneError> {
    let conventions = Conventions::new(&scene.conventions_loaded)?;
    let invalid = |m: String| SceneError::Invalid { path: scene.name(), message: m };
    for key in scene.attributes.keys() {
        if !r.attributes.iter().any(|a| a.name == *key) {
            let names: Vec<&str> = r.attributes.iter().map(|a| a.name.as_str()).collect();
            return Err(invalid(format!("`attributes.{key}`: the program reads no attribute of this name (it reads: {})", names.join(", "))));
        }
    }
    let vertices = mesh.positions.len();
    let mut tangents: Option<Vec<[f32; 4]>> = None;
    let mut out = Vec::new();
    for a in &r.attributes {
        let ty = a.gl_type.as_ref();
        let stream = match scene.attributes.get(&a.name) {
            Some(toml::Value::String(s)) => Some(named_stream(s, &conventions).ok_or_else(|| {
                invalid(format!("`attributes.{}`: \"{s}\" is not a mesh stream (use one of {}, or a constant such as [1, 0, 0])", a.name, stream_names()))
            })?),
            Some(v) => {
                let want = components(ty).max(1);
                let mut vals = Vec::new();
                match v {
                    toml::Value::Array(xs) => {
                        for x in xs {
                            vals.push(
                                x.as_float()
                                    .or_else(|| x.as_integer().map(|i| i as f64))
                                    .ok_or_else(|| invalid(format!("`attributes.{}`: expected numbers", a.name)))?,
                            );
                        }
                    }
                    x => vals.push(
                        x.as_float()
                            .or_else(|| x.as_integer().map(|i| i as f64))
                            .ok_or_else(|| invalid(format!("`attributes.{}`: expected a number, an array of numbers or a stream name", a.name)))?,
                    ),
                }
                if vals.len() != want {
                    return Err(invalid(format!("`attributes.{}`: {} ({ty}) takes {want} value(s), got {}", a.name, a.name, vals.len())));
                }
                out.push(VertexAttribute { name: a.name.clone(), components: want as u32, values: constant_stream(ty, &vals, vertices) });
                continue;
            }
            None => conventions.stream(&a.name).map(|x| x.0),
        };
        let Some(stream) = stream else {
            return Err(invalid(format!(
                "the program reads attribute `{}` ({ty}), which the mesh cannot provide: meshes give positions (e.g. `VertexPosition`, `aPos`), normals (`VertexNormal`), colours (`VertexColor`), texture coordinates (`VertexTexCoord`), tangents (`VertexTangent`) and bitangents; give it a value in the scene, e.g. `[attributes] {} = {}`, or a stream, e.g. `{} = \"normal\"`",
                a.name,
                a.name,
                example_value(ty),
                a.name
            )));
        };
        let mut tangent_frame = || tangents.get_or_insert_with(|| mesh.tangents()).clone();
        let (k, data): (u32, Vec<f32>) = match stream {
            Stream::Position => (3, mesh.positions.iter().flatten().copied().collect()),
            Stream::Normal => (3, mesh.normals.iter().flatten().copied().collect()),
            Stream::TexCoord | Stream::TexCoord1 => (2, mesh.texcoords.iter().flatten().copied().collect()),
            Stream::Color => (4, mesh.positions.iter().flat_map(|_| scene.material.diffuse).collect()),
            Stream::Tangent => (4, tangent_frame().iter().flatten().copied().collect()),
            Stream::Bitangent => {
                let t = tangent_frame();
                (3, mesh.normals.iter().zip(&t).flat_map(|(n, t)| (Vec3::from(*n).cross(Vec3::new(t[0], t[1], t[2])) * t[3]).to_array()).collect())
            }
            Stream::BoneIds => {
                out.push(VertexAttribute { name: a.name.clone(), components: 4, values: constant_stream(ty, &[0.0; 4], vertices) });
                continue;
            }
            Stream::BoneWeights => (4, (0..vertices).flat_map(|_| [1.0, 0.0, 0.0, 0.0]).collect()),
        };
        out.push(VertexAttribute { name: a.name.clone(), components: k, values: VertexValues::F32(data) });
    }
    Ok(out)
}

/// One value for every vertex, in the attribute's scalar type.
fn constant_stream(ty: &str, vals: &[f64], vertices: usize) -> VertexValues {
    if ty.starts_with("int") || ty.starts_with("ivec") {
        VertexValues::I32((0..vertices).flat_map(|_| vals.iter().map(|x| *x as i32)).collect())
    } else if ty.starts_with("uint") || ty.starts_with("uvec") {
        VertexValues::U32((0..vertices).flat_map(|_| vals.iter().map(|x| *x as u32)).collect())
    } else {
        VertexValues::F32((0..vertices).flat_map(|_| vals.iter().map(|x| *x as f32)).collect())
    }
}

/// A constant of a GL type, as a scene writes it.
fn example_value(ty: &str) -> String {
    match components(ty) {
        0 | 1 => {
            if ty.starts_with("int") || ty.starts_with("uint") {
                "0".into()
            } else {
                "0.0".into()
            }
        }
        n => format!("[{}]", vec!["0.0"; n].join(", ")),
    }
}

#[cfg(test)]
// Tests stop at the first surprise: `unwrap` is how they say so.
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use glsl_run_front::{SourceFile, Stage, translate};
    use std::path::Path;

    /// The reflection of a vertex and a fragment shader.
    fn reflect(vs: &str, fs: &str) -> Reflection {
        let files = [SourceFile::new("t.vert", vs.to_string()), SourceFile::new("t.frag", fs.to_string())];
        match translate(&files, &[(Stage::Vertex, 0), (Stage::Fragment, 1)]) {
            Ok(t) => t.reflection,
            Err(f) => panic!("{}", glsl_run_front::render_text(&f.diagnostics, &files)),
        }
    }

    /// A program with `matrices` in its vertex stage and vec3 `uniforms` (an array: `name[N]`)
    /// added to its fragment stage's output.
    fn program(matrices: &[&str], uniforms: &[&str]) -> Reflection {
        let decl: String = matrices.iter().map(|m| format!("uniform mat4 {m};\n")).collect();
        let use_: String = matrices.iter().map(|m| format!(" * {m}")).collect();
        let vs = format!("#version 330\nin vec3 VertexPosition;\n{decl}void main() {{ gl_Position = mat4(1.0){use_} * vec4(VertexPosition, 1.0); }}\n");
        let fdecl: String = uniforms.iter().map(|n| format!("uniform vec3 {n};\n")).collect();
        let fuse: String = uniforms.iter().map(|n| format!(" + {}", n.replace("[2]", "[1]"))).collect();
        let fs = format!("#version 330\n{fdecl}out vec4 c;\nvoid main() {{ c = vec4(vec3(0.0){fuse}, 1.0); }}\n");
        reflect(&vs, &fs)
    }

    fn value<'r>(r: &'r FillReport, name: &str) -> &'r Filled {
        r.filled.iter().find(|f| f.name == name).unwrap_or_else(|| panic!("{name} not filled: {r:?}"))
    }

    fn floats(r: &FillReport, name: &str) -> Vec<f32> {
        match &value(r, name).value {
            Value::Float(v) => v.clone(),
            v => panic!("{name}: {v:?}"),
        }
    }

    fn close(a: &[f32], b: &[f32]) -> bool {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-5)
    }

    #[test]
    fn the_space_follows_the_programs_matrices() {
        let scene = Scene::default_scene();
        let eye = Vec3::from(scene.camera.eye);
        let light = Vec3::from(scene.lights[0].direction.unwrap()).normalize();
        // LearnOpenGL: a model matrix, so lightPos and viewPos are both world-space values.
        let r = program(&["projection", "view", "model"], &["lightPos", "viewPos"]);
        let f = fill(&r, &scene, 64, 64).unwrap();
        assert_eq!((f.space, f.space_why.as_str()), (Space::World, "the program has a model matrix, `model`"));
        assert!(close(&floats(&f, "viewPos"), &eye.to_array()));
        let lamp = light * eye.length() * 2.0;
        assert!(close(&floats(&f, "lightPos"), &lamp.to_array()), "{:?}", floats(&f, "lightPos"));
        // The lecture: only a model-view and a normal matrix, so eye space.
        let r = program(&["MVPMatrix", "MVMatrix"], &["LightDirection", "EyePosition"]);
        let f = fill(&r, &scene, 64, 64).unwrap();
        assert_eq!(f.space, Space::Eye);
        let (_, view, _) = scene.matrices(64, 64);
        assert!(close(&floats(&f, "LightDirection"), &eye_direction(view, light.to_array()).to_array()));
        assert!(close(&floats(&f, "EyePosition"), &[0.0, 0.0, 0.0]));
        // Only an MVP: the mesh's own space, which a turned mesh shows.
        let mut turned = Scene::default_scene();
        turned.mesh.rotate = [0.0, 90.0, 0.0];
        let r = program(&["uMVP"], &["LightDir"]);
        let f = fill(&r, &turned, 64, 64).unwrap();
        assert_eq!(f.space, Space::Object);
        let (model, _, _) = turned.matrices(64, 64);
        let local = (model.inverse() * Vec4::from((light, 0.0))).truncate().normalize();
        assert!(close(&floats(&f, "LightDir"), &local.to_array()), "{:?} {local}", floats(&f, "LightDir"));
        // A rule's own space wins: opengl-tutorial's `LightPosition_worldspace` with a model-view.
        let r = program(&["MVMatrix"], &["LightPosition_worldspace"]);
        let f = fill(&r, &scene, 64, 64).unwrap();
        assert!(close(&floats(&f, "LightPosition_worldspace"), &lamp.to_array()));
    }

    #[test]
    fn the_books_names_are_filled_and_say_by_which_convention() {
        let scene = Scene::default_scene();
        let vs = "#version 400\nin vec3 VertexPosition;\nuniform mat4 ModelViewMatrix;\nvoid main() { gl_Position = ModelViewMatrix * vec4(VertexPosition, 1.0); }\n";
        let fs = "#version 400\nstruct LightInfo { vec4 Position; vec3 La; vec3 Ld; };\nuniform LightInfo Light;\nstruct MaterialInfo { vec3 Kd; float Shininess; };\nuniform MaterialInfo Material;\nstruct FogInfo { float MaxDist; float MinDist; vec3 Color; };\nuniform FogInfo Fog;\nout vec4 c;\nvoid main() { c = Light.Position + vec4(Light.La + Light.Ld + Material.Kd + Fog.Color, Material.Shininess + Fog.MaxDist + Fog.MinDist); }\n";
        let f = fill(&reflect(vs, fs), &scene, 64, 64).unwrap();
        assert!(f.unfilled.is_empty(), "{:?}", f.unfilled);
        assert_eq!(floats(&f, "Light.La"), [0.15; 3]);
        assert_eq!(value(&f, "Light.Ld").source, "light 0 (directional): colour [cookbook: Light.Ld]");
        // A directional light's homogeneous position: its direction, w = 0.
        assert_eq!(floats(&f, "Light.Position")[3], 0.0);
        assert_eq!(floats(&f, "Fog.MaxDist"), [5.0]);
        assert!(f.default_fog && value(&f, "Fog.MinDist").source.contains("the scene has no [fog]"));
        assert_eq!(floats(&f, "Material.Shininess"), [scene.material.shininess]);
    }

    #[test]
    fn lights_are_picked_by_kind_and_missing_ones_are_off() {
        let text = "[[light]]\nkind = \"point\"\nposition = [1, 2, 3]\ncolor = [1, 0, 0]\n[[light]]\nkind = \"directional\"\ndirection = [0, 1, 0]\ncolor = [0, 1, 0]\n";
        let scene = Scene::parse(text, Path::new("s.toml")).unwrap();
        let vs =
            "#version 330\nin vec3 Position;\nuniform mat4 gWVP;\nuniform mat4 gWorld;\nvoid main() { gl_Position = gWVP * gWorld * vec4(Position, 1.0); }\n";
        let fs = "#version 330\nstruct BaseLight { vec3 Color; float AmbientIntensity; };\nstruct DirectionalLight { BaseLight Base; vec3 Direction; };\nstruct Attenuation { float Constant; float Linear; float Exp; };\nstruct PointLight { BaseLight Base; vec3 Position; Attenuation Atten; };\nuniform DirectionalLight gDirectionalLight;\nuniform PointLight gPointLights[2];\nuniform int gNumPointLights;\nout vec4 c;\nvoid main() { vec3 s = gDirectionalLight.Base.Color + gDirectionalLight.Direction; for (int i = 0; i < gNumPointLights; i++) s += gPointLights[i].Base.Color * gPointLights[i].Position / gPointLights[i].Atten.Constant; c = vec4(s, 1.0); }\n";
        let f = fill(&reflect(vs, fs), &scene, 64, 64).unwrap();
        assert_eq!(floats(&f, "gDirectionalLight.Base.Color"), [0.0, 1.0, 0.0]);
        assert_eq!(floats(&f, "gDirectionalLight.Direction"), [0.0, -1.0, 0.0]);
        assert_eq!(floats(&f, "gPointLights[0].Base.Color"), [1.0, 0.0, 0.0]);
        assert_eq!(floats(&f, "gPointLights[0].Position"), [1.0, 2.0, 3.0]);
        assert_eq!(value(&f, "gNumPointLights").value, Value::Int(vec![1]));
        // The second point light is off: no colour, and it divides by 1.
        assert!(value(&f, "gPointLights[1].Base.Color").light_off);
        assert_eq!(floats(&f, "gPointLights[1].Base.Color"), [0.0; 3]);
        assert_eq!(floats(&f, "gPointLights[1].Atten.Constant"), [1.0]);
        assert_eq!(f.lights_off, ["gPointLights[1]"]);
    }

    #[test]
    fn arrays_of_a_basic_type_take_one_light_per_element() {
        let text = "[[light]]\nkind = \"point\"\nposition = [1, 2, 3]\ncolor = [1, 0, 0]\n";
        let scene = Scene::parse(text, Path::new("s.toml")).unwrap();
        let r = program(&["model"], &["lightColors[2]"]);
        let f = fill(&r, &scene, 64, 64).unwrap();
        assert_eq!(floats(&f, "lightColors[0]"), [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        assert_eq!(f.lights_off, ["lightColors[1]"]);
    }

    #[test]
    fn a_scene_names_its_own_conventions_and_has_a_light_without_one() {
        let dir = tempfile::tempdir().unwrap();
        let course = dir.path().join("course.toml");
        std::fs::write(
            &course,
            "family = \"course\"\n[[uniform]]\nnames = [\"Lumiere\"]\nvalue = \"light.color\"\n[[attribute]]\nnames = [\"sommet\"]\nstream = \"position\"\n",
        )
        .unwrap();
        let scene_path = dir.path().join("s.toml");
        let scene = Scene::parse("conventions = \"course.toml\"\n[material]\nshininess = 8.0\n", &scene_path).unwrap();
        assert!(scene.light_defaulted && scene.lights.len() == 1);
        let vs = "#version 330\nin vec3 sommet;\nvoid main() { gl_Position = vec4(sommet, 1.0); }\n";
        let fs = "#version 330\nuniform vec3 Lumiere;\nuniform float Shininess;\nout vec4 c;\nvoid main() { c = vec4(Lumiere, Shininess); }\n";
        let r = reflect(vs, fs);
        let f = fill(&r, &scene, 64, 64).unwrap();
        assert_eq!(floats(&f, "Lumiere"), [1.0; 3]);
        assert_eq!(value(&f, "Lumiere").source, "light 0 (directional): colour [course: Lumiere]");
        assert_eq!(floats(&f, "Shininess"), [8.0]);
        let a = attributes(&r, &mesh::quad(), &scene).unwrap();
        assert_eq!(a[0].name, "sommet");
        // A broken course table is an error naming the scene, the key, the file and the rule.
        std::fs::write(&course, "family = \"course\"\n[[uniform]]\nnames = [\"x\"]\nvalue = \"light.colour\"\n").unwrap();
        let e = Scene::parse("conventions = \"course.toml\"\n", &scene_path).unwrap_err().to_string();
        assert!(e.contains("s.toml") && e.contains("`conventions` = \"course.toml\"") && e.contains("`uniform[0]`") && e.contains("light.colour"), "{e}");
        let e = Scene::parse("conventions = \"missing.toml\"\n", &scene_path).unwrap_err().to_string();
        assert!(e.contains("missing.toml") && e.contains("cannot read"), "{e}");
    }

    #[test]
    fn set_parses_gl_names_and_values() {
        let mut s = Scene::default_scene();
        s.set_uniform("Lights[2].color=1,0,0.5").unwrap();
        s.set_uniform("useTexture = true").unwrap();
        s.set_uniform("Shininess=[64]").unwrap();
        assert_eq!(s.set.get("Lights[2].color").map(ToString::to_string).as_deref(), Some("[1, 0, 0.5]"));
        assert_eq!(s.set.get("useTexture"), Some(&toml::Value::Boolean(true)));
        assert_eq!(s.set.get("Shininess"), Some(&toml::Value::Integer(64)));
        assert!(s.set_uniform("x=nan").unwrap_err().contains("`nan` is not a finite number"));
        assert!(s.set_uniform("=1").unwrap_err().contains("name is empty"));
    }

    #[test]
    fn tangent_frames_and_second_coordinates_are_fed() {
        let vs = "#version 330\nin vec3 VertexPosition;\nin vec4 VertexTangent;\nin vec3 aBitangent;\nin vec2 uv2;\nout vec4 t;\nvoid main() { t = VertexTangent + vec4(aBitangent, 0.0) + vec4(uv2, 0.0, 0.0); gl_Position = vec4(VertexPosition, 1.0); }\n";
        let fs = "#version 330\nin vec4 t;\nout vec4 c;\nvoid main() { c = t; }\n";
        let r = reflect(vs, fs);
        let a = attributes(&r, &mesh::quad(), &Scene::default_scene()).unwrap();
        let get = |n: &str| match a.iter().find(|x| x.name == n).map(|x| (x.components, &x.values)) {
            Some((k, VertexValues::F32(v))) => (k, v.clone()),
            other => panic!("{n}: {other:?}"),
        };
        assert_eq!(get("VertexTangent"), (4, [1.0, 0.0, 0.0, 1.0].repeat(4)));
        assert_eq!(get("aBitangent"), (3, [0.0, 1.0, 0.0].repeat(4)));
        assert_eq!(get("uv2"), (2, [0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0].to_vec()));
    }
}
