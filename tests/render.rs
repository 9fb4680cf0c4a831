//! The lecture programs rendered on their scenes equal the reference images in
//! `snapshots/render/` (written by `cargo xtask bless-render`; CI never writes them).
//!
//! Tolerance: after taking, at each pixel, the minimum difference over its 3×3 neighbourhood,
//! no channel may differ by more than 2 steps of 255, and the mean difference must stay under
//! 0.5 steps. The references come from lavapipe; another driver (llvmpipe through GL, a real
//! GPU) rounds the lighting arithmetic differently by 1–2 steps and may rasterize edge pixels
//! differently, which the neighbourhood minimum removes. A real change (a wrong uniform, a
//! formula, a convention) moves whole regions by much more. A failing comparison writes the
//! actual image and a difference heat map under `target/render-test/`.

use glsl_run_gpu::{BackendChoice, Gpu};
use glsl_run_image::{Image, compare, heat_map};
use glsl_run_render::reference;
use glsl_run_tests::root;

const MAX_NEIGHBOURHOOD: u8 = 2;
const MAX_MEAN: f64 = 0.5;

fn gpu() -> Gpu {
    // CI installs lavapipe; the references were rendered on it.
    Gpu::new(BackendChoice::Vulkan)
        .or_else(|_| Gpu::new(BackendChoice::Auto))
        .expect("no graphics adapter: install Mesa's software drivers (apt-get install mesa-vulkan-drivers)")
}

#[test]
fn lecture_programs_render_like_their_references() {
    let root = root();
    let g = gpu();
    let out = root.join("target/render-test");
    let mut problems = Vec::new();
    let programs = reference::programs(&root);
    assert!(programs.len() >= 13, "{programs:?}");
    for p in &programs {
        let actual = match reference::render_program(&g, &root, p) {
            Ok(i) => i,
            Err(e) => {
                problems.push(format!("{p}: {e}"));
                continue;
            }
        };
        let ref_path = root.join(format!("snapshots/render/{p}.png"));
        let expected = match Image::read_png(&ref_path) {
            Ok(i) => i,
            Err(e) => {
                problems.push(format!("{p}: {e} (run `cargo xtask bless-render`)"));
                continue;
            }
        };
        let d = compare(&expected, &actual);
        let ok = d.is_some_and(|d| d.max_neighbourhood <= MAX_NEIGHBOURHOOD && d.mean <= MAX_MEAN);
        if !ok {
            let _ = std::fs::create_dir_all(&out);
            let _ = actual.write_png(&out.join(format!("{p}.actual.png")));
            if let Some(h) = heat_map(&expected, &actual, 16) {
                let _ = h.write_png(&out.join(format!("{p}.diff.png")));
            }
            problems.push(format!("{p} on {}: {d:?} (see target/render-test/{p}.actual.png and .diff.png)", g.info.name));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn no_reference_without_a_program() {
    let root = root();
    let programs = reference::programs(&root);
    let stale: Vec<String> = std::fs::read_dir(root.join("snapshots/render"))
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".png") && !programs.iter().any(|p| format!("{p}.png") == *n))
        .collect();
    assert!(stale.is_empty(), "reference images without a lecture program: {stale:?}");
}
