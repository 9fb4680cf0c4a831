//! The syntax of a stage's function bodies and of the expressions of its global declarations:
//! statements and expressions in flat arenas (`Ast::exprs`, `Ast::stmts`), children by index,
//! every node with the span of the user's text it was parsed from.
//!
//! Nodes are small and `Copy`: names are token indices into the stage's token list (the text is
//! the token's), lists of children are ranges of `Ast::lists`. A stage's whole syntax is a few
//! vectors, built in one pass and freed in one piece.

use crate::source::Span;

pub(crate) type ExprId = u32;
pub(crate) type StmtId = u32;
/// Index of a token in the stage's token list (an identifier's name is its text).
pub(crate) type TokId = u32;

/// A range of `Ast::lists`: the ids of a node's children.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct List {
    pub start: u32,
    pub len: u32,
}

impl List {
    pub fn range(self) -> std::ops::Range<usize> {
        self.start as usize..(self.start + self.len) as usize
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Mod,
    Shl,
    Shr,
    Lt,
    Gt,
    Le,
    Ge,
    Eq,
    Ne,
    BitAnd,
    BitXor,
    BitOr,
    And,
    Xor,
    Or,
}

impl BinOp {
    /// As GLSL writes it.
    pub fn text(self) -> &'static str {
        match self {
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::Mul => "*",
            BinOp::Div => "/",
            BinOp::Mod => "%",
            BinOp::Shl => "<<",
            BinOp::Shr => ">>",
            BinOp::Lt => "<",
            BinOp::Gt => ">",
            BinOp::Le => "<=",
            BinOp::Ge => ">=",
            BinOp::Eq => "==",
            BinOp::Ne => "!=",
            BinOp::BitAnd => "&",
            BinOp::BitXor => "^",
            BinOp::BitOr => "|",
            BinOp::And => "&&",
            BinOp::Xor => "^^",
            BinOp::Or => "||",
        }
    }

    /// Binding strength (higher binds tighter), GLSL's table of precedence.
    pub fn precedence(self) -> u8 {
        match self {
            BinOp::Or => 1,
            BinOp::Xor => 2,
            BinOp::And => 3,
            BinOp::BitOr => 4,
            BinOp::BitXor => 5,
            BinOp::BitAnd => 6,
            BinOp::Eq | BinOp::Ne => 7,
            BinOp::Lt | BinOp::Gt | BinOp::Le | BinOp::Ge => 8,
            BinOp::Shl | BinOp::Shr => 9,
            BinOp::Add | BinOp::Sub => 10,
            BinOp::Mul | BinOp::Div | BinOp::Mod => 11,
        }
    }

    /// The binary operator a punctuator stands for.
    pub fn from_text(t: &str) -> Option<BinOp> {
        Some(match t {
            "+" => BinOp::Add,
            "-" => BinOp::Sub,
            "*" => BinOp::Mul,
            "/" => BinOp::Div,
            "%" => BinOp::Mod,
            "<<" => BinOp::Shl,
            ">>" => BinOp::Shr,
            "<" => BinOp::Lt,
            ">" => BinOp::Gt,
            "<=" => BinOp::Le,
            ">=" => BinOp::Ge,
            "==" => BinOp::Eq,
            "!=" => BinOp::Ne,
            "&" => BinOp::BitAnd,
            "^" => BinOp::BitXor,
            "|" => BinOp::BitOr,
            "&&" => BinOp::And,
            "^^" => BinOp::Xor,
            "||" => BinOp::Or,
            _ => return None,
        })
    }

    /// The operator of a compound assignment (`+=` → `+`).
    pub fn from_assign(t: &str) -> Option<Option<BinOp>> {
        Some(match t {
            "=" => None,
            "+=" => Some(BinOp::Add),
            "-=" => Some(BinOp::Sub),
            "*=" => Some(BinOp::Mul),
            "/=" => Some(BinOp::Div),
            "%=" => Some(BinOp::Mod),
            "<<=" => Some(BinOp::Shl),
            ">>=" => Some(BinOp::Shr),
            "&=" => Some(BinOp::BitAnd),
            "^=" => Some(BinOp::BitXor),
            "|=" => Some(BinOp::BitOr),
            _ => return None,
        })
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum UnOp {
    Neg,
    Plus,
    Not,
    BitNot,
    PreInc,
    PreDec,
    PostInc,
    PostDec,
}

impl UnOp {
    pub fn text(self) -> &'static str {
        match self {
            UnOp::Neg => "-",
            UnOp::Plus => "+",
            UnOp::Not => "!",
            UnOp::BitNot => "~",
            UnOp::PreInc | UnOp::PostInc => "++",
            UnOp::PreDec | UnOp::PostDec => "--",
        }
    }

    pub fn is_step(self) -> bool {
        matches!(self, UnOp::PreInc | UnOp::PreDec | UnOp::PostInc | UnOp::PostDec)
    }
}

/// What a call calls: a name (a user or built-in function, or a struct's constructor), or a
/// type written as a constructor (`vec3(...)`, `float[3](...)`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Callee {
    Name(TokId),
    Type(u32),
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum ExprKind {
    /// A variable, constant or parameter.
    Ident(TokId),
    /// An integer literal: its value as written (32 bits kept by the analysis), and whether it
    /// has the `u` suffix.
    Int {
        value: u64,
        unsigned: bool,
    },
    /// A floating-point literal; `double` for the `lf` suffix.
    Float {
        value: f64,
        double: bool,
    },
    Bool(bool),
    Unary(UnOp, ExprId),
    Binary(BinOp, ExprId, ExprId),
    /// `lhs = rhs`, `lhs op= rhs`.
    Assign {
        op: Option<BinOp>,
        lhs: ExprId,
        rhs: ExprId,
    },
    Ternary(ExprId, ExprId, ExprId),
    Comma(ExprId, ExprId),
    Call {
        callee: Callee,
        args: List,
    },
    Index(ExprId, ExprId),
    /// `.name`: a struct member or a swizzle.
    Field {
        base: ExprId,
        name: TokId,
    },
    /// `a.length()`.
    Length(ExprId),
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Expr {
    pub kind: ExprKind,
    pub span: Span,
    /// Its tokens (indices into the stage's token list, end exclusive), parentheses included.
    pub toks: (u32, u32),
}

/// The base of a type specifier.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum TypeBase {
    /// A type keyword (`float`, `vec3`, `sampler2D`): the token.
    Keyword(TokId),
    /// A struct's name.
    Named(TokId),
    /// A struct declared here (`struct S { ... } s;`): its index in `Ast::structs`.
    Struct(u32),
}

/// A type as written: base, precision, array dimensions after the type (`float[3]`); `None`
/// for `[]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct TypeSpec {
    pub base: TypeBase,
    /// Dimensions, outermost first: a range of `Ast::dims`.
    pub dims: List,
    pub span: Span,
    /// Its tokens (end exclusive).
    pub toks: (u32, u32),
}

/// A struct declared in a function body or inline in a declaration.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct StructDecl {
    pub name: Option<TokId>,
    /// (type, name, dimensions after the name) per member.
    pub members: Vec<(TypeSpec, TokId, List)>,
    pub span: Span,
}

/// One name a declaration declares.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct VarDecl {
    pub name: TokId,
    /// Dimensions after the name (`a[3]`), a range of `Ast::dims`.
    pub dims: List,
    pub init: Option<ExprId>,
    pub span: Span,
}

/// A local declaration: `const highp vec3 a = x, b[2];`.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Decl {
    pub is_const: bool,
    pub ty: TypeSpec,
    /// Most declarations declare one name: held inline.
    pub vars: smallvec::SmallVec<[VarDecl; 1]>,
    pub span: Span,
}

/// The condition of a `while` or `for`: an expression, or a declaration
/// (`while (bool b = f())`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Cond {
    Expr(ExprId),
    Decl { ty: TypeSpec, name: TokId, init: ExprId, span: Span },
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum StmtKind {
    Expr(ExprId),
    /// A declaration: its index in `Ast::decls`.
    Decl(u32),
    Block(List),
    If {
        cond: ExprId,
        then: StmtId,
        els: Option<StmtId>,
    },
    /// The body's statements in order, `case`/`default` labels among them.
    Switch {
        selector: ExprId,
        body: List,
    },
    Case(ExprId),
    Default,
    While {
        cond: Cond,
        body: StmtId,
    },
    DoWhile {
        body: StmtId,
        cond: ExprId,
    },
    For {
        init: Option<StmtId>,
        cond: Option<Cond>,
        step: Option<ExprId>,
        body: StmtId,
    },
    Break,
    Continue,
    Discard,
    Return(Option<ExprId>),
    /// `;`, and `precision highp float;` (no effect here).
    Empty,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Stmt {
    pub kind: StmtKind,
    pub span: Span,
    /// Its tokens (end exclusive).
    pub toks: (u32, u32),
}

/// The syntax of one stage.
#[derive(Clone, Debug, Default)]
pub(crate) struct Ast {
    pub exprs: Vec<Expr>,
    pub stmts: Vec<Stmt>,
    /// Children of lists (call arguments, block statements), by range.
    pub lists: Vec<u32>,
    /// Array dimensions of type specifiers and declarators (`None`: `[]`), by range.
    pub dims: Vec<Option<ExprId>>,
    pub types: Vec<TypeSpec>,
    pub decls: Vec<Decl>,
    pub structs: Vec<StructDecl>,
}

impl Ast {
    pub fn expr(&self, id: ExprId) -> &Expr {
        &self.exprs[id as usize]
    }

    pub fn stmt(&self, id: StmtId) -> &Stmt {
        &self.stmts[id as usize]
    }

    pub fn list(&self, l: List) -> &[u32] {
        &self.lists[l.range()]
    }

    pub fn dims(&self, l: List) -> &[Option<ExprId>] {
        &self.dims[l.range()]
    }

    /// An empty syntax with room for the nodes of a stage of `tokens` tokens (measured on the
    /// lecture programs: about one expression per two tokens), so that the arenas rarely grow.
    pub fn with_capacity(tokens: usize) -> Ast {
        Ast {
            exprs: Vec::with_capacity(tokens / 2 + 8),
            stmts: Vec::with_capacity(tokens / 6 + 8),
            lists: Vec::with_capacity(tokens / 4 + 8),
            dims: Vec::new(),
            types: Vec::with_capacity(tokens / 16 + 4),
            decls: Vec::with_capacity(tokens / 16 + 4),
            structs: Vec::new(),
        }
    }

    pub fn push_expr(&mut self, kind: ExprKind, span: Span, toks: (u32, u32)) -> ExprId {
        self.exprs.push(Expr { kind, span, toks });
        (self.exprs.len() - 1) as ExprId
    }

    pub fn push_stmt(&mut self, kind: StmtKind, span: Span, toks: (u32, u32)) -> StmtId {
        self.stmts.push(Stmt { kind, span, toks });
        (self.stmts.len() - 1) as StmtId
    }

    /// Appends `items` as one list.
    pub fn push_list(&mut self, items: &[u32]) -> List {
        let start = self.lists.len() as u32;
        self.lists.extend_from_slice(items);
        List { start, len: items.len() as u32 }
    }

    pub fn push_dims(&mut self, items: &[Option<ExprId>]) -> List {
        let start = self.dims.len() as u32;
        self.dims.extend_from_slice(items);
        List { start, len: items.len() as u32 }
    }
}
