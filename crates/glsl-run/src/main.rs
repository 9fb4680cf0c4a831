//! The `glsl-run` command: argument parsing and output formatting over the library crates.
//!
//! Exit codes: 0 success (warnings allowed), 1 errors in the shaders (or failed tests), 2 usage
//! or I/O errors (and no graphics adapter). Outputs are written atomically: a failed run leaves
//! no partial file behind.

mod bench;
mod grade;
mod lab;
mod render;
mod shaders;
mod test;
mod translate;
mod watch;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "glsl-run", version, about = "Run classic OpenGL GLSL (1.10-4.10) programs on naga and wgpu")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Translate a GLSL program (a vertex and/or fragment shader) to WGSL plus a reflection.
    Translate(translate::Args),
    /// Render a program on a scene (default: a lit sphere) to a PNG.
    Render(render::Args),
    /// Run piglit `.shader_test` files: one PASS/FAIL/SKIP line per file.
    Test(test::Args),
    /// Speed against error for a lit sphere (tessellation, per-vertex or per-fragment lighting,
    /// window, MSAA) against the exact answer and real OpenGL; translation costs against naga's.
    Bench(bench::Args),
    /// Grade a lab's submissions (one folder per student) against its reference program on its
    /// scenes: report.html, results.json, results.csv.
    Grade(grade::Args),
    #[command(hide = true)]
    GradeWorker(grade::WorkerArgs),
    /// Check a lab before students submit: which scenes tell the usual mistakes apart.
    Lab {
        #[command(subcommand)]
        command: lab::Command,
    },
    /// Re-translate and re-render a program whenever a shader or the scene is saved; shader
    /// errors are printed at their lines and the last good picture is kept.
    Watch(watch::Args),
    /// List the graphics adapters wgpu finds, and the one `--backend auto` uses.
    Info {
        #[arg(long, value_enum, default_value = "auto")]
        backend: render::BackendArg,
    },
}

/// A command's exit code: its own, or `on_error` after printing the error.
fn exit_code(r: anyhow::Result<u8>, on_error: u8) -> u8 {
    r.unwrap_or_else(|e| {
        eprintln!("error: {e:#}");
        on_error
    })
}

fn info(backend: render::BackendArg) -> u8 {
    let all = glsl_run_gpu::adapters();
    if all.is_empty() {
        eprintln!("error: {}", glsl_run_gpu::GpuError::NoAdapter { which: String::new() });
        return 2;
    }
    println!("adapters:");
    for a in &all {
        println!("  {} — {} backend, {}{}, driver {}", a.name, a.backend, a.device_type, if a.is_cpu { " (CPU)" } else { "" }, a.driver);
    }
    match glsl_run_gpu::Gpu::new(backend.choice()) {
        Ok(g) => {
            println!("selected: {} ({} backend)", g.info.name, g.info.backend);
            0
        }
        Err(e) => {
            eprintln!("error: {e}");
            2
        }
    }
}

/// Mesa's Wayland probing (libwayland) prints `error: XDG_RUNTIME_DIR is invalid or not set in
/// the environment.` twice when the variable is unset or not an absolute path, which reads like
/// glsl-run's own error. Before any graphics code runs, glsl-run then runs itself again (exec:
/// the same process, arguments, standard streams and exit code) with the variable naming a
/// private directory: `glsl-run-runtime-<uid>` in the temporary folder, mode 0700, made if
/// missing and used only if it is a real directory of this user's that no one else can enter.
/// Anything that goes wrong leaves the environment as it was (the message is harmless).
#[cfg(unix)]
fn private_runtime_dir() {
    use std::os::unix::fs::{DirBuilderExt, MetadataExt, PermissionsExt};
    use std::os::unix::process::CommandExt;
    let valid = std::env::var_os("XDG_RUNTIME_DIR").is_some_and(|v| v.as_encoded_bytes().first() == Some(&b'/'));
    if valid {
        return;
    }
    // The owner of /proc/self is this process's user.
    let Ok(uid) = std::fs::metadata("/proc/self").map(|m| m.uid()) else { return };
    let dir = std::env::temp_dir().join(format!("glsl-run-runtime-{uid}"));
    let _ = std::fs::DirBuilder::new().mode(0o700).create(&dir);
    let private = std::fs::symlink_metadata(&dir).is_ok_and(|m| m.is_dir() && m.uid() == uid && m.permissions().mode() & 0o777 == 0o700);
    let (Ok(exe), true) = (std::env::current_exe(), private && dir.is_absolute()) else { return };
    let mut args = std::env::args_os();
    let mut again = std::process::Command::new(exe);
    if let Some(arg0) = args.next() {
        again.arg0(arg0);
    }
    // Returns only if the exec failed: carry on as we are.
    let _ = again.args(args).env("XDG_RUNTIME_DIR", &dir).exec();
}

#[cfg(not(unix))]
fn private_runtime_dir() {}

fn main() -> ExitCode {
    private_runtime_dir();
    let cli = Cli::parse();
    let code = match cli.command {
        Command::Translate(args) => translate::run(args),
        Command::Render(args) => render::run(args),
        Command::Test(args) => test::run(args),
        Command::Bench(args) => bench::run(args),
        Command::Grade(args) => grade::run(args),
        Command::GradeWorker(args) => grade::worker(args),
        Command::Lab { command } => lab::run(command),
        Command::Watch(args) => watch::run(args),
        Command::Info { backend } => info(backend),
    };
    ExitCode::from(code)
}
