//! `glsl-run grade`: every submission of a lab graded in a child process of its own (a wall-clock
//! limit each: an infinite loop or a driver crash ends that submission, never the batch), with a
//! progress bar; then the reports. `grade-worker` is the child's side (hidden).

use anyhow::Result;
use glsl_run_gpu::{BackendChoice, Gpu};
use glsl_run_lab::{Lab, SubmissionResult};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

#[derive(clap::Args)]
pub struct Args {
    /// The lab: reference program, scenes, required files, thresholds.
    lab: PathBuf,
    /// A folder holding one folder per student.
    submissions: PathBuf,
    /// Where report.html, results.json, results.csv and the pictures go.
    #[arg(short, long, value_name = "DIR", default_value = "report")]
    output: PathBuf,
    /// Submissions graded at once [default: the number of cores].
    #[arg(long)]
    jobs: Option<usize>,
    /// Wall-clock limit per submission, in seconds.
    #[arg(long, default_value_t = 10.0)]
    timeout: f64,
}

#[derive(clap::Args)]
pub struct WorkerArgs {
    lab: PathBuf,
    submission: PathBuf,
    #[arg(long)]
    report: PathBuf,
    #[arg(long)]
    prefix: String,
}

fn gpu() -> Result<Gpu> {
    // Lavapipe where present (what CI has), else whatever there is.
    Ok(Gpu::new(BackendChoice::Vulkan).or_else(|_| Gpu::new(BackendChoice::Auto))?)
}

/// The child: grades one submission, prints its result as JSON.
pub fn worker(a: WorkerArgs) -> u8 {
    let run = || -> Result<SubmissionResult> {
        let lab = Lab::load(&a.lab).map_err(|e| anyhow::anyhow!("{e}"))?;
        let gpu = gpu()?;
        let images = a.report.join("images");
        let mut refs = Vec::new();
        for k in 0..lab.scenes.len() {
            refs.push(glsl_run_image::Image::read_png(&images.join(format!("reference-{k}.png")))?);
        }
        Ok(glsl_run_lab::grade(&gpu, &lab, &refs, &a.submission, &images, &a.prefix))
    };
    match run() {
        Ok(r) => match serde_json::to_string(&r) {
            Ok(s) => {
                println!("{s}");
                0
            }
            Err(e) => {
                eprintln!("error: {e}");
                2
            }
        },
        Err(e) => {
            eprintln!("error: {e:#}");
            2
        }
    }
}

pub fn run(args: Args) -> u8 {
    crate::exit_code(run_inner(args), 1)
}

fn run_inner(args: Args) -> Result<u8> {
    if !args.submissions.is_dir() {
        eprintln!("error: {}: no such folder", args.submissions.display());
        return Ok(2);
    }
    if !(args.timeout > 0.0) {
        eprintln!("error: --timeout must be more than 0 seconds");
        return Ok(2);
    }
    let lab = Lab::load(&args.lab).map_err(|e| anyhow::anyhow!("the lab is broken: {e}"))?;
    let t0 = Instant::now();
    let images = args.output.join("images");
    std::fs::create_dir_all(&images).map_err(|e| anyhow::anyhow!("cannot create {}: {e}", images.display()))?;
    // The reference pictures are rendered once and kept in the report folder, keyed by
    // everything they depend on; a later run of the same lab reuses them.
    let key = reference_key(&lab)?;
    let key_file = images.join("reference.key");
    let cached = std::fs::read_to_string(&key_file).is_ok_and(|k| k == key) && (0..lab.scenes.len()).all(|k| images.join(format!("reference-{k}.png")).is_file());
    if !cached {
        let _ = std::fs::remove_file(&key_file);
        let gpu = gpu()?;
        let refs = glsl_run_lab::render_references(&gpu, &lab).map_err(|e| anyhow::anyhow!("the lab is broken: {e}"))?;
        drop(gpu);
        for (k, r) in refs.iter().enumerate() {
            r.write_png(&images.join(format!("reference-{k}.png")))?;
        }
        glsl_run_image::write_atomic(&key_file, key.as_bytes())?;
    }
    let mut students: Vec<PathBuf> = std::fs::read_dir(&args.submissions)?.flatten().map(|e| e.path()).filter(|p| p.is_dir()).collect();
    students.sort();
    if students.is_empty() {
        eprintln!("error: {}: no submission folders (one folder per student)", args.submissions.display());
        return Ok(2);
    }
    let exe = std::env::current_exe()?;
    let jobs = args.jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(2, |n| n.get())).clamp(1, 64).min(students.len());
    let bar = indicatif::ProgressBar::new(students.len() as u64);
    bar.set_style(indicatif::ProgressStyle::with_template("{spinner} [{elapsed_precise}] {bar:30} {pos}/{len} {msg}").unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()));
    let next = std::sync::atomic::AtomicUsize::new(0);
    let results: std::sync::Mutex<Vec<Option<(SubmissionResult, f64)>>> = std::sync::Mutex::new(vec![None; students.len()]);
    let timeout = Duration::from_secs_f64(args.timeout);
    std::thread::scope(|s| {
        for _ in 0..jobs {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
                    let Some(dir) = students.get(i) else { break };
                    let name = dir.file_name().map_or("submission".into(), |n| n.to_string_lossy().into_owned());
                    bar.set_message(name.clone());
                    let start = Instant::now();
                    let r = one(&exe, &args, &lab, dir, &name, &format!("s{i:04}-"), timeout);
                    let wall = start.elapsed().as_secs_f64();
                    if let Ok(mut v) = results.lock() {
                        v[i] = Some((r, wall));
                    }
                    bar.inc(1);
                }
            });
        }
    });
    bar.finish_and_clear();
    let results: Vec<(SubmissionResult, f64)> = results.into_inner().unwrap_or_default().into_iter().flatten().collect();
    let list: Vec<SubmissionResult> = results.iter().map(|(r, _)| r.clone()).collect();
    glsl_run_lab::write_reports(&args.output, &lab, &list).map_err(|e| anyhow::anyhow!("{e}"))?;
    for r in &list {
        let statuses: Vec<String> = r.scenes.iter().map(|s| format!("{} {}", s.scene, s.status)).collect();
        println!("{:<24} {:>4.0}%  {}", r.student, r.score * 100.0, statuses.join(", "));
    }
    let elapsed = t0.elapsed().as_secs_f64();
    // Where the time went: the child's own steps, and the rest of its wall time (process start,
    // device, reading the lab and the references).
    let mut steps: Vec<(String, f64)> = Vec::new();
    let mut inside = 0.0;
    for (r, _) in &results {
        for (n, t) in &r.timings {
            inside += t;
            match steps.iter_mut().find(|(m, _)| m == n) {
                Some(e) => e.1 += t,
                None => steps.push((n.clone(), *t)),
            }
        }
    }
    // Timed-out children spent their time waiting to be stopped: left out.
    let wall: f64 = results.iter().filter(|(r, _)| !r.scenes.iter().any(|s| s.status == "timeout")).map(|(_, w)| w).sum();
    println!(
        "{} submissions × {} scenes in {elapsed:.1} s ({:.2} submissions/s, {jobs} jobs) → {}",
        list.len(),
        lab.scenes.len(),
        list.len() as f64 / elapsed,
        args.output.join("report.html").display()
    );
    let mut parts = vec![format!("process start, device and loading {:.1} s", (wall - inside).max(0.0).abs())];
    parts.extend(steps.iter().map(|(n, t)| format!("{n} {t:.1} s")));
    println!("  time in the workers: {}", parts.join(", "));
    Ok(0)
}

/// What the reference pictures depend on: the reference's sources, the scenes, the tests, this
/// version of glsl-run.
fn reference_key(lab: &Lab) -> Result<String> {
    use std::hash::{Hash, Hasher};
    let mut h = std::collections::hash_map::DefaultHasher::new();
    env!("CARGO_PKG_VERSION").hash(&mut h);
    std::env::current_exe().ok().and_then(|e| std::fs::metadata(e).ok()).and_then(|m| m.modified().ok()).hash(&mut h);
    for e in ["vert", "frag"] {
        let p = PathBuf::from(format!("{}.{e}", lab.reference.display()));
        std::fs::read(&p).map_err(|x| anyhow::anyhow!("the lab is broken: {}: {x}", p.display()))?.hash(&mut h);
    }
    for (n, s, w) in &lab.scenes {
        n.hash(&mut h);
        format!("{s:?}").hash(&mut h);
        w.to_bits().hash(&mut h);
        // The files a scene reads: its textures and its mesh.
        for f in s.textures.iter().filter_map(|t| t.path.as_ref()).chain(s.mesh.path.as_ref()) {
            std::fs::read(s.resolve(f)).ok().hash(&mut h);
        }
    }
    lab.shader_tests.hash(&mut h);
    Ok(format!("{:016x}\n", h.finish()))
}

/// Runs one submission's child with the wall-clock limit.
fn one(exe: &Path, args: &Args, lab: &Lab, dir: &Path, name: &str, prefix: &str, timeout: Duration) -> SubmissionResult {
    let child = Command::new(exe)
        .arg("grade-worker")
        .arg(&args.lab)
        .arg(dir)
        .arg("--report")
        .arg(&args.output)
        .arg("--prefix")
        .arg(prefix)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn();
    let mut child = match child {
        Ok(c) => c,
        Err(e) => return SubmissionResult::whole(lab, name, "crash", &format!("cannot start the grader: {e}"), None),
    };
    // Drain the pipes on threads so a chatty child cannot block on a full pipe.
    let mut out = child.stdout.take();
    let mut err = child.stderr.take();
    let ho = std::thread::spawn(move || {
        let mut s = String::new();
        if let Some(o) = out.as_mut() {
            let _ = std::io::Read::read_to_string(o, &mut s);
        }
        s
    });
    let he = std::thread::spawn(move || {
        let mut s = String::new();
        if let Some(o) = err.as_mut() {
            let _ = std::io::Read::read_to_string(o, &mut s);
        }
        s
    });
    let start = Instant::now();
    let status = loop {
        match child.try_wait() {
            Ok(Some(s)) => break Some(s),
            Ok(None) if start.elapsed() > timeout => {
                let _ = child.kill();
                let _ = child.wait();
                break None;
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(10)),
            Err(_) => break None,
        }
    };
    let stdout = ho.join().unwrap_or_default();
    let stderr = he.join().unwrap_or_default();
    match status {
        None => SubmissionResult::whole(lab, name, "timeout", &format!("stopped after {:.0} s (an endless loop?)", timeout.as_secs_f64()), None),
        Some(s) if s.success() => serde_json::from_str(stdout.trim()).unwrap_or_else(|e| SubmissionResult::whole(lab, name, "crash", &format!("unreadable result: {e}"), None)),
        Some(s) => {
            let tail: String = stderr.lines().rev().take(3).collect::<Vec<_>>().into_iter().rev().collect::<Vec<_>>().join(" / ");
            SubmissionResult::whole(lab, name, "crash", &format!("the grader ended with {s}: {tail}"), None)
        }
    }
}
