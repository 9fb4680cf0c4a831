//! Reading a `.shader_test` file: sections, requirements, vertex data and test commands, each
//! with its line in the file.

use std::ops::Range;

#[derive(Clone, Debug)]
pub struct Section {
    /// 1-based line of the section header.
    pub header_line: usize,
    /// Byte range of the body in the file text.
    pub body: Range<usize>,
}

#[derive(Clone, Debug)]
pub struct Line {
    pub number: usize,
    pub text: String,
}

#[derive(Clone, Debug, Default)]
pub struct ShaderTest {
    pub requires: Vec<Line>,
    pub vertex: Option<Section>,
    pub vertex_passthrough: bool,
    pub fragment: Option<Section>,
    pub vertex_data: Vec<Line>,
    pub test: Vec<Line>,
    /// Sections glsl-run does not run (geometry shaders, ARB programs, ...).
    pub unsupported: Vec<(String, usize)>,
}

/// The non-blank lines of a section body with their file line numbers, comments removed.
fn lines_of(text: &str, body: &Range<usize>, first_line: usize) -> Vec<Line> {
    without_comments(text.get(body.clone()).unwrap_or_default())
        .lines()
        .enumerate()
        .filter_map(|(i, l)| {
            let t = l.trim();
            (!t.is_empty()).then(|| Line { number: first_line + i, text: t.to_string() })
        })
        .collect()
}

/// `text` with its comments blanked: `#` to the end of the line (piglit's comments in
/// `[require]`, `[test]` and `[vertex data]`) and `/* ... */`, which may span lines (piglit's
/// files put them in `[require]`, where shader_runner passes over any line it does not know).
/// Newlines are kept, so every line keeps its number.
pub fn without_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut chars = text.chars().peekable();
    let mut in_block = false;
    let mut in_line = false;
    while let Some(c) = chars.next() {
        if c == '\n' {
            in_line = false;
            out.push('\n');
            continue;
        }
        if in_block {
            if c == '*' && chars.peek() == Some(&'/') {
                chars.next();
                in_block = false;
            }
            out.push(' ');
        } else if in_line {
            out.push(' ');
        } else if c == '#' {
            in_line = true;
            out.push(' ');
        } else if c == '/' && chars.peek() == Some(&'*') {
            chars.next();
            in_block = true;
            out.push(' ');
        } else {
            out.push(c);
        }
    }
    out
}

impl ShaderTest {
    /// How many `probe` commands (`probe …`, `relative probe …`) the `[test]` section has.
    pub fn probe_count(&self) -> usize {
        self.test.iter().filter(|l| is_probe(&l.text)).count()
    }
}

/// Whether a `[test]` command is a probe.
fn is_probe(t: &str) -> bool {
    let mut w = t.split_whitespace();
    match w.next() {
        Some("probe") => true,
        Some("relative") => w.next() == Some("probe"),
        _ => false,
    }
}

/// The text after the first `n` whitespace-separated words of `s` (always at a character
/// boundary, whatever whitespace separates the words).
pub fn after_words(s: &str, n: usize) -> &str {
    let mut rest = s.trim_start();
    for _ in 0..n {
        let end = rest.find(char::is_whitespace).unwrap_or(rest.len());
        rest = rest[end..].trim_start();
    }
    rest
}

/// Splits a file into its sections (text before the first section is ignored).
pub fn parse(text: &str) -> ShaderTest {
    let mut t = ShaderTest::default();
    let mut headers: Vec<(String, usize, usize, usize)> = Vec::new(); // (name, line, header start, body start)
    let mut offset = 0;
    for (i, line) in text.split_inclusive('\n').enumerate() {
        let trimmed = line.trim_end_matches(['\n', '\r']);
        if trimmed.starts_with('[') && trimmed.trim_end().ends_with(']') {
            let name = trimmed.trim_end().trim_start_matches('[').trim_end_matches(']').trim().to_string();
            headers.push((name, i + 1, offset, offset + line.len()));
        }
        offset += line.len();
    }
    for (k, (name, line, _, body_start)) in headers.iter().enumerate() {
        let end = headers.get(k + 1).map_or(text.len(), |h| h.2);
        let body = *body_start..end.max(*body_start);
        let first = line + 1;
        match name.as_str() {
            "require" => t.requires = lines_of(text, &body, first),
            "vertex shader" => t.vertex = Some(Section { header_line: *line, body }),
            "vertex shader passthrough" => t.vertex_passthrough = true,
            "fragment shader" => t.fragment = Some(Section { header_line: *line, body }),
            "vertex data" => t.vertex_data = lines_of(text, &body, first),
            "test" => t.test = lines_of(text, &body, first),
            other => t.unsupported.push((other.to_string(), *line)),
        }
    }
    t
}

/// The file's text with everything but `section` blanked (newlines kept), so a shader compiled
/// from it reports the file's own line and column numbers.
pub fn isolate(text: &str, section: &Section) -> String {
    let mut out = String::with_capacity(text.len());
    for (i, c) in text.char_indices() {
        if section.body.contains(&i) || c == '\n' {
            out.push(c);
        } else if c != '\r' {
            out.push(' ');
        } else {
            out.push('\r');
        }
    }
    out
}

#[cfg(test)]
// Tests stop at the first surprise: `unwrap` is how they say so.
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn sections_and_lines() {
        let text = "junk\n[require]\nGLSL >= 1.30 # comment\n\n[fragment shader]\nvoid main() {}\n[test]\nclear color 0 1 0 1\nclear\n";
        let t = parse(text);
        assert_eq!(t.requires.len(), 1);
        assert_eq!(t.requires[0].number, 3);
        assert_eq!(t.requires[0].text, "GLSL >= 1.30");
        let fs = t.fragment.clone().unwrap();
        assert_eq!(fs.header_line, 5);
        assert_eq!(&text[fs.body.clone()], "void main() {}\n");
        assert_eq!(t.test.len(), 2);
        assert_eq!(t.test[1].number, 9);
        let iso = isolate(text, &fs);
        assert_eq!(iso.lines().nth(5), Some("void main() {}"));
        assert_eq!(iso.lines().count(), text.lines().count());
    }

    #[test]
    fn probes_are_counted_in_the_test_section_only() {
        let text = "[require]\nprobe rgba 0 0 0 0 0 0\n[test]\nclear\nprobe all rgba 0 0 0 1\nrelative probe rgb (0.5, 0.5) (1, 0, 0)\n# probe rgba 1 1 0 0 0 0\nprobe rect rgb (0, 0, 1, 1) (0, 0, 0)\nrelative draw\n";
        assert_eq!(parse(text).probe_count(), 3);
        assert_eq!(parse("[test]\ndraw rect -1 -1 2 2\n").probe_count(), 0);
        assert_eq!(parse("").probe_count(), 0);
    }

    #[test]
    fn comments_keep_line_numbers() {
        let text = "[require]\nGLSL >= 1.10 /* trailing */\n/* a comment\n * over lines\n */\n# hash /* not a block\nSIZE 64 64 # size\n[test]\n/* a */ clear /* b */ # c\n";
        let t = parse(text);
        let req: Vec<(usize, &str)> = t.requires.iter().map(|l| (l.number, l.text.as_str())).collect();
        assert_eq!(req, [(2, "GLSL >= 1.10"), (7, "SIZE 64 64")]);
        assert_eq!(t.test.iter().map(|l| (l.number, l.text.as_str())).collect::<Vec<_>>(), [(9, "clear")]);
        // An unclosed comment runs to the end of the section.
        assert_eq!(without_comments("a /* b\nc"), "a    \n ");
    }

    #[test]
    fn after_words_cuts_at_character_boundaries() {
        assert_eq!(after_words("clear color 1 2 3 4", 2), "1 2 3 4");
        // Wide whitespace where a byte count would land inside a character.
        assert_eq!(after_words("clear     \u{3000}color 0 0 0 0", 2), "0 0 0 0");
        assert_eq!(after_words("probe", 3), "");
    }
}
