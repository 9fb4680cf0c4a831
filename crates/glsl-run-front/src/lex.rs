//! The GLSL lexer: source text to tokens with byte spans, comments and whitespace dropped.
//!
//! It knows only what the preprocessor needs: identifiers, numbers, punctuators and where each
//! line starts (a `#` first on its line starts a directive). A backslash before a newline joins
//! the lines. Characters GLSL does not have are reported at their position and skipped, so one
//! stray byte gives one error, not a cascade.

use crate::diag::{Diagnostic, FileId};
use crate::source::Span;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    Ident,
    Int,
    Float,
    Punct,
}

#[derive(Clone, Copy, Debug)]
pub(crate) struct RawTok {
    pub kind: Kind,
    pub span: Span,
    /// First token on its (logical) line: a `#` here starts a directive.
    pub line_start: bool,
}

/// Length of the punctuator at the start of `rest` (0: not one). Longest match, as C lexes:
/// `<<=`, then two-character operators, then single characters.
#[inline(always)]
fn punct_len(rest: &[u8]) -> usize {
    let c = rest[0];
    // Brackets and separators are one byte whatever follows: most punctuators.
    if matches!(c, b'(' | b')' | b'[' | b']' | b'{' | b'}' | b',' | b';' | b'.' | b'?' | b':' | b'~') {
        return 1;
    }
    let n = rest.get(1).copied().unwrap_or(0);
    match (c, n) {
        (b'<', b'<') | (b'>', b'>') if rest.get(2) == Some(&b'=') => 3,
        (b'+', b'+' | b'=') | (b'-', b'-' | b'=') | (b'<', b'<' | b'=') | (b'>', b'>' | b'=') | (b'=', b'=') | (b'!', b'=') => 2,
        (b'&', b'&' | b'=') | (b'|', b'|' | b'=') | (b'^', b'^' | b'=') | (b'*' | b'/' | b'%', b'=') | (b'#', b'#') => 2,
        (b'(' | b')' | b'[' | b']' | b'{' | b'}' | b'.' | b',' | b';' | b':' | b'?', _) => 1,
        (b'+' | b'-' | b'*' | b'/' | b'%' | b'&' | b'|' | b'^' | b'!' | b'~' | b'=' | b'<' | b'>' | b'#', _) => 1,
        _ => 0,
    }
}

/// Bytes that continue an identifier.
const IDENT: [bool; 256] = {
    let mut t = [false; 256];
    let mut c = 0;
    while c < 256 {
        let b = c as u8;
        t[c] = b.is_ascii_alphanumeric() || b == b'_';
        c += 1;
    }
    t
};

/// Where the identifier continuing at `i` ends: eight bytes at a time (one bounds check per
/// eight), then byte by byte at the end of the text.
#[inline(always)]
fn ident_end(b: &[u8], mut i: usize) -> usize {
    while let Some(chunk) = b.get(i..i + 8) {
        for (k, &c) in chunk.iter().enumerate() {
            if !IDENT[c as usize] {
                return i + k;
            }
        }
        i += 8;
    }
    while i < b.len() && IDENT[b[i] as usize] {
        i += 1;
    }
    i
}

/// A float of the plain form `digits [. digits] [(e|E) [+|-] digits] [f|F]` (a digit somewhere
/// before the exponent): always a valid literal, so the full check (which parses it) is skipped.
fn plain_float(t: &[u8], kind: Kind) -> bool {
    if kind != Kind::Float {
        return false;
    }
    let t = match t.last() {
        Some(b'f' | b'F') => &t[..t.len() - 1],
        _ => t,
    };
    let digits = |t: &[u8], i: &mut usize| {
        let s = *i;
        while *i < t.len() && t[*i].is_ascii_digit() {
            *i += 1;
        }
        *i - s
    };
    let mut i = 0;
    let mut n = digits(t, &mut i);
    if t.get(i) == Some(&b'.') {
        i += 1;
        n += digits(t, &mut i);
    }
    if n == 0 {
        return false;
    }
    if matches!(t.get(i), Some(b'e' | b'E')) {
        i += 1;
        if matches!(t.get(i), Some(b'+' | b'-')) {
            i += 1;
        }
        if digits(t, &mut i) == 0 {
            return false;
        }
    }
    i == t.len()
}

/// Where the lexer puts its tokens, in order.
pub(crate) trait Sink {
    fn tok(&mut self, t: RawTok);
}

impl Sink for Vec<RawTok> {
    #[inline(always)]
    fn tok(&mut self, t: RawTok) {
        self.push(t);
    }
}

/// Whether `word` is one of GLSL `version`'s keywords other than the type names (GLSL 1.10
/// to 4.00 section 3.6): it can name nothing the shader declares.
pub(crate) fn keyword(word: &str, version: u32) -> bool {
    match word {
        "attribute" | "const" | "uniform" | "varying" | "break" | "continue" | "do" | "for" | "while" | "if" | "else" | "in" | "out" | "inout" | "true"
        | "false" | "discard" | "return" | "struct" | "void" => true,
        "invariant" | "centroid" => version >= 120,
        "switch" | "case" | "default" | "flat" | "smooth" | "noperspective" | "lowp" | "mediump" | "highp" | "precision" => version >= 130,
        "layout" => version >= 140,
        // Layout qualifier names that Mesa reads as keywords from 1.40 (GLSL 1.40 reserves them).
        "packed" | "row_major" => version >= 140,
        "patch" | "sample" | "subroutine" | "precise" => version >= 400,
        _ => false,
    }
}

/// Word lengths by first byte, as bit masks (bit `n` of entry `b`: some word of length `n`
/// starts with byte `b`), for [`length_filter_admits`]. Words are ASCII and shorter than 32.
pub(crate) const fn length_masks(words: &[&str]) -> [u32; 128] {
    let mut t = [0u32; 128];
    let mut k = 0;
    while k < words.len() {
        let w = words[k].as_bytes();
        t[w[0] as usize] |= 1 << w.len();
        k += 1;
    }
    t
}

/// Whether `word` has the first byte and length of a word of `masks`: a filter that rules out
/// most identifiers by two loads before any comparison of text.
pub(crate) fn length_filter_admits(masks: &[u32; 128], word: &str) -> bool {
    match word.as_bytes().first() {
        Some(&b) if b < 128 && word.len() < 32 => masks[b as usize] >> word.len() & 1 == 1,
        _ => false,
    }
}

/// The words `reserved_word` may name, as lengths by first byte (bit masks): most identifiers
/// are ruled out by two loads before the word comparisons.
const RESERVED_LENGTHS: [u32; 128] = {
    const WORDS: [&str; 52] = [
        "asm",
        "class",
        "union",
        "enum",
        "typedef",
        "template",
        "this",
        "goto",
        "inline",
        "noinline",
        "public",
        "static",
        "extern",
        "external",
        "interface",
        "long",
        "short",
        "half",
        "fixed",
        "input",
        "output",
        "hvec2",
        "fvec2",
        "sampler3DRect",
        "sizeof",
        "cast",
        "namespace",
        "using",
        "unsigned",
        "packed",
        "switch",
        "default",
        "volatile",
        "lowp",
        "mediump",
        "highp",
        "precision",
        "common",
        "partition",
        "active",
        "superp",
        "filter",
        "image1DShadow",
        "image2DShadow",
        "image1DArrayShadow",
        "image2DArrayShadow",
        "samplerBuffer",
        "row_major",
        "image",
        "iimage",
        "uimage",
        "hvec",
    ];
    const IMAGE_SUFFIXES: [&str; 11] = ["1D", "2D", "3D", "2DRect", "Cube", "Buffer", "1DArray", "2DArray", "CubeArray", "2DMS", "2DMSArray"];
    let mut t = length_masks(&WORDS);
    // `image2D`, `iimage2D`, `uimage2D`, ...
    let mut k = 0;
    while k < IMAGE_SUFFIXES.len() {
        let n = IMAGE_SUFFIXES[k].len();
        t[b'i' as usize] |= 1 << (5 + n) | 1 << (6 + n);
        t[b'u' as usize] |= 1 << (6 + n);
        k += 1;
    }
    t
};

/// Whether `word` has the first byte and length of a word [`reserved_word`] knows.
fn may_be_reserved(word: &str) -> bool {
    length_filter_admits(&RESERVED_LENGTHS, word)
}

/// Whether `word` is reserved for future use in desktop GLSL `version` (with `extensions`
/// enabled), so that a shader may not use it at all: the words of GLSL 1.10 section 3.6 and its
/// successors, with the versions Mesa's lexer gives them (a word a later version makes a keyword
/// is reserved until then). Keywords and type names of the version are not reserved words.
pub(crate) fn reserved_word(word: &str, version: u32, extensions: &[&str]) -> bool {
    if !may_be_reserved(word) {
        return false;
    }
    let ext = |e: &str| extensions.contains(&e);
    match word {
        "asm" | "class" | "union" | "enum" | "typedef" | "template" | "this" | "goto" | "inline" | "noinline" | "public" | "static" | "extern" | "external"
        | "interface" | "long" | "short" | "half" | "fixed" | "input" | "output" | "hvec2" | "hvec3" | "hvec4" | "fvec2" | "fvec3" | "fvec4"
        | "sampler3DRect" | "sizeof" | "cast" | "namespace" | "using" => true,
        "unsigned" => !ext("GL_EXT_gpu_shader4"),
        "packed" => version < 140 && !ext("GL_ARB_uniform_buffer_object"),
        "switch" | "default" => version < 130,
        "volatile" => version < 420 && !ext("GL_ARB_shader_image_load_store") && !ext("GL_ARB_shader_storage_buffer_object"),
        "lowp" | "mediump" | "highp" | "precision" => version == 120,
        "common" | "partition" | "active" | "superp" | "filter" | "image1DShadow" | "image2DShadow" | "image1DArrayShadow" | "image2DArrayShadow" => {
            version >= 130
        }
        "samplerBuffer" => (130..140).contains(&version),
        "row_major" => (130..140).contains(&version) && !ext("GL_ARB_uniform_buffer_object"),
        _ if (130..420).contains(&version) && !ext("GL_ARB_shader_image_load_store") => is_image_type(word),
        _ => false,
    }
}

/// `image2D`, `iimageCube`, `uimage2DMSArray`, ...: image types, keywords from GLSL 4.20.
fn is_image_type(word: &str) -> bool {
    // `image2D` itself starts with `i`: the prefix is stripped only before another `image`.
    let rest = if word.starts_with("image") { word } else { word.strip_prefix('i').or_else(|| word.strip_prefix('u')).unwrap_or(word) };
    matches!(rest.strip_prefix("image"), Some("1D" | "2D" | "3D" | "2DRect" | "Cube" | "Buffer" | "1DArray" | "2DArray" | "CubeArray" | "2DMS" | "2DMSArray"))
}

/// Lexes a whole file. Errors are pushed to `diags`; lexing always reaches the end.
pub(crate) fn lex(text: &str, file: FileId, diags: &mut Vec<Diagnostic>) -> Vec<RawTok> {
    let mut toks = Vec::with_capacity(text.len() / 4);
    lex_into(text, file, diags, &mut toks);
    toks
}

/// [`lex`], handing each token to `sink`.
pub(crate) fn lex_into(text: &str, file: FileId, diags: &mut Vec<Diagnostic>, sink: &mut impl Sink) {
    let b = text.as_bytes();
    let mut i = 0usize;
    let mut line_start = true;
    let (mut stray, mut stray_end) = (0usize, 0usize);
    while i < b.len() {
        let c = b[i];
        match c {
            b'\n' => {
                line_start = true;
                i += 1;
            }
            b' ' | b'\t' | b'\r' | 0x0b | 0x0c => {
                // Indentation comes in runs.
                i += 1;
                while i < b.len() && matches!(b[i], b' ' | b'\t') {
                    i += 1;
                }
            }
            b'\\' if matches!(b.get(i + 1), Some(b'\n')) => i += 2,
            b'\\' if b.get(i + 1) == Some(&b'\r') && b.get(i + 2) == Some(&b'\n') => i += 3,
            b'/' if b.get(i + 1) == Some(&b'/') => {
                // To the end of the line (str::find on a byte uses memchr).
                i = text[i..].find('\n').map_or(b.len(), |k| i + k);
            }
            b'/' if b.get(i + 1) == Some(&b'*') => {
                let start = i;
                i += 2;
                loop {
                    if i + 1 >= b.len() {
                        diags.push(Diagnostic::error("unterminated block comment").at(file, Span::new(start as u32, start as u32 + 2), "comment starts here"));
                        i = b.len();
                        break;
                    }
                    if b[i] == b'*' && b[i + 1] == b'/' {
                        i += 2;
                        break;
                    }
                    if b[i] == b'\n' {
                        line_start = true;
                    }
                    i += 1;
                }
            }
            b'a'..=b'z' | b'A'..=b'Z' | b'_' => {
                let start = i;
                i = ident_end(b, i + 1);
                sink.tok(RawTok { kind: Kind::Ident, span: Span::new(start as u32, i as u32), line_start });
                line_start = false;
            }
            b'0'..=b'9' | b'.' if c != b'.' || b.get(i + 1).is_some_and(u8::is_ascii_digit) => {
                let start = i;
                let (kind, end) = lex_number(b, start);
                i = end;
                let span = Span::new(start as u32, i as u32);
                if !plain_float(&b[start..i], kind)
                    && let Err(why) = check_number(&text[start..i], kind)
                {
                    diags.push(Diagnostic::error(format!("invalid number `{}`", &text[start..i])).at(file, span, why));
                }
                sink.tok(RawTok { kind, span, line_start });
                line_start = false;
            }
            _ => {
                let len = punct_len(&b[i..]);
                if len > 0 {
                    sink.tok(RawTok { kind: Kind::Punct, span: Span::new(i as u32, (i + len) as u32), line_start });
                    line_start = false;
                    i += len;
                } else {
                    let ch = text[i..].chars().next().unwrap_or('\u{fffd}');
                    let w = ch.len_utf8();
                    // A file of stray bytes would otherwise make a diagnostic per byte (a
                    // million for a 2 MB file): the first ones are reported, the rest counted
                    // in one.
                    stray += 1;
                    if stray <= MAX_STRAY_REPORTED {
                        let shown = if ch.is_control() { format!("U+{:04X}", ch as u32) } else { format!("'{ch}'") };
                        diags.push(Diagnostic::error(format!("unexpected character {shown}")).at(
                            file,
                            Span::new(i as u32, (i + w) as u32),
                            "GLSL has no such character here",
                        ));
                    } else {
                        stray_end = i + w;
                    }
                    i += w;
                }
            }
        }
    }
    if stray > MAX_STRAY_REPORTED {
        let d = Diagnostic::error(format!("{} more unexpected characters", stray - MAX_STRAY_REPORTED))
            .at(file, Span::new(stray_end.saturating_sub(1) as u32, stray_end as u32), "the last one")
            .note(format!("only the first {MAX_STRAY_REPORTED} are shown one by one"));
        diags.push(d);
    }
}

/// Stray characters reported one by one in a file; the rest are counted in one diagnostic.
const MAX_STRAY_REPORTED: usize = 50;

/// Scans a number starting at `start`: decimal, octal or hex integers with an optional `u`, and
/// floats with a fraction and/or exponent and an optional `f`/`lf` suffix. Returns its kind and
/// where it ends. Not inlined, so that the lexer's cursor stays in a register.
#[inline(never)]
fn lex_number(b: &[u8], start: usize) -> (Kind, usize) {
    let mut end = start;
    let kind = number_kind(b, &mut end);
    (kind, end)
}

fn number_kind(b: &[u8], i: &mut usize) -> Kind {
    let start = *i;
    if b[*i] == b'0' && matches!(b.get(*i + 1), Some(b'x' | b'X')) {
        *i += 2;
        while *i < b.len() && b[*i].is_ascii_hexdigit() {
            *i += 1;
        }
        if matches!(b.get(*i), Some(b'u' | b'U')) {
            *i += 1;
        }
        while *i < b.len() && (b[*i].is_ascii_alphanumeric() || b[*i] == b'_') {
            *i += 1;
        }
        return Kind::Int;
    }
    let mut float = false;
    while *i < b.len() && b[*i].is_ascii_digit() {
        *i += 1;
    }
    if b.get(*i) == Some(&b'.') {
        float = true;
        *i += 1;
        while *i < b.len() && b[*i].is_ascii_digit() {
            *i += 1;
        }
    }
    if matches!(b.get(*i), Some(b'e' | b'E')) {
        let save = *i;
        *i += 1;
        if matches!(b.get(*i), Some(b'+' | b'-')) {
            *i += 1;
        }
        if b.get(*i).is_some_and(u8::is_ascii_digit) {
            float = true;
            while *i < b.len() && b[*i].is_ascii_digit() {
                *i += 1;
            }
        } else {
            *i = save;
        }
    }
    if float || *i > start {
        match b.get(*i) {
            Some(b'f' | b'F') => {
                float = true;
                *i += 1;
            }
            Some(b'l' | b'L') if matches!(b.get(*i + 1), Some(b'f' | b'F')) => {
                float = true;
                *i += 2;
            }
            Some(b'u' | b'U') if !float => *i += 1,
            _ => {}
        }
    }
    // Glued garbage such as `1abc` stays part of the token so the error names all of it.
    while *i < b.len() && (b[*i].is_ascii_alphanumeric() || b[*i] == b'_') {
        *i += 1;
    }
    if float { Kind::Float } else { Kind::Int }
}

/// Checks a number token against GLSL's literal grammar (and what WebGPU can hold).
fn check_number(t: &str, kind: Kind) -> Result<(), &'static str> {
    if kind == Kind::Float {
        // `lf`/`LF` (a double, GLSL 4.00: checked with the version) or `f`/`F`.
        let body = t.strip_suffix("lf").or_else(|| t.strip_suffix("LF")).or_else(|| t.strip_suffix(['f', 'F'])).unwrap_or(t);
        return body.parse::<f64>().map(|_| ()).map_err(|_| "not a floating-point literal");
    }
    int_literal(t).map(|_| ())
}

/// An integer literal's value and whether it is unsigned (`u`): decimal, octal (`017`) or
/// hexadecimal, up to 2⁶⁴−1. GLSL's integers are 32 bits: what a larger value is depends on
/// the version, which the parser knows (`parse::body`: an error from GLSL 1.30 on, its low 32
/// bits before, as Mesa takes it).
pub(crate) fn int_literal(t: &str) -> Result<(u64, bool), &'static str> {
    let digits = t.strip_suffix(['u', 'U']).unwrap_or(t);
    let value = if let Some(h) = digits.strip_prefix("0x").or_else(|| digits.strip_prefix("0X")) {
        if h.is_empty() || !h.bytes().all(|c| c.is_ascii_hexdigit()) {
            return Err("hexadecimal literals need digits 0-9, a-f after `0x`");
        }
        u64::from_str_radix(h, 16).map_err(|_| "integer literal too large")?
    } else if digits.len() > 1 && digits.starts_with('0') {
        if !digits.bytes().all(|c| (b'0'..=b'7').contains(&c)) {
            return Err("octal literals (leading 0) take digits 0-7");
        }
        u64::from_str_radix(digits, 8).map_err(|_| "integer literal too large")?
    } else {
        if !digits.bytes().all(|c| c.is_ascii_digit()) {
            return Err("not a number: letters are glued to the digits");
        }
        digits.parse::<u64>().map_err(|_| "integer literal too large")?
    };
    Ok((value, digits.len() < t.len()))
}

/// What a token of GLSL text is (see [`tokens`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TokenKind {
    Identifier,
    Number,
    Punctuator,
}

/// A token of GLSL text as glsl-run's lexer reads it (comments and whitespace skipped,
/// directives not applied): for tools that edit shader text by tokens, such as the lab's
/// mutations of a reference program.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Token {
    pub kind: TokenKind,
    pub span: Span,
}

/// The tokens of `text`; characters GLSL does not have are skipped.
pub fn tokens(text: &str) -> Vec<Token> {
    let mut ignored = Vec::new();
    lex(text, 0, &mut ignored)
        .into_iter()
        .map(|t| Token {
            kind: match t.kind {
                Kind::Ident => TokenKind::Identifier,
                Kind::Int | Kind::Float => TokenKind::Number,
                Kind::Punct => TokenKind::Punctuator,
            },
            span: t.span,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    /// The eight-at-a-time scan ends identifiers where the byte-by-byte scan does.
    #[test]
    fn identifier_ends() {
        for text in ["a", "abcdefg", "abcdefgh", "abcdefghi", "abcdefghijklmnopq", "abcdefgh+", "ab c", "x_1.y", "longer_name_here(1)", "é"] {
            let b = text.as_bytes();
            let plain = b.iter().position(|&c| !IDENT[c as usize]).unwrap_or(b.len());
            assert_eq!(ident_end(b, 0), plain, "{text}");
        }
    }

    /// The length filter keeps every word `reserved_word` matches (its arms' words, and the
    /// image types).
    #[test]
    fn reserved_filter_keeps_every_reserved_word() {
        let arms = "asm class union enum typedef template this goto inline noinline public static extern external interface long short half fixed \
                    input output hvec2 hvec3 hvec4 fvec2 fvec3 fvec4 sampler3DRect sizeof cast namespace using unsigned packed switch default volatile \
                    lowp mediump highp precision common partition active superp filter image1DShadow image2DShadow image1DArrayShadow \
                    image2DArrayShadow samplerBuffer row_major";
        let mut words: Vec<String> = arms.split_whitespace().map(str::to_string).collect();
        for p in ["", "i", "u"] {
            for d in ["1D", "2D", "3D", "2DRect", "Cube", "Buffer", "1DArray", "2DArray", "CubeArray", "2DMS", "2DMSArray"] {
                words.push(format!("{p}image{d}"));
            }
        }
        for w in &words {
            assert!(may_be_reserved(w), "{w}");
            assert!([110, 120, 130, 140, 150, 330, 400].iter().any(|&v| reserved_word(w, v, &[])), "{w}");
        }
        assert!(!may_be_reserved("lightDirection") && !may_be_reserved("") && !may_be_reserved("é"));
    }

    use super::*;

    fn kinds(s: &str) -> Vec<(Kind, String)> {
        let mut d = Vec::new();
        lex(s, 0, &mut d).iter().map(|t| (t.kind, s[t.span.range()].to_string())).collect()
    }

    #[test]
    fn numbers_and_puncts() {
        let k = kinds("a+=1.5e-3f; b<<=0x1Fu .5 1e5 3u x##y");
        let texts: Vec<&str> = k.iter().map(|x| x.1.as_str()).collect();
        assert_eq!(texts, ["a", "+=", "1.5e-3f", ";", "b", "<<=", "0x1Fu", ".5", "1e5", "3u", "x", "##", "y"]);
        assert_eq!(k[2].0, Kind::Float);
        assert_eq!(k[8].0, Kind::Float);
        assert_eq!(k[9].0, Kind::Int);
    }

    #[test]
    fn comments_and_lines() {
        let mut d = Vec::new();
        let t = lex("a /* x\n y */ b // c\n#d", 0, &mut d);
        assert!(d.is_empty());
        assert_eq!(t.len(), 4);
        assert!(t[1].line_start, "a newline inside a block comment starts a line");
        assert!(t[2].line_start);
    }

    #[test]
    fn plain_floats_skip_only_valid_checks() {
        for t in ["1.0", ".5", "1.", "1e5", "1.5e-3f", "2E+10F", "0.0f", "1e", "1.5e", "1e+", "1.0lf", "1.0x", "1ef", "1.5.5"] {
            let (kind, i) = lex_number(t.as_bytes(), 0);
            if plain_float(&t.as_bytes()[..i], kind) {
                assert!(check_number(&t[..i], kind).is_ok(), "{t} skipped the check but is invalid");
            }
        }
        assert!(plain_float(b"1.5e-3f", Kind::Float));
        assert!(!plain_float(b"1e", Kind::Float));
        assert!(!plain_float(b"1.0lf", Kind::Float));
    }

    #[test]
    fn bad_character_reported_once() {
        let mut d = Vec::new();
        let t = lex("a @ b é", 0, &mut d);
        assert_eq!(t.len(), 2);
        assert_eq!(d.len(), 2);
        assert!(d[0].message.contains("'@'"));
    }
}
