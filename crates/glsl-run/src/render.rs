//! `glsl-run render`: a program drawn on a scene (or the built-in lit sphere) to a PNG, with a
//! report of which uniforms were filled from where.

use crate::shaders::{LoadedProgram, Resolved, ShaderArgs, load_program, resolve};
use crate::translate::{Format, print_diags};
use anyhow::{Context, Result, bail};

use glsl_run_gpu::{BackendChoice, Gpu};
use glsl_run_scene::Scene;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    shaders: ShaderArgs,
    /// Scene file (TOML); without it, the scene `scenes/lecture-scenes.toml` maps a lecture
    /// program to, else a lit sphere with one directional light.
    #[arg(long, value_name = "SCENE")]
    scene: Option<PathBuf>,
    /// A uniform's value by its GL name, over the scene and the conventions (repeatable):
    /// `--set Shininess=64 --set Lights[2].color=1,0,0 --set useTexture=true`.
    #[arg(long, value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Output PNG [default: <program name>.png].
    #[arg(short, long, value_name = "PNG")]
    output: Option<PathBuf>,
    /// Which fragment output's picture is written and compared, by location (programs with several
    /// outputs, G-buffers): N, or `all` for one PNG per output, `<output>.out<N>.png` [default: 0].
    #[arg(long, value_name = "N|all")]
    fragment_output: Option<String>,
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
    /// Also run the original GLSL on the platform's OpenGL (headless EGL) with the same inputs and
    /// compare the two images; exit 1 when they differ by more than --max-diff.
    #[arg(long)]
    compare_gl: bool,
    /// With --compare-gl: write a heat map of the difference.
    #[arg(long, value_name = "PNG", requires = "compare_gl")]
    diff_out: Option<PathBuf>,
    /// With --compare-gl: write what OpenGL drew.
    #[arg(long, value_name = "PNG", requires = "compare_gl")]
    gl_out: Option<PathBuf>,
    /// With --compare-gl: the largest difference allowed after a 3×3 neighbourhood minimum, in
    /// 8-bit steps.
    #[arg(long, default_value_t = 2)]
    max_diff: u8,
    /// Also record, per pixel, whether the fragment shader's colour outputs were NaN or
    /// infinite before being written (GLSL leaves pow(0, 0), normalize(vec3(0)), 0.0/0.0, ...
    /// undefined); report how many pixels and where, name the likely causes, write a mask PNG;
    /// exit 1 when there are any.
    #[arg(long)]
    check_nonfinite: bool,
    /// With --check-nonfinite: where the mask goes [default: <output>.nonfinite.png].
    #[arg(long, value_name = "PNG", requires = "check_nonfinite")]
    nonfinite_mask: Option<PathBuf>,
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
    let (w, h): (u32, u32) =
        (w.trim().parse().with_context(|| format!("--size {s}: bad width"))?, h.trim().parse().with_context(|| format!("--size {s}: bad height"))?);
    if w == 0 || h == 0 || w > 16384 || h > 16384 {
        bail!("--size {s}: width and height must be 1..=16384");
    }
    Ok((w, h))
}

/// The scene a program is drawn on (by `render` and `watch`), and where it came from.
pub struct ChosenScene {
    pub scene: Scene,
    /// The scene file `scenes/lecture-scenes.toml` maps the lecture program to, when that picked it.
    pub lecture_scene: Option<PathBuf>,
}

/// The `--scene` file; without one, the scene `scenes/lecture-scenes.toml` maps a program under
/// `shaders-glsl/lecture/` to, else the built-in lit sphere; then every `--set NAME=VALUE` over it.
pub fn choose_scene(scene_file: Option<&Path>, resolved: &Resolved, assignments: &[String]) -> Result<ChosenScene> {
    let (mut scene, lecture_scene) = match scene_file {
        Some(p) => (Scene::load(p)?, None),
        None => match resolved.shaders.iter().find_map(|n| glsl_run_render::reference::lecture_scene_of(Path::new(&n.path)).transpose()).transpose()? {
            Some((s, file)) => (s, Some(file)),
            None => (Scene::default_scene(), None),
        },
    };
    for a in assignments {
        scene.set_uniform(a).map_err(anyhow::Error::msg)?;
    }
    Ok(ChosenScene { scene, lecture_scene })
}

/// `--fragment-output`: one location, or every location the program writes.
#[derive(Clone, Copy)]
pub(crate) enum FragmentOutputChoice {
    Location(u32),
    All,
}

pub(crate) fn parse_fragment_output(s: &str) -> Result<FragmentOutputChoice> {
    if s.trim() == "all" {
        return Ok(FragmentOutputChoice::All);
    }
    let n = s.trim().parse().with_context(|| format!("--fragment-output {s}: expected a location (0, 1, ...) or `all`"))?;
    Ok(FragmentOutputChoice::Location(n))
}

/// The fragment output locations `--fragment-output` reads back, each with the PNG it goes to
/// (`None`: output 0 to `output`); a location the program does not write is an error that lists
/// the ones it writes.
pub(crate) fn output_pictures(reflection: &glsl_run_front::Reflection, chosen: Option<FragmentOutputChoice>, output: &Path) -> Result<Vec<(u32, PathBuf)>> {
    let Some(chosen) = chosen else { return Ok(vec![(0, output.to_path_buf())]) };
    let mut written: Vec<u32> = reflection.fragment_outputs.iter().map(|o| o.location).collect();
    written.sort_unstable();
    written.dedup();
    let listed = written.iter().map(u32::to_string).collect::<Vec<_>>().join(", ");
    let locations = match chosen {
        FragmentOutputChoice::All if written.is_empty() => bail!("--fragment-output all: the program writes no fragment output"),
        FragmentOutputChoice::All => written.clone(),
        FragmentOutputChoice::Location(n) if written.contains(&n) => vec![n],
        FragmentOutputChoice::Location(n) if written.is_empty() => bail!("--fragment-output {n}: the program writes no fragment output"),
        FragmentOutputChoice::Location(n) => {
            bail!("--fragment-output {n}: the program writes no fragment output at location {n}; it writes location(s) {listed}")
        }
    };
    Ok(match chosen {
        FragmentOutputChoice::All => locations.iter().map(|&l| (l, numbered(output, l))).collect(),
        FragmentOutputChoice::Location(_) => locations.iter().map(|&l| (l, output.to_path_buf())).collect(),
    })
}

/// `pic.png` → `pic.out1.png`: the PNG of fragment output `location` under `--fragment-output all`.
fn numbered(path: &Path, location: u32) -> PathBuf {
    let stem = path.file_stem().map_or_else(|| "out".to_string(), |s| s.to_string_lossy().into_owned());
    let ext = path.extension().map_or_else(|| "png".to_string(), |s| s.to_string_lossy().into_owned());
    path.with_file_name(format!("{stem}.out{location}.{ext}"))
}

pub fn run(args: Args) -> u8 {
    crate::exit_code(run_inner(args), 2)
}

fn run_inner(args: Args) -> Result<u8> {
    let mut steps: Vec<(&str, Duration)> = Vec::new();
    let t0 = Instant::now();
    let resolved = resolve(&args.shaders)?;
    let LoadedProgram { files, stages, reading: pre, notes } = load_program(&resolved)?;
    if !args.quiet {
        for n in &notes {
            eprintln!("{n}");
        }
    }
    if pre.iter().any(glsl_run_front::Diagnostic::is_error) {
        print_diags(&pre, &files, args.format, None);
        return Ok(1);
    }
    let ChosenScene { mut scene, lecture_scene: picked } = choose_scene(args.scene.as_deref(), &resolved, &args.set)?;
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
    let output = args.output.clone().unwrap_or_else(|| PathBuf::from(format!("{}.png", resolved.program)));
    let chosen_outputs = args.fragment_output.as_deref().map(parse_fragment_output).transpose()?;
    let t = Instant::now();
    let translation = match crate::shaders::translate_program(&files, &stages, pre, args.shaders.options()) {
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
    // The fragment output locations read back, each with the PNG it goes to.
    let pictures = output_pictures(&translation.reflection, chosen_outputs, &output)?;
    let locations: Vec<u32> = pictures.iter().map(|(l, _)| *l).collect();
    let mut rsteps = glsl_run_render::Steps::default();
    let (images, p) = glsl_run_render::render_outputs(&gpu, &translation, &scene, &locations, &mut rsteps)?;
    steps.extend(rsteps.0);
    let t = Instant::now();
    for ((_, path), img) in pictures.iter().zip(&images) {
        img.write_png(path)?;
    }
    steps.push(("PNG write", t.elapsed()));
    let Some(img) = images.first() else { bail!("the render read no picture") };
    if !args.quiet {
        let written = pictures
            .iter()
            .map(|(l, path)| if chosen_outputs.is_some() { format!("{} (fragment output {l})", path.display()) } else { path.display().to_string() });
        eprintln!(
            "rendered {} ({} triangles, {w}×{h}) on {} ({}) → {}",
            scene.name(),
            p.triangles,
            gpu.info.name,
            gpu.info.backend,
            written.collect::<Vec<_>>().join(", ")
        );
        if picked.is_some() {
            eprintln!("  (scenes/lecture-scenes.toml maps this lecture program to its scene; --scene draws it on another)");
        }
        if scene.light_defaulted {
            eprintln!("  (the scene has no [[light]]: it is lit by the built-in scene's directional light)");
        }
        for n in &p.texture_notes {
            eprintln!("  ({n})");
        }
        let r = &p.report;
        if !r.filled.is_empty() || !r.unfilled.is_empty() {
            eprintln!("  positions and directions in {} space: {}", r.space.word(), r.space_why);
        }
        for f in r.filled.iter().filter(|f| !f.light_off) {
            eprintln!("  {:<28} ← {}", f.name, f.source);
        }
        for n in &r.unfilled {
            match &n.closest {
                Some((name, family)) => eprintln!("  {:<28} (no value: zero, as in GL; did you mean `{name}` ({family})?)", n.name),
                None => eprintln!("  {:<28} (no value: zero, as in GL)", n.name),
            }
        }
        if let (Some(first), Some(last)) = (r.lights_off.first(), r.lights_off.last()) {
            let span = if first == last { first.clone() } else { format!("{first} … {last}") };
            eprintln!("  {span}: no such light in the scene ({} light(s)); off (no colour, constant attenuation 1)", scene.lights.len());
        }
        for n in &p.report.inactive {
            eprintln!("  warning: `{n}` in [uniforms] is declared but inactive in the program; ignored");
        }
    }
    let mut code = 0;
    if args.check_nonfinite {
        let t = Instant::now();
        let checked = glsl_run_front::translate_with(&files, &stages, glsl_run_front::Options { check_nonfinite: true, ..args.shaders.options() })
            .map_err(|f| anyhow::anyhow!("the checked program does not translate:\n{}", glsl_run_front::render_text(&f.diagnostics, &files)))?;
        let found = glsl_run_render::check_nonfinite(&gpu, &checked, &scene, Some(img))?;
        match found {
            None => println!("non-finite check: the program writes no float colour output"),
            Some(nf) => {
                let mask = args.nonfinite_mask.clone().unwrap_or_else(|| output.with_extension("nonfinite.png"));
                if nf.failed() {
                    code = 1;
                }
                report_nonfinite(&nf, w * h, &mask, checked.reflection.site_trace.is_some())?;
            }
        }
        steps.push(("non-finite check", t.elapsed()));
    }
    if args.compare_gl {
        let mut gl = glsl_run_gl::Gl::new()
            .map_err(|e| anyhow::anyhow!("{e} (--compare-gl needs OpenGL 3.3+ through EGL, e.g. Mesa's libegl-mesa0 and libgl1-mesa-dri)"))?;
        let vs = files.iter().zip(&stages).find(|(_, s)| s.0 == glsl_run_front::Stage::Vertex).map(|(f, _)| f.text.clone());
        let fs = files.iter().zip(&stages).find(|(_, s)| s.0 == glsl_run_front::Stage::Fragment).map(|(f, _)| f.text.clone());
        let (Some(vs), Some(fs)) = (vs, fs) else { bail!("--compare-gl needs a vertex and a fragment shader") };
        let t = Instant::now();
        let references = glsl_run_render::render_gl_outputs(&mut gl, &vs, &fs, &p, &locations)?;
        steps.push(("OpenGL reference", t.elapsed()));
        let all = matches!(chosen_outputs, Some(FragmentOutputChoice::All));
        for ((&location, img), reference) in locations.iter().zip(&images).zip(&references) {
            let d = glsl_run_image::compare(img, reference).context("image sizes differ")?;
            let verdict = if d.max_neighbourhood <= args.max_diff { "same" } else { "DIFFERENT" };
            let which = if chosen_outputs.is_some() { format!(" (fragment output {location}, draw buffer {location})") } else { String::new() };
            println!(
                "{verdict}{which}: glsl-run vs {} ({}): max {} /255, RMSE {:.3}, {} pixels differ by more than 1/255, max after 3×3 neighbourhood {} /255 (allowed {})",
                gl.renderer, gl.version, d.max, d.rmse, d.pixels_over_1, d.max_neighbourhood, args.max_diff
            );
            if let Some(out) = &args.gl_out {
                reference.write_png(&if all { numbered(out, location) } else { out.clone() })?;
            }
            if let Some(out) = &args.diff_out
                && let Some(h) = glsl_run_image::heat_map(img, reference, 16)
            {
                h.write_png(&if all { numbered(out, location) } else { out.clone() })?;
            }
            if d.max_neighbourhood > args.max_diff {
                code = 1;
            }
        }
    }
    if args.timings {
        eprintln!("timings:");
        for (name, d) in &steps {
            eprintln!("  {name:<20} {:>9.3} ms", d.as_secs_f64() * 1e3);
        }
        eprintln!("  {:<20} {:>9.3} ms", "total", t0.elapsed().as_secs_f64() * 1e3);
    }
    Ok(code)
}

/// The non-finite check's report: what the outputs held, then the sites where a NaN or an
/// infinity starts, ranked by the pixels (or vertices) where it started, each at the user's
/// `file:line:column` with its first pixel and a mask (`<mask>.site<N>.png`).
fn report_nonfinite(nf: &glsl_run_render::NonFinite, pixels: u32, mask: &std::path::Path, traced: bool) -> Result<()> {
    if nf.nan + nf.inf > 0 {
        nf.mask.write_png(mask)?;
        let (x0, y0, x1, y1) = nf.bounds.unwrap_or_default();
        println!(
            "NON-FINITE: {} pixels wrote a NaN and {} an infinity, within x {x0}..={x1}, y {y0}..={y1} (image coordinates, top-left origin); mask (red NaN, yellow infinity) → {}",
            nf.nan,
            nf.inf,
            mask.display()
        );
    } else {
        println!("non-finite check: no NaN or infinite colour in any of the {pixels} pixels");
    }
    let started: Vec<&glsl_run_render::SiteFinding> = nf.sites.iter().filter(|s| s.started()).collect();
    if !traced {
        return Ok(());
    }
    if started.is_empty() {
        println!("  no checked site (/, pow, normalize, sqrt, log, ...) met its undefined case");
    } else {
        println!("  where a NaN or an infinity starts (GLSL leaves these undefined), most pixels first:");
    }
    for (rank, f) in started.iter().enumerate() {
        let s = &f.site;
        let place = f.place();
        let verdict = if f.reached > 0 {
            format!("reached a colour output in {} pixels", f.reached)
        } else if s.reaches_output {
            "no NaN or infinity reached a colour output on this driver (masked, e.g. by min()/clamp(), or computed finite here); its value reaches an output, so a driver that propagates NaN writes it".to_string()
        } else {
            "its value reaches no output: it cannot change the picture".to_string()
        };
        let site_mask = match &f.mask {
            Some(m) => {
                let path = numbered_site_mask(mask, s.id);
                m.write_png(&path)?;
                format!("; mask → {}", path.display())
            }
            None => String::new(),
        };
        println!("  {}. {}:{}:{}: `{}` ({} stage): {place}; {verdict}{site_mask}", rank + 1, s.file, s.line, s.column, s.text, s.stage.name());
        println!("     {}", s.why);
    }
    for f in nf.sites.iter().filter(|s| s.entered_from_outside > 0) {
        let s = &f.site;
        let unit = if s.stage == glsl_run_front::Stage::Vertex { "vertices" } else { "pixels" };
        println!(
            "  {}:{}:{}: `{}`: a NaN or an infinity entered it in {} {unit} where no checked site started one: it came from an input (a uniform, attribute or texture value) or from an unchecked overflow (`*`, `+`)",
            s.file, s.line, s.column, s.text, f.entered_from_outside
        );
    }
    Ok(())
}

/// `out.nonfinite.png` → `out.nonfinite.site3.png`.
fn numbered_site_mask(mask: &std::path::Path, id: u32) -> std::path::PathBuf {
    let stem = mask.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    mask.with_file_name(format!("{stem}.site{id}.png"))
}
