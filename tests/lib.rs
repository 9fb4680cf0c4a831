//! Shared helpers for the integration tests: where the repository is, the programs in a
//! folder (a program is the `.vert`/`.frag` files sharing a stem in one directory), and the
//! external command-line tools some tests run when they are installed (`naga`, `tint`), so
//! that every test treats a missing tool the same way: a failure in CI, a note elsewhere.

use std::path::{Path, PathBuf};

pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().map(Path::to_path_buf).unwrap_or_default()
}

#[derive(Clone, Debug)]
pub struct Program {
    /// Path of the directory relative to the repository root, with `/`.
    pub dir: String,
    pub stem: String,
    /// Shader files, vertex first.
    pub files: Vec<PathBuf>,
}

impl Program {
    /// `lecture/directional-light` for `shaders-glsl/lecture/directional-light.*`.
    pub fn id(&self, base: &str) -> String {
        let d = self.dir.strip_prefix(base).unwrap_or(&self.dir).trim_matches('/');
        if d.is_empty() { self.stem.clone() } else { format!("{d}/{}", self.stem) }
    }

    pub fn snapshot_name(&self, base: &str) -> String {
        self.id(base).replace('/', "__")
    }
}

fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(rd) = std::fs::read_dir(dir) else { return };
    let mut entries: Vec<PathBuf> = rd.filter_map(|e| e.ok().map(|e| e.path())).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            walk(&p, out);
        } else {
            out.push(p);
        }
    }
}

/// Every program under `base` (relative to the root), sorted.
pub fn programs(base: &str) -> Vec<Program> {
    let mut files = Vec::new();
    walk(&root().join(base), &mut files);
    let mut progs: Vec<Program> = Vec::new();
    for f in files {
        let Some(name) = f.to_str() else { continue };
        let Some(stage) = glsl_run_front::Stage::from_path(name) else { continue };
        let stem = f.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        let dir = f.parent().and_then(|p| p.strip_prefix(root()).ok()).map(|p| p.to_string_lossy().replace('\\', "/")).unwrap_or_default();
        match progs.iter_mut().find(|p| p.dir == dir && p.stem == stem) {
            Some(p) => {
                if stage == glsl_run_front::Stage::Vertex {
                    p.files.insert(0, f);
                } else {
                    p.files.push(f);
                }
            }
            None => progs.push(Program { dir, stem, files: vec![f] }),
        }
    }
    progs.sort_by(|a, b| (&a.dir, &a.stem).cmp(&(&b.dir, &b.stem)));
    progs
}

/// Loads a program's files as the CLI does (names relative to the root, with `/`).
pub fn load(p: &Program) -> (Vec<glsl_run_front::SourceFile>, Vec<(glsl_run_front::Stage, usize)>) {
    let mut files = Vec::new();
    let mut stages = Vec::new();
    for f in &p.files {
        let bytes = std::fs::read(f).unwrap_or_default();
        let name = f.strip_prefix(root()).unwrap_or(f).to_string_lossy().replace('\\', "/");
        let sf = match glsl_run_front::SourceFile::from_bytes(name, bytes) {
            Ok(s) | Err((s, _)) => s,
        };
        let stage = glsl_run_front::Stage::from_path(&f.to_string_lossy()).unwrap_or(glsl_run_front::Stage::Fragment);
        stages.push((stage, files.len()));
        files.push(sf);
    }
    (files, stages)
}

/// Runs an external tool; `Err` holds its output when it fails.
pub fn run_tool(cmd: &str, args: &[&str]) -> Result<(), String> {
    match std::process::Command::new(cmd).args(args).output() {
        Ok(o) if o.status.success() => Ok(()),
        Ok(o) => Err(format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr))),
        Err(e) => Err(format!("cannot run `{cmd}`: {e}")),
    }
}

/// A command-line tool a test runs when it is installed, and how a person installs it.
#[derive(Clone, Copy, Debug)]
pub struct ExternalTool {
    pub command: &'static str,
    pub install_hint: &'static str,
}

/// The WGSL validators outside this process, each with the arguments that follow the file's path.
pub const EXTERNAL_WGSL_VALIDATORS: [(ExternalTool, &[&str]); 2] = [
    (ExternalTool { command: "naga", install_hint: "`cargo install naga-cli --version 30.0.1`" }, &[]),
    (
        ExternalTool { command: "tint", install_hint: "a build of Dawn's `tint` target, https://dawn.googlesource.com/dawn; it is in no package registry" },
        &["--format", "wgsl", "-o", "/dev/null"],
    ),
];

/// Whether the tests run in continuous integration, where a missing tool is a failure: `CI` set
/// to anything but empty, `0` or `false` (CI systems set it themselves; insta reads `0` and `false`
/// as unset too).
pub fn running_in_ci() -> bool {
    std::env::var_os("CI").is_some_and(|v| !v.is_empty() && v != "0" && v != "false")
}

/// Whether `command` can be started from `PATH` (any exit status counts: only "not found" does not).
pub fn tool_is_installed(command: &str) -> bool {
    let started = std::process::Command::new(command)
        .arg("--help")
        .stdin(std::process::Stdio::null())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status();
    !matches!(started, Err(e) if e.kind() == std::io::ErrorKind::NotFound)
}

/// Writes a line to the process's standard error past libtest's output capture (`eprintln!` is
/// captured and only shown for a failing test), so a skipped check is seen in every run.
pub fn note_past_capture(line: &str) {
    use std::io::Write;
    let _ = writeln!(std::io::stderr().lock(), "{line}");
}

/// The tools of `wanted` installed here. A missing one is, in CI, an error naming it with its
/// install hint (returned for the test to fail with, after it has run the tools it has), and
/// elsewhere a note on standard error that `check` skipped it.
pub fn installed_tools<T: Copy>(wanted: &[(ExternalTool, T)], check: &str) -> (Vec<(ExternalTool, T)>, Vec<String>) {
    let mut installed = Vec::new();
    let mut errors = Vec::new();
    for &(tool, extra) in wanted {
        if tool_is_installed(tool.command) {
            installed.push((tool, extra));
        } else if running_in_ci() {
            errors.push(format!("`{}` is not on PATH and CI is set, so {check} cannot skip it (install: {})", tool.command, tool.install_hint));
        } else {
            note_past_capture(&format!(
                "note: {check} skipped the `{}` validator: not on PATH (install: {}); with CI set this is a failure",
                tool.command, tool.install_hint
            ));
        }
    }
    (installed, errors)
}
