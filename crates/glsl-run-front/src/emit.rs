//! The text handed to naga, and the map from every byte of it back to the user's source.
//!
//! Tokens are written separated by single spaces; each written token records the span of the
//! user's token it came from (or of the declaration a synthesized token stands for). A run of the
//! user's tokens that needs no rewriting is copied from the user's text as one piece, and maps
//! back byte for byte. A span naga reports in this text is mapped back through [`Out::original`].

use crate::source::Span;

#[derive(Default, Debug)]
pub(crate) struct Out {
    pub text: String,
    /// (start in `text`, original span, copied verbatim), sorted by start.
    map: Vec<(u32, Span, bool)>,
    /// The user's `main` (where errors naga gives no position for are shown).
    pub main_span: Option<Span>,
    /// The text does not end a line: the next token needs a space before it.
    mid_line: bool,
    /// `Options::check_nonfinite`: the stage's sites, in the order of their ids.
    pub sites: Vec<crate::nonfinite::FoundSite>,
    /// Gathers written as level-0 lookups: where each lookup's name starts in `text`, and the
    /// component it gathers (`ir::make_gathers`).
    pub gathers: Vec<(u32, u8)>,
}

impl Out {
    pub fn with_capacity(n: usize) -> Out {
        Out { text: String::with_capacity(n), map: Vec::with_capacity(n / 4), main_span: None, mid_line: false, sites: Vec::new(), gathers: Vec::new() }
    }

    /// Where the next token written starts in `text` (after the space that may precede it).
    pub fn next_start(&self) -> u32 {
        self.text.len() as u32 + u32::from(self.mid_line)
    }

    /// Writes one token that stands for `span` in the user's file (a token holds no newline).
    pub fn t(&mut self, s: &str, span: Span) {
        if self.mid_line {
            self.text.push(' ');
        }
        self.mid_line = true;
        // A token for the span of the entry before it needs none of its own: every byte up to
        // the next entry maps to that span (most declarations glsl-run writes are one span).
        if self.map.last().is_none_or(|e| e.2 || e.1 != span) {
            self.map.push((self.text.len() as u32, span, false));
        }
        // One-byte tokens (`;`, `(`, `,`) are most of them: pushed without a `memcpy` call.
        match s.as_bytes() {
            &[b] => self.text.push(char::from(b)),
            _ => self.text.push_str(s),
        }
    }

    /// Writes the user's text `s`, which starts at byte `at` of the user's file.
    pub fn verbatim(&mut self, s: &str, at: u32) {
        if self.mid_line {
            self.text.push(' ');
        }
        self.mid_line = true;
        self.map.push((self.text.len() as u32, Span::new(at, at + s.len() as u32), true));
        self.text.push_str(s);
    }

    /// Writes several tokens (separated by spaces in `s`) for one span.
    pub fn ts(&mut self, s: &str, span: Span) {
        // Trimmed by bytes (`trim_matches` decodes characters from both ends).
        let bytes = s.as_bytes();
        let start = bytes.iter().position(|&b| b != b' ').unwrap_or(bytes.len());
        let end = bytes.iter().rposition(|&b| b != b' ').map_or(start, |k| k + 1);
        let s = s.get(start..end).unwrap_or("");
        if single_spaced(s) {
            // Single spaces already: one piece and one map entry, which maps every byte to
            // `span` as one entry per token would.
            if !s.is_empty() {
                self.t(s, span);
            }
            return;
        }
        for part in s.split(' ').filter(|p| !p.is_empty()) {
            self.t(part, span);
        }
    }

    pub fn nl(&mut self) {
        if self.mid_line || self.text.is_empty() {
            self.text.push('\n');
        }
        self.mid_line = false;
    }

    fn at(&self, pos: u32) -> Option<Span> {
        let i = match self.map.binary_search_by_key(&pos, |e| e.0) {
            Ok(i) => i,
            Err(0) => return self.map.first().map(|e| e.1),
            Err(i) => i - 1,
        };
        let &(start, span, verbatim) = self.map.get(i)?;
        if !verbatim {
            return Some(span);
        }
        // The byte itself (a separator after the piece maps to its end).
        let p = (span.start + (pos - start)).min(span.end.saturating_sub(1));
        Some(Span::new(p, p + 1))
    }

    /// The user's span for a byte range of `text` (as naga reports it).
    pub fn original(&self, start: u32, end: u32) -> Option<Span> {
        let s = self.at(start)?;
        let e = self.at(end.saturating_sub(1).max(start)).unwrap_or(s);
        if e.start >= s.start && e.end <= s.end + 4096 && e.end >= s.end { Some(Span::new(s.start, e.end)) } else { Some(s) }
    }
}

/// No two spaces in a row. Eight bytes at a time (the texts are written once per stage, some
/// of them long): `str::contains` sets up a substring searcher, and a byte loop is slower.
fn single_spaced(s: &str) -> bool {
    const LOW7: u64 = 0x7f7f_7f7f_7f7f_7f7f;
    const HIGH: u64 = 0x8080_8080_8080_8080;
    const SPACES: u64 = 0x2020_2020_2020_2020;
    let bytes = s.as_bytes();
    let mut chunks = bytes.chunks_exact(8);
    let mut space_before = false;
    for chunk in &mut chunks {
        let x = u64::from_le_bytes(chunk.try_into().unwrap_or([0; 8])) ^ SPACES;
        // The high bit of each byte that was a space (exact: no carry crosses a byte).
        let spaces = !(((x & LOW7) + LOW7) | x) & HIGH;
        if spaces & (spaces >> 8) != 0 || space_before && spaces & 0x80 != 0 {
            return false;
        }
        space_before = spaces >> 63 != 0;
    }
    for &b in chunks.remainder() {
        let space = b == b' ';
        if space && space_before {
            return false;
        }
        space_before = space;
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn single_spaces() {
        for (text, single) in [
            ("", true),
            ("a b c", true),
            ("a  b", false),
            ("abcdefg  h", false),
            ("abcdefgh  ij", false),
            ("abcdefg ", true),
            ("abcdefg  ", false),
            ("a b c d e f g h i j k", true),
            ("!!!!!!! !!!!!!! !", true),
        ] {
            assert_eq!(single_spaced(text), single, "{text:?}");
        }
        for k in 0..23 {
            let mut t = "x".repeat(24);
            t.replace_range(k..k + 2, "  ");
            assert!(!single_spaced(&t), "{t:?}");
        }
    }

    #[test]
    fn maps_back() {
        let mut o = Out::default();
        o.t("uniform", Span::new(10, 17));
        o.t("float", Span::new(18, 23));
        o.nl();
        o.t("x", Span::new(40, 41));
        assert_eq!(o.text, "uniform float\nx");
        assert_eq!(o.original(8, 13), Some(Span::new(18, 23)));
        assert_eq!(o.original(0, 13), Some(Span::new(10, 23)));
        assert_eq!(o.original(14, 15), Some(Span::new(40, 41)));
    }

    #[test]
    fn verbatim_pieces_map_byte_for_byte() {
        let mut o = Out::default();
        o.t("x", Span::new(0, 1));
        // "y = a+b" copied from byte 20 of the user's file.
        o.verbatim("y = a+b", 20);
        o.t(";", Span::new(40, 41));
        assert_eq!(o.text, "x y = a+b ;");
        // `a+b` is bytes 6..9 here and 24..27 there.
        assert_eq!(o.original(6, 9), Some(Span::new(24, 27)));
        assert_eq!(o.original(2, 3), Some(Span::new(20, 21)));
        assert_eq!(o.original(10, 11), Some(Span::new(40, 41)));
        // The whole piece and the token after it.
        assert_eq!(o.original(2, 11), Some(Span::new(20, 41)));
    }
}
