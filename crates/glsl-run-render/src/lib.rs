//! A translated program drawn on a scene: mesh and attributes from `glsl-run-scene`, uniform
//! values by name, the scene's textures per unit, GL's render state, all put on the device with
//! `glsl-run-gpu`. Used by `glsl-run render`, the render snapshot tests and the benchmarks, so
//! all three draw the same way.

use glsl_run_gpu::{
    Cull, DrawState, Filter, Gpu, GpuError, Program, Target, TextureDesc, TextureDim, TextureUnits, Topology, UniformValue, Uniforms, Uploaded, VertexInput,
    Wrap,
};
use glsl_run_image::Image;
use glsl_run_scene::{FillReport, Scene, SceneError, Value};
use std::sync::Arc;
use std::time::{Duration, Instant};

#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error(transparent)]
    Scene(#[from] SceneError),
    #[error(transparent)]
    Gpu(#[from] GpuError),
    #[error("{0}")]
    Other(String),
}

pub fn to_gpu_value(v: &Value) -> UniformValue {
    match v {
        Value::Float(f) => UniformValue::Float(f.clone()),
        Value::Int(i) => UniformValue::Int(i.clone()),
        Value::Bool(b) => UniformValue::Bool(b.clone()),
    }
}

/// The scene's textures, on the device, by unit. A PNG's bottom row becomes texture row 0
/// (t = 0), as course code that flips on load gets it.
pub fn scene_textures(gpu: &Gpu, scene: &Scene) -> Result<TextureUnits, RenderError> {
    let mut units = TextureUnits::default();
    for (unit, desc) in texture_descs(scene, &scene.textures)? {
        units.bind(unit, gpu.create_texture(&desc)?);
    }
    Ok(units)
}

/// Textures of a scene (paths relative to it) as data, by unit.
pub fn texture_descs(scene: &Scene, specs: &[glsl_run_scene::TextureSpec]) -> Result<Vec<(u32, TextureDesc)>, RenderError> {
    let mut out = Vec::new();
    for (i, t) in specs.iter().enumerate() {
        let filter = if t.linear { Filter::Linear } else { Filter::Nearest };
        if let Some(data) = cube_faces(scene, i, t)? {
            // Cube maps are sampled across their faces' edges; wrapping does not apply.
            let (size, data) = data;
            let desc = TextureDesc { width: size, height: size, layers: 6, dim: TextureDim::Cube, data, filter, wrap: Wrap::ClampToEdge, mipmaps: t.mipmaps };
            out.push((t.unit, desc));
            continue;
        }
        let (w, h, data) = match t.kind.as_str() {
            "png" => {
                let rel = t.path.clone().unwrap_or_default();
                let img = Image::read_png(&scene.resolve(&rel))
                    .map_err(|e| SceneError::Invalid { path: scene.name(), message: format!("`texture[{i}].path`: {e}") })?;
                let mut rows = Vec::with_capacity(img.data.len());
                for y in (0..img.height).rev() {
                    let s = (y * img.width * 4) as usize;
                    rows.extend_from_slice(&img.data[s..s + (img.width * 4) as usize]);
                }
                (img.width, img.height, rows)
            }
            _ => {
                let [w, h] = t.size.unwrap_or([64, 64]);
                let n = t.squares.unwrap_or(8).max(1);
                let [a, b] = t.colors.unwrap_or([[1.0, 1.0, 1.0, 1.0], [0.1, 0.1, 0.1, 1.0]]);
                let to8 = |c: [f32; 4]| c.map(|x| (x.clamp(0.0, 1.0) * 255.0).round() as u8);
                let (a, b) = (to8(a), to8(b));
                let mut d = Vec::with_capacity((w * h * 4) as usize);
                for y in 0..h {
                    for x in 0..w {
                        let odd = ((x * n / w.max(1)) + (y * n / h.max(1))) % 2 == 1;
                        d.extend_from_slice(if odd { &b } else { &a });
                    }
                }
                (w, h, d)
            }
        };
        let desc = TextureDesc { width: w, height: h, layers: 1, dim: TextureDim::D2, data, filter, wrap: Wrap::Repeat, mipmaps: t.mipmaps };
        out.push((t.unit, desc));
    }
    Ok(out)
}

/// A `cube` texture's six PNG faces or a generated `sky`: the face size and the faces' texels one
/// after another (+X, -X, +Y, -Y, +Z, -Z), each top row first; `None` for a 2D texture.
fn cube_faces(scene: &Scene, i: usize, t: &glsl_run_scene::TextureSpec) -> Result<Option<(u32, Vec<u8>)>, RenderError> {
    let invalid = |message: String| SceneError::Invalid { path: scene.name(), message };
    match t.kind.as_str() {
        "cube" => {
            let mut size = None;
            let mut data = Vec::new();
            for (f, rel) in t.paths.iter().flatten().enumerate() {
                let img = Image::read_png(&scene.resolve(rel)).map_err(|e| invalid(format!("`texture[{i}].paths[{f}]`: {e}")))?;
                if img.width != img.height || size.is_some_and(|s| s != img.width) {
                    return Err(RenderError::Scene(invalid(format!(
                        "`texture[{i}].paths[{f}]` = \"{}\" is {}×{}: a cube map's six faces are squares of one size{}",
                        rel.display(),
                        img.width,
                        img.height,
                        size.map_or_else(String::new, |s| format!(" ({s}×{s} here)"))
                    ))));
                }
                size = Some(img.width);
                data.extend_from_slice(&img.data);
            }
            Ok(size.map(|s| (s, data)))
        }
        "sky" => {
            let n = t.size.map_or(64, |s| s[0]).max(1);
            let [zenith, horizon] = t.colors.unwrap_or([[0.25, 0.45, 0.85, 1.0], [0.85, 0.9, 0.95, 1.0]]);
            Ok(Some((n, sky(n, zenith, horizon))))
        }
        _ => Ok(None),
    }
}

/// A sky on the six faces of an `n`×`n` cube map: `zenith` overhead, `horizon` around, a brown
/// ground below, tinted red toward +x and blue toward +z. Face directions follow GL's cube-map
/// table (the same in WebGPU): texel (s, t) of face +X looks along (1, -(2t-1), -(2s-1)).
pub fn sky(n: u32, zenith: [f32; 4], horizon: [f32; 4]) -> Vec<u8> {
    let ground = [0.35, 0.3, 0.25, 1.0];
    let mix = |a: [f32; 4], b: [f32; 4], k: f32| -> [f32; 4] { std::array::from_fn(|c| a[c] + (b[c] - a[c]) * k) };
    let mut out = Vec::with_capacity((n * n * 24) as usize);
    for face in 0..6 {
        for row in 0..n {
            for col in 0..n {
                let (sc, tc) = ((2 * col + 1) as f32 / n as f32 - 1.0, (2 * row + 1) as f32 / n as f32 - 1.0);
                let d = match face {
                    0 => [1.0, -tc, -sc],
                    1 => [-1.0, -tc, sc],
                    2 => [sc, 1.0, tc],
                    3 => [sc, -1.0, -tc],
                    4 => [sc, -tc, 1.0],
                    _ => [-sc, -tc, -1.0],
                };
                let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
                let [x, y, z] = d.map(|v| v / len);
                let mut c = if y >= 0.0 { mix(horizon, zenith, y.sqrt()) } else { mix(horizon, ground, (-y).sqrt()) };
                c[0] += 0.1 * x;
                c[2] += 0.1 * z;
                out.extend(c.map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8));
            }
        }
    }
    out
}

/// Everything a scene draw needs on the device.
pub struct Prepared {
    /// Shared between the scenes a program is drawn on: its pipelines are compiled once.
    pub program: Arc<Program>,
    pub mesh: Uploaded,
    pub uniforms: Uniforms,
    pub units: TextureUnits,
    pub state: DrawState,
    pub report: FillReport,
    /// The inputs, kept to replay the draw on another API (`render_gl`).
    pub input: VertexInput,
    pub textures: Vec<(u32, TextureDesc)>,
    /// Textures given by default (the scene has none on a unit the program reads), in words.
    pub texture_notes: Vec<String>,
    pub triangles: usize,
    pub width: u32,
    pub height: u32,
    pub samples: u32,
    pub clear: [f64; 4],
}

pub fn prepare(gpu: &Gpu, t: &glsl_run_front::Translation, scene: &Scene) -> Result<Prepared, RenderError> {
    prepare_program(gpu, Arc::new(Program::new(gpu, t)?), scene)
}

/// As [`prepare`], for a program already on the device.
pub fn prepare_program(gpu: &Gpu, program: Arc<Program>, scene: &Scene) -> Result<Prepared, RenderError> {
    let [width, height] = scene.window.size;
    let mesh = glsl_run_scene::mesh_of(scene)?;
    let attrs = glsl_run_scene::attributes(&program.reflection, &mesh, scene)?;
    let input = VertexInput {
        topology: Topology::Triangles,
        count: mesh.indices.len() as u32,
        attributes: attrs,
        indices: Some(mesh.indices.clone()),
        constant_missing: false,
    };
    let uploaded = gpu.upload(&program, &input)?;
    let (specs, texture_notes) = scene.textures_for(&program.reflection);
    let textures = texture_descs(scene, &specs)?;
    let report = glsl_run_scene::fill(&program.reflection, scene, width, height)?;
    let mut uniforms = Uniforms::new(program.reflection.clone());
    for f in &report.filled {
        uniforms
            .set(&f.name, &to_gpu_value(&f.value))
            .map_err(|e| SceneError::Invalid { path: scene.name(), message: format!("{e} (value from {})", f.source) })?;
    }
    let mut units = TextureUnits::default();
    for (unit, desc) in &textures {
        units.bind(*unit, gpu.create_texture(desc)?);
    }
    let cull = match scene.window.cull.as_deref() {
        Some("back") => Cull::Back,
        Some("front") => Cull::Front,
        _ => Cull::None,
    };
    let state = DrawState { depth_test: scene.window.depth_test, cull };
    let c = scene.window.clear;
    Ok(Prepared {
        program,
        mesh: uploaded,
        uniforms,
        units,
        state,
        report,
        input,
        textures,
        texture_notes,
        triangles: mesh.triangles(),
        width,
        height,
        samples: scene.window.samples.unwrap_or(1),
        clear: c.map(f64::from),
    })
}

impl Prepared {
    /// A framebuffer for this scene (with a depth buffer).
    pub fn target(&self, gpu: &Gpu) -> Result<Target, RenderError> {
        Ok(Target::new(gpu, self.width, self.height, self.samples, true)?)
    }

    /// Clears and draws one frame into `target`.
    pub fn frame(&mut self, gpu: &Gpu, target: &mut Target) -> Result<(), RenderError> {
        gpu.clear(target, Some(self.clear), Some(1.0));
        gpu.draw(target, &self.program, &self.mesh, &mut self.uniforms, &self.units, self.state)?;
        Ok(())
    }
}

#[cfg(not(target_arch = "wasm32"))]
/// The uniform values of a prepared draw, by GL name, for OpenGL; a compatibility program's
/// matrix built-ins come from the fixed-function matrix stacks, which these also fill.
pub fn gl_values(p: &Prepared) -> Vec<(String, UniformValue)> {
    let mut values: Vec<(String, UniformValue)> = p.report.filled.iter().map(|f| (f.name.clone(), to_gpu_value(&f.value))).collect();
    for (name, m) in [("gl_ModelViewMatrix", p.report.modelview), ("gl_ProjectionMatrix", p.report.projection)] {
        if !values.iter().any(|(n, _)| n == name) {
            values.push((name.to_string(), UniformValue::Float(m.to_vec())));
        }
    }
    values
}

#[cfg(not(target_arch = "wasm32"))]
/// The same draw on the platform's OpenGL, from the original GLSL sources.
pub fn render_gl(gl: &mut glsl_run_gl::Gl, vs: &str, fs: &str, p: &Prepared) -> Result<Image, RenderError> {
    let mut images = render_gl_outputs(gl, vs, fs, p, &[0])?;
    images.pop().ok_or_else(|| RenderError::Other("OpenGL read no picture".into()))
}

#[cfg(not(target_arch = "wasm32"))]
/// [`render_gl`] reading the draw buffers of the fragment output `locations` (one picture each, in
/// that order): the framebuffer has a draw buffer for every location the program writes.
pub fn render_gl_outputs(gl: &mut glsl_run_gl::Gl, vs: &str, fs: &str, p: &Prepared, locations: &[u32]) -> Result<Vec<Image>, RenderError> {
    let e = |e: glsl_run_gl::GlError| RenderError::Other(e.to_string());
    let prog = gl.program(vs, fs).map_err(e)?;
    let written = p.program.reflection.fragment_outputs.iter().map(|o| o.location + 1).max().unwrap_or(1);
    let outputs = locations.iter().map(|l| l + 1).max().unwrap_or(1).max(written);
    let target = gl.target_with_outputs(p.width, p.height, p.samples, true, prog.compat(), outputs).map_err(e)?;
    let mut textures = Vec::new();
    let draw = |gl: &mut glsl_run_gl::Gl, textures: &mut Vec<(u32, glsl_run_gl::GlTexture)>| -> Result<Vec<Image>, RenderError> {
        for (unit, d) in &p.textures {
            textures.push((*unit, gl.texture(d, prog.compat()).map_err(e)?));
        }
        let units: Vec<(u32, &glsl_run_gl::GlTexture)> = textures.iter().map(|(u, t)| (*u, t)).collect();
        let values = gl_values(p);
        gl.clear(&target, Some(p.clear), Some(1.0)).map_err(e)?;
        gl.draw(&target, &prog, &p.input, &values, &units, p.state).map_err(e)?;
        locations.iter().map(|&l| gl.read_output(&target, l).map_err(e)).collect()
    };
    let img = draw(gl, &mut textures);
    gl.delete_target(target);
    for (_, t) in textures {
        gl.delete_texture(t);
    }
    img
}

/// Timings of one scene render, step by step.
#[derive(Clone, Debug, Default)]
pub struct Steps(pub Vec<(&'static str, Duration)>);

/// Renders a translated program on a scene to an upright image.
pub fn render(gpu: &Gpu, t: &glsl_run_front::Translation, scene: &Scene, steps: &mut Steps) -> Result<(Image, Prepared), RenderError> {
    let s = Instant::now();
    let program = Arc::new(Program::new(gpu, t)?);
    let shaders = s.elapsed();
    let r = render_program(gpu, program, scene, steps)?;
    // Making the program is part of the pipeline step.
    if let Some(step) = steps.0.iter_mut().rev().find(|(n, _)| *n == "pipeline and upload") {
        step.1 += shaders;
    }
    Ok(r)
}

/// [`render`] reading the fragment output `locations` (one picture each, in that order; 0 is
/// the colour buffer). Outputs other than 0 are read from a single-sampled target only.
pub fn render_outputs(
    gpu: &Gpu,
    t: &glsl_run_front::Translation,
    scene: &Scene,
    locations: &[u32],
    steps: &mut Steps,
) -> Result<(Vec<Image>, Prepared), RenderError> {
    let s = Instant::now();
    let program = Arc::new(Program::new(gpu, t)?);
    let shaders = s.elapsed();
    let r = render_program_outputs(gpu, program, scene, locations, steps)?;
    if let Some(step) = steps.0.iter_mut().rev().find(|(n, _)| *n == "pipeline and upload") {
        step.1 += shaders;
    }
    Ok(r)
}

/// [`render`] of a program already on the device (drawing one program on several scenes
/// compiles its pipelines once).
pub fn render_program(gpu: &Gpu, program: Arc<Program>, scene: &Scene, steps: &mut Steps) -> Result<(Image, Prepared), RenderError> {
    let (mut images, p) = render_program_outputs(gpu, program, scene, &[0], steps)?;
    let img = images.pop().ok_or_else(|| RenderError::Other("the render read no picture".into()))?;
    Ok((img, p))
}

/// [`render_outputs`] of a program already on the device.
pub fn render_program_outputs(
    gpu: &Gpu,
    program: Arc<Program>,
    scene: &Scene,
    locations: &[u32],
    steps: &mut Steps,
) -> Result<(Vec<Image>, Prepared), RenderError> {
    let s = Instant::now();
    let mut p = prepare_program(gpu, program, scene)?;
    let mut target = p.target(gpu)?;
    gpu.wait();
    steps.0.push(("pipeline and upload", s.elapsed()));
    let s = Instant::now();
    p.frame(gpu, &mut target)?;
    gpu.wait();
    steps.0.push(("draw", s.elapsed()));
    let s = Instant::now();
    let images = locations.iter().map(|&l| target.read_output(gpu, l)).collect::<Result<Vec<_>, _>>()?;
    steps.0.push(("readback", s.elapsed()));
    Ok((images, p))
}

/// Where a draw produced NaN or infinite colours (see [`check_nonfinite`]).
#[derive(Clone, Debug)]
pub struct NonFinite {
    /// Pixels whose fragment wrote a NaN, and an infinity (a pixel may count in both).
    pub nan: usize,
    pub inf: usize,
    /// The smallest rectangle holding them, in image coordinates (top-left origin): x0, y0, x1, y1.
    pub bounds: Option<(u32, u32, u32, u32)>,
    /// Red where a NaN was written, yellow where an infinity was, magenta where both; elsewhere
    /// the picture, dimmed.
    pub mask: Image,
    /// The sites that recorded something (`glsl_run_front::SiteTrace`), the most pixels (then
    /// vertices) first.
    pub sites: Vec<SiteFinding>,
    /// The checked program's own picture (colour output 0, single-sampled): the same bits as the
    /// program's without the check, on the same backend.
    pub picture: Option<Image>,
}

impl NonFinite {
    /// Whether the check should fail: a NaN or an infinity was written, or a site's fault
    /// started where its value can reach an output (masked here, or computed finite by this
    /// driver, but a driver that propagates NaN writes it).
    pub fn failed(&self) -> bool {
        self.nan + self.inf > 0 || self.sites.iter().any(|s| s.started() && s.site.reaches_output)
    }
}

/// What one site recorded in a draw.
#[derive(Clone, Debug)]
pub struct SiteFinding {
    pub site: glsl_run_front::TracedSite,
    /// Pixels (fragment sites) or vertices (vertex sites) where the site's own condition held:
    /// where a fault starts. The same on every driver: decided from the site's arguments.
    pub pixels: usize,
    pub vertices: usize,
    /// The first such pixel in reading order (image coordinates, top-left origin), or vertex.
    pub first_pixel: Option<(u32, u32)>,
    pub first_vertex: Option<u32>,
    /// Of those pixels, the ones where a colour output was a NaN or an infinity.
    pub reached: usize,
    /// Pixels (or vertices) where a NaN or an infinity entered the site while no site's own
    /// condition held there: it came from an input (a uniform, attribute or texture value) or
    /// an operation no site checks (`*`, `+` overflowing).
    pub entered_from_outside: usize,
    /// A fragment site's pixels: red where it started, orange where a NaN entered it from
    /// outside; elsewhere the picture, dimmed.
    pub mask: Option<Image>,
}

impl SiteFinding {
    /// Whether a fault started at this site.
    pub fn started(&self) -> bool {
        self.pixels + self.vertices > 0
    }

    /// Where it started, for a report: `812 pixels, first at (40, 12)` (image coordinates, from
    /// the top left) or `4 vertices, first vertex 0`.
    pub fn place(&self) -> String {
        match (self.first_pixel, self.first_vertex) {
            (Some((x, y)), _) => format!("{} pixels, first at ({x}, {y})", self.pixels),
            (_, Some(v)) => format!("{} vertices, first vertex {v}", self.vertices),
            _ => String::new(),
        }
    }
}

/// The picture dimmed to a quarter (the background of the masks), or black.
fn dimmed(picture: Option<&Image>, w: u32, h: u32) -> Image {
    match picture {
        Some(pic) if pic.width == w && pic.height == h => {
            let mut m = pic.clone();
            for px in m.data.chunks_exact_mut(4) {
                for c in &mut px[..3] {
                    *c /= 4;
                }
                px[3] = 255;
            }
            m
        }
        _ => Image::new(w, h, [0, 0, 0, 255]),
    }
}

/// The sites' findings from their records; `output_bad` tells, per image pixel (top-left
/// origin, row-major), whether a colour output was a NaN or an infinity.
fn site_findings(trace: &glsl_run_front::SiteTrace, records: &glsl_run_gpu::SiteRecords, output_bad: &[bool], picture: Option<&Image>) -> Vec<SiteFinding> {
    let (w, h) = (records.width, records.height);
    let ids: Vec<u32> = trace.sites.iter().map(|s| s.id).collect();
    // Where any site's own condition held (a NaN entering a site there came from that one).
    let started_anywhere = |gl_x: u32, gl_y: u32| ids.iter().any(|&id| records.at_pixel(id, true, gl_x, gl_y));
    let started_at_vertex = |v: u32| ids.iter().any(|&id| records.at_vertex(id, true, v));
    let mut out: Vec<SiteFinding> = Vec::new();
    for site in &trace.sites {
        let mut f =
            SiteFinding { site: site.clone(), pixels: 0, vertices: 0, first_pixel: None, first_vertex: None, reached: 0, entered_from_outside: 0, mask: None };
        match site.stage {
            glsl_run_front::Stage::Fragment => {
                let mut mask: Option<Image> = None;
                // Reading order: image rows from the top, which are GL's rows from the bottom.
                for y in 0..h {
                    let gl_y = h - 1 - y;
                    for x in 0..w {
                        let origin = records.at_pixel(site.id, true, x, gl_y);
                        let entered = !origin && records.at_pixel(site.id, false, x, gl_y) && !started_anywhere(x, gl_y);
                        if !(origin || entered) {
                            continue;
                        }
                        let m = mask.get_or_insert_with(|| dimmed(picture, w, h));
                        if origin {
                            f.pixels += 1;
                            f.first_pixel.get_or_insert((x, y));
                            f.reached += usize::from(output_bad.get((y * w + x) as usize).copied().unwrap_or(false));
                            m.set_pixel(x, y, [255, 0, 0, 255]);
                        } else {
                            f.entered_from_outside += 1;
                            m.set_pixel(x, y, [255, 140, 0, 255]);
                        }
                    }
                }
                f.mask = mask;
            }
            glsl_run_front::Stage::Vertex => {
                for v in 0..records.vertices {
                    if records.at_vertex(site.id, true, v) {
                        f.vertices += 1;
                        f.first_vertex.get_or_insert(v);
                    } else if records.at_vertex(site.id, false, v) && !started_at_vertex(v) {
                        f.entered_from_outside += 1;
                    }
                }
                // A vertex site reaches the pixels through the varyings: every bad output counts.
                if f.vertices > 0 {
                    f.reached = output_bad.iter().filter(|b| **b).count();
                }
            }
        }
        if f.started() || f.entered_from_outside > 0 {
            out.push(f);
        }
    }
    out.sort_by(|a, b| {
        (b.pixels + b.vertices).cmp(&(a.pixels + a.vertices)).then(b.entered_from_outside.cmp(&a.entered_from_outside)).then(a.site.id.cmp(&b.site.id))
    });
    out
}

/// Draws the program again with every float colour output checked before it is written
/// (`translate_with(.., Options { check_nonfinite: true, ..Default::default() })`, single-sampled), and reads where
/// the outputs were NaN or infinite. `picture` (the normal render) is dimmed under the mask.
/// `Ok(None)`: the program has no float colour output to check.
pub fn check_nonfinite(gpu: &Gpu, checked: &glsl_run_front::Translation, scene: &Scene, picture: Option<&Image>) -> Result<Option<NonFinite>, RenderError> {
    if checked.reflection.nonfinite_output.is_none() {
        return Ok(None);
    }
    check_nonfinite_program(gpu, Arc::new(Program::new(gpu, checked)?), scene, picture)
}

/// [`check_nonfinite`] with the checked program already on the device.
pub fn check_nonfinite_program(gpu: &Gpu, checked: Arc<Program>, scene: &Scene, picture: Option<&Image>) -> Result<Option<NonFinite>, RenderError> {
    let Some(loc) = checked.reflection.nonfinite_output else { return Ok(None) };
    let mut scene = scene.clone();
    scene.window.samples = Some(1);
    let trace = checked.reflection.site_trace.clone();
    let mut p = prepare_program(gpu, checked, &scene)?;
    let mut target = p.target(gpu)?;
    p.frame(gpu, &mut target)?;
    gpu.wait();
    let flags = target.read_output(gpu, loc)?;
    let records = target.read_sites(gpu)?;
    let own = target.read(gpu)?;
    let sites = trace.as_ref().zip(records.as_ref());
    let mut found = nonfinite_findings(&flags, sites, picture);
    found.picture = Some(own);
    Ok(Some(found))
}

/// The non-finite check's findings from what a checked program's draws recorded: `flags`, its
/// extra output (`Reflection::nonfinite_output`: red where a colour output was a NaN, green where
/// an infinity), and the sites' records. `picture` (the normal render) is dimmed under the masks.
pub fn nonfinite_findings(flags: &Image, sites: Option<(&glsl_run_front::SiteTrace, &glsl_run_gpu::SiteRecords)>, picture: Option<&Image>) -> NonFinite {
    let (w, h) = (flags.width, flags.height);
    let mut mask = dimmed(picture, w, h);
    let mut output_bad = vec![false; (w * h) as usize];
    let (mut nan, mut inf) = (0, 0);
    let mut bounds: Option<(u32, u32, u32, u32)> = None;
    for y in 0..h {
        for x in 0..w {
            let i = ((y * w + x) * 4) as usize;
            let (n, f) = (flags.data[i] > 127, flags.data[i + 1] > 127);
            if !(n || f) {
                continue;
            }
            nan += usize::from(n);
            inf += usize::from(f);
            output_bad[(y * w + x) as usize] = true;
            bounds = Some(match bounds {
                None => (x, y, x, y),
                Some((x0, y0, x1, y1)) => (x0.min(x), y0.min(y), x1.max(x), y1.max(y)),
            });
            let c = match (n, f) {
                (true, true) => [255, 0, 255, 255],
                (true, false) => [255, 0, 0, 255],
                _ => [255, 255, 0, 255],
            };
            mask.data[i..i + 4].copy_from_slice(&c);
        }
    }
    let sites = match sites {
        Some((trace, records)) => site_findings(trace, records, &output_bad, picture),
        None => Vec::new(),
    };
    NonFinite { nan, inf, bounds, mask, sites, picture: None }
}

/// The reference renders pinned in `snapshots/render/`: each lecture program on its scene
/// (`scenes/lecture-scenes.toml`, else the built-in scene) at 256×256. `cargo xtask
/// bless-render` writes them; the render snapshot test compares with them.
pub mod reference {
    use super::{RenderError, Steps, render};
    use glsl_run_front::{SourceFile, Stage, translate};
    use glsl_run_gpu::Gpu;
    use glsl_run_image::Image;
    use glsl_run_scene::Scene;
    use std::path::Path;

    pub const SIZE: u32 = 256;

    /// The lecture programs (stems in `shaders-glsl/lecture/`), sorted.
    pub fn programs(root: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(root.join("shaders-glsl/lecture"))
            .into_iter()
            .flatten()
            .flatten()
            .filter_map(|e| e.file_name().to_string_lossy().strip_suffix(".frag").map(str::to_string))
            .collect();
        v.sort();
        v
    }

    /// The scene file `scenes/lecture-scenes.toml` maps a lecture program to, if any.
    fn mapped(root: &Path, program: &str) -> Result<Option<std::path::PathBuf>, RenderError> {
        let map_path = root.join("scenes/lecture-scenes.toml");
        let map: toml_map::Table = match std::fs::read_to_string(&map_path) {
            Ok(t) => toml_map::parse(&t).map_err(|e| RenderError::Other(format!("{}: {e}", map_path.display())))?,
            Err(_) => Default::default(),
        };
        Ok(map.get(program).map(|file| root.join("scenes").join(file)))
    }

    pub fn scene_for(root: &Path, program: &str) -> Result<Scene, RenderError> {
        let mut scene = match mapped(root, program)? {
            Some(file) => Scene::load(&file)?,
            None => Scene::default_scene(),
        };
        scene.window.size = [SIZE, SIZE];
        Ok(scene)
    }

    /// The scene a lecture program is drawn on when no scene is given: for a shader file in a
    /// repository's `shaders-glsl/lecture/`, the scene `scenes/lecture-scenes.toml` there maps
    /// its stem to (`fog-exp.vert` → `scenes/fog.toml`), at the scene's own size. `None`: the
    /// file is no lecture program, or its program is not mapped.
    pub fn lecture_scene_of(shader: &Path) -> Result<Option<(Scene, std::path::PathBuf)>, RenderError> {
        let Ok(full) = shader.canonicalize() else { return Ok(None) };
        let (Some(dir), Some(stem)) = (full.parent(), full.file_name().and_then(|n| n.to_str())) else { return Ok(None) };
        let (Some(lecture), Some(shaders)) = (dir.file_name(), dir.parent()) else { return Ok(None) };
        if lecture != "lecture" || shaders.file_name().is_none_or(|n| n != "shaders-glsl") {
            return Ok(None);
        }
        let Some(root) = shaders.parent() else { return Ok(None) };
        let program = stem.split('.').next().unwrap_or(stem);
        let Some(file) = mapped(root, program)? else { return Ok(None) };
        // Named from the working folder when it is inside (messages show `scenes/fog.toml`).
        let here = std::env::current_dir().and_then(|d| d.canonicalize()).ok();
        let file = match here.as_ref().and_then(|h| file.strip_prefix(h).ok()) {
            Some(rel) => rel.to_path_buf(),
            None => file,
        };
        Ok(Some((Scene::load(&file)?, file)))
    }

    pub fn render_program(gpu: &Gpu, root: &Path, program: &str) -> Result<Image, RenderError> {
        let dir = root.join("shaders-glsl/lecture");
        let mut files = Vec::new();
        let mut stages = Vec::new();
        for (ext, st) in [("vert", Stage::Vertex), ("frag", Stage::Fragment)] {
            let p = dir.join(format!("{program}.{ext}"));
            let text = std::fs::read_to_string(&p).map_err(|e| RenderError::Other(format!("{}: {e}", p.display())))?;
            stages.push((st, files.len()));
            files.push(SourceFile::new(format!("shaders-glsl/lecture/{program}.{ext}"), text));
        }
        let t = translate(&files, &stages).map_err(|f| RenderError::Other(glsl_run_front::render_text(&f.diagnostics, &files)))?;
        let scene = scene_for(root, program)?;
        Ok(render(gpu, &t, &scene, &mut Steps::default())?.0)
    }

    /// A `name = "file"` table (the mapping file is that simple).
    mod toml_map {
        pub type Table = std::collections::BTreeMap<String, String>;
        pub fn parse(text: &str) -> Result<Table, String> {
            let mut t = Table::new();
            for (i, line) in text.lines().enumerate() {
                let l = line.split('#').next().unwrap_or("").trim();
                if l.is_empty() {
                    continue;
                }
                let (k, v) = l.split_once('=').ok_or_else(|| format!("line {}: expected `program = \"scene.toml\"`", i + 1))?;
                t.insert(k.trim().to_string(), v.trim().trim_matches('"').to_string());
            }
            Ok(t)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::sky;

    #[test]
    fn the_sky_is_blue_overhead_brown_below_and_red_toward_plus_x() {
        let n = 8;
        let centre = |face: usize| {
            let i = (face * (n * n) as usize + (n / 2 * n + n / 2) as usize) * 4;
            let faces = sky(n, [0.25, 0.45, 0.85, 1.0], [0.85, 0.9, 0.95, 1.0]);
            [faces[i], faces[i + 1], faces[i + 2]]
        };
        let (px, nx, py, ny) = (centre(0), centre(1), centre(2), centre(3));
        assert!(py[2] > py[0] && py[2] > 180, "+Y {py:?}");
        assert!(ny[0] > ny[2] && ny[0] < 120, "-Y {ny:?}");
        assert!(px[0] > nx[0], "+X {px:?} -X {nx:?}");
        assert_eq!(sky(n, [0.0; 4], [1.0; 4]).len(), (6 * n * n * 4) as usize);
    }
}
