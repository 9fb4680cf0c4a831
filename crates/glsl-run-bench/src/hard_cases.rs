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

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct CasesFile {
    case: Vec<Case>,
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
    let path = cases_dir.join(&case.scene);
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut doc: toml::Table = toml::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    for (k, v) in &case.set {
        set_path(&mut doc, k, v.clone()).map_err(|e| format!("case `{}`: {e}", case.name))?;
    }
    let text = toml::to_string(&doc).map_err(|e| e.to_string())?;
    Scene::parse(&text, &path).map_err(|e| format!("case `{}`: {e}", case.name))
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
