//! The changes made to naga's IR: uniform blocks get host-shareable std140 types (most of this
//! file); the NaN/infinity check's site words become atomics, and texture gathers, which naga's
//! GLSL front end cannot parse, are made from the lookups written in their place (the last two
//! functions).
//!
//! naga parses `bool` members, `mat2`, `float w[5]` and nested structs in a uniform block, but
//! WGSL cannot hold them as OpenGL lays them out (bools are not host-shareable, a `mat2` column
//! or a `float` array element is 16 bytes apart in std140, a struct member after a nested
//! struct starts on the next 16 bytes). For each block this pass builds a *mirror* type: bools
//! as `u32`, 2-row matrices as `array<vec4<f32>, C>`, scalar and `vec2` array elements widened
//! to `vec4`, explicit `u32` padding wherever std140 leaves a gap; then points the block's
//! global at it and converts where the shader reads: a load of a mirrored value becomes the
//! mirror load plus a conversion back to the type the shader expects (`bool(x)`, `.x`,
//! `mat2x2(c0.xy, c1.xy)`). Conversions are made lazily, at the use: `Lights[i].isEnabled`
//! loads and converts one `u32`, not the whole struct.
//!
//! Two ways to convert. Most programs only read single bools, and the rewrite writes those
//! reads as `bool(Lights[i].isEnabled)` (`rewrite.rs`, `Emitter::bool_read`), which naga
//! parses as an `As` right on the load: then [`patch_in_place`] only changes types and member
//! indices and checks that every read of a mirrored bool goes through such an `As`. Anything
//! else (a whole struct or array read as a value, a widened element, a `matCx2`, a read the
//! rewrite did not wrap) rebuilds the function's expressions with the conversions inserted
//! ([`rewrite_function`]). Both give the same WGSL.
//!
//! The layout comes from `types::std140_place`, the one std140 implementation; this pass checks
//! that WGSL's natural layout of every mirror type equals it, so the WGSL written from the
//! module reads exactly the bytes the reflection describes.

use crate::conventions::SAMPLE_MASK_LOCATION;
use crate::types::{GlType, Layout, Scalar, Structs, std140_place};
use naga::{
    Arena, Block, Expression, Function, Handle, Module, Range, ScalarKind, Span, Statement, StructMember, SwizzleComponent, Type, TypeInner, VectorSize,
};
use std::num::NonZeroU32;

mod natural;

pub(crate) use natural::natural_layouts;

/// How a value read from the mirror type turns into the shader's type.
#[derive(Clone, Debug)]
enum Mir {
    /// Stored as the shader expects.
    Same,
    /// `u32` (or `vecN<u32>`) standing for `bool`/`bvecN`.
    Bool,
    /// A scalar or vec2 array element widened to a vec4 (`size` None: scalar), then `inner`.
    Padded {
        size: Option<VectorSize>,
        inner: MirId,
    },
    /// `array<vec4<f32>, cols>` standing for `matCx2`.
    Mat2 {
        orig: Handle<Type>,
        cols: u32,
    },
    /// A struct with padding: shader member `i` is mirror member `members[i].0`.
    Struct {
        orig: Handle<Type>,
        members: Vec<(u32, MirId)>,
    },
    Array {
        orig: Handle<Type>,
        len: u32,
        elem: MirId,
    },
}

/// Index of a [`Mir`] in [`Mirs`] (cheap to copy while rewriting expressions).
type MirId = u32;
const SAME: MirId = 0;
const BOOL: MirId = 1;
/// A `matCx2` column: a vec4 read as its `.xy`.
const COL2: MirId = 2;

struct Mirs(Vec<Mir>);

impl Mirs {
    fn new() -> Mirs {
        Mirs(vec![Mir::Same, Mir::Bool, Mir::Padded { size: Some(VectorSize::Bi), inner: SAME }])
    }
    fn add(&mut self, m: Mir) -> MirId {
        match m {
            Mir::Same => SAME,
            Mir::Bool => BOOL,
            m => {
                self.0.push(m);
                self.0.len() as MirId - 1
            }
        }
    }
    fn get(&self, id: MirId) -> &Mir {
        &self.0[id as usize]
    }
}

/// One uniform block to fix: its binding in group 0 and its members as GL declares them.
pub(crate) struct BlockFix<'p> {
    pub binding: u32,
    pub members: Vec<(&'p str, &'p GlType)>,
    pub structs: &'p Structs,
    /// Name of the WGSL struct and of the global.
    pub type_name: String,
    pub global_name: String,
}

/// Layouts of one block's members, in order (from std140).
pub(crate) type BlockLayout = (Vec<Layout>, u32);

/// The member types of a struct type (its names are not needed, and not copied).
fn member_types(t: &TypeInner) -> Option<Vec<Handle<Type>>> {
    match t {
        TypeInner::Struct { members, .. } => Some(members.iter().map(|m| m.ty).collect()),
        _ => None,
    }
}

/// `_pad<k>`, the name of a padding member (without core::fmt: a block may have dozens).
fn pad_name(k: u32) -> String {
    let mut s = String::with_capacity(8);
    s.push_str("_pad");
    crate::conventions::push_decimal(&mut s, k);
    s
}

fn round_up(x: u32, a: u32) -> u32 {
    x.div_ceil(a) * a
}

struct Ctx<'m> {
    module: &'m mut Module,
    structs: &'m Structs,
    mirs: &'m mut Mirs,
}

impl Ctx<'_> {
    fn ty(&mut self, inner: TypeInner) -> Handle<Type> {
        self.module.types.insert(Type { name: None, inner }, Span::UNDEFINED)
    }

    /// WGSL natural alignment and size.
    fn natural(&self, h: Handle<Type>) -> (u32, u32) {
        let inner = &self.module.types[h].inner;
        if let Some(layout) = natural::leaf_layout(inner) {
            return layout;
        }
        match inner {
            TypeInner::Array { base, size, stride } => {
                let n = match size {
                    naga::ArraySize::Constant(n) => n.get(),
                    _ => 0,
                };
                (self.natural(*base).0, stride * n)
            }
            TypeInner::Struct { members, span } => {
                let a = members.iter().map(|m| self.natural(m.ty).0).max().unwrap_or(4);
                (a, *span)
            }
            _ => (4, 0),
        }
    }

    /// Builds the mirror of GL type `gl` whose naga type (as parsed) is `orig`.
    fn mirror(&mut self, gl: &GlType, orig: Handle<Type>, layout: &Layout) -> Result<(Handle<Type>, MirId), String> {
        Ok(match gl {
            GlType::Scalar(Scalar::Bool) => (self.ty(TypeInner::Scalar(naga::Scalar::U32)), BOOL),
            GlType::Vector(Scalar::Bool, n) => (self.ty(TypeInner::Vector { size: vsize(*n)?, scalar: naga::Scalar::U32 }), BOOL),
            GlType::Scalar(_) | GlType::Vector(..) => (orig, SAME),
            // A struct member declared `matCx4` for a `matCx2` (`rewrite.rs`): already std140's.
            GlType::Matrix { rows: 2, .. } if matches!(self.module.types[orig].inner, TypeInner::Matrix { rows: VectorSize::Quad, .. }) => (orig, SAME),
            GlType::Matrix { cols, rows: 2, .. } => {
                let v4 = self.ty(TypeInner::Vector { size: VectorSize::Quad, scalar: naga::Scalar::F32 });
                let n = NonZeroU32::new(u32::from(*cols)).ok_or("empty matrix")?;
                let arr = self.ty(TypeInner::Array { base: v4, size: naga::ArraySize::Constant(n), stride: 16 });
                (arr, self.mirs.add(Mir::Mat2 { orig, cols: u32::from(*cols) }))
            }
            GlType::Matrix { .. } => (orig, SAME),
            GlType::Array(e, n) => {
                let Layout::Array { stride, elem, .. } = layout else { return Err("array without array layout".into()) };
                let TypeInner::Array { base: orig_e, .. } = self.module.types[orig].inner else {
                    return Err(format!("expected an array type for {gl}"));
                };
                let (mut me, mut mir_e) = self.mirror(e, orig_e, elem)?;
                let (_, size) = self.natural(me);
                if size < 16 && !matches!(**e, GlType::Struct(_) | GlType::Array(..)) {
                    let (vsz, scalar) = match self.module.types[me].inner {
                        TypeInner::Scalar(s) => (None, s),
                        TypeInner::Vector { size, scalar } => (Some(size), scalar),
                        _ => return Err("unexpected narrow array element".into()),
                    };
                    me = self.ty(TypeInner::Vector { size: VectorSize::Quad, scalar });
                    mir_e = self.mirs.add(Mir::Padded { size: vsz, inner: mir_e });
                }
                let len = NonZeroU32::new(*n).ok_or("empty array")?;
                let arr = self.ty(TypeInner::Array { base: me, size: naga::ArraySize::Constant(len), stride: *stride });
                if arr == orig { (arr, SAME) } else { (arr, self.mirs.add(Mir::Array { orig, len: *n, elem: mir_e })) }
            }
            GlType::Struct(name) => {
                let def = self.structs.get(name).ok_or_else(|| format!("struct {name} is not known"))?;
                let Layout::Struct { size, members: lays, .. } = layout else { return Err("struct without struct layout".into()) };
                let orig_tys = member_types(&self.module.types[orig].inner).ok_or_else(|| format!("expected a struct type for {name}"))?;
                let data: Vec<_> = def.members.iter().filter(|m| m.ty.component_count(self.structs) > 0).collect();
                if data.len() != orig_tys.len() || data.len() != lays.len() {
                    return Err(format!("struct {name}: {} members, naga has {}", data.len(), orig_tys.len()));
                }
                let mut parts = Vec::with_capacity(data.len());
                for ((m, om), lay) in data.iter().zip(orig_tys).zip(lays) {
                    let (mt, mir) = self.mirror(&m.ty, om, lay)?;
                    parts.push((m.name.as_str().to_owned(), mt, lay.offset(), mir));
                }
                let (members, map) = self.padded_members(parts, *size)?;
                let first = Type { name: Some(name.as_str().to_owned()), inner: TypeInner::Struct { members, span: *size } };
                if self.module.types.get(&first) == Some(orig) {
                    (orig, SAME)
                } else {
                    let t = Type { name: Some([name.as_str(), "Std140"].concat()), inner: first.inner };
                    let h = self.module.types.insert(t, Span::UNDEFINED);
                    (h, self.mirs.add(Mir::Struct { orig, members: map }))
                }
            }
            GlType::Void | GlType::Sampler(_) => return Err(format!("{gl} cannot be in a uniform block")),
        })
    }

    /// Lays members at their std140 offsets, inserting `u32` padding so that WGSL's natural
    /// layout puts each one exactly there, and checks the result.
    #[allow(clippy::type_complexity)]
    fn padded_members(&mut self, parts: Vec<(String, Handle<Type>, u32, MirId)>, size: u32) -> Result<(Vec<StructMember>, Vec<(u32, MirId)>), String> {
        // The padding members' type, added to the module only when there is padding.
        let mut u32_ty = None;
        let mut members = Vec::with_capacity(parts.len() * 2);
        let mut map = Vec::with_capacity(parts.len());
        let mut cursor = 0u32;
        let mut pads = 0;
        let mut max_align = 4;
        for (name, ty, offset, mir) in parts {
            let (align, sz) = self.natural(ty);
            max_align = max_align.max(align);
            while round_up(cursor, align) < offset {
                let ty = *u32_ty.get_or_insert_with(|| self.ty(TypeInner::Scalar(naga::Scalar::U32)));
                members.push(StructMember { name: Some(pad_name(pads)), ty, binding: None, offset: cursor });
                pads += 1;
                cursor += 4;
            }
            let at = round_up(cursor, align);
            if at != offset {
                return Err(format!("member {name}: natural offset {at}, std140 offset {offset}"));
            }
            map.push((members.len() as u32, mir));
            members.push(StructMember { name: Some(name), ty, binding: None, offset });
            cursor = offset + sz;
        }
        while round_up(cursor, max_align) < size {
            let ty = *u32_ty.get_or_insert_with(|| self.ty(TypeInner::Scalar(naga::Scalar::U32)));
            members.push(StructMember { name: Some(pad_name(pads)), ty, binding: None, offset: cursor });
            pads += 1;
            cursor += 4;
        }
        if round_up(cursor, max_align) != size {
            return Err(format!("struct ends at {}, std140 size {size}", round_up(cursor, max_align)));
        }
        Ok((members, map))
    }
}

fn vsize(n: u8) -> Result<VectorSize, String> {
    Ok(match n {
        2 => VectorSize::Bi,
        3 => VectorSize::Tri,
        4 => VectorSize::Quad,
        _ => return Err(format!("vector of {n}")),
    })
}

/// Gives each block its std140 mirror type and rewrites the functions that read it.
/// Returns the layout of each block (same order as `fixes`).
/// The std140 layout of each block's members and its size, from the GL types alone (the
/// reflection is built from these before naga runs; [`fix_uniform_blocks`] builds to them).
pub(crate) fn block_layouts(fixes: &[BlockFix<'_>]) -> Vec<BlockLayout> {
    fixes
        .iter()
        .map(|fix| {
            let mut cursor = 0;
            let lays: Vec<Layout> = fix.members.iter().map(|(_, t)| std140_place(t, fix.structs, &mut cursor)).collect();
            // Padded as a struct: to its widest member's alignment, at least a vec4's (32 with
            // a `dvec3`).
            let align = fix.members.iter().map(|(_, t)| crate::types::std140_align_size(t, fix.structs).0).fold(16, u32::max);
            (lays, round_up(cursor.max(16), round_up(align, 16)))
        })
        .collect()
}

/// Gives each block of `fixes` (laid out as `layouts`, from [`block_layouts`]) its mirror type
/// and converts the reads.
/// The globals of the mirrored uniform blocks, with their mirrors. A stage has a few blocks: a
/// list is cheaper to ask than a hash map, and it is asked once per global in every function.
#[derive(Default)]
struct Roots(Vec<(Handle<naga::GlobalVariable>, MirId)>);

impl Roots {
    fn get(&self, g: &Handle<naga::GlobalVariable>) -> Option<&MirId> {
        self.0.iter().find(|r| r.0 == *g).map(|r| &r.1)
    }
    fn contains_key(&self, g: &Handle<naga::GlobalVariable>) -> bool {
        self.get(g).is_some()
    }
    fn insert(&mut self, g: Handle<naga::GlobalVariable>, m: MirId) {
        self.0.push((g, m));
    }
    fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}

pub(crate) fn fix_uniform_blocks(module: &mut Module, fixes: &[BlockFix<'_>], layouts: &[BlockLayout]) -> Result<(), String> {
    let mut roots = Roots::default();
    let mut mirs = Mirs::new();
    for (fix, (lays, size)) in fixes.iter().zip(layouts) {
        let size = *size;
        let found = module
            .global_variables
            .iter()
            .find(|(_, g)| g.space == naga::AddressSpace::Uniform && g.binding.as_ref().is_some_and(|b| b.group == 0 && b.binding == fix.binding));
        let Some((gh, g)) = found else {
            // The block was not declared in this stage's text (nothing active): nothing to do.
            continue;
        };
        let old_ty = g.ty;
        let orig_tys = member_types(&module.types[old_ty].inner).ok_or("uniform block is not a struct")?;
        if orig_tys.len() != fix.members.len() {
            return Err(format!("block has {} members, expected {}", orig_tys.len(), fix.members.len()));
        }
        let mut ctx = Ctx { module, structs: fix.structs, mirs: &mut mirs };
        let mut parts = Vec::with_capacity(orig_tys.len());
        for (((name, gl), om), lay) in fix.members.iter().zip(orig_tys).zip(lays) {
            let (mt, mir) = ctx.mirror(gl, om, lay)?;
            parts.push(((*name).to_owned(), mt, lay.offset(), mir));
        }
        let (members, map) = ctx.padded_members(parts, size)?;
        let all_same = members.len() == fix.members.len() && map.iter().all(|m| m.1 == SAME);
        let new_inner = TypeInner::Struct { members, span: size };
        let new_ty = Type { name: Some(fix.type_name.clone()), inner: new_inner };
        // The parsed block type is used only by this global: retire it as an invisible named
        // scalar (WGSL output writes struct types only), then use the mirror (one struct type
        // for all the elements of an array of blocks).
        let existing = module.types.get(&new_ty);
        if existing != Some(old_ty) {
            let dummy = Type { name: Some(format!("GlslRunRetired{}", fix.binding)), inner: TypeInner::Scalar(naga::Scalar::U32) };
            if module.types.get(&dummy).is_none() {
                module.types.replace(old_ty, dummy);
            }
        }
        module.global_variables[gh].ty = existing.unwrap_or_else(|| module.types.insert(new_ty, Span::UNDEFINED));
        module.global_variables[gh].name = Some(fix.global_name.clone());
        if !all_same {
            let id = mirs.add(Mir::Struct { orig: old_ty, members: map });
            roots.insert(gh, id);
        }
    }
    if roots.is_empty() {
        return Ok(());
    }
    for (_, f) in module.functions.iter_mut() {
        if !patch_in_place(f, &roots, &mirs) {
            rewrite_function(f, &roots, &mirs)?;
        }
    }
    for ep in module.entry_points.iter_mut() {
        if !patch_in_place(&mut ep.function, &roots, &mirs) {
            rewrite_function(&mut ep.function, &roots, &mirs)?;
        }
    }
    Ok(())
}

/// The common case needs no rebuilt arena: every read of a mirrored `bool` is already wrapped
/// in `bool(...)` (the rewrite writes `bool(Lights[i].isEnabled)`, naga parses that as an
/// `As` on the value read), and everything else read from the block is stored as the shader
/// expects. Then the read yields the mirror's `u32`, the `As` turns it into a bool, and only
/// member indices past std140 padding change, in place. Returns false, changing nothing, when
/// any use needs more (a whole struct or array used as a value, a widened element, a
/// `matCx2`); [`rewrite_function`] handles those.
fn patch_in_place(f: &mut Function, roots: &Roots, mirs: &Mirs) -> bool {
    // An expression's operands come before it in the arena (naga's validator checks this), so
    // nothing before the first mention of a mirrored global can point into it, and one pass
    // both follows the block's pointers and checks each expression's operands.
    let Some(first) = f.expressions.iter().position(|(_, e)| matches!(e, Expression::GlobalVariable(g) if roots.contains_key(g))) else {
        return true;
    };
    const NONE: MirId = MirId::MAX;
    // Per expression (by handle index: one lookup per operand, those before `first` never
    // set): what a pointer into a mirrored block points at, and what a value read from it
    // holds (when not stored as the shader expects); NONE for neither.
    let mut ptr_val: Vec<[MirId; 2]> = vec![[NONE; 2]; f.expressions.len()];
    let at = |pv: &[[MirId; 2]], x: Handle<Expression>| pv.get(x.index()).copied().unwrap_or([NONE; 2]);
    let mut new_index: Vec<(Handle<Expression>, u32)> = Vec::new();
    let simple = |m: MirId| matches!(mirs.get(m), Mir::Same | Mir::Bool | Mir::Struct { .. } | Mir::Array { .. });
    for (h, e) in f.expressions.iter_mut().skip(first) {
        // A pointer into the block may only be indexed or loaded; a mirrored value only indexed
        // (a struct or array) or converted by `bool(...)` (a bool).
        let (access_base, load_ptr, as_bool) = match e {
            Expression::Access { base, .. } | Expression::AccessIndex { base, .. } => (Some(*base), None, false),
            Expression::Load { pointer } => (None, Some(*pointer), false),
            Expression::As { kind: ScalarKind::Bool, convert: Some(_), .. } => (None, None, true),
            _ => (None, None, false),
        };
        let mut ok = true;
        let visited = map_expr(e, &mut |x| {
            let [p, v] = at(&ptr_val, x);
            let fine_ptr = p == NONE || access_base == Some(x) || load_ptr == Some(x);
            let fine_val = match v {
                NONE => true,
                BOOL => as_bool,
                _ => access_base == Some(x),
            };
            ok &= fine_ptr && fine_val;
            x
        });
        if visited.is_err() || !ok {
            return false;
        }
        let here = match *e {
            Expression::GlobalVariable(g) => [roots.get(&g).copied().unwrap_or(NONE), NONE],
            Expression::AccessIndex { base, index } => {
                let (from, is_ptr) = match at(&ptr_val, base) {
                    [NONE, NONE] => continue,
                    [NONE, m] => (m, false),
                    [m, _] => (m, true),
                };
                let Ok((idx, sub)) = sub_index(mirs, from, index) else { return false };
                if !simple(sub) {
                    return false;
                }
                if idx != index {
                    new_index.push((h, idx));
                }
                match (is_ptr, sub) {
                    (true, _) => [sub, NONE],
                    (false, SAME) => continue,
                    (false, _) => [NONE, sub],
                }
            }
            Expression::Access { base, .. } => {
                let (from, is_ptr) = match at(&ptr_val, base) {
                    [NONE, NONE] => continue,
                    [NONE, m] => (m, false),
                    [m, _] => (m, true),
                };
                let Ok(sub) = sub_dynamic(mirs, from) else { return false };
                if !simple(sub) {
                    return false;
                }
                match (is_ptr, sub) {
                    (true, _) => [sub, NONE],
                    (false, SAME) => continue,
                    (false, _) => [NONE, sub],
                }
            }
            Expression::Load { pointer } => match at(&ptr_val, pointer)[0] {
                NONE | SAME => continue,
                m => [NONE, m],
            },
            _ => continue,
        };
        ptr_val[h.index()] = here;
    }
    // Statements may use neither directly.
    if !block_operands(&f.body, &mut |x| at(&ptr_val, x) == [NONE; 2]) {
        return false;
    }
    if f.local_variables.iter().any(|(_, l)| l.init.is_some_and(|x| at(&ptr_val, x) != [NONE; 2])) {
        return false;
    }
    for (h, idx) in new_index {
        if let Expression::AccessIndex { index, .. } = f.expressions.get_mut(h) {
            *index = idx;
        }
    }
    true
}

/// Calls `ok` with every expression a block's statements use directly (not through other
/// expressions); false when one answers false or a statement is of a kind not handled here.
fn block_operands<F: FnMut(Handle<Expression>) -> bool>(b: &Block, ok: &mut F) -> bool {
    b.iter().all(|s| match s {
        Statement::Emit(_) | Statement::Break | Statement::Continue | Statement::Kill | Statement::ControlBarrier(_) | Statement::MemoryBarrier(_) => true,
        Statement::Block(b) => block_operands(b, ok),
        Statement::If { condition, accept, reject } => ok(*condition) && block_operands(accept, ok) && block_operands(reject, ok),
        Statement::Switch { selector, cases } => ok(*selector) && cases.iter().all(|c| block_operands(&c.body, ok)),
        Statement::Loop { body, continuing, break_if } => block_operands(body, ok) && block_operands(continuing, ok) && break_if.is_none_or(&mut *ok),
        Statement::Return { value } => value.is_none_or(&mut *ok),
        Statement::Store { pointer, value } => ok(*pointer) && ok(*value),
        Statement::ImageStore { image, coordinate, array_index, value } => ok(*image) && ok(*coordinate) && array_index.is_none_or(&mut *ok) && ok(*value),
        Statement::Call { arguments, result, .. } => arguments.iter().all(|x| ok(*x)) && result.is_none_or(&mut *ok),
        _ => false,
    })
}

/// The value of an old expression in the rebuilt arena.
#[derive(Clone, Copy)]
enum Val {
    Plain(Handle<Expression>),
    /// A mirror-typed value that still needs `mir` to become the shader's type.
    Deferred(Handle<Expression>, MirId),
}

struct Rebuild<'a> {
    /// The old expressions, taken one by one (in order) as they are rebuilt.
    old: Vec<Option<(Expression, Span)>>,
    new: Arena<Expression>,
    vals: Vec<Val>,
    /// Index range of the new expressions made for each old expression.
    spans: Vec<(u32, u32)>,
    /// Pointer expressions into a mirrored block, with what they point at.
    ptr: Vec<Option<MirId>>,
    roots: &'a Roots,
    mirs: &'a Mirs,
}

fn uses_mirrored(f: &Function, roots: &Roots) -> bool {
    f.expressions.iter().any(|(_, e)| matches!(e, Expression::GlobalVariable(g) if roots.contains_key(g)))
}

fn rewrite_function(f: &mut Function, roots: &Roots, mirs: &Mirs) -> Result<(), String> {
    if !uses_mirrored(f, roots) {
        return Ok(());
    }
    let old: Vec<Option<(Expression, Span)>> = std::mem::take(&mut f.expressions).drain().map(|(_, e, s)| Some((e, s))).collect();
    let n = old.len();
    let mut rb = Rebuild { old, new: Arena::new(), vals: Vec::with_capacity(n), spans: Vec::with_capacity(n), ptr: Vec::with_capacity(n), roots, mirs };
    for k in 0..n {
        rb.expr(k)?;
    }
    let body = std::mem::take(&mut f.body);
    f.body = rb.block(body)?;
    // Local variables' constant initializers are expressions of the same arena.
    for (_, local) in f.local_variables.iter_mut() {
        if let Some(init) = local.init {
            local.init = Some(match &rb.vals[init.index()] {
                Val::Plain(x) | Val::Deferred(x, _) => *x,
            });
        }
    }
    let named = std::mem::take(&mut f.named_expressions);
    for (h, name) in named {
        let nh = match &rb.vals[h.index()] {
            Val::Plain(x) | Val::Deferred(x, _) => *x,
        };
        f.named_expressions.insert(nh, name);
    }
    f.expressions = rb.new;
    Ok(())
}

fn swz(size: VectorSize) -> [SwizzleComponent; 4] {
    let _ = size;
    [SwizzleComponent::X, SwizzleComponent::Y, SwizzleComponent::Z, SwizzleComponent::W]
}

impl Rebuild<'_> {
    fn push(&mut self, e: Expression, span: Span) -> Handle<Expression> {
        self.new.append(e, span)
    }

    /// Converts a mirror value to the shader's type, appending expressions.
    fn convert(&mut self, v: Handle<Expression>, mir: MirId, span: Span) -> Result<Handle<Expression>, String> {
        let mirs = self.mirs;
        Ok(match mirs.get(mir) {
            Mir::Same => v,
            Mir::Bool => self.push(Expression::As { expr: v, kind: ScalarKind::Bool, convert: Some(naga::BOOL_WIDTH) }, span),
            Mir::Padded { size, inner } => {
                let x = match size {
                    None => self.push(Expression::AccessIndex { base: v, index: 0 }, span),
                    Some(s) => self.push(Expression::Swizzle { size: *s, vector: v, pattern: swz(*s) }, span),
                };
                self.convert(x, *inner, span)?
            }
            Mir::Mat2 { orig, cols } => {
                let mut comps = Vec::new();
                for c in 0..*cols {
                    let col = self.push(Expression::AccessIndex { base: v, index: c }, span);
                    comps.push(self.push(Expression::Swizzle { size: VectorSize::Bi, vector: col, pattern: swz(VectorSize::Bi) }, span));
                }
                self.push(Expression::Compose { ty: *orig, components: comps }, span)
            }
            Mir::Struct { orig, members } => {
                let mut comps = Vec::with_capacity(members.len());
                for (j, m) in members {
                    let a = self.push(Expression::AccessIndex { base: v, index: *j }, span);
                    comps.push(self.convert(a, *m, span)?);
                }
                self.push(Expression::Compose { ty: *orig, components: comps }, span)
            }
            Mir::Array { orig, len, elem } => {
                if *len > 4096 {
                    return Err(format!("reading a whole uniform array of {len} elements at once is not supported; index it"));
                }
                let mut comps = Vec::new();
                for k in 0..*len {
                    let a = self.push(Expression::AccessIndex { base: v, index: k }, span);
                    comps.push(self.convert(a, *elem, span)?);
                }
                self.push(Expression::Compose { ty: *orig, components: comps }, span)
            }
        })
    }

    /// The new handle standing for old `h` as a plain value (converting a deferred one here).
    fn val(&mut self, h: Handle<Expression>, span: Span) -> Result<Handle<Expression>, String> {
        match self.vals[h.index()] {
            Val::Plain(x) => Ok(x),
            Val::Deferred(x, mir) => self.convert(x, mir, span),
        }
    }

    fn expr(&mut self, k: usize) -> Result<(), String> {
        let Some((e, span)) = self.old[k].take() else { return Err("expression rebuilt twice".into()) };
        let first = self.new.len() as u32;
        let mut ptr = None;
        let result: Val = match e {
            Expression::GlobalVariable(g) => {
                ptr = self.roots.get(&g).copied();
                Val::Plain(self.push(Expression::GlobalVariable(g), span))
            }
            Expression::AccessIndex { base, index } => {
                if let Some(pm) = self.ptr[base.index()] {
                    let b = self.val(base, span)?;
                    let (idx, sub) = sub_index(self.mirs, pm, index)?;
                    ptr = Some(sub);
                    Val::Plain(self.push(Expression::AccessIndex { base: b, index: idx }, span))
                } else if let Val::Deferred(b, m) = self.vals[base.index()] {
                    let (idx, sub) = sub_index(self.mirs, m, index)?;
                    let x = self.push(Expression::AccessIndex { base: b, index: idx }, span);
                    deferred(x, sub)
                } else {
                    let b = self.val(base, span)?;
                    Val::Plain(self.push(Expression::AccessIndex { base: b, index }, span))
                }
            }
            Expression::Access { base, index } => {
                let i = self.val(index, span)?;
                if let Some(pm) = self.ptr[base.index()] {
                    let b = self.val(base, span)?;
                    ptr = Some(sub_dynamic(self.mirs, pm)?);
                    Val::Plain(self.push(Expression::Access { base: b, index: i }, span))
                } else if let Val::Deferred(b, m) = self.vals[base.index()] {
                    let sub = sub_dynamic(self.mirs, m)?;
                    let x = self.push(Expression::Access { base: b, index: i }, span);
                    deferred(x, sub)
                } else {
                    let b = self.val(base, span)?;
                    Val::Plain(self.push(Expression::Access { base: b, index: i }, span))
                }
            }
            // `bool(x)` (as the rewrite writes reads of uniform bools) of a mirrored bool: one
            // conversion from the u32, not two.
            Expression::As { expr, kind: ScalarKind::Bool, convert: Some(w) } if matches!(self.vals[expr.index()], Val::Deferred(_, BOOL)) => {
                let Val::Deferred(x, _) = self.vals[expr.index()] else { return Err("deferred value expected".into()) };
                Val::Plain(self.push(Expression::As { expr: x, kind: ScalarKind::Bool, convert: Some(w) }, span))
            }
            Expression::Load { pointer } => {
                let p = self.val(pointer, span)?;
                let x = self.push(Expression::Load { pointer: p }, span);
                match self.ptr[pointer.index()] {
                    Some(m) => deferred(x, m),
                    None => Val::Plain(x),
                }
            }
            other => {
                let mut e = other;
                let mut err = None;
                map_expr(&mut e, &mut |x| match self.val(x, span) {
                    Ok(v) => v,
                    Err(m) => {
                        err = Some(m);
                        x
                    }
                })?;
                if let Some(m) = err {
                    return Err(m);
                }
                Val::Plain(self.push(e, span))
            }
        };
        self.spans.push((first, self.new.len() as u32));
        self.vals.push(result);
        self.ptr.push(ptr);
        Ok(())
    }

    fn block(&mut self, b: Block) -> Result<Block, String> {
        let mut out = Block::with_capacity(b.len());
        for (s, span) in b.span_into_iter() {
            let start = self.new.len() as u32;
            let mut pre_end = None;
            let s = self.stmt(s, span, start, &mut pre_end)?;
            // Conversions made for this statement's own operands need an Emit before it.
            let end = pre_end.unwrap_or(self.new.len() as u32);
            if end > start {
                out.push(Statement::Emit(Range::from_index_range(start..end, &self.new)), span);
            }
            out.push(s, span);
        }
        Ok(out)
    }

    /// Rebuilds one statement. Before descending into nested blocks it sets `pre_end` to the end
    /// of the expressions made for its own operands (those the caller must emit before it).
    fn stmt(&mut self, s: Statement, span: Span, start: u32, pre_end: &mut Option<u32>) -> Result<Statement, String> {
        let h = |rb: &mut Self, x: Handle<Expression>| rb.val(x, span);
        let mark = |rb: &Self, pre_end: &mut Option<u32>| *pre_end = Some(rb.new.len() as u32);
        let _ = start;
        Ok(match s {
            Statement::Emit(r) => {
                let ir = r.index_range();
                if ir.is_empty() {
                    Statement::Emit(r)
                } else {
                    let a = self.spans[ir.start as usize].0;
                    let b = self.spans[ir.end as usize - 1].1;
                    Statement::Emit(Range::from_index_range(a..b, &self.new))
                }
            }
            Statement::Block(b) => {
                mark(self, pre_end);
                Statement::Block(self.block(b)?)
            }
            Statement::If { condition, accept, reject } => {
                let c = h(self, condition)?;
                mark(self, pre_end);
                Statement::If { condition: c, accept: self.block(accept)?, reject: self.block(reject)? }
            }
            Statement::Switch { selector, cases } => {
                let sel = h(self, selector)?;
                mark(self, pre_end);
                let mut nc = Vec::with_capacity(cases.len());
                for c in cases {
                    nc.push(naga::SwitchCase { value: c.value, body: self.block(c.body)?, fall_through: c.fall_through });
                }
                Statement::Switch { selector: sel, cases: nc }
            }
            Statement::Loop { body, continuing, break_if } => {
                mark(self, pre_end);
                let body = self.block(body)?;
                let continuing = self.block(continuing)?;
                let break_if = match break_if {
                    Some(x) => {
                        let n = self.new.len();
                        let v = h(self, x)?;
                        if self.new.len() != n {
                            return Err("a loop condition reads a converted uniform directly".into());
                        }
                        Some(v)
                    }
                    None => None,
                };
                Statement::Loop { body, continuing, break_if }
            }
            Statement::Return { value } => Statement::Return {
                value: match value {
                    Some(v) => Some(h(self, v)?),
                    None => None,
                },
            },
            Statement::Store { pointer, value } => {
                let p = h(self, pointer)?;
                Statement::Store { pointer: p, value: h(self, value)? }
            }
            Statement::ImageStore { image, coordinate, array_index, value } => Statement::ImageStore {
                image: h(self, image)?,
                coordinate: h(self, coordinate)?,
                array_index: match array_index {
                    Some(a) => Some(h(self, a)?),
                    None => None,
                },
                value: h(self, value)?,
            },
            Statement::Call { function, arguments, result } => {
                let mut args = Vec::with_capacity(arguments.len());
                for a in arguments {
                    args.push(h(self, a)?);
                }
                let result = match result {
                    Some(r) => Some(h(self, r)?),
                    None => None,
                };
                Statement::Call { function, arguments: args, result }
            }
            s @ (Statement::Break | Statement::Continue | Statement::Kill | Statement::ControlBarrier(_) | Statement::MemoryBarrier(_)) => s,
            other => return Err(format!("statement {other:?} is not supported next to a rewritten uniform block")),
        })
    }
}

fn deferred(x: Handle<Expression>, m: MirId) -> Val {
    if m == SAME { Val::Plain(x) } else { Val::Deferred(x, m) }
}

/// Member/element `index` of something mirrored as `m`: the mirror's index and what it holds.
fn sub_index(mirs: &Mirs, m: MirId, index: u32) -> Result<(u32, MirId), String> {
    Ok(match mirs.get(m) {
        Mir::Same => (index, SAME),
        Mir::Struct { members, .. } => *members.get(index as usize).ok_or("struct member out of range")?,
        _ => (index, sub_dynamic(mirs, m)?),
    })
}

/// What an element (by any index) of something mirrored as `m` holds.
fn sub_dynamic(mirs: &Mirs, m: MirId) -> Result<MirId, String> {
    Ok(match mirs.get(m) {
        Mir::Same => SAME,
        Mir::Bool => BOOL,
        Mir::Array { elem, .. } => *elem,
        Mir::Mat2 { .. } => COL2,
        Mir::Padded { inner, .. } => *inner,
        Mir::Struct { .. } => return Err("dynamic index into a struct".into()),
    })
}

/// Applies `f` to every expression handle an expression refers to.
fn map_expr<F: FnMut(Handle<Expression>) -> Handle<Expression>>(e: &mut Expression, f: &mut F) -> Result<(), String> {
    use Expression as E;
    let o = |x: &mut Option<Handle<Expression>>, f: &mut F| {
        if let Some(h) = x {
            *h = f(*h);
        }
    };
    match e {
        E::Literal(_)
        | E::Constant(_)
        | E::Override(_)
        | E::ZeroValue(_)
        | E::FunctionArgument(_)
        | E::GlobalVariable(_)
        | E::LocalVariable(_)
        | E::CallResult(_)
        | E::AtomicResult { .. }
        | E::WorkGroupUniformLoadResult { .. }
        | E::SubgroupBallotResult
        | E::SubgroupOperationResult { .. }
        | E::RayQueryProceedResult => {}
        E::Compose { components, .. } => {
            for c in components {
                *c = f(*c);
            }
        }
        E::Access { base, index } => {
            *base = f(*base);
            *index = f(*index);
        }
        E::AccessIndex { base, .. } => *base = f(*base),
        E::Splat { value, .. } => *value = f(*value),
        E::Swizzle { vector, .. } => *vector = f(*vector),
        E::Load { pointer } => *pointer = f(*pointer),
        E::ImageSample { image, sampler, coordinate, array_index, offset, level, depth_ref, .. } => {
            *image = f(*image);
            *sampler = f(*sampler);
            *coordinate = f(*coordinate);
            o(array_index, f);
            o(offset, f);
            o(depth_ref, f);
            match level {
                naga::SampleLevel::Exact(x) | naga::SampleLevel::Bias(x) => *x = f(*x),
                naga::SampleLevel::Gradient { x, y } => {
                    *x = f(*x);
                    *y = f(*y);
                }
                naga::SampleLevel::Auto | naga::SampleLevel::Zero => {}
            }
        }
        E::ImageLoad { image, coordinate, array_index, sample, level } => {
            *image = f(*image);
            *coordinate = f(*coordinate);
            o(array_index, f);
            o(sample, f);
            o(level, f);
        }
        E::ImageQuery { image, query } => {
            *image = f(*image);
            if let naga::ImageQuery::Size { level } = query {
                o(level, f);
            }
        }
        E::Unary { expr, .. } => *expr = f(*expr),
        E::Binary { left, right, .. } => {
            *left = f(*left);
            *right = f(*right);
        }
        E::Select { condition, accept, reject } => {
            *condition = f(*condition);
            *accept = f(*accept);
            *reject = f(*reject);
        }
        E::Derivative { expr, .. } => *expr = f(*expr),
        E::Relational { argument, .. } => *argument = f(*argument),
        E::Math { arg, arg1, arg2, arg3, .. } => {
            *arg = f(*arg);
            o(arg1, f);
            o(arg2, f);
            o(arg3, f);
        }
        E::As { expr, .. } => *expr = f(*expr),
        E::ArrayLength(x) => *x = f(*x),
        E::RayQueryVertexPositions { .. } | E::RayQueryGetIntersection { .. } | E::CooperativeLoad { .. } | E::CooperativeMultiplyAdd { .. } => {
            return Err("ray-query and cooperative-matrix expressions are not supported".into());
        }
    }
    Ok(())
}

/// The blocks of one stage the std140 pass gives mirror types: its default block (the loose
/// uniforms) and the named uniform blocks it uses.
pub(crate) fn block_fixes<'p>(s: &'p crate::analyze::StageSrc<'_>, plan: &'p crate::link::Plan) -> Vec<BlockFix<'p>> {
    let mut fixes = Vec::new();
    let members: Vec<(&str, &GlType)> = plan.stage_uniforms(s.stage).map(|u| (u.name.as_str(), &u.ty)).collect();
    let (tn, gn) = crate::conventions::default_block_names(s.stage);
    fixes.push(BlockFix {
        binding: crate::conventions::DEFAULT_BLOCK_BINDING[s.stage as usize],
        members,
        structs: &s.parsed.structs,
        type_name: tn.into(),
        global_name: gn.into(),
    });
    for b in plan.blocks.iter().filter(|b| b.stages.contains(&s.stage)) {
        fixes.push(BlockFix {
            binding: b.binding,
            members: b.members.iter().map(|m| (m.name.as_str(), &m.ty)).collect(),
            structs: &s.parsed.structs,
            // The elements of an array of blocks share the struct type of the block.
            type_name: b.base_name().to_string(),
            global_name: match (&b.instance, b.element) {
                (Some(i), Some(k)) => format!("{i}_{k}"),
                (Some(i), None) => i.to_string(),
                (None, _) => format!("{}_block", b.name.to_lowercase()),
            },
        });
    }
    fixes
}

/// `Options::check_nonfinite`: the site buffer's words made `atomic<u32>` (its loads become
/// `atomicLoad`s) and the one store of the record function (`nonfinite::SITE_OR`) an
/// `atomicOr`: naga's GLSL frontend has no atomics, so the printer writes a plain store there.
/// A stage without the buffer is left as it is.
pub(crate) fn atomic_site_words(module: &mut Module) -> Result<(), String> {
    use crate::nonfinite::{SITE_BLOCK, SITE_OR};
    let Some(global) = module.global_variables.iter().find(|(_, g)| module.types[g.ty].name.as_deref() == Some(SITE_BLOCK)).map(|(h, _)| h) else {
        return Ok(());
    };
    let block_ty = module.global_variables[global].ty;
    let TypeInner::Struct { members, span } = module.types[block_ty].inner.clone() else { return Err("the site buffer is not a block".into()) };
    let [member] = members.as_slice() else { return Err("the site buffer has more than one member".into()) };
    let TypeInner::Array { size, stride, .. } = module.types[member.ty].inner else { return Err("the site buffer's member is not an array".into()) };
    let atomic = module.types.insert(Type { name: None, inner: TypeInner::Atomic(naga::Scalar::U32) }, Span::UNDEFINED);
    let array = module.types.insert(Type { name: None, inner: TypeInner::Array { base: atomic, size, stride } }, Span::UNDEFINED);
    let words = StructMember { ty: array, ..member.clone() };
    let atomic_block =
        module.types.insert(Type { name: Some("glsl_run_sites".into()), inner: TypeInner::Struct { members: vec![words], span } }, Span::UNDEFINED);
    module.global_variables[global].ty = atomic_block;
    let Some((_, record)) = module.functions.iter_mut().find(|(_, f)| f.name.as_deref() == Some(SITE_OR)) else {
        return Err("the site record function is missing".into());
    };
    // The store into the buffer (the others copy the parameters into locals).
    let into_buffer = |mut e: Handle<Expression>| loop {
        match record.expressions[e] {
            Expression::Access { base, .. } | Expression::AccessIndex { base, .. } => e = base,
            Expression::GlobalVariable(g) => return g == global,
            _ => return false,
        }
    };
    let buffer_stores: Vec<usize> =
        record.body.iter().enumerate().filter(|(_, st)| matches!(st, Statement::Store { pointer, .. } if into_buffer(*pointer))).map(|(k, _)| k).collect();
    let mut stores = 0;
    for (k, statement) in record.body.iter_mut().enumerate() {
        if !buffer_stores.contains(&k) {
            continue;
        }
        if let Statement::Store { pointer, value } = *statement {
            *statement = Statement::Atomic { pointer, fun: naga::AtomicFunction::InclusiveOr, value, result: None };
            stores += 1;
        }
    }
    if stores != 1 {
        return Err(format!("the site record function has {stores} stores, not one"));
    }
    Ok(())
}

/// `textureGather*` (`print.rs` writes each as the level-0 lookup naga parses, and records
/// where its name starts in the text): each such lookup becomes a gather of its component,
/// which WGSL reads at the base level. An error when a recorded lookup is not found, so that
/// a gather never silently stays a lookup.
pub(crate) fn make_gathers(module: &mut Module, gathers: &[(u32, u8)]) -> Result<(), String> {
    if gathers.is_empty() {
        return Ok(());
    }
    let mut made = 0usize;
    let mut compared = Vec::new();
    let functions = module.functions.iter_mut().map(|(_, f)| f).chain(module.entry_points.iter_mut().map(|ep| &mut ep.function));
    for f in functions {
        let handles: Vec<Handle<Expression>> = f.expressions.iter().map(|(h, _)| h).collect();
        for h in handles {
            let start = f.expressions.get_span(h).to_range().map(|r| r.start as u32);
            let Some(&(_, component)) = start.and_then(|s| gathers.iter().find(|g| g.0 == s)) else { continue };
            if let Expression::ImageSample { gather, level, depth_ref, .. } = &mut f.expressions[h] {
                *gather = Some([SwizzleComponent::X, SwizzleComponent::Y, SwizzleComponent::Z, SwizzleComponent::W][usize::from(component.min(3))]);
                *level = naga::SampleLevel::Zero;
                made += 1;
                if depth_ref.is_some() {
                    compared.push(h);
                }
            }
        }
        // A compared lookup is a `float` to naga, written inside `vec4(...)`: that splat now
        // reads the gathered `vec4` as it is.
        for h in compared.drain(..) {
            let splat = f.expressions.iter().find(|(_, e)| matches!(e, Expression::Splat { size: VectorSize::Quad, value } if *value == h)).map(|(s, _)| s);
            let Some(splat) = splat else { return Err("a compared gather is not read as a vec4".into()) };
            let identity = [SwizzleComponent::X, SwizzleComponent::Y, SwizzleComponent::Z, SwizzleComponent::W];
            f.expressions[splat] = Expression::Swizzle { size: VectorSize::Quad, vector: h, pattern: identity };
        }
    }
    if made != gathers.len() {
        return Err(format!("{} texture gathers written, {made} found in naga's module", gathers.len()));
    }
    Ok(())
}

/// A vertex shader's implicit-level lookups read the base level in GL (there are no
/// derivatives outside the fragment stage), and WGSL takes only explicit levels there: every
/// lookup naga left at an automatic level reads level 0. (`print.rs` writes most of them with
/// an explicit level already; a compared cube-array lookup has no GLSL form that names one.)
pub(crate) fn vertex_base_level(module: &mut Module) {
    let functions = module.functions.iter_mut().map(|(_, f)| f).chain(module.entry_points.iter_mut().map(|ep| &mut ep.function));
    for f in functions {
        for (_, e) in f.expressions.iter_mut() {
            if let Expression::ImageSample { level: level @ naga::SampleLevel::Auto, .. } = e {
                *level = naga::SampleLevel::Zero;
            }
        }
    }
}

/// The fragment stage's sample mask, in and out (`rewrite::sample_decls`): the interface
/// variables naga's text declares at [`SAMPLE_MASK_LOCATION`] become WGSL's `sample_mask`
/// built-in (a `u32` both ways, as they are declared). Nothing changes in a stage without them.
pub(crate) fn sample_mask_builtins(module: &mut Module) {
    let mask = |b: &mut Option<naga::Binding>| {
        if matches!(b, Some(naga::Binding::Location { location, .. }) if *location == SAMPLE_MASK_LOCATION) {
            *b = Some(naga::Binding::BuiltIn(naga::BuiltIn::SampleMask));
        }
    };
    for ep in module.entry_points.iter_mut().filter(|ep| ep.stage == naga::ShaderStage::Fragment) {
        for arg in &mut ep.function.arguments {
            mask(&mut arg.binding);
        }
        let Some(result) = &mut ep.function.result else { continue };
        match &mut result.binding {
            Some(_) => mask(&mut result.binding),
            None => {
                let ty = result.ty;
                if let TypeInner::Struct { members, span } = &module.types[ty].inner
                    && members.iter().any(|m| matches!(m.binding, Some(naga::Binding::Location { location, .. }) if location == SAMPLE_MASK_LOCATION))
                {
                    let mut members = members.clone();
                    for m in &mut members {
                        mask(&mut m.binding);
                    }
                    let new = Type { name: module.types[ty].name.clone(), inner: TypeInner::Struct { members, span: *span } };
                    module.types.replace(ty, new);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::{SourceFile, Stage, translate};

    fn fragment_wgsl(frag: &str) -> String {
        let vert = "#version 330 core\nin vec4 p;\nvoid main() { gl_Position = p; }\n";
        let files = [SourceFile::new("t.vert", vert), SourceFile::new("t.frag", frag)];
        match translate(&files, &[(Stage::Vertex, 0), (Stage::Fragment, 1)]) {
            Ok(t) => t.stage(Stage::Fragment).map(|s| s.wgsl.clone()).unwrap_or_default(),
            Err(f) => panic!("{}", crate::render_text(&f.diagnostics, &files)),
        }
    }

    #[test]
    fn uniform_bool_reads_convert_once() {
        let w = fragment_wgsl(
            "#version 330 core\nstruct L { bool on; vec3 c; bvec2 m; };\nuniform L lights[2];\nuniform bool fog;\nout vec4 o;\n\
             void main() { vec3 c = vec3(0.0); for (int i = 0; i < 2; ++i) { if (!lights[i].on) continue; c += lights[i].c; }\n\
             if (fog && lights[1].m.y) c *= 0.5; o = vec4(c, 1.0); }\n",
        );
        assert!(w.contains("on: u32") && w.contains("m: vec2<u32>"), "bools stored as u32:\n{w}");
        assert!(w.contains("bool(") && !w.contains("bool(bool("), "one conversion per read:\n{w}");
    }

    #[test]
    fn whole_struct_reads_still_convert() {
        // A whole struct copied out of the block needs the rebuilt function (no in-place patch).
        let w = fragment_wgsl(
            "#version 330 core\nstruct L { bool on; vec3 c; };\nuniform L lights[2];\nout vec4 o;\n\
             void main() { L l = lights[1]; o = l.on ? vec4(l.c, 1.0) : vec4(0.0); }\n",
        );
        assert!(w.contains("on: u32"), "{w}");
    }

    #[test]
    fn a_local_hiding_a_bool_uniform_is_not_converted() {
        // `on` is a float here: wrapping it in bool() would turn 0.25 into 1.0.
        let w = fragment_wgsl("#version 330 core\nuniform bool on;\nout vec4 o;\nvoid main() { float on = 0.25; o = vec4(on); }\n");
        assert!(!w.contains("bool("), "{w}");
    }
}
