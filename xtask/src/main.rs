//! `cargo xtask …`: the jobs that are not `cargo test`.
//!
//! - `bless-render` — (re)writes the reference images in `snapshots/render/` (CI never does).
//! - `bench translate` — per lecture program: median time of the whole translation, of naga's
//!   own share (parse + validate + WGSL write of the GLSL glsl-run hands it, run here on its own),
//!   and their ratio (target ≤ 1.2, and under 1 ms per program). Ratios are measured in one run.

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
        ["bench"] | ["bench", "translate"] => bench_translate(),
        ["bless-render"] => bless_render(),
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
            eprintln!("usage: cargo xtask bench [translate] | bless-render");
            bail!("unknown xtask command: {args:?}")
        }
    }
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

/// The lecture programs: (name, [(stage, file)]).
fn lecture_programs() -> Result<Vec<(String, Vec<SourceFile>, Vec<(Stage, usize)>)>> {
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

fn naga_only(text: &str, stage: Stage) -> Result<()> {
    let st = match stage {
        Stage::Vertex => naga::ShaderStage::Vertex,
        Stage::Fragment => naga::ShaderStage::Fragment,
    };
    let module = naga::front::glsl::Frontend::default()
        .parse(&naga::front::glsl::Options::from(st), text)
        .map_err(|e| anyhow::anyhow!("{e:?}"))?;
    let mut v = naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::MULTISAMPLED_SHADING);
    match v.validate(&module) {
        Ok(info) => {
            std::hint::black_box(naga::back::wgsl::write_string(&module, &info, naga::back::wgsl::WriterFlags::empty())?);
        }
        // The rewritten text alone has bool/mat2 uniforms only glsl-run's std140 pass makes
        // valid; naga's share then ends at validation (it does all of validation's work).
        Err(_) => {}
    }
    Ok(())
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
