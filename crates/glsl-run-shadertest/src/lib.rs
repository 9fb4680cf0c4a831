//! piglit's `.shader_test` files, run on glsl-run: the subset described in
//! `shared/notes/shader-test-format.md`, with piglit's meanings (window coordinates from the
//! bottom-left, its probe tolerances, `draw rect` as a triangle strip in NDC, GL's initial state).
//!
//! A file passes when every probe passes; anything outside the subset makes it skip with the
//! reason named, never pass silently; a shader that does not compile fails with the diagnostic
//! at the file's own line numbers (shader sections are compiled from the file with everything
//! else blanked out, so positions are the file's). [`run_text_with`] runs a file with other
//! sources in place of its shader sections (a lab's student program), each compiled as its own
//! file.
//!
//! Files come from people who may be hostile: window and texture sizes, vertex ranges and probe
//! coordinates are checked (with checked arithmetic) before anything is allocated or drawn, and
//! no input line makes the runner panic.

mod limits;
mod parse;
mod scan;

pub use limits::{Limit, Limits};
pub use parse::{ShaderTest, parse};

use glsl_run_front::{SourceFile, Stage, render_text};
use glsl_run_gpu::{
    DrawState, Gpu, Program, Target, TextureDesc, TextureDim, TextureUnits, Topology, UniformValue, Uniforms, VertexAttribute, VertexInput, VertexValues, Wrap,
};
use glsl_run_image::Image;
use parse::{Line, after_words};
use scan::{Scanned, parse_floats, parse_ints, parse_uints, scan};
use std::path::Path;

/// The largest window width or height, and texture width or height, glsl-run's runner makes:
/// WebGPU's default `max_texture_dimension_2d`.
pub const MAX_SIZE: u32 = 8192;

/// The most vertices `draw arrays` draws without a `[vertex data]` section (first + count), so a
/// file cannot make the runner build an index list of any size.
const MAX_ATTRIBUTELESS_VERTICES: usize = 1 << 20;

/// The most layers of an array texture the runner makes: WebGPU's default
/// `max_texture_array_layers`.
const MAX_LAYERS: u32 = 256;

/// Texture units a `texture` command may name, 0..31 (as scenes and the OpenGL path use).
const TEXTURE_UNITS: u32 = 32;

/// Texel bytes the textures bound at one time may hold together (four of the largest).
const MAX_TEXTURE_BYTES: usize = 4 * 4 * (MAX_SIZE as usize) * (MAX_SIZE as usize);

/// Sources that take the place of a file's shader sections (`None`: the file's own).
///
/// A replacement is compiled as its own file, so diagnostics name it and its own lines
/// (`blinn-phong.frag:20:5`); the file's sections are found in the file's text alone, so nothing
/// in a replacement (a line `[see lecture 3, slide 12]`) can open or close a section. A
/// replacement is that stage's source whatever the file gives for the stage: a
/// `[vertex shader]`, a `[vertex shader passthrough]`, or nothing (fixed-function vertex
/// processing); pass `None` to keep the file's.
#[derive(Clone, Debug, Default)]
pub struct Shaders {
    pub vertex: Option<SourceFile>,
    pub fragment: Option<SourceFile>,
    /// Run the program as `Options::check_nonfinite` translates it: the result's `nonfinite`
    /// holds what its sites and outputs recorded.
    pub check_nonfinite: bool,
}

/// What a checked program's draws recorded (see `Shaders::check_nonfinite`).
#[derive(Clone, Debug)]
pub struct NonFiniteRecords {
    /// The extra output: red where a colour output was a NaN, green where an infinity.
    pub flags: Image,
    /// The sites and their records, when the program has sites.
    pub sites: Option<(glsl_run_front::SiteTrace, glsl_run_gpu::SiteRecords)>,
}

/// How many `probe` commands the `[test]` section of a file's text has (a lab can refuse a file
/// that checks nothing).
pub fn probe_count(text: &str) -> usize {
    parse(text).probe_count()
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Outcome {
    Pass,
    Fail(String),
    Skip(String),
}

impl Outcome {
    pub fn word(&self) -> &'static str {
        match self {
            Outcome::Pass => "PASS",
            Outcome::Fail(_) => "FAIL",
            Outcome::Skip(_) => "SKIP",
        }
    }
    pub fn reason(&self) -> &str {
        match self {
            Outcome::Pass => "",
            Outcome::Fail(r) | Outcome::Skip(r) => r,
        }
    }
}

#[derive(Clone, Debug)]
pub struct FileResult {
    pub path: String,
    pub outcome: Outcome,
    pub probes_passed: usize,
    pub probes_failed: usize,
    /// Every failing probe (the outcome names the first).
    pub failures: Vec<String>,
    /// Uniform commands naming uniforms the program does not use (GL drops them as inactive).
    pub inactive: Vec<String>,
    /// Compiler diagnostics, rendered, when the shaders did not compile.
    pub diagnostics: Option<String>,
    /// The framebuffer after the last command.
    pub image: Option<Image>,
    /// With `glsl-run test --compare-gl`: OpenGL's framebuffer after the last command.
    pub gl_image: Option<Image>,
    /// With `Shaders::check_nonfinite`: what the checked program recorded.
    pub nonfinite: Option<NonFiniteRecords>,
}

/// GLSL versions glsl-run runs, as `[require]` compares them, and the GL version it stands for.
const MAX_GLSL: u32 = 410;
const MAX_GL: u32 = 41;

/// Extensions whose behaviour glsl-run provides.
const EXTENSIONS: [&str; 9] = [
    "GL_ARB_gpu_shader5",
    "GL_ARB_texture_rectangle",
    "GL_EXT_texture_array",
    "GL_ARB_explicit_attrib_location",
    "GL_ARB_separate_shader_objects",
    "GL_ARB_uniform_buffer_object",
    "GL_ARB_shader_bit_encoding",
    "GL_ARB_fragment_coord_conventions",
    "GL_ARB_texture_gather",
];

/// `have OP want` for a `[require]` comparison operator (piglit's `< <= == != >= >`, and `=`).
fn compare<T: PartialOrd>(op: &str, have: T, want: T) -> Option<bool> {
    Some(match op {
        ">=" => have >= want,
        ">" => have > want,
        "<=" => have <= want,
        "<" => have < want,
        "=" | "==" => have == want,
        "!=" => have != want,
        _ => return None,
    })
}

/// `1.30` → 130, `3.3` → 33.
fn version_number(s: &str, digits: usize) -> Option<u32> {
    let (a, b) = s.split_once('.')?;
    let b: String = b.chars().take(digits).collect();
    let b = format!("{b:0<digits$}");
    let scale = 10u32.checked_pow(u32::try_from(digits).ok()?)?;
    a.parse::<u32>().ok()?.checked_mul(scale)?.checked_add(b.parse::<u32>().ok()?)
}

struct Requirements {
    size: (u32, u32),
    depth: bool,
    /// `GLSL >= N`: the version shader_runner gives a shader section without `#version`.
    glsl: Option<u32>,
    /// `ignore_missing_uniforms`: a `uniform` command naming no active uniform does nothing
    /// (shader_runner's flag of that name) instead of failing the file.
    ignore_missing_uniforms: bool,
}

/// A window or texture size, checked against [`MAX_SIZE`] before anything is allocated: the
/// number of RGBA8 bytes it takes.
fn rgba_bytes(width: u32, height: u32) -> Option<usize> {
    if !(1..=MAX_SIZE).contains(&width) || !(1..=MAX_SIZE).contains(&height) {
        return None;
    }
    let pixels = u64::from(width).checked_mul(u64::from(height)).filter(|p| *p <= u64::from(MAX_SIZE) * u64::from(MAX_SIZE))?;
    usize::try_from(pixels).ok()?.checked_mul(4)
}

/// `[require]`: a requirement glsl-run cannot meet skips the file (naming it); a `SIZE` it will
/// not open fails it (a window that size is a broken file, not a missing feature). Limits
/// (`GL_MAX_VARYING_COMPONENTS >= 64`, `INT GL_MAX_DRAW_BUFFERS >= 4`) are checked against
/// `limits`.
fn requirements(lines: &[Line], limits: &Limits) -> Result<Requirements, Stop> {
    let mut r = Requirements { size: (250, 250), depth: false, glsl: None, ignore_missing_uniforms: false };
    for l in lines {
        let w: Vec<&str> = l.text.split_whitespace().collect();
        let skip = |why: String| Stop::Skip(format!("line {}: {why}", l.number));
        match w.as_slice() {
            ["SIZE", a, b] => {
                let size = a.parse::<u32>().ok().zip(b.parse::<u32>().ok()).filter(|&(x, y)| rgba_bytes(x, y).is_some());
                let Some(size) = size else {
                    return Err(Stop::Fail(format!(
                        "line {}: `SIZE {a} {b}`: the width and height must each be 1..={MAX_SIZE}, at most {MAX_SIZE}×{MAX_SIZE} pixels ({MAX_SIZE} is the largest window glsl-run's runner opens)",
                        l.number
                    )));
                };
                r.size = size;
            }
            ["SIZE", ..] => return Err(Stop::Fail(format!("line {}: `SIZE WIDTH HEIGHT` takes two numbers", l.number))),
            ["depthbuffer"] => r.depth = true,
            ["ignore_missing_uniforms"] => r.ignore_missing_uniforms = true,
            // shader_runner's address-space limit for its own process: nothing to do here.
            ["rlimit", n] if n.parse::<u64>().is_ok() => {}
            // A file with SPIR-V sections as well: glsl-run runs its GLSL ones.
            ["SPIRV", "YES" | "NO"] => {}
            ["SPIRV", ..] => return Err(skip(format!("requires SPIR-V shaders (`{}`)", l.text))),
            ["SSO", "ENABLED"] | ["SEPARABLE", "PROGRAM", "ENABLED"] => {
                return Err(skip(format!("separate shader objects (`{}`) are not supported", l.text)));
            }
            ["GLSL", "ES", ..] | ["GL", "ES", ..] => return Err(skip(format!("requires OpenGL ES (`{}`)", l.text))),
            ["GLSL", op, v] => {
                let v = version_number(v, 2).ok_or_else(|| skip(format!("bad version in `{}`", l.text)))?;
                if compare(op, MAX_GLSL, v) != Some(true) {
                    return Err(skip(format!("requires `{}` (glsl-run runs GLSL 1.10-4.10)", l.text)));
                }
                if *op == ">=" {
                    r.glsl = Some(v);
                }
            }
            ["GL", op, v] | ["GL", "CORE" | "COMPAT", op, v] => {
                let v = version_number(v, 1).ok_or_else(|| skip(format!("bad version in `{}`", l.text)))?;
                if compare(op, MAX_GL, v) != Some(true) {
                    return Err(skip(format!("requires `{}` (glsl-run provides OpenGL 4.1 semantics)", l.text)));
                }
            }
            // shader_runner's two forms: `GL_MAX_X >= N` for the limits it reads at start-up,
            // `INT GL_X >= N` for any glGetIntegerv value.
            ["INT", name, op, rest @ ..] | [name, op, rest @ ..] if name.starts_with("GL_") && compare(op, 0, 0).is_some() => {
                limit_requirement(l, name, op, &rest.join(" "), limits)?;
            }
            [ext] if ext.starts_with("GL_") || ext.starts_with("!GL_") => {
                if let Some(neg) = ext.strip_prefix('!') {
                    if EXTENSIONS.contains(&neg) {
                        return Err(skip(format!("requires that {neg} be absent")));
                    }
                } else if *ext == "GL_ARB_gpu_shader_fp64" {
                    if !limits.doubles {
                        return Err(skip(format!("requires extension {ext}: this device has no 64-bit floats (wgpu's SHADER_F64)")));
                    }
                } else if *ext == "GL_ARB_texture_cube_map_array" {
                    if !limits.cube_arrays {
                        return Err(skip(format!("requires extension {ext}: this device has no cube-map array textures")));
                    }
                } else if !EXTENSIONS.contains(ext) {
                    return Err(skip(format!("requires extension {ext}")));
                }
            }
            _ => return Err(skip(format!("unsupported requirement `{}`", l.text))),
        }
    }
    Ok(r)
}

/// `GL_MAX_X OP N` against `limits`: a SKIP that names the limit, the value glsl-run has and
/// where it comes from when the comparison does not hold (or the limit is not one glsl-run
/// knows).
fn limit_requirement(l: &Line, name: &str, op: &str, value: &str, limits: &Limits) -> Result<(), Stop> {
    let skip = |why: String| Stop::Skip(format!("line {}: {why}", l.number));
    // shader_runner reads the number with atoi (strtol's digits, anything after ignored).
    let Some((want, _)) = scan::strtoll(value, 10) else {
        return Err(skip(format!("`{}`: {name} is compared with `{value}`, which is not a number", l.text)));
    };
    let want = i64::from(want as i32);
    let Some(limit) = limits.get(name) else { return Err(skip(format!("requires `{}`: glsl-run does not know the limit {name}", l.text))) };
    if compare(op, limit.value, want) != Some(true) {
        return Err(skip(format!("requires {name} {op} {want}; glsl-run has {} ({})", limit.value, limit.source)));
    }
    Ok(())
}

/// GLSL version of a shader source (its `#version` line), 110 without one.
fn source_version(src: &str) -> (u32, bool) {
    for l in src.lines() {
        let t = l.trim();
        if let Some(rest) = t.strip_prefix("#version") {
            let mut w = rest.split_whitespace();
            let v = w.next().and_then(|v| v.parse().ok()).unwrap_or(110);
            let compat = w.next() == Some("compatibility");
            return (v, compat);
        }
        if !t.is_empty() && !t.starts_with("//") {
            break;
        }
    }
    (110, false)
}

fn passthrough_vs(fs_version: u32, fs_compat: bool) -> String {
    if fs_version >= 130 {
        let profile = if fs_compat { " compatibility" } else { "" };
        format!("#version {fs_version}{profile}\nin vec4 piglit_vertex;\nvoid main() {{ gl_Position = piglit_vertex; }}\n")
    } else {
        "#version 110\nattribute vec4 piglit_vertex;\nvoid main() { gl_Position = piglit_vertex; }\n".into()
    }
}

/// Fixed-function vertex processing with GL's default state, for files with no vertex shader.
fn fixed_function_vs(fs: &str) -> String {
    // ftransform(): the model-view and projection matrices (`ortho` loads the projection).
    let mut s = String::from("#version 110\nvoid main() {\n    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;\n");
    if fs.contains("gl_Color") {
        // Lighting is off: the colour is the current colour, (1, 1, 1, 1) by default.
        s.push_str("    gl_FrontColor = vec4(1.0);\n");
    }
    if fs.contains("gl_TexCoord") {
        s.push_str("    gl_TexCoord[0] = gl_MultiTexCoord0;\n");
    }
    s.push_str("}\n");
    s
}

struct Columns {
    names: Vec<(String, u32, char)>,
    /// Each vertex's values as 32-bit patterns, read by the column's type (`f32` bits, or the
    /// `i32`/`u32`).
    rows: Vec<Vec<u32>>,
}

fn vertex_data(lines: &[Line]) -> Result<Option<Columns>, String> {
    let Some(header) = lines.first() else { return Ok(None) };
    let mut names = Vec::new();
    for col in header.text.split_whitespace() {
        let parts: Vec<&str> = col.split('/').collect();
        let (name, ty, n) = match parts.as_slice() {
            [n, t, c] => (*n, *t, *c),
            [n, t] => (*n, *t, "1"),
            _ => return Err(format!("line {}: vertex data column `{col}` is not name/type/count", header.number)),
        };
        let kind = match ty {
            "float" => 'f',
            "int" => 'i',
            "uint" => 'u',
            other => return Err(format!("line {}: vertex data of type {other} is not supported", header.number)),
        };
        let comps = match n.parse::<u32>() {
            Ok(k @ 1..=4) => k,
            Ok(k) => return Err(format!("line {}: vertex data column `{col}` has {k} components; an attribute has 1 to 4", header.number)),
            Err(_) => match n {
                "float" | "int" | "uint" => 1,
                t if t.ends_with("vec2") => 2,
                t if t.ends_with("vec3") => 3,
                t if t.ends_with("vec4") => 4,
                t => return Err(format!("line {}: vertex data column type {t} is not supported", header.number)),
            },
        };
        names.push((name.to_string(), comps, kind));
    }
    // At most 4 components a column: the sum cannot overflow.
    let want: usize = names.iter().map(|c| c.1 as usize).sum();
    let mut rows = Vec::new();
    for l in lines.iter().skip(1) {
        // As piglit's vertex data reader: each value by its column's type (strtod, or strtol /
        // strtoul in base 0), one after the other.
        let mut rest = l.text.as_str();
        let mut row = Vec::with_capacity(want);
        for (_, k, kind) in &names {
            let k = *k as usize;
            let (bits, after): (Vec<u32>, &str) = match kind {
                'i' => {
                    let (v, r) = parse_ints(rest, k);
                    (v.into_iter().map(|x| x as u32).collect(), r)
                }
                'u' => parse_uints(rest, k),
                _ => {
                    let (v, r) = parse_floats(rest, k);
                    (v.into_iter().map(f32::to_bits).collect(), r)
                }
            };
            let short = bits.len() < k;
            row.extend(bits);
            rest = after;
            if short {
                break;
            }
        }
        if row.len() < want {
            let at = rest.split_whitespace().next().map(|w| format!(" (`{w}` is not a number)")).unwrap_or_default();
            return Err(format!("line {}: a vertex has {} values; the header needs {want}{at}", l.number, row.len()));
        }
        if !rest.trim().is_empty() {
            return Err(format!("line {}: a vertex has more than the {want} values the header needs (`{}`)", l.number, rest.trim()));
        }
        rows.push(row);
    }
    Ok(Some(Columns { names, rows }))
}

/// Values a `uniform` command of this type takes.
fn components_of(ty: &str) -> usize {
    let base = ty.strip_prefix(['i', 'u', 'd']).filter(|r| r.starts_with("vec") || r.starts_with("mat")).unwrap_or(ty);
    match base {
        "vec2" => 2,
        "vec3" => 3,
        "vec4" => 4,
        "mat2" | "mat2x2" => 4,
        "mat3" | "mat3x3" => 9,
        "mat4" | "mat4x4" => 16,
        "mat2x3" | "mat3x2" => 6,
        "mat2x4" | "mat4x2" => 8,
        "mat3x4" | "mat4x3" => 12,
        _ => 1,
    }
}

fn topology(name: &str) -> Option<Topology> {
    Some(match name.trim_start_matches("GL_") {
        "TRIANGLES" => Topology::Triangles,
        "TRIANGLE_STRIP" => Topology::TriangleStrip,
        "TRIANGLE_FAN" => Topology::TriangleFan,
        "LINES" => Topology::Lines,
        "LINE_STRIP" => Topology::LineStrip,
        "LINE_LOOP" => Topology::LineLoop,
        "POINTS" => Topology::Points,
        _ => return None,
    })
}

/// Whether the runner knows a `[test]` command (checked before anything runs, so a file with an
/// unsupported command skips instead of failing on the way to it). Commands are told apart by
/// their words, as shader_runner's prefixes tell them; what follows is read when it runs.
fn supported(t: &str) -> bool {
    let w: Vec<&str> = t.split_whitespace().collect();
    match w.as_slice() {
        ["clear"] | ["clear", "color", ..] | ["clear", "depth", _, ..] => true,
        // Patches are for tessellation shaders.
        ["draw", "rect", "patch", ..] | ["draw", "rect", "ortho", "patch", ..] => false,
        ["draw", "rect", ..] => true,
        ["draw", "arrays", "instanced", ..] => false,
        ["draw", "arrays", mode, _, _, ..] => topology(mode).is_some(),
        ["enable" | "disable", "GL_DEPTH_TEST" | "GL_CULL_FACE"] => true,
        ["ortho", ..] | ["frustum", _, ..] => true,
        ["uniform", ..] | ["tolerance", ..] => true,
        ["ubo", "array", "index", _] => true,
        ["texture", "rgbw" | "checkerboard", ..] => true,
        ["probe", "all", "rgba" | "rgb", ..] => true,
        ["probe", "rgba" | "rgb", ..] | ["relative", "probe", "rgba" | "rgb", ..] => true,
        ["probe", "rect", "rgba" | "rgb", ..] | ["relative", "probe", "rect", "rgba" | "rgb", ..] => true,
        _ => false,
    }
}

/// A failure that ends the file (the first reason wins).
enum Stop {
    Fail(String),
    Skip(String),
}

/// What the `[test]` commands need from the API that draws: glsl-run's wgpu runtime, or the
/// platform's OpenGL for `--compare-gl`.
pub trait Api {
    fn clear(&mut self, color: Option<[f64; 4]>, depth: Option<f32>) -> Result<(), String>;
    /// `Ok(false)`: the program has no active uniform of this name (GL's location -1).
    fn set_uniform(&mut self, name: &str, value: &UniformValue) -> Result<bool, String>;
    fn texture(&mut self, unit: u32, desc: &TextureDesc) -> Result<(), String>;
    /// `Ok(false)`: there is no program (a file without shaders).
    fn draw(&mut self, input: &VertexInput, state: DrawState) -> Result<bool, String>;
    fn read(&mut self) -> Result<Image, String>;
    /// What a checked program recorded (`Shaders::check_nonfinite`); `None` when it was not checked.
    fn nonfinite(&mut self) -> Result<Option<NonFiniteRecords>, String> {
        Ok(None)
    }
    /// The fixed-function projection matrix (column-major) from now on, as `ortho` and
    /// `frustum` load it; the model-view matrix stays the identity, as shader_runner leaves it.
    fn projection(&mut self, matrix: [f32; 16]) -> Result<(), String>;
}

/// glsl-run's own path: the translated program on wgpu.
struct WgpuApi<'g> {
    gpu: &'g Gpu,
    /// `None` for files without shaders (clears and probes only).
    program: Option<(Program, Uniforms)>,
    units: TextureUnits,
    target: Target,
}

impl Api for WgpuApi<'_> {
    fn clear(&mut self, color: Option<[f64; 4]>, depth: Option<f32>) -> Result<(), String> {
        self.gpu.clear(&self.target, color, depth);
        Ok(())
    }
    fn set_uniform(&mut self, name: &str, value: &UniformValue) -> Result<bool, String> {
        let Some((_, uniforms)) = self.program.as_mut() else { return Err("`uniform` in a file without shaders".into()) };
        match uniforms.set(name, value) {
            Ok(()) => Ok(true),
            Err(glsl_run_gpu::SetError::Inactive(_)) => Ok(false),
            // shader_runner writes a uniform block member from the command's type whatever the
            // member's (`uniform vec2 s[0].x 0.1` copies two floats to `x`'s offset, the second
            // over the bytes after it, which the file's next commands write again): the member
            // gets the leading values.
            Err(glsl_run_gpu::SetError::Count { want, got, .. })
                if got > want && uniforms.reflection().uniforms.iter().any(|u| u.name == name && u.block.is_some()) =>
            {
                uniforms.set(name, &leading(value, want)).map(|()| true).map_err(|e| e.to_string())
            }
            Err(e) => Err(e.to_string()),
        }
    }
    fn projection(&mut self, matrix: [f32; 16]) -> Result<(), String> {
        let Some((_, uniforms)) = self.program.as_mut() else { return Ok(()) };
        let m = glam::Mat4::from_cols_array(&matrix);
        let inverse = m.inverse();
        // With the model-view matrix the identity, every matrix built-in made from the
        // projection is the projection's.
        let builtins: Vec<String> =
            uniforms.reflection().uniforms.iter().filter(|u| u.builtin && u.default.is_none() && u.gl_type == "mat4").map(|u| u.name.to_string()).collect();
        for name in builtins {
            let value = match name.strip_prefix("gl_ModelView").unwrap_or(name.trim_start_matches("gl_")) {
                "ProjectionMatrix" => m,
                "ProjectionMatrixInverse" => inverse,
                "ProjectionMatrixTranspose" => m.transpose(),
                "ProjectionMatrixInverseTranspose" => inverse.transpose(),
                _ => continue,
            };
            uniforms.set(&name, &UniformValue::Float(value.to_cols_array().to_vec())).map_err(|e| e.to_string())?;
        }
        Ok(())
    }
    fn texture(&mut self, unit: u32, desc: &TextureDesc) -> Result<(), String> {
        let t = self.gpu.create_texture(desc).map_err(|e| e.to_string())?;
        self.units.bind(unit, t);
        Ok(())
    }
    fn draw(&mut self, input: &VertexInput, state: DrawState) -> Result<bool, String> {
        let Some((program, uniforms)) = self.program.as_mut() else { return Ok(false) };
        let mesh = self.gpu.upload(program, input).map_err(|e| e.to_string())?;
        self.gpu.draw(&mut self.target, program, &mesh, uniforms, &self.units, state).map_err(|e| e.to_string())?;
        Ok(true)
    }
    fn read(&mut self) -> Result<Image, String> {
        self.target.read(self.gpu).map_err(|e| e.to_string())
    }
    fn nonfinite(&mut self) -> Result<Option<NonFiniteRecords>, String> {
        let Some((program, _)) = &self.program else { return Ok(None) };
        let Some(location) = program.reflection.nonfinite_output else { return Ok(None) };
        let flags = match self.target.read_output(self.gpu, location) {
            Ok(f) => f,
            // No draw wrote it (a file that only clears and probes).
            Err(_) => return Ok(None),
        };
        let records = self.target.read_sites(self.gpu).map_err(|e| e.to_string())?;
        let sites = program.reflection.site_trace.clone().zip(records);
        Ok(Some(NonFiniteRecords { flags, sites }))
    }
}

/// The platform's OpenGL running the file's original GLSL.
struct GlApi<'a> {
    gl: &'a mut glsl_run_gl::Gl,
    program: Option<glsl_run_gl::GlProgram>,
    values: Vec<(String, UniformValue)>,
    textures: Vec<(u32, glsl_run_gl::GlTexture)>,
    target: glsl_run_gl::GlTarget,
}

impl Api for GlApi<'_> {
    fn clear(&mut self, color: Option<[f64; 4]>, depth: Option<f32>) -> Result<(), String> {
        self.gl.clear(&self.target, color, depth).map_err(|e| e.to_string())
    }
    fn set_uniform(&mut self, name: &str, value: &UniformValue) -> Result<bool, String> {
        let Some(p) = &self.program else { return Err("`uniform` in a file without shaders".into()) };
        if !p.has_uniform(name) {
            return Ok(false);
        }
        self.values.retain(|(n, _)| n != name);
        self.values.push((name.to_string(), value.clone()));
        Ok(true)
    }
    fn texture(&mut self, unit: u32, desc: &TextureDesc) -> Result<(), String> {
        let compat = self.program.as_ref().is_some_and(|p| p.compat());
        let t = self.gl.texture(desc, compat).map_err(|e| e.to_string())?;
        self.textures.retain(|(u, _)| *u != unit);
        self.textures.push((unit, t));
        Ok(())
    }
    fn draw(&mut self, input: &VertexInput, state: DrawState) -> Result<bool, String> {
        let Some(p) = &self.program else { return Ok(false) };
        let units: Vec<(u32, &glsl_run_gl::GlTexture)> = self.textures.iter().map(|(u, t)| (*u, t)).collect();
        self.gl.draw(&self.target, p, input, &self.values, &units, state).map_err(|e| e.to_string())?;
        Ok(true)
    }
    fn read(&mut self) -> Result<Image, String> {
        self.gl.read(&self.target).map_err(|e| e.to_string())
    }
    fn projection(&mut self, matrix: [f32; 16]) -> Result<(), String> {
        // glsl-run-gl loads the fixed-function projection from this value.
        self.values.retain(|(n, _)| n != "gl_ProjectionMatrix");
        self.values.push(("gl_ProjectionMatrix".into(), UniformValue::Float(matrix.to_vec())));
        Ok(())
    }
}

/// The first `n` values of `value` (of its kind).
fn leading(value: &UniformValue, n: usize) -> UniformValue {
    match value {
        UniformValue::Float(v) => UniformValue::Float(v.iter().copied().take(n).collect()),
        UniformValue::Double(v) => UniformValue::Double(v.iter().copied().take(n).collect()),
        UniformValue::Int(v) => UniformValue::Int(v.iter().copied().take(n).collect()),
        UniformValue::Uint(v) => UniformValue::Uint(v.iter().copied().take(n).collect()),
        UniformValue::Bool(v) => UniformValue::Bool(v.iter().copied().take(n).collect()),
    }
}

struct Runner<'g> {
    api: Box<dyn Api + 'g>,
    width: u32,
    height: u32,
    clear_color: [f64; 4],
    clear_depth: f32,
    mask_color: bool,
    mask_depth: bool,
    depth_test: bool,
    cull: bool,
    tolerance: [f32; 4],
    columns: Option<Columns>,
    /// The framebuffer as read back after the last draw or clear (read once, probed in place).
    image: Option<Image>,
    /// Texel bytes of the texture bound to each unit.
    texture_bytes: Vec<(u32, usize)>,
    /// `[require]`'s `ignore_missing_uniforms`.
    ignore_missing_uniforms: bool,
    /// `ubo array index N`: the element of an array of uniform blocks that later `uniform`
    /// commands naming a member (`Block.member`) write.
    ubo_array_index: u32,
    result: FileResult,
    path: String,
}

impl Runner<'_> {
    fn rect(&mut self, x: f32, y: f32, w: f32, h: f32, tex: Option<[f32; 4]>) -> Result<(), Stop> {
        let pos = vec![x, y, 0.0, 1.0, x + w, y, 0.0, 1.0, x, y + h, 0.0, 1.0, x + w, y + h, 0.0, 1.0];
        let mut attributes = vec![
            VertexAttribute { name: "piglit_vertex".into(), components: 4, values: VertexValues::F32(pos.clone()) },
            VertexAttribute { name: "gl_Vertex".into(), components: 4, values: VertexValues::F32(pos) },
        ];
        if let Some([tx, ty, tw, th]) = tex {
            let tc = vec![tx, ty, tx + tw, ty, tx, ty + th, tx + tw, ty + th];
            attributes.push(VertexAttribute { name: "piglit_texcoord".into(), components: 2, values: VertexValues::F32(tc.clone()) });
            attributes.push(VertexAttribute { name: "gl_MultiTexCoord0".into(), components: 2, values: VertexValues::F32(tc) });
        }
        self.draw(VertexInput { topology: Topology::TriangleStrip, count: 4, attributes, indices: None, constant_missing: true })
    }

    fn draw(&mut self, input: VertexInput) -> Result<(), Stop> {
        let state = DrawState { depth_test: self.depth_test, cull: if self.cull { glsl_run_gpu::Cull::Back } else { glsl_run_gpu::Cull::None } };
        if !self.api.draw(&input, state).map_err(Stop::Fail)? {
            return Err(Stop::Skip("drawing without shaders needs fixed-function fragment processing, which is not supported".into()));
        }
        self.image = None;
        Ok(())
    }

    fn framebuffer(&mut self) -> Result<&Image, Stop> {
        if self.image.is_none() {
            self.image = Some(self.api.read().map_err(Stop::Fail)?);
        }
        self.image.as_ref().ok_or_else(|| Stop::Fail("no framebuffer".into()))
    }

    /// Checks the area `[x, y, w, h]`, window coordinates from the bottom-left, against
    /// `expected`: as floats with the tolerance (`bytes` false), or as piglit's byte probes.
    /// The framebuffer is read once after each draw or clear and probed where it lies.
    fn probe(&mut self, line: usize, [x, y, w, h]: [i64; 4], expected: &[f32], bytes: bool) -> Result<(), Stop> {
        if let Some(e) = expected.iter().find(|e| !e.is_finite()) {
            return Err(Stop::Fail(format!("line {line}: the expected colour has {e}: a probe compares finite numbers")));
        }
        let tol = self.tolerance;
        self.framebuffer()?;
        let Some(img) = self.image.as_ref() else { return Err(Stop::Fail("no framebuffer".into())) };
        let (fw, fh) = (i64::from(img.width), i64::from(img.height));
        let inside = x >= 0 && y >= 0 && w >= 1 && h >= 1 && x.checked_add(w).is_some_and(|e| e <= fw) && y.checked_add(h).is_some_and(|e| e <= fh);
        if !inside {
            let what = if w == 1 && h == 1 { format!("({x}, {y})") } else { format!("({x}, {y}, {w}, {h})") };
            return Err(Stop::Fail(format!("line {line}: probe {what} is outside the {fw}×{fh} window")));
        }
        let n = expected.len().min(4);
        // piglit's probe_rect_ubyte: the expected value truncated to a byte, and a difference of
        // ceil(tolerance × 255) or more fails.
        let want: Vec<i32> = expected.iter().map(|e| (e * 255.0) as i32).collect();
        let limit: Vec<i32> = tol.iter().map(|t| (t * 255.0).ceil() as i32).collect();
        // Inside the window: every coordinate below fits a u32.
        let (x0, x1) = (x as usize, (x + w) as usize);
        let stride = img.width as usize * 4;
        for py in y..y + h {
            // GL's row py is image row height - 1 - py.
            let row = (fh - 1 - py) as usize * stride;
            let Some(pixels) = img.data.get(row + x0 * 4..row + x1 * 4) else { return Err(Stop::Fail("the framebuffer is smaller than its size".into())) };
            for (i, p) in pixels.chunks_exact(4).enumerate() {
                let bad =
                    (0..n).any(|c| if bytes { (i32::from(p[c]) - want[c]).abs() >= limit[c] } else { (f32::from(p[c]) / 255.0 - expected[c]).abs() > tol[c] });
                if bad {
                    let px = x0 + i;
                    let obs: Vec<String> = (0..n).map(|c| format!("{:.3}", f32::from(p[c]) / 255.0)).collect();
                    let exp: Vec<String> = expected.iter().map(|e| format!("{e:.3}")).collect();
                    let msg = format!("line {line}: probe at ({px}, {py}): expected ({}), observed ({})", exp.join(", "), obs.join(", "));
                    self.result.probes_failed += 1;
                    self.result.failures.push(msg);
                    return Ok(());
                }
            }
        }
        self.result.probes_passed += 1;
        Ok(())
    }

    /// `uniform TYPE NAME VALUES`, read as shader_runner reads it: as many values as the type
    /// has components, each as `strtod`/`strtol` reads it (`1.0;` is 1.0, a comma ends the
    /// values), anything after them ignored. A line with fewer values than the type has: the
    /// others are 0 here (shader_runner sends whatever its stack held; the files real GL passes
    /// never read them, as `uniform vec4 v 0.1 0.9 0.9` for a shader reading `v.xyz`).
    fn uniform(&mut self, line: usize, rest: &str) -> Result<(), Stop> {
        let mut w = rest.split_whitespace();
        let (Some(ty), Some(name)) = (w.next(), w.next()) else { return Err(Stop::Fail(format!("line {line}: `uniform TYPE NAME VALUES`"))) };
        if name.starts_with(|c: char| c.is_ascii_digit()) {
            return Err(Stop::Skip(format!("line {line}: a uniform set by location (`{name}`) is not supported")));
        }
        let text = after_words(rest, 2);
        let want = components_of(ty);
        let (value, got) = match ty {
            "float" | "vec2" | "vec3" | "vec4" | "mat2" | "mat3" | "mat4" | "mat2x2" | "mat2x3" | "mat2x4" | "mat3x2" | "mat3x3" | "mat3x4" | "mat4x2"
            | "mat4x3" | "mat4x4" => {
                let (mut v, _) = parse_floats(text, want);
                let got = v.len();
                v.resize(want, 0.0);
                (UniformValue::Float(v), got)
            }
            "int" | "ivec2" | "ivec3" | "ivec4" => {
                let (mut v, _) = parse_ints(text, want);
                let got = v.len();
                v.resize(want, 0);
                (UniformValue::Int(v), got)
            }
            "uint" | "uvec2" | "uvec3" | "uvec4" => {
                let (mut v, _) = parse_uints(text, want);
                let got = v.len();
                v.resize(want, 0);
                (UniformValue::Uint(v), got)
            }
            "double" | "dvec2" | "dvec3" | "dvec4" | "dmat2" | "dmat3" | "dmat4" | "dmat2x2" | "dmat2x3" | "dmat2x4" | "dmat3x2" | "dmat3x3" | "dmat3x4"
            | "dmat4x2" | "dmat4x3" | "dmat4x4" => {
                let (mut v, _) = scan::parse_doubles(text, want);
                let got = v.len();
                v.resize(want, 0.0);
                (UniformValue::Double(v), got)
            }
            t => return Err(Stop::Skip(format!("line {line}: unsupported uniform type `{t}`"))),
        };
        if got == 0 {
            return Err(Stop::Fail(format!("line {line}: `uniform {ty} {name}` gives no value (a {ty} takes {want}; `{text}` does not start with a number)")));
        }
        let mut set = self.api.set_uniform(name, &value);
        // A member of an array of blocks, `Block.member`, is `Block[N].member` of the element
        // `ubo array index` chose.
        if let (Ok(false), Some((block, member))) = (&set, name.split_once('.')) {
            let element = format!("{block}[{}].{member}", self.ubo_array_index);
            if let Ok(true) = self.api.set_uniform(&element, &value) {
                set = Ok(true);
            }
        }
        match set {
            Ok(true) => Ok(()),
            Ok(false) if self.ignore_missing_uniforms => Ok(()),
            // piglit fails a `uniform` command whose location is -1 (unknown or inactive).
            Ok(false) => {
                self.result.inactive.push(name.to_string());
                Err(Stop::Fail(format!("line {line}: cannot get the location of uniform `{name}`: the program has no active uniform of that name")))
            }
            Err(e) => Err(Stop::Fail(format!("line {line}: {e}"))),
        }
    }

    /// `texture rgbw UNIT (W, H)` and `texture checkerboard UNIT LEVEL (W, H) (R, G, B, A)
    /// (R, G, B, A)`, read with shader_runner's `sscanf` patterns; and glsl-run's own
    /// `texture rgbw Rect UNIT (W, H)`, the same texels as a rectangle texture (shader_runner
    /// makes rectangle textures only of depth, `texture shadowRect`).
    fn texture(&mut self, line: usize, rest: &str) -> Result<(), Stop> {
        let kind = rest.split_whitespace().next().unwrap_or_default();
        let mut text = after_words(rest, 1);
        let rect = kind == "rgbw" && text.split_whitespace().next() == Some("Rect");
        if rect {
            text = after_words(text, 1);
        }
        let bad = |form: &str| Stop::Fail(format!("line {line}: cannot read `texture {rest}`: the command is `texture {kind} {form}`"));
        let (form, pattern, needed) = match kind {
            "rgbw" => {
                if let Some(dim) = text.split_whitespace().next().filter(|w| matches!(*w, "1DArray" | "2DArray")) {
                    return self.array_texture(line, dim, after_words(text, 1));
                }
                if let Some(dim) = text.split_whitespace().next().filter(|w| matches!(*w, "1D" | "3D")) {
                    return Err(Stop::Skip(format!("line {line}: `texture rgbw {dim}`: the runner makes 2D, rectangle and array textures only")));
                }
                ("UNIT (WIDTH, HEIGHT)", "%d ( %d , %d ) %31s", 3)
            }
            "checkerboard" => ("UNIT LEVEL (WIDTH, HEIGHT) (R, G, B, A) (R, G, B, A)", "%d %d ( %d , %d ) ( %f , %f , %f , %f ) ( %f , %f , %f , %f )", 12),
            other => return Err(Stop::Skip(format!("line {line}: unsupported texture kind `{other}`"))),
        };
        let v = scan(text, pattern);
        if v.len() < needed {
            return Err(bad(form));
        }
        // `texture rgbw 0 (8, 8) GL_RGBA8`: a format other than 8-bit RGBA is not made.
        if let Some(format) = v.get(3).and_then(Scanned::word)
            && kind == "rgbw"
            && !matches!(format, "GL_RGBA" | "GL_RGBA8")
        {
            return Err(Stop::Skip(format!("line {line}: `texture rgbw` in format {format}: the runner makes GL_RGBA8 textures only")));
        }
        let u = |k: usize| -> Result<u32, Stop> {
            let i = v.get(k).and_then(Scanned::int).ok_or_else(|| bad(form))?;
            u32::try_from(i).map_err(|_| Stop::Fail(format!("line {line}: `texture {rest}`: {i} is negative; units, levels and sizes are not")))
        };
        let f = |k: usize| v.get(k).and_then(Scanned::float).ok_or_else(|| bad(form));
        // Unit and size are checked before a texel is made.
        let sized = |unit: u32, width: u32, height: u32| -> Result<usize, Stop> {
            if unit >= TEXTURE_UNITS {
                return Err(Stop::Fail(format!("line {line}: texture unit {unit}: glsl-run's runner has units 0..{}", TEXTURE_UNITS - 1)));
            }
            rgba_bytes(width, height).ok_or_else(|| {
                Stop::Fail(format!(
                    "line {line}: a {width}×{height} texture: the width and height must each be 1..={MAX_SIZE} (the largest texture glsl-run's runner makes)"
                ))
            })
        };
        let (unit, width, height, bytes, data) = match kind {
            "rgbw" => {
                let (unit, width, height) = (u(0)?, u(1)?, u(2)?);
                let bytes = sized(unit, width, height)?;
                self.texture_budget(line, unit, bytes)?;
                let mut d = Vec::with_capacity(bytes);
                for y in 0..height {
                    for x in 0..width {
                        let px: [u8; 4] = match (x < width / 2, y < height / 2) {
                            (true, true) => [255, 0, 0, 255],
                            (false, true) => [0, 255, 0, 255],
                            (true, false) => [0, 0, 255, 255],
                            (false, false) => [255, 255, 255, 255],
                        };
                        d.extend_from_slice(&px);
                    }
                }
                (unit, width, height, bytes, d)
            }
            "checkerboard" => {
                let (unit, level, width, height) = (u(0)?, u(1)?, u(2)?, u(3)?);
                if level != 0 {
                    return Err(Stop::Skip(format!("line {line}: checkerboard at mip level {level}")));
                }
                let bytes = sized(unit, width, height)?;
                let c = |k: usize| -> Result<[u8; 4], Stop> {
                    let mut o = [0u8; 4];
                    for (i, v) in o.iter_mut().enumerate() {
                        *v = (f(k + i)?.clamp(0.0, 1.0) * 255.0).round() as u8;
                    }
                    Ok(o)
                };
                let (a, b) = (c(4)?, c(8)?);
                self.texture_budget(line, unit, bytes)?;
                // piglit_checkerboard_texture with squares of (w/2, h/2) texels: the first
                // colour where (x / sw) ^ (y / sh) is even.
                let (sw, sh) = ((width / 2).max(1), (height / 2).max(1));
                let mut d = Vec::with_capacity(bytes);
                for y in 0..height {
                    for x in 0..width {
                        let first = ((x / sw) ^ (y / sh)) & 1 == 0;
                        d.extend_from_slice(if first { &a } else { &b });
                    }
                }
                (unit, width, height, bytes, d)
            }
            other => return Err(Stop::Skip(format!("line {line}: unsupported texture kind `{other}`"))),
        };
        let dim = if rect { TextureDim::Rect } else { TextureDim::D2 };
        let desc = TextureDesc { width, height, layers: 1, dim, data, filter: glsl_run_gpu::Filter::Nearest, wrap: Wrap::ClampToEdge, mipmaps: false };
        self.api.texture(unit, &desc).map_err(|e| Stop::Fail(format!("line {line}: {e}")))?;
        self.texture_bytes.retain(|(u, _)| *u != unit);
        self.texture_bytes.push((unit, bytes));
        Ok(())
    }

    /// `texture rgbw 2DArray UNIT (W, H, LAYERS)` and `texture rgbw 1DArray UNIT (W, LAYERS)`:
    /// shader_runner's `piglit_array_texture`, each layer one colour (red, green, blue, white,
    /// red, ...), nearest filtering, clamped to the edge.
    fn array_texture(&mut self, line: usize, dim: &str, text: &str) -> Result<(), Stop> {
        let one_d = dim == "1DArray";
        let (form, pattern, needed) =
            if one_d { ("UNIT (WIDTH, LAYERS)", "%d ( %d , %d )", 3) } else { ("UNIT (WIDTH, HEIGHT, LAYERS)", "%d ( %d , %d , %d )", 4) };
        let v = scan(text, pattern);
        let bad = || Stop::Fail(format!("line {line}: cannot read `texture rgbw {dim} {text}`: the command is `texture rgbw {dim} {form}`"));
        if v.len() < needed {
            return Err(bad());
        }
        let mut numbers = Vec::with_capacity(needed);
        for k in 0..needed {
            let i = v.get(k).and_then(Scanned::int).ok_or_else(bad)?;
            numbers.push(u32::try_from(i).map_err(|_| Stop::Fail(format!("line {line}: `texture rgbw {dim} {text}`: {i} is negative")))?);
        }
        let (unit, width, height, layers) = if one_d { (numbers[0], numbers[1], 1, numbers[2]) } else { (numbers[0], numbers[1], numbers[2], numbers[3]) };
        if unit >= TEXTURE_UNITS {
            return Err(Stop::Fail(format!("line {line}: texture unit {unit}: glsl-run's runner has units 0..{}", TEXTURE_UNITS - 1)));
        }
        let layer_bytes = rgba_bytes(width, height).filter(|_| (1..=MAX_LAYERS).contains(&layers)).ok_or_else(|| {
            Stop::Fail(format!(
                "line {line}: a {width}×{height} texture of {layers} layers: the width and height must each be 1..={MAX_SIZE}, the layers 1..={MAX_LAYERS}"
            ))
        })?;
        let bytes = layer_bytes * layers as usize;
        self.texture_budget(line, unit, bytes)?;
        let colours: [[u8; 4]; 4] = [[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [255, 255, 255, 255]];
        let mut data = Vec::with_capacity(bytes);
        for layer in 0..layers {
            for _ in 0..width * height {
                data.extend_from_slice(&colours[layer as usize % 4]);
            }
        }
        let dim = if one_d { TextureDim::D1Array } else { TextureDim::D2Array };
        let desc = TextureDesc { width, height, layers, dim, data, filter: glsl_run_gpu::Filter::Nearest, wrap: Wrap::ClampToEdge, mipmaps: false };
        self.api.texture(unit, &desc).map_err(|e| Stop::Fail(format!("line {line}: {e}")))?;
        self.texture_bytes.retain(|(u, _)| *u != unit);
        self.texture_bytes.push((unit, bytes));
        Ok(())
    }

    /// Refuses a texture that would make the textures bound at once hold more than
    /// [`MAX_TEXTURE_BYTES`].
    fn texture_budget(&self, line: usize, unit: u32, bytes: usize) -> Result<(), Stop> {
        if !fits_budget(&self.texture_bytes, unit, bytes) {
            return Err(Stop::Fail(format!("line {line}: the textures bound at once would hold more than {} MiB of texels", MAX_TEXTURE_BYTES >> 20)));
        }
        Ok(())
    }

    /// One `[test]` command. Its numbers are read as shader_runner reads them (see [`scan`]):
    /// as many as the command needs, anything after them ignored; a command given fewer fails
    /// the file, naming its form (shader_runner would use whatever its stack held).
    fn command(&mut self, l: &Line) -> Result<(), Stop> {
        let t = l.text.as_str();
        let n = l.number;
        let skip = || Stop::Skip(format!("line {n}: unsupported command `{t}`"));
        let w: Vec<&str> = t.split_whitespace().collect();
        // `count` floats after the first `words` words, as parse_floats reads them.
        let floats = |words: usize, count: usize, form: &str| -> Result<Vec<f32>, Stop> {
            let text = after_words(t, words);
            let (v, _) = parse_floats(text, count);
            if v.len() < count {
                return Err(Stop::Fail(format!("line {n}: `{form}` takes {count} numbers; {} could be read from `{text}`", v.len())));
            }
            Ok(v)
        };
        // A sscanf pattern after the first `words` words, with at least `count` conversions.
        let scanned = |words: usize, pattern: &str, count: usize, form: &str| -> Result<Vec<f32>, Stop> {
            let text = after_words(t, words);
            let v = scan(text, pattern);
            let values: Vec<f32> = v.iter().filter_map(Scanned::float).collect();
            if values.len() < count {
                return Err(Stop::Fail(format!("line {n}: cannot read `{text}`: the command is `{form}`")));
            }
            Ok(values)
        };
        match w.as_slice() {
            ["clear"] => {
                let c = self.mask_color.then_some(self.clear_color);
                let d = self.mask_depth.then_some(self.clear_depth);
                self.api.clear(c, d).map_err(Stop::Fail)?;
                self.image = None;
            }
            ["clear", "color", ..] => {
                let v = floats(2, 4, "clear color R G B A")?;
                self.clear_color = [f64::from(v[0]), f64::from(v[1]), f64::from(v[2]), f64::from(v[3])];
                self.mask_color = true;
            }
            ["clear", "depth", ..] => {
                self.clear_depth = floats(2, 1, "clear depth D")?[0];
                self.mask_depth = true;
            }
            ["draw", "rect", rest @ ..] => {
                // shader_runner's forms: `draw rect tex X Y W H TX TY TW TH`, `draw rect ortho X
                // Y W H` (window pixels), `draw rect X Y W H` (NDC).
                let (ortho, tex) = (rest.first() == Some(&"ortho"), rest.first() == Some(&"tex"));
                let v = if tex {
                    floats(3, 8, "draw rect tex X Y W H TX TY TW TH")?
                } else if ortho {
                    floats(3, 4, "draw rect ortho X Y W H")?
                } else {
                    floats(2, 4, "draw rect X Y W H")?
                };
                let (mut x, mut y, mut ww, mut hh) = (v[0], v[1], v[2], v[3]);
                if ortho {
                    let (fw, fh) = (self.width as f32, self.height as f32);
                    (x, y, ww, hh) = (-1.0 + 2.0 * x / fw, -1.0 + 2.0 * y / fh, 2.0 * ww / fw, 2.0 * hh / fh);
                }
                let tc = tex.then(|| [v[4], v[5], v[6], v[7]]);
                self.rect(x, y, ww, hh, tc)?;
            }
            ["draw", "arrays", mode, ..] => {
                let topo = topology(mode).ok_or_else(|| Stop::Skip(format!("line {n}: primitive mode {mode}")))?;
                self.draw_arrays(n, topo, after_words(t, 3))?;
            }
            ["enable", "GL_DEPTH_TEST"] => self.depth_test = true,
            ["disable", "GL_DEPTH_TEST"] => self.depth_test = false,
            ["enable", "GL_CULL_FACE"] => self.cull = true,
            ["disable", "GL_CULL_FACE"] => self.cull = false,
            ["ortho", ..] => {
                // shader_runner: `ortho L R B T` is glOrtho(L, R, B, T, -1, 1); a bare `ortho` (or
                // one without four numbers) is glOrtho(0, W, 0, H, -1, 1), window pixels.
                let v = scan(after_words(t, 1), "%f %f %f %f");
                let [l, r, b, tp] = match v.iter().filter_map(Scanned::float).collect::<Vec<f32>>()[..] {
                    [l, r, b, tp, ..] => [l, r, b, tp],
                    _ => [0.0, self.width as f32, 0.0, self.height as f32],
                };
                let m = glam::Mat4::orthographic_rh_gl(l, r, b, tp, -1.0, 1.0);
                self.api.projection(m.to_cols_array()).map_err(|e| Stop::Fail(format!("line {n}: {e}")))?;
            }
            ["frustum", ..] => {
                let v = floats(1, 6, "frustum L R B T N F")?;
                let m = glam::Mat4::frustum_rh_gl(v[0], v[1], v[2], v[3], v[4], v[5]);
                self.api.projection(m.to_cols_array()).map_err(|e| Stop::Fail(format!("line {n}: {e}")))?;
            }
            ["uniform", ..] => self.uniform(n, after_words(t, 1))?,
            ["ubo", "array", "index", k] => {
                self.ubo_array_index = k.parse().map_err(|_| Stop::Fail(format!("line {n}: `ubo array index {k}`: the index is a number")))?;
            }
            ["texture", ..] => self.texture(n, after_words(t, 1))?,
            ["tolerance", ..] => {
                // As piglit's parse_floats: the values given (up to four) replace the first
                // channels' tolerances.
                let (v, _) = parse_floats(after_words(t, 1), 4);
                if v.is_empty() {
                    return Err(Stop::Fail(format!("line {n}: `tolerance` takes 1 to 4 numbers")));
                }
                if let Some(x) = v.iter().find(|x| !x.is_finite()) {
                    return Err(Stop::Fail(format!("line {n}: a tolerance of {x}: tolerances are finite numbers")));
                }
                self.tolerance[..v.len()].copy_from_slice(&v);
            }
            ["probe", "all", fmt @ ("rgba" | "rgb"), ..] => {
                let want = if *fmt == "rgba" { 4 } else { 3 };
                let v = floats(3, want, &format!("probe all {fmt} {}", channels(want)))?;
                let (w, h) = (i64::from(self.width), i64::from(self.height));
                self.probe(n, [0, 0, w, h], &v, true)?;
            }
            ["probe", fmt @ ("rgba" | "rgb"), ..] => {
                let want = if *fmt == "rgba" { 4 } else { 3 };
                let v = floats(2, 2 + want, &format!("probe {fmt} X Y {}", channels(want)))?;
                let (x, y) = (window_coordinate(n, v[0])?, window_coordinate(n, v[1])?);
                self.probe(n, [x, y, 1, 1], &v[2..], false)?;
            }
            ["relative", "probe", fmt @ ("rgba" | "rgb"), ..] => {
                let want = if *fmt == "rgba" { 4 } else { 3 };
                let pattern = if want == 4 { "( %f , %f ) ( %f , %f , %f , %f )" } else { "( %f , %f ) ( %f , %f , %f )" };
                let v = scanned(3, pattern, 2 + want, &format!("relative probe {fmt} (X, Y) ({})", channels(want).replace(' ', ", ")))?;
                // piglit's relative probes: a fraction of the window size, where 1.0 (the far
                // edge) reads the last pixel. A fraction outside 0..=1 is outside the window,
                // never a pass.
                if !(0.0..=1.0).contains(&v[0]) || !(0.0..=1.0).contains(&v[1]) {
                    return Err(Stop::Fail(format!(
                        "line {n}: relative probe ({}, {}) is outside the {}×{} window (fractions are 0..=1)",
                        v[0], v[1], self.width, self.height
                    )));
                }
                let x = ((v[0] * self.width as f32) as i64).min(i64::from(self.width) - 1);
                let y = ((v[1] * self.height as f32) as i64).min(i64::from(self.height) - 1);
                self.probe(n, [x, y, 1, 1], &v[2..2 + want], false)?;
            }
            ["probe", "rect", fmt @ ("rgba" | "rgb"), ..] => {
                let want = if *fmt == "rgba" { 4 } else { 3 };
                // shader_runner reads the rectangle with `%d`: whole pixels.
                let pattern = if want == 4 { "( %d , %d , %d , %d ) ( %f , %f , %f , %f )" } else { "( %d , %d , %d , %d ) ( %f , %f , %f )" };
                let v = scan(after_words(t, 3), pattern);
                if v.len() < 4 + want {
                    let form = format!("probe rect {fmt} (X, Y, W, H) ({})", channels(want).replace(' ', ", "));
                    return Err(Stop::Fail(format!("line {n}: cannot read `{}`: the command is `{form}` (X Y W H whole pixels)", after_words(t, 3))));
                }
                let area = [0, 1, 2, 3].map(|k| v[k].int().unwrap_or(0));
                let expected: Vec<f32> = v[4..4 + want].iter().filter_map(Scanned::float).collect();
                self.probe(n, area, &expected, true)?;
            }
            ["relative", "probe", "rect", fmt @ ("rgba" | "rgb"), ..] => {
                let want = if *fmt == "rgba" { 4 } else { 3 };
                let pattern = if want == 4 { "( %f , %f , %f , %f ) ( %f , %f , %f , %f )" } else { "( %f , %f , %f , %f ) ( %f , %f , %f )" };
                let v = scanned(4, pattern, 4 + want, &format!("relative probe rect {fmt} (X, Y, W, H) ({})", channels(want).replace(' ', ", ")))?;
                let (fw, fh) = (self.width as f32, self.height as f32);
                let r = [v[0] * fw, v[1] * fh, v[2] * fw, v[3] * fh];
                let area = [window_coordinate(n, r[0])?, window_coordinate(n, r[1])?, window_coordinate(n, r[2])?, window_coordinate(n, r[3])?];
                self.probe(n, area, &v[4..4 + want], true)?;
            }
            _ => return Err(skip()),
        }
        Ok(())
    }

    /// `draw arrays MODE FIRST COUNT` (what follows is ignored, as shader_runner's `sscanf`
    /// ignores it): the `[vertex data]` rows FIRST.. as glDrawArrays draws them, `gl_VertexID`
    /// counting from FIRST; without a `[vertex data]` section, COUNT vertices with no attribute
    /// data at all (a vertex shader making its positions from `gl_VertexID`; an attribute it
    /// declares reads GL's current value, (0, 0, 0, 1)).
    fn draw_arrays(&mut self, n: usize, topology: Topology, text: &str) -> Result<(), Stop> {
        let first_count =
            scan::strtoll(text, 10).and_then(|(first, used)| scan::strtoll(text.get(used..).unwrap_or_default(), 10).map(|(count, _)| (first, count)));
        let Some((first, count)) = first_count else {
            return Err(Stop::Fail(format!("line {n}: `draw arrays MODE FIRST COUNT` takes two whole numbers, found `{text}`")));
        };
        let bad_range = |have: String| Stop::Fail(format!("line {n}: `draw arrays` draws {count} vertices from vertex {first}; {have}"));
        if first < 0 || count <= 0 {
            return Err(bad_range("FIRST must be 0 or more and COUNT 1 or more".into()));
        }
        let end = first.checked_add(count);
        let range = |limit: usize| end.and_then(|e| usize::try_from(e).ok()).filter(|e| *e <= limit).and_then(|e| Some((usize::try_from(first).ok()?, e)));
        let (first, end, attributes) = match self.columns.as_ref() {
            Some(cols) => {
                // The [vertex data] rows bound the vertex count (piglit: count > 0, within the rows).
                let rows = cols.rows.len();
                let (first, end) = range(rows).ok_or_else(|| bad_range(format!("the [vertex data] section has {rows} (0..{rows})")))?;
                let drawn = cols.rows.get(..end).unwrap_or_default();
                let mut attributes = Vec::new();
                let mut col = 0usize;
                for (name, k, kind) in &cols.names {
                    let k = *k as usize;
                    // Every row has exactly the header's values (checked when read).
                    let vals = drawn.iter().flat_map(|r| r.get(col..col + k).unwrap_or_default().iter().copied());
                    let values = match kind {
                        'i' => VertexValues::I32(vals.map(|v| v as i32).collect()),
                        'u' => VertexValues::U32(vals.collect()),
                        _ => VertexValues::F32(vals.map(f32::from_bits).collect()),
                    };
                    attributes.push(VertexAttribute { name: name.clone(), components: k as u32, values });
                    col += k;
                }
                (first, end, attributes)
            }
            None => {
                let (first, end) = range(MAX_ATTRIBUTELESS_VERTICES)
                    .ok_or_else(|| bad_range(format!("without [vertex data] glsl-run's runner draws vertices 0..{MAX_ATTRIBUTELESS_VERTICES} at most")))?;
                (first, end, Vec::new())
            }
        };
        // Both ends are within a u32 (bounded by the rows or the limit above).
        let vertices = u32::try_from(end - first).map_err(|_| bad_range("too many vertices".into()))?;
        let indices = (first > 0).then(|| (first as u32..end as u32).collect());
        self.draw(VertexInput { topology, count: vertices, attributes, indices, constant_missing: true })
    }
}

/// `R G B` or `R G B A`, for messages.
fn channels(n: usize) -> &'static str {
    if n == 4 { "R G B A" } else { "R G B" }
}

/// Whether `bytes` more on `unit` keep the bound textures within [`MAX_TEXTURE_BYTES`] (the
/// texture it replaces on its unit is not counted).
fn fits_budget(bound: &[(u32, usize)], unit: u32, bytes: usize) -> bool {
    let others: usize = bound.iter().filter(|(u, _)| *u != unit).map(|(_, b)| *b).sum();
    others.saturating_add(bytes) <= MAX_TEXTURE_BYTES
}

/// A probe's window coordinate (or size), truncated as piglit's `(int)` cast; a coordinate that is
/// not a finite number is refused (Rust's cast would make NaN pixel 0).
fn window_coordinate(line: usize, v: f32) -> Result<i64, Stop> {
    if v.is_finite() { Ok(v as i64) } else { Err(Stop::Fail(format!("line {line}: probe coordinate {v} is not a finite number"))) }
}

fn result(path: &str, outcome: Outcome) -> FileResult {
    FileResult::new(path, outcome)
}

impl FileResult {
    /// A result with this outcome and nothing else (no probes, no picture).
    pub fn new(path: &str, outcome: Outcome) -> FileResult {
        FileResult {
            path: path.to_string(),
            outcome,
            probes_passed: 0,
            probes_failed: 0,
            failures: Vec::new(),
            inactive: Vec::new(),
            diagnostics: None,
            image: None,
            gl_image: None,
            nonfinite: None,
        }
    }
}

/// Compiles a program's two stages (as [`sources`] gives them) and puts them on the device, with
/// GL's initial uniform state.
fn build_program(gpu: &Gpu, name: &str, files: &[SourceFile; 2], check_nonfinite: bool) -> Result<(Program, Uniforms), Box<FileResult>> {
    let options = glsl_run_front::Options { check_nonfinite, ..Default::default() };
    let tr = match glsl_run_front::translate_with(files, &[(Stage::Vertex, 0), (Stage::Fragment, 1)], options) {
        Ok(t) => t,
        Err(f) => {
            let text = render_text(&f.diagnostics, files);
            let first = f.diagnostics.iter().find(|d| d.is_error()).map_or_else(String::new, |d| match d.position(files) {
                Some((fi, l, c)) => format!("{}:{l}:{c}: {}", files.get(fi).map_or("", |f| f.name.as_str()), d.message),
                None => d.message.clone(),
            });
            let mut r = result(name, Outcome::Fail(format!("compile error: {first}")));
            r.diagnostics = Some(text);
            return Err(Box::new(r));
        }
    };
    let program = Program::new(gpu, &tr).map_err(|e| Box::new(result(name, Outcome::Fail(e.to_string()))))?;
    let mut uniforms = Uniforms::new(program.reflection.clone());
    // GL's fixed-function matrices start as the identity.
    let identity4: Vec<f32> = (0..16).map(|i| if i % 5 == 0 { 1.0 } else { 0.0 }).collect();
    let identity3: Vec<f32> = (0..9).map(|i| if i % 4 == 0 { 1.0 } else { 0.0 }).collect();
    // (The fixed-function state's other built-ins hold their initial values already.)
    for u in program.reflection.uniforms.iter().filter(|u| u.builtin && u.default.is_none()) {
        let v = if u.gl_type == "mat3" { identity3.clone() } else { identity4.clone() };
        let _ = uniforms.set(&u.name, &UniformValue::Float(v));
    }
    Ok((program, uniforms))
}

/// Runs one file. Never panics; every problem is an outcome.
pub fn run_file(gpu: &Gpu, path: &Path) -> FileResult {
    let name = path.display().to_string();
    let text = match std::fs::read(path) {
        Ok(b) => String::from_utf8_lossy(&b).into_owned(),
        Err(e) => return result(&name, Outcome::Fail(format!("cannot read the file: {e}"))),
    };
    run_text(gpu, &name, &text)
}

/// The checks every run starts with: sections, requirements, commands, vertex data.
struct Checked {
    t: ShaderTest,
    req: Requirements,
    columns: Option<Columns>,
}

fn check(name: &str, text: &str, shaders: &Shaders, limits: &Limits) -> Result<Checked, Box<FileResult>> {
    let t = parse(text);
    if let Some((s, line)) = t.unsupported.first() {
        return Err(Box::new(result(name, Outcome::Skip(format!("line {line}: unsupported section [{s}]")))));
    }
    let req = requirements(&t.requires, limits).map_err(|stop| {
        Box::new(result(
            name,
            match stop {
                Stop::Fail(why) => Outcome::Fail(why),
                Stop::Skip(why) => Outcome::Skip(why),
            },
        ))
    })?;
    if let Some(l) = t.test.iter().find(|l| !supported(&l.text)) {
        return Err(Box::new(result(name, Outcome::Skip(format!("line {}: unsupported command `{}`", l.number, l.text)))));
    }
    let has_vertex = t.vertex.is_some() || t.vertex_passthrough || shaders.vertex.is_some();
    if t.fragment.is_none() && shaders.fragment.is_none() && has_vertex {
        return Err(Box::new(result(name, Outcome::Skip("a vertex shader without a [fragment shader] needs fixed-function fragment processing".into()))));
    }
    let columns = vertex_data(&t.vertex_data).map_err(|why| Box::new(result(name, Outcome::Fail(why))))?;
    Ok(Checked { t, req, columns })
}

/// The vertex and fragment sources of a file, as compiled (file positions kept), with the
/// replacements in `shaders`; `None` when there is no fragment stage (a file without shaders).
/// The section's text as compiled: the file's text with everything else blanked, and, as
/// piglit's shader_runner does, `#version N` from the `GLSL >= N` requirement when the section
/// has no `#version` (written on the section's header line, so line numbers stay the file's).
fn section_source(text: &str, s: &parse::Section, glsl: Option<u32>) -> String {
    let mut out = parse::isolate(text, s);
    let body = text.get(s.body.clone()).unwrap_or_default();
    if let Some(v) = glsl
        && !body.contains("#version ")
    {
        let directive = format!("#version {v}");
        let line_start = text.split_inclusive('\n').take(s.header_line.saturating_sub(1)).map(str::len).sum::<usize>();
        let header_len = text[line_start..].find('\n').unwrap_or(text.len() - line_start);
        if header_len >= directive.len() && out.is_char_boundary(line_start) && out.is_char_boundary(line_start + directive.len()) {
            out.replace_range(line_start..line_start + directive.len(), &directive);
        }
    }
    out
}

fn sources(name: &str, text: &str, t: &ShaderTest, shaders: &Shaders, glsl: Option<u32>) -> Option<[SourceFile; 2]> {
    let fs = match (&shaders.fragment, &t.fragment) {
        (Some(f), _) => f.clone(),
        (None, Some(s)) => SourceFile::new(name, section_source(text, s, glsl)),
        (None, None) => return None,
    };
    // The stage's own text (the isolated file text is the same text with the rest blanked).
    let fs_body = match (&shaders.fragment, &t.fragment) {
        (None, Some(s)) => text.get(s.body.clone()).unwrap_or_default(),
        _ => fs.text.as_str(),
    };
    let (fv, fcompat) = match (source_version(fs_body), glsl) {
        ((110, false), Some(v)) if !fs_body.contains("#version ") => (v, false),
        (found, _) => found,
    };
    let vs = match (&shaders.vertex, &t.vertex, t.vertex_passthrough) {
        (Some(v), _, _) => v.clone(),
        (None, Some(s), _) => SourceFile::new(name, section_source(text, s, glsl)),
        (None, None, true) => SourceFile::new("[vertex shader passthrough]", passthrough_vs(fv, fcompat)),
        (None, None, false) => SourceFile::new("[fixed-function vertex processing]", fixed_function_vs(fs_body)),
    };
    Some([vs, fs])
}

/// Runs a file's text on glsl-run (`name` is used in messages and diagnostics).
pub fn run_text(gpu: &Gpu, name: &str, text: &str) -> FileResult {
    run_text_with(gpu, name, text, &Shaders::default())
}

/// Runs a file's text on glsl-run with `shaders` in place of its shader sections (see
/// [`Shaders`]): a lab's `.shader_test` on a student's program, without splicing text.
pub fn run_text_with(gpu: &Gpu, name: &str, text: &str, shaders: &Shaders) -> FileResult {
    let c = match check(name, text, shaders, &Limits::of_gpu(gpu)) {
        Ok(c) => c,
        Err(r) => return *r,
    };
    let target = match Target::new(gpu, c.req.size.0, c.req.size.1, 1, c.req.depth) {
        Ok(t) => t,
        Err(e) => return result(name, Outcome::Fail(e.to_string())),
    };
    let program = match sources(name, text, &c.t, shaders, c.req.glsl) {
        None => None,
        Some(files) => match build_program(gpu, name, &files, shaders.check_nonfinite) {
            Ok(p) => Some(p),
            Err(r) => return *r,
        },
    };
    let api = WgpuApi { gpu, program, units: TextureUnits::default(), target };
    execute(Box::new(api), name, c)
}

/// Runs a file's original GLSL on the platform's OpenGL (for `--compare-gl`). `[require]`
/// limits are answered with OpenGL 3.3's minimums (the driver's own are not queried).
pub fn run_text_gl(gl: &mut glsl_run_gl::Gl, name: &str, text: &str) -> FileResult {
    let shaders = Shaders::default();
    // GL 4.0 made doubles and cube-map arrays core, and the OpenGL this compares with is 4.5 (llvmpipe).
    let c = match check(name, text, &shaders, &Limits::gl_3_3_minimums().with_doubles(true).with_cube_arrays(true)) {
        Ok(c) => c,
        Err(r) => return *r,
    };
    let program = match sources(name, text, &c.t, &shaders, c.req.glsl) {
        None => None,
        Some([vs, fs]) => match gl.program(&vs.text, &fs.text) {
            Ok(p) => Some(p),
            Err(e) => return result(name, Outcome::Fail(format!("OpenGL: {e}"))),
        },
    };
    let compat = program.as_ref().is_some_and(|p| p.compat());
    let target = match gl.target(c.req.size.0, c.req.size.1, 1, c.req.depth, compat) {
        Ok(t) => t,
        Err(e) => return result(name, Outcome::Fail(e.to_string())),
    };
    let api = GlApi { gl, program, values: Vec::new(), textures: Vec::new(), target };
    execute(Box::new(api), name, c)
}

fn execute(api: Box<dyn Api + '_>, name: &str, c: Checked) -> FileResult {
    let Checked { t, req, columns } = c;
    let mut r = Runner {
        api,
        width: req.size.0,
        height: req.size.1,
        clear_color: [0.0; 4],
        clear_depth: 1.0,
        mask_color: false,
        mask_depth: false,
        depth_test: false,
        cull: false,
        tolerance: [0.01; 4],
        columns,
        image: None,
        texture_bytes: Vec::new(),
        ignore_missing_uniforms: req.ignore_missing_uniforms,
        ubo_array_index: 0,
        result: result(name, Outcome::Pass),
        path: name.to_string(),
    };
    // GL's framebuffer starts undefined; shader_runner clears it to black first.
    if let Err(e) = r.api.clear(Some([0.0; 4]), req.depth.then_some(1.0)) {
        return result(name, Outcome::Fail(e));
    }
    for l in &t.test {
        match r.command(l) {
            Ok(()) => {}
            Err(Stop::Fail(why)) => {
                r.result.outcome = Outcome::Fail(why);
                break;
            }
            Err(Stop::Skip(why)) => {
                r.result.outcome = Outcome::Skip(why);
                break;
            }
        }
    }
    if r.result.outcome == Outcome::Pass
        && let Some(first) = r.result.failures.first()
    {
        let more = if r.result.probes_failed > 1 { format!(" (and {} more failing probes)", r.result.probes_failed - 1) } else { String::new() };
        r.result.outcome = Outcome::Fail(format!("{first}{more}"));
    }
    let _ = &r.path;
    // The last read-back, moved into the result (read now if no probe has read it).
    if r.framebuffer().is_ok() {
        r.result.image = r.image.take();
    }
    match r.api.nonfinite() {
        Ok(n) => r.result.nonfinite = n,
        Err(e) => r.result.failures.push(format!("non-finite check: {e}")),
    }
    r.result
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::{Cell, RefCell};
    use std::rc::Rc;

    /// What a [`Mock`] was asked to do, in order.
    #[derive(Clone, Debug, PartialEq)]
    enum Call {
        Uniform(String, UniformValue),
        /// Topology, count, attribute names, indices.
        Draw(Topology, u32, Vec<String>, Option<Vec<u32>>),
        Projection([f32; 16]),
    }

    /// An API that draws nothing: every read gives a black framebuffer of the window's size;
    /// uniforms, draws and projections are recorded. A uniform named `inactive` is not active.
    struct Mock {
        width: u32,
        height: u32,
        reads: Rc<Cell<usize>>,
        calls: Rc<RefCell<Vec<Call>>>,
    }

    impl Api for Mock {
        fn clear(&mut self, _: Option<[f64; 4]>, _: Option<f32>) -> Result<(), String> {
            Ok(())
        }
        fn set_uniform(&mut self, name: &str, value: &UniformValue) -> Result<bool, String> {
            self.calls.borrow_mut().push(Call::Uniform(name.to_string(), value.clone()));
            Ok(name != "inactive")
        }
        fn texture(&mut self, _: u32, _: &TextureDesc) -> Result<(), String> {
            Ok(())
        }
        fn draw(&mut self, input: &VertexInput, _: DrawState) -> Result<bool, String> {
            let names = input.attributes.iter().map(|a| a.name.clone()).collect();
            self.calls.borrow_mut().push(Call::Draw(input.topology, input.count, names, input.indices.clone()));
            Ok(true)
        }
        fn projection(&mut self, m: [f32; 16]) -> Result<(), String> {
            self.calls.borrow_mut().push(Call::Projection(m));
            Ok(())
        }
        fn read(&mut self) -> Result<Image, String> {
            self.reads.set(self.reads.get() + 1);
            let n = self.width as usize * self.height as usize * 4;
            // Zeroed pages: black with alpha 0, made without touching the memory.
            Ok(Image { width: self.width, height: self.height, data: vec![0; n] })
        }
    }

    /// Runs a file's text against [`Mock`]; also gives how many times it read the framebuffer.
    fn run_mock(text: &str) -> (FileResult, usize) {
        let (r, reads, _) = run_mock_with(text, &Limits::gl_3_3_minimums());
        (r, reads)
    }

    /// [`run_mock`] with these limits, also giving the calls the file made.
    fn run_mock_with(text: &str, limits: &Limits) -> (FileResult, usize, Vec<Call>) {
        let c = match check("t.shader_test", text, &Shaders::default(), limits) {
            Ok(c) => c,
            Err(r) => return (*r, 0, Vec::new()),
        };
        let reads = Rc::new(Cell::new(0));
        let calls = Rc::new(RefCell::new(Vec::new()));
        let api = Mock { width: c.req.size.0, height: c.req.size.1, reads: reads.clone(), calls: calls.clone() };
        let r = execute(Box::new(api), "t.shader_test", c);
        let calls = calls.borrow().clone();
        (r, reads.get(), calls)
    }

    /// The uniform values a file's text set, in order.
    fn uniforms_set(text: &str) -> (Outcome, Vec<(String, UniformValue)>) {
        let (r, _, calls) = run_mock_with(text, &Limits::gl_3_3_minimums());
        let set = calls
            .into_iter()
            .filter_map(|c| match c {
                Call::Uniform(n, v) => Some((n, v)),
                _ => None,
            })
            .collect();
        (r.outcome, set)
    }

    const VERTICES: &str = "[vertex data]\npiglit_vertex/float/vec2\n-1 -1\n1 -1\n1 1\n";

    #[test]
    fn hostile_lines_fail_or_skip_and_never_panic() {
        // (the file's sections, the result it must give)
        let cases: Vec<(String, &str)> = [
            "[require]\nSIZE 0 0\n",
            "[require]\nSIZE 8193 1\n",
            "[require]\nSIZE 1 8193\n",
            "[require]\nSIZE 99999999999 1\n",
            "[require]\nSIZE -1 5\n",
            "[require]\nSIZE 4294967295 4294967295\n",
            "[require]\nSIZE 64\n",
        ]
        .iter()
        .map(|s| (s.to_string(), "FAIL"))
        .chain(
            [
                "[require]\nGLSL >= 99999999999.0\n",
                "[require]\nGLSL >= 42949672.95\n",
                "[require]\nGL >= 4294967295.9\n",
                "[require]\nGL >= 429496729.9\n",
                "[require]\nGLSL >= .\n",
                "[require]\nGLSL >= 1.\u{3000}50\n",
            ]
            .iter()
            .map(|s| (s.to_string(), "SKIP")),
        )
        .chain(
            [
                "[vertex data]\na/float/4294967295 b/float/4294967295\n1 2\n[test]\ndraw arrays GL_TRIANGLES 0 1\n",
                "[vertex data]\na/float/0\n\n[test]\ndraw arrays GL_TRIANGLES 0 1\n",
                "[vertex data]\na/float/5\n1 2 3 4 5\n",
                "[vertex data]\na/float/99999999999999999999\n1\n",
                "[vertex data]\na\n1\n",
            ]
            .iter()
            .map(|s| (s.to_string(), "FAIL")),
        )
        .collect();
        let test_lines: &[(&str, &str)] = &[
            ("texture rgbw 0 (65536, 65537)", "FAIL"),
            ("texture rgbw 0 (0, 5)", "FAIL"),
            ("texture rgbw 0 (8193, 1)", "FAIL"),
            ("texture rgbw 4294967295 (1, 1)", "FAIL"),
            ("texture rgbw 32 (1, 1)", "FAIL"),
            ("texture rgbw 0 (-1, 1)", "FAIL"),
            ("texture rgbw 0", "FAIL"),
            ("texture rgbw", "FAIL"),
            ("texture checkerboard 0 0 (65536, 65537) (1, 0, 0, 1) (0, 1, 0, 1)", "FAIL"),
            ("texture checkerboard 0 0 (4294967295, 4294967295) (1, 0, 0, 1) (0, 1, 0, 1)", "FAIL"),
            ("texture checkerboard 0 0 (8, 8) (1, 0, 0, 1) (0, 1, 0)", "FAIL"),
            ("texture checkerboard 0", "FAIL"),
            ("texture checkerboard 0 7 (8, 8) (1, 0, 0, 1) (0, 1, 0, 1)", "SKIP"),
            ("texture miptree 0", "SKIP"),
            ("draw arrays GL_TRIANGLES 1 18446744073709551615", "FAIL"),
            ("draw arrays GL_TRIANGLES 18446744073709551615 1", "FAIL"),
            ("draw arrays GL_TRIANGLES 18446744073709551615 18446744073709551615", "FAIL"),
            ("draw arrays GL_TRIANGLES 99999999999999999999999 1", "FAIL"),
            ("draw arrays GL_TRIANGLES 0 0", "FAIL"),
            ("draw arrays GL_TRIANGLES -1 3", "FAIL"),
            ("draw arrays GL_TRIANGLES 1 3", "FAIL"),
            ("draw arrays GL_TRIANGLES 0 4", "FAIL"),
            ("draw arrays GL_QUADS 0 3", "SKIP"),
            ("probe rgba 1000000 1000000 0 0 0 0", "FAIL"),
            ("probe rgba 64 0 0 0 0 0", "FAIL"),
            ("probe rgba 0 64 0 0 0 0", "FAIL"),
            ("probe rgba -1 0 0 0 0 0", "FAIL"),
            ("probe rgba 1e30 1e30 0 0 0 0", "FAIL"),
            ("probe rgba -1e30 -1e30 0 0 0 0", "FAIL"),
            ("probe rgba 1e999 0 0 0 0 0", "FAIL"),
            ("probe rgba nan nan 0 0 0 0", "FAIL"),
            ("probe rgba inf 0 0 0 0 0", "FAIL"),
            ("probe rgba 0 0 nan nan nan nan", "FAIL"),
            ("probe rgb 0 0 inf 0 0", "FAIL"),
            ("probe rgba 0 0 0 0", "FAIL"),
            ("probe rgba", "FAIL"),
            ("probe rect rgba (1e30, 1e30, 1e30, 1e30) (0, 0, 0, 0)", "FAIL"),
            ("probe rect rgba (0, 0, 9223372036854775807, 1) (0, 0, 0, 0)", "FAIL"),
            ("probe rect rgba (9.2e18, 9.2e18, 9.2e18, 9.2e18) (0, 0, 0, 0)", "FAIL"),
            ("probe rect rgba (1, 1, -5, 3) (0, 0, 0, 0)", "FAIL"),
            ("probe rect rgba (0, 0, 0, 0) (0, 0, 0, 0)", "FAIL"),
            ("probe rect rgb (nan, 0, 1, 1) (0, 0, 0)", "FAIL"),
            ("probe rect rgb (0, 0, 65, 1) (0, 0, 0)", "FAIL"),
            ("relative probe rgba (2.0, 0.5) (0, 0, 0, 0)", "FAIL"),
            ("relative probe rgba (1.0000001, 0.5) (0, 0, 0, 0)", "FAIL"),
            ("relative probe rgba (-0.5, 0.5) (0, 0, 0, 0)", "FAIL"),
            ("relative probe rgba (nan, 0.5) (0, 0, 0, 0)", "FAIL"),
            ("relative probe rgb (1e30, 1e30) (0, 0, 0)", "FAIL"),
            ("relative probe rect rgb (0.5, 0.5, 1e30, 1e30) (0, 0, 0)", "FAIL"),
            ("relative probe rect rgb (0.5, 0.5, 0.6, 0.1) (0, 0, 0)", "FAIL"),
            ("relative probe rect rgb (inf, 0, 0.1, 0.1) (0, 0, 0)", "FAIL"),
            ("probe all rgba nan nan nan nan", "FAIL"),
            ("probe all rgba 0 0 0", "FAIL"),
            ("probe all rgba 1 1 1 1", "FAIL"),
            ("tolerance nan", "FAIL"),
            ("tolerance inf 0 0 0", "FAIL"),
            // shader_runner reads the four it needs and ignores the fifth.
            ("tolerance 1 2 3 4 5", "PASS"),
            ("tolerance", "FAIL"),
            ("clear color", "FAIL"),
            ("clear color 1 2 3", "FAIL"),
            ("clear color x 1 2 3", "FAIL"),
            // Wide whitespace: cutting the line at a byte count would land inside a character.
            ("clear     \u{3000}color 0 0 0 0", "PASS"),
            ("clear depth", "SKIP"),
            ("clear depth x", "FAIL"),
            ("uniform", "FAIL"),
            ("uniform float", "FAIL"),
            ("uniform float x", "FAIL"),
            // Read as shader_runner reads them: the values the type takes, what follows ignored
            // (1e999 is strtod's infinity; strtoll saturates, and a C int keeps the low 32 bits:
            // -1), missing ones 0.
            ("uniform float x 1 2", "PASS"),
            ("uniform float x 1e999 zz", "PASS"),
            ("uniform int i 99999999999999999999", "PASS"),
            ("uniform mat4 m 1", "PASS"),
            ("uniform float x ;1", "FAIL"),
            ("uniform vec4 0 1 0 0 1", "SKIP"),
            ("uniform float inactive 1", "FAIL"),
            ("draw arrays GL_TRIANGLES 0 x", "FAIL"),
            ("ortho 0 64 0", "PASS"),
            ("frustum 1 2 3", "FAIL"),
            ("draw rect patch -1 -1 2 2", "SKIP"),
            ("draw arrays instanced GL_TRIANGLES 0 3 2", "SKIP"),
            ("texture rgbw 1D 0", "SKIP"),
            ("texture rgbw 0 (8, 8) GL_RGBA16F", "SKIP"),
            ("texture rgbw 0 (8, 8) GL_RGBA8", "PASS"),
            // Doubles (GLSL 4.00) are read at full precision, as `parse_doubles` does.
            ("uniform dvec2 d 1 2", "PASS"),
            ("uniform double d 0x3ff0000000000000", "PASS"),
            ("uniform bool b 1", "SKIP"),
            ("draw rect", "FAIL"),
            ("draw rect ortho", "FAIL"),
            ("draw rect tex 1 2", "FAIL"),
            ("draw rect \u{3000} -", "FAIL"),
            ("draw arrays", "SKIP"),
            ("\u{3000}probe\u{3000}rgba\u{3000}0\u{3000}0", "FAIL"),
            ("probe\u{85}rgba\u{85}\u{85}\u{85}\u{85}\u{85}", "FAIL"),
            ("relative\u{2003}probe\u{2003}rect\u{2003}rgb\u{2003}(", "FAIL"),
            ("enable GL_BLEND", "SKIP"),
            ("ééé", "SKIP"),
        ];
        let cases = cases.into_iter().chain(test_lines.iter().map(|(l, want)| (format!("[require]\nSIZE 64 64\n{VERTICES}[test]\n{l}\n"), *want)));
        let mut problems = Vec::new();
        for (text, want) in cases {
            match std::panic::catch_unwind(|| run_mock(&text).0) {
                Err(_) => problems.push(format!("panicked on:\n{text}")),
                Ok(r) if r.outcome.word() != want => problems.push(format!("{} ({}) instead of {want} on:\n{text}", r.outcome.word(), r.outcome.reason())),
                Ok(r) if want != "PASS" && !r.outcome.reason().contains("line ") => {
                    problems.push(format!("{} without a line number ({}) on:\n{text}", r.outcome.word(), r.outcome.reason()))
                }
                Ok(_) => {}
            }
        }
        assert!(problems.is_empty(), "{}", problems.join("\n\n"));
    }

    #[test]
    fn limits_are_named_in_the_messages() {
        let (r, _) = run_mock("[require]\nSIZE 8193 8193\n");
        assert_eq!(r.outcome.word(), "FAIL");
        assert!(r.outcome.reason().contains("line 2") && r.outcome.reason().contains("8192 is the largest window"), "{}", r.outcome.reason());
        let (r, _) = run_mock("[test]\ntexture rgbw 0 (65536, 65537)\n");
        assert!(r.outcome.reason().starts_with("line 2:") && r.outcome.reason().contains("1..=8192"), "{}", r.outcome.reason());
        let (r, _) = run_mock("[test]\nprobe rgba 1000000 1000000 0 0 0 0\n");
        assert!(r.outcome.reason().contains("line 2") && r.outcome.reason().contains("outside the 250×250 window"), "{}", r.outcome.reason());
        let (r, _) = run_mock(&format!("{VERTICES}[test]\ndraw arrays GL_TRIANGLES 1 18446744073709551615\n"));
        assert!(r.outcome.reason().starts_with("line 7:") && r.outcome.reason().contains("has 3"), "{}", r.outcome.reason());
    }

    #[test]
    fn the_largest_sizes_are_accepted() {
        assert_eq!(rgba_bytes(MAX_SIZE, MAX_SIZE), Some(4 * 8192 * 8192));
        assert_eq!(rgba_bytes(1, 1), Some(4));
        assert_eq!(rgba_bytes(0, 1), None);
        assert_eq!(rgba_bytes(MAX_SIZE + 1, 1), None);
        let (r, _) = run_mock("[test]\ntexture rgbw 0 (8192, 1)\ntexture checkerboard 1 0 (1, 8192) (1, 0, 0, 1) (0, 1, 0, 1)\n");
        assert_eq!(r.outcome, Outcome::Pass);
        // Four of the largest textures fit the budget; a fifth on another unit does not, the
        // same size replacing one on its unit does.
        let big = rgba_bytes(MAX_SIZE, MAX_SIZE).unwrap_or(0);
        let four: Vec<(u32, usize)> = (0..4).map(|u| (u, big)).collect();
        assert!(fits_budget(&four[..3], 3, big));
        assert!(fits_budget(&four, 3, big));
        assert!(!fits_budget(&four, 4, big));
        assert!(!fits_budget(&four, 4, 1));
        assert!(fits_budget(&[], 0, usize::MAX >> 40));
        assert!(!fits_budget(&four, 0, usize::MAX));
    }

    #[test]
    fn probes_at_the_window_edges() {
        // A black framebuffer (alpha 0): the last pixel is inside, one past it is not; a relative
        // 1.0 reads the last pixel, as piglit's relative probes do.
        let (r, _) = run_mock(
            "[require]\nSIZE 64 32\n[test]\nprobe rgba 63 31 0 0 0 0\nrelative probe rgba (1.0, 1.0) (0, 0, 0, 0)\nrelative probe rgb (0.0, 0.0) (0, 0, 0)\nprobe rect rgba (0, 0, 64, 32) (0, 0, 0, 0)\nrelative probe rect rgba (0.0, 0.0, 1.0, 1.0) (0, 0, 0, 0)\n",
        );
        assert_eq!((r.outcome.clone(), r.probes_passed), (Outcome::Pass, 5), "{:?}", r.outcome);
        let (r, _) = run_mock("[require]\nSIZE 64 32\n[test]\nprobe rgba 64 31 0 0 0 0\n");
        assert!(r.outcome.reason().contains("outside the 64×32 window"), "{:?}", r.outcome);
        let (r, _) = run_mock("[require]\nSIZE 64 32\n[test]\nprobe rgba 0 32 0 0 0 0\n");
        assert!(r.outcome.reason().contains("outside the 64×32 window"), "{:?}", r.outcome);
        // A failing probe still names the pixel and both colours.
        let (r, _) = run_mock("[require]\nSIZE 64 32\n[test]\nprobe rect rgb (2, 3, 4, 4) (1, 0, 0)\n");
        assert_eq!(r.outcome.reason(), "line 4: probe at (2, 3): expected (1.000, 0.000, 0.000), observed (0.000, 0.000, 0.000)");
    }

    #[test]
    fn the_framebuffer_is_read_once_per_draw_and_not_copied_per_probe() {
        // 300 probes of an 8192×8192 window: copying the 256 MiB framebuffer for each took
        // most of a minute; probing the one read-back in place takes no time.
        let mut text = String::from("[require]\nSIZE 8192 8192\n[test]\nclear color 0 0 0 0\nclear\n");
        for i in 0..300 {
            text.push_str(&format!("probe rgba {} {} 0 0 0 0\n", i * 27, 8191 - i * 27));
        }
        let start = std::time::Instant::now();
        let (r, reads) = run_mock(&text);
        let took = start.elapsed();
        assert_eq!((r.outcome, r.probes_passed, reads), (Outcome::Pass, 300, 1));
        assert!(took < std::time::Duration::from_secs(10), "300 probes took {took:?}");
        assert_eq!(r.image.map(|i| (i.width, i.height)), Some((8192, 8192)));
        // A draw or a clear between probes reads the framebuffer again, once.
        let (_, reads) = run_mock(&format!(
            "{VERTICES}[test]\nprobe rgba 0 0 0 0 0 0\nprobe rgba 1 1 0 0 0 0\ndraw arrays GL_TRIANGLES 0 3\nprobe rgba 0 0 0 0 0 0\nprobe rgba 1 1 0 0 0 0\nclear\nprobe all rgba 0 0 0 0\n"
        ));
        assert_eq!(reads, 3);
    }

    #[test]
    fn numbers_are_read_as_shader_runner_reads_them() {
        let file = |test: &str| format!("[require]\nSIZE 64 64\n[test]\n{test}\n");
        // Punctuation after a number, a comma that ends the values, fewer values than the type
        // has (0 here), C's integer forms, a wider type than a block member.
        let (outcome, set) = uniforms_set(&file(
            "uniform float i 1.0;\nuniform vec4 arg0 0.5 -1.5 1.5, 0.0\nuniform vec4 v1 0.1 0.9 0.9\nuniform ivec2 n 0x10 -3 7\nuniform uint u -1\nuniform vec2 s[0].x 0.1\nuniform float f 0x3f800000",
        ));
        assert_eq!(outcome, Outcome::Pass);
        let want: Vec<(String, UniformValue)> = vec![
            ("i".into(), UniformValue::Float(vec![1.0])),
            ("arg0".into(), UniformValue::Float(vec![0.5, -1.5, 1.5, 0.0])),
            ("v1".into(), UniformValue::Float(vec![0.1, 0.9, 0.9, 0.0])),
            ("n".into(), UniformValue::Int(vec![16, -3])),
            ("u".into(), UniformValue::Uint(vec![u32::MAX])),
            ("s[0].x".into(), UniformValue::Float(vec![0.1, 0.0])),
            ("f".into(), UniformValue::Float(vec![1.0])),
        ];
        assert_eq!(set, want);
        // Probes and clears read the components they need (the black mock window passes these).
        let (r, _) = run_mock(&file(
            "clear color 0 0 0 1 junk\nclear\nprobe all rgb 0.0 0.0 0.0 1.0\nprobe rgb 1 1 0 0 0 0.5\nprobe rgba 1 1 0 0 0 0 9\nrelative probe rgb (0.5, 0.5) (0, 0, 0, 1)\nrelative probe rgba (0.5, 0.5) (0, 0, 0, 0) (1, 1)\nprobe all rgba 0 0 0 0;\nprobe rect rgb (0, 0, 8, 8) (0, 0, 0) extra\nrelative probe rect rgb (0.0, 0.0, 0.5, 0.5) (0, 0, 0, 0.5)\ntolerance 0.5 0.5 0.5 0.5 0.5",
        ));
        assert_eq!((r.outcome.clone(), r.probes_passed), (Outcome::Pass, 8), "{:?}", r.outcome);
        // Fewer numbers than a probe needs fails the file, naming the form.
        for (line, want) in [
            ("probe all rgb 0.0 1.0", "`probe all rgb R G B` takes 3 numbers; 2 could be read from `0.0 1.0`"),
            ("probe rgba 1 1 0, 0, 0, 1", "`probe rgba X Y R G B A` takes 6 numbers; 3 could be read"),
            ("relative probe rgb (0.5, 0.5) (0, 0)", "the command is `relative probe rgb (X, Y) (R, G, B)`"),
            ("probe rect rgba (0.5, 0, 1, 1) (0, 0, 0, 0)", "X Y W H whole pixels"),
        ] {
            let (r, _) = run_mock(&file(line));
            assert!(r.outcome.word() == "FAIL" && r.outcome.reason().contains(want), "{line}: {:?}", r.outcome);
        }
    }

    #[test]
    fn comments_are_left_out_anywhere_but_shaders() {
        let text = "[require]\nGLSL >= 1.10 /* trailing */\n/* over\n * lines # not a second comment\n */ SIZE 64 64 # size\n[test]\n/* block */ clear color 0 0 0 1 # done\nclear\nprobe all rgba 0 0 0 0 /* x */\n";
        let (r, _) = run_mock(text);
        assert_eq!((r.outcome, r.probes_passed), (Outcome::Pass, 1));
    }

    #[test]
    fn draw_arrays_without_vertex_data_draws_no_attributes() {
        let limits = Limits::gl_3_3_minimums();
        let (r, _, calls) = run_mock_with("[test]\ndraw arrays GL_TRIANGLE_FAN 0 4\ndraw arrays GL_POINTS 2 3 junk\n", &limits);
        assert_eq!(r.outcome, Outcome::Pass);
        // gl_VertexID counts from FIRST: vertices 2, 3, 4 as indices.
        assert_eq!(calls, [Call::Draw(Topology::TriangleFan, 4, vec![], None), Call::Draw(Topology::Points, 3, vec![], Some(vec![2, 3, 4]))]);
        // With vertex data too: the rows up to the last one drawn, drawn from FIRST.
        let (r, _, calls) = run_mock_with(&format!("{VERTICES}[test]\ndraw arrays GL_POINTS 1 2\n"), &limits);
        assert_eq!(r.outcome, Outcome::Pass);
        assert_eq!(calls, [Call::Draw(Topology::Points, 2, vec!["piglit_vertex".into()], Some(vec![1, 2]))]);
        let (r, _) = run_mock("[test]\ndraw arrays GL_POINTS 0 99999999\n");
        assert!(r.outcome.reason().starts_with("line 2:") && r.outcome.reason().contains("0..1048576"), "{:?}", r.outcome);
    }

    #[test]
    fn ortho_and_frustum_load_the_projection() {
        let (r, _, calls) = run_mock_with("[require]\nSIZE 64 32\n[test]\northo\northo -2 2 -1 1\nfrustum -1 1 -1 1 1 10\n", &Limits::gl_3_3_minimums());
        assert_eq!(r.outcome, Outcome::Pass);
        let m: Vec<glam::Mat4> = calls
            .iter()
            .filter_map(|c| match c {
                Call::Projection(m) => Some(glam::Mat4::from_cols_array(m)),
                _ => None,
            })
            .collect();
        assert_eq!(m.len(), 3);
        // A bare `ortho` takes window pixels: the top-right corner is NDC (1, 1).
        assert_eq!(m[0] * glam::Vec4::new(64.0, 32.0, 0.0, 1.0), glam::Vec4::new(1.0, 1.0, 0.0, 1.0));
        assert_eq!(m[1] * glam::Vec4::new(2.0, -1.0, 0.0, 1.0), glam::Vec4::new(1.0, -1.0, 0.0, 1.0));
        assert_eq!(m[2], glam::Mat4::frustum_rh_gl(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0));
    }

    #[test]
    fn requirement_limits_are_answered_and_named() {
        let limits = Limits::gl_3_3_minimums().with("GL_MAX_VARYING_COMPONENTS", 128, "the test's device");
        let run = |text: &str| run_mock_with(text, &limits).0.outcome;
        let req = |line: &str| run(&format!("[require]\n{line}\n"));
        for line in [
            "GL_MAX_VARYING_COMPONENTS >= 128",
            "GL_MAX_FRAGMENT_UNIFORM_COMPONENTS >= 1024",
            "GL_MAX_VERTEX_UNIFORM_COMPONENTS > 512 # a comment",
            "INT GL_MAX_DRAW_BUFFERS >= 4",
            "GL_MAX_VARYING_COMPONENTS != 60",
            "rlimit 1024",
            "SPIRV NO",
            "/* a comment */ GL >= 3.0",
        ] {
            assert_eq!(req(line), Outcome::Pass, "{line}");
        }
        assert_eq!(
            req("GL_MAX_VARYING_COMPONENTS >= 129"),
            Outcome::Skip("line 2: requires GL_MAX_VARYING_COMPONENTS >= 129; glsl-run has 128 (the test's device)".into())
        );
        assert_eq!(
            req("GL_MAX_FRAGMENT_UNIFORM_COMPONENTS >= 4097"),
            Outcome::Skip("line 2: requires GL_MAX_FRAGMENT_UNIFORM_COMPONENTS >= 4097; glsl-run has 1024 (OpenGL 3.3's minimum)".into())
        );
        for (line, why) in [
            ("GL_MAX_GEOMETRY_OUTPUT_VERTICES >= 4", "does not know the limit GL_MAX_GEOMETRY_OUTPUT_VERTICES"),
            ("GL_MAX_VARYING_COMPONENTS >= lots", "not a number"),
            ("SPIRV ONLY", "SPIR-V"),
            ("SSO ENABLED", "separate shader objects"),
        ] {
            assert!(matches!(req(line), Outcome::Skip(ref r) if r.starts_with("line 2:") && r.contains(why)), "{line}: {:?}", req(line));
        }
        // `ignore_missing_uniforms`: a uniform the program lacks is passed over, as shader_runner does.
        assert_eq!(run("[require]\nignore_missing_uniforms\n[test]\nuniform float inactive 1\n"), Outcome::Pass);
        assert_eq!(run("[test]\nuniform float inactive 1\n").word(), "FAIL");
    }
}
