//! Teaching labs: a `LAB.toml` names a reference program, scenes, `.shader_test` files and pass
//! thresholds; a submission (a student's folder) is rendered on every scene and scored against
//! the reference's images, and the tests run with its shaders in place of the reference's. [`grade`] grades one submission in this process (the CLI runs it in a
//! child process per submission, so a hang or a crash ends only that one); [`write_reports`]
//! writes `report.html`, `results.json` and `results.csv`, each atomically.

use glsl_run_front::{SourceFile, Stage, translate, translate_with};
use glsl_run_gpu::Gpu;
use glsl_run_image::{Image, compare, heat_map};
use glsl_run_scene::Scene;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Clone, Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct LabFile {
    lab: LabSection,
    #[serde(default)]
    thresholds: Thresholds,
    #[serde(rename = "scene")]
    scenes: Vec<SceneEntry>,
}

#[derive(Clone, Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct LabSection {
    name: String,
    /// The reference program: a `.vert`/`.frag` pair without the extension, relative to the lab.
    reference: PathBuf,
    /// The files a submission must hold (a vertex and a fragment shader).
    files: Vec<String>,
    /// Every scene's window size (default: each scene's own).
    size: Option<[u32; 2]>,
    /// `.shader_test` files whose probes must pass: their `[vertex shader]` and `[fragment
    /// shader]` sections are replaced by the submission's shaders (they hold the reference's).
    #[serde(default)]
    shader_tests: Vec<PathBuf>,
}

/// Pass thresholds, in 8-bit steps against the reference picture.
#[derive(Clone, Copy, Debug, serde::Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct Thresholds {
    /// Mean difference over all pixels and channels.
    #[serde(default = "d_mean")]
    pub mean: f64,
    /// Largest difference after a 3×3 neighbourhood minimum (edge pixels forgiven).
    #[serde(default = "d_max")]
    pub max_neighbourhood: u8,
}

fn d_mean() -> f64 {
    1.0
}
fn d_max() -> u8 {
    16
}

impl Default for Thresholds {
    fn default() -> Self {
        Thresholds { mean: d_mean(), max_neighbourhood: d_max() }
    }
}

#[derive(Clone, Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct SceneEntry {
    file: PathBuf,
    #[serde(default = "one")]
    weight: f64,
}

fn one() -> f64 {
    1.0
}

/// A loaded lab.
#[derive(Clone, Debug)]
pub struct Lab {
    pub name: String,
    pub path: PathBuf,
    pub reference: PathBuf,
    pub files: Vec<String>,
    pub thresholds: Thresholds,
    /// (name, scene, weight).
    pub scenes: Vec<(String, Scene, f64)>,
    /// (file name, text).
    pub shader_tests: Vec<(String, String)>,
}

impl Lab {
    pub fn load(path: &Path) -> Result<Lab, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let f: LabFile = toml::from_str(&text).map_err(|e| format!("{}: {}", path.display(), e.to_string().trim_end()))?;
        let dir = path.parent().unwrap_or(Path::new("."));
        if f.scenes.is_empty() {
            return Err(format!("{}: a lab needs at least one [[scene]]", path.display()));
        }
        let stages: Vec<Option<Stage>> = f.lab.files.iter().map(|n| Stage::from_path(n)).collect();
        if !stages.contains(&Some(Stage::Vertex)) || !stages.contains(&Some(Stage::Fragment)) {
            return Err(format!("{}: `lab.files` must name a vertex and a fragment shader (.vert, .frag)", path.display()));
        }
        let mut scenes = Vec::new();
        for s in &f.scenes {
            let p = dir.join(&s.file);
            let mut scene = Scene::load(&p).map_err(|e| e.to_string())?;
            if let Some(size) = f.lab.size {
                scene.window.size = size;
            }
            let name = s.file.file_stem().map_or("scene".into(), |n| n.to_string_lossy().into_owned());
            if !(s.weight >= 0.0) {
                return Err(format!("{}: scene `{name}`: the weight must be 0 or more", path.display()));
            }
            scenes.push((name, scene, s.weight));
        }
        let mut shader_tests = Vec::new();
        for t in &f.lab.shader_tests {
            let p = dir.join(t);
            let text = std::fs::read_to_string(&p).map_err(|e| format!("{}: {e}", p.display()))?;
            shader_tests.push((t.display().to_string(), text));
        }
        Ok(Lab { name: f.lab.name, path: path.to_path_buf(), reference: dir.join(&f.lab.reference), files: f.lab.files, thresholds: f.thresholds, scenes, shader_tests })
    }
}

/// How one scene of one submission went.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct SceneResult {
    /// The scene's name, or the `.shader_test` file's.
    pub scene: String,
    /// `pass`, `fail`, `compile-error`, `missing-files`, `render-error`, `timeout`, `crash`.
    pub status: String,
    pub mean: Option<f64>,
    pub max_neighbourhood: Option<u8>,
    pub nonfinite_pixels: Option<usize>,
    pub message: String,
    /// The submission's picture and the heat map, relative to the report folder.
    pub image: Option<String>,
    pub diff: Option<String>,
}

/// One submission, graded.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct SubmissionResult {
    pub student: String,
    pub scenes: Vec<SceneResult>,
    /// Weighted share of the scenes passed, 0 to 1.
    pub score: f64,
    /// Compiler diagnostics with source lines, when it did not compile.
    pub diagnostics: Option<String>,
    /// Seconds spent: translate, pipeline and upload, draw, readback, the non-finite check, the
    /// `.shader_test` files, diff and PNGs.
    pub timings: Vec<(String, f64)>,
}

impl SubmissionResult {
    /// The same status for every scene (missing files, compile errors, timeouts, crashes).
    pub fn whole(lab: &Lab, student: &str, status: &str, message: &str, diagnostics: Option<String>) -> SubmissionResult {
        let scenes = lab
            .scenes
            .iter()
            .map(|(n, _, _)| n)
            .chain(lab.shader_tests.iter().map(|(n, _)| n))
            .map(|n| SceneResult {
                scene: n.clone(),
                status: status.into(),
                mean: None,
                max_neighbourhood: None,
                nonfinite_pixels: None,
                message: message.into(),
                image: None,
                diff: None,
            })
            .collect();
        SubmissionResult { student: student.into(), scenes, score: 0.0, diagnostics, timings: Vec::new() }
    }
}

fn read_program(stem: &Path, names: &[String]) -> Result<(Vec<SourceFile>, Vec<(Stage, usize)>), String> {
    let mut files = Vec::new();
    let mut stages = Vec::new();
    for n in names {
        let p = stem.join(n);
        let bytes = std::fs::read(&p).map_err(|e| format!("{}: {e}", p.display()))?;
        let f = SourceFile::from_bytes(p.display().to_string(), bytes).unwrap_or_else(|(f, _)| f);
        let st = Stage::from_path(n).ok_or_else(|| format!("{n}: not a .vert or .frag file"))?;
        stages.push((st, files.len()));
        files.push(f);
    }
    Ok((files, stages))
}

/// A lab `.shader_test` with its shader sections replaced by `files` (by stage).
pub fn substitute(test: &str, files: &[SourceFile], stages: &[(Stage, usize)]) -> String {
    let body = |st: Stage| stages.iter().find(|(s, _)| *s == st).map(|(_, i)| files[*i].text.as_str());
    let mut out = String::with_capacity(test.len());
    let mut skipping = false;
    for line in test.split_inclusive('\n') {
        let t = line.trim();
        if t.starts_with('[') {
            skipping = false;
            let st = match t {
                "[vertex shader]" => Some(Stage::Vertex),
                "[fragment shader]" => Some(Stage::Fragment),
                _ => None,
            };
            if let Some(text) = st.and_then(body) {
                out.push_str(line);
                out.push_str(text);
                if !text.ends_with('\n') {
                    out.push('\n');
                }
                skipping = true;
                continue;
            }
        }
        if !skipping {
            out.push_str(line);
        }
    }
    out
}

/// Runs the lab's `.shader_test` files with `files` as the program: (file, passed, message).
pub fn run_shader_tests(gpu: &Gpu, lab: &Lab, files: &[SourceFile], stages: &[(Stage, usize)]) -> Vec<(String, bool, String)> {
    lab.shader_tests
        .iter()
        .map(|(name, text)| {
            let r = glsl_run_shadertest::run_text(gpu, name, &substitute(text, files, stages));
            let pass = matches!(r.outcome, glsl_run_shadertest::Outcome::Pass);
            (name.clone(), pass, if pass { String::new() } else { format!("{}: {}", r.outcome.word(), r.outcome.reason()) })
        })
        .collect()
}

/// The reference's picture on every scene, in scene order. An error means the lab is broken.
pub fn render_references(gpu: &Gpu, lab: &Lab) -> Result<Vec<Image>, String> {
    let dir = lab.reference.parent().unwrap_or(Path::new("."));
    let stem = lab.reference.file_name().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let names: Vec<String> = ["vert", "frag"].iter().map(|e| format!("{stem}.{e}")).collect();
    let (files, stages) = read_program(dir, &names)?;
    let t = translate(&files, &stages).map_err(|f| format!("the reference does not translate:\n{}", glsl_run_front::render_text(&f.diagnostics, &files)))?;
    let mut out = Vec::new();
    for (name, scene, _) in &lab.scenes {
        let (img, _) = glsl_run_render::render(gpu, &t, scene, &mut Default::default()).map_err(|e| format!("the reference on scene `{name}`: {e}"))?;
        out.push(img);
    }
    for (name, pass, why) in run_shader_tests(gpu, lab, &files, &stages) {
        if !pass {
            return Err(format!("{name} does not pass with the reference program: {why}"));
        }
    }
    Ok(out)
}

/// Grades the submission in `dir` against the reference pictures; writes its pictures and heat
/// maps into `images` (a folder of the report), named after the student.
pub fn grade(gpu: &Gpu, lab: &Lab, references: &[Image], dir: &Path, images: &Path, image_prefix: &str) -> SubmissionResult {
    let student = dir.file_name().map_or("submission".into(), |n| n.to_string_lossy().into_owned());
    let missing: Vec<&String> = lab.files.iter().filter(|f| !dir.join(f).is_file()).collect();
    if !missing.is_empty() {
        let m = format!("missing {}", missing.iter().map(|s| s.as_str()).collect::<Vec<_>>().join(", "));
        return SubmissionResult::whole(lab, &student, "missing-files", &m, None);
    }
    let (files, stages) = match read_program(dir, &lab.files) {
        Ok(x) => x,
        Err(e) => return SubmissionResult::whole(lab, &student, "missing-files", &e, None),
    };
    let mut timings: Vec<(String, f64)> = Vec::new();
    let t0 = Instant::now();
    let translated = translate(&files, &stages);
    let checked = translate_with(&files, &stages, glsl_run_front::Options { check_nonfinite: true });
    timings.push(("translate".into(), t0.elapsed().as_secs_f64()));
    let (t, checked) = match (translated, checked) {
        (Ok(t), Ok(c)) => (t, c),
        (Err(f), _) | (_, Err(f)) => {
            let text = glsl_run_front::render_text(&f.diagnostics, &files);
            let first = f.diagnostics.iter().find(|d| d.is_error()).and_then(|d| {
                let l = d.labels.first()?;
                let file = files.get(l.file)?;
                let (line, col) = file.line_col(l.span.start);
                Some(format!("{}:{line}:{col}: {}", Path::new(&file.name).file_name()?.to_string_lossy(), d.message))
            });
            return SubmissionResult::whole(lab, &student, "compile-error", &first.unwrap_or_else(|| "does not compile".into()), Some(text));
        }
    };
    let (mut prep, mut draw, mut diff_t) = (0.0, 0.0, 0.0);
    let mut scenes = Vec::new();
    let (mut passed, mut total) = (0.0, 0.0);
    for (k, ((name, scene, weight), reference)) in lab.scenes.iter().zip(references).enumerate() {
        total += weight;
        let mut r = SceneResult { scene: name.clone(), status: "render-error".into(), mean: None, max_neighbourhood: None, nonfinite_pixels: None, message: String::new(), image: None, diff: None };
        let mut steps = glsl_run_render::Steps::default();
        let rendered = glsl_run_render::render(gpu, &t, scene, &mut steps);
        for (n, d) in &steps.0 {
            match timings.iter_mut().find(|(m, _)| m == n) {
                Some(e) => e.1 += d.as_secs_f64(),
                None => timings.push((n.to_string(), d.as_secs_f64())),
            }
        }
        let img = match rendered {
            Ok((img, _)) => img,
            Err(e) => {
                r.message = e.to_string();
                scenes.push(r);
                continue;
            }
        };
        let s = Instant::now();
        let nonfinite = glsl_run_render::check_nonfinite(gpu, &checked, scene, None).ok().flatten().map_or(0, |n| n.nan + n.inf);
        draw += s.elapsed().as_secs_f64();
        let s = Instant::now();
        let Some(d) = compare(reference, &img) else {
            r.message = "the picture has another size than the reference's".into();
            scenes.push(r);
            continue;
        };
        let file = format!("{image_prefix}{k}.png");
        let dfile = format!("{image_prefix}{k}.diff.png");
        let _ = img.write_png(&images.join(&file));
        if let Some(h) = heat_map(reference, &img, 16) {
            let _ = h.write_png(&images.join(&dfile));
        }
        diff_t += s.elapsed().as_secs_f64();
        let ok = d.mean <= lab.thresholds.mean && d.max_neighbourhood <= lab.thresholds.max_neighbourhood && nonfinite == 0;
        r.status = if ok { "pass" } else { "fail" }.into();
        r.mean = Some(d.mean);
        r.max_neighbourhood = Some(d.max_neighbourhood);
        r.nonfinite_pixels = Some(nonfinite);
        r.message = if nonfinite > 0 {
            format!("{nonfinite} pixels wrote a NaN or an infinity (glsl-run render --check-nonfinite shows where and why)")
        } else if ok {
            String::new()
        } else {
            format!("differs from the reference: mean {:.2}, max {} after the 3×3 neighbourhood (allowed {:.2}, {})", d.mean, d.max_neighbourhood, lab.thresholds.mean, lab.thresholds.max_neighbourhood)
        };
        r.image = Some(format!("images/{file}"));
        r.diff = Some(format!("images/{dfile}"));
        if ok {
            passed += weight;
        }
        scenes.push(r);
    }
    let s = Instant::now();
    for (name, pass, why) in run_shader_tests(gpu, lab, &files, &stages) {
        total += 1.0;
        if pass {
            passed += 1.0;
        }
        scenes.push(SceneResult {
            scene: name,
            status: if pass { "pass" } else { "fail" }.into(),
            mean: None,
            max_neighbourhood: None,
            nonfinite_pixels: None,
            message: why,
            image: None,
            diff: None,
        });
    }
    prep += s.elapsed().as_secs_f64();
    timings.push((".shader_test files".into(), prep));
    timings.push(("non-finite check".into(), draw));
    timings.push(("diff and PNG".into(), diff_t));
    let score = if total > 0.0 { passed / total } else { 0.0 };
    SubmissionResult { student, scenes, score, diagnostics: None, timings }
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

fn atomic(path: &Path, bytes: &[u8]) -> Result<(), String> {
    glsl_run_image::write_atomic(path, bytes).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// Writes `results.json`, `results.csv` and `report.html` into `out` (each atomically; the
/// pictures are already in `out/images/`).
pub fn write_reports(out: &Path, lab: &Lab, results: &[SubmissionResult]) -> Result<(), String> {
    let json = serde_json::json!({ "lab": lab.name, "thresholds": lab.thresholds, "submissions": results });
    atomic(&out.join("results.json"), format!("{json:#}\n").as_bytes())?;
    let mut csv = String::from("student,scene,status,mean,max_neighbourhood,nonfinite_pixels,score,message\n");
    let q = |s: &str| format!("\"{}\"", s.replace('"', "\"\""));
    for r in results {
        for s in &r.scenes {
            csv.push_str(&format!(
                "{},{},{},{},{},{},{:.3},{}\n",
                q(&r.student),
                q(&s.scene),
                s.status,
                s.mean.map_or(String::new(), |m| format!("{m:.3}")),
                s.max_neighbourhood.map_or(String::new(), |m| m.to_string()),
                s.nonfinite_pixels.map_or(String::new(), |m| m.to_string()),
                r.score,
                q(&s.message)
            ));
        }
    }
    atomic(&out.join("results.csv"), csv.as_bytes())?;
    let mut h = format!(
        "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>{0}: results</title><style>\nbody{{font-family:sans-serif;margin:2em}} table{{border-collapse:collapse}} td,th{{border:1px solid #ccc;padding:4px 8px;vertical-align:top}} img{{width:192px;height:192px;image-rendering:pixelated}} .pass{{color:#070}} .fail,.compile-error,.timeout,.crash,.missing-files,.render-error{{color:#b00}} pre{{background:#f6f6f6;padding:8px;overflow:auto}}\n</style></head><body>\n<h1>{0}</h1>\n<p>Pass: mean difference ≤ {1} and, after a 3×3 neighbourhood minimum, ≤ {2} steps of 255; no NaN or infinite colour.</p>\n<table><tr><th>student</th><th>score</th>",
        esc(&lab.name),
        lab.thresholds.mean,
        lab.thresholds.max_neighbourhood
    );
    for n in lab.scenes.iter().map(|(n, _, _)| n).chain(lab.shader_tests.iter().map(|(n, _)| n)) {
        h.push_str(&format!("<th>{}</th>", esc(n)));
    }
    h.push_str("</tr>\n");
    for r in results {
        h.push_str(&format!("<tr><td><a href=\"#{0}\">{0}</a></td><td>{1:.0}%</td>", esc(&r.student), r.score * 100.0));
        for s in &r.scenes {
            h.push_str(&format!("<td class=\"{0}\">{0}</td>", esc(&s.status)));
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</table>\n");
    for r in results {
        h.push_str(&format!("<h2 id=\"{0}\">{0} — {1:.0}%</h2>\n", esc(&r.student), r.score * 100.0));
        if let Some(d) = &r.diagnostics {
            h.push_str(&format!("<pre>{}</pre>\n", esc(d)));
        }
        h.push_str("<table><tr><th>scene</th><th>reference</th><th>submission</th><th>difference</th><th>result</th></tr>\n");
        for (k, s) in r.scenes.iter().enumerate() {
            let img = |p: &Option<String>| p.as_ref().map_or("–".into(), |p| format!("<img src=\"{}\" alt=\"{}\">", esc(p), esc(p)));
            let score = match (s.mean, s.max_neighbourhood) {
                (Some(m), Some(x)) => format!("mean {m:.2}, max {x}<br>"),
                _ => String::new(),
            };
            h.push_str(&format!(
                "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td class=\"{}\">{}<br>{score}{}</td></tr>\n",
                esc(&s.scene),
                if k < lab.scenes.len() { format!("<img src=\"images/reference-{k}.png\" alt=\"reference\">") } else { "(probes)".into() },
                img(&s.image),
                img(&s.diff),
                esc(&s.status),
                esc(&s.status),
                esc(&s.message)
            ));
        }
        h.push_str("</table>\n");
    }
    h.push_str("</body></html>\n");
    atomic(&out.join("report.html"), h.as_bytes())
}
