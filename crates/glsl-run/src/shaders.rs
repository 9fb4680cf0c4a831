//! Which files make a program, and the stage of each, for every command that takes shaders
//! (`translate`, `render`, `watch`): course repositories name their shaders in a dozen ways
//! (`phong.vert`, `phong.vs.glsl`, `phong_vs.glsl`, `vertshader_phong.glsl`, `shader1.glsl`),
//! and a student should not have to rename them.
//!
//! A file's stage is, in this order: what `--vertex FILE`/`--fragment FILE` say; what its name
//! says ([`name_says`], from the tables below, the one place the naming rules are written; the
//! `--help` text is made from them); the stage left over when the program's other file is
//! known; what its contents say ([`contents_say`]: built-ins and keywords only one stage has).
//! A path that is no file and whose name tells no stage names a program by its stem
//! ([`find_by_stem`]: `shaders/phong` is `shaders/phong.vert` and `shaders/phong.frag`, or
//! `phong_vs.glsl` and `phong_fs.glsl`, ...).

use anyhow::{Result, bail};
use glsl_run_front::{SourceFile, Stage, TokenKind, tokens};
use std::path::Path;

const VERTEX: Stage = Stage::Vertex;
const FRAGMENT: Stage = Stage::Fragment;

/// A file's last extension that names its stage: `phong.vert`, `basic.vertexshader`.
const STAGE_EXTENSIONS: &[(&str, Stage)] = &[
    ("vert", VERTEX),
    ("vs", VERTEX),
    ("vsh", VERTEX),
    ("vertex", VERTEX),
    ("vshader", VERTEX),
    ("vertexshader", VERTEX),
    ("glslv", VERTEX),
    ("frag", FRAGMENT),
    ("fs", FRAGMENT),
    ("fsh", FRAGMENT),
    ("fragment", FRAGMENT),
    ("fshader", FRAGMENT),
    ("fragmentshader", FRAGMENT),
    ("glslf", FRAGMENT),
];

/// Extensions that say "GLSL text" and no stage; the stage is then read in the extension before
/// (`phong.vert.glsl`, `phong.frag.txt`) or in the words of the stem (`phong_vs.glsl`).
const TEXT_EXTENSIONS: &[&str] = &["glsl", "txt", "shader"];

/// Extensions that name a stage only before a text extension: `phong.v.glsl`, `phong.f.glsl`
/// (alone, `.v` is Verilog and `.f` Fortran).
const STAGE_EXTENSIONS_BEFORE_TEXT: &[(&str, Stage)] = &[("v", VERTEX), ("f", FRAGMENT)];

/// Words of a name (split at `_ - . space`, at a change of case and between letters and digits;
/// compared in lower case) that name a stage: `phong_vs.glsl`, `vertshader_phong.glsl`,
/// `basic_vertex.glsl`, `PhongVertexShader.glsl`.
const STAGE_WORDS: &[(&str, Stage)] = &[
    ("vert", VERTEX),
    ("vertex", VERTEX),
    ("vs", VERTEX),
    ("vsh", VERTEX),
    ("vshader", VERTEX),
    ("vertshader", VERTEX),
    ("vertexshader", VERTEX),
    ("frag", FRAGMENT),
    ("fragment", FRAGMENT),
    ("fs", FRAGMENT),
    ("fsh", FRAGMENT),
    ("fshader", FRAGMENT),
    ("fragshader", FRAGMENT),
    ("fragmentshader", FRAGMENT),
];

/// Words that say nothing of the program either: `phong_vertex_shader.glsl` is program `phong`.
const FILLER_WORDS: &[&str] = &["shader"];

/// Identifiers only a vertex shader may use (GLSL 1.10 to 4.10): naming one makes a file
/// whose name tells nothing a vertex shader.
const VERTEX_ONLY: &[&str] = &[
    "gl_Position",
    "gl_PointSize",
    "gl_ClipVertex",
    "gl_VertexID",
    "gl_InstanceID",
    "gl_Vertex",
    "gl_Normal",
    "gl_FogCoord",
    "gl_MultiTexCoord0",
    "gl_MultiTexCoord1",
    "gl_MultiTexCoord2",
    "gl_MultiTexCoord3",
    "gl_MultiTexCoord4",
    "gl_MultiTexCoord5",
    "gl_MultiTexCoord6",
    "gl_MultiTexCoord7",
    "gl_FrontColor",
    "gl_BackColor",
    "gl_FrontSecondaryColor",
    "gl_BackSecondaryColor",
    "ftransform",
    "attribute",
];

/// Identifiers only a fragment shader may use: naming one makes such a file a fragment shader.
const FRAGMENT_ONLY: &[&str] = &[
    "gl_FragColor",
    "gl_FragData",
    "gl_FragCoord",
    "gl_FragDepth",
    "gl_FrontFacing",
    "gl_PointCoord",
    "gl_SampleID",
    "gl_SamplePosition",
    "gl_SampleMask",
    "gl_SampleMaskIn",
    "discard",
    "dFdx",
    "dFdy",
    "fwidth",
    "dFdxFine",
    "dFdyFine",
    "dFdxCoarse",
    "dFdyCoarse",
    "fwidthFine",
    "fwidthCoarse",
    "interpolateAtCentroid",
    "interpolateAtSample",
    "interpolateAtOffset",
];

fn lookup(table: &[(&str, Stage)], word: &str) -> Option<Stage> {
    table.iter().find(|(w, _)| *w == word).map(|(_, s)| *s)
}

/// The naming rules as `--help` shows them, made from the tables.
pub fn naming_help() -> String {
    let of = |table: &[(&str, Stage)], stage: Stage, prefix: &str| {
        table.iter().filter(|(_, s)| *s == stage).map(|(w, _)| format!("{prefix}{w}")).collect::<Vec<_>>().join(" ")
    };
    format!(
        "Shader files: a vertex and a fragment shader, or one of them; `-` reads standard input. A path that is no file \
         and whose name tells no stage names a program by its stem: `shaders/phong` is the vertex and the fragment shader in \
         shaders/ whose names, without what tells the stage, are `phong` (phong.vert, phong.vs.glsl, phong_vs.glsl, \
         vertshader_phong.glsl, Phong-Vertex.glsl, ...; the closest spelling wins, two equally close ones are an error).\n\n\
         A file's stage comes from --vertex/--fragment, else from its name (case does not matter):\n  \
         - its extension: vertex: {}; fragment: {}\n  \
         - before a text extension ({}): the same, and .v / .f (phong.vert.glsl, phong.v.glsl)\n  \
         - else a word of its name (split at _ - . and case changes): vertex: {}; fragment: {} (phong_vs.glsl, \
         vertshader_phong.glsl, basic_vertex.glsl)\n\
         else, when the program's other file has a stage, the other stage; else from its contents (for files with a text \
         extension or none, and standard input): vertex when it names {}, ... or `attribute`; fragment when it names \
         gl_FragColor, gl_FragData, gl_FragCoord, discard, dFdx, ... or, naming neither, declares a global `out`.",
        of(STAGE_EXTENSIONS, VERTEX, "."),
        of(STAGE_EXTENSIONS, FRAGMENT, "."),
        TEXT_EXTENSIONS.iter().map(|e| format!(".{e}")).collect::<Vec<_>>().join(" "),
        of(STAGE_WORDS, VERTEX, ""),
        of(STAGE_WORDS, FRAGMENT, ""),
        VERTEX_ONLY[..3].join(", "),
    )
}

/// What a file's name says about its stage.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum NameSays {
    /// The name names a stage. `how` says by what (for messages); `program` is the name
    /// without what tells the stage and without text extensions (`phong` for `phong_vs.glsl`);
    /// `by_extension` tells an extension from a word (the stem search prefers extensions).
    Stage { stage: Stage, how: String, program: String, by_extension: bool },
    /// A GLSL name (a text extension, or none) that names no stage, or words of both stages;
    /// `tried` says what was looked at.
    Nothing { tried: String, program: String, has_extension: bool },
    /// An extension of another kind of file (`.md`, `.wgsl`, `.png`): not guessed from contents.
    OtherFormat { extension: String },
}

fn is_separator(c: char) -> bool {
    matches!(c, '_' | '-' | '.' | ' ')
}

/// The words of `text` with their byte ranges: split at separators, at a lower-to-upper change
/// of case (`phongVS`), before the last capital of a run followed by a small letter
/// (`GLSLVertex`), and between letters and digits (`frag2`).
fn words(text: &str) -> Vec<(String, std::ops::Range<usize>)> {
    let chars: Vec<(usize, char)> = text.char_indices().collect();
    let mut out = Vec::new();
    let mut start: Option<usize> = None;
    for (k, &(i, c)) in chars.iter().enumerate() {
        if !c.is_alphanumeric() {
            if let Some(s) = start.take() {
                out.push((text[s..i].to_lowercase(), s..i));
            }
            continue;
        }
        if let Some(s) = start
            && k > 0
        {
            let prev = chars[k - 1].1;
            let next = chars.get(k + 1).map(|x| x.1);
            let case_change = prev.is_lowercase() && c.is_uppercase();
            let acronym_end = prev.is_uppercase() && c.is_uppercase() && next.is_some_and(char::is_lowercase);
            let digit_change = prev.is_ascii_digit() != c.is_ascii_digit();
            if case_change || acronym_end || digit_change {
                out.push((text[s..i].to_lowercase(), s..i));
                start = Some(i);
            }
        }
        if start.is_none() {
            start = Some(i);
        }
    }
    if let Some(s) = start {
        out.push((text[s..].to_lowercase(), s..text.len()));
    }
    out
}

/// `text` without the byte ranges `cut`, runs of separators left where they were made one, and
/// none at either end: `phong_vertex_lit` without `vertex` is `phong_lit`.
fn without(text: &str, cut: &[std::ops::Range<usize>]) -> String {
    let kept: String = text.char_indices().filter(|(i, _)| !cut.iter().any(|r| r.contains(i))).map(|(_, c)| c).collect();
    let mut out = String::new();
    for c in kept.chars() {
        if is_separator(c) && out.chars().last().is_some_and(is_separator) {
            continue;
        }
        out.push(c);
    }
    out.trim_matches(is_separator).to_string()
}

/// What the file name `name` (no folder) says about its stage, by the tables above.
pub fn name_says(name: &str) -> NameSays {
    let mut parts: Vec<&str> = name.split('.').collect();
    // A leading dot (a hidden file) belongs to the stem.
    if parts.first() == Some(&"") && parts.len() > 1 {
        parts.remove(0);
        parts[0] = &name[..parts[0].len() + 1];
    }
    let has_extension = parts.len() > 1;
    let lower: Vec<String> = parts.iter().map(|p| p.to_ascii_lowercase()).collect();
    let stem_of = |n: usize| parts[..n].join(".");
    if let Some(last) = lower.last().filter(|_| has_extension) {
        if let Some(stage) = lookup(STAGE_EXTENSIONS, last) {
            return NameSays::Stage {
                stage,
                how: format!("its extension `.{}`", parts[parts.len() - 1]),
                program: stem_of(parts.len() - 1),
                by_extension: true,
            };
        }
        if !TEXT_EXTENSIONS.contains(&last.as_str()) {
            return NameSays::OtherFormat { extension: parts[parts.len() - 1].to_string() };
        }
    }
    // Drop the text extensions (`x.frag.glsl.txt`), then look at the extension before them.
    let mut n = parts.len();
    while n > 1 && TEXT_EXTENSIONS.contains(&lower[n - 1].as_str()) {
        n -= 1;
    }
    if n > 1 {
        let e = &lower[n - 1];
        if let Some(stage) = lookup(STAGE_EXTENSIONS, e).or_else(|| lookup(STAGE_EXTENSIONS_BEFORE_TEXT, e)) {
            return NameSays::Stage {
                stage,
                how: format!("the extension `.{}` before `.{}`", parts[n - 1], parts[n..].join(".")),
                program: stem_of(n - 1),
                by_extension: true,
            };
        }
    }
    let stem = stem_of(n);
    let ws = words(&stem);
    let staged: Vec<(Stage, &str)> = ws.iter().filter_map(|(w, _)| lookup(STAGE_WORDS, w).map(|s| (s, w.as_str()))).collect();
    let tried = if has_extension {
        format!("its extension `.{}` names no stage, nor do the words of `{stem}`", parts[parts.len() - 1])
    } else {
        format!("it has no extension, and the words of `{stem}` name no stage")
    };
    match staged.first() {
        Some(&(stage, word)) if staged.iter().all(|(s, _)| *s == stage) => {
            let cut: Vec<_> =
                ws.iter().filter(|(w, _)| lookup(STAGE_WORDS, w).is_some() || FILLER_WORDS.contains(&w.as_str())).map(|(_, r)| r.clone()).collect();
            NameSays::Stage { stage, how: format!("the word `{word}` in its name"), program: without(&stem, &cut), by_extension: false }
        }
        Some(_) => {
            let listed: Vec<String> = staged.iter().map(|(s, w)| format!("`{w}` ({s})")).collect();
            NameSays::Nothing { tried: format!("its name has words of both stages: {}", listed.join(", ")), program: stem, has_extension }
        }
        None => NameSays::Nothing { tried, program: stem, has_extension },
    }
}

/// Where in a file its contents showed a stage.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Evidence {
    pub what: String,
    pub line: usize,
    pub column: usize,
}

/// What a file's contents say about its stage.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ContentsSay {
    /// `why` names the first identifier that tells; `at` is where it is.
    Stage {
        stage: Stage,
        why: String,
        at: Evidence,
    },
    Nothing {
        why: String,
    },
}

/// The stage a shader's text shows, by a scan of its tokens (comments skipped): an identifier
/// only one stage may use (`VERTEX_ONLY`, `FRAGMENT_ONLY`) decides; failing those, a global
/// `out` declaration makes a fragment shader (a vertex shader writes `gl_Position`).
pub fn contents_say(file: &SourceFile) -> ContentsSay {
    let text = &file.text;
    let mut first_vertex: Option<Evidence> = None;
    let mut first_fragment: Option<Evidence> = None;
    let mut global_out: Option<Evidence> = None;
    let mut depth = 0i64;
    let evidence = |what: &str, start: u32| {
        let (line, column) = file.line_col(start);
        Evidence { what: what.to_string(), line, column }
    };
    for t in tokens(text) {
        let word = &text[t.span.range()];
        match t.kind {
            TokenKind::Punctuator => match word {
                "{" | "(" | "[" => depth += 1,
                "}" | ")" | "]" => depth -= 1,
                _ => {}
            },
            TokenKind::Identifier => {
                if first_vertex.is_none() && VERTEX_ONLY.contains(&word) {
                    first_vertex = Some(evidence(word, t.span.start));
                } else if first_fragment.is_none() && FRAGMENT_ONLY.contains(&word) {
                    first_fragment = Some(evidence(word, t.span.start));
                } else if global_out.is_none() && depth == 0 && word == "out" {
                    global_out = Some(evidence(word, t.span.start));
                }
            }
            TokenKind::Number => {}
        }
    }
    let at = |e: &Evidence| format!("`{}` at {}:{}", e.what, e.line, e.column);
    match (first_vertex, first_fragment, global_out) {
        (Some(v), None, _) => ContentsSay::Stage { stage: VERTEX, why: format!("it names `{}`, which only a vertex shader may", v.what), at: v },
        (None, Some(f), _) => ContentsSay::Stage { stage: FRAGMENT, why: format!("it names `{}`, which only a fragment shader may", f.what), at: f },
        (Some(v), Some(f), _) => ContentsSay::Nothing {
            why: format!("its contents name both {}, which only a vertex shader may, and {}, which only a fragment shader may", at(&v), at(&f)),
        },
        (None, None, Some(o)) => {
            ContentsSay::Stage { stage: FRAGMENT, why: "it declares a global `out` and names no vertex-only built-in such as `gl_Position`".into(), at: o }
        }
        (None, None, None) => ContentsSay::Nothing {
            why: "its contents name no built-in only one stage has (gl_Position, gl_FragColor, gl_FragCoord, discard, ...) and declare no global `out`".into(),
        },
    }
}

/// The shaders a program is made of, as the commands take them.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct ShaderArgs {
    /// Shader files: a vertex and a fragment shader, or one path without extension naming both
    /// (`shaders-glsl/lecture/phong`). `-` reads standard input.
    #[arg(num_args = 0..=2, value_name = "SHADER", required_unless_present_any = ["vertex", "fragment"], long_help = naming_help())]
    pub files: Vec<String>,
    /// The vertex shader, whatever its name says (`-`: standard input).
    #[arg(long, value_name = "FILE")]
    pub vertex: Option<String>,
    /// The fragment shader, whatever its name says (`-`: standard input).
    #[arg(long, value_name = "FILE")]
    pub fragment: Option<String>,
    /// The function a subroutine uniform calls (GLSL 4.00), e.g. `shadeModel=phongModel`;
    /// repeatable. One not given calls the first function of its type, with a warning.
    #[arg(long = "subroutine", value_name = "UNIFORM=FUNCTION", value_parser = subroutine_choice)]
    pub subroutines: Vec<(String, String)>,
}

impl ShaderArgs {
    /// The front end's options these arguments choose (the subroutine choices).
    pub fn options(&self) -> glsl_run_front::Options {
        glsl_run_front::Options { subroutines: self.subroutines.clone(), ..Default::default() }
    }
}

/// Translates a loaded program with `options`; the warnings of reading it (`reading`: bytes
/// that are not UTF-8) come before the translation's own diagnostics, on either side.
pub fn translate_program(
    files: &[glsl_run_front::SourceFile],
    stages: &[(glsl_run_front::Stage, glsl_run_front::FileId)],
    reading: Vec<glsl_run_front::Diagnostic>,
    options: glsl_run_front::Options,
) -> Result<glsl_run_front::Translation, glsl_run_front::Failed> {
    match glsl_run_front::translate_with(files, stages, options) {
        Ok(mut t) => {
            t.warnings.splice(0..0, reading);
            Ok(t)
        }
        Err(mut f) => {
            f.diagnostics.splice(0..0, reading);
            Err(f)
        }
    }
}

/// `UNIFORM=FUNCTION`, both GLSL identifiers.
fn subroutine_choice(text: &str) -> Result<(String, String), String> {
    let ident = |s: &str| s.chars().next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_') && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    match text.split_once('=') {
        Some((u, f)) if ident(u.trim()) && ident(f.trim()) => Ok((u.trim().to_string(), f.trim().to_string())),
        _ => Err(format!("`{text}`: give UNIFORM=FUNCTION, e.g. shadeModel=phongModel")),
    }
}

/// How a file of the program got (or will get) its stage.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Given {
    /// `--vertex`/`--fragment`.
    Option(Stage),
    /// Found by the stem search, by its name.
    Stem { stage: Stage, how: String },
    /// Named on the command line: its name and contents tell.
    Positional,
}

/// One file of a program, before it is read.
#[derive(Clone, Debug)]
pub struct Named {
    pub path: String,
    given: Given,
}

/// The files of a program and its name (outputs are named after it: `phong.png`).
#[derive(Clone, Debug)]
pub struct Resolved {
    pub shaders: Vec<Named>,
    pub program: String,
}

/// `shaders/phong` → `phong`; standard input is `stdin`.
fn file_name(path: &str) -> String {
    if path == "-" {
        return "stdin".into();
    }
    Path::new(path).file_name().map_or_else(|| path.to_string(), |n| n.to_string_lossy().into_owned())
}

/// The program name a file gives: its name without what tells the stage (`phong` for
/// `phong_vs.glsl` and for `phong.vert`).
fn program_of(path: &str) -> String {
    let name = file_name(path);
    match name_says(&name) {
        NameSays::Stage { program, .. } | NameSays::Nothing { program, .. } if !program.is_empty() => program,
        _ => Path::new(&name).file_stem().map_or(name.clone(), |s| s.to_string_lossy().into_owned()),
    }
}

/// The files that make the program `args` names, before any is read: the stem form expanded,
/// the options added.
pub fn resolve(args: &ShaderArgs) -> Result<Resolved> {
    let mut shaders = Vec::new();
    let mut program = None;
    if let [p] = &args.files[..]
        && p != "-"
        && !Path::new(p).is_file()
        && stem_form(&file_name(p))
        && let Some(found) = find_by_stem(p)?
    {
        program = Some(file_name(p));
        shaders.extend(found);
    } else {
        shaders.extend(args.files.iter().map(|p| Named { path: p.clone(), given: Given::Positional }));
    }
    for (path, stage) in [(&args.vertex, VERTEX), (&args.fragment, FRAGMENT)] {
        if let Some(p) = path {
            shaders.push(Named { path: p.clone(), given: Given::Option(stage) });
        }
    }
    if shaders.iter().filter(|n| n.path == "-").count() > 1 {
        bail!("standard input can be read only once");
    }
    let program = program.or_else(|| shaders.first().map(|n| program_of(&n.path))).unwrap_or_else(|| "program".into());
    Ok(Resolved { shaders, program })
}

/// Whether a missing path with this name may name a program by its stem: its name tells no
/// stage and has no text extension (`shaders/phong`, `labs/lab-3.1`).
fn stem_form(name: &str) -> bool {
    match name_says(name) {
        NameSays::Stage { .. } => false,
        NameSays::Nothing { has_extension, .. } => !has_extension,
        NameSays::OtherFormat { .. } => true,
    }
}

/// How closely a file's program name matches a stem: 0 `phong.vert`, `phong.vs.glsl`; 1
/// `phong_vs.glsl`, `vertshader_phong.glsl`; 2 the same words in another case or with other
/// separators (`Phong-VS.glsl`).
fn closeness(reading: &NameSays, stem: &str) -> Option<u8> {
    let NameSays::Stage { program, by_extension, .. } = reading else { return None };
    let same_words = || {
        let a: Vec<String> = words(program).into_iter().map(|w| w.0).collect();
        let b: Vec<String> = words(stem).into_iter().map(|w| w.0).collect();
        !a.is_empty() && a == b
    };
    match (program == stem, by_extension) {
        (true, true) => Some(0),
        (true, false) => Some(1),
        _ if same_words() => Some(2),
        _ => None,
    }
}

/// The program `stem_path` names by its stem (`shaders/phong`): per stage, the files in its
/// folder whose names name that stage and, without it, are the stem, the closest spelling only.
/// `None` when the folder cannot be read or nothing matches a path that exists (a folder); an
/// error when no file matches or two match equally.
fn find_by_stem(stem_path: &str) -> Result<Option<Vec<Named>>> {
    let path = Path::new(stem_path);
    let folder = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let stem = file_name(stem_path);
    let Ok(entries) = std::fs::read_dir(folder) else { return Ok(None) };
    let mut candidates: Vec<(u8, Stage, String, String)> = Vec::new();
    for e in entries.flatten() {
        let Ok(name) = e.file_name().into_string() else { continue };
        if !e.path().is_file() {
            continue;
        }
        let reading = name_says(&name);
        if let (Some(c), NameSays::Stage { stage, how, .. }) = (closeness(&reading, &stem), &reading) {
            candidates.push((c, *stage, folder.join(&name).to_string_lossy().into_owned(), how.clone()));
        }
    }
    candidates.sort();
    let mut found = Vec::new();
    for stage in Stage::ALL {
        let of_stage: Vec<&(u8, Stage, String, String)> = candidates.iter().filter(|c| c.1 == stage).collect();
        let Some(best) = of_stage.first().map(|c| c.0) else { continue };
        let closest: Vec<&&(u8, Stage, String, String)> = of_stage.iter().filter(|c| c.0 == best).collect();
        if let [only] = &closest[..] {
            found.push(Named { path: only.2.clone(), given: Given::Stem { stage, how: only.3.clone() } });
        } else {
            let listed: Vec<&str> = closest.iter().map(|c| c.2.as_str()).collect();
            bail!(
                "{stem_path} names program `{stem}`, and {} files in {}/ could be its {stage} shader: {}; name the files instead (--vertex FILE --fragment FILE)",
                closest.len(),
                folder.display(),
                listed.join(", ")
            );
        }
    }
    if found.is_empty() && path.exists() {
        // A folder named like the program and no shaders beside it: read as a file, it says so.
        return Ok(None);
    }
    if found.is_empty() {
        bail!(
            "cannot read {stem_path}: no such file, and as a program's stem it names no shader in {}/ (looked for names such as {stem}.vert, {stem}.frag, {stem}.vs.glsl, {stem}_vs.glsl, vertshader_{stem}.glsl: see --help)",
            folder.display()
        );
    }
    Ok(Some(found))
}

/// A program as read: its files, each stage's file, diagnostics about the reading itself (bytes
/// that are not UTF-8), and notes on stages taken from contents or by elimination (a command
/// shows them unless asked to be quiet).
pub struct LoadedProgram {
    pub files: Vec<SourceFile>,
    pub stages: Vec<(Stage, usize)>,
    pub reading: Vec<glsl_run_front::Diagnostic>,
    pub notes: Vec<String>,
}

/// Reads the files `resolved` names and gives each its stage. Missing files, stages that
/// cannot be told and two files of one stage are errors (exit 2).
pub fn load_program(resolved: &Resolved) -> Result<LoadedProgram> {
    let mut files = Vec::new();
    let mut reading = Vec::new();
    for n in &resolved.shaders {
        let f = match crate::translate::read_source(&n.path)? {
            Ok(f) => f,
            Err((f, span)) => {
                // GL drivers take such bytes in comments (Latin-1 files); outside one the
                // lexer reports the `@` they are read as.
                let d = glsl_run_front::Diagnostic::warning("the file is not UTF-8 text: bytes that are not are read as `@`")
                    .at(files.len(), span, "first such byte")
                    .note("save the file as UTF-8 to keep its characters");
                reading.push(d);
                f
            }
        };
        files.push(f);
    }
    // Stages that the options and names tell, with how (for messages).
    let mut known: Vec<Option<(Stage, String)>> = Vec::new();
    let mut readings = Vec::new();
    for n in &resolved.shaders {
        let reading = if n.path == "-" {
            NameSays::Nothing { tried: "standard input has no name".into(), program: String::new(), has_extension: false }
        } else {
            name_says(&file_name(&n.path))
        };
        known.push(match &n.given {
            Given::Option(stage) => Some((*stage, format!("--{stage}"))),
            Given::Stem { stage, how } => Some((*stage, how.clone())),
            Given::Positional => match &reading {
                NameSays::Stage { stage, how, .. } => Some((*stage, how.clone())),
                _ => None,
            },
        });
        readings.push(reading);
    }
    let mut notes = Vec::new();
    let unknown: Vec<usize> = (0..known.len()).filter(|&i| known[i].is_none()).collect();
    for &i in &unknown {
        let name = &files[i].name;
        let tried = match &readings[i] {
            NameSays::OtherFormat { extension } => {
                bail!(
                    "cannot tell the stage of {name}: `.{extension}` is not a GLSL extension (see --help for the names that tell a stage); say it with --vertex {name} or --fragment {name}"
                )
            }
            NameSays::Nothing { tried, .. } => tried.clone(),
            NameSays::Stage { .. } => String::new(),
        };
        // Two files, the other's stage known: this one is the other stage.
        let other = (known.len() == 2 && unknown.len() == 1).then(|| known[1 - i].clone()).flatten();
        if let Some((other_stage, how)) = other {
            let stage = if other_stage == VERTEX { FRAGMENT } else { VERTEX };
            notes.push(format!("note: {name}: taken as the {stage} shader: {tried}, and the program's other file is its {other_stage} shader ({how})"));
            known[i] = Some((stage, "the other file's stage".into()));
            continue;
        }
        match contents_say(&files[i]) {
            ContentsSay::Stage { stage, why, at } => {
                notes.push(format!("note: {name}:{}:{}: taken as the {stage} shader: {why} ({tried})", at.line, at.column));
                known[i] = Some((stage, format!("its contents: `{}` at {}:{}", at.what, at.line, at.column)));
            }
            ContentsSay::Nothing { why } => {
                bail!(
                    "cannot tell the stage of {name}: {tried}, and {why}; say it with --vertex {name} or --fragment {name}, or rename it (e.g. .vert/.frag: see --help)"
                )
            }
        }
    }
    let mut stages = Vec::new();
    for (i, k) in known.iter().enumerate() {
        let Some((stage, _)) = k else { bail!("internal error: no stage for {}", files[i].name) };
        stages.push((*stage, i));
    }
    for stage in Stage::ALL {
        let of: Vec<String> =
            known.iter().enumerate().filter_map(|(i, k)| k.as_ref().filter(|k| k.0 == stage).map(|k| format!("{} ({})", files[i].name, k.1))).collect();
        if of.len() > 1 {
            bail!("a program has one {stage} shader, and {} are: {}; say which file is which with --vertex FILE and --fragment FILE", of.len(), of.join(", "));
        }
    }
    Ok(LoadedProgram { files, stages, reading, notes })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `name` → (stage, program name), or `None` when the name tells no stage.
    fn check(name: &str, expected: Option<(Stage, &str)>) {
        let got = match name_says(name) {
            NameSays::Stage { stage, program, .. } => Some((stage, program)),
            _ => None,
        };
        assert_eq!(got.as_ref().map(|(s, p)| (*s, p.as_str())), expected, "{name}");
    }

    #[test]
    fn names_that_tell_a_stage() {
        for (name, stage, program) in [
            ("phong.vert", VERTEX, "phong"),
            ("phong.frag", FRAGMENT, "phong"),
            ("x.vs.glsl", VERTEX, "x"),
            ("x.vert.glsl", VERTEX, "x"),
            ("3D.vs.glsl", VERTEX, "3D"),
            ("x.v.glsl", VERTEX, "x"),
            ("x.f.glsl", FRAGMENT, "x"),
            ("phong.frag.txt", FRAGMENT, "phong"),
            ("phong.FRAG", FRAGMENT, "phong"),
            ("a.glslv", VERTEX, "a"),
            ("a.glslf", FRAGMENT, "a"),
            ("Simple.vertexshader", VERTEX, "Simple"),
            ("Simple.fragmentshader", FRAGMENT, "Simple"),
            ("vertshader_phong.glsl", VERTEX, "phong"),
            ("fragshader_phong.glsl", FRAGMENT, "phong"),
            ("phong_vs.glsl", VERTEX, "phong"),
            ("phong_fs.glsl", FRAGMENT, "phong"),
            ("basic_vertex.glsl", VERTEX, "basic"),
            ("basic_fragment.glsl", FRAGMENT, "basic"),
            ("PhongVertexShader.glsl", VERTEX, "Phong"),
            ("phongVS.glsl", VERTEX, "phong"),
            ("GLSLFragment.glsl", FRAGMENT, "GLSL"),
            ("phong_vertex_lit.glsl", VERTEX, "phong_lit"),
            ("blinn-phong_vertex_shader.txt", VERTEX, "blinn-phong"),
            ("frag2.glsl", FRAGMENT, "2"),
            ("vertex", VERTEX, ""),
            ("a.b.frag", FRAGMENT, "a.b"),
        ] {
            check(name, Some((stage, program)));
        }
    }

    #[test]
    fn names_that_tell_nothing() {
        for name in ["shader1.glsl", "lighting.glsl", "phong", "vertex_to_fragment.glsl", "x.v", "x.f", "README.md", "phong.vert.wgsl", "phong.png"] {
            check(name, None);
        }
        assert_eq!(name_says("README.md"), NameSays::OtherFormat { extension: "md".into() });
        assert!(matches!(name_says("vertex_to_fragment.glsl"), NameSays::Nothing { .. }));
    }

    fn contents(text: &str) -> Option<Stage> {
        match contents_say(&SourceFile::new("t.glsl", text)) {
            ContentsSay::Stage { stage, .. } => Some(stage),
            ContentsSay::Nothing { .. } => None,
        }
    }

    #[test]
    fn contents_that_tell_a_stage() {
        for (text, stage) in [
            ("#version 330 core\nin vec3 p;\nout vec3 c;\nvoid main() { c = p; gl_Position = vec4(p, 1.0); }", Some(VERTEX)),
            ("attribute vec3 p; varying vec3 c; void main() { c = p; }", Some(VERTEX)),
            ("varying vec3 c; void main() { gl_FragColor = vec4(c, 1.0); }", Some(FRAGMENT)),
            ("#version 330\nlayout(location = 0) out vec4 color;\nvoid main() { color = vec4(1.0); }", Some(FRAGMENT)),
            ("#version 330\nin vec2 uv; out vec4 o; void main() { if (uv.x < 0.0) discard; o = vec4(1.0); }", Some(FRAGMENT)),
            // A comment does not count; a function's `out` parameter is no output.
            ("// gl_Position\nvoid f(out float x) { x = 1.0; }\nvoid main() {}", None),
            ("void main() { gl_Position = vec4(0.0); gl_FragColor = vec4(1.0); }", None),
        ] {
            assert_eq!(contents(text), stage, "{text}");
        }
    }
}
