//! Source files as the user wrote them, and spans into them.
//!
//! Every position the front end reports is a byte [`Span`] into [`SourceFile::text`], which is the
//! file's contents minus a leading UTF-8 byte-order mark. Lines and columns are computed here, once:
//! lines are split at `\n` (so CRLF files count the same lines), columns count characters (so tabs
//! and non-ASCII text before a position shift it by one column each, as an editor shows them).

use std::fmt;

/// A byte range `start..end` in one [`SourceFile`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Span {
    pub start: u32,
    pub end: u32,
}

impl Span {
    pub const fn new(start: u32, end: u32) -> Self {
        Span { start, end }
    }

    /// The smallest span covering both.
    pub fn to(self, other: Span) -> Span {
        Span { start: self.start.min(other.start), end: self.end.max(other.end) }
    }

    pub fn range(self) -> std::ops::Range<usize> {
        self.start as usize..self.end as usize
    }

    pub fn is_empty(self) -> bool {
        self.start >= self.end
    }
}

/// The pipeline stage a source file is written for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Stage {
    Vertex,
    Fragment,
}

impl Stage {
    pub const ALL: [Stage; 2] = [Stage::Vertex, Stage::Fragment];

    pub fn name(self) -> &'static str {
        match self {
            Stage::Vertex => "vertex",
            Stage::Fragment => "fragment",
        }
    }

    /// Short name used in generated identifiers (`vs`, `fs`).
    pub fn short(self) -> &'static str {
        match self {
            Stage::Vertex => "vs",
            Stage::Fragment => "fs",
        }
    }

    /// The stage a file name implies by its extension, as GL tools name them.
    pub fn from_path(path: &str) -> Option<Stage> {
        let ext = path.rsplit_once('.').map(|(_, e)| e.to_ascii_lowercase())?;
        match ext.as_str() {
            "vert" | "vs" | "vsh" | "vertexshader" | "glslv" => Some(Stage::Vertex),
            "frag" | "fs" | "fsh" | "fragmentshader" | "glslf" => Some(Stage::Fragment),
            _ => None,
        }
    }

    pub(crate) fn naga(self) -> naga::ShaderStage {
        match self {
            Stage::Vertex => naga::ShaderStage::Vertex,
            Stage::Fragment => naga::ShaderStage::Fragment,
        }
    }
}

impl fmt::Display for Stage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// One shader file: its display name and its text (without a byte-order mark).
#[derive(Clone, Debug)]
pub struct SourceFile {
    pub name: String,
    pub text: String,
    line_starts: Vec<u32>,
}

/// Files larger than this are rejected before lexing (spans are `u32`; real shaders are tiny).
pub const MAX_SOURCE_BYTES: usize = 16 << 20;

impl SourceFile {
    /// Builds a file from raw bytes: a UTF-8 BOM is dropped. Bytes that are not UTF-8 (a
    /// Latin-1 `é` in a comment, which GL drivers accept) are read as `@`, one for one, so every
    /// offset stays the file's; the error side names the first of them (callers warn: in a
    /// comment they are harmless, elsewhere the lexer reports the `@` at that very byte).
    pub fn from_bytes(name: impl Into<String>, bytes: Vec<u8>) -> Result<SourceFile, (SourceFile, Span)> {
        let name = name.into();
        let bytes = match bytes.strip_prefix(b"\xEF\xBB\xBF") {
            Some(rest) => rest.to_vec(),
            None => bytes,
        };
        match String::from_utf8(bytes) {
            Ok(text) => Ok(SourceFile::new(name, text)),
            Err(e) => {
                let first = e.utf8_error().valid_up_to() as u32;
                let bytes = e.into_bytes();
                let mut text = String::with_capacity(bytes.len());
                let mut rest = &bytes[..];
                while !rest.is_empty() {
                    match std::str::from_utf8(rest) {
                        Ok(s) => {
                            text.push_str(s);
                            break;
                        }
                        Err(e) => {
                            let (good, bad) = rest.split_at(e.valid_up_to());
                            text.push_str(std::str::from_utf8(good).unwrap_or_default());
                            let n = e.error_len().unwrap_or(bad.len());
                            text.extend(std::iter::repeat_n('@', n));
                            rest = &bad[n..];
                        }
                    }
                }
                Err((SourceFile::new(name, text), Span::new(first, first + 1)))
            }
        }
    }

    pub fn new(name: impl Into<String>, text: impl Into<String>) -> SourceFile {
        let mut text: String = text.into();
        if let Some(rest) = text.strip_prefix('\u{feff}') {
            text = rest.to_string();
        }
        let mut line_starts = vec![0u32];
        for (i, b) in text.bytes().enumerate() {
            if b == b'\n' {
                line_starts.push(i as u32 + 1);
            }
        }
        SourceFile { name: name.into(), text, line_starts }
    }

    /// 1-based line number of a byte offset.
    pub fn line_of(&self, offset: u32) -> usize {
        match self.line_starts.binary_search(&offset) {
            Ok(i) => i + 1,
            Err(i) => i,
        }
    }

    /// 1-based (line, column) of a byte offset; the column counts characters.
    pub fn line_col(&self, offset: u32) -> (usize, usize) {
        let line = self.line_of(offset);
        let start = self.line_starts[line - 1] as usize;
        let offset = (offset as usize).min(self.text.len());
        let col = self.text.get(start..offset).map_or(offset - start, |s| s.chars().count()) + 1;
        (line, col)
    }

    /// Byte offset where a 1-based line starts.
    pub fn line_start(&self, line: usize) -> u32 {
        self.line_starts.get(line.saturating_sub(1)).copied().unwrap_or(self.text.len() as u32)
    }

    pub fn line_count(&self) -> usize {
        self.line_starts.len()
    }

    /// The text of a 1-based line, without its line ending.
    pub fn line_text(&self, line: usize) -> &str {
        let start = self.line_start(line) as usize;
        let end = self.line_starts.get(line).map_or(self.text.len(), |&e| e as usize);
        self.text.get(start..end).unwrap_or("").trim_end_matches(['\n', '\r'])
    }

    pub(crate) fn slice(&self, span: Span) -> &str {
        self.text.get(span.range()).unwrap_or("")
    }
}
