//! Grading one submission in this process: its files read safely, translated (compile errors
//! at the student's line:column), drawn on every scene and compared with the reference's
//! pictures, checked for NaN and ∞, and run through the lab's `.shader_test` files with its
//! shaders in place of theirs. The CLI runs this in a child process per submission.

use crate::error::ReportError;
use crate::lab::Lab;
use crate::result::{ItemKind, ItemResult, Status, SubmissionResult, picture_credit};
use crate::submission::{self, Entry};
use glsl_run_front::{Diagnostic, SourceFile, Stage, translate, translate_with};
use glsl_run_gpu::Gpu;
use glsl_run_image::{Image, compare};
use std::path::Path;
use std::time::Instant;

/// Diagnostics shown per submission; the rest are counted.
pub const MAX_SHOWN_DIAGNOSTICS: usize = 20;
/// Longest message kept per item.
const MAX_MESSAGE_CHARS: usize = 2000;

/// The rendered diagnostics, the first [`MAX_SHOWN_DIAGNOSTICS`] of them and a count of the rest.
pub fn shown_diagnostics(diags: &[Diagnostic], files: &[SourceFile]) -> String {
    let mut text = glsl_run_front::render_text(&diags[..diags.len().min(MAX_SHOWN_DIAGNOSTICS)], files);
    if diags.len() > MAX_SHOWN_DIAGNOSTICS {
        text.push_str(&format!("… and {} more diagnostics\n", diags.len() - MAX_SHOWN_DIAGNOSTICS));
    }
    text
}

fn short(message: String) -> String {
    if message.chars().count() <= MAX_MESSAGE_CHARS {
        return message;
    }
    let mut s: String = message.chars().take(MAX_MESSAGE_CHARS).collect();
    s.push('…');
    s
}

/// The first error as `file:line:col: message`.
fn first_error(diags: &[Diagnostic], files: &[SourceFile]) -> String {
    diags
        .iter()
        .find(|d| d.is_error())
        .map(|d| match d.position(files) {
            Some((f, l, c)) => format!("{}:{l}:{c}: {}", files[f].name, d.message),
            None => d.message.clone(),
        })
        .unwrap_or_else(|| "does not compile".into())
}

/// Grades `entry`; pictures go into `images` (the run's report folder's `images/`), named
/// after `id`. An error is the report folder's (the grader's), never the student's.
pub fn grade(gpu: &Gpu, lab: &Lab, references: &[Image], entry: &Entry, images: &Path, id: &str) -> Result<SubmissionResult, ReportError> {
    let student = entry.name.clone();
    let required: Vec<String> = lab.files.iter().map(|(n, _)| n.clone()).collect();
    let (files, matched) = match submission::read(entry, &required) {
        submission::Submitted::Files { files, matched } => (files, matched),
        submission::Submitted::Refused { status, message } => return Ok(SubmissionResult::whole(lab, id, &student, status, &short(message), None)),
    };
    let stages: Vec<(Stage, usize)> = lab.files.iter().enumerate().map(|(i, (_, st))| (*st, i)).collect();
    let mut timings: Vec<(String, f64)> = Vec::new();
    let t0 = Instant::now();
    let translated = translate(&files, &stages);
    let checked = translate_with(&files, &stages, glsl_run_front::Options { check_nonfinite: true, ..Default::default() });
    timings.push(("translate".into(), t0.elapsed().as_secs_f64()));
    let (t, checked) = match (translated, checked) {
        (Ok(t), Ok(c)) => (t, c),
        (Err(f), _) | (_, Err(f)) => {
            let text = shown_diagnostics(&f.diagnostics, &files);
            let mut r = SubmissionResult::whole(lab, id, &student, Status::CompileError, &short(first_error(&f.diagnostics, &files)), Some(text));
            r.matched = matched;
            return Ok(r);
        }
    };
    // One program each for every scene: their pipelines are compiled once.
    let s = Instant::now();
    let on_device = glsl_run_gpu::Program::new(gpu, &t).map(std::sync::Arc::new);
    let checked_on_device = glsl_run_gpu::Program::new(gpu, &checked).map(std::sync::Arc::new);
    timings.push(("pipeline and upload".into(), s.elapsed().as_secs_f64()));
    let mut items = Vec::new();
    let mut any_nonfinite = false;
    // The sites where a NaN or an infinity started, over the scenes: (pixels, line).
    let mut started_sites: Vec<(usize, String)> = Vec::new();
    let (mut nonfinite_time, mut diff_time) = (0.0, 0.0);
    for (k, (scene, reference)) in lab.scenes.iter().zip(references).enumerate() {
        let mut item = ItemResult {
            name: scene.name.clone(),
            kind: ItemKind::Scene,
            status: Status::RenderError,
            credit: 0.0,
            points: 0.0,
            max_points: scene.points,
            mean: None,
            max_neighbourhood: None,
            nonfinite_pixels: None,
            probes: None,
            message: String::new(),
            image: None,
            diff: None,
            mask: None,
            error_box: None,
        };
        let mut steps = glsl_run_render::Steps::default();
        let rendered = match &on_device {
            Ok(p) => glsl_run_render::render_program(gpu, p.clone(), &scene.scene, &mut steps),
            Err(e) => Err(glsl_run_render::RenderError::Gpu(e.clone())),
        };
        for (n, d) in &steps.0 {
            match timings.iter_mut().find(|(m, _)| m == n) {
                Some(e) => e.1 += d.as_secs_f64(),
                None => timings.push((n.to_string(), d.as_secs_f64())),
            }
        }
        let img = match rendered {
            Ok((img, _)) => img,
            Err(e) => {
                // Running out of device memory is the worker's limit, not the student's mistake.
                if matches!(e, glsl_run_render::RenderError::Gpu(glsl_run_gpu::GpuError::OutOfMemory { .. })) {
                    item.status = Status::OutOfMemory;
                }
                item.message = short(e.to_string());
                items.push(item);
                continue;
            }
        };
        let s = Instant::now();
        let nonfinite =
            checked_on_device.as_ref().ok().and_then(|p| glsl_run_render::check_nonfinite_program(gpu, p.clone(), &scene.scene, Some(&img)).ok().flatten());
        nonfinite_time += s.elapsed().as_secs_f64();
        let s = Instant::now();
        let Some(d) = compare(reference, &img) else {
            item.message = "the picture has another size than the reference's".into();
            items.push(item);
            continue;
        };
        let bad_pixels = nonfinite.as_ref().map_or(0, |n| n.nan + n.inf);
        if let Some(n) = nonfinite.as_ref().filter(|n| n.failed()) {
            for f in n.sites.iter().filter(|f| f.started() && f.site.reaches_output) {
                let line = site_line(f);
                match started_sites.iter_mut().find(|(_, l)| *l == line) {
                    Some(entry) => entry.0 += f.pixels + f.vertices,
                    None => started_sites.push((f.pixels + f.vertices, line)),
                }
            }
        }
        let file = format!("{id}-{k}.png");
        write_png(&img, images, &file)?;
        item.image = Some(format!("images/{file}"));
        let th = &lab.thresholds;
        if let Some(h) = glsl_run_image::heat_map(reference, &img, th.zero_max_neighbourhood.max(1)) {
            let dfile = format!("{id}-{k}.diff.png");
            write_png(&h, images, &dfile)?;
            item.diff = Some(format!("images/{dfile}"));
        }
        if bad_pixels > 0
            && let Some(n) = &nonfinite
        {
            any_nonfinite = true;
            let mfile = format!("{id}-{k}.nonfinite.png");
            write_png(&n.mask, images, &mfile)?;
            item.mask = Some(format!("images/{mfile}"));
        }
        item.credit = picture_credit(th, d.mean, d.max_neighbourhood, bad_pixels);
        item.points = item.credit * scene.points;
        item.status = Status::for_credit(item.credit);
        // The box is shown where credit was lost.
        if item.status != Status::Pass {
            item.error_box = glsl_run_image::largest_difference(reference, &img);
        }
        diff_time += s.elapsed().as_secs_f64();
        item.mean = Some(d.mean);
        item.max_neighbourhood = Some(d.max_neighbourhood);
        item.nonfinite_pixels = Some(bad_pixels);
        item.message = if bad_pixels > 0 {
            format!("{bad_pixels} pixels wrote a NaN or an infinity")
        } else if item.status == Status::Pass {
            String::new()
        } else {
            format!(
                "differs from the reference: mean {:.2}, max {} after the 3×3 neighbourhood (full credit up to {:.2} and {}, none from {:.2} or {})",
                d.mean, d.max_neighbourhood, th.mean, th.max_neighbourhood, th.zero_mean, th.zero_max_neighbourhood
            )
        };
        items.push(item);
    }
    let s = Instant::now();
    let vertex = stages.iter().find(|(st, _)| *st == Stage::Vertex).map(|(_, i)| files[*i].clone());
    let fragment = stages.iter().find(|(st, _)| *st == Stage::Fragment).map(|(_, i)| files[*i].clone());
    let shaders = glsl_run_shadertest::Shaders { vertex, fragment, check_nonfinite: false };
    for test in &lab.shader_tests {
        let r = glsl_run_shadertest::run_text_with(gpu, &test.name, &test.text, &shaders);
        let passed = r.probes_passed.min(test.probes);
        let pass = matches!(r.outcome, glsl_run_shadertest::Outcome::Pass);
        let credit = if pass { 1.0 } else { passed as f64 / test.probes as f64 };
        items.push(ItemResult {
            name: test.name.clone(),
            kind: ItemKind::ShaderTest,
            status: Status::for_credit(credit),
            credit,
            points: credit * test.points,
            max_points: test.points,
            mean: None,
            max_neighbourhood: None,
            nonfinite_pixels: None,
            probes: Some((if pass { test.probes } else { passed }, test.probes)),
            message: if pass { String::new() } else { short(format!("{}: {}", r.outcome.word(), r.outcome.reason())) },
            image: None,
            diff: None,
            mask: None,
            error_box: None,
        });
    }
    timings.push((".shader_test files".into(), s.elapsed().as_secs_f64()));
    timings.push(("non-finite check".into(), nonfinite_time));
    timings.push(("diff and PNG".into(), diff_time));
    started_sites.sort_by_key(|s| std::cmp::Reverse(s.0));
    let nonfinite_site = started_sites.first().map(|(_, l)| l.clone());
    let suspects = if !started_sites.is_empty() {
        started_sites.iter().skip(1).take(11).map(|(_, l)| l.clone()).collect()
    } else if any_nonfinite {
        checked
            .suspects
            .iter()
            .take(12)
            .map(|s| {
                let f = &files[s.file];
                let (l, c) = f.line_col(s.span.start);
                format!("{}:{l}:{c}: {} — {}", f.name, s.what, s.why)
            })
            .collect()
    } else {
        Vec::new()
    };
    let mut result = SubmissionResult {
        id: id.into(),
        student,
        status: Status::Fail,
        points: 0.0,
        max_points: 0.0,
        score: 0.0,
        items,
        matched,
        diagnostics: None,
        nonfinite_site,
        suspects,
        timings,
        peak_memory_mib: None,
    };
    result.total();
    Ok(result)
}

fn write_png(img: &Image, images: &Path, file: &str) -> Result<(), ReportError> {
    let path = images.join(file);
    img.write_png(&path).map_err(|e| ReportError::Unusable { path, message: e.to_string() })
}

/// The reference's picture on every scene, in scene order. An error means the lab is broken.
pub fn render_references(gpu: &Gpu, lab: &Lab) -> Result<Vec<Image>, crate::LabError> {
    let broken = crate::LabError::Reference;
    let mut files = Vec::new();
    let mut stages = Vec::new();
    for (st, p) in lab.reference_files() {
        let text = crate::lab::read_limited(&p, glsl_run_front::MAX_SOURCE_BYTES as u64)?;
        stages.push((st, files.len()));
        files.push(SourceFile::new(p.display().to_string(), text));
    }
    let t = translate(&files, &stages).map_err(|f| broken(format!("it does not translate:\n{}", shown_diagnostics(&f.diagnostics, &files))))?;
    let mut out = Vec::new();
    for scene in &lab.scenes {
        let (img, _) =
            glsl_run_render::render(gpu, &t, &scene.scene, &mut Default::default()).map_err(|e| broken(format!("on scene `{}`: {e}", scene.name)))?;
        out.push(img);
    }
    let vertex = stages.iter().find(|(st, _)| *st == Stage::Vertex).map(|(_, i)| files[*i].clone());
    let fragment = stages.iter().find(|(st, _)| *st == Stage::Fragment).map(|(_, i)| files[*i].clone());
    let shaders = glsl_run_shadertest::Shaders { vertex, fragment, check_nonfinite: false };
    for test in &lab.shader_tests {
        let r = glsl_run_shadertest::run_text_with(gpu, &test.name, &test.text, &shaders);
        if !matches!(r.outcome, glsl_run_shadertest::Outcome::Pass) {
            return Err(broken(format!("{} does not pass with it: {}: {}", test.name, r.outcome.word(), r.outcome.reason())));
        }
    }
    Ok(out)
}

/// A site where a NaN or an infinity started, for the feedback:
/// `blinn-phong.frag:31:22: pow(NdotH, Shininess) — 812 pixels, first at (40, 12): pow(x, y) is undefined ...`.
fn site_line(f: &glsl_run_render::SiteFinding) -> String {
    let s = &f.site;
    let place = f.place();
    let file = std::path::Path::new(&s.file).file_name().map_or(s.file.clone(), |n| n.to_string_lossy().into_owned());
    format!("{file}:{}:{}: {} — {place}: {}", s.line, s.column, s.text, s.why)
}
