//! `glsl-run render`: a program drawn on a scene (or the built-in lit sphere) to a PNG, with a
//! report of which uniforms were filled from where.

use crate::translate::{Format, load_program, print_diags, program_stem};
use anyhow::{Context, Result, bail};
use glsl_run_front::translate;
use glsl_run_gpu::{BackendChoice, Cull, DrawState, Filter, Gpu, Program, Target, TextureDesc, TextureDim, TextureUnits, Topology, UniformValue, Uniforms, VertexAttribute, VertexInput, VertexValues, Wrap};
use glsl_run_image::Image;
use glsl_run_scene::{Scene, Value};
use std::path::PathBuf;
use std::time::{Duration, Instant};

#[derive(clap::Args)]
pub struct Args {
    /// The program: a vertex and a fragment shader, or a path without extension naming both
    /// (`shaders-glsl/lecture/directional-light`).
    #[arg(required = true, num_args = 1..=2, value_name = "SHADER")]
    files: Vec<String>,
    /// Scene file (TOML); without it, a lit sphere with one directional light.
    #[arg(long, value_name = "SCENE")]
    scene: Option<PathBuf>,
    /// Output PNG [default: <program name>.png].
    #[arg(short, long, value_name = "PNG")]
    output: Option<PathBuf>,
    /// Window size, e.g. 512x512 (overrides the scene's).
    #[arg(long, value_name = "WxH")]
    size: Option<String>,
    /// Multisampling: 1 or 4 (overrides the scene's).
    #[arg(long)]
    samples: Option<u32>,
    #[arg(long, value_enum, default_value = "auto")]
    pub backend: BackendArg,
    /// Print how long each step took.
    #[arg(long)]
    timings: bool,
    /// Print only errors.
    #[arg(short, long)]
    quiet: bool,
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
}

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum BackendArg {
    Auto,
    Vulkan,
    Gl,
}

impl BackendArg {
    pub fn choice(self) -> BackendChoice {
        match self {
            BackendArg::Auto => BackendChoice::Auto,
            BackendArg::Vulkan => BackendChoice::Vulkan,
            BackendArg::Gl => BackendChoice::Gl,
        }
    }
}

pub fn parse_size(s: &str) -> Result<(u32, u32)> {
    let (w, h) = s.split_once(['x', 'X']).with_context(|| format!("--size {s}: expected WIDTHxHEIGHT, e.g. 512x512"))?;
    let (w, h): (u32, u32) = (w.trim().parse().with_context(|| format!("--size {s}: bad width"))?, h.trim().parse().with_context(|| format!("--size {s}: bad height"))?);
    if w == 0 || h == 0 || w > 16384 || h > 16384 {
        bail!("--size {s}: width and height must be 1..=16384");
    }
    Ok((w, h))
}

pub fn to_gpu_value(v: &Value) -> UniformValue {
    match v {
        Value::Float(f) => UniformValue::Float(f.clone()),
        Value::Int(i) => UniformValue::Int(i.clone()),
        Value::Bool(b) => UniformValue::Bool(b.clone()),
    }
}

/// The scene's textures, on the device, by unit.
pub fn scene_textures(gpu: &Gpu, scene: &Scene) -> Result<TextureUnits> {
    let mut units = TextureUnits::default();
    for (i, t) in scene.textures.iter().enumerate() {
        let (w, h, data) = match t.kind.as_str() {
            "png" => {
                let rel = t.path.clone().unwrap_or_default();
                let img = Image::read_png(&scene.resolve(&rel)).map_err(|e| anyhow::anyhow!("{}: `texture[{i}].path`: {e}", scene.name()))?;
                // Texture row 0 is t = 0, the bottom of the picture (as course loaders flip).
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
        let desc = TextureDesc {
            width: w,
            height: h,
            layers: 1,
            dim: TextureDim::D2,
            data,
            filter: if t.linear { Filter::Linear } else { Filter::Nearest },
            wrap: Wrap::Repeat,
            mipmaps: t.mipmaps,
        };
        units.bind(t.unit, gpu.create_texture(&desc)?);
    }
    Ok(units)
}

/// Everything a scene render needs on the device, ready to draw (shared with the benchmarks).
pub struct Prepared {
    pub program: Program,
    pub mesh: glsl_run_gpu::Uploaded,
    pub uniforms: Uniforms,
    pub units: TextureUnits,
    pub state: DrawState,
    pub report: glsl_run_scene::FillReport,
    pub triangles: usize,
}

pub fn prepare(gpu: &Gpu, t: &glsl_run_front::Translation, scene: &Scene, width: u32, height: u32) -> Result<Prepared> {
    let program = Program::new(gpu, t)?;
    let mesh = glsl_run_scene::mesh_of(scene)?;
    let attrs = glsl_run_scene::attributes(&program.reflection, &mesh, scene)?;
    let input = VertexInput {
        topology: Topology::Triangles,
        count: mesh.indices.len() as u32,
        attributes: attrs.into_iter().map(|(name, components, v)| VertexAttribute { name, components, values: VertexValues::F32(v) }).collect(),
        indices: Some(mesh.indices.clone()),
        constant_missing: false,
    };
    let uploaded = gpu.upload(&program, &input)?;
    let report = glsl_run_scene::fill(&program.reflection, scene, width, height)?;
    let mut uniforms = Uniforms::new(program.reflection.clone());
    for f in &report.filled {
        uniforms.set(&f.name, &to_gpu_value(&f.value)).map_err(|e| anyhow::anyhow!("{}: {e} (from {})", scene.name(), f.source))?;
    }
    let units = scene_textures(gpu, scene)?;
    let cull = match scene.window.cull.as_deref() {
        Some("back") => Cull::Back,
        Some("front") => Cull::Front,
        _ => Cull::None,
    };
    let state = DrawState { depth_test: scene.window.depth_test, cull };
    Ok(Prepared { program, mesh: uploaded, uniforms, units, state, report, triangles: mesh.triangles() })
}

pub fn run(args: Args) -> u8 {
    match run_inner(args) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            2
        }
    }
}

fn run_inner(args: Args) -> Result<u8> {
    let mut steps: Vec<(&str, Duration)> = Vec::new();
    let t0 = Instant::now();
    let (files, stages, pre) = load_program(&args.files, None)?;
    if !pre.is_empty() {
        print_diags(&pre, &files, args.format, None);
        return Ok(1);
    }
    let mut scene = match &args.scene {
        Some(p) => Scene::load(p)?,
        None => Scene::default_scene(),
    };
    if let Some(s) = &args.size {
        let (w, h) = parse_size(s)?;
        scene.window.size = [w, h];
    }
    if let Some(n) = args.samples {
        if n != 1 && n != 4 {
            bail!("--samples {n}: WebGPU offers 1 or 4");
        }
        scene.window.samples = Some(n);
    }
    let output = args.output.clone().unwrap_or_else(|| PathBuf::from(format!("{}.png", program_stem(&args.files[0]))));
    let t = Instant::now();
    let translation = match translate(&files, &stages) {
        Ok(t) => t,
        Err(f) => {
            print_diags(&f.diagnostics, &files, args.format, None);
            return Ok(1);
        }
    };
    steps.push(("translate", t.elapsed()));
    if !args.quiet {
        print_diags(&translation.warnings, &files, args.format, None);
    }
    let t = Instant::now();
    let gpu = Gpu::new(args.backend.choice())?;
    steps.push(("startup (device)", t.elapsed()));
    let [w, h] = scene.window.size;
    let t = Instant::now();
    let mut p = prepare(&gpu, &translation, &scene, w, h)?;
    let mut target = Target::new(&gpu, w, h, scene.window.samples.unwrap_or(1), true)?;
    gpu.wait();
    steps.push(("pipeline and upload", t.elapsed()));
    let t = Instant::now();
    let c = scene.window.clear;
    gpu.clear(&target, Some(c.map(f64::from)), Some(1.0));
    gpu.draw(&mut target, &p.program, &p.mesh, &mut p.uniforms, &p.units, p.state)?;
    gpu.wait();
    steps.push(("draw", t.elapsed()));
    let t = Instant::now();
    let img = target.read(&gpu)?;
    steps.push(("readback", t.elapsed()));
    let t = Instant::now();
    img.write_png(&output)?;
    steps.push(("PNG write", t.elapsed()));
    if !args.quiet {
        eprintln!("rendered {} ({} triangles, {w}×{h}) on {} ({}) → {}", scene.name(), p.triangles, gpu.info.name, gpu.info.backend, output.display());
        for f in &p.report.filled {
            eprintln!("  {:<28} ← {}", f.name, f.source);
        }
        for n in &p.report.unfilled {
            eprintln!("  {n:<28} (no value: zero, as in GL)");
        }
        if let (Some(first), Some(last)) = (p.report.lights_off.first(), p.report.lights_off.last()) {
            let span = if first == last { first.clone() } else { format!("{first} … {last}") };
            eprintln!("  {span}: the scene has {} light(s); these stay off (zero, as in GL)", scene.lights.len());
        }
        for n in &p.report.inactive {
            eprintln!("  warning: `{n}` in [uniforms] is declared but inactive in the program; ignored");
        }
    }
    if args.timings {
        eprintln!("timings:");
        for (name, d) in &steps {
            eprintln!("  {name:<20} {:>9.3} ms", d.as_secs_f64() * 1e3);
        }
        eprintln!("  {:<20} {:>9.3} ms", "total", t0.elapsed().as_secs_f64() * 1e3);
    }
    Ok(0)
}
