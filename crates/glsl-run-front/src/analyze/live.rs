//! Which globals a stage's outputs depend on: the activity OpenGL gives uniforms.
//!
//! A GL linker reports a uniform as active only when, after its optimiser has removed what
//! cannot reach an output, some code still reads it (GL 4.6 section 7.3.1: "a uniform is
//! considered active if it is determined by the compiler and linker that the uniform will
//! actually be accessed when the executable code is executed"). Mesa removes a vertex output
//! that the fragment shader never reads, then everything that only computed it; a uniform that
//! only that computation read is inactive: `glGetUniformLocation` returns -1 and piglit's
//! `uniform` command fails.
//!
//! This is a dependence analysis on the checked AST: every write (an assignment, `++`, a
//! declaration's initializer, an `out` argument, a `return`) records which values it read,
//! including the conditions it is under; from the stage's outputs (and every `discard`),
//! everything they depend on is live. It is flow-insensitive and, where unsure, keeps more
//! alive than Mesa would (a condition around a `break`/`return` is live with its function),
//! never less: a uniform it calls inactive cannot change the picture.

use super::StageSrc;
use super::builtins::Sig;
use super::check::{Dir, Ref};
use crate::ast::{Callee, Cond, ExprId, ExprKind, StmtId, StmtKind, UnOp};
use crate::parse::{Item, Storage};
use crate::source::Stage;
use rustc_hash::{FxHashMap as HashMap, FxHashSet as HashSet};

/// A value the analysis follows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Value<'a> {
    /// A global variable or a built-in, by name.
    Global(&'a str),
    Local(u32),
    /// Parameter `k` of the function at item `i`.
    Param(u32, u16),
    /// What the function at item `i` returns.
    Returned(u32),
    /// Whether the function at item `i` runs at all (the conditions around its calls).
    Called(u32),
    /// The value of a site of the NaN/infinity check (`nonfinite.rs`), by expression.
    Site(ExprId),
}

/// A value's dense number in the graph. The checker's locals are numbered as the checker
/// numbers them, then comes what always counts (`discard`, the stores the analysis cannot
/// follow: [`Graph::effect`]), and every other value gets the next free
/// number the first time it is seen (the condition around a block of statements, which has
/// no other name, gets a fresh one). Edges and the live set are then plain vectors: a value
/// is hashed once, where it is named, never again per edge.
type Id = u32;

/// What an expression's value is computed from: most have a few sources.
type Values = smallvec::SmallVec<[Id; 4]>;

/// What the stage's outputs are.
pub(crate) enum Outputs<'x> {
    /// Every output counts (the fragment stage; a vertex stage translated alone).
    All,
    /// A vertex stage whose fragment stage reads these inputs (user names and `gl_*`
    /// built-in varyings by their fragment-stage names): other outputs are dropped, as GL
    /// drops them. Outputs in blocks or with a `location` always count.
    ReadByFragment(&'x HashSet<&'x str>),
}

/// What the analysis finds in a stage.
pub(crate) struct Liveness<'s> {
    /// The globals and built-ins (by name) the stage's outputs depend on.
    pub live: HashSet<&'s str>,
    /// The globals and built-ins some reachable code (or an initializer) writes.
    pub written: HashSet<&'s str>,
}

/// The liveness of the stage's globals; `None` when the stage was not fully checked (an
/// error elsewhere), where nothing can be dropped.
pub(crate) fn liveness<'s>(src: &'s StageSrc<'_>, outputs: &Outputs<'_>) -> Option<Liveness<'s>> {
    let (graph, live) = live_values(src, outputs, &[])?;
    let mut written: HashSet<&'s str> = HashSet::with_capacity_and_hasher(graph.globals.len(), Default::default());
    let mut live_globals: HashSet<&'s str> = HashSet::with_capacity_and_hasher(graph.globals.len(), Default::default());
    for &(name, id) in &graph.globals {
        if graph.is_target(id) {
            written.insert(name);
        }
        if live[id as usize] {
            live_globals.insert(name);
        }
    }
    Some(Liveness { live: live_globals, written })
}

/// For each of `sites` (expressions of the stage), whether its value can reach one of the
/// stage's outputs (every output counts); all true when the stage was not fully checked.
pub(crate) fn reaching_sites(src: &StageSrc<'_>, sites: &[ExprId]) -> Vec<bool> {
    match live_values(src, &Outputs::All, sites) {
        // A site no edge names was never reached by the walk: it cannot be live.
        Some((graph, live)) => sites.iter().map(|&e| graph.ids.get(&Value::Site(e)).is_some_and(|&id| live[id as usize])).collect(),
        None => vec![true; sites.len()],
    }
}

/// The dependence graph of the stage (sites as values of their own) and, by id, whether the
/// outputs depend on each value.
fn live_values<'s>(src: &'s StageSrc<'_>, outputs: &Outputs<'_>, sites: &[ExprId]) -> Option<(Graph<'s, 's>, Vec<bool>)> {
    let ast = &src.parsed.ast;
    if src.checked.refs.len() < ast.exprs.len() {
        return None;
    }
    let main = src.parsed.items.iter().position(|i| matches!(i, Item::Function { name, block: Some(_), .. } if name == "main"))? as u32;
    let locals = src.checked.locals.len() as Id;
    let mut graph = Graph {
        src,
        edges: Vec::with_capacity(ast.exprs.len()),
        next_id: locals + 1,
        locals,
        ids: HashMap::default(),
        globals: Vec::new(),
        function: main,
        control: 0,
        called: vec![main],
        called_set: HashSet::default(),
        definitions: HashMap::default(),
        sites: sites.iter().copied().collect(),
        first: Vec::new(),
    };
    graph.control = graph.id(Value::Called(main));
    graph.called_set.insert(main);
    // Global initializers that are not constant run before `main`.
    for item in &src.parsed.items {
        if let Item::Var { quals, decls, .. } = item
            && quals.storage() != Some(Storage::Uniform)
        {
            for d in decls {
                if let Some(init) = d.init_expr {
                    let read = graph.read(init);
                    let target = graph.id(Value::Global(d.name.as_str()));
                    graph.depend(target, read);
                }
            }
        }
    }
    // The functions `main` and those initializers reach, each once (`called` grows as their
    // bodies are walked; a call of a prototype is a call of its definition).
    let mut k = 0;
    while let Some(&f) = graph.called.get(k) {
        k += 1;
        if let Some(Item::Function { block: Some(body), .. }) = src.parsed.items.get(f as usize) {
            graph.function = f;
            graph.control = graph.id(Value::Called(f));
            graph.stmt(*body);
        }
    }
    let mut work = vec![graph.effect()];
    for name in roots(src, outputs) {
        work.push(graph.id(Value::Global(name)));
    }
    // The edges grouped by target (a counting sort): the sources of value `v` are
    // `sources[first[v]..first[v + 1]]`. `first[v]` counts the edges up to and including
    // `v`'s, then each edge placed moves it back by one, to where `v`'s start.
    let count = graph.next_id as usize;
    let mut first = vec![0u32; count + 1];
    for &(target, _) in &graph.edges {
        first[target as usize] += 1;
    }
    for i in 1..=count {
        first[i] += first[i - 1];
    }
    let mut sources = vec![0 as Id; graph.edges.len()];
    for &(target, source) in &graph.edges {
        first[target as usize] -= 1;
        sources[first[target as usize] as usize] = source;
    }
    let mut live = vec![false; count];
    while let Some(v) = work.pop() {
        if std::mem::replace(&mut live[v as usize], true) {
            continue;
        }
        let deps = &sources[first[v as usize] as usize..first[v as usize + 1] as usize];
        work.extend(deps.iter().copied().filter(|&d| !live[d as usize]));
    }
    graph.first = first;
    Some((graph, live))
}

/// The item that defines the function at item `f`: `f` itself, or for a prototype the
/// definition with the same name and parameter types.
fn definition(src: &StageSrc<'_>, f: u32) -> u32 {
    let items = &src.parsed.items;
    let Some(Item::Function { name, params, block: None, .. }) = items.get(f as usize) else { return f };
    items
        .iter()
        .position(|i| {
            matches!(i, Item::Function { name: n, params: p, block: Some(_), .. }
                if n == name && p.len() == params.len() && p.iter().zip(params).all(|(a, b)| a.ty == b.ty))
        })
        .map_or(f, |d| d as u32)
}

/// The names of the stage's outputs that count.
fn roots<'s>(src: &'s StageSrc<'_>, outputs: &Outputs<'_>) -> Vec<&'s str> {
    let mut out: Vec<&'s str> = Vec::new();
    let builtin = |n: &'static str| -> Option<&'s str> { src.builtins_used.get_key_value(n).map(|(k, _)| *k) };
    let fixed: &[&'static str] = match src.stage {
        Stage::Fragment => &["gl_FragColor", "gl_FragData", "gl_FragDepth", "gl_SampleMask"],
        Stage::Vertex => &["gl_Position", "gl_PointSize", "gl_ClipDistance", "gl_ClipVertex"],
    };
    out.extend(fixed.iter().filter_map(|n| builtin(n)));
    if src.stage == Stage::Vertex {
        for (vs_name, fs_name, _) in crate::legacy::VARYINGS {
            let wanted = match outputs {
                Outputs::All => true,
                Outputs::ReadByFragment(read) => read.contains(fs_name),
            };
            if wanted && let Some(n) = builtin(vs_name) {
                out.push(n);
            }
        }
    }
    let is_output = |storage: Option<Storage>| match src.stage {
        Stage::Fragment => storage == Some(Storage::Out),
        Stage::Vertex => matches!(storage, Some(Storage::Out | Storage::Varying)),
    };
    for item in &src.parsed.items {
        match item {
            Item::Var { quals, decls, .. } if is_output(quals.storage()) => {
                for d in decls {
                    let counts = match outputs {
                        Outputs::All => true,
                        Outputs::ReadByFragment(read) => read.contains(d.name.as_str()) || quals.layout("location").is_some(),
                    };
                    if counts {
                        out.push(d.name.as_str());
                    }
                }
            }
            Item::Block { quals, members, instance, .. } if is_output(quals.storage()) => match instance {
                Some(i) => out.push(i.name.as_str()),
                None => out.extend(members.iter().map(|m| m.name.as_str())),
            },
            _ => {}
        }
    }
    out
}

struct Graph<'s, 'a> {
    src: &'s StageSrc<'a>,
    /// `(target, source)`: each write adds what it read and its control.
    edges: Vec<(Id, Id)>,
    /// The number the next new value gets.
    next_id: Id,
    /// How many locals the checker numbered (ids below are locals).
    locals: Id,
    /// The ids of the values other than locals and conditions, found once each.
    ids: HashMap<Value<'s>, Id>,
    /// The globals and built-ins named so far, with their ids.
    globals: Vec<(&'s str, Id)>,
    function: u32,
    /// The condition the statements being walked run under.
    control: Id,
    /// Function items called so far (definitions), `main` first.
    called: Vec<u32>,
    called_set: HashSet<u32>,
    /// `definition` of each function item called, found once.
    definitions: HashMap<u32, u32>,
    /// Sites of the NaN/infinity check, followed as values of their own.
    sites: HashSet<ExprId>,
    /// By id, where the value's sources start in the edges grouped by target (filled after
    /// the walk; one more entry than there are ids).
    first: Vec<u32>,
}

impl<'s, 'a> Graph<'s, 'a> {
    fn text(&self, t: u32) -> &'s str {
        self.src.toks.get(t as usize).map_or("", |t| t.text)
    }

    /// Whether some write has value `id` as its target (after the walk).
    fn is_target(&self, id: Id) -> bool {
        self.first[id as usize + 1] > self.first[id as usize]
    }

    /// The id of `discard`'s effect (and of the stores the analysis cannot follow).
    fn effect(&self) -> Id {
        self.locals
    }

    /// A new id, for a value no other place names.
    fn fresh(&mut self) -> Id {
        let id = self.next_id;
        self.next_id += 1;
        id
    }

    /// The id of `v`.
    fn id(&mut self, v: Value<'s>) -> Id {
        match v {
            Value::Local(i) if i < self.locals => i,
            _ => {
                if let Some(&id) = self.ids.get(&v) {
                    return id;
                }
                let id = self.fresh();
                self.ids.insert(v, id);
                if let Value::Global(name) = v {
                    self.globals.push((name, id));
                }
                id
            }
        }
    }

    fn depend(&mut self, target: Id, read: Values) {
        self.edges.reserve(read.len() + 1);
        self.edges.extend(read.into_iter().map(|r| (target, r)));
        self.edges.push((target, self.control));
    }

    /// Runs `f` under a new condition computed from `read` (and the current condition).
    fn under(&mut self, read: Values, f: impl FnOnce(&mut Self)) {
        let control = self.fresh();
        self.depend(control, read);
        let outer = std::mem::replace(&mut self.control, control);
        f(self);
        self.control = outer;
    }

    fn stmt(&mut self, s: StmtId) {
        let ast = &self.src.parsed.ast;
        let checked = &self.src.checked;
        let stmt = *ast.stmt(s);
        match stmt.kind {
            StmtKind::Expr(e) => {
                self.read(e);
            }
            StmtKind::Decl(d) => {
                let first = checked.decl_locals.get(d as usize).copied().unwrap_or(0);
                let Some(decl) = ast.decls.get(d as usize) else { return };
                for (k, v) in decl.vars.iter().enumerate() {
                    if let Some(init) = v.init {
                        let read = self.read(init);
                        let target = self.id(Value::Local(first + k as u32));
                        self.depend(target, read);
                    }
                }
            }
            StmtKind::Block(list) => {
                for &child in ast.list(list) {
                    self.stmt(child);
                }
            }
            StmtKind::If { cond, then, els } => {
                let read = self.read(cond);
                self.under(read, |g| {
                    g.stmt(then);
                    if let Some(e) = els {
                        g.stmt(e);
                    }
                });
            }
            StmtKind::Switch { selector, body } => {
                let read = self.read(selector);
                self.under(read, |g| {
                    for &child in ast.list(body) {
                        g.stmt(child);
                    }
                });
            }
            StmtKind::Case(_) | StmtKind::Default | StmtKind::Empty => {}
            StmtKind::While { cond, body } => {
                let read = self.cond(s, cond);
                self.under(read, |g| g.stmt(body));
            }
            StmtKind::DoWhile { body, cond } => {
                let read = self.read(cond);
                self.under(read, |g| g.stmt(body));
            }
            StmtKind::For { init, cond, step, body } => {
                if let Some(i) = init {
                    self.stmt(i);
                }
                let read = cond.map(|c| self.cond(s, c)).unwrap_or_default();
                self.under(read, |g| {
                    if let Some(st) = step {
                        g.read(st);
                    }
                    g.stmt(body);
                });
            }
            StmtKind::Break | StmtKind::Continue => {
                // Whether the rest of the loop runs depends on the conditions around it.
                let control = self.control;
                let called = self.id(Value::Called(self.function));
                self.depend(called, smallvec::smallvec![control]);
            }
            StmtKind::Discard => {
                let control = self.control;
                let effect = self.effect();
                self.depend(effect, smallvec::smallvec![control]);
            }
            StmtKind::Return(value) => {
                let read = value.map(|e| self.read(e)).unwrap_or_default();
                let returned = self.id(Value::Returned(self.function));
                self.depend(returned, read);
                let control = self.control;
                let called = self.id(Value::Called(self.function));
                self.depend(called, smallvec::smallvec![control]);
            }
        }
    }

    /// A loop condition: an expression, or a declaration whose value is the condition.
    fn cond(&mut self, s: StmtId, cond: Cond) -> Values {
        match cond {
            Cond::Expr(e) => self.read(e),
            Cond::Decl { init, .. } => {
                let read = self.read(init);
                match self.src.checked.cond_locals.get(&s) {
                    Some(&local) => {
                        let local = self.id(Value::Local(local));
                        self.depend(local, read);
                        smallvec::smallvec![local]
                    }
                    None => read,
                }
            }
        }
    }

    fn ident(&mut self, e: ExprId, t: u32) -> Option<Id> {
        let v = match self.src.checked.reference(e) {
            Ref::Local(i) => Value::Local(i),
            Ref::Param(k) => Value::Param(self.function, k),
            Ref::Global | Ref::Builtin => Value::Global(self.text(t)),
            _ => return None,
        };
        Some(self.id(v))
    }

    /// The variable an l-value stores to, and what its indices read.
    fn place(&mut self, e: ExprId) -> (Id, Values) {
        let kind = self.src.parsed.ast.expr(e).kind;
        match kind {
            ExprKind::Ident(t) => (self.ident(e, t).unwrap_or(self.effect()), Values::new()),
            ExprKind::Index(base, index) => {
                let (target, mut read) = self.place(base);
                read.extend(self.read(index));
                (target, read)
            }
            ExprKind::Field { base, .. } => self.place(base),
            // Not an l-value the checker allowed: whatever it is, it counts.
            _ => {
                let read = self.read(e);
                (self.effect(), read)
            }
        }
    }

    fn store(&mut self, lhs: ExprId, mut read: Values, reads_itself: bool) -> Id {
        let (target, index_read) = self.place(lhs);
        read.extend(index_read);
        if reads_itself {
            read.push(target);
        }
        self.depend(target, read);
        target
    }

    /// What the value of `e` is computed from; the writes inside it are recorded.
    fn read(&mut self, e: ExprId) -> Values {
        if self.sites.is_empty() || !self.sites.contains(&e) {
            return self.read_value(e);
        }
        let site = self.id(Value::Site(e));
        if let ExprKind::Assign { lhs, rhs, .. } = self.src.parsed.ast.expr(e).kind {
            // `a /= b`: the site reads `b` and `a`, and is stored into `a`.
            let read = self.read(rhs);
            self.depend(site, read);
            let target = self.store(lhs, smallvec::smallvec![site], true);
            return smallvec::smallvec![target];
        }
        let read = self.read_value(e);
        self.depend(site, read);
        smallvec::smallvec![site]
    }

    fn read_value(&mut self, e: ExprId) -> Values {
        let ast = &self.src.parsed.ast;
        let kind = ast.expr(e).kind;
        match kind {
            ExprKind::Ident(t) => self.ident(e, t).into_iter().collect(),
            ExprKind::Int { .. } | ExprKind::Float { .. } | ExprKind::Bool(_) | ExprKind::Length(_) => Values::new(),
            ExprKind::Unary(op, x) if op.is_step() => {
                let target = self.store(x, Values::new(), true);
                smallvec::smallvec![target]
            }
            ExprKind::Unary(UnOp::Neg | UnOp::Plus | UnOp::Not | UnOp::BitNot | _, x) => self.read(x),
            ExprKind::Binary(op, a, b) => {
                let mut read = self.read(a);
                if matches!(op, crate::ast::BinOp::And | crate::ast::BinOp::Or) {
                    // The right side runs only for some values of the left.
                    let mut right = Values::new();
                    self.under(read.clone(), |g| right = g.read(b));
                    read.extend(right);
                } else {
                    read.extend(self.read(b));
                }
                read
            }
            ExprKind::Assign { op, lhs, rhs } => {
                let read = self.read(rhs);
                let target = self.store(lhs, read, op.is_some());
                smallvec::smallvec![target]
            }
            ExprKind::Ternary(c, a, b) => {
                let mut read = self.read(c);
                let mut arms = Values::new();
                self.under(read.clone(), |g| {
                    arms = g.read(a);
                    arms.extend(g.read(b));
                });
                read.extend(arms);
                read
            }
            ExprKind::Comma(a, b) => {
                self.read(a);
                self.read(b)
            }
            ExprKind::Index(base, index) => {
                let mut read = self.read(base);
                read.extend(self.read(index));
                read
            }
            ExprKind::Field { base, .. } => self.read(base),
            ExprKind::Call { callee, args } => {
                let args: &[ExprId] = ast.list(args);
                match (callee, self.src.checked.reference(e)) {
                    (Callee::Name(_), Ref::UserCall(f)) => self.user_call(f, args),
                    (Callee::Name(_), Ref::BuiltinCall(sig)) => self.builtin_call(sig, args),
                    _ => args.iter().flat_map(|&a| self.read(a)).collect(),
                }
            }
        }
    }

    fn user_call(&mut self, f: u32, args: &[ExprId]) -> Values {
        let src = self.src;
        let dirs: &[Dir] = src.checked.param_dirs.get(&f).map_or(&[], Vec::as_slice);
        let f = *self.definitions.entry(f).or_insert_with(|| definition(src, f));
        if self.called_set.insert(f) {
            self.called.push(f);
        }
        let control = self.control;
        let called = self.id(Value::Called(f));
        self.edges.push((called, control));
        for (k, &arg) in args.iter().enumerate() {
            let param = self.id(Value::Param(f, k as u16));
            match dirs.get(k).copied().unwrap_or(Dir::In) {
                Dir::In | Dir::ConstIn => {
                    let read = self.read(arg);
                    self.depend(param, read);
                }
                Dir::Out => {
                    self.store(arg, smallvec::smallvec![param], false);
                }
                Dir::InOut => {
                    let read = self.read(arg);
                    self.depend(param, read);
                    self.store(arg, smallvec::smallvec![param], false);
                }
            }
        }
        smallvec::smallvec![self.id(Value::Returned(f))]
    }

    fn builtin_call(&mut self, sig: &Sig, args: &[ExprId]) -> Values {
        let mut read = Values::new();
        for (k, &arg) in args.iter().enumerate() {
            if sig.outs & (1 << k) == 0 {
                read.extend(self.read(arg));
            }
        }
        for (k, &arg) in args.iter().enumerate() {
            if sig.outs & (1 << k) != 0 {
                self.store(arg, read.clone(), false);
            }
        }
        read
    }
}
