//! `glsl-run test`: piglit `.shader_test` files, in parallel on one device, one line per file.

use crate::render::BackendArg;
use crate::translate::Format;
use anyhow::{Result, bail};
use glsl_run_gpu::Gpu;
use glsl_run_shadertest::{FileResult, Outcome, run_file};
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct Args {
    /// `.shader_test` files, or folders to search for them.
    #[arg(required = true, value_name = "FILE")]
    files: Vec<PathBuf>,
    /// Write each file's final framebuffer to DIR/<file stem>.png (upright); with --compare-gl,
    /// OpenGL's to DIR/<file stem>.gl.png.
    #[arg(long, value_name = "DIR")]
    save_image: Option<PathBuf>,
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
    #[arg(long, value_enum, default_value = "auto")]
    backend: BackendArg,
    /// Files run at once [default: the number of CPUs].
    #[arg(long)]
    jobs: Option<usize>,
    /// Also run each file's original GLSL on the platform's OpenGL (headless EGL) and compare the
    /// final framebuffers; a file whose images differ by more than --max-diff fails.
    #[arg(long)]
    compare_gl: bool,
    /// With --compare-gl: the largest difference allowed after a 3×3 neighbourhood minimum, in
    /// 8-bit steps.
    #[arg(long, default_value_t = 2)]
    max_diff: u8,
    /// Run each program checked for NaN and infinity (as `render --check-nonfinite`): every site
    /// where GLSL leaves a result undefined (`/` by zero, `pow`, `normalize`, `sqrt`, ...) records
    /// where its undefined case happened. A file fails when a colour output held a NaN or an
    /// infinity, or a site's fault started where its value reaches an output; the sites are
    /// listed under it, most pixels first.
    #[arg(long)]
    check_nonfinite: bool,
}

/// `--check-nonfinite`: the file's sites that started a fault, as report lines, and whether the
/// check fails the file.
fn nonfinite_lines(r: &FileResult) -> (Vec<String>, bool) {
    let Some(n) = &r.nonfinite else { return (Vec::new(), false) };
    let found = glsl_run_render::nonfinite_findings(&n.flags, n.sites.as_ref().map(|(t, s)| (t, s)), r.image.as_ref());
    let mut lines = Vec::new();
    if found.nan + found.inf > 0 {
        lines.push(format!("{} pixels wrote a NaN and {} an infinity", found.nan, found.inf));
    }
    for f in found.sites.iter().filter(|f| f.started()) {
        let s = &f.site;
        let place = f.place();
        let verdict = if f.reached > 0 {
            "reached a colour output"
        } else if s.reaches_output {
            "masked on this driver; a driver that propagates NaN writes it"
        } else {
            "reaches no output"
        };
        lines.push(format!("{}:{}:{}: `{}`: {place}; {verdict} ({})", s.file, s.line, s.column, s.text, s.why));
    }
    (lines, found.failed())
}

/// The OpenGL side of `--compare-gl` for one file.
fn compare_with_gl(gl: &mut Option<Result<glsl_run_gl::Gl, String>>, f: &Path, r: &mut FileResult, max_diff: u8) {
    let gl = match gl.get_or_insert_with(|| glsl_run_gl::Gl::new().map_err(|e| e.to_string())) {
        Ok(g) => g,
        Err(e) => {
            r.outcome = Outcome::Fail(format!("--compare-gl: {e}"));
            return;
        }
    };
    let text = match std::fs::read(f) {
        Ok(b) => String::from_utf8_lossy(&b).into_owned(),
        Err(_) => return,
    };
    let g = glsl_run_shadertest::run_text_gl(gl, &r.path, &text);
    r.gl_image.clone_from(&g.image);
    let note = match (&r.image, &g.image) {
        (Some(a), Some(b)) => match glsl_run_image::compare(a, b) {
            Some(d) => {
                let s = format!(
                    "OpenGL {}; images: max {}/255, RMSE {:.3}, {} pixels > 1/255, after 3×3 neighbourhood {}/255",
                    g.outcome.word(),
                    d.max,
                    d.rmse,
                    d.pixels_over_1,
                    d.max_neighbourhood
                );
                if d.max_neighbourhood > max_diff && !matches!(r.outcome, Outcome::Skip(_)) {
                    r.outcome = Outcome::Fail(format!("glsl-run and OpenGL draw different pictures ({s})"));
                    return;
                }
                s
            }
            None => "OpenGL framebuffer has another size".into(),
        },
        _ => format!("OpenGL {}: {}", g.outcome.word(), g.outcome.reason()),
    };
    if g.outcome.word() != r.outcome.word() && matches!(r.outcome, Outcome::Pass) {
        r.outcome = Outcome::Fail(format!("passes on glsl-run but {} on OpenGL: {}", g.outcome.word(), g.outcome.reason()));
        return;
    }
    r.failures.push(format!("compare-gl: {note}"));
}

fn collect(p: &Path, out: &mut Vec<PathBuf>) -> Result<()> {
    if p.is_dir() {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(p)?.flatten().map(|e| e.path()).collect();
        entries.sort();
        for e in entries {
            if e.is_dir() || e.extension().is_some_and(|x| x == "shader_test") {
                collect(&e, out)?;
            }
        }
        Ok(())
    } else if p.is_file() {
        out.push(p.to_path_buf());
        Ok(())
    } else {
        bail!("{}: no such file or folder", p.display())
    }
}

fn line(r: &FileResult) -> String {
    let gl = r.failures.iter().find_map(|f| f.strip_prefix("compare-gl: ")).map(|n| format!(" ({n})")).unwrap_or_default();
    match &r.outcome {
        Outcome::Pass => format!("PASS {}{gl}", r.path),
        o => format!("{} {}: {}{gl}", o.word(), r.path, o.reason()),
    }
}

fn json(r: &FileResult) -> serde_json::Value {
    serde_json::json!({
        "file": r.path,
        "result": r.outcome.word(),
        "reason": r.outcome.reason(),
        "probes_passed": r.probes_passed,
        "probes_failed": r.probes_failed,
        "failures": r.failures,
        "inactive_uniforms": r.inactive,
        "diagnostics": r.diagnostics,
    })
}

pub fn run(args: Args) -> u8 {
    crate::exit_code(run_inner(args), 2)
}

fn run_inner(args: Args) -> Result<u8> {
    let mut files = Vec::new();
    for f in &args.files {
        collect(f, &mut files)?;
    }
    if files.is_empty() {
        bail!("no .shader_test files found");
    }
    if let Some(d) = &args.save_image {
        std::fs::create_dir_all(d).map_err(|e| anyhow::anyhow!("cannot create {}: {e}", d.display()))?;
    }
    let gpu = Gpu::new(args.backend.choice())?;
    if args.compare_gl {
        let gl = glsl_run_gl::Gl::new()
            .map_err(|e| anyhow::anyhow!("{e} (--compare-gl needs OpenGL 3.3+ through EGL, e.g. Mesa's libegl-mesa0 and libgl1-mesa-dri)"))?;
        drop(gl);
    }
    let jobs = args.jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(2, |n| n.get())).clamp(1, 64).min(files.len());
    let next = std::sync::atomic::AtomicUsize::new(0);
    let (tx, rx) = std::sync::mpsc::channel::<(usize, FileResult)>();
    let mut results: Vec<Option<FileResult>> = vec![None; files.len()];
    let mut out = std::io::stdout().lock();
    let (mut pass, mut fail, mut skip) = (0, 0, 0);
    let mut json_rows = Vec::new();
    std::thread::scope(|s| -> Result<()> {
        for _ in 0..jobs {
            let tx = tx.clone();
            let (gpu, files, next) = (&gpu, &files, &next);
            let (compare, max_diff, check_nonfinite) = (args.compare_gl, args.max_diff, args.check_nonfinite);
            s.spawn(move || {
                // GL contexts belong to a thread: one per worker, made on first use.
                let mut gl: Option<Result<glsl_run_gl::Gl, String>> = None;
                loop {
                    let i = next.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
                    let Some(f) = files.get(i) else { break };
                    // The workers share one device; on wgpu's GL backend `glsl-run-gpu`
                    // serialises their GPU calls itself, so a loaded machine slows a batch down
                    // and nothing more. The catch is a last resort for a bug, reported per file.
                    let run = || {
                        if !check_nonfinite {
                            return run_file(gpu, f);
                        }
                        match std::fs::read(f) {
                            Ok(bytes) => {
                                let shaders = glsl_run_shadertest::Shaders { check_nonfinite: true, ..Default::default() };
                                glsl_run_shadertest::run_text_with(gpu, &f.display().to_string(), &String::from_utf8_lossy(&bytes), &shaders)
                            }
                            Err(e) => FileResult::new(&f.display().to_string(), Outcome::Fail(format!("cannot read the file: {e}"))),
                        }
                    };
                    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(run)).unwrap_or_else(|_| {
                        FileResult::new(&f.display().to_string(), Outcome::Fail("internal error: the runner panicked; please report this file".into()))
                    });
                    let mut r = r;
                    if compare {
                        compare_with_gl(&mut gl, f, &mut r, max_diff);
                    }
                    if tx.send((i, r)).is_err() {
                        break;
                    }
                }
            });
        }
        drop(tx);
        // Print in the order the files were given, as soon as each one's turn comes.
        let mut printed = 0;
        let mut pending: BTreeMap<usize, FileResult> = BTreeMap::new();
        for (i, r) in rx {
            pending.insert(i, r);
            while let Some(mut r) = pending.remove(&printed) {
                let (site_lines, nonfinite_failed) = nonfinite_lines(&r);
                if nonfinite_failed && r.outcome == Outcome::Pass {
                    r.outcome = Outcome::Fail(format!("non-finite check: {}", site_lines.first().map_or("", String::as_str)));
                }
                match r.outcome {
                    Outcome::Pass => pass += 1,
                    Outcome::Fail(_) => fail += 1,
                    Outcome::Skip(_) => skip += 1,
                }
                if let (Some(d), Some(img)) = (&args.save_image, &r.image) {
                    let stem = files[printed].file_stem().map_or("test".into(), |s| s.to_string_lossy().into_owned());
                    img.write_png(&d.join(format!("{stem}.png")))?;
                    if let Some(gl_img) = &r.gl_image {
                        gl_img.write_png(&d.join(format!("{stem}.gl.png")))?;
                    }
                }
                match args.format {
                    Format::Text => {
                        writeln!(out, "{}", line(&r))?;
                        if let (Outcome::Fail(_), Some(d)) = (&r.outcome, &r.diagnostics) {
                            write!(out, "{d}")?;
                        }
                        for l in &site_lines {
                            writeln!(out, "  non-finite: {l}")?;
                        }
                    }
                    Format::Json => {
                        let mut row = json(&r);
                        if args.check_nonfinite {
                            row["nonfinite"] = serde_json::json!(site_lines);
                        }
                        json_rows.push(row);
                    }
                }
                results[printed] = Some(r);
                printed += 1;
            }
        }
        Ok(())
    })?;
    match args.format {
        Format::Text => writeln!(out, "{pass} passed, {fail} failed, {skip} skipped")?,
        Format::Json => {
            let v = serde_json::json!({ "files": json_rows, "passed": pass, "failed": fail, "skipped": skip });
            writeln!(out, "{v}")?;
        }
    }
    Ok(if fail > 0 { 1 } else { 0 })
}
