//! Compile verdicts: does glsl-run accept or reject each program in `tests/verdicts/` as Mesa
//! (the platform's real OpenGL, llvmpipe through EGL) does?
//!
//! A program is a `.frag` (compiled for Mesa with a trivial vertex shader of the same `#version`
//! line) or a `.vert` + `.frag` pair sharing a stem. Each file opens with a comment naming the
//! GLSL rule it exercises, then Mesa's measured verdict as a marker line:
//! `// mesa: accept` or `// mesa: reject: <Mesa's first error line>`.
//!
//! `verdicts_agree_with_mesa` checks three things: every marker still matches live Mesa (a Mesa
//! upgrade that changes a verdict or a message is noticed); every program on which glsl-run's
//! verdict (`translate` Ok or Err) differs from Mesa's is listed in `tests/verdicts/KNOWN.txt`
//! with the reason; every listed program still differs (the list shrinks as the front end
//! learns GLSL's rules, and cannot go stale).
//!
//! `bless_mesa_markers` (ignored) rewrites the markers from live Mesa and prints the programs on
//! which glsl-run differs: `cargo test -p glsl-run-tests --test verdicts -- --ignored --nocapture`.

use glsl_run_front::{Stage, translate};
use glsl_run_tests::{Program, load, programs, root};
use std::collections::BTreeMap;

const BASE: &str = "tests/verdicts";
const KNOWN: &str = "tests/verdicts/KNOWN.txt";
const MARKER: &str = "// mesa:";

/// Mesa's verdict on a program: `None` accepts, `Some(line)` rejects with that log line.
type Verdict = Option<String>;

fn marker_text(v: &Verdict) -> String {
    match v {
        None => format!("{MARKER} accept"),
        Some(line) => format!("{MARKER} reject: {line}"),
    }
}

/// The marker of one file: `Err` when it has none or it is malformed.
fn marker(text: &str) -> Result<Verdict, String> {
    let line = text.lines().find(|l| l.starts_with(MARKER)).ok_or("no `// mesa: accept` or `// mesa: reject: LOG` line")?;
    let rest = line[MARKER.len()..].trim();
    if rest == "accept" {
        return Ok(None);
    }
    match rest.strip_prefix("reject:") {
        Some(log) => Ok(Some(log.trim().to_string())),
        None => Err(format!("malformed marker `{line}`")),
    }
}

/// The file opens with a comment (the rule and its spec section), then the marker.
fn check_header(text: &str) -> Result<(), String> {
    let mut lines = text.lines();
    match lines.next() {
        Some(l) if l.starts_with("//") && !l.starts_with(MARKER) => {}
        _ => return Err("does not open with a `//` comment naming the rule and its spec section".into()),
    }
    for l in lines {
        if l.starts_with(MARKER) {
            return Ok(());
        }
        if !l.starts_with("//") {
            return Err("the `// mesa:` marker must follow the opening comment".into());
        }
    }
    Err("no `// mesa:` marker".into())
}

/// The `#version` line of a shader, for the trivial stage that completes a one-stage program.
fn version_line(text: &str) -> String {
    text.lines().map(str::trim).find(|l| l.starts_with("#version")).map(|l| format!("{l}\n")).unwrap_or_default()
}

/// Compiles and links the program with Mesa; a fragment-only program gets a vertex shader that
/// only writes `gl_Position`, a vertex-only one an empty fragment shader.
fn mesa(gl: &mut glsl_run_gl::Gl, p: &Program, texts: &[String]) -> Verdict {
    let stage = |f: &std::path::PathBuf| Stage::from_path(&f.to_string_lossy());
    let (vs, fs, trivial) = match (p.files.as_slice(), texts) {
        ([a, _], [vs, fs]) if stage(a) == Some(Stage::Vertex) => (vs.clone(), fs.clone(), None),
        ([a], [t]) if stage(a) == Some(Stage::Vertex) => (t.clone(), format!("{}void main() {{}}\n", version_line(t)), Some("fragment")),
        ([_], [t]) => (format!("{}void main() {{ gl_Position = vec4(0.0); }}\n", version_line(t)), t.clone(), Some("vertex")),
        _ => panic!("{}: a program is a .frag or a .vert + .frag pair", p.stem),
    };
    let e = match gl.program(&vs, &fs) {
        Ok(_) => return None,
        Err(e) => e.to_string(),
    };
    if let Some(t) = trivial {
        assert!(!e.starts_with(&format!("the {t} shader")), "{}: the harness's trivial {t} shader failed: {e}", p.stem);
    }
    // `the fragment shader does not compile with RENDERER: LOG`: the log, without the renderer
    // (which names LLVM's version).
    let with = format!(" with {}: ", gl.renderer);
    let log = e.split_once(&with).map_or(e.as_str(), |(_, log)| log);
    Some(first_error(log))
}

/// The line of Mesa's log the marker records: its first error (a warning may come before it).
/// Errors with no source position (`error: …` from the linker, `0:0(0): error: …` from the
/// recursion check) come from walks over hash tables, in no fixed order: of those, the smallest.
fn first_error(log: &str) -> String {
    let errors: Vec<&str> = log.lines().map(str::trim).filter(|l| l.contains("error")).collect();
    let unplaced = |l: &&str| l.starts_with("error") || l.starts_with("0:0(0)");
    let first = match errors.first() {
        Some(f) if unplaced(f) => errors.iter().copied().filter(unplaced).min(),
        f => f.copied(),
    };
    first.or_else(|| log.lines().next()).unwrap_or("(empty log)").trim().to_string()
}

/// glsl-run's verdict: `Err` holds its first error.
fn glsl_run(p: &Program) -> Result<(), String> {
    let (files, stages) = load(p);
    match translate(&files, &stages) {
        Ok(_) => Ok(()),
        Err(f) => Err(f.diagnostics.iter().find(|d| d.is_error()).map_or_else(|| "(no error)".into(), |d| d.message.clone())),
    }
}

fn read_texts(p: &Program) -> Vec<String> {
    p.files.iter().map(|f| std::fs::read_to_string(f).unwrap_or_else(|e| panic!("{}: {e}", f.display()))).collect()
}

/// `KNOWN.txt`: `stem: reason` per line; `#` lines are comments.
fn known() -> BTreeMap<String, String> {
    let text = std::fs::read_to_string(root().join(KNOWN)).unwrap_or_else(|e| panic!("{KNOWN}: {e}"));
    let mut out = BTreeMap::new();
    for (n, l) in text.lines().enumerate() {
        let l = l.trim();
        if l.is_empty() || l.starts_with('#') {
            continue;
        }
        let (stem, why) = l.split_once(':').unwrap_or_else(|| panic!("{KNOWN}:{}: not `stem: reason`", n + 1));
        assert!(!why.trim().is_empty(), "{KNOWN}:{}: `{stem}` has no reason", n + 1);
        assert!(out.insert(stem.trim().to_string(), why.trim().to_string()).is_none(), "{KNOWN}:{}: `{stem}` listed twice", n + 1);
    }
    out
}

fn gl() -> glsl_run_gl::Gl {
    glsl_run_gl::Gl::new().expect("OpenGL through EGL is needed for these tests (Mesa's libegl-mesa0 and libgl1-mesa-dri)")
}

fn describe(ours: &Result<(), String>, mesa: &Verdict) -> String {
    let ours = match ours {
        Ok(()) => "glsl-run accepts".to_string(),
        Err(e) => format!("glsl-run rejects ({e})"),
    };
    match mesa {
        None => format!("{ours}; Mesa accepts"),
        Some(line) => format!("{ours}; Mesa rejects: {line}"),
    }
}

#[test]
fn verdicts_agree_with_mesa() {
    let start = std::time::Instant::now();
    let progs = programs(BASE);
    assert!(progs.len() >= 150, "only {} programs in {BASE}", progs.len());
    let known = known();
    let mut gl = gl();
    let mut problems = Vec::new();
    let (mut agree, mut differ) = (0, 0);
    for p in &progs {
        let texts = read_texts(p);
        let mut recorded: Option<Verdict> = None;
        for (f, t) in p.files.iter().zip(&texts) {
            let name = f.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
            if let Err(e) = check_header(t) {
                problems.push(format!("{name}: {e}"));
            }
            match marker(t) {
                Ok(v) if recorded.as_ref().is_some_and(|r| *r != v) => problems.push(format!("{name}: its marker differs from its pair's")),
                Ok(v) => recorded = Some(v),
                Err(e) => problems.push(format!("{name}: {e}")),
            }
        }
        let live = mesa(&mut gl, p, &texts);
        if let Some(r) = &recorded
            && *r != live
        {
            problems.push(format!(
                "{}: Mesa's verdict changed: the file says `{}`, Mesa now says `{}` (rerun with `-- --ignored` to rewrite the markers)",
                p.stem,
                marker_text(r),
                marker_text(&live)
            ));
        }
        let ours = glsl_run(p);
        let same = ours.is_ok() == live.is_none();
        match (same, known.get(&p.stem)) {
            (true, None) => agree += 1,
            (false, Some(_)) => differ += 1,
            (false, None) => problems.push(format!("{}: {} — fix it or list it in {KNOWN}", p.stem, describe(&ours, &live))),
            (true, Some(why)) => {
                problems.push(format!("{}: now agrees with Mesa ({}): remove it from {KNOWN} (`{why}`)", p.stem, describe(&ours, &live)));
            }
        }
    }
    for stem in known.keys() {
        if !progs.iter().any(|p| &p.stem == stem) {
            problems.push(format!("{KNOWN}: `{stem}` names no program"));
        }
    }
    eprintln!("verdicts: {agree} agree with Mesa, {differ} known differences ({:.1} s)", start.elapsed().as_secs_f64());
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// Rewrites every file's marker from live Mesa (the marker line is replaced in place, or
/// inserted after the opening comment, before Mesa compiles the file, so line numbers in the
/// log are the file's) and prints the programs on which glsl-run differs, one line each (the
/// stem and both verdicts: what a KNOWN.txt line starts from).
#[test]
#[ignore = "rewrites tests/verdicts/: run it after adding programs or upgrading Mesa"]
fn bless_mesa_markers() {
    let mut gl = gl();
    let placeholder = format!("{MARKER} ?");
    for p in programs(BASE) {
        let mut texts = read_texts(&p);
        for t in &mut texts {
            let lines: Vec<&str> = t.lines().collect();
            let out: Vec<String> = if let Some(i) = lines.iter().position(|l| l.starts_with(MARKER)) {
                lines.iter().enumerate().map(|(j, l)| if j == i { placeholder.clone() } else { (*l).to_string() }).collect()
            } else {
                let at = lines.iter().position(|l| !l.starts_with("//")).unwrap_or(lines.len());
                let mut v: Vec<String> = lines.iter().map(|l| (*l).to_string()).collect();
                v.insert(at, placeholder.clone());
                v
            };
            *t = out.join("\n") + "\n";
        }
        let live = mesa(&mut gl, &p, &texts);
        for (f, t) in p.files.iter().zip(&texts) {
            std::fs::write(f, t.replace(&placeholder, &marker_text(&live))).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        }
        let ours = glsl_run(&p);
        if ours.is_ok() != live.is_none() {
            println!("{}: {}", p.stem, describe(&ours, &live));
        }
    }
}
