//! The `glsl-run` command: argument parsing and output formatting over the library crates.
//!
//! Exit codes: 0 success (warnings allowed), 1 errors in the shaders (or failed tests), 2 usage
//! or I/O errors. Outputs are written atomically: a failed run leaves no partial file behind.

mod translate;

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
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let code = match cli.command {
        Command::Translate(args) => translate::run(args),
    };
    ExitCode::from(code)
}
