//! The global scope of a preprocessed shader, parsed just far enough to rewrite it: qualifiers,
//! types and names of every global declaration, struct and interface-block members, function
//! headers and the token ranges of function bodies.
//!
//! Statements inside function bodies are not parsed here; naga parses them. What this parser
//! cannot make sense of is reported at the token, and the stage is not handed to naga.

mod body;

use crate::ast::{Ast, StmtId};
use crate::consteval::{self, Env, Value};
use crate::diag::{Diagnostic, FileId};
use crate::lex::Kind;
use crate::pp::Tok;
use crate::source::Span;
use crate::types::{GlType, Lang, Member, Name, StructDef, Structs};
use rustc_hash::FxHashMap as HashMap;
use std::ops::Range;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Storage {
    Uniform,
    In,
    Out,
    Attribute,
    Varying,
    Const,
}

impl Storage {
    /// The qualifier as GLSL writes it.
    pub fn keyword(self) -> &'static str {
        match self {
            Storage::Uniform => "uniform",
            Storage::In => "in",
            Storage::Out => "out",
            Storage::Attribute => "attribute",
            Storage::Varying => "varying",
            Storage::Const => "const",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Interp {
    Smooth,
    Flat,
    #[serde(rename = "noperspective")]
    NoPerspective,
}

impl Interp {
    /// The qualifier as GLSL spells it.
    pub fn word(self) -> &'static str {
        match self {
            Interp::Smooth => "smooth",
            Interp::Flat => "flat",
            Interp::NoPerspective => "noperspective",
        }
    }
}

#[derive(Clone, Debug)]
pub(crate) struct LayoutQ {
    /// As GLSL compares layout qualifier names in desktop GLSL: lowercase.
    pub name: Name,
    pub value: Option<i64>,
    pub span: Span,
    /// The value is one integer literal (anything else is a constant expression, which a
    /// layout qualifier takes from GLSL 4.40 only).
    pub literal: bool,
}

#[derive(Clone, Debug, Default)]
pub(crate) struct Quals {
    pub storage: Option<(Storage, Span)>,
    pub interp: Option<(Interp, Span)>,
    pub centroid: bool,
    pub sample: bool,
    pub invariant: bool,
    pub layout: Vec<LayoutQ>,
    /// How many `layout(...)` groups were written (more than one needs GLSL 4.20).
    pub layout_groups: u8,
    pub span: Option<Span>,
    /// `subroutine` (a subroutine type, or with `uniform` a subroutine uniform), or
    /// `subroutine(T1, T2)` (a function of those subroutine types), GLSL 4.00 section 6.1.2.
    pub subroutine: Option<(Vec<Name>, Span)>,
}

impl Quals {
    pub fn storage(&self) -> Option<Storage> {
        self.storage.map(|s| s.0)
    }
    pub fn layout(&self, name: &str) -> Option<&LayoutQ> {
        self.layout.iter().find(|l| l.name == name)
    }
}

#[derive(Clone, Debug)]
pub(crate) struct Declarator {
    pub name: Name,
    pub span: Span,
    /// The declared type, array dimensions included.
    pub ty: GlType,
    /// Tokens of the array dimensions written after the name.
    pub arr: Range<usize>,
    /// Tokens of the initializer (after `=`).
    pub init: Option<Range<usize>>,
    /// The initializer's syntax (in `Parsed::ast`).
    pub init_expr: Option<crate::ast::ExprId>,
    /// Declared `[]` and sized by the largest constant index the stage uses or by a later
    /// redeclaration (`arr` then holds `[]`; the size is in `ty`).
    pub implicit_size: bool,
}

#[derive(Clone, Debug)]
pub(crate) struct MemberDecl {
    /// An interface block member's own interpolation qualifier (`flat float f;`).
    pub interp: Option<Interp>,
    /// `centroid` or `sample` on the member (either changes where it is interpolated).
    pub centroid: bool,
    /// `layout(row_major)` (true) or `layout(column_major)` on a uniform block's member.
    pub row_major: Option<bool>,
    pub name: Name,
    pub span: Span,
    pub ty: GlType,
    /// Type tokens, precision qualifiers left out.
    pub ty_range: Range<usize>,
    pub arr: Range<usize>,
}

#[derive(Clone, Debug)]
pub(crate) struct Param {
    pub ty: GlType,
    pub ty_range: Range<usize>,
    /// Parameter qualifier tokens (`in`, `out`, `inout`, `const`, precision).
    pub quals: Range<usize>,
    pub name: Option<(Name, Span)>,
    pub arr: Range<usize>,
}

#[derive(Clone, Debug)]
pub(crate) enum Item {
    /// Emitted as written (precision statements, plain globals, consts).
    Raw(Range<usize>),
    Struct {
        name: Name,
        span: Span,
        members: Vec<MemberDecl>,
    },
    /// Most declarations declare one name: that one is held inline.
    Var {
        quals: Quals,
        ty_range: Range<usize>,
        decls: smallvec::SmallVec<[Declarator; 1]>,
        range: Range<usize>,
    },
    Block {
        quals: Quals,
        name: Name,
        name_span: Span,
        members: Vec<MemberDecl>,
        instance: Option<Declarator>,
        span: Span,
    },
    /// `body`: the tokens of the body; `block`: its syntax (in `Parsed::ast`).
    Function {
        ret: Range<usize>,
        name: Name,
        name_span: Span,
        params: Vec<Param>,
        body: Option<Range<usize>>,
        block: Option<StmtId>,
        /// The return type.
        ret_ty: GlType,
    },
    /// `layout(...) in;`, `invariant gl_Position;` and other declarations with no effect here.
    Ignored,
}

/// How deep naga will have to recurse on this stage (see `lib.rs`).
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Complexity {
    pub max_statement: usize,
    pub max_nesting: usize,
}

/// A subroutine uniform (`subroutine uniform shadeModelType shadeModel;`).
#[derive(Clone, Debug)]
pub(crate) struct SubroutineUniform {
    pub name: Name,
    pub span: Span,
    /// Its subroutine type's name.
    pub ty: Name,
}

/// GLSL 4.00's subroutines in a stage (section 6.1.2).
#[derive(Clone, Debug, Default)]
pub(crate) struct Subroutines {
    /// Subroutine types: name, and the item of the function prototype that gives its signature.
    pub types: Vec<(Name, usize)>,
    /// Function items declared `subroutine(T, ...)`, with their types, in declaration order.
    pub functions: Vec<(usize, Vec<Name>)>,
    pub uniforms: Vec<SubroutineUniform>,
}

pub(crate) struct Parsed {
    pub items: Vec<Item>,
    pub subroutines: Subroutines,
    /// The `struct` keyword of each struct type declared without a name, and the name given.
    pub anonymous_structs: Vec<(u32, Name)>,
    /// The syntax of the function bodies.
    pub ast: Ast,
    pub complexity: Complexity,
    pub structs: Structs,
    /// GL's built-in struct types the stage names (`gl_DepthRangeParameters`, ...): in
    /// `structs`, and declared in naga's text by the rewrite.
    pub builtin_structs: Vec<Name>,
    /// The qualifiers of default declarations (`layout(std140) uniform;`).
    pub defaults: Vec<Quals>,
    /// The names redeclared `invariant` (`invariant v;`, `invariant gl_Position;`).
    pub invariant_names: Vec<Name>,
    pub consts: Env,
}

/// Deepest bracket nesting accepted; naga's recursive parser must never see more.
pub(crate) const MAX_NESTING: usize = 200;
/// Most tokens accepted per stage; real shaders have a few thousand.
pub(crate) const MAX_TOKENS: usize = 200_000;
/// Longest statement accepted (tokens between `;`, `{` and `}`).
pub(crate) const MAX_STATEMENT_TOKENS: usize = 16384;
/// Longest `else if` chain accepted in one block.
pub(crate) const MAX_ELSE_IF: usize = 1000;

const STORAGE: [(&str, Storage); 6] = [
    ("uniform", Storage::Uniform),
    ("in", Storage::In),
    ("out", Storage::Out),
    ("attribute", Storage::Attribute),
    ("varying", Storage::Varying),
    ("const", Storage::Const),
];

fn is_precision(s: &str) -> bool {
    matches!(s, "highp" | "mediump" | "lowp")
}

pub(crate) fn parse(toks: &[Tok<'_>], file: FileId, lang: Lang, compat: bool, diags: &mut Vec<Diagnostic>) -> Parsed {
    let version = lang.version;
    let mut p = Parser {
        toks,
        pos: 0,
        file,
        diags,
        structs: Structs::default(),
        struct_spans: HashMap::default(),
        consts: Env::default(),
        complexity: Complexity::default(),
        top_braces: smallvec::SmallVec::new(),
        version,
        lang,
        ast: Ast::with_capacity(toks.len()),
        implicit: HashMap::default(),
        subroutines: Subroutines::default(),
        anonymous_structs: 0,
        anonymous: Vec::new(),
        builtin_structs: Vec::new(),
        defaults: Vec::new(),
        invariant_names: Vec::new(),
        type_name_texts: Vec::new(),
    };
    // GL's built-in struct types (`gl_DepthRangeParameters` in every profile, the fixed-function
    // state's in the compatibility profile) name types wherever the program writes them.
    for t in toks {
        let text = t.text;
        if text.len() > 16
            && text.starts_with("gl_")
            && (text.ends_with("Parameters") || text.ends_with("Products"))
            && (compat || text == "gl_DepthRangeParameters")
            && !p.builtin_structs.iter().any(|n| n == text)
            && let Some(def) = crate::legacy::state_struct(text)
        {
            p.structs.insert(Name::from(text), def);
            p.builtin_structs.push(Name::from(text));
            p.type_name_texts.push(text);
        }
    }
    let mut items = Vec::with_capacity(toks.len() / 24 + 4);
    if toks.len() > MAX_TOKENS {
        let span = toks[MAX_TOKENS].span;
        let d = Diagnostic::error(format!("the shader is too large: more than {MAX_TOKENS} tokens after preprocessing")).at(
            file,
            span,
            "the limit is reached here",
        );
        p.diags.push(d);
        return p.finish(items);
    }
    if !p.check_nesting() {
        return p.finish(items);
    }
    while p.pos < toks.len() {
        let start = p.pos;
        let before = items.len();
        match p.item(&mut items) {
            Ok(()) => {}
            Err((span, msg, label)) => {
                items.truncate(before);
                let d = Diagnostic::error(msg).at(file, span, label);
                p.diags.push(d);
                // Resynchronise after the item's `;` or `}` at depth 0, counting brackets from
                // its start (an error inside a parameter list would otherwise end the skip at
                // the first `;` of the body).
                p.pos = start;
                p.skip_to_item_end();
            }
        }
        if p.pos == start {
            p.pos += 1;
        }
    }
    p.finish(items)
}

type PResult<T> = Result<T, (Span, String, String)>;

struct Parser<'t, 'a, 'd> {
    toks: &'t [Tok<'a>],
    pos: usize,
    file: FileId,
    diags: &'d mut Vec<Diagnostic>,
    structs: Structs,
    struct_spans: HashMap<Name, Span>,
    consts: Env,
    complexity: Complexity,
    /// `{` at brace depth 0 with their matching `}` (`usize::MAX`: unclosed), in order, from
    /// the nesting pass: function bodies are skipped without scanning them again.
    top_braces: smallvec::SmallVec<[(usize, usize); 8]>,
    /// The stage's GLSL version (type keywords depend on it).
    version: u32,
    /// The version with the extensions that add types (doubles).
    lang: Lang,
    ast: Ast,
    /// Globals declared `[]` and sized from their uses: size, declaration.
    implicit: HashMap<Name, (u32, Span)>,
    subroutines: Subroutines,
    /// Struct types declared without a name so far.
    anonymous_structs: u32,
    anonymous: Vec<(u32, Name)>,
    builtin_structs: Vec<Name>,
    defaults: Vec<Quals>,
    invariant_names: Vec<Name>,
    /// The struct types declared so far as the program writes their names: the built-in ones
    /// it names, then its own in order (the type names a body or initializer starts with).
    type_name_texts: Vec<&'a str>,
}

impl<'a> Parser<'_, 'a, '_> {
    /// The parsed stage: `items` and what the parser gathered.
    fn finish(self, items: Vec<Item>) -> Parsed {
        Parsed {
            items,
            subroutines: self.subroutines,
            anonymous_structs: self.anonymous,
            ast: self.ast,
            complexity: self.complexity,
            structs: self.structs,
            consts: self.consts,
            builtin_structs: self.builtin_structs,
            defaults: self.defaults,
            invariant_names: self.invariant_names,
        }
    }

    /// Bounds everything naga's recursive parser recurses on: bracket nesting, control
    /// statements nested without braces (`if (a) if (b) ...`) and `else if` chains.
    fn check_nesting(&mut self) -> bool {
        let mut depth = 0usize;
        let mut controls = 0usize;
        // `else if` pairs seen in the innermost brace block, and those of the blocks around it.
        let mut else_ifs = 0usize;
        let mut outer_else_ifs: smallvec::SmallVec<[usize; 16]> = smallvec::SmallVec::new();
        let mut statement_start = 0usize;
        let mut braces = 0usize;
        // Kept in locals in the loop (written to `self.complexity` at the end).
        let (mut max_statement, mut max_nesting) = (self.complexity.max_statement, self.complexity.max_nesting);
        for (i, t) in self.toks.iter().enumerate() {
            if i - statement_start > MAX_STATEMENT_TOKENS {
                let d = Diagnostic::error("statement too long")
                    .at(self.file, self.toks[statement_start].span, format!("this statement has more than {MAX_STATEMENT_TOKENS} tokens"))
                    .note("naga's parser slows down quadratically on longer expressions; split it into several statements");
                self.diags.push(d);
                self.complexity.max_statement = max_statement;
                self.complexity.max_nesting = max_nesting;
                return false;
            }
            // Punctuators that matter here are one byte.
            let p = if t.kind == Kind::Punct && t.text.len() == 1 { t.text.as_bytes()[0] } else { 0 };
            if matches!(p, b';' | b'{' | b'}') {
                max_statement = max_statement.max(i - statement_start);
                statement_start = i;
            }
            max_nesting = max_nesting.max(depth + controls + else_ifs);
            if t.kind == Kind::Ident {
                if !matches!(t.text.as_bytes().first(), Some(b'i' | b'f' | b'w' | b'd' | b'e' | b's')) || t.text.len() > 6 {
                    continue;
                }
                match t.text {
                    "if" | "for" | "while" | "do" | "else" | "switch" => {
                        controls += 1;
                        if t.is("else") && self.toks.get(i + 1).is_some_and(|n| n.is("if")) {
                            else_ifs += 1;
                            if else_ifs > MAX_ELSE_IF {
                                let d = Diagnostic::error("`else if` chain too long").at(
                                    self.file,
                                    t.span,
                                    format!("more than {MAX_ELSE_IF} `else if` in one block"),
                                );
                                self.diags.push(d);
                                self.complexity.max_statement = max_statement;
                                self.complexity.max_nesting = max_nesting;
                                return false;
                            }
                        }
                        if controls > MAX_NESTING {
                            let d = Diagnostic::error("control statements nested too deeply").at(
                                self.file,
                                t.span,
                                format!("more than {MAX_NESTING} `if`/`for`/`while` without braces"),
                            );
                            self.diags.push(d);
                            self.complexity.max_statement = max_statement;
                            self.complexity.max_nesting = max_nesting;
                            return false;
                        }
                    }
                    _ => {}
                }
                continue;
            }
            match p {
                b';' => controls = 0,
                b'{' => {
                    controls = 0;
                    outer_else_ifs.push(else_ifs);
                    else_ifs = 0;
                    if braces == 0 {
                        self.top_braces.push((i, usize::MAX));
                    }
                    braces += 1;
                }
                b'}' => {
                    controls = 0;
                    if let Some(outer) = outer_else_ifs.pop() {
                        else_ifs = outer;
                    }
                    // A stray `}` at depth 0 closes nothing (as for `matching`).
                    if braces > 0 {
                        braces -= 1;
                        if braces == 0
                            && let Some(last) = self.top_braces.last_mut()
                        {
                            last.1 = i;
                        }
                    }
                }
                _ => {}
            }
            match p {
                b'(' | b'[' | b'{' => {
                    depth += 1;
                    if depth > MAX_NESTING {
                        let d = Diagnostic::error("brackets nested too deeply").at(self.file, t.span, format!("more than {MAX_NESTING} levels of (, [ or {{"));
                        self.diags.push(d);
                        self.complexity.max_statement = max_statement;
                        self.complexity.max_nesting = max_nesting;
                        return false;
                    }
                }
                b')' | b']' | b'}' => depth = depth.saturating_sub(1),
                _ => {}
            }
        }
        self.complexity.max_statement = max_statement;
        self.complexity.max_nesting = max_nesting;
        true
    }

    /// Parses the expression in tokens `range` (a global initializer) into the stage's AST.
    fn expression_at(&mut self, range: Range<usize>) -> PResult<crate::ast::ExprId> {
        let type_names = self.type_names();
        let mut bp = body::BodyParser::new(&self.toks[..range.end], &mut self.ast, self.file, self.lang, self.diags, type_names);
        bp.pos = range.start;
        let e = bp.assignment()?;
        if bp.pos != range.end {
            let t = &self.toks[bp.pos];
            return Err((t.span, format!("unexpected `{}` in an initializer", t.text), "expected `,` or `;`".into()));
        }
        Ok(e)
    }

    /// The structs declared so far, as type names for the body parser.
    fn type_names(&self) -> Vec<(&'a str, bool)> {
        let mut type_names: Vec<(&'a str, bool)> = Vec::with_capacity(self.type_name_texts.len());
        for &text in &self.type_name_texts {
            if !type_names.iter().any(|(n, _)| *n == text) {
                type_names.push((text, true));
            }
        }
        type_names
    }

    /// Parses a function body (tokens `range`, from its `{` to its `}`) into the stage's AST.
    fn body(&mut self, range: Range<usize>, params: &[Param]) -> StmtId {
        // The structs declared so far are types in the body; a parameter named like one
        // hides it.
        let mut type_names = self.type_names();
        for p in params {
            if let Some((n, _)) = &p.name
                && let Some(&(text, _)) = type_names.iter().find(|(t, _)| *t == n.as_str())
            {
                type_names.push((text, false));
            }
        }
        let mut bp = body::BodyParser::new(&self.toks[..range.end], &mut self.ast, self.file, self.lang, self.diags, type_names);
        bp.pos = range.start;
        bp.body()
    }

    fn peek(&self) -> Option<&str> {
        self.toks.get(self.pos).map(|t| t.text)
    }
    fn peek_at(&self, k: usize) -> Option<&str> {
        self.toks.get(self.pos + k).map(|t| t.text)
    }
    fn here(&self) -> Span {
        self.toks.get(self.pos).or(self.toks.last()).map_or(Span::default(), |t| t.span)
    }
    fn span_from(&self, start: usize) -> Span {
        let s = self.toks.get(start).map_or(Span::default(), |t| t.span);
        let e = self.toks.get(self.pos.saturating_sub(1).max(start)).map_or(s, |t| t.span);
        s.to(e)
    }
    fn fail<T>(&self, msg: impl Into<String>, label: impl Into<String>) -> PResult<T> {
        Err((self.here(), msg.into(), label.into()))
    }
    fn expect(&mut self, s: &str, what: &str) -> PResult<Span> {
        if self.peek() == Some(s) {
            let sp = self.here();
            self.pos += 1;
            Ok(sp)
        } else {
            let found = self.peek().map_or("end of file".to_string(), |t| format!("`{t}`"));
            self.fail(format!("expected `{s}` {what}, found {found}"), format!("expected `{s}`"))
        }
    }
    /// A name the shader declares: an identifier that is not a keyword of the version.
    fn ident(&mut self, what: &str) -> PResult<(Name, Span)> {
        if let Some(t) = self.toks.get(self.pos).filter(|t| t.is_ident() && crate::lex::keyword(t.text, self.version)) {
            return Err((t.span, format!("expected {what}, found the keyword `{}`", t.text), format!("`{}` is a keyword in GLSL {}", t.text, self.version)));
        }
        self.word(what)
    }

    /// An identifier (a layout qualifier's or a subroutine type's name).
    fn word(&mut self, what: &str) -> PResult<(Name, Span)> {
        match self.toks.get(self.pos) {
            Some(t) if t.is_ident() => {
                self.pos += 1;
                Ok((Name::new(t.text), t.span))
            }
            _ => {
                let found = self.peek().map_or("end of file".to_string(), |t| format!("`{t}`"));
                self.fail(format!("expected {what}, found {found}"), format!("expected {what}"))
            }
        }
    }

    fn skip_to_item_end(&mut self) {
        let mut depth = 0i32;
        while let Some(t) = self.peek().map(str::to_string) {
            self.pos += 1;
            match t.as_str() {
                "{" | "(" | "[" => depth += 1,
                "}" | ")" | "]" => {
                    depth -= 1;
                    if depth <= 0 && t == "}" {
                        if self.peek() == Some(";") {
                            self.pos += 1;
                        }
                        return;
                    }
                }
                ";" if depth <= 0 => return,
                _ => {}
            }
        }
    }

    /// Index of the token matching the bracket at `open`.
    fn matching(&self, open: usize) -> Option<usize> {
        if let Ok(k) = self.top_braces.binary_search_by_key(&open, |b| b.0) {
            // Counting braces from a `{` at depth 0 finds the same `}` the nesting pass did.
            let close = self.top_braces[k].1;
            return (close != usize::MAX).then_some(close);
        }
        let (o, c) = match self.toks.get(open)?.text {
            "(" => (b'(', b')'),
            "[" => (b'[', b']'),
            "{" => (b'{', b'}'),
            _ => return None,
        };
        let mut depth = 0usize;
        for (i, t) in self.toks.iter().enumerate().skip(open) {
            if t.kind != Kind::Punct || t.text.len() != 1 {
                continue;
            }
            let b = t.text.as_bytes()[0];
            if b == o {
                depth += 1;
            } else if b == c {
                depth -= 1;
                if depth == 0 {
                    return Some(i);
                }
            }
        }
        None
    }

    fn quals(&mut self) -> PResult<Quals> {
        let start = self.pos;
        let mut q = Quals::default();
        // GLSL 4.10 section 4.7 "Order of Qualification" (before 4.20 and 420pack): invariant,
        // interpolation, auxiliary (`centroid`, `sample`), storage, precision; the rank of the
        // last one seen.
        let mut last: Option<(u8, &str)> = None;
        while let Some(t) = self.toks.get(self.pos) {
            let text = t.text;
            let span = t.span;
            let rank = match text {
                "invariant" | "precise" => Some(0),
                "smooth" | "flat" | "noperspective" => Some(1),
                "centroid" => Some(2),
                "sample" if self.version >= 400 => Some(2),
                _ if STORAGE.iter().any(|(k, _)| *k == text) => Some(3),
                _ if is_precision(text) => Some(4),
                _ => None,
            };
            if let Some(r) = rank {
                if let Some((before, word)) = last
                    && r < before
                    && !self.lang.pack420
                {
                    return self.fail(
                        format!("`{text}` must come before `{word}`: GLSL {} takes qualifiers in the order invariant, interpolation, centroid/sample, storage, precision", self.version),
                        "qualifier out of order",
                    );
                }
                last = Some((r, text));
            }
            if is_precision(text) && self.version < 130 {
                return self.fail(format!("the precision qualifier `{text}` needs GLSL 1.30"), "precision qualifier");
            }
            if let Some((_, s)) = STORAGE.iter().find(|(k, _)| *k == text) {
                if q.storage.is_some() {
                    // `const in` parameters do not occur at global scope; two storage
                    // qualifiers are an error in GLSL.
                    return self.fail(format!("more than one storage qualifier (`{text}`)"), "second storage qualifier");
                }
                q.storage = Some((*s, span));
                self.pos += 1;
            } else if let Some(i) = match text {
                "smooth" => Some(Interp::Smooth),
                "flat" => Some(Interp::Flat),
                "noperspective" => Some(Interp::NoPerspective),
                _ => None,
            } {
                q.interp = Some((i, span));
                self.pos += 1;
            } else if text == "centroid" {
                q.centroid = true;
                self.pos += 1;
            } else if text == "sample" && self.version >= 400 {
                // A qualifier from GLSL 4.00 (before, an identifier).
                q.sample = true;
                self.pos += 1;
            } else if text == "invariant" || text == "precise" {
                q.invariant = true;
                self.pos += 1;
            } else if is_precision(text) {
                self.pos += 1;
            } else if text == "layout" {
                self.pos += 1;
                self.expect("(", "after `layout`")?;
                q.layout_groups = q.layout_groups.saturating_add(1);
                loop {
                    let (name, nspan) = self.word("a layout qualifier")?;
                    // Layout qualifier names are not case sensitive in desktop GLSL (as Mesa reads them).
                    let name = if name.bytes().any(|b| b.is_ascii_uppercase()) { Name::from(name.to_ascii_lowercase()) } else { name };
                    let mut value = None;
                    let mut lspan = nspan;
                    let mut literal = false;
                    if self.peek() == Some("=") {
                        self.pos += 1;
                        let vs = self.pos;
                        while !matches!(self.peek(), Some(",") | Some(")") | None) {
                            self.pos += 1;
                        }
                        lspan = lspan.to(self.span_from(vs));
                        literal = self.pos == vs + 1 && self.toks[vs].kind == Kind::Int;
                        let v = consteval::eval(&self.toks[vs..self.pos], &self.consts, &self.structs)
                            .map_err(|(s, m)| (s, m, "in this layout qualifier".to_string()))?;
                        value = match v.data.first() {
                            Some(consteval::Num::I(n)) => Some(*n),
                            Some(consteval::Num::U(n)) => Some(*n as i64),
                            _ => return Err((lspan, format!("layout `{name}` needs an integer"), "here".into())),
                        };
                    }
                    q.layout.push(LayoutQ { name, value, span: lspan, literal });
                    if self.peek() == Some(",") {
                        self.pos += 1;
                        continue;
                    }
                    self.expect(")", "to close `layout(`")?;
                    break;
                }
            } else if text == "subroutine" && self.version >= 400 {
                self.pos += 1;
                let mut types = Vec::new();
                if self.peek() == Some("(") {
                    self.pos += 1;
                    loop {
                        let (name, _) = self.word("a subroutine type")?;
                        types.push(name);
                        if self.peek() == Some(",") {
                            self.pos += 1;
                            continue;
                        }
                        self.expect(")", "to close `subroutine(`")?;
                        break;
                    }
                }
                q.subroutine = Some((types, span));
            } else if matches!(text, "subroutine" | "patch" | "buffer" | "shared" | "coherent" | "volatile" | "restrict" | "readonly" | "writeonly") {
                let why = match text {
                    "subroutine" => "subroutines need GLSL 4.00",
                    "patch" => "tessellation shaders are not supported",
                    _ => "storage buffers and images need GLSL 4.20+, which glsl-run does not run",
                };
                return self.fail(format!("`{text}` is not supported"), why);
            } else {
                break;
            }
        }
        if self.pos > start {
            q.span = Some(self.span_from(start));
        }
        Ok(q)
    }

    /// Parses a type specifier (no qualifiers): a keyword, a struct name, maybe `[N]`.
    fn type_spec(&mut self) -> PResult<(GlType, Range<usize>)> {
        let start = self.pos;
        let Some(t) = self.toks.get(self.pos) else { return self.fail("expected a type", "expected a type") };
        let text: &str = t.text;
        let keyword = GlType::is_type_keyword_in(text, self.lang);
        let mut ty = if let Some(ty) = GlType::from_keyword(text).filter(|_| keyword) {
            ty
        } else if let Some(s) = GlType::sampler_from_keyword(text).filter(|_| keyword) {
            match s {
                Ok(s) => GlType::Sampler(s),
                Err(why) => return Err((t.span, format!("`{text}` is not supported"), why.to_string())),
            }
        } else if self.structs.contains_key(text) {
            GlType::Struct(Name::from(text))
        } else if t.is_ident() {
            return Err((t.span, format!("unknown type `{text}`"), "not a GLSL type or a struct declared before".into()));
        } else {
            return Err((t.span, format!("expected a type, found `{text}`"), "expected a type".into()));
        };
        self.pos += 1;
        // `float[3] x`
        let arr_start = self.pos;
        let dims = self.array_dims()?;
        for d in dims.into_iter().rev() {
            match d {
                Some(n) => ty = GlType::Array(Box::new(ty), n),
                None => return Err((self.span_from(arr_start), "unsized array type".into(), "give the size".into())),
            }
        }
        Ok((ty, start..self.pos))
    }

    /// The size of global array `name` declared `[]` (GLSL 1.10 section 4.1.9): a later
    /// redeclaration with a size at global scope, else one more than the largest constant
    /// index the stage uses it with; `None` if neither is there.
    fn implicit_array_size(&self, name: &str) -> Option<u32> {
        let toks = self.toks;
        let mut depth = 0usize;
        let mut largest: Option<u32> = None;
        let mut k = self.pos;
        while k < toks.len() {
            match toks[k].text {
                "{" => depth += 1,
                "}" => depth = depth.saturating_sub(1),
                t if t == name && toks.get(k + 1).is_some_and(|n| n.is("[")) => {
                    let close = (k + 2..toks.len()).find(|&j| toks[j].is("]"));
                    if let Some(close) = close {
                        let value = consteval::eval(&toks[k + 2..close], &self.consts, &self.structs).ok().and_then(|v| match v.data.first() {
                            Some(consteval::Num::I(n)) if *n >= 0 => u32::try_from(*n).ok(),
                            Some(consteval::Num::U(n)) => u32::try_from(*n).ok(),
                            _ => None,
                        });
                        // `T name[N];` at global scope: a redeclaration with the size.
                        let redeclared = depth == 0 && k > 0 && toks[k - 1].is_ident() && toks.get(close + 1).is_some_and(|t| t.is(";") || t.is(","));
                        if redeclared {
                            return value.filter(|&n| n > 0);
                        }
                        if let Some(v) = value {
                            largest = Some(largest.map_or(v + 1, |l: u32| l.max(v + 1)));
                        }
                    }
                }
                _ => {}
            }
            k += 1;
        }
        largest.filter(|&n| u64::from(n) <= consteval::MAX_ARRAY_ELEMENTS)
    }

    /// `[N][M]...`; `None` for `[]`.
    fn array_dims(&mut self) -> PResult<Vec<Option<u32>>> {
        let mut dims = Vec::new();
        while self.peek() == Some("[") {
            let open = self.pos;
            let Some(close) = self.matching(open) else { return self.fail("unclosed `[`", "no matching `]`") };
            let span = self.toks[open].span.to(self.toks[close].span);
            if close == open + 1 {
                dims.push(None);
            } else {
                let n =
                    consteval::eval_size(&self.toks[open + 1..close], &self.consts, &self.structs, span).map_err(|(s, m)| (s, m, "array size".to_string()))?;
                dims.push(Some(n));
            }
            self.pos = close + 1;
        }
        Ok(dims)
    }

    fn apply_dims(ty: &GlType, dims: &[Option<u32>], init_len: Option<u32>) -> Option<GlType> {
        let mut t = ty.clone();
        for d in dims.iter().rev() {
            let n = d.or(init_len)?;
            t = GlType::Array(Box::new(t), n);
        }
        Some(t)
    }

    /// Members of a struct or interface block, after `{`, up to and including `}`.
    fn members(&mut self, what: &str, block: Option<Storage>) -> PResult<Vec<MemberDecl>> {
        let mut members = Vec::new();
        loop {
            match self.peek() {
                Some("}") => {
                    self.pos += 1;
                    break;
                }
                None => return self.fail(format!("unterminated {what}"), "expected `}`"),
                _ => {}
            }
            if self.peek() == Some("struct") {
                return self.fail(
                    format!("a struct cannot be defined inside {}", if what == "struct" { "a struct" } else { "a block" }),
                    "declare it before, at global scope",
                );
            }
            // Members' precision qualifiers are dropped; a block member's interpolation is kept.
            let q_start = self.pos;
            let q = self.quals()?;
            if what == "struct"
                && (q.storage.is_some() || q.interp.is_some() || q.invariant || q.centroid || q.sample || !q.layout.is_empty() || q.subroutine.is_some())
            {
                let span = self.toks.get(q_start).map_or(self.here(), |t| t.span);
                return Err((span, "only precision qualifiers may qualify a struct member".to_string(), "qualifier".to_string()));
            }
            if let Some(storage) = block {
                self.block_member_quals(&q, storage);
            }
            let interp = q.interp.map(|i| i.0);
            let (ty, ty_range) = self.type_spec()?;
            loop {
                let (name, span) = self.ident("a member name")?;
                let arr_start = self.pos;
                let dims = self.array_dims()?;
                // An interface block's member declared `[]` is sized by the largest constant
                // index the stage uses on it (GLSL 1.50 section 4.3.7).
                let implicit = (what != "struct" && matches!(dims.as_slice(), [None])).then(|| self.implicit_array_size(&name)).flatten();
                let mty = Self::apply_dims(&ty, &dims, implicit)
                    .ok_or_else(|| (span, format!("member `{name}` needs an array size"), "unsized array, and no constant index sizes it".to_string()))?;
                let row_major = q.layout.iter().rev().find_map(|l| match l.name.as_str() {
                    "row_major" => Some(true),
                    "column_major" => Some(false),
                    _ => None,
                });
                members.push(MemberDecl {
                    interp,
                    centroid: q.centroid || q.sample,
                    row_major,
                    name,
                    span,
                    ty: mty,
                    ty_range: ty_range.clone(),
                    arr: arr_start..self.pos,
                });
                if self.peek() == Some(",") {
                    self.pos += 1;
                    continue;
                }
                self.expect(";", if what == "struct" { "after a struct member" } else { "after a block member" })?;
                break;
            }
        }
        Ok(members)
    }

    /// The qualifiers a member of an interface block may have (GLSL 1.50 section 4.3.7): its
    /// block's storage or none, no `const`, interpolation only in `in`/`out` blocks, and of
    /// the layout qualifiers only the matrix layouts (uniform blocks) and `location`.
    fn block_member_quals(&mut self, q: &Quals, block: Storage) {
        let word = Storage::keyword;
        let mut errors: Vec<(Span, String, &str)> = Vec::new();
        match q.storage {
            Some((Storage::Const, span)) => errors.push((span, "`const` cannot qualify a member of an interface block".into(), "const")),
            Some((s, span)) if s != block => errors.push((
                span,
                format!("a member of a `{}` block cannot be `{}`: a member's storage is its block's", word(block), word(s)),
                "storage qualifier",
            )),
            _ => {}
        }
        if block == Storage::Uniform
            && let Some((i, span)) = q.interp
        {
            errors.push((span, format!("`{}` cannot qualify a member of a uniform block: uniforms are not interpolated", i.word()), "interpolation qualifier"));
        }
        for l in &q.layout {
            let ok = match l.name.as_str() {
                "row_major" | "column_major" => block == Storage::Uniform,
                // Mesa takes a location on a uniform block's member too (measured), meaning nothing.
                "location" => true,
                _ => false,
            };
            if !ok {
                let why = match l.name.as_str() {
                    "std140" | "std430" | "shared" | "packed" => "a block layout qualifies the whole block, not a member",
                    "binding" => "a binding qualifies the whole block, not a member",
                    _ => "not a qualifier of block members",
                };
                errors.push((l.span, format!("`layout({})` cannot qualify a member of an interface block", l.name), why));
            }
        }
        for (span, msg, label) in errors {
            self.diags.push(Diagnostic::error(msg).at(self.file, span, label));
        }
    }

    /// Parses one external declaration, pushing its items onto `out` (nothing on an error).
    fn item(&mut self, out: &mut Vec<Item>) -> PResult<()> {
        let start = self.pos;
        let first = out.len();
        match self.peek() {
            Some(";") => {
                self.pos += 1;
                out.push(Item::Ignored);
                return Ok(());
            }
            Some("precision") => {
                while !matches!(self.peek(), Some(";") | None) {
                    self.pos += 1;
                }
                self.expect(";", "after a precision statement")?;
                out.push(Item::Raw(start..self.pos));
                return Ok(());
            }
            _ => {}
        }
        let quals = self.quals()?;
        // `subroutine uniform T name;`: the uniform's type is a subroutine type's name.
        if quals.subroutine.is_some() && quals.storage() == Some(Storage::Uniform) {
            let (ty, ty_span) = self.word("a subroutine type")?;
            if !self.subroutines.types.iter().any(|(n, _)| *n == ty) {
                return Err((ty_span, format!("`{ty}` is not a subroutine type declared before"), "declare it with `subroutine`".into()));
            }
            let (name, span) = self.ident("a subroutine uniform's name")?;
            if self.peek() == Some("[") {
                return self.fail("arrays of subroutine uniforms are not supported", "declare one subroutine uniform per choice");
            }
            self.expect(";", "after a subroutine uniform")?;
            self.subroutines.uniforms.push(SubroutineUniform { name, span, ty });
            out.push(Item::Ignored);
            return Ok(());
        }
        // Default declarations: `layout(std140) uniform;`, `layout(early_fragment_tests) in;`.
        if matches!(quals.storage(), Some(Storage::Uniform | Storage::In | Storage::Out)) && self.peek() == Some(";") {
            if quals.layout.is_empty() {
                return self.fail("expected a declaration, found `;`", "a default declaration needs a `layout(...)`");
            }
            self.pos += 1;
            self.defaults.push(quals);
            out.push(Item::Ignored);
            return Ok(());
        }
        // `invariant gl_Position;`
        if quals.invariant
            && quals.storage.is_none()
            && self.toks.get(self.pos).is_some_and(Tok::is_ident)
            && (self.peek_at(1) == Some(";") || self.peek_at(1) == Some(","))
        {
            while !matches!(self.peek(), Some(";") | None) {
                if let Some(t) = self.toks.get(self.pos).filter(|t| t.is_ident()) {
                    self.invariant_names.push(Name::new(t.text));
                }
                self.pos += 1;
            }
            self.expect(";", "")?;
            out.push(Item::Ignored);
            return Ok(());
        }
        // Interface blocks: `uniform Name { ... } inst;`
        if matches!(quals.storage(), Some(Storage::Uniform | Storage::In | Storage::Out))
            && self.toks.get(self.pos).is_some_and(Tok::is_ident)
            && self.peek_at(1) == Some("{")
            && GlType::from_keyword(self.peek().unwrap_or("")).is_none()
            && self.peek() != Some("struct")
        {
            let (name, name_span) = self.ident("a block name")?;
            self.pos += 1; // {
            if let Some((i, span)) = quals.interp {
                return Err((span, format!("`{}` cannot qualify a whole interface block: qualify its members", i.word()), "interpolation qualifier".into()));
            }
            let members = self.members("block", quals.storage())?;
            if members.is_empty() {
                return Err((name_span, format!("interface block `{name}` has no members"), "a block needs a member".into()));
            }
            let mut instance = None;
            if let Some(t) = self.toks.get(self.pos).filter(|t| t.is_ident()) {
                let (iname, ispan) = (Name::new(t.text), t.span);
                self.pos += 1;
                let arr_start = self.pos;
                let dims = self.array_dims()?;
                let ty = Self::apply_dims(&GlType::Struct(name.clone()), &dims, None)
                    .ok_or_else(|| (ispan, "block instance arrays need a size".to_string(), "unsized".to_string()))?;
                instance = Some(Declarator { name: iname, span: ispan, ty, arr: arr_start..self.pos, init: None, init_expr: None, implicit_size: false });
            }
            self.expect(";", "after an interface block")?;
            let span = self.span_from(start);
            out.push(Item::Block { quals, name, name_span, members, instance, span });
            return Ok(());
        }
        // Struct declarations.
        let (ty, ty_range) = if self.peek() == Some("struct") {
            let struct_tok = self.pos;
            self.pos += 1;
            let (name, span, anonymous) = match self.toks.get(self.pos) {
                Some(t) if t.is_ident() => {
                    self.pos += 1;
                    (Name::new(t.text), t.span, false)
                }
                // `uniform struct { vec4 x; } a;`: a struct type with no name gets one (the
                // same in every stage that declares its anonymous structs in the same order,
                // so the stages' uniforms of such types match).
                Some(t) if t.is("{") => {
                    self.anonymous_structs += 1;
                    (Name::from(format!("glsl_run_struct_{}", self.anonymous_structs)), self.toks[struct_tok].span, true)
                }
                _ => return self.fail("expected a struct name or `{`", "after `struct`"),
            };
            if let Some(prev) = self.struct_spans.get(&name) {
                let d = Diagnostic::error(format!("struct `{name}` is declared twice")).at(self.file, span, "declared again here").also(
                    self.file,
                    *prev,
                    "first declared here",
                );
                self.diags.push(d);
            }
            self.expect("{", "after the struct name")?;
            let members = self.members("struct", None)?;
            if members.is_empty() {
                let what = if anonymous { "this struct".to_string() } else { format!("struct `{name}`") };
                return Err((span, format!("{what} has no members"), "GLSL structs need a member".into()));
            }
            let def = StructDef::new(name.clone(), members.iter().map(|m| Member { name: m.name.clone(), ty: m.ty.clone() }).collect(), &self.structs);
            self.structs.insert(name.clone(), def);
            if !anonymous {
                self.type_name_texts.push(self.toks[struct_tok + 1].text);
            }
            self.struct_spans.insert(name.clone(), span);
            out.push(Item::Struct { name: name.clone(), span, members });
            if self.peek() == Some(";") && quals.storage.is_none() {
                self.pos += 1;
                return Ok(());
            }
            // `struct S {...} s;` / `uniform struct S {...} s;`: the name token stands for the type.
            let _ = struct_tok;
            if anonymous {
                // No token names the type: the `struct` keyword stands for it, and is written
                // as the name it was given (`lower.rs`).
                self.anonymous.push((struct_tok as u32, name.clone()));
                (GlType::Struct(name), struct_tok..struct_tok + 1)
            } else {
                let name_idx = self.toks[..self.pos].iter().rposition(|t| t.span == span && t.text == name).unwrap_or(struct_tok + 1);
                (GlType::Struct(name), name_idx..name_idx + 1)
            }
        } else {
            self.type_spec()?
        };
        // Function prototype or definition.
        if self.toks.get(self.pos).is_some_and(Tok::is_ident) && self.peek_at(1) == Some("(") {
            if out.len() > first && matches!(out.last(), Some(Item::Struct { .. })) {
                return Err((self.here(), "a function's return type cannot declare a struct".into(), "declare the struct before the function".into()));
            }
            if let Some((_, sspan)) = quals.storage {
                return Err((sspan, "a function cannot have a storage qualifier".into(), "remove this".into()));
            }
            if let Some(l) = quals.layout.first() {
                return Err((l.span, "a function's return type cannot have a layout qualifier".into(), "remove this".into()));
            }
            if ty.contains_sampler(&self.structs) {
                return Err((self.toks[ty_range.start].span, "a function cannot return a sampler".into(), "samplers are uniforms or parameters".into()));
            }
            let (name, name_span) = self.ident("a function name")?;
            let open = self.pos;
            let Some(close) = self.matching(open) else { return self.fail("unclosed `(`", "no matching `)`") };
            let params = self.params(open + 1, close)?;
            self.pos = close + 1;
            let mut block = None;
            let body = match self.peek() {
                Some(";") => {
                    self.pos += 1;
                    None
                }
                Some("{") => {
                    let Some(end) = self.matching(self.pos) else {
                        return self.fail(format!("the body of `{name}` is not closed"), "no matching `}`");
                    };
                    // A definition names its parameters (a prototype need not).
                    if params.iter().any(|p| p.name.is_none() && p.ty != GlType::Void) {
                        let span = self.toks.get(open).map_or(name_span, |t| t.span);
                        self.diags.push(Diagnostic::error(format!("a parameter of the definition of `{name}` has no name")).at(
                            self.file,
                            span,
                            "name every parameter here",
                        ));
                    }
                    let b = self.pos..end + 1;
                    block = Some(self.body(b.clone(), &params));
                    self.pos = end + 1;
                    Some(b)
                }
                _ => return self.fail(format!("expected `{{` or `;` after the parameters of `{name}`"), "expected a body"),
            };
            match &quals.subroutine {
                // `subroutine vec3 shadeModelType(...);`: a subroutine type, with this signature.
                Some((types, sspan)) if types.is_empty() => {
                    if body.is_some() {
                        return Err((*sspan, format!("subroutine type `{name}` cannot have a body"), "a subroutine type is declared like a prototype".into()));
                    }
                    self.subroutines.types.push((name.clone(), out.len()));
                }
                Some((types, _)) => self.subroutines.functions.push((out.len(), types.clone())),
                None => {}
            }
            out.push(Item::Function { ret: ty_range, name, name_span, params, body, block, ret_ty: ty });
            return Ok(());
        }
        // `float;`: the grammar allows a declaration that declares nothing (GLSL 3.30 section 9,
        // `single_declaration: fully_specified_type`); Mesa warns, the tokens are dropped.
        if self.peek() == Some(";") {
            let span = self.toks.get(self.pos).map_or(Span::default(), |t| t.span);
            self.diags.push(Diagnostic::warning("empty declaration: it declares nothing").at(self.file, span, "no name before `;`"));
            self.pos += 1;
            out.push(Item::Ignored);
            return Ok(());
        }
        // Variable declarations.
        let mut decls = smallvec::SmallVec::new();
        loop {
            let (name, span) = self.ident("a variable name")?;
            let arr_start = self.pos;
            let dims = self.array_dims()?;
            let arr = arr_start..self.pos;
            let mut init = None;
            if self.peek() == Some("=") {
                self.pos += 1;
                let is = self.pos;
                let mut depth = 0i32;
                while let Some(t) = self.peek() {
                    match t {
                        "(" | "[" | "{" => depth += 1,
                        ")" | "]" | "}" => depth -= 1,
                        "," | ";" if depth <= 0 => break,
                        _ => {}
                    }
                    self.pos += 1;
                }
                if self.pos == is {
                    return self.fail("expected an initializer after `=`", "expected a value");
                }
                init = Some(is..self.pos);
            }
            // Unsized arrays take their size from the initializer.
            let init_val: Option<Value> = init.as_ref().and_then(|r| consteval::eval(&self.toks[r.clone()], &self.consts, &self.structs).ok());
            let init_len = init_val.as_ref().and_then(|v| match &v.ty {
                GlType::Array(_, n) => Some(*n),
                _ => None,
            });
            // A redeclaration that sizes an array declared `[]` before: the first declaration
            // already has its size.
            if let Some(&(size, first_span)) = self.implicit.get(&name)
                && init.is_none()
                && let [Some(n)] = dims.as_slice()
            {
                if *n != size {
                    let d = Diagnostic::error(format!("`{name}` is redeclared with size {n}, but it is used up to index {}", size - 1))
                        .at(self.file, span, "redeclared here")
                        .also(self.file, first_span, "declared without a size here");
                    self.diags.push(d);
                }
                if self.peek() == Some(",") {
                    self.pos += 1;
                    continue;
                }
                self.expect(";", "after a declaration")?;
                break;
            }
            let mut implicit_size = false;
            let dty = match Self::apply_dims(&ty, &dims, init_len) {
                Some(t) => t,
                None => {
                    // `float a[];`: sized by the largest constant index or a redeclaration.
                    let size = (dims.len() == 1 && init.is_none()).then(|| self.implicit_array_size(&name)).flatten();
                    let Some(size) = size else {
                        return Err((span, format!("`{name}` needs an array size"), "unsized array without initializer".to_string()));
                    };
                    implicit_size = true;
                    self.implicit.insert(name.clone(), (size, span));
                    GlType::Array(Box::new(ty.clone()), size)
                }
            };
            if quals.storage() == Some(Storage::Const)
                && let Some(v) = init_val
                && let Some(v) = consteval::convert_implicit(&v, &dty, &self.structs)
            {
                self.consts.insert(name.clone(), v);
            }
            let init_expr = match &init {
                Some(r) => Some(self.expression_at(r.clone())?),
                None => None,
            };
            decls.push(Declarator { name, span, ty: dty, arr, init, init_expr, implicit_size });
            if self.peek() == Some(",") {
                self.pos += 1;
                continue;
            }
            self.expect(";", "after a declaration")?;
            break;
        }
        // After an inline struct the declaration proper starts at the struct's name.
        let range_start = if out.len() == first { start } else { ty_range.start };
        out.push(Item::Var { quals, ty_range, decls, range: range_start..self.pos });
        Ok(())
    }

    fn params(&mut self, from: usize, to: usize) -> PResult<Vec<Param>> {
        let mut params = Vec::new();
        self.pos = from;
        if to == from || (to == from + 1 && self.toks[from].is("void")) {
            return Ok(params);
        }
        while self.pos < to {
            let qs = self.pos;
            while self.peek().is_some_and(|t| matches!(t, "in" | "out" | "inout" | "const") || is_precision(t)) {
                if self.peek().is_some_and(is_precision) && self.version < 130 {
                    let t = self.peek().unwrap_or_default();
                    return self.fail(format!("the precision qualifier `{t}` needs GLSL 1.30"), "precision qualifier");
                }
                self.pos += 1;
            }
            let quals = qs..self.pos;
            match self.peek() {
                Some(q @ ("uniform" | "attribute" | "varying" | "centroid" | "flat" | "smooth" | "noperspective" | "invariant" | "layout")) => {
                    return self.fail(format!("a parameter cannot be `{q}`"), "parameters take `in`, `out`, `inout`, `const` and precision qualifiers only");
                }
                Some("struct") => return self.fail("a struct cannot be declared in a parameter list", "declare it before the function"),
                _ => {}
            }
            let (ty, ty_range) = self.type_spec()?;
            if ty.contains_sampler(&self.structs) && self.toks[quals.clone()].iter().any(|t| matches!(t.text, "out" | "inout")) {
                return Err((self.toks[ty_range.start].span, "a sampler parameter cannot be `out` or `inout`".into(), "samplers are read-only".into()));
            }
            let mut name = None;
            let arr_start;
            let mut pty = ty;
            if self.pos < to && self.toks[self.pos].is_ident() {
                name = Some((Name::new(self.toks[self.pos].text), self.toks[self.pos].span));
                self.pos += 1;
                arr_start = self.pos;
                let dims = self.array_dims()?;
                pty = Self::apply_dims(&pty, &dims, None).ok_or_else(|| (self.here(), "unsized array parameter".into(), "give the size".into()))?;
            } else {
                arr_start = self.pos;
            }
            let arr = arr_start..self.pos;
            params.push(Param { ty: pty, ty_range, quals, name, arr });
            if self.pos < to {
                self.expect(",", "between parameters")?;
            }
        }
        Ok(params)
    }
}
