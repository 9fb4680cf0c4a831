//! `glsl-run lab check`: before a deadline, whether a lab can tell the usual mistakes from a
//! right answer. The reference is drawn on every scene (a blank or one-colour picture is a
//! warning), then mistakes students make are written into the reference's source one site at a
//! time — `abs` for `max(…, 0)`, a dropped `normalize`, a flipped light direction, Phong for
//! Blinn-Phong, dropped attenuation, swapped `pow` arguments, a missing normal matrix — and
//! each such program is graded like a submission on every scene. A mistake no scene takes
//! credit from is a warning: the lab would give it full marks.
//!
//! Mutations work on the front end's tokens (comments and strings of whitespace are never
//! touched) with parentheses matched, so each is a small, exact edit of the text.

use crate::lab::Lab;
use crate::result::picture_credit;
use glsl_run_front::{SourceFile, Stage, TokenKind, tokens, translate};
use glsl_run_gpu::Gpu;
use glsl_run_image::{Image, compare};

/// One kind of mistake.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Mutation {
    AbsForMax,
    NoNormalize,
    FlippedLight,
    PhongForBlinnPhong,
    NoAttenuation,
    SwappedPow,
    NoNormalMatrix,
}

impl Mutation {
    pub const ALL: [Mutation; 7] = [
        Mutation::AbsForMax,
        Mutation::NoNormalize,
        Mutation::FlippedLight,
        Mutation::PhongForBlinnPhong,
        Mutation::NoAttenuation,
        Mutation::SwappedPow,
        Mutation::NoNormalMatrix,
    ];

    pub fn describe(self) -> &'static str {
        match self {
            Mutation::AbsForMax => "`abs(x)` for `max(x, 0.0)`",
            Mutation::NoNormalize => "a `normalize` left out",
            Mutation::FlippedLight => "the light direction negated",
            Mutation::PhongForBlinnPhong => "Phong (reflect·view) for Blinn-Phong (normal·half vector)",
            Mutation::NoAttenuation => "attenuation dropped (1.0)",
            Mutation::SwappedPow => "`pow(b, a)` for `pow(a, b)`",
            Mutation::NoNormalMatrix => "the normal matrix left out",
        }
    }
}

/// One mutant: a mistake at one site, and the credit it would get on each scene.
#[derive(Clone, Debug, serde::Serialize)]
pub struct MutationRow {
    pub mutation: Mutation,
    pub description: &'static str,
    /// `file:line:column` of the edit.
    pub site: String,
    /// Credit per scene (in the lab's scene order); `None` when it did not translate or draw.
    pub credits: Vec<Option<f64>>,
    /// The scenes that take credit from it.
    pub caught_by: Vec<String>,
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct CheckReport {
    pub scenes: Vec<String>,
    pub rows: Vec<MutationRow>,
    /// Mutation kinds that found no site in the reference.
    pub not_applicable: Vec<Mutation>,
    pub warnings: Vec<String>,
}

/// Most sites tried per mutation kind and file.
const MAX_SITES: usize = 6;

/// Checks a lab: its references, then every mutation of the reference program.
pub fn check(gpu: &Gpu, lab: &Lab) -> Result<CheckReport, crate::LabError> {
    let references = crate::grade::render_references(gpu, lab)?;
    let mut warnings = Vec::new();
    for (scene, img) in lab.scenes.iter().zip(&references) {
        if let Some(w) = picture_warning(img) {
            warnings.push(format!("scene `{}`: the reference picture {w}", scene.name));
        }
    }
    let mut files = Vec::new();
    let mut stages = Vec::new();
    for (st, p) in lab.reference_files() {
        let text = crate::lab::read_limited(&p, glsl_run_front::MAX_SOURCE_BYTES as u64)?;
        let name = p.file_name().map_or_else(|| p.display().to_string(), |n| n.to_string_lossy().into_owned());
        stages.push((st, files.len()));
        files.push(SourceFile::new(name, text));
    }
    let mut rows = Vec::new();
    let mut not_applicable = Vec::new();
    for m in Mutation::ALL {
        let mut found = false;
        for (fi, f) in files.iter().enumerate() {
            for (offset, text) in mutants(m, &f.text).into_iter().take(MAX_SITES) {
                found = true;
                let (line, col) = f.line_col(offset as u32);
                let mut mutated = files.clone();
                mutated[fi] = SourceFile::new(f.name.clone(), text);
                let credits = grade_mutant(gpu, lab, &references, &mutated, &stages);
                let caught_by = lab.scenes.iter().zip(&credits).filter(|(_, c)| c.is_some_and(|c| c < 1.0)).map(|(s, _)| s.name.clone()).collect::<Vec<_>>();
                let site = format!("{}:{line}:{col}", f.name);
                if caught_by.is_empty() && credits.iter().any(Option::is_some) {
                    warnings.push(format!("no scene takes credit from {} at {site}: it would get full marks", m.describe()));
                }
                rows.push(MutationRow { mutation: m, description: m.describe(), site, credits, caught_by });
            }
        }
        if !found {
            not_applicable.push(m);
        }
    }
    Ok(CheckReport { scenes: lab.scenes.iter().map(|s| s.name.clone()).collect(), rows, not_applicable, warnings })
}

/// A picture that cannot tell programs apart: one colour, or almost only the background.
fn picture_warning(img: &Image) -> Option<String> {
    let first = img.data.get(..4)?;
    let total = img.data.len() / 4;
    let same = img.data.chunks_exact(4).filter(|p| *p == first).count();
    if same == total {
        return Some(format!("is one colour ({first:?}): it cannot tell programs apart"));
    }
    if same * 100 > total * 98 {
        return Some(format!("is {:.1} % one colour: the object covers almost nothing", 100.0 * same as f64 / total as f64));
    }
    None
}

fn grade_mutant(gpu: &Gpu, lab: &Lab, references: &[Image], files: &[SourceFile], stages: &[(Stage, usize)]) -> Vec<Option<f64>> {
    let Ok(t) = translate(files, stages) else { return vec![None; lab.scenes.len()] };
    let checked = glsl_run_front::translate_with(files, stages, glsl_run_front::Options { check_nonfinite: true, ..Default::default() }).ok();
    lab.scenes
        .iter()
        .zip(references)
        .map(|(scene, reference)| {
            let (img, _) = glsl_run_render::render(gpu, &t, &scene.scene, &mut Default::default()).ok()?;
            let bad = checked.as_ref().and_then(|c| glsl_run_render::check_nonfinite(gpu, c, &scene.scene, None).ok().flatten()).map_or(0, |n| n.nan + n.inf);
            let d = compare(reference, &img)?;
            Some(picture_credit(&lab.thresholds, d.mean, d.max_neighbourhood, bad))
        })
        .collect()
}

/// A token with its text.
struct Tok<'a> {
    kind: TokenKind,
    start: usize,
    end: usize,
    text: &'a str,
}

fn lexed(text: &str) -> Vec<Tok<'_>> {
    tokens(text).into_iter().map(|t| Tok { kind: t.kind, start: t.span.start as usize, end: t.span.end as usize, text: &text[t.span.range()] }).collect()
}

/// Index of the `)` matching the `(` at `open`.
fn close_of(toks: &[Tok<'_>], open: usize) -> Option<usize> {
    let mut depth = 0usize;
    for (i, t) in toks.iter().enumerate().skip(open) {
        match t.text {
            "(" => depth += 1,
            ")" => {
                depth = depth.checked_sub(1)?;
                if depth == 0 {
                    return Some(i);
                }
            }
            _ => {}
        }
    }
    None
}

/// The top-level arguments of the call whose `(` is at `open`: token ranges.
fn arguments(toks: &[Tok<'_>], open: usize, close: usize) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut depth = 0usize;
    let mut start = open + 1;
    for (i, t) in toks.iter().enumerate().take(close).skip(open + 1) {
        match t.text {
            "(" | "[" => depth += 1,
            ")" | "]" => depth = depth.saturating_sub(1),
            "," if depth == 0 => {
                out.push((start, i));
                start = i + 1;
            }
            _ => {}
        }
    }
    if start < close {
        out.push((start, close));
    }
    out
}

/// The text of tokens `a..b`.
fn span_text<'a>(text: &'a str, toks: &[Tok<'_>], (a, b): (usize, usize)) -> &'a str {
    if a >= b {
        return "";
    }
    &text[toks[a].start..toks[b - 1].end]
}

/// Calls of `name`: (index of the name, of `(`, of `)`).
fn calls(toks: &[Tok<'_>], name: &str) -> Vec<(usize, usize, usize)> {
    (0..toks.len())
        .filter(|&i| toks[i].kind == TokenKind::Identifier && toks[i].text == name && toks.get(i + 1).is_some_and(|t| t.text == "("))
        .filter(|&i| i == 0 || toks[i - 1].text != ".")
        .filter_map(|i| Some((i, i + 1, close_of(toks, i + 1)?)))
        .collect()
}

fn is_zero(s: &str) -> bool {
    matches!(s.trim(), "0" | "0.0" | "0." | ".0" | "0.0f" | "0.0F" | "0.f")
}

fn replaced(text: &str, start: usize, end: usize, with: &str) -> String {
    format!("{}{with}{}", &text[..start], &text[end..])
}

/// Every program `m` makes of `text`, one per site: (byte offset of the site, new text).
fn mutants(m: Mutation, text: &str) -> Vec<(usize, String)> {
    let toks = lexed(text);
    let mut out = Vec::new();
    match m {
        Mutation::AbsForMax => {
            for (n, open, close) in calls(&toks, "max") {
                let args = arguments(&toks, open, close);
                if args.len() != 2 {
                    continue;
                }
                let (a, b) = (span_text(text, &toks, args[0]), span_text(text, &toks, args[1]));
                let kept = if is_zero(b) {
                    a
                } else if is_zero(a) {
                    b
                } else {
                    continue;
                };
                out.push((toks[n].start, replaced(text, toks[n].start, toks[close].end, &format!("abs({kept})"))));
            }
        }
        Mutation::NoNormalize => {
            for (n, open, close) in calls(&toks, "normalize") {
                let inner = span_text(text, &toks, (open + 1, close));
                out.push((toks[n].start, replaced(text, toks[n].start, toks[close].end, &format!("({inner})"))));
            }
        }
        Mutation::FlippedLight => {
            for (n, open, close) in calls(&toks, "dot") {
                let args = arguments(&toks, open, close);
                let light = args.iter().find(|&&(a, b)| {
                    toks[a..b]
                        .iter()
                        .any(|t| t.kind == TokenKind::Identifier && (t.text.to_ascii_lowercase().contains("light") || t.text == "L" || t.text == "l"))
                });
                if let Some(&(a, b)) = light {
                    let arg = span_text(text, &toks, (a, b));
                    out.push((toks[n].start, replaced(text, toks[a].start, toks[b - 1].end, &format!("-({arg})"))));
                }
            }
        }
        Mutation::PhongForBlinnPhong => {
            // `H = normalize(A + B);` ... `dot(N, H)` → `dot(reflect(-(A), N), B)`.
            for (n, open, close) in calls(&toks, "normalize") {
                let Some(h) = n.checked_sub(2).filter(|&h| toks[h + 1].text == "=" && toks[h].kind == TokenKind::Identifier) else { continue };
                let mut depth = 0usize;
                let plus = (open + 1..close).find(|&i| {
                    match toks[i].text {
                        "(" | "[" => depth += 1,
                        ")" | "]" => depth = depth.saturating_sub(1),
                        _ => {}
                    }
                    depth == 0 && toks[i].text == "+"
                });
                let Some(plus) = plus else { continue };
                let (a, b) = (span_text(text, &toks, (open + 1, plus)), span_text(text, &toks, (plus + 1, close)));
                let half = toks[h].text;
                for (d, dopen, dclose) in calls(&toks, "dot").into_iter().filter(|c| c.0 > close) {
                    let args = arguments(&toks, dopen, dclose);
                    if args.len() != 2 {
                        continue;
                    }
                    let is_half = |&(x, y): &(usize, usize)| y == x + 1 && toks[x].text == half;
                    let normal = if is_half(&args[1]) {
                        args[0]
                    } else if is_half(&args[0]) {
                        args[1]
                    } else {
                        continue;
                    };
                    let nrm = span_text(text, &toks, normal);
                    out.push((toks[d].start, replaced(text, toks[d].start, toks[dclose].end, &format!("dot(reflect(-({a}), {nrm}), {b})"))));
                }
            }
        }
        Mutation::NoAttenuation => {
            for i in 0..toks.len().saturating_sub(1) {
                if toks[i].kind == TokenKind::Identifier && toks[i].text.to_ascii_lowercase().contains("atten") && toks[i + 1].text == "=" {
                    let Some(end) = (i + 2..toks.len()).find(|&k| toks[k].text == ";") else { continue };
                    if end == i + 2 {
                        continue;
                    }
                    out.push((toks[i].start, replaced(text, toks[i + 2].start, toks[end - 1].end, "1.0")));
                }
            }
        }
        Mutation::SwappedPow => {
            for (n, open, close) in calls(&toks, "pow") {
                let args = arguments(&toks, open, close);
                if args.len() != 2 {
                    continue;
                }
                let (a, b) = (span_text(text, &toks, args[0]), span_text(text, &toks, args[1]));
                out.push((toks[n].start, replaced(text, toks[n].start, toks[close].end, &format!("pow({b}, {a})"))));
            }
        }
        Mutation::NoNormalMatrix => {
            for i in 0..toks.len().saturating_sub(1) {
                if toks[i].kind == TokenKind::Identifier && toks[i].text.eq_ignore_ascii_case("normalmatrix") && toks[i + 1].text == "*" {
                    let end = toks.get(i + 2).map_or(toks[i + 1].end, |t| t.start);
                    out.push((toks[i].start, replaced(text, toks[i].start, end, "")));
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mutations_edit_one_site_each() {
        let src = "float d = max(dot(n, lightDir), 0.0); // max(x, 0.0) in a comment\nvec3 h = normalize(lightDir + v);\nfloat s = pow(max(dot(n, h), 0.0), shininess);\nfloat attenuation = 1.0 / (k + d);\nvec3 n = normalize(NormalMatrix * VertexNormal);\n";
        let abs: Vec<String> = mutants(Mutation::AbsForMax, src).into_iter().map(|m| m.1).collect();
        assert_eq!(abs.len(), 2, "{abs:?}");
        assert!(abs[0].contains("float d = abs(dot(n, lightDir)); // max(x, 0.0) in a comment"));
        let phong = mutants(Mutation::PhongForBlinnPhong, src);
        assert_eq!(phong.len(), 1);
        assert!(phong[0].1.contains("pow(max(dot(reflect(-(lightDir), n), v), 0.0), shininess)"), "{}", phong[0].1);
        let light = mutants(Mutation::FlippedLight, src);
        assert!(light[0].1.contains("max(dot(n, -(lightDir)), 0.0)"));
        let pow = mutants(Mutation::SwappedPow, src);
        assert!(pow[0].1.contains("pow(shininess, max(dot(n, h), 0.0))"));
        let att = mutants(Mutation::NoAttenuation, src);
        assert!(att[0].1.contains("float attenuation = 1.0;"));
        let nm = mutants(Mutation::NoNormalMatrix, src);
        assert!(nm[0].1.contains("normalize(VertexNormal)"));
        assert_eq!(mutants(Mutation::NoNormalize, src).len(), 2);
    }
}
