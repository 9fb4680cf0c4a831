//! The reflection of a linked program: every active uniform by its GL name (struct members and
//! array elements one by one, with std140 offsets from the layouts the std140 pass builds to),
//! the attributes, varyings, outputs, textures and uniform buffers.

use super::*;
use crate::analyze::StageSrc;
use crate::consteval::Num;
use crate::consteval::Value;
use crate::conventions::push_decimal;
use crate::ir;
use crate::link;
use crate::parse::Interp;
use crate::source::Stage;
use crate::types::{self, GlType, SampleKind, Scalar};

/// One GL-named leaf (a scalar, vector or matrix, or an array of those) of a uniform, as
/// [`leaves`] hands it on; the name is in the caller's buffer.
#[derive(Clone)]
struct Leaf<'t> {
    ty: &'t GlType,
    /// `ty`'s GL name and storage, found once per leaf of an array element's template.
    gl_type: std::borrow::Cow<'static, str>,
    storage: &'static str,
    array_size: u32,
    array_stride: u32,
    matrix_stride: u32,
    size: u32,
    offset: u32,
    /// Range of the uniform's flattened default components this leaf covers.
    comps: std::ops::Range<usize>,
}

fn basic_size(t: &GlType, layout_size: u32) -> u32 {
    let width = if t.scalar() == Some(Scalar::Double) { 8 } else { 4 };
    match t {
        GlType::Scalar(_) => width,
        GlType::Vector(_, c) => width * u32::from(*c),
        GlType::Matrix { .. } => layout_size,
        _ => layout_size,
    }
}

/// A scalar, vector or matrix.
fn is_basic(t: &GlType) -> bool {
    matches!(t, GlType::Scalar(_) | GlType::Vector(..) | GlType::Matrix { .. })
}

/// Walks the GL-named leaves of a uniform in GL's order, calling `sink` with each; `name` is a
/// buffer holding the path so far (the leaf's full name while `sink` runs). The leaf is lent
/// with a byte offset and a component shift to add to its own (an element of an array of
/// structs is its template's leaf, so many bytes and components further on).
fn leaves<'t>(
    name: &mut String,
    ty: &'t GlType,
    lay: &types::Layout,
    base: u32,
    structs: &'t types::Structs,
    comp: &mut usize,
    sink: &mut dyn FnMut(&str, &Leaf<'t>, u32, usize),
) {
    use types::Layout;
    let len = name.len();
    match (ty, lay) {
        (GlType::Array(e, n), Layout::Array { offset, stride, elem, .. }) if is_basic(e) => {
            let (size, ms) = match **elem {
                Layout::Leaf { size, matrix_stride, .. } => (size, matrix_stride),
                _ => (0, 0),
            };
            let k = e.component_count(structs) * *n as usize;
            name.push_str("[0]");
            let leaf = Leaf {
                ty: e,
                gl_type: e.name(),
                storage: storage_of(e),
                array_size: *n,
                array_stride: *stride,
                matrix_stride: ms,
                size: basic_size(e, size),
                offset: base + offset,
                comps: *comp..*comp + k,
            };
            sink(name, &leaf, 0, 0);
            *comp += k;
        }
        (GlType::Array(e, n), Layout::Array { offset, stride, elem, .. }) => {
            // Element 0 is walked once; every other element repeats its leaves `stride` bytes
            // (and its components) further on, under its own index.
            let first = *comp;
            let count = leaf_count(e, structs);
            let mut suffixes = String::with_capacity(16 * count);
            let mut template: Vec<(usize, Leaf<'t>)> = Vec::with_capacity(count);
            leaves(&mut String::with_capacity(32), e, elem, base + offset, structs, comp, &mut |sub, leaf, bytes, shift| {
                suffixes.push_str(sub);
                let comps = leaf.comps.start + shift..leaf.comps.end + shift;
                template.push((suffixes.len(), Leaf { offset: leaf.offset + bytes, comps, ..leaf.clone() }));
            });
            let per = *comp - first;
            for k in 0..*n {
                name.push('[');
                push_decimal(name, k);
                name.push(']');
                let indexed = name.len();
                let shift = k as usize * per;
                let mut from = 0;
                for (to, leaf) in &template {
                    name.truncate(indexed);
                    name.push_str(suffixes.get(from..*to).unwrap_or(""));
                    from = *to;
                    sink(name, leaf, k * stride, shift);
                }
                name.truncate(len);
            }
            *comp = first + per * *n as usize;
        }
        (GlType::Struct(sn), Layout::Struct { offset, members, .. }) => {
            if let Some(def) = structs.get(sn) {
                // std140 lays out the members that hold data (not samplers), in order.
                let data = def.members.iter().filter(|m| is_basic(&m.ty) || m.ty.component_count(structs) > 0);
                for (m, ml) in data.zip(members) {
                    name.push('.');
                    name.push_str(&m.name);
                    leaves(name, &m.ty, ml, base + offset, structs, comp, sink);
                    name.truncate(len);
                }
            }
        }
        (t, Layout::Leaf { offset, matrix_stride, size }) => {
            let k = t.component_count(structs);
            sink(
                name,
                &Leaf {
                    ty: t,
                    gl_type: t.name(),
                    storage: storage_of(t),
                    array_size: 1,
                    array_stride: 0,
                    matrix_stride: *matrix_stride,
                    size: basic_size(t, *size),
                    offset: base + offset,
                    comps: *comp..*comp + k,
                },
                0,
                0,
            );
            *comp += k;
        }
        _ => {}
    }
    name.truncate(len);
}

/// How many entries [`leaves`] gives for a type.
fn leaf_count(ty: &GlType, structs: &types::Structs) -> usize {
    match ty {
        GlType::Array(e, _) if is_basic(e) => 1,
        GlType::Array(e, n) => leaf_count(e, structs) * *n as usize,
        GlType::Struct(sn) => structs.get(sn).map_or(0, |d| d.members.iter().map(|m| leaf_count(&m.ty, structs)).sum()),
        GlType::Sampler(_) | GlType::Void => 0,
        _ => 1,
    }
}

fn storage_of(t: &GlType) -> &'static str {
    match t.scalar() {
        Some(Scalar::Int) => "i32",
        Some(Scalar::Uint | Scalar::Bool) => "u32",
        Some(Scalar::Double) => "f64",
        _ => "f32",
    }
}

fn default_json(t: &GlType, array_size: u32, data: &[Num]) -> serde_json::Value {
    use serde_json::Value as J;
    let one = |d: &[Num]| -> J {
        match t {
            GlType::Scalar(_) => d.first().map_or(J::Null, |n| n.to_json()),
            GlType::Vector(..) => J::Array(d.iter().map(|n| n.to_json()).collect()),
            GlType::Matrix { rows, .. } => J::Array(d.chunks(usize::from(*rows)).map(|c| J::Array(c.iter().map(|n| n.to_json()).collect())).collect()),
            _ => J::Null,
        }
    };
    if array_size > 1 {
        let k = data.len() / array_size as usize;
        J::Array(data.chunks(k.max(1)).map(one).collect())
    } else {
        one(data)
    }
}

/// Adds the leaves of one declared uniform (or block member), merging the locations of a
/// uniform that several stages declare: each stage's leaves come in the same order.
#[allow(clippy::too_many_arguments)]
fn add_uniform(
    out: &mut Vec<Uniform>,
    name: &mut String,
    first_stage_start: &mut Option<usize>,
    gl_name: &str,
    ty: &GlType,
    lay: &types::Layout,
    default: Option<&Value>,
    builtin: bool,
    block: Option<&str>,
    stage: Stage,
    binding: u32,
    structs: &types::Structs,
) {
    let mut comp = 0;
    // `name` is the caller's buffer, reused for every uniform.
    name.clear();
    name.push_str(gl_name);
    if let Some(start) = *first_stage_start {
        // A later stage: its leaves come in the same order as the first stage's.
        let mut k = start;
        leaves(name, ty, lay, 0, structs, &mut comp, &mut |_, leaf, bytes, _| {
            if let Some(u) = out.get_mut(k) {
                // At most one location per stage, and a program has at most two stages.
                let _ = u.locations.try_push(UniformLocation { stage, group: 0, binding, offset: leaf.offset + bytes });
            }
            k += 1;
        });
        return;
    }
    *first_stage_start = Some(out.len());
    leaves(name, ty, lay, 0, structs, &mut comp, &mut |name, leaf, bytes, shift| {
        let def = default.and_then(|v| v.data.get(leaf.comps.start + shift..leaf.comps.end + shift)).map(|d| default_json(leaf.ty, leaf.array_size, d));
        out.push(Uniform {
            gl_type: leaf.gl_type.clone(),
            storage: std::borrow::Cow::Borrowed(leaf.storage),
            name: compact_str::CompactString::new(name),
            array_size: leaf.array_size,
            array_stride: leaf.array_stride,
            matrix_stride: leaf.matrix_stride,
            size: leaf.size,
            block: block.map(str::to_string),
            builtin,
            locations: std::iter::once(UniformLocation { stage, group: 0, binding, offset: leaf.offset + bytes }).collect(),
            default: def,
        });
    });
}

pub(crate) fn build_reflection(srcs: &[StageSrc<'_>], plan: &link::Plan, layouts: &[(Stage, Vec<ir::BlockLayout>)], version: u32) -> Reflection {
    let mut buffers: Vec<UniformBuffer> = Vec::new();
    let structs_of = |st: Stage| srcs.iter().find(|s| s.stage == st).map(|s| &s.parsed.structs);
    // One entry per GL-named leaf: counted first so the list is allocated once.
    let leaf_total: usize = plan.uniforms.iter().map(|u| srcs.get(u.structs_of).map_or(1, |s| leaf_count(&u.ty, &s.parsed.structs))).sum::<usize>()
        + plan
            .blocks
            .iter()
            .map(|b| b.members.iter().map(|m| b.stages.first().and_then(|s| structs_of(*s)).map_or(1, |st| leaf_count(&m.ty, st))).sum::<usize>())
            .sum::<usize>();
    let mut uniforms: Vec<Uniform> = Vec::with_capacity(leaf_total);
    let mut name_buf = String::with_capacity(64);
    // Per stage, the blocks come in the order `block_fixes` gave them to the std140 pass (the
    // layouts' order): the default block, then the declared blocks the stage uses.
    let stage_blocks = |stage: Stage| plan.blocks.iter().filter(move |b| b.stages.contains(&stage));
    let mut add_buffer = |name: String, stage: Stage, binding: u32, size: u32| match buffers.iter_mut().find(|b| b.name == name) {
        Some(b) => b.stages.push(stage),
        None => buffers.push(UniformBuffer { name, group: 0, binding, size, stages: vec![stage] }),
    };
    for (stage, lay) in layouts {
        if let Some((_, size)) = lay.first()
            && plan.stage_uniforms(*stage).next().is_some()
        {
            add_buffer([stage.name(), " default block"].concat(), *stage, crate::conventions::DEFAULT_BLOCK_BINDING[*stage as usize], *size);
        }
        for (b, (_, size)) in stage_blocks(*stage).zip(lay.iter().skip(1)) {
            if !b.members.is_empty() {
                add_buffer(b.name.as_str().to_owned(), *stage, b.binding, *size);
            }
        }
    }
    // Default-block uniforms, program order; each stage's position of it in its block.
    let mut pos: smallvec::SmallVec<[usize; 2]> = smallvec::smallvec![0; layouts.len()];
    for u in &plan.uniforms {
        let mut start = None;
        for (si, (stage, lay)) in layouts.iter().enumerate() {
            if !u.referenced_in(*stage) {
                continue;
            }
            let k = pos[si];
            pos[si] += 1;
            if !u.active_in(*stage) {
                continue;
            }
            let (Some(structs), Some((lays, _))) = (structs_of(*stage), lay.first()) else { continue };
            let Some(l) = lays.get(k) else { continue };
            let binding = crate::conventions::DEFAULT_BLOCK_BINDING[*stage as usize];
            add_uniform(&mut uniforms, &mut name_buf, &mut start, &u.name, &u.ty, l, u.default.as_ref(), u.builtin, None, *stage, binding, structs);
        }
    }
    // Declared uniform blocks.
    for b in &plan.blocks {
        let mut starts: Vec<Option<usize>> = vec![None; b.members.len()];
        for (stage, lay) in layouts {
            // Block names are unique in the plan: the stage's block of this name is `b`.
            let Some(bi) = stage_blocks(*stage).position(|x| x.name == b.name) else { continue };
            let (Some(structs), Some((lays, _))) = (structs_of(*stage), lay.get(bi + 1)) else { continue };
            for ((m, l), start) in b.members.iter().zip(lays).zip(starts.iter_mut()) {
                let gl: std::borrow::Cow<'_, str> = match &b.instance {
                    Some(_) => [b.name.as_str(), ".", m.name.as_str()].concat().into(),
                    None => m.name.as_str().into(),
                };
                add_uniform(&mut uniforms, &mut name_buf, start, &gl, &m.ty, l, None, false, Some(&b.name), *stage, b.binding, structs);
            }
        }
    }
    let stages: Vec<Stage> = srcs.iter().map(|s| s.stage).collect();
    let attributes = plan
        .attributes
        .iter()
        .map(|a| Attribute { name: a.name.as_str().to_owned(), gl_type: a.ty.name().into_owned(), location: a.location, builtin: a.builtin })
        .collect();
    let mut varyings: Vec<Varying> = plan
        .varyings
        .iter()
        .map(|v| Varying {
            name: v.name.as_str().to_owned(),
            gl_type: v.ty.name().into_owned(),
            location: v.location,
            slots: v.slots,
            interpolation: match v.interp {
                Interp::Smooth => "smooth",
                Interp::Flat => "flat",
                Interp::NoPerspective => "noperspective",
            }
            .into(),
            sampling: v.sampling.to_string(),
        })
        .collect();
    varyings.sort_by_key(|v| v.location);
    let fragment_outputs =
        plan.outputs.iter().map(|o| FragmentOutput { name: o.name.as_str().to_owned(), gl_type: o.ty.name().into_owned(), location: o.location }).collect();
    let textures = plan
        .samplers
        .iter()
        .map(|s| Texture {
            name: s.gl_name.clone(),
            gl_type: s.ty.keyword(),
            dimension: s.ty.dimension_name().into(),
            sample_type: match s.ty.kind {
                SampleKind::Float => "float",
                SampleKind::Int => "int",
                SampleKind::Uint => "uint",
                SampleKind::Depth => "depth",
            }
            .into(),
            multisampled: s.ty.multisampled,
            group: 0,
            texture_binding: s.texture_binding,
            sampler_binding: s.sampler_binding,
            unit: 0,
            stages: s.stages.clone(),
        })
        .collect();
    let has_vertex = stages.contains(&Stage::Vertex);
    Reflection {
        glsl_version: version,
        stages,
        uniforms,
        inactive_uniforms: plan.inactive.clone(),
        uniform_buffers: buffers,
        attributes,
        varyings,
        fragment_outputs,
        textures,
        conventions: Conventions { depth_remapped: has_vertex, y_flipped: has_vertex, pipeline_front_face: "cw".into() },
        nonfinite_output: plan.nonfinite,
        site_trace: None,
    }
}

#[cfg(test)]
mod reflection_leaves {
    use super::*;
    use crate::source::SourceFile;
    use crate::translate;

    /// An array of structs holding an array of structs: every element's leaves, at std140
    /// offsets, named by GL's rules (the per-element template must shift names, offsets and
    /// nothing else).
    #[test]
    fn nested_struct_arrays() {
        let vert = "#version 330 core\nin vec4 p;\nvoid main() { gl_Position = p; }\n";
        let frag = "#version 330 core\nstruct Inner { vec3 v; float f; };\nstruct Outer { Inner items[2]; float w; };\n\
                    uniform Outer o[2];\nout vec4 c;\nvoid main() { c = vec4(o[1].items[1].v * o[0].items[0].f, o[1].w); }\n";
        let files = [SourceFile::new("t.vert", vert), SourceFile::new("t.frag", frag)];
        let t = translate(&files, &[(Stage::Vertex, 0), (Stage::Fragment, 1)]).map_err(|f| f.diagnostics).expect("translates");
        let got: Vec<(&str, u32)> = t.reflection.uniforms.iter().map(|u| (u.name.as_str(), u.locations[0].offset)).collect();
        let want = [
            ("o[0].items[0].v", 0),
            ("o[0].items[0].f", 12),
            ("o[0].items[1].v", 16),
            ("o[0].items[1].f", 28),
            ("o[0].w", 32),
            ("o[1].items[0].v", 48),
            ("o[1].items[0].f", 60),
            ("o[1].items[1].v", 64),
            ("o[1].items[1].f", 76),
            ("o[1].w", 80),
        ];
        assert_eq!(got, want);
    }
}
