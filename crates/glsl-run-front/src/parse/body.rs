//! Function bodies and expressions, parsed into the stage's [`Ast`] with GLSL's grammar:
//! statements of every kind (declarations in any scope, `switch` with its labels, loops with a
//! declaration as condition), and expressions by GLSL's precedence and associativity.
//!
//! A statement is a declaration when it starts with a qualifier, `struct`, or a type (a type
//! keyword of the stage's version, or a struct name not hidden by a local of the same name)
//! that is not followed by `(` (a constructor call). A syntax error is reported at its token
//! and parsing goes on after the statement, so one stage gives all its syntax errors.

use crate::ast::BinOp;
use crate::ast::{Ast, Callee, Cond, Decl, ExprId, ExprKind, List, StmtId, StmtKind, StructDecl, TokId, TypeBase, TypeSpec, UnOp, VarDecl};
use crate::diag::{Diagnostic, FileId};
use crate::lex::Kind;
use crate::pp::Tok;
use crate::source::Span;
use crate::types::{GlType, Lang};

type PResult<T> = Result<T, (Span, String, String)>;

/// Most errors one body reports before the rest of it is skipped.
const MAX_BODY_ERRORS: usize = 20;

pub(crate) struct BodyParser<'t, 'a, 'd> {
    pub toks: &'t [Tok<'a>],
    pub pos: usize,
    /// One past the last token this parser may read.
    pub end: usize,
    pub ast: &'d mut Ast,
    pub file: FileId,
    pub version: u32,
    /// The version with the extensions that add types (doubles).
    pub lang: Lang,
    pub diags: &'d mut Vec<Diagnostic>,
    /// Names that are types here (structs), and locals that hide them (`false`), innermost last.
    pub type_names: Vec<(&'a str, bool)>,
    /// Where each open scope starts in `type_names`.
    scopes: smallvec::SmallVec<[usize; 16]>,
    /// Children being gathered for lists, innermost last.
    scratch: smallvec::SmallVec<[u32; 32]>,
    errors: usize,
}

fn is_precision(s: &str) -> bool {
    matches!(s, "highp" | "mediump" | "lowp")
}

impl<'t, 'a, 'd> BodyParser<'t, 'a, 'd> {
    pub fn new(toks: &'t [Tok<'a>], ast: &'d mut Ast, file: FileId, lang: Lang, diags: &'d mut Vec<Diagnostic>, type_names: Vec<(&'a str, bool)>) -> Self {
        BodyParser {
            toks,
            pos: 0,
            end: toks.len(),
            ast,
            file,
            version: lang.version,
            lang,
            diags,
            type_names,
            scopes: smallvec::SmallVec::new(),
            scratch: smallvec::SmallVec::new(),
            errors: 0,
        }
    }

    fn peek(&self) -> Option<&'a str> {
        (self.pos < self.end).then(|| self.toks[self.pos].text)
    }
    fn peek_at(&self, k: usize) -> Option<&'a str> {
        (self.pos + k < self.end).then(|| self.toks[self.pos + k].text)
    }
    fn tok(&self, i: usize) -> Option<&Tok<'a>> {
        (i < self.end).then(|| &self.toks[i])
    }
    fn here(&self) -> Span {
        self.tok(self.pos).or_else(|| self.toks.get(self.end.saturating_sub(1))).map_or(Span::default(), |t| t.span)
    }
    fn span_of(&self, i: usize) -> Span {
        self.toks.get(i).map_or(Span::default(), |t| t.span)
    }
    /// From token `start` to the last token read.
    fn span_from(&self, start: usize) -> Span {
        let s = self.span_of(start);
        if self.pos > start { s.to(self.span_of(self.pos - 1)) } else { s }
    }
    /// An expression node from token `start` to the last token read.
    fn expr_node(&mut self, kind: ExprKind, start: usize) -> ExprId {
        let span = self.span_from(start);
        self.ast.push_expr(kind, span, (start as u32, self.pos as u32))
    }
    /// A statement node from token `start` to the last token read.
    fn stmt_node(&mut self, kind: StmtKind, start: usize) -> StmtId {
        let span = self.span_from(start);
        self.ast.push_stmt(kind, span, (start as u32, self.pos as u32))
    }
    fn fail<T>(&self, msg: impl Into<String>, label: impl Into<String>) -> PResult<T> {
        Err((self.here(), msg.into(), label.into()))
    }
    fn found(&self) -> String {
        self.peek().map_or_else(|| "the end of the body".to_string(), |t| format!("`{t}`"))
    }
    fn expect(&mut self, s: &str, after: &str) -> PResult<Span> {
        if self.peek() == Some(s) {
            let sp = self.here();
            self.pos += 1;
            Ok(sp)
        } else {
            self.fail(format!("expected `{s}` {after}, found {}", self.found()), format!("expected `{s}`"))
        }
    }
    fn eat(&mut self, s: &str) -> bool {
        if self.peek() == Some(s) {
            self.pos += 1;
            true
        } else {
            false
        }
    }
    /// A name the body declares or reads a member by: not a keyword of the version.
    fn ident(&mut self, what: &str) -> PResult<TokId> {
        match self.tok(self.pos) {
            Some(t) if t.kind == Kind::Ident && crate::lex::keyword(t.text, self.lang.version) => {
                let (span, text) = (t.span, t.text);
                Err((span, format!("expected {what}, found the keyword `{text}`"), format!("`{text}` is a keyword in GLSL {}", self.lang.version)))
            }
            Some(t) if t.kind == Kind::Ident => {
                self.pos += 1;
                Ok((self.pos - 1) as TokId)
            }
            _ => self.fail(format!("expected {what}, found {}", self.found()), format!("expected {what}")),
        }
    }

    fn open_scope(&mut self) {
        self.scopes.push(self.type_names.len());
    }
    fn close_scope(&mut self) {
        if let Some(n) = self.scopes.pop() {
            self.type_names.truncate(n);
        }
    }
    /// Whether `name` names a type here.
    fn is_type_name(&self, name: &str) -> bool {
        self.type_names.iter().rev().find(|(n, _)| *n == name).is_some_and(|(_, is_type)| *is_type)
    }
    /// A local declared with `name`: a struct type of that name is hidden in this scope.
    fn declared(&mut self, name: TokId) {
        let text = self.toks[name as usize].text;
        if self.type_names.iter().any(|(n, _)| *n == text) {
            self.type_names.push((text, false));
        }
    }

    /// Whether the token at `i` starts a type (a keyword of this version, or a visible struct).
    fn is_type_at(&self, i: usize) -> bool {
        let Some(t) = self.tok(i) else { return false };
        t.kind == Kind::Ident && (GlType::is_type_keyword_in(t.text, self.lang) || self.is_type_name(t.text))
    }

    fn report(&mut self, e: (Span, String, String)) {
        self.errors += 1;
        if self.errors <= MAX_BODY_ERRORS {
            let d = Diagnostic::error(e.1).at(self.file, e.0, e.2);
            self.diags.push(d);
        }
    }

    /// After an error in a statement: skip to just after its `;`, or to the `}` closing its
    /// block (not consumed), whichever comes first at the statement's depth.
    fn recover(&mut self) {
        let mut depth = 0i32;
        while self.pos < self.end {
            match self.toks[self.pos].text {
                "{" | "(" | "[" => depth += 1,
                "}" if depth == 0 => return,
                ")" | "]" | "}" => {
                    depth -= 1;
                    if depth < 0 {
                        depth = 0;
                    }
                    if depth == 0 && self.toks[self.pos].text == "}" {
                        self.pos += 1;
                        return;
                    }
                }
                ";" if depth == 0 => {
                    self.pos += 1;
                    return;
                }
                _ => {}
            }
            self.pos += 1;
        }
    }

    /// A function body: `{` at `self.pos` to its `}`. Always returns a block (errors are
    /// reported and the statements that parsed are kept).
    pub fn body(&mut self) -> StmtId {
        let start = self.pos;
        if !self.eat("{") {
            let e = (self.here(), format!("expected `{{`, found {}", self.found()), "expected a body".to_string());
            self.report(e);
            return self.ast.push_stmt(StmtKind::Block(List::default()), self.here(), (self.pos as u32, self.pos as u32));
        }
        self.open_scope();
        let list = self.statements_until_brace();
        self.close_scope();
        self.stmt_node(StmtKind::Block(list), start)
    }

    /// Statements up to (and including) the `}` that closes the current block.
    fn statements_until_brace(&mut self) -> List {
        let mark = self.scratch.len();
        loop {
            match self.peek() {
                None => {
                    let e = (self.here(), "this block is not closed".to_string(), "expected `}`".to_string());
                    self.report(e);
                    break;
                }
                Some("}") => {
                    self.pos += 1;
                    break;
                }
                _ => {}
            }
            let before = self.pos;
            match self.statement() {
                Ok(s) => self.scratch.push(s),
                Err(e) => {
                    self.report(e);
                    self.pos = self.pos.max(before);
                    self.recover();
                    if self.pos == before {
                        self.pos += 1;
                    }
                }
            }
        }
        let list = self.ast.push_list(&self.scratch[mark..]);
        self.scratch.truncate(mark);
        list
    }

    fn statement(&mut self) -> PResult<StmtId> {
        let start = self.pos;
        let Some(t) = self.peek() else { return self.fail("expected a statement", "here") };
        match t {
            "{" => {
                self.pos += 1;
                self.open_scope();
                let list = self.statements_until_brace();
                self.close_scope();
                Ok(self.stmt_node(StmtKind::Block(list), start))
            }
            ";" => {
                self.pos += 1;
                Ok(self.stmt_node(StmtKind::Empty, start))
            }
            "if" => {
                self.pos += 1;
                self.expect("(", "after `if`")?;
                let cond = self.expression()?;
                self.expect(")", "after the condition of `if`")?;
                let then = self.sub_statement()?;
                let els = if self.eat("else") { Some(self.sub_statement()?) } else { None };
                Ok(self.stmt_node(StmtKind::If { cond, then, els }, start))
            }
            "switch" => {
                self.pos += 1;
                self.expect("(", "after `switch`")?;
                let selector = self.expression()?;
                self.expect(")", "after the selector of `switch`")?;
                self.expect("{", "to open the body of `switch`")?;
                self.open_scope();
                let body = self.statements_until_brace();
                self.close_scope();
                Ok(self.stmt_node(StmtKind::Switch { selector, body }, start))
            }
            "case" => {
                self.pos += 1;
                let e = self.expression()?;
                self.expect(":", "after the `case` label")?;
                Ok(self.stmt_node(StmtKind::Case(e), start))
            }
            "default" if self.peek_at(1) == Some(":") => {
                self.pos += 2;
                Ok(self.stmt_node(StmtKind::Default, start))
            }
            "while" => {
                self.pos += 1;
                self.expect("(", "after `while`")?;
                self.open_scope();
                let cond = self.condition()?;
                self.expect(")", "after the condition of `while`")?;
                let body = self.sub_statement_no_scope()?;
                self.close_scope();
                Ok(self.stmt_node(StmtKind::While { cond, body }, start))
            }
            "do" => {
                self.pos += 1;
                let body = self.sub_statement()?;
                if !self.eat("while") {
                    return self.fail(format!("expected `while` after the body of `do`, found {}", self.found()), "expected `while`");
                }
                self.expect("(", "after `while`")?;
                let cond = self.expression()?;
                self.expect(")", "after the condition of `do`-`while`")?;
                self.expect(";", "after `do`-`while`")?;
                Ok(self.stmt_node(StmtKind::DoWhile { body, cond }, start))
            }
            "for" => {
                self.pos += 1;
                self.expect("(", "after `for`")?;
                self.open_scope();
                let init = if self.eat(";") {
                    None
                } else if self.starts_declaration() {
                    let s = self.pos;
                    let d = self.declaration()?;
                    Some(self.stmt_node(StmtKind::Decl(d), s))
                } else {
                    let s = self.pos;
                    let e = self.expression()?;
                    self.expect(";", "after the first part of `for`")?;
                    Some(self.stmt_node(StmtKind::Expr(e), s))
                };
                let cond = if self.peek() == Some(";") { None } else { Some(self.condition()?) };
                self.expect(";", "after the condition of `for`")?;
                let step = if self.peek() == Some(")") { None } else { Some(self.expression()?) };
                self.expect(")", "after the parts of `for`")?;
                let body = self.sub_statement_no_scope()?;
                self.close_scope();
                Ok(self.stmt_node(StmtKind::For { init, cond, step, body }, start))
            }
            "break" | "continue" | "discard" => {
                self.pos += 1;
                self.expect(";", &format!("after `{t}`"))?;
                let kind = match t {
                    "break" => StmtKind::Break,
                    "continue" => StmtKind::Continue,
                    _ => StmtKind::Discard,
                };
                Ok(self.stmt_node(kind, start))
            }
            "return" => {
                self.pos += 1;
                let value = if self.peek() == Some(";") { None } else { Some(self.expression()?) };
                self.expect(";", "after `return`")?;
                Ok(self.stmt_node(StmtKind::Return(value), start))
            }
            "precision" if self.version >= 130 => {
                while !matches!(self.peek(), Some(";") | None) {
                    self.pos += 1;
                }
                self.expect(";", "after a precision statement")?;
                Ok(self.stmt_node(StmtKind::Empty, start))
            }
            _ if self.starts_declaration() => {
                if self.local_prototype()? {
                    return Ok(self.stmt_node(StmtKind::Empty, start));
                }
                let d = self.declaration()?;
                Ok(self.stmt_node(StmtKind::Decl(d), start))
            }
            _ => {
                let e = self.expression()?;
                self.expect(";", "after the expression")?;
                Ok(self.stmt_node(StmtKind::Expr(e), start))
            }
        }
    }

    /// The statement of an `if`, `else` or loop: its own scope (a declaration there is local
    /// to it).
    fn sub_statement(&mut self) -> PResult<StmtId> {
        self.open_scope();
        let r = self.statement();
        self.close_scope();
        r
    }

    /// A loop body sharing the loop's scope (the condition's declaration is visible in it, and
    /// a declaration of the same name in a body block hides it).
    fn sub_statement_no_scope(&mut self) -> PResult<StmtId> {
        self.statement()
    }

    /// A `while`/`for` condition: an expression, or `type name = init`.
    fn condition(&mut self) -> PResult<Cond> {
        let start = self.pos;
        if self.is_type_at(self.pos) && self.tok(self.pos + 1).is_some_and(|t| t.kind == Kind::Ident) {
            let ty = self.type_spec()?;
            let name = self.ident("a name")?;
            self.expect("=", "after the name declared in a condition")?;
            let init = self.assignment()?;
            self.declared(name);
            return Ok(Cond::Decl { ty, name, init, span: self.span_from(start) });
        }
        Ok(Cond::Expr(self.expression()?))
    }

    /// Whether the statement at `self.pos` is a declaration.
    fn starts_declaration(&self) -> bool {
        let Some(t) = self.tok(self.pos) else { return false };
        if t.kind != Kind::Ident {
            return false;
        }
        match t.text {
            "const" | "struct" | "invariant" | "precise" => return true,
            p if is_precision(p) && self.version >= 130 => return true,
            _ => {}
        }
        if !self.is_type_at(self.pos) {
            return false;
        }
        // `T(...)` and `T[N](...)` are constructor calls.
        let mut i = self.pos + 1;
        while self.tok(i).is_some_and(|t| t.text == "[") {
            let mut depth = 0usize;
            while let Some(t) = self.tok(i) {
                match t.text {
                    "[" => depth += 1,
                    "]" => {
                        depth -= 1;
                        if depth == 0 {
                            break;
                        }
                    }
                    _ => {}
                }
                i += 1;
            }
            i += 1;
        }
        !self.tok(i).is_some_and(|t| t.text == "(" || t.text == ".")
    }

    /// A local declaration, up to and including its `;`.
    /// A function prototype as a statement (`float f(float y);`), a declaration of a function
    /// inside a function body: GLSL 1.20 on refuse it (section 6.1: prototypes are at global
    /// scope), and Mesa takes it in GLSL 1.10, where it declares again a function of the
    /// global scope: skipped there (true), an error after, not one (false, nothing read).
    fn local_prototype(&mut self) -> PResult<bool> {
        let mut i = self.pos;
        while self.tok(i).is_some_and(|t| matches!(t.text, "const" | "invariant" | "precise") || (is_precision(t.text) && self.version >= 130)) {
            i += 1;
        }
        let is_prototype = self.is_type_at(i)
            && self.tok(i + 1).is_some_and(|t| t.kind == Kind::Ident && !self.is_type_at(i + 1))
            && self.tok(i + 2).is_some_and(|t| t.text == "(");
        if !is_prototype {
            return Ok(false);
        }
        if self.version > 110 {
            self.pos = i + 1;
            return self.fail(
                format!(
                    "a function cannot be declared inside a function body: GLSL {}.{:02} declares functions at global scope only (GLSL 1.10 took it)",
                    self.version / 100,
                    self.version % 100
                ),
                "a prototype inside a function",
            );
        }
        let mut depth = 0usize;
        self.pos = i + 2;
        while let Some(t) = self.peek() {
            self.pos += 1;
            match t {
                "(" => depth += 1,
                ")" if depth <= 1 => break,
                ")" => depth -= 1,
                _ => {}
            }
        }
        self.expect(";", "after a function prototype")?;
        Ok(true)
    }

    fn declaration(&mut self) -> PResult<u32> {
        let start = self.pos;
        let mut is_const = false;
        while let Some(t) = self.peek() {
            match t {
                "const" => is_const = true,
                "invariant" | "precise" => {}
                p if is_precision(p) && self.version >= 130 => {}
                _ => break,
            }
            self.pos += 1;
        }
        let ty = self.type_spec()?;
        let mut vars = smallvec::SmallVec::new();
        if self.peek() != Some(";") {
            loop {
                let vstart = self.pos;
                let name = self.ident("a variable name")?;
                let dims = self.dims()?;
                let init = if self.eat("=") { Some(self.initializer()?) } else { None };
                // The name is in scope from its declarator on (for later declarators and the
                // statements after).
                self.declared(name);
                vars.push(VarDecl { name, dims, init, span: self.span_from(vstart) });
                if !self.eat(",") {
                    break;
                }
            }
        }
        if !self.eat(";") {
            let what = if vars.is_empty() { "`;`" } else { "`,` or `;`" };
            return self.fail(format!("expected {what}, found {}", self.found()), format!("expected {what}"));
        }
        self.ast.decls.push(Decl { is_const, ty, vars, span: self.span_from(start) });
        Ok((self.ast.decls.len() - 1) as u32)
    }

    /// An initializer: an assignment expression (GLSL 1.10–4.10 have no `{...}` lists).
    fn initializer(&mut self) -> PResult<ExprId> {
        if self.peek() == Some("{") {
            return self.fail("initializer lists `{ ... }` need GLSL 4.20", "not in GLSL 4.10");
        }
        self.assignment()
    }

    /// `[N][]...` after a type or a name.
    fn dims(&mut self) -> PResult<List> {
        let mut dims: smallvec::SmallVec<[Option<ExprId>; 2]> = smallvec::SmallVec::new();
        while self.eat("[") {
            if self.eat("]") {
                dims.push(None);
                continue;
            }
            let e = self.expression()?;
            self.expect("]", "after an array size")?;
            dims.push(Some(e));
        }
        Ok(self.ast.push_dims(&dims))
    }

    /// A type: a keyword, a struct name, or a struct declared here; then `[N]`s.
    pub fn type_spec(&mut self) -> PResult<TypeSpec> {
        let start = self.pos;
        while self.peek().is_some_and(|p| is_precision(p) && self.version >= 130) {
            self.pos += 1;
        }
        let Some(t) = self.tok(self.pos) else { return self.fail("expected a type", "expected a type") };
        let base = if t.text == "struct" {
            self.pos += 1;
            let s = self.struct_decl(start)?;
            TypeBase::Struct(s)
        } else if t.kind == Kind::Ident && GlType::is_type_keyword_in(t.text, self.lang) {
            self.pos += 1;
            TypeBase::Keyword((self.pos - 1) as TokId)
        } else if t.kind == Kind::Ident && self.is_type_name(t.text) {
            self.pos += 1;
            TypeBase::Named((self.pos - 1) as TokId)
        } else if t.kind == Kind::Ident {
            return Err((t.span, format!("unknown type `{}`", t.text), "not a type of this GLSL version, nor a struct declared before".into()));
        } else {
            return self.fail(format!("expected a type, found {}", self.found()), "expected a type");
        };
        let dims = self.dims()?;
        Ok(TypeSpec { base, dims, span: self.span_from(start), toks: (start as u32, self.pos as u32) })
    }

    /// After `struct`: `Name { members }` (the name is optional).
    fn struct_decl(&mut self, start: usize) -> PResult<u32> {
        let name = match self.tok(self.pos) {
            Some(t) if t.kind == Kind::Ident && t.text != "{" => {
                self.pos += 1;
                Some((self.pos - 1) as TokId)
            }
            _ => None,
        };
        self.expect("{", "to open the members of a struct")?;
        let mut members = Vec::new();
        while !self.eat("}") {
            if self.peek().is_none() {
                return self.fail("the struct is not closed", "expected `}`");
            }
            let ty = self.type_spec()?;
            loop {
                let n = self.ident("a member name")?;
                let d = self.dims()?;
                members.push((ty, n, d));
                if !self.eat(",") {
                    break;
                }
            }
            self.expect(";", "after a struct member")?;
        }
        if let Some(n) = name {
            self.type_names.push((self.toks[n as usize].text, true));
        }
        self.ast.structs.push(StructDecl { name, members, span: self.span_from(start) });
        Ok((self.ast.structs.len() - 1) as u32)
    }

    /// `expression`: assignments separated by `,`.
    pub fn expression(&mut self) -> PResult<ExprId> {
        let start = self.pos;
        let mut e = self.assignment()?;
        while self.eat(",") {
            let r = self.assignment()?;
            e = self.expr_node(ExprKind::Comma(e, r), start);
        }
        Ok(e)
    }

    /// `a = b`, `a op= b` (right-associative), or a conditional.
    pub fn assignment(&mut self) -> PResult<ExprId> {
        let start = self.pos;
        let lhs = self.conditional()?;
        if let Some(op) = self.peek().and_then(BinOp::from_assign) {
            self.pos += 1;
            let rhs = self.assignment()?;
            return Ok(self.expr_node(ExprKind::Assign { op, lhs, rhs }, start));
        }
        Ok(lhs)
    }

    /// `c ? a : b`: the middle is an expression, the last an assignment expression.
    fn conditional(&mut self) -> PResult<ExprId> {
        let start = self.pos;
        let c = self.binary(1)?;
        if self.eat("?") {
            let a = self.expression()?;
            self.expect(":", "in a `?:` expression")?;
            let b = self.assignment()?;
            return Ok(self.expr_node(ExprKind::Ternary(c, a, b), start));
        }
        Ok(c)
    }

    /// Binary operators of precedence `min` and above, left-associative.
    fn binary(&mut self, min: u8) -> PResult<ExprId> {
        let start = self.pos;
        let mut lhs = self.unary()?;
        while let Some(op) = self.tok(self.pos).filter(|t| t.kind == Kind::Punct).and_then(|t| BinOp::from_text(t.text)) {
            let p = op.precedence();
            if p < min {
                break;
            }
            self.pos += 1;
            let rhs = self.binary(p + 1)?;
            lhs = self.expr_node(ExprKind::Binary(op, lhs, rhs), start);
        }
        Ok(lhs)
    }

    fn unary(&mut self) -> PResult<ExprId> {
        let start = self.pos;
        let op = match self.peek() {
            Some("-") => Some(UnOp::Neg),
            Some("+") => Some(UnOp::Plus),
            Some("!") => Some(UnOp::Not),
            Some("~") => Some(UnOp::BitNot),
            Some("++") => Some(UnOp::PreInc),
            Some("--") => Some(UnOp::PreDec),
            _ => None,
        };
        if let Some(op) = op {
            self.pos += 1;
            let e = self.unary()?;
            return Ok(self.expr_node(ExprKind::Unary(op, e), start));
        }
        self.postfix()
    }

    fn postfix(&mut self) -> PResult<ExprId> {
        let start = self.pos;
        let mut e = self.primary()?;
        loop {
            match self.peek() {
                Some("[") => {
                    self.pos += 1;
                    let i = self.expression()?;
                    self.expect("]", "after an index")?;
                    e = self.expr_node(ExprKind::Index(e, i), start);
                }
                Some(".") => {
                    self.pos += 1;
                    let name = self.ident("a member name or a swizzle")?;
                    if self.toks[name as usize].text == "length" && self.peek() == Some("(") && self.peek_at(1) == Some(")") {
                        self.pos += 2;
                        e = self.expr_node(ExprKind::Length(e), start);
                    } else {
                        e = self.expr_node(ExprKind::Field { base: e, name }, start);
                    }
                }
                Some("++") => {
                    self.pos += 1;
                    e = self.expr_node(ExprKind::Unary(UnOp::PostInc, e), start);
                }
                Some("--") => {
                    self.pos += 1;
                    e = self.expr_node(ExprKind::Unary(UnOp::PostDec, e), start);
                }
                _ => break,
            }
        }
        Ok(e)
    }

    /// An integer literal above 2³²−1: an error from GLSL 1.30 on (section 4.1.3: "a literal
    /// integer whose bit pattern cannot fit in 32 bits"); before, where the spec has no rule,
    /// Mesa warns and takes its low 32 bits, and so does glsl-run (`print.rs` writes them).
    fn wide_int(&mut self, text: &str, value: u64, span: Span) -> PResult<u64> {
        if self.version >= 130 {
            return Err((span, format!("integer literal `{text}` does not fit in 32 bits"), "GLSL's integers are 32 bits".to_string()));
        }
        let low = value & u64::from(u32::MAX);
        let shown = low as u32 as i32;
        self.diags.push(
            Diagnostic::warning(format!(
                "integer literal `{text}` does not fit in 32 bits: its low 32 bits are taken ({shown}), as Mesa does before GLSL 1.30"
            ))
            .at(self.file, span, "more than 32 bits"),
        );
        Ok(low)
    }

    fn primary(&mut self) -> PResult<ExprId> {
        let start = self.pos;
        let Some(t) = self.tok(self.pos) else { return self.fail("expected an expression, found the end of the body", "expected an expression") };
        let t = *t;
        match t.kind {
            Kind::Int => {
                self.pos += 1;
                let (value, unsigned) = crate::lex::int_literal(t.text).map_err(|m| (t.span, m.to_string(), "this literal".to_string()))?;
                let value = if value > u64::from(u32::MAX) { self.wide_int(t.text, value, t.span)? } else { value };
                Ok(self.expr_node(ExprKind::Int { value, unsigned }, start))
            }
            Kind::Float => {
                self.pos += 1;
                let (value, double) = float_value(t.text).ok_or_else(|| (t.span, format!("`{}` is not a number", t.text), "this literal".to_string()))?;
                Ok(self.expr_node(ExprKind::Float { value, double }, start))
            }
            Kind::Punct if t.text == "(" => {
                self.pos += 1;
                let e = self.expression()?;
                self.expect(")", "to close `(`")?;
                // The parentheses are part of the expression's span and tokens.
                let span = self.span_from(start);
                self.ast.exprs[e as usize].span = span;
                self.ast.exprs[e as usize].toks = (start as u32, self.pos as u32);
                Ok(e)
            }
            Kind::Punct => self.fail(format!("expected an expression, found `{}`", t.text), "expected an expression"),
            Kind::Ident => {
                match t.text {
                    "true" | "false" => {
                        self.pos += 1;
                        return Ok(self.expr_node(ExprKind::Bool(t.text == "true"), start));
                    }
                    _ => {}
                }
                // A constructor: a type keyword or struct name, maybe with `[N]`, then `(`.
                if self.is_type_at(self.pos) {
                    let ty = self.type_spec()?;
                    if self.peek() != Some("(") {
                        return Err((
                            ty.span,
                            format!("expected `(` after the type `{}` in an expression", t.text),
                            "a constructor needs its arguments".into(),
                        ));
                    }
                    self.ast.types.push(ty);
                    let callee = Callee::Type((self.ast.types.len() - 1) as u32);
                    let args = self.arguments()?;
                    return Ok(self.expr_node(ExprKind::Call { callee, args }, start));
                }
                self.pos += 1;
                if self.peek() == Some("(") {
                    let args = self.arguments()?;
                    return Ok(self.expr_node(ExprKind::Call { callee: Callee::Name(start as TokId), args }, start));
                }
                Ok(self.expr_node(ExprKind::Ident(start as TokId), start))
            }
        }
    }

    /// `( a, b, c )`, `()` and `(void)`.
    fn arguments(&mut self) -> PResult<List> {
        self.expect("(", "")?;
        let mark = self.scratch.len();
        if self.peek() == Some("void") && self.peek_at(1) == Some(")") {
            self.pos += 1;
        }
        if !self.eat(")") {
            loop {
                let a = self.assignment()?;
                self.scratch.push(a);
                if self.eat(")") {
                    break;
                }
                if !self.eat(",") {
                    let e = self.fail(format!("expected `,` or `)` in the arguments, found {}", self.found()), "expected `,` or `)`");
                    self.scratch.truncate(mark);
                    return e;
                }
            }
        }
        let list = self.ast.push_list(&self.scratch[mark..]);
        self.scratch.truncate(mark);
        Ok(list)
    }
}

/// A floating-point literal's value, and whether it is a double (`lf`).
pub(crate) fn float_value(text: &str) -> Option<(f64, bool)> {
    let (body, double) = if let Some(b) = text.strip_suffix("lf").or_else(|| text.strip_suffix("LF")) {
        (b, true)
    } else if let Some(b) = text.strip_suffix(['f', 'F']) {
        (b, false)
    } else {
        (text, false)
    };
    body.parse::<f64>().ok().map(|v| (v, double))
}
