//! Every program in `shaders-glsl/` translates; its WGSL, the GLSL handed to naga and its
//! reflection are pinned as insta snapshots in `snapshots/wgsl/`, `snapshots/naga/` and
//! `snapshots/reflect/`; no snapshot there lacks a program;
//! and every emitted WGSL file passes naga's own WGSL front end and validator in this process,
//! and the `naga` and `tint` command-line validators where they are installed (a missing one is
//! skipped with a note, or is a failure when `CI` is set: `glsl_run_tests::installed_tools`).

use glsl_run_front::{Stage, render_text, translate};
use glsl_run_tests::{EXTERNAL_WGSL_VALIDATORS, installed_tools, load, programs, root, run_tool};
use std::collections::BTreeSet;

const BASE: &str = "shaders-glsl";

fn settings(sub: &str) -> insta::Settings {
    let mut s = insta::Settings::clone_current();
    s.set_snapshot_path(root().join("snapshots").join(sub));
    s.set_prepend_module_to_snapshot(false);
    s.set_omit_expression(true);
    s
}

fn ext(stage: Stage) -> &'static str {
    match stage {
        Stage::Vertex => "vert",
        Stage::Fragment => "frag",
    }
}

#[test]
fn lecture_programs_are_all_there() {
    let ids: BTreeSet<String> = programs(BASE).iter().map(|p| p.id(BASE)).collect();
    for want in [
        "lecture/no-lighting",
        "lecture/directional-light",
        "lecture/pvm-red",
        "lecture/multi-light",
        "lecture/lambert",
        "lecture/phong",
        "lecture/blinn-phong",
        "lecture/ambient",
        "lecture/fog-linear",
        "lecture/fog-exp",
        "lecture/fog-exp2",
        "lecture/gouraud",
        "lecture/textured",
    ] {
        assert!(ids.contains(want), "missing {want}");
    }
    let corpus = ids.iter().filter(|i| i.starts_with("corpus/")).count();
    assert!(corpus >= 40, "the corpus has {corpus} programs; at least 40 are expected");
}

#[test]
fn every_program_translates_and_matches_its_snapshots() {
    let mut failures = Vec::new();
    for p in programs(BASE) {
        let (files, stages) = load(&p);
        let t = match translate(&files, &stages) {
            Ok(t) => t,
            Err(f) => {
                failures.push(format!("{}:\n{}", p.id(BASE), render_text(&f.diagnostics, &files)));
                continue;
            }
        };
        let name = p.snapshot_name(BASE);
        for s in &t.stages {
            settings("wgsl").bind(|| insta::assert_snapshot!(format!("{name}.{}", ext(s.stage)), s.wgsl));
            settings("naga").bind(|| insta::assert_snapshot!(format!("{name}.{}", ext(s.stage)), s.naga_glsl));
        }
        let json = serde_json::to_string_pretty(&t.reflection).unwrap_or_default();
        settings("reflect").bind(|| insta::assert_snapshot!(name.clone(), json));
    }
    assert!(failures.is_empty(), "{} programs failed to translate:\n{}", failures.len(), failures.join("\n"));
}

#[test]
fn no_unreferenced_snapshots() {
    let mut expected = BTreeSet::new();
    for p in programs(BASE) {
        let name = p.snapshot_name(BASE);
        for f in &p.files {
            let stage = Stage::from_path(&f.to_string_lossy()).unwrap_or(Stage::Fragment);
            expected.insert(format!("wgsl/{name}.{}.snap", ext(stage)));
            expected.insert(format!("naga/{name}.{}.snap", ext(stage)));
        }
        expected.insert(format!("reflect/{name}.snap"));
    }
    let mut stale = Vec::new();
    for sub in ["wgsl", "naga", "reflect"] {
        let dir = root().join("snapshots").join(sub);
        for e in std::fs::read_dir(&dir).into_iter().flatten().flatten() {
            let n = e.file_name().to_string_lossy().into_owned();
            if n.ends_with(".snap") && !expected.contains(&format!("{sub}/{n}")) {
                stale.push(format!("snapshots/{sub}/{n}"));
            }
        }
    }
    assert!(stale.is_empty(), "snapshots without a program (delete them): {stale:?}");
}

/// What the WGSL is held to in this process: naga's WGSL front end, then its validator with the
/// capabilities the front end validates its own module with
/// (`crates/glsl-run-front/src/pipeline.rs`), so the text round-trips to a module as valid.
fn naga_crate_accepts(wgsl: &str, path: &str) -> Result<(), String> {
    let module = naga::front::wgsl::parse_str(wgsl).map_err(|e| e.emit_to_string_with_path(wgsl, path))?;
    let capabilities = naga::valid::Capabilities::MULTISAMPLED_SHADING;
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), capabilities).validate(&module).map_err(|e| e.emit_to_string_with_path(wgsl, path))?;
    Ok(())
}

#[test]
fn naga_and_tint_accept_every_emitted_wgsl() {
    let out = root().join("target").join("wgsl-check");
    std::fs::create_dir_all(&out).expect("create target/wgsl-check");
    let (validators, mut failures) = installed_tools(&EXTERNAL_WGSL_VALIDATORS, "naga_and_tint_accept_every_emitted_wgsl");
    let mut checked = 0;
    for p in programs(BASE) {
        let (files, stages) = load(&p);
        let Ok(t) = translate(&files, &stages) else { continue };
        for s in &t.stages {
            // `f64` is no WGSL type (wgpu's SHADER_F64 is a native extension that Tint and
            // browsers lack): a stage computing with doubles is held to naga's validator with
            // FLOAT64, as every translation is (`pipeline.rs`).
            if s.uses_double() {
                continue;
            }
            let path = out.join(format!("{}.{}.wgsl", p.snapshot_name(BASE), ext(s.stage)));
            std::fs::write(&path, &s.wgsl).expect("write wgsl");
            let ps = path.to_string_lossy().into_owned();
            if let Err(e) = naga_crate_accepts(&s.wgsl, &ps) {
                failures.push(format!("the naga crate's WGSL front end and validator {ps}:\n{e}"));
            }
            for (tool, args_after_file) in &validators {
                let mut args = vec![ps.as_str()];
                args.extend_from_slice(args_after_file);
                if let Err(e) = run_tool(tool.command, &args) {
                    failures.push(format!("{} {ps}:\n{e}", tool.command));
                }
            }
            checked += 1;
        }
    }
    assert!(checked > 50, "only {checked} WGSL files were checked");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_in_process_validator_refuses_wrong_wgsl() {
    for wrong in ["fn f( {", "fn f() -> f32 { return 1u; }", "@fragment fn main() -> @location(0) vec4<f32> { return undefined_name; }"] {
        assert!(naga_crate_accepts(wrong, "wrong.wgsl").is_err(), "naga accepted {wrong:?}");
    }
    assert_eq!(naga_crate_accepts("@fragment fn main() -> @location(0) vec4<f32> { return vec4<f32>(1.0); }", "right.wgsl"), Ok(()));
}
