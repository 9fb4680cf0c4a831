//! `cargo xtask …`: the jobs that are not `cargo test`.
//!
//! - `bless-render` — (re)writes the reference images in `snapshots/render/` (CI never does).
//! - `bench render` — the lecture's directional-light program on a lit sphere, through glsl-run
//!   and as hand-written WGSL (`xtask/wgsl/`) through the same wgpu setup: median frame times and
//!   their ratio (target ≤ 1.05), per backend.
//! - `bench growth` — frame time and peak memory as the sphere grows from 1 k to 1 M triangles
//!   and the window from 256² to 2048² (each point in its own process, for its peak memory).
//! - `bench translate` — per lecture program: median time of the whole translation, of naga's
//!   own share (parse + validate + WGSL write of the GLSL glsl-run hands it, run here on its own),
//!   and their ratio (target ≤ 1.2, and under 1 ms per program). Ratios are measured in one run.
//! - `web` — the static page (glsl-run in a browser) into `target/web/` (`$CARGO_TARGET_DIR/web/`):
//!   `glsl_run_web::page::build`, which the browser test runs too.

use anyhow::{Context, Result, bail};
use glsl_run_front::{SourceFile, Stage, translate};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.iter().map(String::as_str).collect::<Vec<_>>().as_slice() {
        ["bench"] => {
            bench_translate()?;
            bench_render()?;
            bench_growth()
        }
        ["bench", "translate"] => bench_translate(),
        ["bless-render"] => bless_render(),
        ["bench", "render"] => bench_render(),
        ["bench", "growth"] => bench_growth(),
        ["hard-cases"] => hard_cases(),
        ["web"] => web(),
        ["bench", "grade"] => bench_grade(),
        ["bench", "nonfinite"] => bench_nonfinite(),
        ["bench-point", seg, rings, size, backend, frames] => bench_point(seg.parse()?, rings.parse()?, size.parse()?, backend, frames.parse()?),
        ["profile-translate", name, secs] => {
            // A loop to attach a profiler to: translate one lecture program for `secs` seconds.
            let progs = lecture_programs()?;
            let (_, files, stages) = progs.iter().find(|p| p.0 == *name).context("no such lecture program")?;
            let end = Instant::now() + Duration::from_secs(secs.parse()?);
            let mut n = 0u64;
            while Instant::now() < end {
                std::hint::black_box(translate(files, stages).ok());
                n += 1;
            }
            println!("{n} translations");
            let t = translate(files, stages).map_err(|_| anyhow::anyhow!("failed"))?;
            println!("{:?}", t.timings);
            Ok(())
        }
        _ => {
            eprintln!("usage: cargo xtask bench [translate|render|growth|grade|nonfinite] | hard-cases | bless-render | web");
            bail!("unknown xtask command: {args:?}")
        }
    }
}

/// `cargo xtask web`: builds the page and says where it is and what it weighs.
fn web() -> Result<()> {
    let root = root().canonicalize()?;
    let built = glsl_run_web::page::build(&root, &glsl_run_web::page::target_dir(&root))?;
    for (step, took) in &built.steps {
        println!("{step:<22} {:>6.1} s", took.as_secs_f64());
    }
    println!(".wasm: {} bytes, {} gzipped", built.wasm_bytes, built.wasm_gzip_bytes);
    println!("open file://{}", built.dir.join("index.html").display());
    Ok(())
}

/// The device the reference images are rendered on: lavapipe (Vulkan), as in CI, when present.
fn reference_gpu() -> Result<glsl_run_gpu::Gpu> {
    glsl_run_gpu::Gpu::new(glsl_run_gpu::BackendChoice::Vulkan)
        .or_else(|_| glsl_run_gpu::Gpu::new(glsl_run_gpu::BackendChoice::Auto))
        .map_err(|e| anyhow::anyhow!("{e}"))
}

fn bless_render() -> Result<()> {
    let root = root();
    let gpu = reference_gpu()?;
    let dir = root.join("snapshots/render");
    std::fs::create_dir_all(&dir)?;
    for p in glsl_run_render::reference::programs(&root) {
        let img = glsl_run_render::reference::render_program(&gpu, &root, &p).map_err(|e| anyhow::anyhow!("{p}: {e}"))?;
        img.write_png(&dir.join(format!("{p}.png")))?;
        println!("wrote snapshots/render/{p}.png ({} on {})", glsl_run_render::reference::SIZE, gpu.info.name);
    }
    Ok(())
}

/// A lecture program: its name, files and each stage's file.
type Lecture = (String, Vec<SourceFile>, Vec<(Stage, usize)>);

/// The lecture programs.
fn lecture_programs() -> Result<Vec<Lecture>> {
    let dir = root().join("shaders-glsl/lecture");
    let mut stems: Vec<String> = std::fs::read_dir(&dir)
        .with_context(|| format!("read {}", dir.display()))?
        .flatten()
        .filter_map(|e| {
            let n = e.file_name().to_string_lossy().into_owned();
            n.strip_suffix(".frag").map(str::to_string)
        })
        .collect();
    stems.sort();
    let mut out = Vec::new();
    for stem in stems {
        let mut files = Vec::new();
        let mut stages = Vec::new();
        for (ext, stage) in [("vert", Stage::Vertex), ("frag", Stage::Fragment)] {
            let p = dir.join(format!("{stem}.{ext}"));
            if let Ok(text) = std::fs::read_to_string(&p) {
                stages.push((stage, files.len()));
                files.push(SourceFile::new(format!("{stem}.{ext}"), text));
            }
        }
        out.push((stem, files, stages));
    }
    Ok(out)
}

fn median(mut v: Vec<Duration>) -> Duration {
    v.sort();
    v[v.len() / 2]
}

fn bench_translate() -> Result<()> {
    let progs = lecture_programs()?;
    let iters = 1000;
    println!("translate: median of {iters} runs per lecture program (release build)");
    println!("naga's share = naga's GLSL parse + validation + WGSL write, as run inside the translation;");
    println!("glsl-run's own = preprocess, parse, link, rewrite, std140 pass, reflection.\n");
    println!("| program | whole translate | naga's share | glsl-run's own | ratio whole/naga |");
    println!("|---|---:|---:|---:|---:|");
    let mut worst: f64 = 0.0;
    let mut slowest = Duration::ZERO;
    let (mut sum_whole, mut sum_naga) = (Duration::ZERO, Duration::ZERO);
    for (name, files, stages) in &progs {
        translate(files, stages).map_err(|f| anyhow::anyhow!("{name} failed: {:?}", f.diagnostics))?;
        for _ in 0..100 {
            std::hint::black_box(translate(files, stages).ok());
        }
        let mut whole = Vec::with_capacity(iters);
        let mut nagas = Vec::with_capacity(iters);
        let mut ours = Vec::with_capacity(iters);
        for _ in 0..iters {
            let a = Instant::now();
            let t = translate(files, stages).map_err(|_| anyhow::anyhow!("{name} failed"))?;
            whole.push(a.elapsed());
            nagas.push(t.timings.nagas());
            ours.push(t.timings.ours());
            std::hint::black_box(t);
        }
        let (w, n, o) = (median(whole), median(nagas), median(ours));
        let ratio = w.as_secs_f64() / n.as_secs_f64();
        worst = worst.max(ratio);
        slowest = slowest.max(w);
        sum_whole += w;
        sum_naga += n;
        println!("| {name} | {:.1} µs | {:.1} µs | {:.1} µs | {ratio:.3} |", us(w), us(n), us(o));
    }
    println!(
        "\nall programs: ratio {:.3}; worst {worst:.3} (target ≤ 1.2); slowest whole translate {:.1} µs (target < 1000 µs)",
        sum_whole.as_secs_f64() / sum_naga.as_secs_f64(),
        us(slowest)
    );
    Ok(())
}

fn us(d: Duration) -> f64 {
    d.as_secs_f64() * 1e6
}

fn backend_named(name: &str) -> glsl_run_gpu::BackendChoice {
    match name {
        "vulkan" => glsl_run_gpu::BackendChoice::Vulkan,
        "gl" => glsl_run_gpu::BackendChoice::Gl,
        _ => glsl_run_gpu::BackendChoice::Auto,
    }
}

fn lecture(name: &str) -> Result<glsl_run_front::Translation> {
    let progs = lecture_programs()?;
    let (_, files, stages) = progs.into_iter().find(|p| p.0 == name).context("no such lecture program")?;
    translate(&files, &stages).map_err(|f| anyhow::anyhow!("{:?}", f.diagnostics))
}

fn sphere_scene(segments: u32, rings: u32, size: u32) -> glsl_run_scene::Scene {
    let mut s = glsl_run_scene::Scene::default_scene();
    s.mesh.segments = Some(segments);
    s.mesh.rings = Some(rings);
    s.window.size = [size, size];
    s
}

/// Median frame time (clear + draw, waited for) over `frames` frames after warm-up.
fn frame_times(gpu: &glsl_run_gpu::Gpu, p: &mut glsl_run_render::Prepared, target: &mut glsl_run_gpu::Target, frames: usize) -> Result<Vec<Duration>> {
    let mut v = Vec::with_capacity(frames);
    for i in 0..frames + 3 {
        let t = Instant::now();
        p.frame(gpu, target).map_err(|e| anyhow::anyhow!("{e}"))?;
        gpu.wait();
        if i >= 3 {
            v.push(t.elapsed());
        }
    }
    Ok(v)
}

/// Median frame time of the original GLSL on the platform's OpenGL: inputs uploaded once, a
/// frame = clear + draw + glFinish.
fn gl_frame_times(
    gl: &mut glsl_run_gl::Gl,
    vs: &str,
    fs: &str,
    p: &glsl_run_render::Prepared,
    frames: usize,
) -> Result<(Vec<Duration>, glsl_run_image::Image)> {
    let e = |e: glsl_run_gl::GlError| anyhow::anyhow!("{e}");
    let prog = gl.program(vs, fs).map_err(e)?;
    let target = gl.target(p.width, p.height, p.samples, true, prog.compat()).map_err(e)?;
    let d = gl.prepare(&prog, &p.input, &glsl_run_render::gl_values(p)).map_err(e)?;
    let mut v = Vec::with_capacity(frames);
    for i in 0..frames + 3 {
        let t = Instant::now();
        gl.clear(&target, Some(p.clear), Some(1.0)).map_err(e)?;
        gl.submit(&target, &prog, &d, &[], p.state).map_err(e)?;
        if i >= 3 {
            v.push(t.elapsed());
        }
    }
    let img = gl.read(&target).map_err(e)?;
    gl.release(d);
    gl.delete_target(target);
    Ok((v, img))
}

fn bench_render() -> Result<()> {
    let t = lecture("directional-light")?;
    let dir = root().join("shaders-glsl/lecture");
    let (gvs, gfs) = (std::fs::read_to_string(dir.join("directional-light.vert"))?, std::fs::read_to_string(dir.join("directional-light.frag"))?);
    let hand = std::fs::read_to_string(root().join("xtask/wgsl/directional-light.wgsl"))?;
    let vs = hand.replace("fn vs_main", "fn main");
    let fs = hand.replace("fn fs_main", "fn main");
    let mut gl = glsl_run_gl::Gl::new().ok();
    println!("\nrender: the directional-light lecture program on a lit sphere (512×512), median of 80 frames");
    println!("(a frame = clear + draw, waited for): glsl-run's generated WGSL against the hand-written WGSL");
    println!(
        "in xtask/wgsl/ (same wgpu setup), and against the original GLSL on native OpenGL ({})\n",
        gl.as_ref().map_or("not available".into(), |g| format!("{}, {}", g.renderer, g.version))
    );
    println!("| backend | adapter | triangles | glsl-run | hand-written WGSL | ratio | native GL | ratio | images differ by (WGSL / GL) |");
    println!("|---|---|---:|---:|---:|---:|---:|---:|---:|");
    // wgpu's GL backend terminates the process's EGL display when its device is dropped, which
    // would take the native GL context with it: every device lives to the end.
    let mut keep = Vec::new();
    for backend in ["gl", "vulkan"] {
        let Ok(gpu) = glsl_run_gpu::Gpu::new(backend_named(backend)) else {
            println!("| {backend} | (not available) | | | | | | | |");
            continue;
        };
        for (seg, rings) in [(64, 32), (256, 128)] {
            let scene = sphere_scene(seg, rings, 512);
            let mut ours = glsl_run_render::prepare(&gpu, &t, &scene).map_err(|e| anyhow::anyhow!("{e}"))?;
            let prog = glsl_run_gpu::Program::from_wgsl(&gpu, &vs, Some(&fs), t.reflection.clone()).map_err(|e| anyhow::anyhow!("{e}"))?;
            let mut base = glsl_run_render::prepare_program(&gpu, std::sync::Arc::new(prog), &scene).map_err(|e| anyhow::anyhow!("{e}"))?;
            let mut ta = ours.target(&gpu).map_err(|e| anyhow::anyhow!("{e}"))?;
            let mut tb = base.target(&gpu).map_err(|e| anyhow::anyhow!("{e}"))?;
            // Interleave so all see the same machine state.
            let (mut a, mut b, mut c) = (Vec::new(), Vec::new(), Vec::new());
            let mut gl_img = None;
            for _ in 0..8 {
                a.extend(frame_times(&gpu, &mut ours, &mut ta, 10)?);
                b.extend(frame_times(&gpu, &mut base, &mut tb, 10)?);
                if let Some(gl) = gl.as_mut() {
                    let (v, img) = gl_frame_times(gl, &gvs, &gfs, &ours, 10)?;
                    c.extend(v);
                    gl_img = Some(img);
                }
            }
            let (ma, mb) = (median(a), median(b));
            let ia = ta.read(&gpu).map_err(|e| anyhow::anyhow!("{e}"))?;
            let ib = tb.read(&gpu).map_err(|e| anyhow::anyhow!("{e}"))?;
            let diff = glsl_run_image::compare(&ia, &ib).map_or(255, |d| d.max);
            let (native, native_ratio, gl_diff) = match (&gl_img, c.is_empty()) {
                (Some(gi), false) => {
                    let mc = median(c);
                    (
                        format!("{:.2} ms", mc.as_secs_f64() * 1e3),
                        format!("{:.3}", ma.as_secs_f64() / mc.as_secs_f64()),
                        glsl_run_image::compare(&ia, gi).map_or(255, |d| d.max).to_string(),
                    )
                }
                _ => ("–".into(), "–".into(), "–".into()),
            };
            println!(
                "| {backend} | {} | {} | {:.2} ms | {:.2} ms | {:.3} | {native} | {native_ratio} | {diff} / {gl_diff} |",
                gpu.info.name,
                ours.triangles,
                ma.as_secs_f64() * 1e3,
                mb.as_secs_f64() * 1e3,
                ma.as_secs_f64() / mb.as_secs_f64()
            );
        }
        keep.push(gpu);
    }
    Ok(())
}

/// 100 submissions × the sample lab's 3 scenes at 256², graded by the release `glsl-run grade`:
/// the submissions are the sample lab's plain folders, cycled (not the endless loop, which would
/// only measure the timeout, nor the hostile ones made of links, archives and nested folders).
fn bench_grade() -> Result<()> {
    let r = root();
    let status = std::process::Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
        .args(["build", "--release", "-p", "glsl-run"])
        .current_dir(&r)
        .status()?;
    if !status.success() {
        bail!("cargo build --release -p glsl-run failed");
    }
    let lab = r.join("labs/blinn-phong");
    let plain = |p: &Path| -> bool {
        let is = |p: &Path, dir: bool| std::fs::symlink_metadata(p).is_ok_and(|m| if dir { m.is_dir() } else { m.is_file() });
        is(p, true) && std::fs::read_dir(p).is_ok_and(|entries| entries.flatten().all(|e| is(&e.path(), false)))
    };
    let mut samples: Vec<PathBuf> =
        std::fs::read_dir(lab.join("submissions"))?.flatten().map(|e| e.path()).filter(|p| plain(p) && !p.ends_with("grace-endless-loop")).collect();
    samples.sort();
    let work = r.join("target/bench-grade");
    let _ = std::fs::remove_dir_all(&work);
    let subs = work.join("submissions");
    for i in 0..100 {
        let from = &samples[i % samples.len()];
        let to = subs.join(format!("student-{i:03}-{}", from.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default()));
        std::fs::create_dir_all(&to)?;
        for f in std::fs::read_dir(from)?.flatten() {
            std::fs::copy(f.path(), to.join(f.file_name()))?;
        }
    }
    let exe = r.join("target/release/glsl-run");
    let t = Instant::now();
    let out = std::process::Command::new(&exe).arg("grade").arg(lab.join("lab.toml")).arg(&subs).arg("-o").arg(work.join("report")).output()?;
    let secs = t.elapsed().as_secs_f64();
    let text = String::from_utf8_lossy(&out.stdout);
    println!("\ngrade: 100 submissions × 3 scenes at 256² (labs/blinn-phong, submissions cycled), release build\n");
    for l in text.lines().filter(|l| !l.starts_with("student-")) {
        println!("{l}");
    }
    println!("wall clock {secs:.1} s ({:.2} submissions/s); target: under 60 s", 100.0 / secs);
    if !out.status.success() {
        bail!("glsl-run grade failed: {}", String::from_utf8_lossy(&out.stderr));
    }
    Ok(())
}

/// The cost of `render --check-nonfinite`: each lecture program's frame time with every site
/// checked and recorded (and the outputs checked) against the plain program's, on the built-in
/// scene at 512×512, single-sampled, interleaved in one run on each backend.
fn bench_nonfinite() -> Result<()> {
    println!("\nnon-finite check: frame time (clear + draw, waited for; median of 60) of each lecture program translated");
    println!("with `check_nonfinite` (every site checked and recorded in a storage buffer, outputs checked) against the plain program,");
    println!("on the built-in sphere (3968 triangles) at 512×512, single-sampled\n");
    println!("| backend | program | sites (vertex + fragment) | plain | checked | ratio |");
    println!("|---|---|---:|---:|---:|---:|");
    let mut keep = Vec::new();
    for backend in ["vulkan", "gl"] {
        let Ok(gpu) = glsl_run_gpu::Gpu::new(backend_named(backend)) else {
            println!("| {backend} | (not available) | | | | |");
            continue;
        };
        let mut ratios = Vec::new();
        for (name, files, stages) in lecture_programs()? {
            let plain = translate(&files, &stages).map_err(|f| anyhow::anyhow!("{name}: {:?}", f.diagnostics))?;
            let options = glsl_run_front::Options { check_nonfinite: true, ..Default::default() };
            let checked = glsl_run_front::translate_with(&files, &stages, options).map_err(|f| anyhow::anyhow!("{name}: {:?}", f.diagnostics))?;
            let mut scene = sphere_scene(64, 32, 512);
            scene.window.samples = Some(1);
            let mut p = glsl_run_render::prepare(&gpu, &plain, &scene).map_err(|e| anyhow::anyhow!("{e}"))?;
            let mut c = glsl_run_render::prepare(&gpu, &checked, &scene).map_err(|e| anyhow::anyhow!("{e}"))?;
            let mut tp = p.target(&gpu).map_err(|e| anyhow::anyhow!("{e}"))?;
            let mut tc = c.target(&gpu).map_err(|e| anyhow::anyhow!("{e}"))?;
            let (mut a, mut b) = (Vec::new(), Vec::new());
            for _ in 0..6 {
                a.extend(frame_times(&gpu, &mut p, &mut tp, 10)?);
                b.extend(frame_times(&gpu, &mut c, &mut tc, 10)?);
            }
            let (ma, mb) = (median(a), median(b));
            let ratio = mb.as_secs_f64() / ma.as_secs_f64();
            ratios.push(ratio);
            let sites = checked.reflection.site_trace.as_ref().map_or((0, 0), |t| {
                let v = t.sites.iter().filter(|s| s.stage == Stage::Vertex).count();
                (v, t.sites.len() - v)
            });
            println!("| {backend} | {name} | {} + {} | {:.2} ms | {:.2} ms | {ratio:.2} |", sites.0, sites.1, ma.as_secs_f64() * 1e3, mb.as_secs_f64() * 1e3);
        }
        let worst = ratios.iter().copied().fold(0.0f64, f64::max);
        let mean = ratios.iter().sum::<f64>() / ratios.len().max(1) as f64;
        println!("| {backend} | all | | | | mean {mean:.2}, worst {worst:.2} |");
        keep.push(gpu);
    }
    // See bench_render: the GL backend's device must outlive everything else.
    std::mem::forget(keep);
    Ok(())
}

/// The numerical hard cases (`tests/hard-cases/cases.toml`) on every backend, as a table.
fn hard_cases() -> Result<()> {
    let r = root();
    let dir = r.join("tests/hard-cases");
    let cases = glsl_run_bench::hard_cases::load(&dir.join("cases.toml")).map_err(|e| anyhow::anyhow!("{e}"))?;
    let mut gl = glsl_run_gl::Gl::new().ok();
    for backend in ["vulkan", "gl"] {
        let Ok(gpu) = glsl_run_gpu::Gpu::new(backend_named(backend)) else {
            println!("\n{backend}: not available");
            continue;
        };
        let mut rows = Vec::new();
        for c in &cases {
            rows.push(glsl_run_bench::hard_cases::run(&gpu, gl.as_mut(), &r, &dir, c).map_err(|e| anyhow::anyhow!("{e}"))?);
        }
        println!("\n### {backend} backend\n");
        let device = format!("{} ({backend} backend)", gpu.info.name);
        let gl_name = gl.as_ref().map(|g| g.renderer.clone());
        print!("{}", glsl_run_bench::hard_cases::markdown(&rows, &device, gl_name.as_deref()));
        let worse: Vec<&str> = rows.iter().filter(|r| r.worse_than_gl(1.0)).map(|r| r.case.name.as_str()).collect();
        println!("\nworse than OpenGL by more than 1/255: {}", if worse.is_empty() { "none".to_string() } else { worse.join(", ") });
        let faults = glsl_run_bench::hard_cases::load_faults(&dir.join("cases.toml")).map_err(|e| anyhow::anyhow!("{e}"))?;
        let mut fault_rows = Vec::new();
        for f in &faults {
            fault_rows.push((f.clone(), glsl_run_bench::hard_cases::run_fault(&gpu, &r, &dir, f).map_err(|e| anyhow::anyhow!("{e}"))?));
        }
        println!("\n#### fragile sites ({backend} backend)\n");
        print!("{}", glsl_run_bench::hard_cases::fault_markdown(&fault_rows, &device));
        // See bench_render: the GL backend's device must outlive the native GL context.
        std::mem::forget(gpu);
    }
    Ok(())
}

/// One point of the growth table, in this process: prints `frame_ms peak_kib`.
fn bench_point(segments: u32, rings: u32, size: u32, backend: &str, frames: usize) -> Result<()> {
    let t = lecture("directional-light")?;
    let gpu = glsl_run_gpu::Gpu::new(backend_named(backend)).map_err(|e| anyhow::anyhow!("{e}"))?;
    let scene = sphere_scene(segments, rings, size);
    let mut p = glsl_run_render::prepare(&gpu, &t, &scene).map_err(|e| anyhow::anyhow!("{e}"))?;
    let mut target = p.target(&gpu).map_err(|e| anyhow::anyhow!("{e}"))?;
    let times = frame_times(&gpu, &mut p, &mut target, frames)?;
    let peak = std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| s.lines().find(|l| l.starts_with("VmHWM:")).and_then(|l| l.split_whitespace().nth(1)).and_then(|v| v.parse::<u64>().ok()))
        .unwrap_or(0);
    println!("{} {:.3} {peak}", p.triangles, median(times).as_secs_f64() * 1e3);
    Ok(())
}

fn bench_growth() -> Result<()> {
    let exe = std::env::current_exe()?;
    let backend = std::env::var("GLSL_RUN_BENCH_BACKEND").unwrap_or_else(|_| "auto".into());
    println!("\ncost growth: directional-light on a sphere, {backend} backend; frame time (median) / peak resident memory of the process\n");
    let sizes = [256u32, 512, 1024, 2048];
    print!("| triangles |");
    for s in sizes {
        print!(" {s}² |");
    }
    println!();
    println!("|---:|{}", "---:|".repeat(sizes.len()));
    for (seg, rings) in [(32u32, 16u32), (128, 64), (512, 256), (1024, 512)] {
        let mut row = String::new();
        let mut tris = String::new();
        for s in sizes {
            let frames = if seg >= 512 || s >= 2048 { "5" } else { "15" };
            let out =
                std::process::Command::new(&exe).args(["bench-point", &seg.to_string(), &rings.to_string(), &s.to_string(), &backend, frames]).output()?;
            let text = String::from_utf8_lossy(&out.stdout);
            let f: Vec<&str> = text.split_whitespace().collect();
            match f.as_slice() {
                [t, ms, kb] => {
                    tris = t.to_string();
                    row.push_str(&format!(" {ms} ms / {} MiB |", kb.parse::<u64>().unwrap_or(0) / 1024));
                }
                _ => row.push_str(" failed |"),
            }
        }
        println!("| {tris} |{row}");
    }
    Ok(())
}
