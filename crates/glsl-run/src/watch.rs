//! `glsl-run watch`: for students — re-translate and re-render whenever a shader (or the scene)
//! is saved, print the diagnostics at their lines, keep the last good picture, never exit on a
//! shader error. The files are polled (every 200 ms) for a new modification time or size.

use crate::render::{BackendArg, ChosenScene, choose_scene};
use crate::shaders::{LoadedProgram, ShaderArgs, load_program, resolve};
use crate::translate::{Format, print_diags};
use anyhow::Result;
use glsl_run_gpu::Gpu;
use std::path::PathBuf;
use std::time::{Duration, SystemTime};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    shaders: ShaderArgs,
    /// Scene file (TOML), watched too; without it, the scene `scenes/lecture-scenes.toml` maps a
    /// lecture program to (watched too), else a lit sphere with one directional light.
    #[arg(long, value_name = "SCENE")]
    scene: Option<PathBuf>,
    /// A uniform's value by its GL name, over the scene and the conventions (repeatable):
    /// `--set Shininess=64 --set Lights[2].color=1,0,0 --set useTexture=true`.
    #[arg(long, value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Output PNG [default: <program name>.png].
    #[arg(short, long, value_name = "PNG")]
    output: Option<PathBuf>,
    /// The picture of fragment output location N (programs with several outputs) instead of
    /// output 0; `all`: one PNG per location the program writes (<out>.out<N>.png)
    #[arg(long, value_name = "N|all")]
    fragment_output: Option<String>,
    #[arg(long, value_enum, default_value = "auto")]
    backend: BackendArg,
}

fn stamp(paths: &[PathBuf]) -> Vec<Option<(SystemTime, u64)>> {
    paths.iter().map(|p| std::fs::metadata(p).ok().and_then(|m| Some((m.modified().ok()?, m.len())))).collect()
}

pub fn run(args: Args) -> u8 {
    crate::exit_code(run_inner(args), 2)
}

fn run_inner(args: Args) -> Result<u8> {
    let resolved = resolve(&args.shaders)?;
    // Said once, before watching (which locations exist is checked at each render).
    args.fragment_output.as_deref().map(crate::render::parse_fragment_output).transpose()?;
    // A malformed --set would fail every render: said once, before watching.
    for a in &args.set {
        glsl_run_scene::Scene::default_scene().set_uniform(a).map_err(anyhow::Error::msg)?;
    }
    let gpu = Gpu::new(args.backend.choice())?;
    let output = args.output.clone().unwrap_or_else(|| PathBuf::from(format!("{}.png", resolved.program)));
    let mut watched: Vec<PathBuf> = resolved.shaders.iter().filter(|n| n.path != "-").map(|n| PathBuf::from(&n.path)).collect();
    if let Some(s) = &args.scene {
        watched.push(s.clone());
    } else if let Ok(ChosenScene { lecture_scene: Some(file), .. }) = choose_scene(None, &resolved, &[]) {
        eprintln!("scenes/lecture-scenes.toml maps this lecture program to {}; --scene draws it on another", file.display());
        watched.push(file);
    }
    eprintln!(
        "watching {} (Ctrl-C stops); the picture goes to {}",
        watched.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(", "),
        output.display()
    );
    let mut last = None;
    loop {
        let now = stamp(&watched);
        if last.as_ref() != Some(&now) {
            last = Some(now);
            once(&gpu, &args, &output);
        }
        std::thread::sleep(Duration::from_millis(200));
    }
}

/// One translate and render; every failure is printed, none ends the watch.
fn once(gpu: &Gpu, args: &Args, output: &std::path::Path) {
    let stamp = chrono_free_time();
    let resolved = match resolve(&args.shaders) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("[{stamp}] error: {e:#} (keeping the last picture)");
            return;
        }
    };
    let LoadedProgram { files, stages, reading: pre, notes } = match load_program(&resolved) {
        Ok(x) => x,
        Err(e) => {
            eprintln!("[{stamp}] error: {e:#} (keeping the last picture)");
            return;
        }
    };
    for n in &notes {
        eprintln!("{n}");
    }
    if pre.iter().any(glsl_run_front::Diagnostic::is_error) {
        print_diags(&pre, &files, Format::Text, None);
        eprintln!("[{stamp}] not rendered: fix the errors above (keeping the last picture)");
        return;
    }
    let t = match crate::shaders::translate_program(&files, &stages, pre, args.shaders.options()) {
        Ok(t) => t,
        Err(f) => {
            print_diags(&f.diagnostics, &files, Format::Text, None);
            eprintln!("[{stamp}] not rendered: fix the errors above (keeping the last picture)");
            return;
        }
    };
    print_diags(&t.warnings, &files, Format::Text, None);
    let scene = match choose_scene(args.scene.as_deref(), &resolved, &args.set) {
        Ok(chosen) => chosen.scene,
        Err(e) => {
            eprintln!("[{stamp}] error: {e:#} (keeping the last picture)");
            return;
        }
    };
    let chosen = args.fragment_output.as_deref().and_then(|s| crate::render::parse_fragment_output(s).ok());
    let pictures = match crate::render::output_pictures(&t.reflection, chosen, output) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("[{stamp}] error: {e:#} (keeping the last picture)");
            return;
        }
    };
    let locations: Vec<u32> = pictures.iter().map(|(l, _)| *l).collect();
    match glsl_run_render::render_outputs(gpu, &t, &scene, &locations, &mut Default::default()) {
        Ok((images, _)) => {
            for ((_, path), img) in pictures.iter().zip(&images) {
                match img.write_png(path) {
                    Ok(()) => eprintln!("[{stamp}] rendered → {}", path.display()),
                    Err(e) => eprintln!("[{stamp}] error: {e}"),
                }
            }
        }
        Err(e) => eprintln!("[{stamp}] error: {e} (keeping the last picture)"),
    }
}

/// Wall-clock time of day (UTC), HH:MM:SS.
fn chrono_free_time() -> String {
    let s = SystemTime::now().duration_since(SystemTime::UNIX_EPOCH).map_or(0, |d| d.as_secs()) % 86_400;
    format!("{:02}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60)
}
