//! piglit's `.shader_test` files, run on glsl-run: the subset described in
//! `shared/notes/shader-test-format.md`, with piglit's meanings (window coordinates from the
//! bottom-left, its probe tolerances, `draw rect` as a triangle strip in NDC, GL's initial state).
//!
//! A file passes when every probe passes; anything outside the subset makes it skip with the
//! reason named, never pass silently; a shader that does not compile fails with the diagnostic
//! at the file's own line numbers (shader sections are compiled from the file with everything
//! else blanked out, so positions are the file's).

mod parse;

pub use parse::{ShaderTest, parse};

use glsl_run_front::{SourceFile, Stage, render_text, translate};
use glsl_run_gpu::{DrawState, Gpu, Program, Target, TextureDesc, TextureDim, TextureUnits, Topology, UniformValue, Uniforms, VertexAttribute, VertexInput, VertexValues, Wrap};
use glsl_run_image::Image;
use parse::{Line, float, int, numbers};
use std::path::Path;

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
}

/// GLSL versions glsl-run runs, as `[require]` compares them, and the GL version it stands for.
const MAX_GLSL: u32 = 410;
const MAX_GL: u32 = 41;

/// Extensions whose behaviour glsl-run provides.
const EXTENSIONS: [&str; 5] =
    ["GL_ARB_explicit_attrib_location", "GL_ARB_separate_shader_objects", "GL_ARB_uniform_buffer_object", "GL_ARB_shader_bit_encoding", "GL_ARB_fragment_coord_conventions"];

fn compare(op: &str, have: u32, want: u32) -> Option<bool> {
    Some(match op {
        ">=" => have >= want,
        ">" => have > want,
        "<=" => have <= want,
        "<" => have < want,
        "=" | "==" => have == want,
        _ => return None,
    })
}

/// `1.30` → 130, `3.3` → 33.
fn version_number(s: &str, digits: usize) -> Option<u32> {
    let (a, b) = s.split_once('.')?;
    let b: String = b.chars().take(digits).collect();
    let b = format!("{b:0<digits$}");
    Some(a.parse::<u32>().ok()? * 10u32.pow(digits as u32) + b.parse::<u32>().ok()?)
}

struct Requirements {
    size: (u32, u32),
    depth: bool,
}

fn requirements(lines: &[Line]) -> Result<Requirements, String> {
    let mut r = Requirements { size: (250, 250), depth: false };
    for l in lines {
        let w: Vec<&str> = l.text.split_whitespace().collect();
        match w.as_slice() {
            ["SIZE", a, b] => {
                let (Ok(x), Ok(y)) = (a.parse::<u32>(), b.parse::<u32>()) else { return Err(format!("line {}: bad SIZE", l.number)) };
                r.size = (x.max(1), y.max(1));
            }
            ["depthbuffer"] => r.depth = true,
            ["GLSL", "ES", ..] | ["GL", "ES", ..] => return Err(format!("line {}: requires OpenGL ES (`{}`)", l.number, l.text)),
            ["GLSL", op, v] => {
                let v = version_number(v, 2).ok_or_else(|| format!("line {}: bad version in `{}`", l.number, l.text))?;
                if compare(op, MAX_GLSL, v) != Some(true) {
                    return Err(format!("line {}: requires `{}` (glsl-run runs GLSL 1.10-4.10)", l.number, l.text));
                }
            }
            ["GL", op, v] | ["GL", "CORE" | "COMPAT", op, v] => {
                let v = version_number(v, 1).ok_or_else(|| format!("line {}: bad version in `{}`", l.number, l.text))?;
                if compare(op, MAX_GL, v) != Some(true) {
                    return Err(format!("line {}: requires `{}` (glsl-run provides OpenGL 4.1 semantics)", l.number, l.text));
                }
            }
            [ext] if ext.starts_with("GL_") || ext.starts_with("!GL_") => {
                if let Some(neg) = ext.strip_prefix('!') {
                    if EXTENSIONS.contains(&neg) {
                        return Err(format!("line {}: requires that {neg} be absent", l.number));
                    }
                } else if !EXTENSIONS.contains(ext) {
                    return Err(format!("line {}: requires extension {ext}", l.number));
                }
            }
            _ => return Err(format!("line {}: unsupported requirement `{}`", l.number, l.text)),
        }
    }
    Ok(r)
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
    let mut s = String::from("#version 110\nvoid main() {\n    gl_Position = gl_Vertex;\n");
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
    rows: Vec<Vec<String>>,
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
            Ok(k) => k,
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
    let want: u32 = names.iter().map(|c| c.1).sum();
    let mut rows = Vec::new();
    for l in &lines[1..] {
        let v: Vec<String> = l.text.split_whitespace().map(str::to_string).collect();
        if v.len() as u32 != want {
            return Err(format!("line {}: a vertex has {} values; the header needs {want}", l.number, v.len()));
        }
        rows.push(v);
    }
    Ok(Some(Columns { names, rows }))
}

/// Values a `uniform` command of this type takes.
fn components_of(ty: &str) -> usize {
    let base = ty.strip_prefix(['i', 'u']).filter(|r| r.starts_with("vec")).unwrap_or(ty);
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
/// unsupported command skips instead of failing on the way to it).
fn supported(t: &str) -> bool {
    let w: Vec<&str> = t.split_whitespace().collect();
    match w.as_slice() {
        ["clear"] | ["clear", "color", ..] | ["clear", "depth", _] => true,
        ["draw", "rect", ..] => true,
        ["draw", "arrays", mode, _, _] => topology(mode).is_some(),
        ["enable" | "disable", "GL_DEPTH_TEST" | "GL_CULL_FACE"] => true,
        ["uniform", ..] | ["tolerance", ..] => true,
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
            Err(e) => Err(e.to_string()),
        }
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
    image: Option<Image>,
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

    fn probe(&mut self, line: usize, x: i64, y: i64, w: i64, h: i64, expected: &[f32], bytes: bool) -> Result<(), Stop> {
        let tol = self.tolerance;
        let img = self.framebuffer()?.clone();
        let (fw, fh) = (i64::from(img.width), i64::from(img.height));
        if x < 0 || y < 0 || w < 1 || h < 1 || x + w > fw || y + h > fh {
            return Err(Stop::Fail(format!("line {line}: probe ({x}, {y}, {w}, {h}) is outside the {fw}×{fh} window")));
        }
        let n = expected.len();
        for py in y..y + h {
            for px in x..x + w {
                let p = img.gl_pixel(px as u32, py as u32);
                let bad = (0..n).any(|c| {
                    if bytes {
                        // piglit's probe_rect_ubyte: expected truncated to a byte, and a
                        // difference of ceil(tolerance × 255) or more fails.
                        let want = (expected[c] * 255.0) as i32;
                        (i32::from(p[c]) - want).abs() >= (tol[c] * 255.0).ceil() as i32
                    } else {
                        (f32::from(p[c]) / 255.0 - expected[c]).abs() > tol[c]
                    }
                });
                if bad {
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

    fn uniform(&mut self, line: usize, rest: &str) -> Result<(), Stop> {
        let mut w = rest.split_whitespace();
        let (Some(ty), Some(name)) = (w.next(), w.next()) else { return Err(Stop::Fail(format!("line {line}: `uniform TYPE NAME VALUES`"))) };
        let vals: Vec<&str> = w.collect();
        let bad = |v: &str| Stop::Fail(format!("line {line}: `{v}` is not a number"));
        let value = match ty {
            "float" | "vec2" | "vec3" | "vec4" | "mat2" | "mat3" | "mat4" | "mat2x2" | "mat2x3" | "mat2x4" | "mat3x2" | "mat3x3" | "mat3x4" | "mat4x2" | "mat4x3" | "mat4x4" => {
                UniformValue::Float(vals.iter().map(|v| float(v).ok_or_else(|| bad(v))).collect::<Result<_, _>>()?)
            }
            "int" | "ivec2" | "ivec3" | "ivec4" => UniformValue::Int(vals.iter().map(|v| int(v).map(|i| i as i32).ok_or_else(|| bad(v))).collect::<Result<_, _>>()?),
            "uint" | "uvec2" | "uvec3" | "uvec4" => UniformValue::Uint(vals.iter().map(|v| int(v).map(|i| i as u32).ok_or_else(|| bad(v))).collect::<Result<_, _>>()?),
            t if t.starts_with('d') => return Err(Stop::Skip(format!("line {line}: double-precision uniform ({t}): WebGPU has no f64"))),
            t => return Err(Stop::Skip(format!("line {line}: unsupported uniform type `{t}`"))),
        };
        let want = components_of(ty);
        if value.len() != want {
            return Err(Stop::Fail(format!("line {line}: a {ty} takes {want} values, {} given", value.len())));
        }
        match self.api.set_uniform(name, &value) {
            Ok(true) => Ok(()),
            // piglit fails a `uniform` command whose location is -1 (unknown or inactive).
            Ok(false) => {
                self.result.inactive.push(name.to_string());
                Err(Stop::Fail(format!("line {line}: cannot get the location of uniform `{name}`: the program has no active uniform of that name")))
            }
            Err(e) => Err(Stop::Fail(format!("line {line}: {e}"))),
        }
    }

    fn texture(&mut self, line: usize, rest: &str) -> Result<(), Stop> {
        let w = numbers(rest);
        let bad = || Stop::Fail(format!("line {line}: cannot read `texture {rest}`"));
        let (kind, args) = w.split_first().ok_or_else(bad)?;
        let u = |s: &str| s.parse::<u32>().map_err(|_| bad());
        let (unit, width, height, data) = match *kind {
            "rgbw" => {
                let (unit, width, height) = (u(args.first().ok_or_else(bad)?)?, u(args.get(1).ok_or_else(bad)?)?, u(args.get(2).ok_or_else(bad)?)?);
                let mut d = Vec::with_capacity((width * height * 4) as usize);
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
                (unit, width, height, d)
            }
            "checkerboard" => {
                if args.len() < 12 {
                    return Err(bad());
                }
                let (unit, level, width, height) = (u(args[0])?, u(args[1])?, u(args[2])?, u(args[3])?);
                if level != 0 {
                    return Err(Stop::Skip(format!("line {line}: checkerboard at mip level {level}")));
                }
                let c = |k: usize| -> Result<[u8; 4], Stop> {
                    let mut o = [0u8; 4];
                    for (i, v) in o.iter_mut().enumerate() {
                        *v = (float(args[k + i]).ok_or_else(bad)?.clamp(0.0, 1.0) * 255.0).round() as u8;
                    }
                    Ok(o)
                };
                let (a, b) = (c(4)?, c(8)?);
                // piglit_checkerboard_texture with squares of (w/2, h/2) texels: the first
                // colour where (x / sw) ^ (y / sh) is even.
                let (sw, sh) = ((width / 2).max(1), (height / 2).max(1));
                let mut d = Vec::with_capacity((width * height * 4) as usize);
                for y in 0..height {
                    for x in 0..width {
                        let first = ((x / sw) ^ (y / sh)) & 1 == 0;
                        d.extend_from_slice(if first { &a } else { &b });
                    }
                }
                (unit, width, height, d)
            }
            other => return Err(Stop::Skip(format!("line {line}: unsupported texture kind `{other}`"))),
        };
        let desc = TextureDesc { width, height, layers: 1, dim: TextureDim::D2, data, filter: glsl_run_gpu::Filter::Nearest, wrap: Wrap::ClampToEdge, mipmaps: false };
        self.api.texture(unit, &desc).map_err(|e| Stop::Fail(format!("line {line}: {e}")))?;
        Ok(())
    }

    fn command(&mut self, l: &Line) -> Result<(), Stop> {
        let t = l.text.as_str();
        let n = l.number;
        let skip = || Stop::Skip(format!("line {n}: unsupported command `{t}`"));
        let w: Vec<&str> = t.split_whitespace().collect();
        let nums = |from: &str| -> Result<Vec<f32>, Stop> {
            numbers(from).iter().map(|v| float(v).ok_or_else(|| Stop::Fail(format!("line {n}: `{v}` is not a number")))).collect()
        };
        match w.as_slice() {
            ["clear"] => {
                let c = self.mask_color.then_some(self.clear_color);
                let d = self.mask_depth.then_some(self.clear_depth);
                self.api.clear(c, d).map_err(Stop::Fail)?;
                self.image = None;
            }
            ["clear", "color", ..] => {
                let v = nums(&t["clear color".len()..])?;
                let [r, g, b, a] = v[..] else { return Err(Stop::Fail(format!("line {n}: `clear color R G B A`"))) };
                self.clear_color = [f64::from(r), f64::from(g), f64::from(b), f64::from(a)];
                self.mask_color = true;
            }
            ["clear", "depth", d] => {
                self.clear_depth = float(d).ok_or_else(|| Stop::Fail(format!("line {n}: bad depth")))?;
                self.mask_depth = true;
            }
            ["draw", "rect", rest @ ..] => {
                let (ortho, tex) = (rest.first() == Some(&"ortho"), rest.contains(&"tex"));
                let at = rest.iter().position(|x| x.parse::<f32>().is_ok() || x.starts_with('-')).unwrap_or(rest.len());
                let v = nums(&rest[at..].join(" "))?;
                let want = if tex { 8 } else { 4 };
                if v.len() != want {
                    return Err(Stop::Fail(format!("line {n}: `draw rect` takes {want} numbers")));
                }
                let (mut x, mut y, mut ww, mut hh) = (v[0], v[1], v[2], v[3]);
                if ortho {
                    let (fw, fh) = (self.width as f32, self.height as f32);
                    (x, y, ww, hh) = (-1.0 + 2.0 * x / fw, -1.0 + 2.0 * y / fh, 2.0 * ww / fw, 2.0 * hh / fh);
                }
                let tc = tex.then(|| [v[4], v[5], v[6], v[7]]);
                self.rect(x, y, ww, hh, tc)?;
            }
            ["draw", "arrays", mode, first, count] => {
                let topo = topology(mode).ok_or_else(|| Stop::Skip(format!("line {n}: primitive mode {mode}")))?;
                let (Ok(first), Ok(count)) = (first.parse::<usize>(), count.parse::<usize>()) else { return Err(Stop::Fail(format!("line {n}: bad draw arrays"))) };
                let cols = self.columns.as_ref().ok_or_else(|| Stop::Fail(format!("line {n}: `draw arrays` without a [vertex data] section")))?;
                if first + count > cols.rows.len() {
                    return Err(Stop::Fail(format!("line {n}: draws vertices {first}..{} of {}", first + count, cols.rows.len())));
                }
                let mut attributes = Vec::new();
                let mut col = 0usize;
                for (name, k, kind) in &cols.names {
                    let k = *k as usize;
                    let vals: Vec<&String> = cols.rows[first..first + count].iter().flat_map(|r| &r[col..col + k]).collect();
                    let values = match kind {
                        'i' => VertexValues::I32(vals.iter().map(|v| int(v).unwrap_or(0) as i32).collect()),
                        'u' => VertexValues::U32(vals.iter().map(|v| int(v).unwrap_or(0) as u32).collect()),
                        _ => VertexValues::F32(vals.iter().map(|v| float(v).unwrap_or(0.0)).collect()),
                    };
                    attributes.push(VertexAttribute { name: name.clone(), components: k as u32, values });
                    col += k;
                }
                self.draw(VertexInput { topology: topo, count: count as u32, attributes, indices: None, constant_missing: true })?;
            }
            ["enable", "GL_DEPTH_TEST"] => self.depth_test = true,
            ["disable", "GL_DEPTH_TEST"] => self.depth_test = false,
            ["enable", "GL_CULL_FACE"] => self.cull = true,
            ["disable", "GL_CULL_FACE"] => self.cull = false,
            ["uniform", ..] => self.uniform(n, &t["uniform".len()..])?,
            ["texture", ..] => self.texture(n, &t["texture".len()..])?,
            ["tolerance", ..] => {
                let v = nums(&t["tolerance".len()..])?;
                // As piglit's parse_floats: the values given replace the first channels' tolerances.
                if v.is_empty() || v.len() > 4 {
                    return Err(Stop::Fail(format!("line {n}: `tolerance` takes 1 to 4 numbers")));
                }
                self.tolerance[..v.len()].copy_from_slice(&v);
            }
            ["probe", "all", fmt @ ("rgba" | "rgb"), ..] => {
                let v = nums(&t[t.find(fmt).unwrap_or(0) + fmt.len()..])?;
                let want = if *fmt == "rgba" { 4 } else { 3 };
                if v.len() != want {
                    return Err(Stop::Fail(format!("line {n}: `probe all {fmt}` takes {want} numbers")));
                }
                let (w, h) = (i64::from(self.width), i64::from(self.height));
                self.probe(n, 0, 0, w, h, &v, true)?;
            }
            ["probe", fmt @ ("rgba" | "rgb"), ..] | ["relative", "probe", fmt @ ("rgba" | "rgb"), ..] => {
                let relative = w[0] == "relative";
                let v = nums(&t[t.find(fmt).unwrap_or(0) + fmt.len()..])?;
                let want = if *fmt == "rgba" { 4 } else { 3 };
                if v.len() != 2 + want {
                    return Err(Stop::Fail(format!("line {n}: `probe {fmt}` takes x y and {want} numbers")));
                }
                let (x, y) = if relative {
                    ((v[0] * self.width as f32) as i64, (v[1] * self.height as f32) as i64)
                } else {
                    (v[0] as i64, v[1] as i64)
                };
                let x = x.min(i64::from(self.width) - 1);
                let y = y.min(i64::from(self.height) - 1);
                self.probe(n, x, y, 1, 1, &v[2..], false)?;
            }
            ["probe", "rect", fmt @ ("rgba" | "rgb"), ..] | ["relative", "probe", "rect", fmt @ ("rgba" | "rgb"), ..] => {
                let relative = w[0] == "relative";
                let v = nums(&t[t.find(fmt).unwrap_or(0) + fmt.len()..])?;
                let want = if *fmt == "rgba" { 4 } else { 3 };
                if v.len() != 4 + want {
                    return Err(Stop::Fail(format!("line {n}: `probe rect {fmt}` takes (x, y, w, h) and {want} numbers")));
                }
                let (fw, fh) = (self.width as f32, self.height as f32);
                let r = if relative { [v[0] * fw, v[1] * fh, v[2] * fw, v[3] * fh] } else { [v[0], v[1], v[2], v[3]] };
                self.probe(n, r[0] as i64, r[1] as i64, r[2] as i64, r[3] as i64, &v[4..], true)?;
            }
            _ => return Err(skip()),
        }
        Ok(())
    }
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
        }
    }
}

/// Compiles a file's shaders (a generated vertex stage when it has none) and puts them on the
/// device, with GL's initial uniform state.
fn build_program(gpu: &Gpu, name: &str, text: &str, t: &ShaderTest, fs_section: &parse::Section) -> Result<(Program, Uniforms), Box<FileResult>> {
    let files = sources(name, text, t, fs_section);
    let tr = match translate(&files, &[(Stage::Vertex, 0), (Stage::Fragment, 1)]) {
        Ok(t) => t,
        Err(f) => {
            let text = render_text(&f.diagnostics, &files);
            let first = f.diagnostics.iter().find(|d| d.is_error()).map_or_else(String::new, |d| match d.position(&files) {
                Some((fi, l, c)) => format!("{}:{l}:{c}: {}", files[fi].name, d.message),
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
    for u in program.reflection.uniforms.iter().filter(|u| u.builtin) {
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

fn check(name: &str, text: &str) -> Result<Checked, Box<FileResult>> {
    let t = parse(text);
    if let Some((s, line)) = t.unsupported.first() {
        return Err(Box::new(result(name, Outcome::Skip(format!("line {line}: unsupported section [{s}]")))));
    }
    let req = requirements(&t.requires).map_err(|why| Box::new(result(name, Outcome::Skip(why))))?;
    if let Some(l) = t.test.iter().find(|l| !supported(&l.text)) {
        return Err(Box::new(result(name, Outcome::Skip(format!("line {}: unsupported command `{}`", l.number, l.text)))));
    }
    if t.fragment.is_none() && (t.vertex.is_some() || t.vertex_passthrough) {
        return Err(Box::new(result(name, Outcome::Skip("a vertex shader without a [fragment shader] needs fixed-function fragment processing".into()))));
    }
    let columns = vertex_data(&t.vertex_data).map_err(|why| Box::new(result(name, Outcome::Fail(why))))?;
    Ok(Checked { t, req, columns })
}

/// The vertex and fragment sources of a file, as compiled (file positions kept).
fn sources(name: &str, text: &str, t: &ShaderTest, fs_section: &parse::Section) -> [SourceFile; 2] {
    let fs_text = parse::isolate(text, fs_section);
    let (fv, fcompat) = source_version(&text[fs_section.body.clone()]);
    let (vs_name, vs_text) = match (&t.vertex, t.vertex_passthrough) {
        (Some(s), _) => (name.to_string(), parse::isolate(text, s)),
        (None, true) => ("[vertex shader passthrough]".to_string(), passthrough_vs(fv, fcompat)),
        (None, false) => ("[fixed-function vertex processing]".to_string(), fixed_function_vs(&text[fs_section.body.clone()])),
    };
    [SourceFile::new(vs_name, vs_text), SourceFile::new(name, fs_text)]
}

/// Runs a file's text on glsl-run (`name` is used in messages and diagnostics).
pub fn run_text(gpu: &Gpu, name: &str, text: &str) -> FileResult {
    let c = match check(name, text) {
        Ok(c) => c,
        Err(r) => return *r,
    };
    let target = match Target::new(gpu, c.req.size.0, c.req.size.1, 1, c.req.depth) {
        Ok(t) => t,
        Err(e) => return result(name, Outcome::Fail(e.to_string())),
    };
    let program = match &c.t.fragment {
        None => None,
        Some(fs) => match build_program(gpu, name, text, &c.t, fs) {
            Ok(p) => Some(p),
            Err(r) => return *r,
        },
    };
    let api = WgpuApi { gpu, program, units: TextureUnits::default(), target };
    execute(Box::new(api), name, c)
}

/// Runs a file's original GLSL on the platform's OpenGL (for `--compare-gl`).
pub fn run_text_gl(gl: &mut glsl_run_gl::Gl, name: &str, text: &str) -> FileResult {
    let c = match check(name, text) {
        Ok(c) => c,
        Err(r) => return *r,
    };
    let program = match &c.t.fragment {
        None => None,
        Some(fs) => {
            let [vs, fs] = sources(name, text, &c.t, fs);
            match gl.program(&vs.text, &fs.text) {
                Ok(p) => Some(p),
                Err(e) => return result(name, Outcome::Fail(format!("OpenGL: {e}"))),
            }
        }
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
        result: result(name, Outcome::Pass),
        path: name.to_string(),
    };
    // GL's framebuffer starts undefined; shader_runner clears it to black first.
    if let Err(e) = r.api.clear(Some([0.0; 4]), req.depth.then_some(1.0)) {
        return result(name, Outcome::Fail(e));
    }
    let commands = t.test.clone();
    for l in &commands {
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
    if r.result.outcome == Outcome::Pass && r.result.probes_failed > 0 {
        let more = if r.result.probes_failed > 1 { format!(" (and {} more failing probes)", r.result.probes_failed - 1) } else { String::new() };
        r.result.outcome = Outcome::Fail(format!("{}{more}", r.result.failures[0]));
    }
    let _ = &r.path;
    r.result.image = r.framebuffer().ok().cloned();
    r.result
}
