//! glsl-run's front end: OpenGL GLSL (1.10 to 4.10, as course shaders are written) to naga
//! modules and WGSL, with OpenGL's meaning, a reflection by GL names, and diagnostics at the
//! user's own lines.
//!
//! [`translate`] runs the whole path for a program (one or two stages, `pipeline.rs`), the
//! modules in one direction: `lex` → `pp` → `parse` (globals and the AST of bodies) →
//! `analyze` (scan, check, fold, live) → `link` → `lower` → `print` and `rewrite` (with the
//! offset map in `emit`) → naga, then `ir` (std140 types on naga's module), validation, WGSL,
//! and `reflect` (the program by GL names). It is the only crate that depends on naga's GLSL
//! frontend. This file declares the modules and the public surface only.

mod analyze;
mod ast;
mod consteval;
mod conventions;
mod diag;
mod emit;
mod ir;
mod legacy;
mod lex;
mod limits;
mod link;
mod lower;
mod naga_diag;
mod nonfinite;
mod parse;
mod pipeline;
mod pp;
mod print;
mod reflect;
mod rewrite;
mod source;
mod types;

pub use consteval::{Num, Value};
pub use conventions::FRAGMENT_PRELUDE;
pub use diag::{Diagnostic, FileId, Label, Severity, render_json, render_text};
pub use lex::{Token, TokenKind, tokens};
pub use nonfinite::{MAX_SITES, SITE_HEADER_WORDS, Suspect};
pub use parse::Interp;
pub use pipeline::{Failed, MAX_ERRORS, Options, StageOutput, Timings, Translation, translate, translate_with};
pub use pp::{Profile, SUPPORTED_VERSIONS};
pub use reflect::{
    Attribute, Conventions, FragmentOutput, Locations, Reflection, SiteTrace, Texture, TracedSite, Uniform, UniformBuffer, UniformLocation, Varying,
};
/// The JSON value type of reflection defaults.
pub use serde_json::Value as JsonValue;
pub use source::{MAX_SOURCE_BYTES, SourceFile, Span, Stage};
pub use types::{Dim, GlType, SampleKind, SamplerType, Scalar};
