//! Numbers read the way piglit's shader_runner reads them, so a file real OpenGL runs is read the
//! same here.
//!
//! shader_runner never splits a line into words to check them: it hands the text after a command
//! to C's `strtod`/`strtol` (through its `parse_floats`, `parse_ints`, `parse_uints`) or to
//! `sscanf` with a pattern such as `( %f , %f )`. Each reads what it needs and ignores what
//! follows, so `1.0;` is 1.0, `1.5, 0.0` read as floats stops at the comma, and a fifth number
//! after an RGBA colour is never looked at. This module is those C functions, on `&str`, without
//! their undefined corners: nothing here panics, and a value that cannot be read is reported as
//! not read (the caller decides what a missing value means).

/// C's `isspace` in the "C" locale.
fn is_c_space(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b'\n' | 0x0b | 0x0c | b'\r')
}

/// Where the first byte after C's leading whitespace is.
fn skip_c_space(s: &[u8], mut at: usize) -> usize {
    while s.get(at).is_some_and(|b| is_c_space(*b)) {
        at += 1;
    }
    at
}

fn digit_value(b: u8, radix: u32) -> Option<u32> {
    char::from(b).to_digit(radix)
}

/// C's `strtod`: the value and how many bytes it read (leading whitespace included), or `None`
/// when nothing at the start is a number. Decimal (`-1.5e3`, `.5`, `1.`), `inf`/`infinity`/`nan`
/// in any case, and hexadecimal floating point (`0x1.8p1`) are read; a value out of range is an
/// infinity or zero, as `strtod` gives with `ERANGE`.
pub fn strtod(s: &str) -> Option<(f64, usize)> {
    let b = s.as_bytes();
    let start = skip_c_space(b, 0);
    let mut at = start;
    let negative = match b.get(at) {
        Some(b'-') => {
            at += 1;
            true
        }
        Some(b'+') => {
            at += 1;
            false
        }
        _ => false,
    };
    let sign = if negative { -1.0 } else { 1.0 };
    let rest = &b[at..];
    let starts_with_word = |w: &str| rest.len() >= w.len() && rest[..w.len()].eq_ignore_ascii_case(w.as_bytes());
    if starts_with_word("infinity") {
        return Some((sign * f64::INFINITY, at + 8));
    }
    if starts_with_word("inf") {
        return Some((sign * f64::INFINITY, at + 3));
    }
    if starts_with_word("nan") {
        let mut end = at + 3;
        // `nan(chars)`: the parenthesised part belongs to the number when it is closed.
        if b.get(end) == Some(&b'(') {
            let mut k = end + 1;
            while b.get(k).is_some_and(|c| c.is_ascii_alphanumeric() || *c == b'_') {
                k += 1;
            }
            if b.get(k) == Some(&b')') {
                end = k + 1;
            }
        }
        return Some((f64::NAN, end));
    }
    if rest.len() >= 2 && rest[0] == b'0' && (rest[1] == b'x' || rest[1] == b'X') {
        if let Some((v, used)) = hex_float(&rest[2..]) {
            return Some((sign * v, at + 2 + used));
        }
        // `0x` with no hexadecimal digit after it: the number is the `0`.
        return Some((sign * 0.0, at + 1));
    }
    let mut end = at;
    let mut digits = 0;
    while b.get(end).is_some_and(u8::is_ascii_digit) {
        end += 1;
        digits += 1;
    }
    if b.get(end) == Some(&b'.') {
        end += 1;
        while b.get(end).is_some_and(u8::is_ascii_digit) {
            end += 1;
            digits += 1;
        }
    }
    if digits == 0 {
        return None;
    }
    // An exponent counts only with at least one digit: `1e` is 1 followed by `e`.
    if matches!(b.get(end), Some(b'e' | b'E')) {
        let mut k = end + 1;
        if matches!(b.get(k), Some(b'+' | b'-')) {
            k += 1;
        }
        if b.get(k).is_some_and(u8::is_ascii_digit) {
            while b.get(k).is_some_and(u8::is_ascii_digit) {
                k += 1;
            }
            end = k;
        }
    }
    // Rust reads every form accepted above ("1.", ".5", "1e-3"), correctly rounded as strtod.
    let text = std::str::from_utf8(&b[at..end]).ok()?;
    let v: f64 = text.parse().ok()?;
    Some((sign * v, end))
}

/// The digits of a hexadecimal float after `0x`: mantissa with an optional `.`, then an
/// optional binary exponent `p±N`; `None` when there is no hexadecimal digit.
fn hex_float(b: &[u8]) -> Option<(f64, usize)> {
    let mut at = 0;
    let mut mantissa = 0.0f64;
    let mut digits = 0;
    while let Some(d) = b.get(at).and_then(|c| digit_value(*c, 16)) {
        mantissa = mantissa * 16.0 + f64::from(d);
        at += 1;
        digits += 1;
    }
    let mut scale = 0i32;
    if b.get(at) == Some(&b'.') {
        let mut k = at + 1;
        while let Some(d) = b.get(k).and_then(|c| digit_value(*c, 16)) {
            mantissa = mantissa * 16.0 + f64::from(d);
            scale = scale.saturating_sub(4);
            k += 1;
            digits += 1;
        }
        if digits > 0 {
            at = k;
        }
    }
    if digits == 0 {
        return None;
    }
    if matches!(b.get(at), Some(b'p' | b'P')) {
        let mut k = at + 1;
        let negative = match b.get(k) {
            Some(b'-') => {
                k += 1;
                true
            }
            Some(b'+') => {
                k += 1;
                false
            }
            _ => false,
        };
        if b.get(k).is_some_and(u8::is_ascii_digit) {
            let mut e = 0i32;
            while let Some(d) = b.get(k).and_then(|c| digit_value(*c, 10)) {
                e = e.saturating_mul(10).saturating_add(d as i32);
                k += 1;
            }
            scale = scale.saturating_add(if negative { -e } else { e });
            at = k;
        }
    }
    Some((mantissa * 2f64.powi(scale), at))
}

/// The magnitude C's `strtol` family reads: the value (saturated at `u64::MAX`, with whether it
/// overflowed), whether a `-` came first, and the bytes read; `base` 0 picks 16 for `0x`, 8 for a
/// leading `0`, else 10, as C does.
fn c_integer(s: &str, base: u32) -> Option<(u64, bool, bool, usize)> {
    let b = s.as_bytes();
    let mut at = skip_c_space(b, 0);
    let negative = match b.get(at) {
        Some(b'-') => {
            at += 1;
            true
        }
        Some(b'+') => {
            at += 1;
            false
        }
        _ => false,
    };
    let hex_prefix = b.get(at) == Some(&b'0') && matches!(b.get(at + 1), Some(b'x' | b'X')) && b.get(at + 2).and_then(|c| digit_value(*c, 16)).is_some();
    let radix = match base {
        0 if hex_prefix => 16,
        0 if b.get(at) == Some(&b'0') => 8,
        0 => 10,
        r => r,
    };
    if radix == 16 && hex_prefix {
        at += 2;
    }
    let mut value = 0u64;
    let mut overflow = false;
    let mut digits = 0;
    while let Some(d) = b.get(at).and_then(|c| digit_value(*c, radix)) {
        match value.checked_mul(u64::from(radix)).and_then(|v| v.checked_add(u64::from(d))) {
            Some(v) => value = v,
            None => overflow = true,
        }
        at += 1;
        digits += 1;
    }
    if digits == 0 {
        return None;
    }
    Some((if overflow { u64::MAX } else { value }, overflow, negative, at))
}

/// C's `strtoll`: saturated at `i64::MIN`/`i64::MAX` out of range, as C does.
pub fn strtoll(s: &str, base: u32) -> Option<(i64, usize)> {
    let (magnitude, overflow, negative, used) = c_integer(s, base)?;
    let v = if negative {
        if overflow || magnitude > i64::MIN.unsigned_abs() { i64::MIN } else { 0i64.wrapping_sub_unsigned(magnitude) }
    } else if overflow || magnitude > i64::MAX as u64 {
        i64::MAX
    } else {
        magnitude as i64
    };
    Some((v, used))
}

/// C's `strtoull`: `u64::MAX` out of range; a `-` negates in unsigned arithmetic (`-1` is
/// `u64::MAX`), as C does.
pub fn strtoull(s: &str, base: u32) -> Option<(u64, usize)> {
    let (magnitude, overflow, negative, used) = c_integer(s, base)?;
    let v = if overflow {
        u64::MAX
    } else if negative {
        0u64.wrapping_sub(magnitude)
    } else {
        magnitude
    };
    Some((v, used))
}

/// A number as piglit's `strtof_hex` and `strtod_hex` read it: after spaces and tabs, `0x…` is
/// a bit pattern (read with `strtoul` in base 16), anything else a decimal for `strtod`.
enum HexOrDecimal {
    Bits(u64),
    Value(f64),
}

fn hex_or_decimal(s: &str) -> Option<(HexOrDecimal, usize)> {
    let b = s.as_bytes();
    let mut at = 0;
    while matches!(b.get(at), Some(b' ' | b'\t')) {
        at += 1;
    }
    let rest = &s[at..];
    if rest.starts_with("0x") {
        let (bits, used) = strtoull(rest, 16)?;
        return Some((HexOrDecimal::Bits(bits), at + used));
    }
    let (v, used) = strtod(rest)?;
    Some((HexOrDecimal::Value(v), at + used))
}

/// piglit's `strtof_hex`: `0x3f800000` is 1.0 (C stores the unsigned long into a uint32_t: the
/// low 32 bits), anything else `strtod` narrowed to a float.
pub fn strtof_hex(s: &str) -> Option<(f32, usize)> {
    hex_or_decimal(s).map(|(n, used)| match n {
        HexOrDecimal::Bits(bits) => (f32::from_bits(bits as u32), used),
        HexOrDecimal::Value(v) => (v as f32, used),
    })
}

/// piglit's `strtod_hex`: a double, or `0x…` read as the 64 bits of one.
pub fn strtod_hex(s: &str) -> Option<(f64, usize)> {
    hex_or_decimal(s).map(|(n, used)| match n {
        HexOrDecimal::Bits(bits) => (f64::from_bits(bits), used),
        HexOrDecimal::Value(v) => (v, used),
    })
}

/// Up to `n` values read one after another by `read` (a value and the bytes it used), stopping
/// at the first text that is not one; the values and the text after them.
fn read_up_to<T>(s: &str, n: usize, read: impl Fn(&str) -> Option<(T, usize)>) -> (Vec<T>, &str) {
    let mut out = Vec::with_capacity(n);
    let mut rest = s;
    while out.len() < n {
        let Some((v, used)) = read(rest) else { break };
        out.push(v);
        rest = rest.get(used..).unwrap_or_default();
    }
    (out, rest)
}

/// piglit's `parse_floats`: up to `n` floats, stopping at the first text that is not one; the
/// values read and the text after them.
pub fn parse_floats(s: &str, n: usize) -> (Vec<f32>, &str) {
    read_up_to(s, n, strtof_hex)
}

/// piglit's `parse_doubles`: up to `n` doubles (`strtod_hex`), as [`parse_floats`].
pub fn parse_doubles(s: &str, n: usize) -> (Vec<f64>, &str) {
    read_up_to(s, n, strtod_hex)
}

/// piglit's `parse_ints`: up to `n` integers read by `strtoll` in base 0 (`0x1f`, `017` octal,
/// `-3`), each stored into a C `int` (its low 32 bits, as every C compiler piglit runs on does).
pub fn parse_ints(s: &str, n: usize) -> (Vec<i32>, &str) {
    read_up_to(s, n, |rest| strtoll(rest, 0).map(|(v, used)| (v as i32, used)))
}

/// piglit's `parse_uints`: up to `n` integers read by `strtoul` in base 0, each stored into a C
/// `unsigned` (its low 32 bits: `-1` is 4294967295).
pub fn parse_uints(s: &str, n: usize) -> (Vec<u32>, &str) {
    read_up_to(s, n, |rest| strtoull(rest, 0).map(|(v, used)| (v as u32, used)))
}

/// One conversion `sscanf` made.
#[derive(Clone, Debug, PartialEq)]
pub enum Scanned<'a> {
    /// `%f`
    Float(f32),
    /// `%d` (into a C `int`)
    Int(i32),
    /// `%u` (into a C `unsigned`)
    Uint(u32),
    /// `%s`: a word up to the next whitespace.
    Word(&'a str),
}

impl Scanned<'_> {
    /// The value as a float (`%f`, or an integer widened).
    pub fn float(&self) -> Option<f32> {
        match self {
            Scanned::Float(f) => Some(*f),
            Scanned::Int(i) => Some(*i as f32),
            Scanned::Uint(u) => Some(*u as f32),
            Scanned::Word(_) => None,
        }
    }
    /// The value as an integer (`%d`/`%u`; a float is not one).
    pub fn int(&self) -> Option<i64> {
        match self {
            Scanned::Int(i) => Some(i64::from(*i)),
            Scanned::Uint(u) => Some(i64::from(*u)),
            _ => None,
        }
    }
    pub fn word(&self) -> Option<&str> {
        match self {
            Scanned::Word(w) => Some(w),
            _ => None,
        }
    }
}

/// C's `sscanf` for the patterns shader_runner uses: whitespace in `pattern` skips any amount
/// of whitespace (none included), `%f` `%d` `%u` `%s` (with an optional width for `%s`) skip
/// leading whitespace and convert, every other character must come next in the text. Gives the
/// conversions made before the first mismatch: shader_runner compares their number with the
/// number it needs, and what follows a complete match is ignored.
pub fn scan<'a>(text: &'a str, pattern: &str) -> Vec<Scanned<'a>> {
    let t = text.as_bytes();
    let p = pattern.as_bytes();
    let mut out = Vec::new();
    let (mut ti, mut pi) = (0usize, 0usize);
    while let Some(&pc) = p.get(pi) {
        if is_c_space(pc) {
            ti = skip_c_space(t, ti);
            pi += 1;
            continue;
        }
        if pc != b'%' {
            if t.get(ti) != Some(&pc) {
                break;
            }
            ti += 1;
            pi += 1;
            continue;
        }
        pi += 1;
        let mut width = 0usize;
        while let Some(d) = p.get(pi).and_then(|c| digit_value(*c, 10)) {
            width = width.saturating_mul(10).saturating_add(d as usize);
            pi += 1;
        }
        let Some(&conv) = p.get(pi) else { break };
        pi += 1;
        let rest = text.get(ti..).unwrap_or_default();
        let converted = match conv {
            b'f' => strtod(rest).map(|(v, used)| (Scanned::Float(v as f32), used)),
            b'd' => strtoll(rest, 10).map(|(v, used)| (Scanned::Int(v as i32), used)),
            b'u' => strtoull(rest, 10).map(|(v, used)| (Scanned::Uint(v as u32), used)),
            b's' => {
                let start = skip_c_space(t, ti);
                let mut end = start;
                while t.get(end).is_some_and(|b| !is_c_space(*b)) && (width == 0 || end - start < width) {
                    end += 1;
                }
                // A word ends at an ASCII byte, so both ends are character boundaries.
                (end > start).then(|| text.get(start..end).map(|w| (Scanned::Word(w), end - ti))).flatten()
            }
            _ => None,
        };
        let Some((value, used)) = converted else { break };
        out.push(value);
        ti += used;
    }
    out
}

#[cfg(test)]
// Tests stop at the first surprise: `unwrap` is how they say so.
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn hex_forms_read_bits_of_their_width() {
        assert_eq!(strtof_hex(" 0x3f800000"), Some((1.0, 11)));
        assert_eq!(strtof_hex("0x13f800000"), Some((1.0, 11)));
        assert_eq!(strtod_hex("0x3ff0000000000000"), Some((1.0, 18)));
        assert_eq!(strtod_hex("\t0.1 2"), Some((0.1, 4)));
        assert_eq!(strtof_hex("0.1"), Some((0.1f32, 3)));
        assert_eq!(parse_doubles("0x7ff0000000000000 -2", 2).0, vec![f64::INFINITY, -2.0]);
    }

    #[test]
    fn strtod_reads_what_it_needs() {
        assert_eq!(strtod("1.0;"), Some((1.0, 3)));
        assert_eq!(strtod("  1.5, 0.0"), Some((1.5, 5)));
        assert_eq!(strtod("-.5x"), Some((-0.5, 3)));
        assert_eq!(strtod("1."), Some((1.0, 2)));
        assert_eq!(strtod("1e3"), Some((1000.0, 3)));
        assert_eq!(strtod("1e"), Some((1.0, 1)));
        assert_eq!(strtod("1e+"), Some((1.0, 1)));
        assert_eq!(strtod("2E-1)"), Some((0.2, 4)));
        assert_eq!(strtod("-inf"), Some((f64::NEG_INFINITY, 4)));
        assert_eq!(strtod("Infinity "), Some((f64::INFINITY, 8)));
        assert!(strtod("nan").is_some_and(|(v, n)| v.is_nan() && n == 3));
        assert!(strtod("nan(0x1)").is_some_and(|(v, n)| v.is_nan() && n == 8));
        assert_eq!(strtod("1e999"), Some((f64::INFINITY, 5)));
        assert_eq!(strtod("0x1.8p1"), Some((3.0, 7)));
        assert_eq!(strtod("0x"), Some((0.0, 1)));
        assert_eq!(strtod(", 1"), None);
        assert_eq!(strtod("."), None);
        assert_eq!(strtod("-"), None);
        assert_eq!(strtod(""), None);
        assert_eq!(strtod("é"), None);
    }

    #[test]
    fn integers_as_c_reads_them() {
        assert_eq!(strtoll("42;", 0), Some((42, 2)));
        assert_eq!(strtoll(" -0x10", 0), Some((-16, 6)));
        assert_eq!(strtoll("017", 0), Some((15, 3)));
        assert_eq!(strtoll("08", 0), Some((0, 1)));
        assert_eq!(strtoll("0x", 0), Some((0, 1)));
        assert_eq!(strtoll("99999999999999999999", 0), Some((i64::MAX, 20)));
        assert_eq!(strtoll("-99999999999999999999", 0), Some((i64::MIN, 21)));
        assert_eq!(strtoll("-9223372036854775808", 10), Some((i64::MIN, 20)));
        assert_eq!(strtoull("-1", 0), Some((u64::MAX, 2)));
        assert_eq!(strtoull("0x3f800000", 16), Some((0x3f80_0000, 10)));
        assert_eq!(strtoull("3f800000", 16), Some((0x3f80_0000, 8)));
        assert_eq!(strtoll("x", 0), None);
        assert_eq!(parse_ints("1 2 3", 2), (vec![1, 2], " 3"));
        assert_eq!(parse_ints("0xffffffff", 1).0, vec![-1]);
        assert_eq!(parse_uints("-1 7", 4).0, vec![u32::MAX, 7]);
    }

    #[test]
    fn floats_as_piglit_reads_them() {
        assert_eq!(parse_floats("0.5 -1.5 1.5, 0.0", 4), (vec![0.5, -1.5, 1.5], ", 0.0"));
        assert_eq!(parse_floats("1.0;", 1).0, vec![1.0]);
        assert_eq!(parse_floats("0.0 1.0 0.0 0.0", 3), (vec![0.0, 1.0, 0.0], " 0.0"));
        assert_eq!(parse_floats("0x3f800000 0x40000000", 2).0, vec![1.0, 2.0]);
        // Only a lower-case `0x` is a bit pattern; `0X` is strtod's hexadecimal float.
        assert_eq!(parse_floats("0X10", 1).0, vec![16.0]);
        assert_eq!(parse_floats("", 4).0, Vec::<f32>::new());
    }

    #[test]
    fn scanf_patterns() {
        let v = scan("(0.25, 0.5) (1, 0, 0, 1) extra", "( %f , %f ) ( %f , %f , %f , %f )");
        assert_eq!(v.iter().filter_map(Scanned::float).collect::<Vec<_>>(), [0.25, 0.5, 1.0, 0.0, 0.0, 1.0]);
        // An RGB pattern on an RGBA colour stops after the third channel: five conversions.
        assert_eq!(scan("( 0.5 , 0.5 ) ( 0 , 1 , 0 , 1 )", "( %f , %f ) ( %f , %f , %f )").len(), 5);
        assert_eq!(scan("(0.5 0.5)", "( %f , %f )").len(), 1);
        assert_eq!(scan("(1, 2, 3, 4)", "( %d , %d , %d , %d )").iter().filter_map(Scanned::int).collect::<Vec<_>>(), [1, 2, 3, 4]);
        assert_eq!(scan("(1.5, 2, 3, 4)", "( %d , %d , %d , %d )").len(), 1);
        let w = scan("GL_TRIANGLE_FAN 0 4 junk", "%31s %d %d");
        assert_eq!((w[0].word(), w[1].int(), w[2].int()), (Some("GL_TRIANGLE_FAN"), Some(0), Some(4)));
        assert_eq!(scan("", "%d").len(), 0);
        assert_eq!(scan("é(", "( %f").len(), 0);
    }
}
