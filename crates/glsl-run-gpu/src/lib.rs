//! glsl-run's runtime: the only crate that depends on wgpu.
//!
//! It takes a program translated by `glsl-run-front` and draws it headless with OpenGL's render
//! state: [`Gpu`] (a device on whatever adapter exists), [`Program`] (pipelines from the WGSL and
//! the reflection), [`Uniforms`] (buffers written by GL name at std140 offsets), [`Texture`]s
//! bound per texture unit, [`Target`] (an RGBA8 linear framebuffer, optionally multisampled, with
//! an optional depth buffer) and [`Gpu::draw`]. Read-back images are upright ([`Target::read`]).
//!
//! OpenGL conventions kept here (the shader side is in the front end's ARCHITECTURE notes):
//! the front face is `Cw` because the vertex stage flips y; depth test off until enabled, `LESS`,
//! clear depth 1.0; culling off; flat varyings take the *last* vertex of a primitive (vertices are
//! rotated, keeping the winding); triangle fans are expanded to lists.
//!
//! A `Gpu` may be shared by threads. On wgpu's GL backend their calls are serialised inside
//! this crate (see `serial.rs`): every method that reaches wgpu, and every drop of a type that
//! holds wgpu objects, takes the device's lock itself, so no caller can get it wrong.
//!
//! Compiled for `wasm32` (glsl-run-web), the same types run on the browser's WebGPU: the device
//! comes from `Gpu::in_browser`, a read-back is awaited (`Target::read_in_browser`) and error
//! scopes are settled after the frame (`Gpu::settle`), since nothing may block there
//! (`browser.rs`).

#[cfg(target_arch = "wasm32")]
mod browser;
mod draw;
mod program;
mod serial;
mod texture;
mod uniforms;

pub use draw::{SiteRecords, Target, Uploaded};
pub use glsl_run_inputs::{Cull, DrawState, Filter, TextureDesc, TextureDim, Topology, UniformValue, VertexAttribute, VertexInput, VertexValues, Wrap};
pub use program::Program;
pub use texture::{Texture, TextureUnits};
pub use uniforms::{SetError, Uniforms};

use serial::{Held, Serialised};
use std::sync::Arc;

/// Which wgpu backend to use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum BackendChoice {
    /// A hardware GPU if there is one, else the best CPU driver (see [`Gpu::new`]).
    #[default]
    Auto,
    Vulkan,
    Gl,
}

#[derive(Clone, Debug)]
pub struct AdapterInfo {
    pub name: String,
    pub backend: String,
    pub device_type: String,
    pub driver: String,
    pub is_cpu: bool,
}

#[derive(Clone, Debug, thiserror::Error)]
pub enum GpuError {
    #[error(
        "no graphics adapter found{which}; on a Linux machine without a GPU install Mesa's software drivers: `apt-get install mesa-vulkan-drivers` (Vulkan, lavapipe) or `libegl-mesa0 libgl1-mesa-dri` (OpenGL, llvmpipe)"
    )]
    NoAdapter { which: String },
    #[error("cannot open the {adapter} device: {why}")]
    Device { adapter: String, why: String },
    #[error("wgpu rejected the {what}: {why}")]
    Rejected { what: String, why: String },
    #[error("{0}")]
    Input(String),
    /// The device could not allocate what the {what} needs (a resource limit, not a mistake in
    /// the program).
    #[error("out of device memory for the {what}")]
    OutOfMemory { what: String },
}

#[cfg(not(target_arch = "wasm32"))]
fn backends(choice: BackendChoice) -> wgpu::Backends {
    match choice {
        BackendChoice::Auto => wgpu::Backends::VULKAN | wgpu::Backends::GL,
        BackendChoice::Vulkan => wgpu::Backends::VULKAN,
        BackendChoice::Gl => wgpu::Backends::GL,
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn instance(choice: BackendChoice) -> wgpu::Instance {
    let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
    desc.backends = backends(choice);
    desc.flags = wgpu::InstanceFlags::empty();
    wgpu::Instance::new(desc)
}

fn info_of(a: &wgpu::Adapter) -> AdapterInfo {
    let i = a.get_info();
    AdapterInfo {
        name: i.name.clone(),
        backend: format!("{:?}", i.backend).to_lowercase(),
        device_type: format!("{:?}", i.device_type),
        driver: format!("{} {}", i.driver, i.driver_info).trim().to_string(),
        is_cpu: i.device_type == wgpu::DeviceType::Cpu || i.name.contains("llvmpipe") || i.name.contains("lavapipe"),
    }
}

/// Every adapter wgpu finds on the Vulkan and GL backends.
#[cfg(not(target_arch = "wasm32"))]
pub fn adapters() -> Vec<AdapterInfo> {
    let inst = instance(BackendChoice::Auto);
    pollster::block_on(inst.enumerate_adapters(wgpu::Backends::VULKAN | wgpu::Backends::GL)).iter().map(info_of).collect()
}

/// The limits of a device that glsl-run's callers ask about (wgpu's names).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DeviceLimits {
    pub max_inter_stage_shader_variables: u32,
    pub max_uniform_buffer_binding_size: u64,
    pub max_sampled_textures_per_shader_stage: u32,
    pub max_samplers_per_shader_stage: u32,
    pub max_texture_dimension_2d: u32,
    pub max_color_attachments: u32,
    pub max_vertex_attributes: u32,
}

/// A device and its queue, shared by every program and target drawn with it, and by threads
/// (on GL, one at a time: see `serial.rs`).
pub struct Gpu {
    /// The device and queue, reached only through `device.hold()`.
    device: Serialised,
    pub info: AdapterInfo,
    /// 1×1 (0, 0, 0, 1) textures for units with nothing bound (GL samples an incomplete texture
    /// as black with alpha 1); one per dimension.
    pub(crate) fallbacks: texture::Fallbacks,
    /// Whether the adapter has cube-map array textures (GLSL's `samplerCubeArray`).
    cube_arrays: bool,
}

impl Gpu {
    /// Opens a device. `Auto` prefers a hardware GPU; on a machine with only Mesa's CPU drivers it
    /// takes llvmpipe through wgpu's GL backend, which renders the lecture scenes faster than
    /// lavapipe (see README, "Rendering speed"), then lavapipe. (In a browser: `Gpu::in_browser`.)
    #[cfg(not(target_arch = "wasm32"))]
    pub fn new(choice: BackendChoice) -> Result<Gpu, GpuError> {
        let inst = instance(choice);
        let all = pollster::block_on(inst.enumerate_adapters(backends(choice)));
        let rank = |a: &wgpu::Adapter| {
            let i = a.get_info();
            let hw = matches!(i.device_type, wgpu::DeviceType::DiscreteGpu | wgpu::DeviceType::IntegratedGpu);
            let backend_pref = match (choice, i.backend) {
                (BackendChoice::Auto, wgpu::Backend::Gl) if !hw => 0,
                (BackendChoice::Auto, wgpu::Backend::Vulkan) if hw => 0,
                _ => 1,
            };
            (if hw { 0 } else { 1 }, backend_pref)
        };
        let Some(adapter) = all.into_iter().min_by_key(rank) else {
            let which = match choice {
                BackendChoice::Auto => String::new(),
                BackendChoice::Vulkan => " on the Vulkan backend".into(),
                BackendChoice::Gl => " on the GL backend".into(),
            };
            return Err(GpuError::NoAdapter { which });
        };
        pollster::block_on(Gpu::open(adapter))
    }

    /// A device on `adapter` with every limit it has (the native adapters and the browser's).
    async fn open(adapter: wgpu::Adapter) -> Result<Gpu, GpuError> {
        let info = info_of(&adapter);
        let limits = adapter.limits();
        // gl_PrimitiveID in a fragment shader (WGSL's `primitive_index`) where the adapter has it
        // (Vulkan: the geometry-shader feature); elsewhere wgpu refuses such a shader by name.
        // Vertex-stage storage writes: the NaN/infinity check of vertex shaders.
        let optional_features = wgpu::Features::PRIMITIVE_INDEX | wgpu::Features::VERTEX_WRITABLE_STORAGE | wgpu::Features::SHADER_F64;
        let desc = wgpu::DeviceDescriptor {
            label: Some("glsl-run"),
            required_features: adapter.features() & optional_features,
            required_limits: limits,
            experimental_features: wgpu::ExperimentalFeatures::disabled(),
            memory_hints: wgpu::MemoryHints::Performance,
            trace: wgpu::Trace::Off,
        };
        let (device, queue) = adapter.request_device(&desc).await.map_err(|e| GpuError::Device { adapter: info.name.clone(), why: e.to_string() })?;
        // Errors are caught with error scopes where they can occur; anything else is reported,
        // never a panic.
        device.on_uncaptured_error(Arc::new(|e| eprintln!("glsl-run: unexpected wgpu error: {e}")));
        let device = Serialised::new(device, queue, info.backend == "gl");
        let cube_arrays = adapter.get_downlevel_capabilities().flags.contains(wgpu::DownlevelFlags::CUBE_ARRAY_TEXTURES);
        let fallbacks = texture::Fallbacks::new(&device.hold(), cube_arrays);
        Ok(Gpu { device, info, fallbacks, cube_arrays })
    }

    /// Whether the adapter has cube-map array textures (wgpu's downlevel flag CUBE_ARRAY_TEXTURES).
    pub fn has_cube_arrays(&self) -> bool {
        self.cube_arrays
    }

    /// Whether the device computes with 64-bit floats (GLSL's `double`: wgpu's SHADER_F64).
    pub fn has_doubles(&self) -> bool {
        self.device.hold().device().features().contains(wgpu::Features::SHADER_F64)
    }

    /// The device's limits.
    pub fn limits(&self) -> DeviceLimits {
        let l = self.device.limits();
        DeviceLimits {
            max_inter_stage_shader_variables: l.max_inter_stage_shader_variables,
            max_uniform_buffer_binding_size: l.max_uniform_buffer_binding_size,
            max_sampled_textures_per_shader_stage: l.max_sampled_textures_per_shader_stage,
            max_samplers_per_shader_stage: l.max_samplers_per_shader_stage,
            max_texture_dimension_2d: l.max_texture_dimension_2d,
            max_color_attachments: l.max_color_attachments,
            max_vertex_attributes: l.max_vertex_attributes,
        }
    }

    /// Waits until the device is idle.
    pub fn wait(&self) {
        let _ = self.device.hold().wait_idle();
    }
}

/// Frees, under the device's lock, what dropped resources left on the release list; the device,
/// queue and incomplete textures go after it. Nothing else can reach the device then: every
/// call needs `&Gpu`, and a resource that outlives it only adds to the list when dropped.
impl Drop for Gpu {
    fn drop(&mut self) {
        let _held = self.device.hold();
    }
}

impl Held<'_> {
    /// Runs `f` inside an out-of-memory and a validation error scope: running out of memory
    /// becomes `GpuError::OutOfMemory` (what a validation error that follows from it is
    /// reported as too), any other wgpu error `GpuError::Rejected`. In a browser the scopes'
    /// answers arrive on its event loop: they are kept and `Gpu::settle` reports them.
    #[cfg(not(target_arch = "wasm32"))]
    pub(crate) fn checked<T>(&self, what: &str, f: impl FnOnce() -> T) -> Result<T, GpuError> {
        let memory = self.device().push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let validation = self.device().push_error_scope(wgpu::ErrorFilter::Validation);
        let v = f();
        let invalid = pollster::block_on(validation.pop());
        if pollster::block_on(memory.pop()).is_some() {
            return Err(GpuError::OutOfMemory { what: what.to_string() });
        }
        match invalid {
            None => Ok(v),
            Some(e) => Err(GpuError::Rejected { what: what.to_string(), why: error_text(&e) }),
        }
    }
}

fn error_text(e: &wgpu::Error) -> String {
    let mut s = e.to_string();
    let mut src = std::error::Error::source(e);
    while let Some(c) = src {
        let t = c.to_string();
        if !s.contains(&t) {
            s.push_str(": ");
            s.push_str(&t);
        }
        src = c.source();
    }
    s
}
