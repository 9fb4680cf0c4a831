//! Speed against error for a lit sphere: what `glsl-run bench` measures.
//!
//! For each point of the sweep — tessellation, per-vertex (the lecture's `gouraud`) or
//! per-fragment (`blinn-phong`) lighting, window size, MSAA — the median frame time over some
//! frames, the triangle count, the error against the exact f64 answer (`glsl-run-reference`,
//! interior pixels, 8-bit steps) and, when OpenGL is available, against real OpenGL drawing the
//! same program. [`markdown`], [`csv`], [`json`] format the table; [`plot`] draws error against
//! time on log axes with the Pareto front of each window size (no point of that size both
//! faster and more accurate) marked.

pub mod hard_cases;

use glsl_run_front::{SourceFile, Stage, Translation, translate};
use glsl_run_gpu::Gpu;
use glsl_run_image::compare;
use glsl_run_reference::{Shading, render as reference, score};
use glsl_run_scene::Scene;
use std::path::Path;
use std::time::{Duration, Instant};

#[derive(Clone, Debug)]
pub struct Options {
    pub tessellations: Vec<(u32, u32)>,
    pub sizes: Vec<u32>,
    pub samples: Vec<u32>,
    pub frames: usize,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            tessellations: vec![(8, 4), (16, 8), (32, 16), (64, 32), (128, 64), (256, 128), (512, 256), (1024, 512)],
            sizes: vec![256, 512, 1024],
            samples: vec![1, 4],
            frames: 10,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    pub segments: u32,
    pub rings: u32,
    /// `per-vertex` or `per-fragment`.
    pub lighting: &'static str,
    pub size: u32,
    pub samples: u32,
    pub triangles: usize,
    pub frame_ms: f64,
    /// Against the f64 reference, 8-bit steps, interior pixels.
    pub max_error: f64,
    pub mean_error: f64,
    /// Against real OpenGL: largest difference after the 3×3 neighbourhood minimum, and mean.
    pub gl_max: Option<u8>,
    pub gl_mean: Option<f64>,
    pub pareto: bool,
}

/// The two lecture programs the sweep compares, built in so `glsl-run bench` runs anywhere.
const PROGRAMS: [(&str, &str, &str); 2] = [
    ("gouraud", include_str!("../../../shaders-glsl/lecture/gouraud.vert"), include_str!("../../../shaders-glsl/lecture/gouraud.frag")),
    ("blinn-phong", include_str!("../../../shaders-glsl/lecture/blinn-phong.vert"), include_str!("../../../shaders-glsl/lecture/blinn-phong.frag")),
];

fn load(name: &str, vs: &str, fs: &str) -> Result<(Translation, String, String), String> {
    let files = [SourceFile::new(format!("{name}.vert"), vs.to_string()), SourceFile::new(format!("{name}.frag"), fs.to_string())];
    let t = translate(&files, &[(Stage::Vertex, 0), (Stage::Fragment, 1)]).map_err(|f| glsl_run_front::render_text(&f.diagnostics, &files))?;
    Ok((t, vs.to_string(), fs.to_string()))
}

fn median(mut v: Vec<Duration>) -> Duration {
    v.sort();
    v.get(v.len() / 2).copied().unwrap_or_default()
}

/// Runs the sweep. `progress(done, total, what)` is called before each point.
pub fn sweep(gpu: &Gpu, mut gl: Option<&mut glsl_run_gl::Gl>, o: &Options, progress: &mut dyn FnMut(usize, usize, &str)) -> Result<Vec<Point>, String> {
    let [g, b] = PROGRAMS;
    let programs = [("per-vertex", load(g.0, g.1, g.2)?), ("per-fragment", load(b.0, b.1, b.2)?)];
    let total = o.tessellations.len() * programs.len() * o.sizes.len() * o.samples.len();
    let mut points = Vec::with_capacity(total);
    let mut done = 0;
    for &size in &o.sizes {
        // The exact answer depends only on the window and the scene, not on the tessellation.
        let mut base = Scene::default_scene();
        base.window.size = [size, size];
        let exact = reference(&base, Shading::BlinnPhong, "linear")?;
        for &(segments, rings) in &o.tessellations {
            for (lighting, (t, vs, fs)) in &programs {
                for &samples in &o.samples {
                    progress(done, total, &format!("{segments}×{rings} {lighting} {size}² ×{samples}"));
                    done += 1;
                    let mut scene = base.clone();
                    scene.mesh.segments = Some(segments);
                    scene.mesh.rings = Some(rings);
                    scene.window.samples = Some(samples);
                    let mut p = glsl_run_render::prepare(gpu, t, &scene).map_err(|e| e.to_string())?;
                    let mut target = p.target(gpu).map_err(|e| e.to_string())?;
                    let mut times = Vec::with_capacity(o.frames);
                    for i in 0..o.frames + 2 {
                        let s = Instant::now();
                        p.frame(gpu, &mut target).map_err(|e| e.to_string())?;
                        gpu.wait();
                        if i >= 2 {
                            times.push(s.elapsed());
                        }
                    }
                    let img = target.read(gpu).map_err(|e| e.to_string())?;
                    let sc = score(&img, &exact).ok_or("size mismatch")?;
                    let (gl_max, gl_mean) = match gl.as_deref_mut() {
                        Some(gl) => match glsl_run_render::render_gl(gl, vs, fs, &p) {
                            Ok(gi) => compare(&img, &gi).map_or((None, None), |d| (Some(d.max_neighbourhood), Some(d.mean))),
                            Err(_) => (None, None),
                        },
                        None => (None, None),
                    };
                    points.push(Point {
                        segments,
                        rings,
                        lighting,
                        size,
                        samples,
                        triangles: p.triangles,
                        frame_ms: median(times).as_secs_f64() * 1e3,
                        max_error: sc.max,
                        mean_error: sc.mean,
                        gl_max,
                        gl_mean,
                        pareto: false,
                    });
                }
            }
        }
    }
    mark_pareto(&mut points);
    Ok(points)
}

/// A point is on the Pareto front of its window size when no other point of that size is at
/// least as fast and at least as accurate (mean error) and strictly better in one of the two
/// (a student picks a tessellation and a shading rate for the window they have).
fn mark_pareto(points: &mut [Point]) {
    let snapshot: Vec<(u32, f64, f64)> = points.iter().map(|p| (p.size, p.frame_ms, p.mean_error)).collect();
    for (i, p) in points.iter_mut().enumerate() {
        let (size, t, e) = snapshot[i];
        p.pareto = !snapshot.iter().enumerate().any(|(j, &(s2, t2, e2))| j != i && s2 == size && t2 <= t && e2 <= e && (t2 < t || e2 < e));
    }
}

fn gl_cells(p: &Point) -> (String, String) {
    (p.gl_max.map_or("–".into(), |m| m.to_string()), p.gl_mean.map_or("–".into(), |m| format!("{m:.3}")))
}

pub fn markdown(points: &[Point]) -> String {
    let mut s = String::from(
        "| tessellation | triangles | lighting | window | MSAA | frame (ms) | max error | mean error | vs GL (max) | vs GL (mean) | Pareto |\n|---|---:|---|---:|---:|---:|---:|---:|---:|---:|:-:|\n",
    );
    for p in points {
        let (gm, ga) = gl_cells(p);
        s.push_str(&format!(
            "| {}×{} | {} | {} | {}² | {} | {:.2} | {:.1} | {:.3} | {gm} | {ga} | {} |\n",
            p.segments,
            p.rings,
            p.triangles,
            p.lighting,
            p.size,
            p.samples,
            p.frame_ms,
            p.max_error,
            p.mean_error,
            if p.pareto { "★" } else { "" }
        ));
    }
    s
}

pub fn csv(points: &[Point]) -> String {
    let mut s = String::from("segments,rings,triangles,lighting,window,msaa,frame_ms,max_error,mean_error,gl_max,gl_mean,pareto\n");
    for p in points {
        let (gm, ga) = gl_cells(p);
        s.push_str(&format!(
            "{},{},{},{},{},{},{:.4},{:.3},{:.4},{},{},{}\n",
            p.segments, p.rings, p.triangles, p.lighting, p.size, p.samples, p.frame_ms, p.max_error, p.mean_error, gm, ga, p.pareto
        ));
    }
    s
}

pub fn json(points: &[Point]) -> serde_json::Value {
    serde_json::Value::Array(
        points
            .iter()
            .map(|p| {
                serde_json::json!({
                    "segments": p.segments, "rings": p.rings, "triangles": p.triangles, "lighting": p.lighting,
                    "window": p.size, "msaa": p.samples, "frame_ms": p.frame_ms, "max_error": p.max_error,
                    "mean_error": p.mean_error, "gl_max": p.gl_max, "gl_mean": p.gl_mean, "pareto": p.pareto,
                })
            })
            .collect(),
    )
}

const FONT: &[u8] = include_bytes!("../../../assets/DejaVuSansMono.ttf");

/// Mean error against frame time, log axes, Pareto front joined; one colour per window size,
/// circles per-vertex, triangles per-fragment, filled with MSAA 4.
pub fn plot(points: &[Point], path: &Path) -> Result<(), String> {
    use plotters::prelude::*;
    plotters::style::register_font("sans-serif", FontStyle::Normal, FONT).map_err(|_| "cannot load the plot font".to_string())?;
    let (w, h) = (1200u32, 800u32);
    let mut buf = vec![0u8; (w * h * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let tmin = points.iter().map(|p| p.frame_ms).fold(f64::INFINITY, f64::min).max(0.01) * 0.8;
        let tmax = points.iter().map(|p| p.frame_ms).fold(0.0, f64::max).max(tmin * 2.0) * 1.25;
        let emin = points.iter().map(|p| p.mean_error.max(0.01)).fold(f64::INFINITY, f64::min) * 0.8;
        let emax = points.iter().map(|p| p.mean_error.max(0.01)).fold(0.0, f64::max).max(emin * 2.0) * 1.25;
        let mut chart = ChartBuilder::on(&root)
            .caption("lit sphere: mean error vs frame time (lines: Pareto front per window; filled: MSAA 4)", ("sans-serif", 22))
            .margin(20)
            .x_label_area_size(55)
            .y_label_area_size(75)
            .build_cartesian_2d((tmin..tmax).log_scale(), (emin..emax).log_scale())
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc("median frame time (ms, log)")
            .y_desc("mean error vs exact f64 (8-bit steps, log)")
            .label_style(("sans-serif", 16))
            .axis_desc_style(("sans-serif", 18))
            .draw()
            .map_err(|e| e.to_string())?;
        let colours = [RGBColor(31, 119, 180), RGBColor(255, 127, 14), RGBColor(44, 160, 44), RGBColor(214, 39, 40)];
        let mut sizes: Vec<u32> = points.iter().map(|p| p.size).collect();
        sizes.sort();
        sizes.dedup();
        for (k, size) in sizes.iter().enumerate() {
            let c = colours[k % colours.len()];
            for lighting in ["per-vertex", "per-fragment"] {
                let pts: Vec<&Point> = points.iter().filter(|p| p.size == *size && p.lighting == lighting).collect();
                let series = pts.iter().map(|p| {
                    let style = if p.samples > 1 { c.filled() } else { c.stroke_width(2) };
                    (p.frame_ms, p.mean_error.max(0.01), style)
                });
                let label = format!("{size}² {lighting}");
                if lighting == "per-vertex" {
                    chart
                        .draw_series(series.map(|(x, y, s)| Circle::new((x, y), 6, s)))
                        .map_err(|e| e.to_string())?
                        .label(label)
                        .legend(move |(x, y)| Circle::new((x, y), 6, c.stroke_width(2)));
                } else {
                    chart
                        .draw_series(series.map(|(x, y, s)| TriangleMarker::new((x, y), 7, s)))
                        .map_err(|e| e.to_string())?
                        .label(label)
                        .legend(move |(x, y)| TriangleMarker::new((x, y), 7, c.stroke_width(2)));
                }
            }
        }
        for (k, size) in sizes.iter().enumerate() {
            let c = colours[k % colours.len()];
            let mut front: Vec<(f64, f64)> = points.iter().filter(|p| p.pareto && p.size == *size).map(|p| (p.frame_ms, p.mean_error.max(0.01))).collect();
            front.sort_by(|a, b| a.0.total_cmp(&b.0));
            let series = chart.draw_series(LineSeries::new(front, c.stroke_width(2))).map_err(|e| e.to_string())?;
            if k == 0 {
                series.label("Pareto front (per window)").legend(|(x, y)| PathElement::new([(x - 10, y), (x + 10, y)], BLACK.stroke_width(2)));
            }
        }
        chart
            .configure_series_labels()
            .label_font(("sans-serif", 16))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
    }
    let mut img = glsl_run_image::Image::new(w, h, [255; 4]);
    for (i, px) in buf.chunks_exact(3).enumerate() {
        img.data[i * 4..i * 4 + 3].copy_from_slice(px);
    }
    img.write_png(path).map_err(|e| e.to_string())
}

/// Translation costs per program: glsl-run's own work against naga's share (µs, medians).
/// `dir` holds `.vert`/`.frag` pairs (the lecture programs); without it, the two built in.
/// Median translation costs of one program, in µs: glsl-run's own steps and naga's (as timed
/// inside the translation), and the whole call timed from outside (which also holds what falls
/// between the steps); the target is `whole / naga` ≤ 1.2.
#[derive(Clone, Debug)]
pub struct TranslateCost {
    pub program: String,
    pub ours_us: f64,
    pub naga_us: f64,
    pub whole_us: f64,
}

impl TranslateCost {
    pub fn ratio(&self) -> f64 {
        self.whole_us / self.naga_us
    }
}

pub fn translate_costs(dir: Option<&Path>, iterations: usize) -> Result<Vec<TranslateCost>, String> {
    let mut programs: Vec<(String, String, String)> = Vec::new();
    match dir {
        Some(dir) => {
            let mut stems: Vec<String> = std::fs::read_dir(dir)
                .map_err(|e| format!("{}: {e}", dir.display()))?
                .flatten()
                .filter_map(|e| e.file_name().to_string_lossy().strip_suffix(".frag").map(str::to_string))
                .collect();
            stems.sort();
            for s in stems {
                let read = |e: &str| {
                    let p = dir.join(format!("{s}.{e}"));
                    std::fs::read_to_string(&p).map_err(|x| format!("{}: {x}", p.display()))
                };
                programs.push((s.clone(), read("vert")?, read("frag")?));
            }
        }
        None => programs.extend(PROGRAMS.iter().map(|(n, v, f)| (n.to_string(), v.to_string(), f.to_string()))),
    }
    let mut out = Vec::new();
    for (s, vs, fs) in programs {
        let files = [SourceFile::new(format!("{s}.vert"), vs), SourceFile::new(format!("{s}.frag"), fs)];
        let stages = [(Stage::Vertex, 0), (Stage::Fragment, 1)];
        let (mut ours, mut nagas, mut wholes) = (Vec::new(), Vec::new(), Vec::new());
        for i in 0..iterations + 20 {
            let start = std::time::Instant::now();
            let t = translate(&files, &stages).map_err(|_| format!("{s} does not translate"))?;
            let whole = start.elapsed();
            if i >= 20 {
                ours.push(t.timings.ours());
                nagas.push(t.timings.nagas());
                wholes.push(whole);
            }
        }
        let us = |v: Vec<std::time::Duration>| median(v).as_secs_f64() * 1e6;
        out.push(TranslateCost { program: s, ours_us: us(ours), naga_us: us(nagas), whole_us: us(wholes) });
    }
    Ok(out)
}
