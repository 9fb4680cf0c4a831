//! The GLSL preprocessor, run by glsl-run itself so naga's never sees a directive.
//!
//! Doing it here gives every token a span in the user's file (tokens a macro produced carry the
//! span of the macro's use, arguments keep their own), the GL predefined macros (`__VERSION__`,
//! `GL_core_profile`, `__FILE__`, `__LINE__`), `#error` with its text, token pasting, and hard
//! limits so that recursive or exponential macros end in an error instead of a hang. Expansion
//! follows the C rules: a macro is not expanded again inside its own expansion (hide sets).

use crate::diag::{Diagnostic, FileId};
use crate::lex::{self, Kind, RawTok};
use crate::source::{SourceFile, Span};
use rustc_hash::FxHashMap as HashMap;
use std::collections::VecDeque;

/// A token after preprocessing. Its text is the user's (a slice of the file) or, for the few
/// tokens the preprocessor makes (`__LINE__`, `a ## b`), held by the translation's arena: a
/// token owns nothing, so a list of them is freed without visiting each.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tok<'a> {
    pub kind: Kind,
    pub text: &'a str,
    /// Where the user sees this token: its own place, or the macro use that produced it.
    pub span: Span,
    /// Hide set (index into the preprocessor's table): macros that must not expand this token.
    hs: u32,
}

impl<'a> Tok<'a> {
    pub fn is(&self, s: &str) -> bool {
        self.text == s
    }
    pub fn is_ident(&self) -> bool {
        self.kind == Kind::Ident
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Profile {
    Core,
    Compatibility,
}

/// The `#version` line, or GLSL 1.10 when there is none.
#[derive(Clone, Copy, Debug)]
pub struct Version {
    pub number: u32,
    pub profile: Profile,
    /// The whole directive, or an empty span at 0 when absent.
    pub span: Span,
}

pub(crate) struct Preprocessed<'a> {
    pub toks: Vec<Tok<'a>>,
    pub version: Version,
    /// Extensions the shader enables (`#extension NAME : enable|require|warn`), known ones only.
    pub extensions: Vec<&'static str>,
}

/// Desktop GLSL versions glsl-run accepts (GL 2.0 to 4.1).
pub const SUPPORTED_VERSIONS: [u32; 8] = [110, 120, 130, 140, 150, 330, 400, 410];

/// Extensions whose effect glsl-run provides (the others may be enabled but are not required).
const KNOWN_EXTENSIONS: [&str; 15] = [
    "GL_ARB_explicit_attrib_location",
    "GL_ARB_separate_shader_objects",
    "GL_ARB_shading_language_420pack",
    "GL_ARB_explicit_uniform_location",
    "GL_ARB_uniform_buffer_object",
    "GL_ARB_shader_bit_encoding",
    "GL_ARB_shader_texture_lod",
    "GL_ARB_gpu_shader_fp64",
    "GL_ARB_texture_gather",
    "GL_ARB_texture_cube_map_array",
    "GL_ARB_texture_rectangle",
    "GL_EXT_texture_array",
    "GL_ARB_gpu_shader5",
    "GL_ARB_sample_shading",
    // Its depth layouts are promises a driver may use or ignore: glsl-run ignores them.
    "GL_ARB_conservative_depth",
];

/// Limit on tokens produced by macro expansion: a real shader produces a few thousand.
const EXPANSION_BUDGET: usize = 1 << 20;
/// Limit on macro invocations nested in macro arguments.
const MAX_ARG_NESTING: usize = 64;
/// Limit on `#if` nesting.
const MAX_IF_NESTING: usize = 256;

struct Macro<'a> {
    id: u32,
    params: Option<Vec<&'a str>>,
    body: Vec<Tok<'a>>,
    def_span: Span,
}

struct Cond {
    /// This group's text is being emitted.
    active: bool,
    /// Some earlier branch of this `#if` was taken (or the parent is inactive).
    done: bool,
    else_seen: bool,
    start: Span,
}

struct Pp<'a, 'd> {
    src: &'a SourceFile,
    /// Where the texts of tokens the preprocessor makes live.
    arena: &'a bumpalo::Bump,
    file: FileId,
    diags: &'d mut Vec<Diagnostic>,
    macros: HashMap<&'a str, Macro<'a>>,
    hidesets: Vec<Vec<u32>>,
    hs_union: HashMap<(u32, u32), u32>,
    budget: usize,
    version: Version,
    stopped: bool,
    /// `#line N`: what `__LINE__` adds to a line's number in the file from there on.
    line_delta: i64,
    /// `#line N S`: the source string number `__FILE__` gives from there on.
    file_number: Option<&'a str>,
    /// Predefined macros `#undef` removed (desktop GLSL allows it, as C++ does; Mesa too).
    undefined: Vec<&'a str>,
    /// Whether a line of the shader itself (not a directive) came before.
    seen_text: bool,
}

/// The lexer's tokens as preprocessor tokens. Directive lines go to `dirs` instead, one range of
/// it per line; `late` tells that a directive follows ordinary text, `maybe_macro` that a token
/// outside directives may name a predefined macro.
struct Lexed<'a> {
    src: &'a SourceFile,
    toks: Vec<Tok<'a>>,
    // Most files have a few directive lines (`#version`, an `#extension`): held inline.
    dirs: smallvec::SmallVec<[RawTok; 24]>,
    lines: smallvec::SmallVec<[(usize, usize); 6]>,
    in_directive: bool,
    late: bool,
    maybe_macro: bool,
}

impl lex::Sink for Lexed<'_> {
    #[inline(always)]
    fn tok(&mut self, t: RawTok) {
        let s = self.src.slice(t.span);
        if t.line_start {
            if self.in_directive
                && let Some(d) = self.lines.last_mut()
            {
                d.1 = self.dirs.len();
            }
            self.in_directive = s == "#";
            if self.in_directive {
                self.late |= !self.toks.is_empty();
                self.lines.push((self.dirs.len(), self.dirs.len()));
            }
        }
        if self.in_directive {
            self.dirs.push(t);
            return;
        }
        if t.kind == Kind::Ident && (s.starts_with('_') || s.starts_with("GL_")) {
            self.maybe_macro = true;
        }
        self.toks.push(Tok { kind: t.kind, text: s, span: t.span, hs: 0 });
    }
}

/// Preprocesses one file. Errors go to `diags`; the tokens of active text are returned even then.
pub(crate) fn preprocess<'a>(src: &'a SourceFile, arena: &'a bumpalo::Bump, file: FileId, diags: &mut Vec<Diagnostic>) -> Preprocessed<'a> {
    // The lexer's tokens go straight to the output when the file needs no preprocessing beyond
    // its first lines (`#version`, `#extension`, `#pragma`) and names no predefined macro: most
    // shaders. The directives' token ranges and that check come out of the same pass.
    let mut lexed = Lexed {
        src,
        toks: Vec::with_capacity(src.text.len() / 4),
        dirs: smallvec::SmallVec::new(),
        lines: smallvec::SmallVec::new(),
        in_directive: false,
        late: false,
        maybe_macro: false,
    };
    lex::lex_into(&src.text, file, diags, &mut lexed);
    let Lexed { toks, dirs, mut lines, in_directive, late, maybe_macro, .. } = lexed;
    if in_directive && let Some(d) = lines.last_mut() {
        d.1 = dirs.len();
    }
    // Directives that define no macro and open no conditional (a `#` alone is a null directive).
    let plain = lines.iter().all(|d| d.1 == d.0 + 1 || matches!(src.slice(dirs[d.0 + 1].span), "version" | "extension" | "pragma" | "line"));
    if !late && plain && !maybe_macro {
        let mut pp = Pp::new(src, arena, file, diags);
        let mut conds = Vec::new();
        let mut extensions = Vec::new();
        for (k, d) in lines.iter().enumerate() {
            pp.directive(&dirs[d.0..d.1], k == 0, true, &mut conds, &mut extensions);
        }
        return Preprocessed { toks, version: pp.version, extensions: enabled(&extensions) };
    }
    drop(toks);
    // The lexer's errors are already reported.
    general(src, arena, file, diags, &lex::lex(&src.text, file, &mut Vec::new()))
}

/// The known extensions `#extension` lines enable (the last line for a name wins).
fn enabled(lines: &[(String, Span)]) -> Vec<&'static str> {
    let mut on: Vec<&'static str> = Vec::new();
    for (line, _) in lines {
        let (name, behavior) = line.split_once(':').unwrap_or((line.as_str(), ""));
        let Some(known) = KNOWN_EXTENSIONS.iter().find(|k| **k == name) else { continue };
        on.retain(|k| k != known);
        if behavior != "disable" {
            on.push(known);
        }
    }
    on
}

/// The general path: line by line over the raw tokens, with macros and conditionals.
fn general<'a>(src: &'a SourceFile, arena: &'a bumpalo::Bump, file: FileId, diags: &mut Vec<Diagnostic>, raw: &[RawTok]) -> Preprocessed<'a> {
    let mut pp = Pp::new(src, arena, file, diags);
    let mut out = Vec::with_capacity(raw.len());
    let mut extensions = Vec::new();
    let mut conds: Vec<Cond> = Vec::new();
    let mut run: Vec<Tok<'a>> = Vec::new();

    // Lines of tokens: each starts at a `line_start` token.
    let mut i = 0;
    let mut first = true;
    while i < raw.len() && !pp.stopped {
        let mut j = i + 1;
        while j < raw.len() && !raw[j].line_start {
            j += 1;
        }
        let line = &raw[i..j];
        let is_directive = line[0].line_start && src.slice(line[0].span) == "#";
        if is_directive {
            let active = conds.last().is_none_or(|c| c.active);
            if active && !run.is_empty() {
                let r = std::mem::take(&mut run);
                pp.expand_into(r, &mut out, 0);
            }
            pp.directive(line, first, active, &mut conds, &mut extensions);
        } else if conds.last().is_none_or(|c| c.active) {
            pp.seen_text = true;
            // With no macro defined (most shaders), tokens go straight out until one names a
            // predefined macro; from there the run is expanded as usual.
            let mut direct = run.is_empty() && pp.macros.is_empty();
            for t in line {
                let tok = pp.tok(t);
                if direct && !pp.needs_expansion(&tok) {
                    out.push(tok);
                } else {
                    direct = false;
                    run.push(tok);
                }
            }
        }
        first = false;
        i = j;
    }
    if !run.is_empty() && !pp.stopped {
        pp.expand_into(run, &mut out, 0);
    }
    for c in conds.iter().rev() {
        let d = Diagnostic::error("unterminated conditional directive").at(file, c.start, "this `#if` has no `#endif`");
        pp.diags.push(d);
    }
    let version = pp.version;
    Preprocessed { toks: out, version, extensions: enabled(&extensions) }
}

impl<'a, 'd> Pp<'a, 'd> {
    fn new(src: &'a SourceFile, arena: &'a bumpalo::Bump, file: FileId, diags: &'d mut Vec<Diagnostic>) -> Pp<'a, 'd> {
        Pp {
            src,
            arena,
            file,
            diags,
            macros: HashMap::default(),
            // Hide set 0, the empty one, is made with the first other (most files make none).
            hidesets: Vec::new(),
            hs_union: HashMap::default(),
            budget: EXPANSION_BUDGET,
            version: Version { number: 110, profile: Profile::Compatibility, span: Span::default() },
            stopped: false,
            line_delta: 0,
            file_number: None,
            undefined: Vec::new(),
            seen_text: false,
        }
    }

    fn tok(&self, t: &RawTok) -> Tok<'a> {
        Tok { kind: t.kind, text: self.src.slice(t.span), span: t.span, hs: 0 }
    }

    fn err(&mut self, span: Span, msg: impl Into<String>, label: impl Into<String>) {
        let d = Diagnostic::error(msg).at(self.file, span, label);
        self.diags.push(d);
    }

    /// Value of a predefined macro (`__VERSION__`, `GL_core_profile`, extension names). These
    /// are answered here instead of living in the macro table, so a shader without macros costs
    /// no table at all.
    fn builtin(&self, name: &str) -> Option<&'static str> {
        let b = name.as_bytes();
        if b.first() != Some(&b'_') && !name.starts_with("GL_") {
            return None;
        }
        if !self.undefined.is_empty() && self.undefined.contains(&name) {
            return None;
        }
        Some(match name {
            "__VERSION__" => match self.version.number {
                110 => "110",
                120 => "120",
                130 => "130",
                140 => "140",
                150 => "150",
                330 => "330",
                400 => "400",
                _ => "410",
            },
            "__FILE__" => "0",
            "GL_core_profile" if self.version.number >= 150 => "1",
            "GL_compatibility_profile" if self.version.number >= 150 && self.version.profile == Profile::Compatibility => "1",
            n if KNOWN_EXTENSIONS.contains(&n) => "1",
            _ => return None,
        })
    }

    /// `__LINE__` is predefined (until `#undef`).
    fn is_line_macro(&self, name: &str) -> bool {
        name == "__LINE__" && !self.undefined.contains(&"__LINE__")
    }

    fn is_defined(&self, name: &str) -> bool {
        self.is_line_macro(name) || self.macros.contains_key(name) || self.builtin(name).is_some()
    }

    fn directive(&mut self, line: &[RawTok], first: bool, active: bool, conds: &mut Vec<Cond>, extensions: &mut Vec<(String, Span)>) {
        let hash = line[0].span;
        let full = Span::new(hash.start, line.last().map_or(hash.end, |t| t.span.end));
        let Some(name_tok) = line.get(1) else { return }; // `#` alone is a null directive
        let name = self.src.slice(name_tok.span);
        let args = &line[2..];
        match name {
            "if" | "ifdef" | "ifndef" => {
                if conds.len() >= MAX_IF_NESTING {
                    self.err(full, "conditional directives nested too deeply", "more than 256 levels");
                    self.stopped = true;
                    return;
                }
                let taken = if !active {
                    false
                } else if name == "if" {
                    self.eval_if(args, full)
                } else {
                    match args {
                        [t] if t.kind == Kind::Ident => {
                            let defined = self.is_defined(self.src.slice(t.span));
                            defined == (name == "ifdef")
                        }
                        _ => {
                            self.err(full, format!("#{name} takes one macro name"), "expected `#".to_string() + name + " NAME`");
                            false
                        }
                    }
                };
                conds.push(Cond { active: taken, done: taken || !active, else_seen: false, start: full });
            }
            "elif" | "else" | "endif" => {
                let Some(c) = conds.last_mut() else {
                    self.err(full, format!("#{name} without #if"), "no open `#if` here");
                    return;
                };
                match name {
                    "endif" => {
                        conds.pop();
                    }
                    "else" => {
                        if c.else_seen {
                            self.err(full, "#else after #else", "second `#else`");
                        }
                        c.else_seen = true;
                        c.active = !c.done;
                        c.done = true;
                    }
                    _ => {
                        if c.else_seen {
                            self.err(full, "#elif after #else", "this `#elif` follows an `#else`");
                        }
                        if c.done {
                            c.active = false;
                        } else {
                            let v = self.eval_if(args, full);
                            // Re-borrow: eval_if needed &mut self.
                            if let Some(c) = conds.last_mut() {
                                c.active = v;
                                c.done = v;
                            }
                        }
                    }
                }
            }
            _ if !active => {}
            "version" => self.version_directive(args, full, first),
            "define" => self.define(args, full),
            "undef" => match args {
                [t] if t.kind == Kind::Ident => {
                    let n = self.src.slice(t.span);
                    // Desktop GLSL undefines a predefined macro as C++ does (only GLSL ES 3.00
                    // forbids it; Mesa and the GL conformance tests agree).
                    if self.builtin(n).is_some() || self.is_line_macro(n) || n == "__FILE__" {
                        self.undefined.push(n);
                    } else {
                        self.macros.remove(n);
                    }
                }
                _ => self.err(full, "#undef takes one macro name", "expected `#undef NAME`"),
            },
            "error" => {
                let msg = match (args.first(), args.last()) {
                    (Some(a), Some(b)) => self.src.text[a.span.start as usize..b.span.end as usize].to_string(),
                    _ => String::new(),
                };
                self.err(full, format!("#error {msg}"), "the shader stops here with #error");
            }
            "pragma" => {}
            "line" => self.line_directive(args, full),
            "extension" => {
                // #extension NAME : behavior
                let parts: Vec<&str> = args.iter().map(|t| self.src.slice(t.span)).collect();
                match parts.as_slice() {
                    [ext, ":", behavior] if matches!(*behavior, "require" | "enable" | "warn" | "disable") => {
                        let known = KNOWN_EXTENSIONS.contains(ext) || *ext == "all";
                        if self.seen_text {
                            // GLSL 1.20 section 3.3 (Mesa in every version).
                            self.err(full, "#extension must come before the shader's declarations", "after the shader's text");
                        } else if *ext == "all" && matches!(*behavior, "require" | "enable") {
                            self.err(full, format!("`#extension all` can only warn or disable, not {behavior}"), "all extensions");
                        } else if !known && *behavior == "require" {
                            self.err(full, format!("extension `{ext}` is not supported"), "required here");
                        } else if !known && *behavior != "disable" {
                            let d = Diagnostic::warning(format!("extension `{ext}` is not supported; it is ignored")).at(self.file, full, "enabled here");
                            self.diags.push(d);
                        }
                        extensions.push((format!("{ext}:{behavior}"), full));
                    }
                    _ => self.err(full, "malformed #extension", "expected `#extension NAME : require|enable|warn|disable`"),
                }
            }
            "include" => self.err(full, "#include is not supported by GLSL", "OpenGL has no #include"),
            _ => self.err(name_tok.span, format!("unknown preprocessor directive `#{name}`"), "not a GLSL directive"),
        }
    }

    /// `#line N` or `#line N S`: the next line is line `N` (of source string `S`) for
    /// `__LINE__` and `__FILE__`, as Mesa numbers it in every version (GLSL 3.30 section 3.3;
    /// 1.10-1.50 said `N + 1`). Diagnostics keep the file's own lines.
    fn line_directive(&mut self, args: &[RawTok], full: Span) {
        let number = |t: &RawTok| (t.kind == Kind::Int).then(|| self.src.slice(t.span)).and_then(|s| s.parse::<i64>().ok());
        let (line, source) = match args {
            [l] => (number(l), None),
            [l, f] => (number(l), number(f).map(|_| f)),
            _ => (None, None),
        };
        let Some(line) = line.filter(|_| args.len() == 1 || source.is_some()) else {
            self.err(full, "#line takes a line number and an optional source string number", "expected `#line N` or `#line N S`");
            return;
        };
        let next = self.src.line_of(full.start) as i64 + 1;
        self.line_delta = line - next;
        if let Some(f) = source {
            self.file_number = Some(self.src.slice(f.span));
        }
    }

    fn version_directive(&mut self, args: &[RawTok], full: Span, first: bool) {
        if !first {
            self.err(full, "#version must occur before anything else in the shader", "only comments may precede it");
            return;
        }
        let Some(num) = args.first() else {
            self.err(full, "#version needs a number", "e.g. `#version 330 core`");
            return;
        };
        let text = self.src.slice(num.span);
        let Ok(n) = text.parse::<u32>() else {
            self.err(num.span, format!("invalid GLSL version `{text}`"), "expected a number such as 330");
            return;
        };
        let profile = args.get(1).map(|t| (self.src.slice(t.span), t.span));
        if let Some((p, ps)) = profile
            && p == "es"
        {
            let msg = format!("GLSL ES (`#version {n} es`) is not supported");
            let d = Diagnostic::error(msg)
                .at(self.file, Span::new(num.span.start, ps.end), "unsupported version")
                .note("glsl-run runs desktop OpenGL GLSL: #version 110, 120, 130, 140, 150, 330, 400 or 410");
            self.diags.push(d);
            return;
        }
        if !SUPPORTED_VERSIONS.contains(&n) {
            let msg = if [100, 300, 310, 320].contains(&n) {
                format!("GLSL ES version {n} is not supported")
            } else if n > 410 && n <= 460 {
                format!("#version {n} is not supported (newer than GLSL 4.10)")
            } else {
                format!("invalid GLSL version {n}")
            };
            let d = Diagnostic::error(msg)
                .at(self.file, num.span, "unsupported version")
                .note("glsl-run runs desktop OpenGL GLSL: #version 110, 120, 130, 140, 150, 330, 400 or 410");
            self.diags.push(d);
            return;
        }
        let prof = match profile {
            None => {
                if n >= 150 {
                    Profile::Core
                } else {
                    Profile::Compatibility
                }
            }
            Some(("core", _)) if n >= 150 => Profile::Core,
            Some(("compatibility", _)) if n >= 150 => Profile::Compatibility,
            Some((p, ps)) => {
                let (why, label) = if n < 150 && matches!(p, "core" | "compatibility") {
                    (format!("profiles exist from #version 150 on; `{p}` is not allowed with {n}"), "no profile before 1.50")
                } else {
                    (format!("invalid profile `{p}`"), "expected `core` or `compatibility`")
                };
                self.err(ps, why, label);
                if n >= 150 { Profile::Core } else { Profile::Compatibility }
            }
        };
        if args.len() > 2 {
            self.err(args[2].span, "unexpected text after #version", "expected end of line");
        }
        self.version = Version { number: n, profile: prof, span: full };
    }

    fn define(&mut self, args: &[RawTok], full: Span) {
        let Some(name_tok) = args.first().filter(|t| t.kind == Kind::Ident) else {
            self.err(full, "#define needs a macro name", "expected `#define NAME ...`");
            return;
        };
        let name = self.src.slice(name_tok.span);
        if name.starts_with("GL_") {
            self.err(name_tok.span, format!("macro names beginning with `GL_` are reserved (`{name}`)"), "reserved name");
            return;
        }
        if name == "defined" {
            self.err(name_tok.span, "`defined` cannot be a macro name", "reserved name");
            return;
        }
        let mut rest = &args[1..];
        // Function-like only when `(` touches the name.
        let params = if rest.first().is_some_and(|t| self.src.slice(t.span) == "(" && t.span.start == name_tok.span.end) {
            let mut params = Vec::new();
            let mut k = 1;
            let mut ok = false;
            while k < rest.len() {
                let t = self.src.slice(rest[k].span);
                if t == ")" && (params.is_empty() || k > 1) {
                    ok = true;
                    k += 1;
                    break;
                }
                if rest[k].kind == Kind::Ident {
                    if params.contains(&t) {
                        self.err(rest[k].span, format!("duplicate macro parameter `{t}`"), "already a parameter");
                    }
                    params.push(t);
                    k += 1;
                    match rest.get(k).map(|t| self.src.slice(t.span)) {
                        Some(",") => k += 1,
                        Some(")") => {}
                        _ => break,
                    }
                } else {
                    break;
                }
            }
            if !ok {
                self.err(full, format!("malformed parameter list for macro `{name}`"), "expected `NAME(a, b)`");
                return;
            }
            rest = &rest[k..];
            Some(params)
        } else {
            None
        };
        let body: Vec<Tok<'a>> = rest.iter().map(|t| self.tok(t)).collect();
        for t in &body {
            if t.is("#") {
                self.err(t.span, "`#` (stringizing) has no meaning in GLSL macros", "GLSL has no strings");
                return;
            }
        }
        if body.first().is_some_and(|t| t.is("##")) || body.last().is_some_and(|t| t.is("##")) {
            self.err(full, "`##` cannot be at either end of a macro body", "nothing to paste");
            return;
        }
        if self.builtin(name).is_some() || self.is_line_macro(name) {
            self.err(name_tok.span, format!("cannot redefine the predefined macro `{name}`"), "predefined by GLSL");
            return;
        }
        if let Some(old) = self.macros.get(name) {
            let same = old.params == params && old.body.len() == body.len() && old.body.iter().zip(&body).all(|(a, b)| a.text == b.text);
            if !same {
                let d = Diagnostic::error(format!("macro `{name}` redefined with a different body")).at(self.file, name_tok.span, "redefined here").also(
                    self.file,
                    old.def_span,
                    "first defined here",
                );
                self.diags.push(d);
            }
            return;
        }
        let id = self.macros.len() as u32 + 1000;
        self.macros.insert(name, Macro { id, params, body, def_span: full });
    }

    fn hs_contains(&self, hs: u32, id: u32) -> bool {
        self.hidesets.get(hs as usize).is_some_and(|set| set.contains(&id))
    }

    fn hs_add(&mut self, hs: u32, id: u32) -> u32 {
        if let Some(&h) = self.hs_union.get(&(hs, id)) {
            return h;
        }
        if self.hidesets.is_empty() {
            self.hidesets.push(Vec::new());
        }
        let mut v = self.hidesets[hs as usize].clone();
        v.push(id);
        self.hidesets.push(v);
        let h = self.hidesets.len() as u32 - 1;
        self.hs_union.insert((hs, id), h);
        h
    }

    fn needs_expansion(&self, t: &Tok<'a>) -> bool {
        t.kind == Kind::Ident && ((!self.macros.is_empty() && self.macros.contains_key(t.text)) || self.is_line_macro(t.text) || self.builtin(t.text).is_some())
    }

    /// Macro-expands `input` (a run of text lines) into `out`.
    fn expand_into(&mut self, input: Vec<Tok<'a>>, out: &mut Vec<Tok<'a>>, nesting: usize) {
        // Most runs use no macro at all.
        if !input.iter().any(|t| self.needs_expansion(t)) {
            out.extend(input);
            return;
        }
        let mut q: VecDeque<Tok<'a>> = input.into();
        while let Some(t) = q.pop_front() {
            if self.stopped {
                return;
            }
            if t.kind != Kind::Ident {
                out.push(t);
                continue;
            }
            if self.is_line_macro(t.text) {
                let line = self.src.line_of(t.span.start) as i64 + self.line_delta;
                out.push(Tok { kind: Kind::Int, text: self.arena.alloc_str(&line.to_string()), span: t.span, hs: t.hs });
                continue;
            }
            if t.is("__FILE__")
                && let Some(f) = self.file_number.filter(|_| !self.undefined.contains(&"__FILE__"))
            {
                out.push(Tok { kind: Kind::Int, text: f, span: t.span, hs: t.hs });
                continue;
            }
            if let Some(v) = self.builtin(t.text) {
                out.push(Tok { kind: Kind::Int, text: v, span: t.span, hs: t.hs });
                continue;
            }
            let Some(m) = self.macros.get(t.text) else {
                out.push(t);
                continue;
            };
            if self.hs_contains(t.hs, m.id) {
                out.push(t);
                continue;
            }
            let id = m.id;
            match &m.params {
                None => {
                    let body: Vec<Tok<'a>> = m.body.clone();
                    let hs = self.hs_add(t.hs, id);
                    let mut toks = Vec::with_capacity(body.len());
                    for b in body {
                        let h = self.merge_hs(b.hs, hs);
                        toks.push(Tok { span: t.span, hs: h, ..b });
                    }
                    let subst = self.paste(toks);
                    if !self.spend(subst.len(), t.span) {
                        return;
                    }
                    for s in subst.into_iter().rev() {
                        q.push_front(s);
                    }
                }
                Some(_) => {
                    if !q.front().is_some_and(|n| n.is("(")) {
                        out.push(t);
                        continue;
                    }
                    let Some((args, close)) = self.collect_args(&mut q, &t) else { return };
                    let Some(m) = self.macros.get(t.text) else { return };
                    let params = m.params.clone().unwrap_or_default();
                    let body = m.body.clone();
                    let nargs = if args.len() == 1 && args[0].is_empty() && params.is_empty() { 0 } else { args.len() };
                    if nargs != params.len() {
                        let msg = format!("macro `{}` takes {} argument(s) but {} were given", t.text, params.len(), nargs);
                        let d = Diagnostic::error(msg).at(self.file, t.span.to(close), "in this macro use").also(self.file, m.def_span, "defined here");
                        self.diags.push(d);
                        continue;
                    }
                    if nesting >= MAX_ARG_NESTING {
                        self.err(t.span, "macro arguments nested too deeply", "more than 64 levels of macro uses in arguments");
                        self.stopped = true;
                        return;
                    }
                    let call_span = t.span.to(close);
                    let hs = self.hs_add(t.hs, id);
                    let mut expanded_args: Vec<Option<Vec<Tok<'a>>>> = vec![None; args.len()];
                    let mut subst: Vec<Tok<'a>> = Vec::new();
                    for (k, b) in body.iter().enumerate() {
                        let pasted = body.get(k + 1).is_some_and(|n| n.is("##")) || (k > 0 && body[k - 1].is("##"));
                        if let Some(pi) = params.iter().position(|p| b.text == *p) {
                            let toks = if pasted {
                                args[pi].clone()
                            } else {
                                if expanded_args[pi].is_none() {
                                    let mut e = Vec::new();
                                    self.expand_into(args[pi].clone(), &mut e, nesting + 1);
                                    expanded_args[pi] = Some(e);
                                }
                                expanded_args[pi].clone().unwrap_or_default()
                            };
                            for a in toks {
                                let h = self.merge_hs(a.hs, hs);
                                subst.push(Tok { hs: h, ..a });
                            }
                        } else {
                            let h = self.merge_hs(b.hs, hs);
                            subst.push(Tok { span: call_span, hs: h, ..*b });
                        }
                    }
                    let subst = self.paste(subst);
                    if !self.spend(subst.len(), call_span) {
                        return;
                    }
                    for s in subst.into_iter().rev() {
                        q.push_front(s);
                    }
                }
            }
        }
    }

    fn merge_hs(&mut self, a: u32, b: u32) -> u32 {
        if a == 0 {
            return b;
        }
        let ids = self.hidesets[a as usize].clone();
        let mut h = b;
        for id in ids {
            if !self.hs_contains(h, id) {
                h = self.hs_add(h, id);
            }
        }
        h
    }

    fn spend(&mut self, n: usize, span: Span) -> bool {
        if n > self.budget {
            self.budget = 0;
            self.err(span, "macro expansion is too large (more than a million tokens)", "this macro keeps growing; is it defined in terms of itself?");
            self.stopped = true;
            return false;
        }
        self.budget -= n;
        true
    }

    /// Collects `( a, b )` after a function-like macro's name. Returns the arguments and the span
    /// of the closing parenthesis.
    #[allow(clippy::type_complexity)]
    fn collect_args(&mut self, q: &mut VecDeque<Tok<'a>>, name: &Tok<'a>) -> Option<(Vec<Vec<Tok<'a>>>, Span)> {
        q.pop_front(); // (
        let mut args = vec![Vec::new()];
        let mut depth = 0usize;
        while let Some(t) = q.pop_front() {
            if t.is("(") {
                depth += 1;
            } else if t.is(")") {
                if depth == 0 {
                    return Some((args, t.span));
                }
                depth -= 1;
            } else if t.is(",") && depth == 0 {
                args.push(Vec::new());
                continue;
            }
            if let Some(a) = args.last_mut() {
                a.push(t);
            }
        }
        self.err(name.span, format!("unterminated use of macro `{}`", name.text), "no closing `)` for this macro use");
        None
    }

    /// Applies `##` in a substituted body.
    fn paste(&mut self, toks: Vec<Tok<'a>>) -> Vec<Tok<'a>> {
        if !toks.iter().any(|t| t.is("##")) {
            return toks;
        }
        let mut out: Vec<Tok<'a>> = Vec::with_capacity(toks.len());
        let mut it = toks.into_iter().peekable();
        while let Some(t) = it.next() {
            if t.is("##") {
                let (Some(left), Some(right)) = (out.pop(), it.next()) else {
                    self.err(t.span, "`##` needs a token on each side", "nothing to paste");
                    continue;
                };
                let joined = format!("{}{}", left.text, right.text);
                let mut d = Vec::new();
                let re = lex::lex(&joined, self.file, &mut d);
                if re.len() != 1 || !d.is_empty() {
                    let msg = format!("pasting `{}` and `{}` does not give a valid token", left.text, right.text);
                    self.err(left.span.to(right.span), msg, "in this macro use");
                    out.push(left);
                    out.push(right);
                    continue;
                }
                out.push(Tok { kind: re[0].kind, text: self.arena.alloc_str(&joined), span: left.span.to(right.span), hs: left.hs });
            } else {
                out.push(t);
            }
        }
        out
    }

    /// Evaluates the expression of `#if`/`#elif`.
    fn eval_if(&mut self, args: &[RawTok], full: Span) -> bool {
        if args.is_empty() {
            self.err(full, "#if with no expression", "expected an expression");
            return false;
        }
        // `defined X` / `defined(X)` first, then macro expansion.
        let mut toks: Vec<Tok<'a>> = Vec::new();
        let mut k = 0;
        while k < args.len() {
            let t = self.tok(&args[k]);
            if t.is("defined") {
                let (name, next) = match (args.get(k + 1), args.get(k + 2), args.get(k + 3)) {
                    (Some(p), Some(n), Some(c)) if self.src.slice(p.span) == "(" && self.src.slice(c.span) == ")" => (Some(*n), k + 4),
                    (Some(n), _, _) if n.kind == Kind::Ident => (Some(*n), k + 2),
                    _ => (None, k + 1),
                };
                let Some(n) = name.filter(|n| n.kind == Kind::Ident) else {
                    self.err(t.span, "`defined` needs a macro name", "expected `defined(NAME)`");
                    return false;
                };
                let v = if self.is_defined(self.src.slice(n.span)) { "1" } else { "0" };
                toks.push(Tok { kind: Kind::Int, text: v, span: t.span, hs: 0 });
                k = next;
            } else {
                toks.push(t);
                k += 1;
            }
        }
        let mut expanded = Vec::new();
        self.expand_into(toks, &mut expanded, 0);
        let mut e = CondEval { toks: &expanded, pos: 0, err: None };
        let v = e.ternary(0);
        let trailing = e.pos < expanded.len();
        match e.err {
            Some((span, msg)) => {
                self.err(span, format!("invalid #if expression: {msg}"), "here");
                false
            }
            None if trailing => {
                let t = &expanded[e.pos];
                self.err(t.span, format!("invalid #if expression: unexpected `{}`", t.text), "here");
                false
            }
            None => v != 0,
        }
    }
}

/// Integer evaluation of `#if` expressions with C precedence. Identifiers left after macro
/// expansion count as 0, as in desktop GLSL.
struct CondEval<'t, 'a> {
    toks: &'t [Tok<'a>],
    pos: usize,
    err: Option<(Span, String)>,
}

impl CondEval<'_, '_> {
    fn peek(&self) -> Option<&str> {
        self.toks.get(self.pos).map(|t| t.text)
    }
    fn fail(&mut self, msg: &str) -> i64 {
        if self.err.is_none() {
            let span = self.toks.get(self.pos).or(self.toks.last()).map_or(Span::default(), |t| t.span);
            self.err = Some((span, msg.to_string()));
        }
        0
    }
    fn ternary(&mut self, depth: usize) -> i64 {
        if depth > 200 {
            return self.fail("expression nested too deeply");
        }
        let c = self.binary(1, depth);
        if self.peek() == Some("?") {
            self.pos += 1;
            let a = self.ternary(depth + 1);
            if self.peek() != Some(":") {
                return self.fail("expected `:`");
            }
            self.pos += 1;
            let b = self.ternary(depth + 1);
            return if c != 0 { a } else { b };
        }
        c
    }
    fn prec(op: &str) -> Option<u8> {
        Some(match op {
            "||" => 1,
            "&&" => 2,
            "|" => 3,
            "^" => 4,
            "&" => 5,
            "==" | "!=" => 6,
            "<" | ">" | "<=" | ">=" => 7,
            "<<" | ">>" => 8,
            "+" | "-" => 9,
            "*" | "/" | "%" => 10,
            _ => return None,
        })
    }
    fn binary(&mut self, min: u8, depth: usize) -> i64 {
        let mut lhs = self.unary(depth);
        while let Some(op) = self.peek().map(str::to_string) {
            let Some(p) = Self::prec(&op) else { break };
            if p < min {
                break;
            }
            self.pos += 1;
            let rhs = self.binary(p + 1, depth + 1);
            lhs = match op.as_str() {
                "||" => ((lhs != 0) || (rhs != 0)) as i64,
                "&&" => ((lhs != 0) && (rhs != 0)) as i64,
                "|" => lhs | rhs,
                "^" => lhs ^ rhs,
                "&" => lhs & rhs,
                "==" => (lhs == rhs) as i64,
                "!=" => (lhs != rhs) as i64,
                "<" => (lhs < rhs) as i64,
                ">" => (lhs > rhs) as i64,
                "<=" => (lhs <= rhs) as i64,
                ">=" => (lhs >= rhs) as i64,
                "<<" => lhs.wrapping_shl(rhs as u32),
                ">>" => lhs.wrapping_shr(rhs as u32),
                "+" => lhs.wrapping_add(rhs),
                "-" => lhs.wrapping_sub(rhs),
                "*" => lhs.wrapping_mul(rhs),
                "/" | "%" if rhs == 0 => return self.fail("division by zero"),
                "/" => lhs.wrapping_div(rhs),
                _ => lhs.wrapping_rem(rhs),
            };
        }
        lhs
    }
    fn unary(&mut self, depth: usize) -> i64 {
        if depth > 200 {
            return self.fail("expression nested too deeply");
        }
        let Some(t) = self.toks.get(self.pos) else { return self.fail("expected a value") };
        match t.text {
            "(" => {
                self.pos += 1;
                let v = self.ternary(depth + 1);
                if self.peek() != Some(")") {
                    return self.fail("expected `)`");
                }
                self.pos += 1;
                v
            }
            "-" => {
                self.pos += 1;
                self.unary(depth + 1).wrapping_neg()
            }
            "+" => {
                self.pos += 1;
                self.unary(depth + 1)
            }
            "!" => {
                self.pos += 1;
                (self.unary(depth + 1) == 0) as i64
            }
            "~" => {
                self.pos += 1;
                !self.unary(depth + 1)
            }
            _ if t.kind == Kind::Int => {
                self.pos += 1;
                let s = t.text.trim_end_matches(['u', 'U']);
                let v = if let Some(h) = s.strip_prefix("0x").or_else(|| s.strip_prefix("0X")) {
                    i64::from_str_radix(h, 16)
                } else if s.len() > 1 && s.starts_with('0') {
                    i64::from_str_radix(&s[1..], 8)
                } else {
                    s.parse()
                };
                match v {
                    Ok(v) => v,
                    Err(_) => self.fail("invalid integer"),
                }
            }
            _ if t.kind == Kind::Ident => {
                self.pos += 1;
                0
            }
            _ => self.fail("expected a value"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Files the direct path takes give the same tokens, version and diagnostics as the general
    /// path (the lecture programs, a null directive, `#extension`, a bad version, a stray byte).
    #[test]
    fn direct_path_matches_general_path() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../shaders-glsl/lecture");
        let mut texts: Vec<String> =
            std::fs::read_dir(dir).expect("lecture folder").map(|e| std::fs::read_to_string(e.expect("entry").path()).expect("read")).collect();
        texts.push("// c\n#version 330 core\n#\n#extension GL_ARB_explicit_attrib_location : enable\nvoid main() { float x = 1.0; }\n".into());
        texts.push("#version 120\n#pragma optimize(off)\nvoid main() { gl_FragColor = vec4(1); }".into());
        texts.push("#version 500\nvoid main() { int a = 1 @ 2; }".into());
        texts.push("void main() {}".into());
        assert!(texts.len() > 20);
        for text in &texts {
            let f = SourceFile::new("t.glsl", text.as_str());
            let (mut d1, mut d2) = (Vec::new(), Vec::new());
            let arena = bumpalo::Bump::new();
            let fast = preprocess(&f, &arena, 0, &mut d1);
            let raw = lex::lex(&f.text, 0, &mut d2);
            let slow = general(&f, &arena, 0, &mut d2, &raw);
            let toks = |p: &Preprocessed<'_>| p.toks.iter().map(|t| (t.kind, t.text.to_string(), t.span)).collect::<Vec<_>>();
            assert_eq!(toks(&fast), toks(&slow), "{text}");
            assert_eq!((fast.version.number, fast.version.profile, fast.version.span), (slow.version.number, slow.version.profile, slow.version.span));
            let msgs = |d: &[Diagnostic]| d.iter().map(|x| x.message.clone()).collect::<Vec<_>>();
            assert_eq!(msgs(&d1), msgs(&d2), "{text}");
        }
    }

    fn run(src: &str) -> (String, Vec<Diagnostic>) {
        let f = SourceFile::new("t.glsl", src);
        let mut d = Vec::new();
        let arena = bumpalo::Bump::new();
        let p = preprocess(&f, &arena, 0, &mut d);
        let s: Vec<String> = p.toks.iter().map(|t| t.text.to_string()).collect();
        (s.join(" "), d)
    }

    #[test]
    fn object_and_function_macros() {
        let (s, d) = run("#define N 10\n#define SQ(x) ((x)*(x))\nfloat a[N]; float b = SQ(N+1);");
        assert!(d.is_empty(), "{d:?}");
        assert_eq!(s, "float a [ 10 ] ; float b = ( ( 10 + 1 ) * ( 10 + 1 ) ) ;");
    }

    #[test]
    fn conditionals_and_version_macros() {
        let (s, d) = run("#version 330 core\n#if __VERSION__ >= 330 && defined(GL_core_profile)\nyes\n#elif 1\nno\n#else\nno\n#endif\n");
        assert!(d.is_empty(), "{d:?}");
        assert_eq!(s, "yes");
    }

    #[test]
    fn recursive_macros_terminate() {
        let (s, d) = run("#define A B\n#define B A\nA;");
        assert!(d.is_empty());
        assert_eq!(s, "A ;");
        let (_, d) = run(
            "#define A B B\n#define B C C\n#define C D D\n#define D E E\n#define E F F\n#define F G G\n#define G H H\n#define H I I\n#define I J J\n#define J K K\n#define K L L\n#define L M M\n#define M N N\n#define N O O\n#define O P P\n#define P Q Q\n#define Q R R\n#define R S S\n#define S T T\n#define T U U\n#define U V V\nA",
        );
        assert!(d.iter().any(|d| d.message.contains("too large")), "{d:?}");
    }

    #[test]
    fn rescans_with_following_tokens() {
        let (s, d) = run("#define F(x) x+1\n#define G F\nG(2)");
        assert!(d.is_empty());
        assert_eq!(s, "2 + 1");
    }

    #[test]
    fn paste_and_errors() {
        let (s, d) = run("#define CAT(a,b) a##b\nCAT(vec,3)");
        assert!(d.is_empty());
        assert_eq!(s, "vec3");
        let (_, d) = run("x\n#version 330\n");
        assert!(d[0].message.contains("must occur before"));
        let (_, d) = run("#version 300 es\n");
        assert!(d[0].message.contains("GLSL ES"));
        let (_, d) = run("#version 450\n");
        assert!(d[0].message.contains("not supported"));
        let (_, d) = run("#error stop here please\n");
        assert_eq!(d[0].message, "#error stop here please");
    }
}
