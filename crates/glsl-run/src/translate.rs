//! `glsl-run translate`: shaders in, WGSL and a reflection out, diagnostics at the user's lines.

use crate::shaders::{LoadedProgram, ShaderArgs, load_program, resolve};
use anyhow::{Context, Result, bail};
use glsl_run_front::{SourceFile, Stage, render_json, render_text};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    shaders: ShaderArgs,
    /// The stage of the one file named: --vertex FILE and --fragment FILE say it for any file;
    /// this is kept for scripts written before them.
    #[arg(long, value_enum, hide = true)]
    stage: Option<StageArg>,
    /// Write <name>.vert.wgsl, <name>.frag.wgsl and <name>.reflect.json into DIR instead of
    /// printing the WGSL.
    #[arg(short = 'o', long = "out-dir", value_name = "DIR")]
    out_dir: Option<PathBuf>,
    /// How to print diagnostics (and, with json and no -o, the WGSL too).
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
    /// Print the GLSL 4.50 that glsl-run hands to naga instead of WGSL (for debugging).
    #[arg(long)]
    emit_glsl: bool,
    /// Translate the program as `render --check-nonfinite` runs it: every site where GLSL leaves
    /// the result undefined (`/` by zero, `pow`, `normalize`, `sqrt`, ...) checked and recorded
    /// into a storage buffer (listed in the reflection's `site_trace`), and the colour outputs
    /// checked for NaN and infinity
    #[arg(long)]
    check_nonfinite: bool,
}

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum StageArg {
    Vertex,
    Fragment,
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    Text,
    Json,
}

/// Reads a shader file (or stdin for `-`) into a [`SourceFile`].
pub fn read_source(path: &str) -> Result<std::result::Result<SourceFile, (SourceFile, glsl_run_front::Span)>> {
    let mut bytes = Vec::new();
    if path == "-" {
        std::io::stdin().read_to_end(&mut bytes).context("cannot read standard input")?;
    } else {
        let meta = std::fs::metadata(path).with_context(|| format!("cannot read {path}"))?;
        if meta.is_dir() {
            bail!("{path} is a directory, not a shader file");
        }
        if meta.len() > glsl_run_front::MAX_SOURCE_BYTES as u64 {
            bail!("{path} is {} bytes; shaders larger than {} MiB are refused", meta.len(), glsl_run_front::MAX_SOURCE_BYTES >> 20);
        }
        bytes = std::fs::read(path).with_context(|| format!("cannot read {path}"))?;
    }
    let name = if path == "-" { "<stdin>".to_string() } else { path.to_string() };
    Ok(SourceFile::from_bytes(name, bytes))
}

/// Writes `data` to `path` through a temporary file in the same folder, so the file is either
/// complete or absent.
pub fn write_atomic(path: &Path, data: &[u8]) -> Result<()> {
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    let result = (|| -> Result<()> {
        let mut f = std::fs::File::create(&tmp).with_context(|| format!("cannot create {}", tmp.display()))?;
        f.write_all(data).with_context(|| format!("cannot write {}", tmp.display()))?;
        f.sync_all().ok();
        std::fs::rename(&tmp, path).with_context(|| format!("cannot write {}", path.display()))?;
        Ok(())
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// The shaders of `translate`: its hidden `--stage S FILE` is `--S FILE`.
fn shader_args(args: &Args) -> Result<ShaderArgs> {
    let mut shaders = args.shaders.clone();
    if let Some(stage) = args.stage {
        let ([file], None, None) = (&shaders.files[..], &shaders.vertex, &shaders.fragment) else {
            bail!("--stage applies to a single file; say each file's stage with --vertex FILE and --fragment FILE")
        };
        let file = Some(file.clone());
        match stage {
            StageArg::Vertex => shaders.vertex = file,
            StageArg::Fragment => shaders.fragment = file,
        }
        shaders.files.clear();
    }
    Ok(shaders)
}

pub fn run(args: Args) -> u8 {
    crate::exit_code(run_inner(args), 2)
}

fn run_inner(args: Args) -> Result<u8> {
    let resolved = resolve(&shader_args(&args)?)?;
    let LoadedProgram { files, stages, reading: pre, notes } = load_program(&resolved)?;
    for n in &notes {
        eprintln!("{n}");
    }
    if pre.iter().any(glsl_run_front::Diagnostic::is_error) {
        print_diags(&pre, &files, args.format, None);
        return Ok(1);
    }
    let options = glsl_run_front::Options { check_nonfinite: args.check_nonfinite, ..args.shaders.options() };
    let t = match crate::shaders::translate_program(&files, &stages, pre, options) {
        Ok(t) => t,
        Err(f) => {
            print_diags(&f.diagnostics, &files, args.format, None);
            // What naga refused, to look at (and to report: such an error is glsl-run's bug).
            if args.emit_glsl && args.format == Format::Text {
                let mut out = std::io::stdout().lock();
                for (stage, text) in &f.naga_glsl {
                    writeln!(out, "// ---- {stage} stage, as handed to naga ----")?;
                    write!(out, "{text}")?;
                }
            }
            return Ok(1);
        }
    };
    if let Some(dir) = &args.out_dir {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
        let stem = &resolved.program;
        let mut outputs: Vec<(PathBuf, Vec<u8>)> = Vec::new();
        for s in &t.stages {
            let ext = match s.stage {
                Stage::Vertex => "vert",
                Stage::Fragment => "frag",
            };
            let body = if args.emit_glsl { &s.naga_glsl } else { &s.wgsl };
            let suffix = if args.emit_glsl { "glsl" } else { "wgsl" };
            outputs.push((dir.join(format!("{stem}.{ext}.{suffix}")), body.as_bytes().to_vec()));
        }
        let json = serde_json::to_string_pretty(&t.reflection)? + "\n";
        outputs.push((dir.join(format!("{stem}.reflect.json")), json.into_bytes()));
        for (p, d) in &outputs {
            write_atomic(p, d)?;
        }
        print_diags(&t.warnings, &files, args.format, None);
        if args.format == Format::Text {
            for (p, _) in &outputs {
                eprintln!("wrote {}", p.display());
            }
        }
    } else if args.format == Format::Json {
        let mut wgsl = serde_json::Map::new();
        for s in &t.stages {
            wgsl.insert(s.stage.name().into(), (if args.emit_glsl { &s.naga_glsl } else { &s.wgsl }).clone().into());
        }
        print_diags(&t.warnings, &files, args.format, Some(serde_json::Value::Object(wgsl)));
    } else {
        print_diags(&t.warnings, &files, args.format, None);
        let mut out = std::io::stdout().lock();
        for s in &t.stages {
            if t.stages.len() > 1 {
                writeln!(out, "// ---- {} stage ({}) ----", s.stage, files[s.file].name)?;
            }
            write!(out, "{}", if args.emit_glsl { &s.naga_glsl } else { &s.wgsl })?;
        }
    }
    Ok(0)
}

pub fn print_diags(diags: &[glsl_run_front::Diagnostic], files: &[SourceFile], format: Format, extra: Option<serde_json::Value>) {
    match format {
        Format::Text => {
            if !diags.is_empty() {
                eprint!("{}", render_text(diags, files));
            }
        }
        Format::Json => {
            let mut obj = serde_json::Map::new();
            obj.insert("diagnostics".into(), render_json(diags, files));
            obj.insert("errors".into(), diags.iter().filter(|d| d.is_error()).count().into());
            if let Some(w) = extra {
                obj.insert("wgsl".into(), w);
            }
            println!("{}", serde_json::Value::Object(obj));
        }
    }
}
