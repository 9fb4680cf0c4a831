//! The reports of a grading run, written into its staging folder (see `folder.rs`):
//! `report.html` (every student, for the teaching assistant), `feedback/<id>.html` (one page per
//! student with only their own data, pictures embedded, to hand out), `results.json`,
//! `results.csv` (one row per student and item), `totals.csv` (one row per student), and
//! Gradescope's `results.json` for one submission.
//!
//! HTML comes from minijinja templates with escaping on; CSV from the `csv` crate, with text
//! cells that a spreadsheet would run as a formula (`=`, `+`, `-`, `@`, tab, CR first)
//! prefixed with `'`.

use crate::error::ReportError;
use crate::lab::Lab;
use crate::result::{ItemKind, Status, SubmissionResult};
use base64::Engine;
use minijinja::value::Serde;
use std::path::Path;

const REPORT_TEMPLATE: &str = include_str!("../templates/report.html");
const FEEDBACK_TEMPLATE: &str = include_str!("../templates/feedback.html");

fn templates() -> Result<minijinja::Environment<'static>, minijinja::Error> {
    let mut env = minijinja::Environment::new();
    env.add_template("report.html", REPORT_TEMPLATE)?;
    env.add_template("feedback.html", FEEDBACK_TEMPLATE)?;
    Ok(env)
}

fn template_error(path: &Path) -> impl FnOnce(minijinja::Error) -> ReportError + '_ {
    move |e| ReportError::Unusable { path: path.to_path_buf(), message: format!("report template: {e}") }
}

fn write(path: &Path, bytes: &[u8]) -> Result<(), ReportError> {
    glsl_run_image::write_atomic(path, bytes).map_err(ReportError::io(path))
}

/// A text cell as a spreadsheet will not run it.
pub fn neutralize(cell: &str) -> String {
    if cell.starts_with(['=', '+', '-', '@', '\t', '\r']) { format!("'{cell}") } else { cell.to_string() }
}

/// What the page explains for each status.
fn status_legend() -> Vec<(&'static str, &'static str)> {
    Status::ALL
        .iter()
        .map(|s| {
            (
                s.word(),
                match s {
                    Status::Pass => "full credit",
                    Status::Partial => "some credit: close to the reference, or some probes pass",
                    Status::Fail => "no credit: far from the reference, NaN or infinity, or no probe passes",
                    Status::CompileError => "a shader does not compile",
                    Status::RenderError => "compiles, but does not draw",
                    Status::MissingFiles => "a file the lab needs is missing, or more than one file could be it",
                    Status::RefusedSymlink => "a symbolic link (never followed)",
                    Status::RefusedFolder => "a folder where a file was expected",
                    Status::RefusedFifo => "a named pipe",
                    Status::RefusedSocket => "a socket",
                    Status::RefusedDevice => "a device",
                    Status::RefusedFile => "a file that is not a .zip, where a folder was expected",
                    Status::RefusedTooLarge => "over the size limit",
                    Status::RefusedZip => "an unreadable or unsafe .zip",
                    Status::Unreadable => "could not be read",
                    Status::Timeout => "ran past the time limit",
                    Status::OutOfMemory => "ran past the memory limit",
                    Status::Crash => "the worker ended without a result",
                },
            )
        })
        .collect()
}

/// The heat-map scale as a picture (the same colours as the maps) and its ticks.
fn legend(lab: &Lab) -> (String, Vec<(f64, String)>) {
    let scale = lab.thresholds.zero_max_neighbourhood.max(1);
    let bar = glsl_run_image::heat_legend(256, 12, scale);
    let uri = bar.encode_png().map(|b| data_uri(&b)).unwrap_or_default();
    let t = &lab.thresholds;
    let ticks = vec![
        (0.0, "0".to_string()),
        (100.0 * f64::from(t.max_neighbourhood) / f64::from(scale), format!("{} (full credit up to here)", t.max_neighbourhood)),
        (100.0, format!("{scale}+ steps (no credit)")),
    ];
    (uri, ticks)
}

fn data_uri(png: &[u8]) -> String {
    format!("data:image/png;base64,{}", base64::engine::general_purpose::STANDARD.encode(png))
}

/// Writes every report of a run into `dir` (the staging folder, its pictures already in
/// `images/`).
pub fn write_reports(dir: &Path, lab: &Lab, results: &[SubmissionResult]) -> Result<(), ReportError> {
    let json = serde_json::json!({ "lab": lab.name, "thresholds": lab.thresholds, "max_points": lab.max_points(), "submissions": results });
    write(&dir.join("results.json"), format!("{json:#}\n").as_bytes())?;
    write(&dir.join("results.csv"), &items_csv(results).map_err(|e| ReportError::Unusable { path: dir.join("results.csv"), message: e })?)?;
    write(&dir.join("totals.csv"), &totals_csv(results).map_err(|e| ReportError::Unusable { path: dir.join("totals.csv"), message: e })?)?;
    let env = templates().map_err(template_error(dir))?;
    let (legend_uri, ticks) = legend(lab);
    let items: Vec<serde_json::Value> = lab
        .scenes
        .iter()
        .map(|s| serde_json::json!({ "name": s.name, "kind": "scene", "points": s.points }))
        .chain(lab.shader_tests.iter().map(|t| serde_json::json!({ "name": t.name, "kind": "shader-test", "points": t.points })))
        .collect();
    let path = dir.join("report.html");
    let html = env
        .get_template("report.html")
        .and_then(|t| {
            t.render(minijinja::context! {
                lab => &lab.name, thresholds => Serde(lab.thresholds), max_points => lab.max_points(), items => Serde(&items),
                scenes => lab.scenes.len(), submissions => Serde(results), legend => &legend_uri, ticks => Serde(&ticks), statuses => Serde(status_legend()),
            })
        })
        .map_err(template_error(&path))?;
    write(&path, html.as_bytes())?;
    for r in results {
        let path = dir.join("feedback").join(format!("{}.html", r.id));
        let html = feedback_page(&env, dir, lab, r, &legend_uri, &ticks).map_err(template_error(&path))?;
        write(&path, html.as_bytes())?;
    }
    Ok(())
}

/// One student's page: only their result, the pictures inside the page.
fn feedback_page(
    env: &minijinja::Environment<'_>,
    dir: &Path,
    lab: &Lab,
    r: &SubmissionResult,
    legend: &str,
    ticks: &[(f64, String)],
) -> Result<String, minijinja::Error> {
    let embed = |rel: &Option<String>| -> Option<String> { rel.as_ref().and_then(|p| std::fs::read(dir.join(p)).ok()).map(|b| data_uri(&b)) };
    let scenes: Vec<serde_json::Value> = r
        .items
        .iter()
        .map(|i| {
            let k = lab.scenes.iter().position(|s| s.name == i.name && i.kind == ItemKind::Scene);
            let reference = k.and_then(|k| embed(&Some(format!("images/reference-{k}.png"))));
            let size = k.map(|k| lab.scenes[k].scene.window.size).unwrap_or([1, 1]);
            let bx = i.error_box.map(|[x, y, w, h]| {
                let (fw, fh) = (f64::from(size[0].max(1)), f64::from(size[1].max(1)));
                serde_json::json!({ "left": 100.0 * f64::from(x) / fw, "top": 100.0 * f64::from(y) / fh, "width": 100.0 * f64::from(w) / fw, "height": 100.0 * f64::from(h) / fh })
            });
            serde_json::json!({
                "item": i, "reference": reference, "image": embed(&i.image), "diff": embed(&i.diff), "mask": embed(&i.mask), "box": bx,
            })
        })
        .collect();
    env.get_template("feedback.html")?.render(minijinja::context! {
        lab => &lab.name, thresholds => Serde(lab.thresholds), result => Serde(r), items => Serde(&scenes), legend => legend, ticks => Serde(ticks),
    })
}

fn items_csv(results: &[SubmissionResult]) -> Result<Vec<u8>, String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let e = |e: csv::Error| e.to_string();
    w.write_record([
        "id",
        "student",
        "item",
        "kind",
        "status",
        "credit",
        "points",
        "max_points",
        "mean",
        "max_neighbourhood",
        "nonfinite_pixels",
        "probes_passed",
        "probes",
        "message",
    ])
    .map_err(e)?;
    for r in results {
        for i in &r.items {
            let kind = match i.kind {
                ItemKind::Scene => "scene",
                ItemKind::ShaderTest => "shader-test",
            };
            w.write_record([
                r.id.clone(),
                neutralize(&r.student),
                neutralize(&i.name),
                kind.to_string(),
                i.status.word().to_string(),
                format!("{:.3}", i.credit),
                format!("{:.3}", i.points),
                format!("{}", i.max_points),
                i.mean.map_or(String::new(), |m| format!("{m:.3}")),
                i.max_neighbourhood.map_or(String::new(), |m| m.to_string()),
                i.nonfinite_pixels.map_or(String::new(), |m| m.to_string()),
                i.probes.map_or(String::new(), |p| p.0.to_string()),
                i.probes.map_or(String::new(), |p| p.1.to_string()),
                neutralize(&i.message),
            ])
            .map_err(e)?;
        }
    }
    w.into_inner().map_err(|e| e.to_string())
}

fn totals_csv(results: &[SubmissionResult]) -> Result<Vec<u8>, String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let e = |e: csv::Error| e.to_string();
    w.write_record(["id", "student", "status", "points", "max_points", "percent"]).map_err(e)?;
    for r in results {
        w.write_record([
            r.id.clone(),
            neutralize(&r.student),
            r.status.word().to_string(),
            format!("{:.3}", r.points),
            format!("{}", r.max_points),
            format!("{:.1}", 100.0 * r.score),
        ])
        .map_err(e)?;
    }
    w.into_inner().map_err(|e| e.to_string())
}

/// Gradescope's autograder result for one submission
/// (`{"score", "output", "tests": [{"name", "score", "max_score", "status", "output", "visibility"}]}`).
pub fn gradescope(lab: &Lab, r: &SubmissionResult) -> serde_json::Value {
    let tests: Vec<serde_json::Value> = r
        .items
        .iter()
        .map(|i| {
            let mut output = i.message.clone();
            if let (Some(m), Some(x)) = (i.mean, i.max_neighbourhood) {
                output = format!("mean difference {m:.2}, max {x} after the 3×3 neighbourhood. {output}");
            }
            if let Some((p, n)) = i.probes {
                output = format!("{p} of {n} probes pass. {output}");
            }
            serde_json::json!({
                "name": format!("{} ({})", i.name, if i.kind == ItemKind::Scene { "scene" } else { "shader test" }),
                "score": round3(i.points),
                "max_score": i.max_points,
                "status": if i.status == Status::Pass { "passed" } else { "failed" },
                "output": output.trim(),
                "visibility": "visible",
            })
        })
        .collect();
    let mut output = format!("{}: {} ({:.1} of {} points)", lab.name, r.status.word(), r.points, r.max_points);
    for m in &r.matched {
        output.push_str(&format!("\nfound {m}"));
    }
    if let Some(d) = &r.diagnostics {
        output.push_str("\n\n");
        output.push_str(d);
    }
    if let Some(site) = &r.nonfinite_site {
        output.push_str("\n\nwhere the NaN or infinity starts:\n");
        output.push_str(site);
    }
    if !r.suspects.is_empty() {
        output.push_str(if r.nonfinite_site.is_some() { "\n\nother places where one started:\n" } else { "\n\nwhere the NaN or infinity may come from:\n" });
        output.push_str(&r.suspects.join("\n"));
    }
    serde_json::json!({ "score": round3(r.points), "output": output, "tests": tests, "visibility": "visible", "stdout_visibility": "hidden" })
}

fn round3(x: f64) -> f64 {
    (x * 1000.0).round() / 1000.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formula_cells_are_neutralized() {
        assert_eq!(neutralize("=HYPERLINK(\"http://x\",\"y\")"), "'=HYPERLINK(\"http://x\",\"y\")");
        assert_eq!(neutralize("+1"), "'+1");
        assert_eq!(neutralize("-2"), "'-2");
        assert_eq!(neutralize("@SUM(A1)"), "'@SUM(A1)");
        assert_eq!(neutralize("\tx"), "'\tx");
        assert_eq!(neutralize("alice"), "alice");
    }
}
