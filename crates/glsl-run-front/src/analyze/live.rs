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

/// A value the analysis follows that has no dense number of its own (see [`Graph::other`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Value {
    Local(u32),
    /// Parameter `k` of the function at item `i`, past the parameters it declares.
    Param(u32, u16),
    /// The value of a site of the NaN/infinity check (`nonfinite.rs`), by expression.
    Site(ExprId),
}

/// A value's dense number in the graph. The checker's locals are numbered as the checker
/// numbers them, then comes what always counts (`discard`, the stores the analysis cannot
/// follow: [`Graph::effect`]), and every other value gets the next free number the first time
/// it is seen: a global by its name, what a function returns, whether it runs and its
/// parameters by the function's item (the condition around a block of statements, which has
/// no other name, gets a fresh one). Edges and the live set are then plain vectors.
type Id = u32;

/// No id given yet.
const NONE: Id = Id::MAX;

/// How many names are looked up by a scan of a list before a hash map is built for them:
/// nearly every stage names fewer globals, and a scan of a few is cheaper than hashing.
const SCAN_LIMIT: usize = 24;

/// Names in order, each with a value, found by a scan while there are few.
struct Names<'s, T> {
    list: Vec<(&'s str, T)>,
    /// Position in `list` by name, once `list` is longer than [`SCAN_LIMIT`].
    index: HashMap<&'s str, u32>,
}

impl<'s, T> Names<'s, T> {
    fn with_capacity(n: usize) -> Self {
        Names { list: Vec::with_capacity(n), index: HashMap::default() }
    }

    fn position(&self, name: &str) -> Option<usize> {
        if self.list.len() <= SCAN_LIMIT { self.list.iter().position(|(n, _)| *n == name) } else { self.index.get(name).map(|&k| k as usize) }
    }

    fn push(&mut self, name: &'s str, value: T) {
        self.list.push((name, value));
        if self.list.len() == SCAN_LIMIT + 1 {
            self.index = self.list.iter().enumerate().map(|(k, (n, _))| (*n, k as u32)).collect();
        } else if self.list.len() > SCAN_LIMIT {
            self.index.insert(name, self.list.len() as u32 - 1);
        }
    }
}

/// What the stage's outputs are.
pub(crate) enum Outputs<'x> {
    /// Every output counts (the fragment stage; a vertex stage translated alone).
    All,
    /// A vertex stage whose fragment stage reads the inputs live in this analysis of it (user
    /// names and `gl_*` built-in varyings by their fragment-stage names): other outputs are
    /// dropped, as GL drops them. Outputs in blocks or with a `location` always count.
    ReadByFragment(&'x Liveness<'x>),
}

/// What the analysis finds in a stage: for each global and built-in the stage names, whether
/// its outputs depend on it (live) and whether some reachable code (or an initializer) writes
/// it.
pub(crate) struct Liveness<'s> {
    names: Names<'s, (bool, bool)>,
}

impl Liveness<'_> {
    /// Whether the stage's outputs depend on the global or built-in `name`.
    pub fn is_live(&self, name: &str) -> bool {
        self.names.position(name).is_some_and(|k| self.names.list[k].1.0)
    }

    /// Whether some reachable code (or an initializer) writes the global or built-in `name`.
    pub fn is_written(&self, name: &str) -> bool {
        self.names.position(name).is_some_and(|k| self.names.list[k].1.1)
    }
}

/// The liveness of the stage's globals; `None` when the stage was not fully checked (an
/// error elsewhere), where nothing can be dropped.
pub(crate) fn liveness<'s>(src: &'s StageSrc<'_>, outputs: &Outputs<'_>) -> Option<Liveness<'s>> {
    let (graph, live) = live_values(src, outputs, &[])?;
    // The same names in the same order: the graph's index of them stays true.
    let Names { list, index } = graph.globals;
    let first = graph.first;
    let list = list.into_iter().map(|(name, id)| (name, (live[id as usize], first[id as usize + 1] > first[id as usize]))).collect();
    Some(Liveness { names: Names { list, index } })
}

/// For each of `sites` (expressions of the stage), whether its value can reach one of the
/// stage's outputs (every output counts); all true when the stage was not fully checked.
pub(crate) fn reaching_sites(src: &StageSrc<'_>, sites: &[ExprId]) -> Vec<bool> {
    match live_values(src, &Outputs::All, sites) {
        // A site no edge names was never reached by the walk: it cannot be live.
        Some((graph, live)) => sites.iter().map(|&e| graph.other.get(&Value::Site(e)).is_some_and(|&id| live[id as usize])).collect(),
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
        reads: Vec::with_capacity(32),
        globals: Names::with_capacity(16),
        items: vec![ItemIds::default(); src.parsed.items.len()],
        other: HashMap::default(),
        function: main,
        control: 0,
        called: vec![main],
        sites: sites.iter().copied().collect(),
        first: Vec::new(),
    };
    graph.items[main as usize].is_called = true;
    graph.control = graph.called_id(main);
    // Global initializers that are not constant run before `main`.
    for item in &src.parsed.items {
        if let Item::Var { quals, decls, .. } = item
            && quals.storage() != Some(Storage::Uniform)
        {
            for d in decls {
                if let Some(init) = d.init_expr {
                    let mark = graph.reads.len();
                    graph.read(init);
                    let target = graph.global_id(d.name.as_str());
                    graph.depend_from(target, mark);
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
            graph.control = graph.called_id(f);
            graph.stmt(*body);
        }
    }
    // The read buffer is empty after the walk: it becomes the work list.
    let mut work = std::mem::take(&mut graph.reads);
    work.clear();
    work.push(graph.effect());
    roots(src, outputs, |name| {
        let id = graph.global_id(name);
        work.push(id);
    });
    // The edges grouped by target (a counting sort): the sources of value `v` are
    // `sources[first[v]..first[v + 1]]`. `first[v]` counts the edges up to and including
    // `v`'s, then each edge placed moves it back by one, to where `v`'s start.
    // One buffer holds `first` (`count + 1` entries) and then the sources.
    let count = graph.next_id as usize;
    let mut buffer = vec![0u32; count + 1 + graph.edges.len()];
    let (first, sources) = buffer.split_at_mut(count + 1);
    for &(target, _) in &graph.edges {
        first[target as usize] += 1;
    }
    for i in 1..=count {
        first[i] += first[i - 1];
    }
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
    buffer.truncate(count + 1);
    graph.first = buffer;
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

/// Calls `out` with the name of each of the stage's outputs that count.
fn roots<'s>(src: &'s StageSrc<'_>, outputs: &Outputs<'_>, mut out: impl FnMut(&'s str)) {
    // The built-in outputs the stage uses (a few names: each is matched, none looked up).
    for &name in src.builtins_used.keys() {
        let counts = match src.stage {
            Stage::Fragment => matches!(name, "gl_FragColor" | "gl_FragData" | "gl_FragDepth" | "gl_SampleMask"),
            Stage::Vertex => {
                matches!(name, "gl_Position" | "gl_PointSize" | "gl_ClipDistance" | "gl_ClipVertex")
                    || crate::legacy::VARYINGS.iter().find(|v| v.0 == name).is_some_and(|(_, fs_name, _)| match outputs {
                        Outputs::All => true,
                        Outputs::ReadByFragment(read) => read.is_live(fs_name),
                    })
            }
        };
        if counts {
            out(name);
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
                        Outputs::ReadByFragment(read) => read.is_live(d.name.as_str()) || quals.layout("location").is_some(),
                    };
                    if counts {
                        out(d.name.as_str());
                    }
                }
            }
            Item::Block { quals, members, instance, .. } if is_output(quals.storage()) => match instance {
                Some(i) => out(i.name.as_str()),
                None => members.iter().for_each(|m| out(m.name.as_str())),
            },
            _ => {}
        }
    }
}

/// The ids of what a function item names, given the first time each is seen ([`NONE`] until
/// then), and its definition.
#[derive(Clone, Copy)]
struct ItemIds {
    /// Whether the function at the item runs at all (the conditions around its calls).
    called: Id,
    /// What it returns.
    returned: Id,
    /// Its declared parameters, numbered from this one on.
    params: Id,
    param_count: u16,
    /// `definition` of the item, found once.
    definition: u32,
    /// In [`Graph::called`].
    is_called: bool,
}

impl Default for ItemIds {
    fn default() -> Self {
        ItemIds { called: NONE, returned: NONE, params: NONE, param_count: 0, definition: NONE, is_called: false }
    }
}

struct Graph<'s, 'a> {
    src: &'s StageSrc<'a>,
    /// `(target, source)`: each write adds what it read and its control.
    edges: Vec<(Id, Id)>,
    /// The number the next new value gets.
    next_id: Id,
    /// How many locals the checker numbered (ids below are locals).
    locals: Id,
    /// What the expressions being read are computed from: reading one pushes its sources
    /// here, and whoever asked takes them from where the buffer ended before (one buffer for
    /// the whole walk instead of a small vector per expression).
    reads: Vec<Id>,
    /// The globals and built-ins named so far, with their ids.
    globals: Names<'s, Id>,
    /// By item: the ids of a function's values.
    items: Vec<ItemIds>,
    /// The ids of the rare values without a place of their own (sites, undeclared parameters).
    other: HashMap<Value, Id>,
    function: u32,
    /// The condition the statements being walked run under.
    control: Id,
    /// Function items called so far (definitions), `main` first.
    called: Vec<u32>,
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

    /// The id of a value kept in [`Graph::other`].
    fn other_id(&mut self, v: Value) -> Id {
        if let Some(&id) = self.other.get(&v) {
            return id;
        }
        let id = self.fresh();
        self.other.insert(v, id);
        id
    }

    fn local_id(&mut self, i: u32) -> Id {
        if i < self.locals { i } else { self.other_id(Value::Local(i)) }
    }

    /// The id of the global or built-in `name`.
    fn global_id(&mut self, name: &'s str) -> Id {
        if let Some(k) = self.globals.position(name) {
            return self.globals.list[k].1;
        }
        let id = self.fresh();
        self.globals.push(name, id);
        id
    }

    /// The ids of item `f` (a function item: the checker's calls name only those).
    fn item(&mut self, f: u32) -> &mut ItemIds {
        let f = f as usize;
        if f >= self.items.len() {
            self.items.resize(f + 1, ItemIds::default());
        }
        &mut self.items[f]
    }

    /// The id of "the function at item `f` runs".
    fn called_id(&mut self, f: u32) -> Id {
        self.item_id(f, |ids| &mut ids.called)
    }

    /// The id of what the function at item `f` returns.
    fn returned_id(&mut self, f: u32) -> Id {
        self.item_id(f, |ids| &mut ids.returned)
    }

    /// One of item `f`'s ids, made on first use.
    fn item_id(&mut self, f: u32, slot: fn(&mut ItemIds) -> &mut Id) -> Id {
        let current = *slot(self.item(f));
        if current != NONE {
            return current;
        }
        let id = self.fresh();
        *slot(self.item(f)) = id;
        id
    }

    /// The id of parameter `k` of the function at item `f`.
    fn param_id(&mut self, f: u32, k: u16) -> Id {
        let slot = *self.item(f);
        let (first, count) = if slot.params == NONE {
            let count = match self.src.parsed.items.get(f as usize) {
                Some(Item::Function { params, .. }) => params.len().min(usize::from(u16::MAX)) as u16,
                _ => 0,
            };
            let first = self.next_id;
            self.next_id += Id::from(count);
            let slot = self.item(f);
            slot.params = first;
            slot.param_count = count;
            (first, count)
        } else {
            (slot.params, slot.param_count)
        };
        if k < count { first + Id::from(k) } else { self.other_id(Value::Param(f, k)) }
    }

    /// Adds an edge to `target` from each value read since `mark` (and from the current
    /// condition).
    fn edges_from(&mut self, target: Id, mark: usize) {
        let (edges, reads) = (&mut self.edges, &self.reads);
        edges.reserve(reads.len() - mark + 1);
        edges.extend(reads[mark..].iter().map(|&r| (target, r)));
        edges.push((target, self.control));
    }

    /// [`Graph::edges_from`], then forgets the values read since `mark`.
    fn depend_from(&mut self, target: Id, mark: usize) {
        self.edges_from(target, mark);
        self.reads.truncate(mark);
    }

    /// Runs `f` under a new condition computed from the values read since `mark` (and the
    /// current condition); `keep`: those values stay read (they are part of a value too).
    fn under(&mut self, mark: usize, keep: bool, f: impl FnOnce(&mut Self)) {
        let control = self.fresh();
        if keep {
            self.edges_from(control, mark);
        } else {
            self.depend_from(control, mark);
        }
        let outer = std::mem::replace(&mut self.control, control);
        f(self);
        self.control = outer;
    }

    /// Reads `e` for its effects only.
    fn read_discarded(&mut self, e: ExprId) {
        let mark = self.reads.len();
        self.read(e);
        self.reads.truncate(mark);
    }

    fn stmt(&mut self, s: StmtId) {
        let ast = &self.src.parsed.ast;
        let checked = &self.src.checked;
        let stmt = *ast.stmt(s);
        match stmt.kind {
            StmtKind::Expr(e) => self.read_discarded(e),
            StmtKind::Decl(d) => {
                let first = checked.decl_locals.get(d as usize).copied().unwrap_or(0);
                let Some(decl) = ast.decls.get(d as usize) else { return };
                for (k, v) in decl.vars.iter().enumerate() {
                    if let Some(init) = v.init {
                        let mark = self.reads.len();
                        self.read(init);
                        let target = self.local_id(first + k as u32);
                        self.depend_from(target, mark);
                    }
                }
            }
            StmtKind::Block(list) => {
                for &child in ast.list(list) {
                    self.stmt(child);
                }
            }
            StmtKind::If { cond, then, els } => {
                let mark = self.reads.len();
                self.read(cond);
                self.under(mark, false, |g| {
                    g.stmt(then);
                    if let Some(e) = els {
                        g.stmt(e);
                    }
                });
            }
            StmtKind::Switch { selector, body } => {
                let mark = self.reads.len();
                self.read(selector);
                self.under(mark, false, |g| {
                    for &child in ast.list(body) {
                        g.stmt(child);
                    }
                });
            }
            StmtKind::Case(_) | StmtKind::Default | StmtKind::Empty => {}
            StmtKind::While { cond, body } => {
                let mark = self.reads.len();
                self.cond(s, cond);
                self.under(mark, false, |g| g.stmt(body));
            }
            StmtKind::DoWhile { body, cond } => {
                let mark = self.reads.len();
                self.read(cond);
                self.under(mark, false, |g| g.stmt(body));
            }
            StmtKind::For { init, cond, step, body } => {
                if let Some(i) = init {
                    self.stmt(i);
                }
                let mark = self.reads.len();
                if let Some(c) = cond {
                    self.cond(s, c);
                }
                self.under(mark, false, |g| {
                    if let Some(st) = step {
                        g.read_discarded(st);
                    }
                    g.stmt(body);
                });
            }
            StmtKind::Break | StmtKind::Continue => {
                // Whether the rest of the loop runs depends on the conditions around it.
                let called = self.called_id(self.function);
                self.edges.push((called, self.control));
            }
            StmtKind::Discard => {
                let effect = self.effect();
                self.edges.push((effect, self.control));
            }
            StmtKind::Return(value) => {
                let mark = self.reads.len();
                if let Some(e) = value {
                    self.read(e);
                }
                let returned = self.returned_id(self.function);
                self.depend_from(returned, mark);
                let called = self.called_id(self.function);
                self.edges.push((called, self.control));
            }
        }
    }

    /// A loop condition: an expression, or a declaration whose value is the condition.
    fn cond(&mut self, s: StmtId, cond: Cond) {
        match cond {
            Cond::Expr(e) => self.read(e),
            Cond::Decl { init, .. } => {
                let mark = self.reads.len();
                self.read(init);
                if let Some(&local) = self.src.checked.cond_locals.get(&s) {
                    let local = self.local_id(local);
                    self.depend_from(local, mark);
                    self.reads.push(local);
                }
            }
        }
    }

    fn ident(&mut self, e: ExprId, t: u32) -> Option<Id> {
        Some(match self.src.checked.reference(e) {
            Ref::Local(i) => self.local_id(i),
            Ref::Param(k) => self.param_id(self.function, k),
            Ref::Global | Ref::Builtin => self.global_id(self.text(t)),
            _ => return None,
        })
    }

    /// The variable an l-value stores to; what its indices read is pushed to `reads`.
    fn place(&mut self, e: ExprId) -> Id {
        let kind = self.src.parsed.ast.expr(e).kind;
        match kind {
            ExprKind::Ident(t) => self.ident(e, t).unwrap_or(self.effect()),
            ExprKind::Index(base, index) => {
                let target = self.place(base);
                self.read(index);
                target
            }
            ExprKind::Field { base, .. } => self.place(base),
            // Not an l-value the checker allowed: whatever it is, it counts.
            _ => {
                self.read(e);
                self.effect()
            }
        }
    }

    /// Stores the values read since `mark` into `lhs` (and, `reads_itself`, its old value);
    /// returns the variable stored to.
    fn store(&mut self, lhs: ExprId, mark: usize, reads_itself: bool) -> Id {
        let target = self.place(lhs);
        if reads_itself {
            self.reads.push(target);
        }
        self.depend_from(target, mark);
        target
    }

    /// Pushes to `reads` what the value of `e` is computed from; the writes inside it are
    /// recorded.
    fn read(&mut self, e: ExprId) {
        if self.sites.is_empty() || !self.sites.contains(&e) {
            return self.read_value(e);
        }
        let site = self.other_id(Value::Site(e));
        let mark = self.reads.len();
        if let ExprKind::Assign { lhs, rhs, .. } = self.src.parsed.ast.expr(e).kind {
            // `a /= b`: the site reads `b` and `a`, and is stored into `a`.
            self.read(rhs);
            self.depend_from(site, mark);
            self.reads.push(site);
            let target = self.store(lhs, mark, true);
            self.reads.push(target);
            return;
        }
        self.read_value(e);
        self.depend_from(site, mark);
        self.reads.push(site);
    }

    fn read_value(&mut self, e: ExprId) {
        let ast = &self.src.parsed.ast;
        let kind = ast.expr(e).kind;
        match kind {
            ExprKind::Ident(t) => {
                if let Some(id) = self.ident(e, t) {
                    self.reads.push(id);
                }
            }
            ExprKind::Int { .. } | ExprKind::Float { .. } | ExprKind::Bool(_) | ExprKind::Length(_) => {}
            ExprKind::Unary(op, x) if op.is_step() => {
                let mark = self.reads.len();
                let target = self.store(x, mark, true);
                self.reads.push(target);
            }
            ExprKind::Unary(UnOp::Neg | UnOp::Plus | UnOp::Not | UnOp::BitNot | _, x) => self.read(x),
            ExprKind::Binary(op, a, b) => {
                let mark = self.reads.len();
                self.read(a);
                if matches!(op, crate::ast::BinOp::And | crate::ast::BinOp::Or) {
                    // The right side runs only for some values of the left.
                    self.under(mark, true, |g| g.read(b));
                } else {
                    self.read(b);
                }
            }
            ExprKind::Assign { op, lhs, rhs } => {
                let mark = self.reads.len();
                self.read(rhs);
                let target = self.store(lhs, mark, op.is_some());
                self.reads.push(target);
            }
            ExprKind::Ternary(c, a, b) => {
                let mark = self.reads.len();
                self.read(c);
                self.under(mark, true, |g| {
                    g.read(a);
                    g.read(b);
                });
            }
            ExprKind::Comma(a, b) => {
                self.read_discarded(a);
                self.read(b);
            }
            ExprKind::Index(base, index) => {
                self.read(base);
                self.read(index);
            }
            ExprKind::Field { base, .. } => self.read(base),
            ExprKind::Call { callee, args } => {
                let args: &[ExprId] = ast.list(args);
                match (callee, self.src.checked.reference(e)) {
                    (Callee::Name(_), Ref::UserCall(f)) => self.user_call(f, args),
                    (Callee::Name(_), Ref::BuiltinCall(sig)) => self.builtin_call(sig, args),
                    _ => {
                        for &a in args {
                            self.read(a);
                        }
                    }
                }
            }
        }
    }

    fn user_call(&mut self, f: u32, args: &[ExprId]) {
        let src = self.src;
        let dirs: &[Dir] = src.checked.param_dirs.get(&f).map_or(&[], Vec::as_slice);
        let f = match self.item(f).definition {
            NONE => {
                let d = definition(src, f);
                self.item(f).definition = d;
                d
            }
            d => d,
        };
        if !std::mem::replace(&mut self.item(f).is_called, true) {
            self.called.push(f);
        }
        let called = self.called_id(f);
        self.edges.push((called, self.control));
        for (k, &arg) in args.iter().enumerate() {
            let param = self.param_id(f, k as u16);
            let mark = self.reads.len();
            match dirs.get(k).copied().unwrap_or(Dir::In) {
                Dir::In | Dir::ConstIn => {
                    self.read(arg);
                    self.depend_from(param, mark);
                }
                Dir::Out => {
                    self.reads.push(param);
                    self.store(arg, mark, false);
                }
                Dir::InOut => {
                    self.read(arg);
                    self.depend_from(param, mark);
                    self.reads.push(param);
                    self.store(arg, mark, false);
                }
            }
        }
        let returned = self.returned_id(f);
        self.reads.push(returned);
    }

    fn builtin_call(&mut self, sig: &Sig, args: &[ExprId]) {
        let mark = self.reads.len();
        for (k, &arg) in args.iter().enumerate() {
            if sig.outs & (1 << k) == 0 {
                self.read(arg);
            }
        }
        let end = self.reads.len();
        for (k, &arg) in args.iter().enumerate() {
            if sig.outs & (1 << k) != 0 {
                // Each `out` argument is stored what the `in` ones read.
                let at = self.reads.len();
                self.reads.extend_from_within(mark..end);
                self.store(arg, at, false);
            }
        }
    }
}
