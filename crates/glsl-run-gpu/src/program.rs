//! A translated program on the device: shader modules, the bind group layout the reflection
//! describes, and render pipelines made on demand for each combination of render state.

use crate::serial::{Held, OnDevice};
use crate::{Gpu, GpuError};
use glsl_run_front::{Reflection, Stage, Translation};
use glsl_run_inputs::{Cull, Topology};
use std::collections::HashMap;
use std::num::NonZeroU64;
use std::sync::{Arc, Mutex};

/// The render state a pipeline depends on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) struct PipelineKey {
    pub topology: Topology,
    /// `None`: the target has no depth buffer.
    pub depth: Option<bool>,
    pub samples: u32,
    pub cull: Cull,
}

pub struct Program {
    pub reflection: Arc<Reflection>,
    pub(crate) on_device: OnDevice<ProgramObjects>,
    /// Flat varyings take GL's last vertex: draws rotate primitives when this is set.
    pub(crate) has_flat: bool,
    /// Distinguishes programs in the bind-group cache of [`crate::Uniforms`].
    pub(crate) id: u64,
}

/// A program's wgpu objects.
pub(crate) struct ProgramObjects {
    vs: wgpu::ShaderModule,
    fs: Option<wgpu::ShaderModule>,
    pub(crate) bind_layout: wgpu::BindGroupLayout,
    layout: wgpu::PipelineLayout,
    pipelines: Mutex<HashMap<PipelineKey, Arc<wgpu::RenderPipeline>>>,
}

static NEXT_PROGRAM_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

fn stages_visibility(stages: &[Stage]) -> wgpu::ShaderStages {
    let mut v = wgpu::ShaderStages::empty();
    for s in stages {
        v |= match s {
            Stage::Vertex => wgpu::ShaderStages::VERTEX,
            Stage::Fragment => wgpu::ShaderStages::FRAGMENT,
        };
    }
    v
}

pub(crate) fn vertex_format(gl_type: &str) -> Option<(wgpu::VertexFormat, u32)> {
    use wgpu::VertexFormat as F;
    Some(match gl_type {
        "float" => (F::Float32, 1),
        "vec2" => (F::Float32x2, 2),
        "vec3" => (F::Float32x3, 3),
        "vec4" => (F::Float32x4, 4),
        "int" => (F::Sint32, 1),
        "ivec2" => (F::Sint32x2, 2),
        "ivec3" => (F::Sint32x3, 3),
        "ivec4" => (F::Sint32x4, 4),
        "uint" => (F::Uint32, 1),
        "uvec2" => (F::Uint32x2, 2),
        "uvec3" => (F::Uint32x3, 3),
        "uvec4" => (F::Uint32x4, 4),
        _ => return None,
    })
}

/// A vertex input as WebGPU reads it: the format of one column, its components, and the
/// columns (a `matCxR` attribute is C inputs of R floats at consecutive locations; anything
/// else is one).
pub(crate) fn vertex_columns(gl_type: &str) -> Option<(wgpu::VertexFormat, u32, u32)> {
    // A double input (GLSL 4.10) reads 32-bit floats, which the shader widens: WebGPU has no
    // 64-bit vertex formats.
    if let Some(single) = gl_type.strip_prefix('d').filter(|t| t.starts_with("vec") || t.starts_with("mat")) {
        return vertex_columns(single);
    }
    if gl_type == "double" {
        return vertex_columns("float");
    }
    if let Some((f, n)) = vertex_format(gl_type) {
        return Some((f, n, 1));
    }
    // An array (`vec4[2]`, `mat4[3]`): its elements' columns one after the other.
    if let Some((elem, len)) = gl_type.strip_suffix(']').and_then(|t| t.rsplit_once('['))
        && let Ok(len) = len.parse::<u32>()
        && !elem.ends_with(']')
    {
        let (f, rows, cols) = vertex_columns(elem)?;
        return Some((f, rows, cols.checked_mul(len)?));
    }
    let dims = gl_type.strip_prefix("mat")?;
    let (cols, rows) = match dims.split_once('x') {
        Some((c, r)) => (c.parse::<u32>().ok()?, r.parse::<u32>().ok()?),
        None => {
            let n = dims.parse::<u32>().ok()?;
            (n, n)
        }
    };
    if !(2..=4).contains(&cols) || !(2..=4).contains(&rows) {
        return None;
    }
    let (f, _) = vertex_format(&format!("vec{rows}"))?;
    Some((f, rows, cols))
}

pub(crate) fn view_dimension(dim: &str) -> wgpu::TextureViewDimension {
    match dim {
        "1d" => wgpu::TextureViewDimension::D1,
        "2d-array" => wgpu::TextureViewDimension::D2Array,
        "3d" => wgpu::TextureViewDimension::D3,
        "cube" => wgpu::TextureViewDimension::Cube,
        "cube-array" => wgpu::TextureViewDimension::CubeArray,
        _ => wgpu::TextureViewDimension::D2,
    }
}

impl Program {
    /// Puts a translated program on the device (a single fragment stage needs a vertex stage
    /// next to it: translate the pair).
    pub fn new(gpu: &Gpu, t: &Translation) -> Result<Program, GpuError> {
        let vs_out = t.stage(Stage::Vertex).ok_or_else(|| GpuError::Input("the program has no vertex shader".into()))?;
        let fs = t.stage(Stage::Fragment).map(|f| f.wgsl.as_str());
        if t.stages.iter().any(|s| s.uses_double()) && !gpu.has_doubles() {
            return Err(GpuError::Input(format!(
                "the program computes with `double`, and this adapter ({} on {}) has no 64-bit floats (wgpu's SHADER_F64): Vulkan drivers such as lavapipe have them (`--backend vulkan`)",
                gpu.info.name, gpu.info.backend
            )));
        }
        if let Some(tx) = t.reflection.textures.iter().find(|tx| tx.dimension == "cube-array")
            && !gpu.has_cube_arrays()
        {
            return Err(GpuError::Input(format!(
                "`{}` is a cube-map array sampler, and this adapter ({} on {}) has no cube-map array textures (wgpu's downlevel flag CUBE_ARRAY_TEXTURES)",
                tx.name, gpu.info.name, gpu.info.backend
            )));
        }
        if gpu.info.backend == "gl" && t.stages.iter().any(|s| s.uses_sample_mask()) {
            return Err(GpuError::Input(
                "the fragment shader uses the sample mask (`gl_SampleMaskIn` or `gl_SampleMask`), which wgpu's OpenGL backend cannot pass: naga's GLSL writer declares it as a `uint`, where GLSL has an `int` array (gfx-rs/wgpu#6085); the Vulkan backend has it (`--backend vulkan`)"
                    .into(),
            ));
        }
        Program::from_wgsl(gpu, &vs_out.wgsl, fs, t.reflection.clone())
    }

    /// A program from WGSL written elsewhere (entry points `main`) that follows `reflection`'s
    /// bindings and locations, e.g. a hand-written baseline for benchmarks.
    pub fn from_wgsl(gpu: &Gpu, vs_wgsl: &str, fs_wgsl: Option<&str>, reflection: Reflection) -> Result<Program, GpuError> {
        let held = gpu.device.hold();
        let reflection = Arc::new(reflection);
        let module = |label: &str, src: &str| {
            held.checked(&format!("{label} shader"), || {
                held.device().create_shader_module(wgpu::ShaderModuleDescriptor { label: Some(label), source: wgpu::ShaderSource::Wgsl(src.into()) })
            })
        };
        let vs = module("vertex", vs_wgsl)?;
        let fs = match fs_wgsl {
            Some(f) => Some(module("fragment", f)?),
            None => None,
        };
        let mut entries = Vec::new();
        for b in &reflection.uniform_buffers {
            entries.push(wgpu::BindGroupLayoutEntry {
                binding: b.binding,
                visibility: stages_visibility(&b.stages),
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: NonZeroU64::new(u64::from(b.size)),
                },
                count: None,
            });
        }
        for tx in &reflection.textures {
            let visibility = stages_visibility(&tx.stages);
            let sample_type = match tx.sample_type.as_str() {
                "int" => wgpu::TextureSampleType::Sint,
                "uint" => wgpu::TextureSampleType::Uint,
                "depth" => wgpu::TextureSampleType::Depth,
                _ => wgpu::TextureSampleType::Float { filterable: !tx.multisampled },
            };
            entries.push(wgpu::BindGroupLayoutEntry {
                binding: tx.texture_binding,
                visibility,
                ty: wgpu::BindingType::Texture { sample_type, view_dimension: view_dimension(&tx.dimension), multisampled: tx.multisampled },
                count: None,
            });
            if !tx.multisampled {
                // Integer textures are not filterable: their sampler (which only a gather uses) is
                // a non-filtering one, as the fallback texture's is.
                let st = match tx.sample_type.as_str() {
                    "depth" => wgpu::SamplerBindingType::Comparison,
                    "int" | "uint" => wgpu::SamplerBindingType::NonFiltering,
                    _ => wgpu::SamplerBindingType::Filtering,
                };
                entries.push(wgpu::BindGroupLayoutEntry { binding: tx.sampler_binding, visibility, ty: wgpu::BindingType::Sampler(st), count: None });
            }
        }
        if let Some(trace) = &reflection.site_trace {
            if trace.stages.contains(&Stage::Vertex) && !held.device().features().contains(wgpu::Features::VERTEX_WRITABLE_STORAGE) {
                return Err(GpuError::Input(
                    "this adapter cannot write storage buffers from vertex shaders, which the NaN/infinity check of the vertex stage needs".into(),
                ));
            }
            entries.push(wgpu::BindGroupLayoutEntry {
                binding: trace.binding,
                visibility: stages_visibility(&trace.stages),
                ty: wgpu::BindingType::Buffer { ty: wgpu::BufferBindingType::Storage { read_only: false }, has_dynamic_offset: false, min_binding_size: None },
                count: None,
            });
        }
        let bind_layout = held.checked("bind group layout", || {
            held.device().create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor { label: Some("glsl-run group 0"), entries: &entries })
        })?;
        let layout = held.device().create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("glsl-run"),
            bind_group_layouts: &[Some(&bind_layout)],
            immediate_size: 0,
        });
        for a in &reflection.attributes {
            if vertex_columns(&a.gl_type).is_none() {
                return Err(GpuError::Input(format!("attribute `{}` has type {}, which cannot be a vertex input", a.name, a.gl_type)));
            }
        }
        let has_flat = reflection.varyings.iter().any(|v| v.interpolation == "flat");
        Ok(Program {
            reflection,
            on_device: held.keep(ProgramObjects { vs, fs, bind_layout, layout, pipelines: Mutex::new(HashMap::new()) }),
            has_flat,
            id: NEXT_PROGRAM_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
        })
    }

    pub(crate) fn pipeline(&self, held: &Held<'_>, key: PipelineKey) -> Result<Arc<wgpu::RenderPipeline>, GpuError> {
        let objects = &*self.on_device;
        if let Some(p) = objects.pipelines.lock().ok().and_then(|m| m.get(&key).cloned()) {
            return Ok(p);
        }
        // One buffer per attribute; a matrix's columns are attributes at consecutive locations
        // in its buffer.
        let attrs: Vec<(wgpu::VertexFormat, u32, u32, u32)> =
            self.reflection.attributes.iter().filter_map(|a| vertex_columns(&a.gl_type).map(|(f, n, cols)| (f, n, cols, a.location))).collect();
        let attr_descs: Vec<Vec<wgpu::VertexAttribute>> = attrs
            .iter()
            .map(|(f, n, cols, loc)| (0..*cols).map(|c| wgpu::VertexAttribute { format: *f, offset: u64::from(c * n * 4), shader_location: loc + c }).collect())
            .collect();
        let buffers: Vec<Option<wgpu::VertexBufferLayout<'_>>> = attrs
            .iter()
            .zip(&attr_descs)
            .map(|((_, n, cols, _), d)| {
                Some(wgpu::VertexBufferLayout { array_stride: u64::from(*n * *cols) * 4, step_mode: wgpu::VertexStepMode::Vertex, attributes: d })
            })
            .collect();
        let topology = match key.topology {
            Topology::Points => wgpu::PrimitiveTopology::PointList,
            Topology::Lines | Topology::LineStrip | Topology::LineLoop => wgpu::PrimitiveTopology::LineList,
            _ => wgpu::PrimitiveTopology::TriangleList,
        };
        let outputs = &self.reflection.fragment_outputs;
        let writes_color = outputs.iter().any(|o| o.location == 0);
        let max_loc = outputs.iter().map(|o| o.location).max().unwrap_or(0);
        // One RGBA8 target at location 0; outputs at other locations (gl_FragData[1], MRT)
        // are written to targets the caller never reads.
        let targets: Vec<Option<wgpu::ColorTargetState>> = (0..=max_loc)
            .map(|l| {
                let present = outputs.iter().any(|o| o.location == l);
                (l == 0 || present).then_some(wgpu::ColorTargetState {
                    format: wgpu::TextureFormat::Rgba8Unorm,
                    blend: None,
                    write_mask: if l == 0 && !writes_color { wgpu::ColorWrites::empty() } else { wgpu::ColorWrites::ALL },
                })
            })
            .collect();
        let depth_stencil = key.depth.map(|test| wgpu::DepthStencilState {
            format: wgpu::TextureFormat::Depth32Float,
            // GL writes depth only while the depth test is enabled.
            depth_write_enabled: Some(test),
            depth_compare: Some(if test { wgpu::CompareFunction::Less } else { wgpu::CompareFunction::Always }),
            stencil: wgpu::StencilState::default(),
            bias: wgpu::DepthBiasState::default(),
        });
        let cull_mode = match key.cull {
            Cull::None => None,
            Cull::Back => Some(wgpu::Face::Back),
            Cull::Front => Some(wgpu::Face::Front),
        };
        let desc = wgpu::RenderPipelineDescriptor {
            label: Some("glsl-run"),
            layout: Some(&objects.layout),
            vertex: wgpu::VertexState {
                module: &objects.vs,
                entry_point: Some("main"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                buffers: &buffers,
            },
            primitive: wgpu::PrimitiveState {
                topology,
                strip_index_format: None,
                // The vertex stage negates y (GL's bottom-left origin), which reverses the
                // winding: GL's counter-clockwise front faces are clockwise here.
                front_face: wgpu::FrontFace::Cw,
                cull_mode,
                unclipped_depth: false,
                polygon_mode: wgpu::PolygonMode::Fill,
                conservative: false,
            },
            depth_stencil,
            multisample: wgpu::MultisampleState { count: key.samples, mask: !0, alpha_to_coverage_enabled: false },
            fragment: objects.fs.as_ref().map(|fs| wgpu::FragmentState {
                module: fs,
                entry_point: Some("main"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                targets: &targets,
            }),
            multiview_mask: None,
            cache: None,
        };
        let p = Arc::new(held.checked("render pipeline", || held.device().create_render_pipeline(&desc))?);
        if let Ok(mut m) = objects.pipelines.lock() {
            m.insert(key, p.clone());
        }
        Ok(p)
    }

    /// Extra colour attachments the pipelines write (locations 1.. of MRT programs).
    pub(crate) fn extra_targets(&self) -> u32 {
        self.reflection.fragment_outputs.iter().map(|o| o.location).max().unwrap_or(0)
    }
}
