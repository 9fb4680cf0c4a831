//! Every `.shader_test` in `tests/shader_tests/` gives the result its name promises: `skip-*`
//! files SKIP (with a reason), `fail-*` files FAIL (they check that failures are caught and
//! reported), every other file PASSes — except `fixme-*` files, where glsl-run knowingly differs
//! from OpenGL: they assert today's result (a `# glsl-run-today: RESULT` line) so the test fails
//! when that behaviour changes. Run on lavapipe when present (CI installs it).

use glsl_run_gpu::{BackendChoice, Gpu};
use glsl_run_shadertest::{Outcome, run_file};
use glsl_run_tests::root;

fn gpu() -> Gpu {
    Gpu::new(BackendChoice::Vulkan)
        .or_else(|_| Gpu::new(BackendChoice::Auto))
        .expect("no graphics adapter: install Mesa's software drivers (apt-get install mesa-vulkan-drivers)")
}

#[test]
fn shader_tests_give_the_expected_results() {
    let dir = root().join("tests/shader_tests");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .expect("tests/shader_tests")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "shader_test"))
        .collect();
    files.sort();
    assert!(files.len() >= 40, "only {} .shader_test files", files.len());
    let g = gpu();
    let mut problems = Vec::new();
    let mut counts = (0, 0, 0);
    for f in &files {
        let name = f.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        let r = run_file(&g, f);
        let text = std::fs::read_to_string(f).unwrap_or_default();
        let today = text.lines().find_map(|l| l.strip_prefix("# glsl-run-today: ")).map(str::trim);
        let want = if name.starts_with("fixme-") {
            match today {
                Some("PASS") => "PASS",
                Some("FAIL") => "FAIL",
                Some("SKIP") => "SKIP",
                _ => {
                    problems.push(format!("{name}: a fixme file needs a `# glsl-run-today: PASS|FAIL|SKIP` line"));
                    continue;
                }
            }
        } else if name.starts_with("skip-") {
            "SKIP"
        } else if name.starts_with("fail-") {
            "FAIL"
        } else {
            "PASS"
        };
        match &r.outcome {
            Outcome::Pass => counts.0 += 1,
            Outcome::Fail(_) => counts.1 += 1,
            Outcome::Skip(_) => counts.2 += 1,
        }
        if r.outcome.word() != want {
            problems.push(format!("{name}: {} {} (expected {want})", r.outcome.word(), r.outcome.reason()));
        }
        if want != "PASS" && r.outcome.word() == want && r.outcome.reason().is_empty() {
            problems.push(format!("{name}: {want} without a reason"));
        }
    }
    eprintln!("{} passed, {} failed, {} skipped on {}", counts.0, counts.1, counts.2, g.info.name);
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}
