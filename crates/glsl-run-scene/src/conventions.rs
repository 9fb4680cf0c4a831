//! Naming conventions as data: which scene value a uniform or an attribute of a given name takes.
//!
//! Courses and books name the same things differently (`MVPMatrix`, `MVP`, `gWVP`; `Light.Ld`,
//! `lightColor`, `gDirectionalLight.Base.Color`). Rather than code, each family of names is a TOML
//! table (`conventions/*.toml`, shipped in the binary), and a teacher adds their own with
//! `conventions = "my-course.toml"` in a scene. This module reads the tables and finds, for a
//! name, the rules that may fill it, in priority order; `fill.rs` computes the values.
//!
//! A rule's names are patterns: `*` is any run of characters, `[]` an optional array index `[N]`,
//! `{a,b}` either spelling. Every name matches exactly (letter case included) first, in the
//! scene's own tables and then in the shipped ones; then, in tables marked `loose`, ignoring
//! letter case and `_` after a `gl_` or `u`/`u_` prefix.

use crate::SceneError;
use serde::Deserialize;
use std::path::Path;
use std::sync::OnceLock;

/// The shipped tables, in the order they are searched.
const SHIPPED: &[(&str, &str)] = &[
    ("lecture.toml", include_str!("../conventions/lecture.toml")),
    ("cookbook.toml", include_str!("../conventions/cookbook.toml")),
    ("learnopengl.toml", include_str!("../conventions/learnopengl.toml")),
    ("ogldev.toml", include_str!("../conventions/ogldev.toml")),
    ("opengl-tutorial.toml", include_str!("../conventions/opengl-tutorial.toml")),
];

/// The largest conventions file read (checked before reading).
pub const MAX_CONVENTIONS_BYTES: u64 = 1 << 20;

/// Names longer than this match no pattern (a convention's names are short; a hostile program's
/// need not be, and `*` patterns would cost their square).
const MAX_NAME: usize = 256;

/// The most spellings one name's `{a,b}` groups may expand to.
const MAX_EXPANSIONS: usize = 256;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileText {
    family: String,
    #[serde(default)]
    about: String,
    #[serde(default)]
    loose: bool,
    #[serde(default)]
    attribute_prefixes: Vec<String>,
    #[serde(default)]
    attribute_suffixes: Vec<String>,
    #[serde(default, rename = "uniform")]
    uniforms: Vec<UniformText>,
    #[serde(default, rename = "attribute")]
    attributes: Vec<AttributeText>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct UniformText {
    names: Vec<String>,
    value: toml::Value,
    space: Option<String>,
    light: Option<Vec<String>>,
    types: Option<Vec<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct AttributeText {
    names: Vec<String>,
    stream: String,
}

/// One table of names: a course's, a book's, a tutorial site's.
#[derive(Clone, Debug)]
pub struct Family {
    /// `lecture`, `cookbook`, ...: named in `render`'s report.
    pub name: String,
    pub about: String,
    /// Where the table came from: a file, or `built in`.
    pub origin: String,
    loose: bool,
    prefixes: Vec<String>,
    suffixes: Vec<String>,
    pub(crate) uniforms: Vec<UniformRule>,
    attributes: Vec<AttributeRule>,
}

/// A name pattern: the spelling as written (braces expanded) and its loose form.
#[derive(Clone, Debug)]
pub(crate) struct Pattern {
    pub text: String,
    loose: String,
}

/// Which values one uniform rule gives.
#[derive(Clone, Debug)]
pub(crate) struct UniformRule {
    pub names: Vec<Pattern>,
    pub value: Source,
    /// `None`: the program's space (see `fill::program_space`).
    pub space: Option<Space>,
    /// Which scene light: the first pick that finds one (an indexed name: the N-th light any pick
    /// accepts). Empty: any light.
    pub light: Vec<Pick>,
    /// GL types the rule applies to; empty: any its value converts to.
    pub types: Vec<String>,
}

#[derive(Clone, Debug)]
struct AttributeRule {
    names: Vec<Pattern>,
    stream: Stream,
}

/// A rule's value: a scene quantity or a constant.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Source {
    Quantity(Quantity),
    Constant(Vec<f64>),
}

/// The space a position or direction is given in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Space {
    /// The scene's coordinates (after the mesh's model transform).
    World,
    /// The camera's: the viewer at the origin looking down -z.
    Eye,
    /// The mesh's own coordinates (before its model transform).
    Object,
}

impl Space {
    pub fn word(self) -> &'static str {
        match self {
            Space::World => "world",
            Space::Eye => "eye",
            Space::Object => "object",
        }
    }
}

/// Which lights a rule takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Pick {
    Directional,
    Point,
    Spot,
    /// Point or spot.
    Local,
    /// Any light that is on.
    On,
    /// Any light, on or off.
    Any,
}

const PICKS: &[(&str, Pick)] =
    &[("directional", Pick::Directional), ("point", Pick::Point), ("spot", Pick::Spot), ("local", Pick::Local), ("on", Pick::On), ("any", Pick::Any)];

/// A mesh stream an attribute is fed from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stream {
    Position,
    Normal,
    Color,
    TexCoord,
    /// A second set of texture coordinates (the mesh's one set again).
    TexCoord1,
    /// Generated from the positions and texture coordinates; w is the handedness (±1).
    Tangent,
    /// `cross(normal, tangent) * w`.
    Bitangent,
    /// Skinning without an animation: every vertex on bone 0 ...
    BoneIds,
    /// ... with weight 1: (1, 0, 0, 0).
    BoneWeights,
}

pub(crate) const STREAMS: &[(&str, Stream)] = &[
    ("position", Stream::Position),
    ("normal", Stream::Normal),
    ("color", Stream::Color),
    ("texcoord", Stream::TexCoord),
    ("texcoord1", Stream::TexCoord1),
    ("tangent", Stream::Tangent),
    ("bitangent", Stream::Bitangent),
    ("bone_ids", Stream::BoneIds),
    ("bone_weights", Stream::BoneWeights),
];

/// A matrix of the scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Matrix {
    Model,
    View,
    Projection,
    ModelView,
    Mvp,
    ViewProjection,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum MatrixOp {
    None,
    Inverse,
    Transpose,
    InverseTranspose,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum LightValue {
    /// Homogeneous: a point light's position (w = 1), a directional light's direction toward it
    /// (w = 0), as OpenGL's `GL_POSITION` and the lecture's programs have it.
    Position,
    /// A point: a directional light is a lamp far along its direction.
    Point,
    ToLight,
    /// Where the light shines: a spot's axis, a directional light's travel, from a point light
    /// toward the camera's target.
    Direction,
    HalfVector,
    Color,
    Ambient,
    Specular,
    AmbientIntensity,
    DiffuseIntensity,
    Constant,
    Linear,
    Quadratic,
    Enabled,
    Local,
    Spot,
    SpotCosCutoff,
    SpotCosInnerCutoff,
    SpotCutoffDegrees,
    SpotCutoffRadians,
    SpotExponent,
    Count,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum MaterialValue {
    Ambient,
    Diffuse,
    Specular,
    Shininess,
    Strength,
    SpecularIntensity,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum FogValue {
    Color,
    Density,
    Start,
    End,
    Mode,
}

/// A value of the scene a uniform can take.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Quantity {
    Matrix(Matrix, MatrixOp),
    ModelRotation,
    NormalMatrix,
    CameraPosition,
    ToViewer,
    WindowSize,
    Light(LightValue),
    Material(MaterialValue),
    Fog(FogValue),
}

const MATRICES: &[(&str, Matrix, &str)] = &[
    ("model", Matrix::Model, "model matrix"),
    ("view", Matrix::View, "view matrix"),
    ("projection", Matrix::Projection, "projection matrix"),
    ("modelview", Matrix::ModelView, "model-view matrix"),
    ("mvp", Matrix::Mvp, "model-view-projection matrix"),
    ("view_projection", Matrix::ViewProjection, "view-projection matrix"),
];

const MATRIX_OPS: &[(&str, MatrixOp, &str)] = &[
    ("inverse", MatrixOp::Inverse, "inverse"),
    ("transpose", MatrixOp::Transpose, "transpose"),
    ("inverse_transpose", MatrixOp::InverseTranspose, "inverse transpose"),
];

/// Every other quantity: its name in a table and how a report describes it.
const QUANTITIES: &[(&str, Quantity, &str)] = &[
    ("model_rotation", Quantity::ModelRotation, "the mesh's rotation"),
    ("normal_matrix", Quantity::NormalMatrix, "normal matrix"),
    ("camera.position", Quantity::CameraPosition, "camera position"),
    ("camera.to_viewer", Quantity::ToViewer, "direction toward the viewer"),
    ("window.size", Quantity::WindowSize, "window size in pixels"),
    ("light.position", Quantity::Light(LightValue::Position), "position (a directional light's direction, w = 0)"),
    ("light.point", Quantity::Light(LightValue::Point), "position (a directional light: a lamp far along its direction)"),
    ("light.to_light", Quantity::Light(LightValue::ToLight), "direction toward the light"),
    ("light.direction", Quantity::Light(LightValue::Direction), "direction the light shines"),
    ("light.half_vector", Quantity::Light(LightValue::HalfVector), "half vector"),
    ("light.color", Quantity::Light(LightValue::Color), "colour"),
    ("light.ambient", Quantity::Light(LightValue::Ambient), "ambient colour"),
    ("light.specular", Quantity::Light(LightValue::Specular), "specular colour (its colour)"),
    ("light.ambient_intensity", Quantity::Light(LightValue::AmbientIntensity), "ambient intensity (mean of its ambient colour)"),
    ("light.diffuse_intensity", Quantity::Light(LightValue::DiffuseIntensity), "diffuse intensity (1: its colour holds it)"),
    ("light.constant", Quantity::Light(LightValue::Constant), "constant attenuation"),
    ("light.linear", Quantity::Light(LightValue::Linear), "linear attenuation"),
    ("light.quadratic", Quantity::Light(LightValue::Quadratic), "quadratic attenuation"),
    ("light.enabled", Quantity::Light(LightValue::Enabled), "on"),
    ("light.local", Quantity::Light(LightValue::Local), "point or spot"),
    ("light.spot", Quantity::Light(LightValue::Spot), "spot"),
    ("light.spot_cos_cutoff", Quantity::Light(LightValue::SpotCosCutoff), "cosine of the spot cutoff"),
    ("light.spot_cos_inner_cutoff", Quantity::Light(LightValue::SpotCosInnerCutoff), "cosine of the spot cutoff less 5°"),
    ("light.spot_cutoff_degrees", Quantity::Light(LightValue::SpotCutoffDegrees), "spot cutoff in degrees"),
    ("light.spot_cutoff_radians", Quantity::Light(LightValue::SpotCutoffRadians), "spot cutoff in radians"),
    ("light.spot_exponent", Quantity::Light(LightValue::SpotExponent), "spot exponent"),
    ("light.count", Quantity::Light(LightValue::Count), "number of lights"),
    ("material.ambient", Quantity::Material(MaterialValue::Ambient), "material ambient"),
    ("material.diffuse", Quantity::Material(MaterialValue::Diffuse), "material diffuse"),
    ("material.specular", Quantity::Material(MaterialValue::Specular), "material specular"),
    ("material.shininess", Quantity::Material(MaterialValue::Shininess), "material shininess"),
    ("material.strength", Quantity::Material(MaterialValue::Strength), "material strength"),
    ("material.specular_intensity", Quantity::Material(MaterialValue::SpecularIntensity), "material specular intensity (mean of its specular)"),
    ("fog.color", Quantity::Fog(FogValue::Color), "fog colour"),
    ("fog.density", Quantity::Fog(FogValue::Density), "fog density"),
    ("fog.start", Quantity::Fog(FogValue::Start), "fog start"),
    ("fog.end", Quantity::Fog(FogValue::End), "fog end"),
    ("fog.mode", Quantity::Fog(FogValue::Mode), "fog mode (0 linear, 1 exp, 2 exp2)"),
];

impl Quantity {
    fn parse(s: &str) -> Option<Quantity> {
        if let Some((_, q, _)) = QUANTITIES.iter().find(|(n, _, _)| *n == s) {
            return Some(*q);
        }
        let (m, op) = s.split_once('.').unwrap_or((s, ""));
        let m = MATRICES.iter().find(|(n, _, _)| *n == m)?.1;
        let op = if op.is_empty() { MatrixOp::None } else { MATRIX_OPS.iter().find(|(n, _, _)| *n == op)?.1 };
        Some(Quantity::Matrix(m, op))
    }

    /// How a report names the quantity.
    pub fn describe(self) -> String {
        match self {
            Quantity::Matrix(m, op) => {
                let m = MATRICES.iter().find(|x| x.1 == m).map_or("matrix", |x| x.2);
                match MATRIX_OPS.iter().find(|x| x.1 == op) {
                    Some((_, _, o)) => format!("{o} of the {m}"),
                    None => m.to_string(),
                }
            }
            q => QUANTITIES.iter().find(|x| x.1 == q).map_or_else(String::new, |x| x.2.to_string()),
        }
    }

    /// Every quantity's name, for error messages.
    fn names() -> String {
        let mut v: Vec<String> = MATRICES.iter().map(|m| m.0.to_string()).collect();
        v.push("(a matrix).inverse / .transpose / .inverse_transpose".into());
        v.extend(QUANTITIES.iter().map(|q| q.0.to_string()));
        v.join(", ")
    }
}

/// `{a,b}.x{c,d}` → `a.xc`, `a.xd`, `b.xc`, `b.xd`.
fn expand(name: &str) -> Result<Vec<String>, String> {
    let mut out = vec![String::new()];
    let mut rest = name;
    while let Some(open) = rest.find('{') {
        let close = rest[open..].find('}').map(|c| open + c).ok_or_else(|| format!("`{name}`: a `{{` without its `}}`"))?;
        let group = &rest[open + 1..close];
        if group.contains('{') {
            return Err(format!("`{name}`: `{{...}}` groups cannot nest"));
        }
        let head = &rest[..open];
        let mut next = Vec::new();
        for o in &out {
            for alt in group.split(',') {
                next.push(format!("{o}{head}{}", alt.trim()));
            }
        }
        if next.len() > MAX_EXPANSIONS {
            return Err(format!("`{name}` expands to more than {MAX_EXPANSIONS} names"));
        }
        out = next;
        rest = &rest[close + 1..];
    }
    if rest.contains('}') {
        return Err(format!("`{name}`: a `}}` without its `{{`"));
    }
    Ok(out.into_iter().map(|o| o + rest).collect())
}

/// The loose form of a name: a `gl_` or `u`/`u_` prefix dropped, lower case, no `_`.
pub(crate) fn loose(name: &str) -> String {
    let raw = name.strip_prefix("gl_").unwrap_or(name);
    let raw = match raw.strip_prefix('u') {
        Some(r) if r.starts_with(|c: char| c.is_ascii_uppercase() || c == '_') => r,
        _ => raw,
    };
    raw.chars().filter(|c| c.is_ascii_alphanumeric() || matches!(c, '.' | '[' | ']' | '*')).map(|c| c.to_ascii_lowercase()).collect()
}

/// Letters and digits only, lower case (how attribute names compare loosely).
fn squash(s: &str) -> String {
    s.chars().filter(char::is_ascii_alphanumeric).map(|c| c.to_ascii_lowercase()).collect()
}

/// Whether `s` matches pattern `p`: `*` any run of characters, `[]` an optional `[digits]`.
fn glob(p: &[u8], s: &[u8]) -> bool {
    match p {
        [] => s.is_empty(),
        [b'*', rest @ ..] => (0..=s.len()).any(|i| glob(rest, &s[i..])),
        [b'[', b']', rest @ ..] => {
            let indexed = s.first() == Some(&b'[')
                && s.iter()
                    .position(|&c| c == b']')
                    .is_some_and(|close| close > 1 && s[1..close].iter().all(u8::is_ascii_digit) && glob(rest, &s[close + 1..]));
            indexed || glob(rest, s)
        }
        [c, rest @ ..] => s.first() == Some(c) && glob(rest, &s[1..]),
    }
}

impl Pattern {
    fn new(text: String) -> Pattern {
        let l = loose(&text);
        Pattern { text, loose: l }
    }

    fn matches(&self, name: &str, loose_name: Option<&str>) -> bool {
        match loose_name {
            None => glob(self.text.as_bytes(), name.as_bytes()),
            Some(l) => glob(self.loose.as_bytes(), l.as_bytes()),
        }
    }

    /// A pattern with no `*`: a name a program may spell (suggested for unfilled names), with
    /// `[i]` for an index.
    fn spelled(&self) -> Option<String> {
        (!self.text.contains('*')).then(|| self.text.replace("[]", "[i]"))
    }
}

fn patterns(names: &[String], what: &str) -> Result<Vec<Pattern>, String> {
    if names.is_empty() {
        return Err(format!("{what}: `names` is empty"));
    }
    let mut out = Vec::new();
    for n in names {
        if n.is_empty() || n.len() > MAX_NAME {
            return Err(format!("{what}: a name must have 1 to {MAX_NAME} characters"));
        }
        out.extend(expand(n).map_err(|e| format!("{what}: {e}"))?.into_iter().map(Pattern::new));
    }
    Ok(out)
}

fn constant(v: &toml::Value, what: &str) -> Result<Vec<f64>, String> {
    let mut out = Vec::new();
    let mut push = |x: &toml::Value| -> Result<(), String> {
        let f = match x {
            toml::Value::Integer(i) => *i as f64,
            toml::Value::Float(f) => *f,
            toml::Value::Boolean(b) => f64::from(u8::from(*b)),
            _ => return Err(format!("{what}: a constant `value` is a number, a boolean or an array of them")),
        };
        if !f.is_finite() {
            return Err(format!("{what}: `value` must be finite, found {f}"));
        }
        out.push(f);
        Ok(())
    };
    match v {
        toml::Value::Array(a) if !a.is_empty() && a.len() <= 16 => a.iter().try_for_each(&mut push)?,
        toml::Value::Array(_) => return Err(format!("{what}: a constant array has 1 to 16 numbers")),
        x => push(x)?,
    }
    Ok(out)
}

impl Family {
    /// Reads a table; `origin` names it in errors and reports.
    pub fn parse(text: &str, origin: &str) -> Result<Family, String> {
        let f: FileText = toml::from_str(text).map_err(|e| e.to_string().trim_end().to_string())?;
        if f.family.trim().is_empty() {
            return Err("`family` must name the convention (it is shown in reports)".into());
        }
        let mut uniforms = Vec::new();
        for (i, u) in f.uniforms.iter().enumerate() {
            let what = format!("`uniform[{i}]`");
            let value = match &u.value {
                toml::Value::String(s) => Source::Quantity(
                    Quantity::parse(s).ok_or_else(|| format!("{what}: `value` = \"{s}\" is not a scene value (one of: {})", Quantity::names()))?,
                ),
                v => Source::Constant(constant(v, &what)?),
            };
            let space = match u.space.as_deref() {
                None => None,
                Some("world") => Some(Space::World),
                Some("eye") => Some(Space::Eye),
                Some("object") => Some(Space::Object),
                Some(s) => return Err(format!("{what}: `space` = \"{s}\" is not world, eye or object")),
            };
            let mut light = Vec::new();
            for p in u.light.iter().flatten() {
                let pick = PICKS.iter().find(|(n, _)| n == p).map(|x| x.1);
                light.push(pick.ok_or_else(|| format!("{what}: `light` = \"{p}\" is not one of directional, point, spot, local, on, any"))?);
            }
            uniforms.push(UniformRule { names: patterns(&u.names, &what)?, value, space, light, types: u.types.clone().unwrap_or_default() });
        }
        let mut attributes = Vec::new();
        for (i, a) in f.attributes.iter().enumerate() {
            let what = format!("`attribute[{i}]`");
            let stream =
                STREAMS.iter().find(|(n, _)| *n == a.stream).map(|x| x.1).ok_or_else(|| {
                    format!("{what}: `stream` = \"{}\" is not one of {}", a.stream, STREAMS.iter().map(|s| s.0).collect::<Vec<_>>().join(", "))
                })?;
            attributes.push(AttributeRule { names: patterns(&a.names, &what)?, stream });
        }
        let affix = |v: &[String]| v.iter().map(|s| squash(s)).filter(|s| !s.is_empty()).collect::<Vec<_>>();
        Ok(Family {
            name: f.family,
            about: f.about,
            origin: origin.to_string(),
            loose: f.loose,
            prefixes: affix(&f.attribute_prefixes),
            suffixes: affix(&f.attribute_suffixes),
            uniforms,
            attributes,
        })
    }

    /// Reads a teacher's table from a file (at most [`MAX_CONVENTIONS_BYTES`]).
    pub fn load(path: &Path) -> Result<Family, String> {
        use std::io::Read;
        let file = std::fs::File::open(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        let len = file.metadata().map_err(|e| format!("cannot read {}: {e}", path.display()))?.len();
        if len > MAX_CONVENTIONS_BYTES {
            return Err(format!("{}: {len} bytes; a conventions file has at most {} KiB", path.display(), MAX_CONVENTIONS_BYTES >> 10));
        }
        let mut text = String::new();
        file.take(MAX_CONVENTIONS_BYTES).read_to_string(&mut text).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        Family::parse(&text, &path.display().to_string()).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// The stream a loose attribute name asks for: a stream word, with this table's prefixes and
    /// suffixes around it (`aVertexPosition`, `vertCoordinates_in`).
    fn loose_stream(&self, name: &str) -> Option<Stream> {
        fn core(f: &Family, n: &str, depth: u32) -> Option<Stream> {
            if let Some(r) = f.attributes.iter().find(|r| r.names.iter().any(|p| p.loose == n)) {
                return Some(r.stream);
            }
            if depth == 0 {
                return None;
            }
            for p in &f.prefixes {
                if let Some(rest) = n.strip_prefix(p.as_str())
                    && rest.len() >= 2
                    && let Some(s) = core(f, rest, depth - 1)
                {
                    return Some(s);
                }
            }
            for s in &f.suffixes {
                if let Some(rest) = n.strip_suffix(s.as_str())
                    && rest.len() >= 2
                    && let Some(st) = core(f, rest, depth - 1)
                {
                    return Some(st);
                }
            }
            None
        }
        if !self.loose || name.len() > MAX_NAME {
            return None;
        }
        core(self, &squash(name), 3)
    }
}

/// The shipped tables, read once.
pub fn shipped() -> Result<&'static [Family], SceneError> {
    static PARSED: OnceLock<Result<Vec<Family>, String>> = OnceLock::new();
    let parsed = PARSED.get_or_init(|| {
        SHIPPED
            .iter()
            .map(|(file, text)| Family::parse(text, &format!("built in ({file})")).map_err(|e| format!("conventions/{file}: {e}")))
            .collect::<Result<Vec<_>, _>>()
    });
    parsed.as_deref().map_err(|e| SceneError::Internal(format!("a built-in conventions table does not read: {e}")))
}

/// The tables a scene searches: its own first, then the shipped ones.
#[derive(Clone, Debug)]
pub struct Conventions<'a> {
    families: Vec<&'a Family>,
}

/// A rule that may fill a uniform.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Candidate<'a> {
    pub family: &'a Family,
    pub rule: &'a UniformRule,
    pub pattern: &'a str,
}

impl<'a> Conventions<'a> {
    pub fn new(own: &'a [Family]) -> Result<Conventions<'a>, SceneError> {
        let mut families: Vec<&Family> = own.iter().collect();
        families.extend(shipped()?.iter());
        Ok(Conventions { families })
    }

    pub fn families(&self) -> &[&'a Family] {
        &self.families
    }

    /// The rules whose names match `name`, best first: exact matches of names without `*`, exact
    /// matches of patterns with `*`, then the same two loosely; within each, table by table.
    pub(crate) fn candidates(&self, name: &str) -> Vec<Candidate<'a>> {
        let mut out = Vec::new();
        if name.len() > MAX_NAME {
            return out;
        }
        let l = loose(name);
        for (pass, wild) in [(None, false), (None, true), (Some(l.as_str()), false), (Some(l.as_str()), true)] {
            for f in &self.families {
                if pass.is_some() && !f.loose {
                    continue;
                }
                for rule in &f.uniforms {
                    if let Some(p) = rule.names.iter().find(|p| p.text.contains('*') == wild && p.matches(name, pass)) {
                        out.push(Candidate { family: f, rule, pattern: &p.text });
                    }
                }
            }
        }
        out
    }

    /// The stream an attribute name asks for, and the table that says so.
    pub fn stream(&self, name: &str) -> Option<(Stream, &'a Family)> {
        if name.len() > MAX_NAME {
            return None;
        }
        for f in &self.families {
            if let Some(r) = f.attributes.iter().find(|r| r.names.iter().any(|p| p.matches(name, None))) {
                return Some((r.stream, f));
            }
        }
        self.families.iter().find_map(|f| f.loose_stream(name).map(|s| (s, *f)))
    }

    /// The known uniform name closest to `name` (edit distance, ignoring case and array indices),
    /// when it is close enough to be a misspelling: (name, family).
    pub fn closest(&self, name: &str) -> Option<(String, &'a str)> {
        if name.len() > MAX_NAME {
            return None;
        }
        let plain = |s: &str| {
            let mut out = String::new();
            let mut in_index = false;
            for c in s.chars() {
                match c {
                    '[' => in_index = true,
                    ']' => in_index = false,
                    c if !in_index => out.push(c.to_ascii_lowercase()),
                    _ => {}
                }
            }
            out
        };
        let target = plain(name);
        // A misspelling keeps the name's shape: `light.intensity` is no `LightIntensity`.
        let segments = |s: &str| s.matches('.').count();
        let limit = (target.chars().count() / 5).clamp(1, 3);
        let mut best: Option<(usize, String, &str)> = None;
        for f in &self.families {
            for rule in &f.uniforms {
                for p in &rule.names {
                    let Some(spelled) = p.spelled() else { continue };
                    if segments(&spelled) != segments(name) {
                        continue;
                    }
                    let d = edit_distance(&target, &plain(&spelled));
                    if d > 0 && d <= limit && best.as_ref().is_none_or(|b| d < b.0) {
                        best = Some((d, spelled, &f.name));
                    }
                }
            }
        }
        best.map(|(_, n, f)| (n, f))
    }
}

/// Levenshtein distance over characters.
pub(crate) fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let above = row[j + 1];
            row[j + 1] = (above + 1).min(row[j] + 1).min(diagonal + usize::from(ca != *cb));
            diagonal = above;
        }
    }
    row[b.len()]
}

/// The first array index in a GL name: `gPointLights[1].Base.Color` → 1.
pub(crate) fn first_index(name: &str) -> Option<usize> {
    let open = name.find('[')?;
    let close = name[open..].find(']')? + open;
    name[open + 1..close].parse().ok()
}

#[cfg(test)]
// Tests stop at the first surprise: `unwrap` is how they say so.
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn found(c: &Conventions, name: &str) -> Option<(String, String)> {
        c.candidates(name).first().map(|c| (c.family.name.clone(), c.pattern.to_string()))
    }

    #[test]
    fn the_shipped_tables_read() {
        let all = shipped().unwrap();
        let names: Vec<&str> = all.iter().map(|f| f.name.as_str()).collect();
        assert_eq!(names, ["lecture", "cookbook", "learnopengl", "ogldev", "opengl-tutorial"]);
        assert!(all.iter().all(|f| !f.uniforms.is_empty() && !f.attributes.is_empty() && !f.about.is_empty()));
    }

    #[test]
    fn patterns_expand_and_match() {
        assert_eq!(expand("{a,b}.x{c,d}").unwrap(), ["a.xc", "a.xd", "b.xc", "b.xd"]);
        assert!(expand("{a,{b}}").is_err() && expand("{a").is_err() && expand("a}").is_err());
        let g = |p: &str, s: &str| glob(p.as_bytes(), s.as_bytes());
        assert!(g("*light*[].color", "lights[2].color") && g("*light*[].color", "light.color") && g("*light*[].color", "spotlight.color"));
        assert!(!g("*light*[].color", "lightcolor") && !g("lightPositions[]", "lightPositions[x]"));
        assert!(g("gPointLights[].Base.Color", "gPointLights[1].Base.Color") && g("lightPositions[]", "lightPositions[0]"));
        assert_eq!(first_index("gSpotLights[1].Base.Base.Color"), Some(1));
        assert_eq!(loose("uLightDir"), "lightdir");
        assert_eq!(loose("u_light_dir"), "lightdir");
        assert_eq!(loose("gl_ModelViewMatrix"), "modelviewmatrix");
        assert_eq!(loose("uniformScale"), "uniformscale");
    }

    #[test]
    fn exact_names_before_loose_ones() {
        let c = Conventions::new(&[]).unwrap();
        // Exact, in its own family.
        assert_eq!(found(&c, "Light.La"), Some(("cookbook".into(), "Light.La".into())));
        assert_eq!(found(&c, "gDirectionalLight.Base.Color"), Some(("ogldev".into(), "gDirectionalLight.Base.Color".into())));
        assert_eq!(found(&c, "lightPos"), Some(("learnopengl".into(), "lightPos".into())));
        assert_eq!(found(&c, "LightPosition_worldspace"), Some(("opengl-tutorial".into(), "LightPosition_worldspace".into())));
        // Loose, in the lecture's.
        assert_eq!(found(&c, "uLightDir"), Some(("lecture".into(), "LightDir".into())));
        assert_eq!(found(&c, "u_mvp"), Some(("lecture".into(), "MVP".into())));
        assert_eq!(found(&c, "Lights[3].spotCosCutoff"), Some(("lecture".into(), "*light*[].spotCosCutoff".into())));
        // Case decides between the cookbook's editions.
        let cutoff = |n: &str| c.candidates(n).first().map(|c| c.rule.value.clone());
        assert_eq!(cutoff("Spot.cutoff"), Some(Source::Quantity(Quantity::Light(LightValue::SpotCutoffDegrees))));
        assert_eq!(cutoff("Spot.Cutoff"), Some(Source::Quantity(Quantity::Light(LightValue::SpotCutoffRadians))));
        assert!(c.candidates("weights[0]").is_empty());
    }

    #[test]
    fn attribute_names() {
        let c = Conventions::new(&[]).unwrap();
        for (n, s) in [
            ("VertexPosition", Stream::Position),
            ("aPos", Stream::Position),
            ("in_Position", Stream::Position),
            ("gl_Vertex", Stream::Position),
            ("piglit_vertex", Stream::Position),
            ("aVertexPosition", Stream::Position),
            ("vertPosition", Stream::Position),
            ("vertCoordinates_in", Stream::Position),
            ("vertexPosition_modelspace", Stream::Position),
            ("position", Stream::Position),
            ("Position", Stream::Position),
            ("VertexNormal", Stream::Normal),
            ("gl_Normal", Stream::Normal),
            ("aNormal", Stream::Normal),
            ("vertexNormal_modelspace", Stream::Normal),
            ("VertexColor", Stream::Color),
            ("in_Color", Stream::Color),
            ("aTexCoords", Stream::TexCoord),
            ("gl_MultiTexCoord0", Stream::TexCoord),
            ("VertexTexCoord", Stream::TexCoord),
            ("vertexUV", Stream::TexCoord),
            ("gl_MultiTexCoord1", Stream::TexCoord1),
            ("aTexCoords2", Stream::TexCoord1),
            ("VertexTangent", Stream::Tangent),
            ("aTangent", Stream::Tangent),
            ("aBitangent", Stream::Bitangent),
            ("BoneIDs", Stream::BoneIds),
        ] {
            assert_eq!(c.stream(n).map(|x| x.0), Some(s), "{n}");
        }
        assert!(c.stream("weights_of_things").is_none());
        assert!(c.stream(&"a".repeat(1000)).is_none());
    }

    #[test]
    fn a_teachers_table_comes_first_and_is_checked() {
        let own = Family::parse(
            "family = \"my-course\"\nloose = true\n[[uniform]]\nnames = [\"Lumiere{Pos,Position}\", \"MVPMatrix\"]\nvalue = \"light.point\"\nspace = \"world\"\n\n[[attribute]]\nnames = [\"sommet\"]\nstream = \"position\"\n",
            "my-course.toml",
        )
        .unwrap();
        let binding = [own];
        let c = Conventions::new(&binding).unwrap();
        assert_eq!(found(&c, "LumierePos"), Some(("my-course".into(), "LumierePos".into())));
        assert_eq!(found(&c, "u_lumiere_position"), Some(("my-course".into(), "LumierePosition".into())));
        // Its exact name wins over the lecture's.
        assert_eq!(found(&c, "MVPMatrix"), Some(("my-course".into(), "MVPMatrix".into())));
        assert_eq!(c.stream("sommet").map(|x| (x.0, x.1.name.as_str())), Some((Stream::Position, "my-course")));
        for (text, want) in [
            ("family = \"x\"\n[[uniform]]\nnames = [\"a\"]\nvalue = \"light.positon\"\n", "`uniform[0]`: `value` = \"light.positon\" is not a scene value"),
            ("family = \"x\"\n[[uniform]]\nnames = [\"a\"]\nvalue = \"light.point\"\nspace = \"screen\"\n", "`space` = \"screen\""),
            ("family = \"x\"\n[[uniform]]\nnames = [\"a\"]\nvalue = 1\nlight = [\"sun\"]\n", "`light` = \"sun\""),
            ("family = \"x\"\n[[uniform]]\nnames = []\nvalue = 1\n", "`names` is empty"),
            ("family = \"x\"\n[[uniform]]\nnames = [\"a\"]\nvalue = \"nan\"\n", "not a scene value"),
            ("family = \"x\"\n[[uniform]]\nnames = [\"a\"]\nvalue = nan\n", "must be finite"),
            ("family = \"x\"\n[[attribute]]\nnames = [\"a\"]\nstream = \"uv\"\n", "`stream` = \"uv\""),
            ("family = \"x\"\ncolour = 1\n", "unknown field `colour`"),
            ("family = \"\"\n", "`family` must name"),
        ] {
            let e = Family::parse(text, "t.toml").unwrap_err();
            assert!(e.contains(want), "{text}: {e}");
        }
    }

    #[test]
    fn unknown_names_get_the_closest_known_one() {
        let c = Conventions::new(&[]).unwrap();
        assert_eq!(c.closest("Light.Lx"), Some(("Light.La".into(), "cookbook")));
        assert_eq!(c.closest("gNumPointLight"), Some(("gNumPointLights".into(), "ogldev")));
        assert_eq!(c.closest("gEyeWorldPoss"), Some(("gEyeWorldPos".into(), "ogldev")));
        assert_eq!(c.closest("gPointLights[2].Atten.Exq").map(|x| x.0), Some("gPointLights[i].Atten.Exp".into()));
        assert_eq!(c.closest("uTotallyUnrelated"), None);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
    }
}
