//! `LAB.toml`: the reference program, the scenes with their points, the `.shader_test` files,
//! the files a submission must hold, and the thresholds that turn a difference into credit.
//!
//! A lab is written by a teacher but read by a grader that may run on a shared machine, so
//! every path it names is confined to the lab's folder (no absolute paths, no `..`, no symbolic
//! link out of it) and every number is checked to be finite and in range before anything runs.

use crate::error::LabError;
use glsl_run_front::Stage;
use glsl_run_scene::Scene;
use std::path::{Component, Path, PathBuf};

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
    /// `.shader_test` files whose probes must pass, run with the submission's shaders in place
    /// of theirs: a path, or `{ file = "...", points = 2 }`.
    #[serde(default)]
    shader_tests: Vec<ShaderTestEntry>,
    /// The course's own naming conventions (a file or several, relative to the lab), read for
    /// every scene after the scene's own `conventions` and before the shipped ones.
    conventions: Option<glsl_run_scene::OneOrMore>,
}

#[derive(Clone, Debug, serde::Deserialize)]
#[serde(untagged)]
enum ShaderTestEntry {
    Path(PathBuf),
    Table(ShaderTestTable),
}

#[derive(Clone, Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct ShaderTestTable {
    file: PathBuf,
    #[serde(default = "one")]
    points: f64,
}

/// How a picture's difference from the reference becomes credit, in 8-bit steps. Full credit
/// at or below `mean` and `max_neighbourhood`; none at or above `zero_mean` or
/// `zero_max_neighbourhood`; linear in between, the lower of the two credits counting.
#[derive(Clone, Copy, Debug, serde::Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct Thresholds {
    /// Mean difference over all pixels and channels for full credit.
    #[serde(default = "d_mean")]
    pub mean: f64,
    /// Largest difference after a 3×3 neighbourhood minimum for full credit (edge pixels
    /// forgiven).
    #[serde(default = "d_max")]
    pub max_neighbourhood: u8,
    /// Mean difference at which the credit reaches zero.
    #[serde(default = "d_zero_mean")]
    pub zero_mean: f64,
    /// Neighbourhood difference at which the credit reaches zero.
    #[serde(default = "d_zero_max")]
    pub zero_max_neighbourhood: u8,
}

fn d_mean() -> f64 {
    1.0
}
fn d_max() -> u8 {
    16
}
fn d_zero_mean() -> f64 {
    10.0
}
fn d_zero_max() -> u8 {
    192
}
fn one() -> f64 {
    1.0
}

impl Default for Thresholds {
    fn default() -> Self {
        Thresholds { mean: d_mean(), max_neighbourhood: d_max(), zero_mean: d_zero_mean(), zero_max_neighbourhood: d_zero_max() }
    }
}

#[derive(Clone, Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct SceneEntry {
    file: PathBuf,
    /// The scene's points (`weight` is the older name).
    #[serde(default = "one", alias = "weight")]
    points: f64,
}

/// One scene of a lab.
#[derive(Clone, Debug)]
pub struct LabScene {
    /// The file's stem (`front-light`).
    pub name: String,
    pub scene: Scene,
    pub points: f64,
}

/// One `.shader_test` of a lab.
#[derive(Clone, Debug)]
pub struct LabTest {
    /// The path as the lab names it (`tests/head-on.shader_test`).
    pub name: String,
    pub text: String,
    pub points: f64,
    /// `probe` commands in its `[test]` section (at least one).
    pub probes: usize,
}

/// A loaded, checked lab.
#[derive(Clone, Debug)]
pub struct Lab {
    pub name: String,
    pub path: PathBuf,
    /// The lab's folder, canonical: every path of the lab lies inside it.
    pub folder: PathBuf,
    /// The reference program's stem (`reference/blinn-phong`, canonical).
    pub reference: PathBuf,
    /// The files a submission must hold, each with the stage its name says.
    pub files: Vec<(String, Stage)>,
    pub thresholds: Thresholds,
    pub scenes: Vec<LabScene>,
    pub shader_tests: Vec<LabTest>,
}

/// Largest window a lab may set (the graders render every submission at it).
pub const MAX_LAB_SIZE: u32 = 4096;
/// Most scenes, `.shader_test` files and required files a lab may name.
const MAX_SCENES: usize = 32;
const MAX_TESTS: usize = 64;
const MAX_FILES: usize = 8;
/// Most points one item may carry.
const MAX_POINTS: f64 = 1000.0;
/// Largest `.shader_test` file.
const MAX_TEST_BYTES: u64 = 1 << 20;

impl Lab {
    pub fn load(path: &Path) -> Result<Lab, LabError> {
        let invalid = |message: String| LabError::Invalid { path: path.to_path_buf(), message };
        let text = read_limited(path, 1 << 20)?;
        let f: LabFile = toml::from_str(&text).map_err(|e| invalid(e.to_string().trim_end().to_string()))?;
        let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
        let folder = dir.canonicalize().map_err(|e| LabError::Io { path: dir.to_path_buf(), source: e })?;
        let lab = &f.lab;
        if lab.name.trim().is_empty() || lab.name.chars().count() > 200 {
            return Err(invalid("`lab.name` must be 1 to 200 characters".into()));
        }
        if f.scenes.is_empty() || f.scenes.len() > MAX_SCENES {
            return Err(invalid(format!("a lab needs 1 to {MAX_SCENES} [[scene]] tables, it has {}", f.scenes.len())));
        }
        if lab.shader_tests.len() > MAX_TESTS {
            return Err(invalid(format!("`lab.shader_tests` may name at most {MAX_TESTS} files")));
        }
        if lab.files.is_empty() || lab.files.len() > MAX_FILES {
            return Err(invalid(format!("`lab.files` must name 1 to {MAX_FILES} files")));
        }
        let mut files = Vec::new();
        for name in &lab.files {
            if !is_plain_file_name(name) {
                return Err(invalid(format!("`lab.files`: `{name}` must be a plain file name (no folder, not hidden)")));
            }
            let stage = Stage::from_path(name).ok_or_else(|| invalid(format!("`lab.files`: `{name}` is not a shader file name (.vert, .frag, ...)")))?;
            if files.iter().any(|(n, _): &(String, Stage)| n.eq_ignore_ascii_case(name)) {
                return Err(invalid(format!("`lab.files` names `{name}` twice")));
            }
            files.push((name.clone(), stage));
        }
        for st in Stage::ALL {
            if files.iter().filter(|(_, s)| *s == st).count() != 1 {
                return Err(invalid(format!("`lab.files` must name exactly one {st} shader")));
            }
        }
        if let Some([w, h]) = lab.size
            && (!(1..=MAX_LAB_SIZE).contains(&w) || !(1..=MAX_LAB_SIZE).contains(&h))
        {
            return Err(invalid(format!("`lab.size` must be 1 to {MAX_LAB_SIZE} in each direction, it is [{w}, {h}]")));
        }
        check_thresholds(&f.thresholds).map_err(|m| invalid(format!("[thresholds]: {m}")))?;
        let reference_dir = confine(&folder, lab.reference.parent().unwrap_or(Path::new("")), "lab.reference").map_err(invalid)?;
        let stem = lab.reference.file_name().ok_or_else(|| invalid("`lab.reference` names no program".into()))?;
        let reference = reference_dir.join(stem);
        for (_, st) in &files {
            let p = reference_file(&reference, *st);
            confine(&folder, p.strip_prefix(&folder).unwrap_or(&p), "lab.reference").map_err(invalid)?;
        }
        let mut course_conventions = Vec::new();
        for rel in lab.conventions.as_ref().map(glsl_run_scene::OneOrMore::paths).unwrap_or_default() {
            let p = confine(&folder, rel, "lab.conventions").map_err(invalid)?;
            let family = glsl_run_scene::Family::load(&p).map_err(|e| invalid(format!("`lab.conventions` = \"{}\": {e}", rel.display())))?;
            course_conventions.push(family);
        }
        let mut scenes = Vec::new();
        for s in &f.scenes {
            let p = confine(&folder, &s.file, "scene.file").map_err(invalid)?;
            let mut scene = Scene::load(&p).map_err(|e| invalid(e.to_string()))?;
            scene.conventions_loaded.extend(course_conventions.iter().cloned());
            if let Some(size) = lab.size {
                scene.window.size = size;
            }
            let name = s.file.file_stem().map_or("scene".into(), |n| n.to_string_lossy().into_owned());
            let [w, h] = scene.window.size;
            if w > MAX_LAB_SIZE || h > MAX_LAB_SIZE {
                return Err(invalid(format!("scene `{name}`: the window is {w}×{h}; a lab renders at most {MAX_LAB_SIZE}×{MAX_LAB_SIZE}")));
            }
            check_points(s.points).map_err(|m| invalid(format!("scene `{name}`: {m}")))?;
            // The files a scene reads (textures, a mesh) are the lab's too.
            for used in scene.textures.iter().filter_map(|t| t.path.as_ref()).chain(scene.mesh.path.as_ref()) {
                let resolved = scene.resolve(used);
                let relative = resolved.strip_prefix(&folder).map(Path::to_path_buf).unwrap_or(resolved.clone());
                let inside = resolved.canonicalize().ok().is_some_and(|c| c.starts_with(&folder));
                if !inside || relative.is_absolute() {
                    return Err(invalid(format!("scene `{name}` reads {}, which is outside the lab folder", used.display())));
                }
            }
            if scenes.iter().any(|o: &LabScene| o.name == name) {
                return Err(invalid(format!("two scenes are named `{name}`: give the files different names")));
            }
            scenes.push(LabScene { name, scene, points: s.points });
        }
        let mut shader_tests = Vec::new();
        for t in &lab.shader_tests {
            let (file, points) = match t {
                ShaderTestEntry::Path(p) => (p, 1.0),
                ShaderTestEntry::Table(t) => (&t.file, t.points),
            };
            let p = confine(&folder, file, "lab.shader_tests").map_err(invalid)?;
            let name = file.display().to_string();
            check_points(points).map_err(|m| invalid(format!("`{name}`: {m}")))?;
            let text = read_limited(&p, MAX_TEST_BYTES)?;
            let probes = glsl_run_shadertest::probe_count(&text);
            if probes == 0 {
                return Err(invalid(format!("`{name}` has no `probe` command in a [test] section: it could not fail")));
            }
            shader_tests.push(LabTest { name, text, points, probes });
        }
        let total: f64 = scenes.iter().map(|s| s.points).chain(shader_tests.iter().map(|t| t.points)).sum();
        if total <= 0.0 {
            return Err(invalid("the scenes and tests carry no points".into()));
        }
        Ok(Lab { name: lab.name.clone(), path: path.to_path_buf(), folder, reference, files, thresholds: f.thresholds, scenes, shader_tests })
    }

    /// Points of every item together.
    pub fn max_points(&self) -> f64 {
        self.scenes.iter().map(|s| s.points).sum::<f64>() + self.shader_tests.iter().map(|t| t.points).sum::<f64>()
    }

    /// The reference program's files, by stage.
    pub fn reference_files(&self) -> Vec<(Stage, PathBuf)> {
        Stage::ALL.iter().map(|st| (*st, reference_file(&self.reference, *st))).collect()
    }
}

fn reference_file(stem: &Path, stage: Stage) -> PathBuf {
    let ext = match stage {
        Stage::Vertex => "vert",
        Stage::Fragment => "frag",
    };
    PathBuf::from(format!("{}.{ext}", stem.display()))
}

fn check_points(p: f64) -> Result<(), String> {
    if p.is_finite() && (0.0..=MAX_POINTS).contains(&p) { Ok(()) } else { Err(format!("points must be a number from 0 to {MAX_POINTS}, it is {p}")) }
}

fn check_thresholds(t: &Thresholds) -> Result<(), String> {
    if !(t.mean.is_finite() && (0.0..=255.0).contains(&t.mean)) {
        return Err(format!("`mean` must be a number from 0 to 255, it is {}", t.mean));
    }
    if !(t.zero_mean.is_finite() && (t.mean..=255.0).contains(&t.zero_mean)) {
        return Err(format!("`zero_mean` must be a number from `mean` ({}) to 255, it is {}", t.mean, t.zero_mean));
    }
    if t.zero_max_neighbourhood < t.max_neighbourhood {
        return Err(format!("`zero_max_neighbourhood` ({}) must not be below `max_neighbourhood` ({})", t.zero_max_neighbourhood, t.max_neighbourhood));
    }
    Ok(())
}

/// A name a submission's file may have: one path component, not hidden, no NUL.
fn is_plain_file_name(name: &str) -> bool {
    !name.is_empty() && !name.starts_with('.') && !name.contains(['/', '\\', '\0']) && name.len() <= 255
}

/// `relative` inside `folder` (canonical): refused when absolute, when it climbs out with `..`,
/// or when it resolves (through symbolic links) to a place outside the folder.
fn confine(folder: &Path, relative: &Path, key: &str) -> Result<PathBuf, String> {
    if relative.is_absolute() || relative.components().any(|c| !matches!(c, Component::Normal(_) | Component::CurDir)) {
        return Err(format!("`{key}`: `{}` is outside the lab folder (use a path inside it, without `..`)", relative.display()));
    }
    let joined = folder.join(relative);
    let canonical = joined.canonicalize().map_err(|e| format!("`{key}`: {}: {e}", joined.display()))?;
    if !canonical.starts_with(folder) {
        return Err(format!("`{key}`: `{}` leads outside the lab folder (a symbolic link?)", relative.display()));
    }
    Ok(canonical)
}

/// A file of the lab read as text, refused when larger than `limit` before it is read.
pub(crate) fn read_limited(path: &Path, limit: u64) -> Result<String, LabError> {
    use std::io::Read;
    let io = |e| LabError::Io { path: path.to_path_buf(), source: e };
    let file = std::fs::File::open(path).map_err(io)?;
    let meta = file.metadata().map_err(io)?;
    if !meta.is_file() {
        return Err(LabError::Invalid { path: path.to_path_buf(), message: "not a regular file".into() });
    }
    if meta.len() > limit {
        return Err(LabError::Invalid { path: path.to_path_buf(), message: format!("{} bytes; the limit is {limit}", meta.len()) });
    }
    let mut bytes = Vec::new();
    file.take(limit + 1).read_to_end(&mut bytes).map_err(io)?;
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}
