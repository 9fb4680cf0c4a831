//! The text handed to naga, and the map from every byte of it back to the user's source.
//!
//! Tokens are written separated by single spaces; each written token records the span of the
//! user's token it came from (or of the declaration a synthesized token stands for). A span naga
//! reports in this text is mapped back through [`Out::original`].

use crate::source::Span;

#[derive(Default, Debug)]
pub(crate) struct Out {
    pub text: String,
    /// (start in `text`, original span), sorted by start.
    map: Vec<(u32, Span)>,
    /// The user's `main` (where errors naga gives no position for are shown).
    pub main_span: Option<Span>,
    /// The text does not end a line: the next token needs a space before it.
    mid_line: bool,
}

impl Out {
    pub fn with_capacity(n: usize) -> Out {
        Out { text: String::with_capacity(n), map: Vec::with_capacity(n / 4), main_span: None, mid_line: false }
    }

    /// Writes one token that stands for `span` in the user's file (a token holds no newline).
    pub fn t(&mut self, s: &str, span: Span) {
        if self.mid_line {
            self.text.push(' ');
        }
        self.mid_line = true;
        self.map.push((self.text.len() as u32, span));
        self.text.push_str(s);
    }

    /// Writes several tokens (separated by spaces in `s`) for one span.
    pub fn ts(&mut self, s: &str, span: Span) {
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
        self.map.get(i).map(|e| e.1)
    }

    /// The user's span for a byte range of `text` (as naga reports it).
    pub fn original(&self, start: u32, end: u32) -> Option<Span> {
        let s = self.at(start)?;
        let e = self.at(end.saturating_sub(1).max(start)).unwrap_or(s);
        if e.start >= s.start && e.end <= s.end + 4096 && e.end >= s.end {
            Some(Span::new(s.start, e.end))
        } else {
            Some(s)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
