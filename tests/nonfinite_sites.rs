//! The sites of `render --check-nonfinite` (`tests/nonfinite/sites/`): one program per kind of
//! site GLSL leaves undefined (`/` and `%` by zero, `normalize`/`length`/`distance` of vectors
//! whose squared length is denormal, zero or overflows, `pow`, `sqrt`, `inversesqrt`, `log`,
//! `log2`, `acos`, `asin`, `exp`, `exp2`, `atan(0, 0)`, `mod(x, 0)`), a vertex-stage site, NaNs
//! hidden by `min()` and `clamp()`, and an infinity that enters a site from an unchecked `*`.
//! Each program's first line names its site (`// site: <expression>`, or `// entered:` where the
//! NaN comes from outside every site); a program with only a fragment (vertex) shader takes
//! `site.vert` (`site.frag`) for the other stage.
//!
//! On Vulkan and on wgpu's GL backend: the site reports, with the same count and first pixel
//! (or vertex) on both, and the checked program draws the plain program's picture bit for bit
//! wherever the program's values are defined (every pixel, in all but `clamp-hides-infinity`,
//! where the driver's clamp() of ±∞ and NaN from 1/0 depends on the code around it).

use glsl_run_front::{Options, SourceFile, Stage, translate, translate_with};
use glsl_run_gpu::{BackendChoice, Gpu};
use glsl_run_render::SiteFinding;
use glsl_run_scene::Scene;
use glsl_run_tests::root;
use std::path::Path;

/// What one backend reported for a program's expected site.
#[derive(Debug, PartialEq)]
struct Seen {
    pixels: usize,
    vertices: usize,
    first_pixel: Option<(u32, u32)>,
    first_vertex: Option<u32>,
    entered_from_outside: usize,
}

struct Expected {
    name: String,
    files: [SourceFile; 2],
    site: String,
    /// The NaN or infinity comes from outside every site and enters this one.
    entered: bool,
}

fn programs(dir: &Path) -> Vec<Expected> {
    let read = |p: &Path| SourceFile::new(p.display().to_string(), std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display())));
    let mut out = Vec::new();
    let mut entries: Vec<_> = std::fs::read_dir(dir).expect("tests/nonfinite/sites").flatten().map(|e| e.path()).collect();
    entries.sort();
    for p in entries {
        let stem = p.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        if stem == "site" {
            continue;
        }
        let text = std::fs::read_to_string(&p).expect("read");
        let first = text.lines().next().unwrap_or("");
        let (site, entered) = match (first.strip_prefix("// site: "), first.strip_prefix("// entered: ")) {
            (Some(s), _) => (s.to_string(), false),
            (_, Some(s)) => (s.to_string(), true),
            _ => panic!("{}: the first line names no site", p.display()),
        };
        let is_vertex = p.extension().is_some_and(|e| e == "vert");
        let vert = if is_vertex { p.clone() } else { dir.join("site.vert") };
        let frag = if is_vertex { dir.join("site.frag") } else { p.clone() };
        out.push(Expected { name: stem, files: [read(&vert), read(&frag)], site, entered });
    }
    out
}

fn check(gpu: &Gpu, e: &Expected, problems: &mut Vec<String>) -> Option<Seen> {
    let stages = [(Stage::Vertex, 0), (Stage::Fragment, 1)];
    let mut scene = Scene::default_scene();
    scene.window.size = [64, 64];
    scene.window.samples = Some(1);
    let plain = translate(&e.files, &stages).unwrap_or_else(|f| panic!("{}: {}", e.name, glsl_run_front::render_text(&f.diagnostics, &e.files)));
    let (picture, _) = glsl_run_render::render(gpu, &plain, &scene, &mut Default::default()).expect("render");
    let checked = translate_with(&e.files, &stages, Options { check_nonfinite: true, ..Default::default() })
        .unwrap_or_else(|f| panic!("{} checked: {}", e.name, glsl_run_front::render_text(&f.diagnostics, &e.files)));
    let nf = glsl_run_render::check_nonfinite(gpu, &checked, &scene, Some(&picture)).expect("check").expect("a float output");
    // Equal bit for bit wherever the program's values are defined: a pixel where a site met
    // its undefined case may differ (a driver may compute an undefined value differently for
    // other code around it, e.g. clamp() of an infinity from 1/0).
    let undefined = |k: usize| {
        nf.sites.iter().filter_map(|f| f.mask.as_ref()).any(|m| {
            let p = &m.data[k * 4..k * 4 + 4];
            p == [255, 0, 0, 255] || p == [255, 140, 0, 255]
        })
    };
    let all_differ = nf.picture.as_ref().map_or(0, |own| own.data.chunks_exact(4).zip(picture.data.chunks_exact(4)).filter(|(a, b)| a != b).count());
    println!("{:<28} {:<8} checked picture: {all_differ} pixels differ from the plain one", e.name, gpu.info.backend);
    if let Some(own) = nf.picture.as_ref().filter(|own| **own != picture) {
        let differ: Vec<(usize, &[u8], &[u8])> = own
            .data
            .chunks_exact(4)
            .zip(picture.data.chunks_exact(4))
            .enumerate()
            .filter(|(k, (a, b))| a != b && !undefined(*k))
            .map(|(k, (a, b))| (k, a, b))
            .collect();
        if !differ.is_empty() {
            problems.push(format!(
                "{} ({}): the checked program's picture differs from the plain program's in {} pixels where every value is defined, e.g. {:?}",
                e.name,
                gpu.info.backend,
                differ.len(),
                differ.first()
            ));
        }
    }
    let found: Option<&SiteFinding> = nf.sites.iter().find(|f| f.site.text == e.site);
    let Some(f) = found else {
        let listed: Vec<&str> = nf.sites.iter().map(|f| f.site.text.as_str()).collect();
        problems.push(format!("{} ({}): no report for `{}`; reported: {listed:?}", e.name, gpu.info.backend, e.site));
        return None;
    };
    if e.entered {
        if f.entered_from_outside == 0 || f.started() {
            problems.push(format!("{} ({}): expected only a NaN/∞ entering `{}`, got {f:?}", e.name, gpu.info.backend, e.site));
        }
    } else {
        if !f.started() {
            problems.push(format!("{} ({}): `{}` reported no start", e.name, gpu.info.backend, e.site));
        }
        // The top of the ranking, and a failing check: its value reaches the colour output,
        // whether or not this driver's min()/clamp() hid the NaN.
        if nf.sites.first().map(|t| &t.site.text) != Some(&e.site) {
            problems.push(format!("{} ({}): `{}` is not ranked first", e.name, gpu.info.backend, e.site));
        }
        if !nf.failed() {
            problems.push(format!("{} ({}): the check does not fail", e.name, gpu.info.backend));
        }
    }
    Some(Seen {
        pixels: f.pixels,
        vertices: f.vertices,
        first_pixel: f.first_pixel,
        first_vertex: f.first_vertex,
        entered_from_outside: f.entered_from_outside,
    })
}

#[test]
fn every_kind_of_site_reports_the_same_on_both_backends() {
    let dir = root().join("tests/nonfinite/sites");
    let list = programs(&dir);
    assert!(list.len() >= 20, "{} programs", list.len());
    let vulkan = Gpu::new(BackendChoice::Vulkan).expect("no Vulkan adapter: install Mesa's lavapipe (apt-get install mesa-vulkan-drivers)");
    let gl = Gpu::new(BackendChoice::Gl).expect("wgpu's GL backend needs OpenGL through EGL (Mesa's libegl-mesa0 and libgl1-mesa-dri)");
    let mut problems = Vec::new();
    for e in &list {
        let v = check(&vulkan, e, &mut problems);
        let g = check(&gl, e, &mut problems);
        if let (Some(v), Some(g)) = (&v, &g)
            && v != g
        {
            problems.push(format!("{}: Vulkan reports {v:?}, GL {g:?}", e.name));
        }
        println!("{:<28} {:?}", e.name, v);
    }
    // See xtask's bench_render: the GL backend's device is kept to the end of the process.
    std::mem::forget(gl);
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}
