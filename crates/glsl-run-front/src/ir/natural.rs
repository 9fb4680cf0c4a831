//! Every type of a stage's module given WGSL's natural layout, and the types that then become
//! equal merged into one.
//!
//! naga's GLSL front end lays a struct out by std140 where it is declared and by the block's
//! rules where a uniform block holds it, so one GL type can become two naga types that differ
//! only in an array stride or a member offset: `struct Outer { Inner b[2]; }` holds an
//! `Inner` array of stride 16 (std140 rounds an array's alignment up to 16), while the value
//! `Inner[2](...)` is an array of stride 8, and naga's validator then refuses the constructor
//! `Outer(Inner[2](...))`, the assignment `o.b = t`, or a local copy of a uniform `Outer`.
//! The WGSL written from the module has neither strides nor offsets (a WGSL type has one
//! layout, the natural one), so those numbers mean nothing in the output: giving every array
//! and struct its natural layout changes no WGSL and makes the two types one. The uniform
//! blocks' mirror types (`ir.rs`) are laid out naturally already, and stay as they are.

use super::round_up;
use naga::{ArraySize, Handle, Module, StructMember, Type, TypeInner};

/// Natural alignment and size of a type that holds no other type, `None` for the others.
pub(super) fn leaf_layout(inner: &TypeInner) -> Option<(u32, u32)> {
    let vector = |size: naga::VectorSize, width: u32| match size {
        naga::VectorSize::Bi => (2 * width, 2 * width),
        naga::VectorSize::Tri => (4 * width, 3 * width),
        naga::VectorSize::Quad => (4 * width, 4 * width),
    };
    match *inner {
        TypeInner::Scalar(s) | TypeInner::Atomic(s) => Some((u32::from(s.width), u32::from(s.width))),
        TypeInner::Vector { size, scalar } => Some(vector(size, u32::from(scalar.width))),
        TypeInner::Matrix { columns, rows, scalar } => {
            let (column_align, _) = vector(rows, u32::from(scalar.width));
            Some((column_align, column_align * columns as u32))
        }
        _ => None,
    }
}

/// Whether some struct has an array member: the only place naga's front end lays a type out
/// other than naturally (a scalar or 2-vector array member is a `vec4` array already, `ir.rs`
/// and `rewrite.rs`; `matCx2` members are `matCx4`). Checked first, as most stages have none.
fn may_be_unnatural(module: &Module) -> bool {
    module.types.iter().any(|(_, t)| match &t.inner {
        TypeInner::Struct { members, .. } => members.iter().any(|m| matches!(module.types[m.ty].inner, TypeInner::Array { .. })),
        _ => false,
    })
}

/// Gives every array and struct type its natural layout (see the module's comment), merging
/// types that become equal; then points every use of a merged type at the one kept.
pub(crate) fn natural_layouts(module: &mut Module) {
    if !may_be_unnatural(module) {
        return;
    }
    let handles: Vec<Handle<Type>> = module.types.iter().map(|(h, _)| h).collect();
    // Per type index: the type its uses become, and that type's natural alignment and size.
    let mut kept: Vec<Handle<Type>> = Vec::with_capacity(handles.len());
    let mut layouts: Vec<(u32, u32)> = Vec::with_capacity(handles.len());
    // Later types already retired (their natural form was found earlier), with the one kept.
    let mut retired_ahead: Vec<(usize, Handle<Type>)> = Vec::new();
    let mut merged = false;
    for &h in &handles {
        let index = h.index();
        if let Some(&(_, to)) = retired_ahead.iter().find(|(i, _)| *i == index) {
            kept.push(to);
            layouts.push(layouts[to.index()]);
            continue;
        }
        let old = module.types[h].clone();
        let kept_of = |x: Handle<Type>| kept[x.index()];
        let (inner, layout) = match &old.inner {
            TypeInner::Array { base, size, .. } => {
                let base = kept_of(*base);
                let (align, elem_size) = layouts[base.index()];
                let stride = round_up(elem_size, align);
                let total = match size {
                    ArraySize::Constant(n) => n.get() * stride,
                    _ => stride,
                };
                (TypeInner::Array { base, size: *size, stride }, (align, total))
            }
            TypeInner::Struct { members, .. } => {
                let (mut at, mut struct_align) = (0, 1);
                let members: Vec<StructMember> = members
                    .iter()
                    .map(|m| {
                        let ty = kept_of(m.ty);
                        let (align, size) = layouts[ty.index()];
                        let offset = round_up(at, align);
                        at = offset + size;
                        struct_align = struct_align.max(align);
                        StructMember { ty, offset, ..m.clone() }
                    })
                    .collect();
                let span = round_up(at, struct_align);
                (TypeInner::Struct { members, span }, (struct_align, span))
            }
            TypeInner::Pointer { base, space } => (TypeInner::Pointer { base: kept_of(*base), space: *space }, (1, 0)),
            TypeInner::BindingArray { base, size } => (TypeInner::BindingArray { base: kept_of(*base), size: *size }, (1, 0)),
            other => (other.clone(), leaf_layout(other).unwrap_or((1, 0))),
        };
        layouts.push(layout);
        let new = Type { name: old.name.clone(), inner };
        if new == old {
            kept.push(h);
            continue;
        }
        let retire = |module: &mut Module, r: Handle<Type>| {
            let dummy = Type { name: Some(format!("GlslRunMerged{}", r.index())), inner: TypeInner::Scalar(naga::Scalar::U32) };
            module.types.replace(r, dummy);
        };
        match module.types.get(&new) {
            // Its natural form is an earlier type: use that one (the WGSL output writes struct
            // types only, so the retired one, a named scalar, is not seen).
            Some(earlier) if earlier < h => {
                retire(module, h);
                kept.push(earlier);
                merged = true;
            }
            // A later type is its natural form: this one takes its place.
            Some(later) => {
                retire(module, later);
                module.types.replace(h, new);
                retired_ahead.push((later.index(), h));
                kept.push(h);
                merged = true;
            }
            None => {
                module.types.replace(h, new);
                kept.push(h);
            }
        }
    }
    if merged {
        point_uses(module, &kept);
    }
}

/// Points every type handle outside the type arena at `kept[handle]`.
fn point_uses(module: &mut Module, kept: &[Handle<Type>]) {
    let map = |h: &mut Handle<Type>| *h = kept[h.index()];
    let expression = |e: &mut naga::Expression| match e {
        naga::Expression::Compose { ty, .. }
        | naga::Expression::ZeroValue(ty)
        | naga::Expression::AtomicResult { ty, .. }
        | naga::Expression::WorkGroupUniformLoadResult { ty }
        | naga::Expression::SubgroupOperationResult { ty } => map(ty),
        _ => {}
    };
    for (_, c) in module.constants.iter_mut() {
        map(&mut c.ty);
    }
    for (_, o) in module.overrides.iter_mut() {
        map(&mut o.ty);
    }
    for (_, g) in module.global_variables.iter_mut() {
        map(&mut g.ty);
    }
    for (_, e) in module.global_expressions.iter_mut() {
        expression(e);
    }
    let function = |f: &mut naga::Function| {
        for a in &mut f.arguments {
            map(&mut a.ty);
        }
        if let Some(r) = &mut f.result {
            map(&mut r.ty);
        }
        for (_, l) in f.local_variables.iter_mut() {
            map(&mut l.ty);
        }
        for (_, e) in f.expressions.iter_mut() {
            expression(e);
        }
    };
    for (_, f) in module.functions.iter_mut() {
        function(f);
    }
    for ep in &mut module.entry_points {
        function(&mut ep.function);
        if let Some(mesh) = &mut ep.mesh_info {
            map(&mut mesh.vertex_output_type);
            map(&mut mesh.primitive_output_type);
        }
    }
    let special = &mut module.special_types;
    for h in [
        &mut special.ray_desc,
        &mut special.ray_intersection,
        &mut special.ray_vertex_return,
        &mut special.external_texture_params,
        &mut special.external_texture_transfer_function,
    ]
    .into_iter()
    .flatten()
    {
        map(h);
    }
    for (_, h) in special.predeclared_types.iter_mut() {
        map(h);
    }
}
