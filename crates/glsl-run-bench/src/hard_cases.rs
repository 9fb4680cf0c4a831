//! Numerical hard cases: programs and scenes where f32 and the lecture's formulas are stressed
//! but the answer is defined (`tests/hard-cases/cases.toml`). Each case is drawn by glsl-run and
//! by real OpenGL from the same inputs, and both are scored against the exact f64 answer.

use glsl_run_front::{SourceFile, Stage, translate};
use glsl_run_gpu::Gpu;
use glsl_run_image::compare;
use glsl_run_reference::{Score, Shading, render as reference, score};
use glsl_run_scene::Scene;
use std::path::{Path, PathBuf};

#[derive(Clone, Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    pub name: String,
    /// A `.vert`/`.frag` pair, without the extension, relative to the repository.
    pub program: String,
    /// The formula the exact answer evaluates: blinn-phong, phong, directional, lambert,
    /// multi-light, fog.
    pub model: String,
    #[serde(default)]
    pub fog_mode: Option<String>,
    /// Relative to the cases file.
    pub scene: PathBuf,
    pub why: String,
    /// Dotted paths into the scene (`light.0.position`, `material.shininess`) and their values.
    #[serde(default)]
    pub set: toml::Table,
}

/// Scene values under which a lecture program meets a case GLSL leaves undefined: the site
/// of `render --check-nonfinite` that must report it.
#[derive(Clone, Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fault {
    pub name: String,
    pub program: String,
    pub scene: PathBuf,
    #[serde(default)]
    pub set: toml::Table,
    /// The site's expression as written in the program.
    pub site: String,
    pub why: String,
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct CasesFile {
    case: Vec<Case>,
    #[serde(default)]
    fault: Vec<Fault>,
}

/// One case's measurements.
#[derive(Clone, Debug)]
pub struct Row {
    pub case: Case,
    /// glsl-run and OpenGL against the exact answer (8-bit steps, interior pixels).
    pub ours: Score,
    pub gl: Option<Score>,
    /// glsl-run against OpenGL: largest difference after the 3×3 neighbourhood minimum.
    pub vs_gl: Option<u8>,
}

impl Row {
    /// glsl-run is worse than OpenGL by more than `steps` (max or mean error).
    pub fn worse_than_gl(&self, steps: f64) -> bool {
        self.gl.is_some_and(|g| self.ours.max > g.max + steps || self.ours.mean > g.mean + steps)
    }
}

pub fn load(path: &Path) -> Result<Vec<Case>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let f: CasesFile = toml::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(f.case)
}

/// The `[[fault]]`s of a cases file.
pub fn load_faults(path: &Path) -> Result<Vec<Fault>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let f: CasesFile = toml::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(f.fault)
}

fn model(name: &str) -> Result<Shading, String> {
    Ok(match name {
        "unlit" => Shading::Unlit,
        "ambient" => Shading::Ambient,
        "lambert" => Shading::Lambert,
        "directional" => Shading::Directional,
        "phong" => Shading::Phong,
        "blinn-phong" => Shading::BlinnPhong,
        "fog" => Shading::Fog,
        "multi-light" => Shading::MultiLight,
        m => return Err(format!("model `{m}` is not one of unlit, ambient, lambert, directional, phong, blinn-phong, fog, multi-light")),
    })
}

/// Sets `a.b.0.c` in a TOML document, making tables on the way (`[uniforms]`).
fn set_path(doc: &mut toml::Table, path: &str, value: toml::Value) -> Result<(), String> {
    let parts: Vec<&str> = path.split('.').collect();
    let mut cur: &mut toml::Value = doc.entry(parts[0]).or_insert_with(|| toml::Value::Table(toml::Table::new()));
    for p in &parts[1..] {
        cur = match cur {
            toml::Value::Table(t) => t.entry(*p).or_insert_with(|| toml::Value::Table(toml::Table::new())),
            toml::Value::Array(a) => {
                let i: usize = p.parse().map_err(|_| format!("`{path}`: `{p}` indexes an array"))?;
                a.get_mut(i).ok_or_else(|| format!("`{path}`: no element {i}"))?
            }
            _ => return Err(format!("`{path}`: `{p}` is inside a value")),
        };
    }
    *cur = value;
    Ok(())
}

/// The case's scene: the base scene with `set` applied.
pub fn scene(case: &Case, cases_dir: &Path) -> Result<Scene, String> {
    scene_with(&cases_dir.join(&case.scene), &case.set, &case.name)
}

/// A scene file with `set` applied (`name`: the case, for messages).
fn scene_with(path: &Path, set: &toml::Table, name: &str) -> Result<Scene, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut doc: toml::Table = toml::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    for (k, v) in set {
        set_path(&mut doc, k, v.clone()).map_err(|e| format!("case `{name}`: {e}"))?;
    }
    let text = toml::to_string(&doc).map_err(|e| e.to_string())?;
    Scene::parse(&text, path).map_err(|e| format!("case `{name}`: {e}"))
}

/// One fault, checked on one backend.
pub struct FaultRun {
    /// The sites that started a fault, most first: (text, stage, pixels or vertices, first
    /// pixel or vertex as text, whether a colour output held a NaN/∞ there).
    pub started: Vec<(String, glsl_run_front::Stage, usize, String, bool)>,
    /// Pixels whose colour output held a NaN or an infinity.
    pub bad_output_pixels: usize,
    /// Whether the checked program drew exactly the plain program's picture.
    pub same_picture: bool,
}

/// Draws a fault's program on its scene (single-sampled) with and without the non-finite check.
pub fn run_fault(gpu: &Gpu, root: &Path, cases_dir: &Path, fault: &Fault) -> Result<FaultRun, String> {
    let mut sc = scene_with(&cases_dir.join(&fault.scene), &fault.set, &fault.name)?;
    sc.window.samples = Some(1);
    let read = |e: &str| {
        let p = root.join(format!("{}.{e}", fault.program));
        std::fs::read_to_string(&p).map(|t| SourceFile::new(format!("{}.{e}", fault.program), t)).map_err(|x| format!("{}: {x}", p.display()))
    };
    let files = [read("vert")?, read("frag")?];
    let stages = [(Stage::Vertex, 0), (Stage::Fragment, 1)];
    let plain = translate(&files, &stages).map_err(|f| glsl_run_front::render_text(&f.diagnostics, &files))?;
    let (img, _) = glsl_run_render::render(gpu, &plain, &sc, &mut Default::default()).map_err(|e| format!("fault `{}`: {e}", fault.name))?;
    let options = glsl_run_front::Options { check_nonfinite: true, ..Default::default() };
    let checked = glsl_run_front::translate_with(&files, &stages, options).map_err(|f| glsl_run_front::render_text(&f.diagnostics, &files))?;
    let found = glsl_run_render::check_nonfinite(gpu, &checked, &sc, Some(&img))
        .map_err(|e| format!("fault `{}`: {e}", fault.name))?
        .ok_or_else(|| format!("fault `{}`: the program has no float colour output", fault.name))?;
    let started = found
        .sites
        .iter()
        .filter(|f| f.started())
        .map(|f| {
            let first = match (f.first_pixel, f.first_vertex) {
                (Some((x, y)), _) => format!("({x}, {y})"),
                (_, Some(v)) => format!("vertex {v}"),
                _ => String::new(),
            };
            (f.site.text.clone(), f.site.stage, f.pixels + f.vertices, first, f.reached > 0)
        })
        .collect();
    Ok(FaultRun { started, bad_output_pixels: found.nan + found.inf, same_picture: found.picture.as_ref() == Some(&img) })
}

/// The README's table of fragile sites: which lecture program meets which undefined case under
/// which scene values, and what `render --check-nonfinite` reports.
pub fn fault_markdown(rows: &[(Fault, FaultRun)], device: &str) -> String {
    let mut s = format!(
        "Sites reported by `render --check-nonfinite` ({device}); the count and first pixel are the same on wgpu's GL and Vulkan backends.\n\n| program | scene values | site | pixels (vertices) where it starts | first | NaN/∞ in the picture here |\n|---|---|---|---:|---|---:|\n"
    );
    for (f, r) in rows {
        let set: Vec<String> = f.set.iter().map(|(k, v)| format!("{k} = {v}")).collect();
        let program = f.program.rsplit('/').next().unwrap_or(&f.program);
        let top = r.started.iter().find(|s| s.0 == f.site).or(r.started.first());
        let (site, count, first) = match top {
            Some((text, stage, n, first, _)) => {
                let unit = if *stage == Stage::Vertex { " vertices" } else { "" };
                (format!("`{text}`"), format!("{n}{unit}"), first.clone())
            }
            None => ("(none)".into(), "0".into(), String::new()),
        };
        s.push_str(&format!("| {program} | {} ({}) | {site} | {count} | {first} | {} |\n", set.join(", "), f.why, r.bad_output_pixels));
    }
    s
}

/// Draws one case with glsl-run and (when given) OpenGL and scores both.
pub fn run(gpu: &Gpu, gl: Option<&mut glsl_run_gl::Gl>, root: &Path, cases_dir: &Path, case: &Case) -> Result<Row, String> {
    let sc = scene(case, cases_dir)?;
    let read = |e: &str| {
        let p = root.join(format!("{}.{e}", case.program));
        std::fs::read_to_string(&p).map(|t| SourceFile::new(format!("{}.{e}", case.program), t)).map_err(|x| format!("{}: {x}", p.display()))
    };
    let files = [read("vert")?, read("frag")?];
    let t = translate(&files, &[(Stage::Vertex, 0), (Stage::Fragment, 1)]).map_err(|f| glsl_run_front::render_text(&f.diagnostics, &files))?;
    let (img, prepared) = glsl_run_render::render(gpu, &t, &sc, &mut Default::default()).map_err(|e| format!("case `{}`: {e}", case.name))?;
    let exact = reference(&sc, model(&case.model)?, case.fog_mode.as_deref().unwrap_or("linear"))?;
    let ours = score(&img, &exact).ok_or("image size")?;
    let (gl_score, vs_gl) = match gl {
        Some(gl) => {
            let gi = glsl_run_render::render_gl(gl, &files[0].text, &files[1].text, &prepared).map_err(|e| format!("case `{}` on OpenGL: {e}", case.name))?;
            (score(&gi, &exact), compare(&img, &gi).map(|d| d.max_neighbourhood))
        }
        None => (None, None),
    };
    Ok(Row { case: case.clone(), ours, gl: gl_score, vs_gl })
}

pub fn markdown(rows: &[Row], device: &str, gl: Option<&str>) -> String {
    let mut s = format!(
        "Errors in 8-bit steps against the exact f64 answer over interior pixels (max / mean); glsl-run on {device}, OpenGL: {}.\n\n| case | what is hard | glsl-run max / mean | OpenGL max / mean | glsl-run vs OpenGL |\n|---|---|---:|---:|---:|\n",
        gl.unwrap_or("not available")
    );
    for r in rows {
        let g = r.gl.map_or("–".into(), |g| format!("{:.1} / {:.3}", g.max, g.mean));
        let v = r.vs_gl.map_or("–".into(), |v| v.to_string());
        s.push_str(&format!("| {} | {} | {:.1} / {:.3} | {g} | {v} |\n", r.case.name, r.case.why, r.ours.max, r.ours.mean));
    }
    s
}
