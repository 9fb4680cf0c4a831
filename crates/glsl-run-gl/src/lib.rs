//! The platform's real OpenGL, headless through EGL: what glsl-run compares itself with.
//!
//! [`Gl::new`] opens a surfaceless EGL display (Mesa's llvmpipe here; the desktop's driver
//! elsewhere) and makes a 3.3+ context: core profile for modern GLSL, compatibility profile for
//! programs that use the legacy built-ins. [`GlProgram`] compiles the user's *original*,
//! unmodified GLSL. Draws take the same inputs as glsl-run's wgpu runtime (`glsl-run-inputs`):
//! vertex data by attribute name, uniform values by GL name, RGBA8 textures per unit, GL state.
//! Everything here is OpenGL's own behaviour: no conventions are emulated.
//!
//! GL contexts belong to the thread that made them: a `Gl` is neither `Send` nor `Sync`; make one
//! per thread.

use glow::HasContext;
use glsl_run_image::Image;
use glsl_run_inputs::{Cull, DrawState, Filter, TextureDesc, TextureDim, Topology, UniformValue, VertexInput, VertexValues, Wrap};
use std::collections::HashMap;
use std::rc::Rc;

#[derive(Debug, thiserror::Error)]
pub enum GlError {
    #[error("OpenGL is not available through EGL: {0}")]
    Unavailable(String),
    #[error("{0}")]
    Compile(String),
    #[error("OpenGL: {0}")]
    Call(String),
}

const EGL_PLATFORM_SURFACELESS_MESA: khronos_egl::Enum = 0x31DD;

type Egl = khronos_egl::DynamicInstance<khronos_egl::EGL1_4>;

struct Ctx {
    context: khronos_egl::Context,
    gl: glow::Context,
    legacy: Option<Legacy>,
    doubles: Option<Doubles>,
}

type UniformDvFn = unsafe extern "system" fn(i32, i32, *const f64);
type UniformMatrixDvFn = unsafe extern "system" fn(i32, i32, u8, *const f64);

/// `glUniform{1,2,3,4}dv` and `glUniformMatrix*dv` for `double` uniforms (GL 4.0; glow does not
/// load them). The matrices by (columns, rows).
#[derive(Clone, Copy)]
struct Doubles {
    vector: [UniformDvFn; 4],
    matrix: [((usize, usize), UniformMatrixDvFn); 9],
}

fn load_doubles(egl: &Egl) -> Option<Doubles> {
    let f = |name: &str| egl.get_proc_address(name);
    let v = |name: &str| f(name).map(|p| unsafe { std::mem::transmute::<extern "system" fn(), UniformDvFn>(p) });
    let m = |name: &str| f(name).map(|p| unsafe { std::mem::transmute::<extern "system" fn(), UniformMatrixDvFn>(p) });
    Some(Doubles {
        vector: [v("glUniform1dv")?, v("glUniform2dv")?, v("glUniform3dv")?, v("glUniform4dv")?],
        matrix: [
            ((2, 2), m("glUniformMatrix2dv")?),
            ((3, 3), m("glUniformMatrix3dv")?),
            ((4, 4), m("glUniformMatrix4dv")?),
            ((2, 3), m("glUniformMatrix2x3dv")?),
            ((2, 4), m("glUniformMatrix2x4dv")?),
            ((3, 2), m("glUniformMatrix3x2dv")?),
            ((3, 4), m("glUniformMatrix3x4dv")?),
            ((4, 2), m("glUniformMatrix4x2dv")?),
            ((4, 3), m("glUniformMatrix4x3dv")?),
        ],
    })
}

/// (columns, rows) of a `double` type: a scalar or vector of `n` components is (1, n).
fn double_shape(ty: u32) -> Option<(usize, usize)> {
    Some(match ty {
        glow::DOUBLE => (1, 1),
        glow::DOUBLE_VEC2 => (1, 2),
        glow::DOUBLE_VEC3 => (1, 3),
        glow::DOUBLE_VEC4 => (1, 4),
        glow::DOUBLE_MAT2 => (2, 2),
        glow::DOUBLE_MAT3 => (3, 3),
        glow::DOUBLE_MAT4 => (4, 4),
        glow::DOUBLE_MAT2x3 => (2, 3),
        glow::DOUBLE_MAT2x4 => (2, 4),
        glow::DOUBLE_MAT3x2 => (3, 2),
        glow::DOUBLE_MAT3x4 => (3, 4),
        glow::DOUBLE_MAT4x2 => (4, 2),
        glow::DOUBLE_MAT4x3 => (4, 3),
        _ => return None,
    })
}

type PointerFn = unsafe extern "system" fn(i32, u32, i32, *const std::ffi::c_void);
type NormalPointerFn = unsafe extern "system" fn(u32, i32, *const std::ffi::c_void);
type CapFn = unsafe extern "system" fn(u32);
type LoadMatrixFn = unsafe extern "system" fn(*const f32);

/// The compatibility profile's client arrays, which feed `gl_Vertex`, `gl_Normal`, `gl_Color`
/// and `gl_MultiTexCoordN` (glow does not load them).
#[derive(Clone, Copy)]
struct Legacy {
    vertex: PointerFn,
    normal: NormalPointerFn,
    color: PointerFn,
    tex_coord: PointerFn,
    enable: CapFn,
    client_active_texture: CapFn,
    matrix_mode: CapFn,
    load_matrix: LoadMatrixFn,
}

const VERTEX_ARRAY: u32 = 0x8074;
const NORMAL_ARRAY: u32 = 0x8075;
const COLOR_ARRAY: u32 = 0x8076;
const TEXTURE_COORD_ARRAY: u32 = 0x8078;
const MODELVIEW: u32 = 0x1700;
const IDENTITY: [f32; 16] = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
const PROJECTION: u32 = 0x1701;

fn load_legacy(egl: &Egl) -> Option<Legacy> {
    let f = |name: &str| egl.get_proc_address(name);
    unsafe {
        Some(Legacy {
            vertex: std::mem::transmute::<extern "system" fn(), PointerFn>(f("glVertexPointer")?),
            normal: std::mem::transmute::<extern "system" fn(), NormalPointerFn>(f("glNormalPointer")?),
            color: std::mem::transmute::<extern "system" fn(), PointerFn>(f("glColorPointer")?),
            tex_coord: std::mem::transmute::<extern "system" fn(), PointerFn>(f("glTexCoordPointer")?),
            enable: std::mem::transmute::<extern "system" fn(), CapFn>(f("glEnableClientState")?),
            client_active_texture: std::mem::transmute::<extern "system" fn(), CapFn>(f("glClientActiveTexture")?),
            matrix_mode: std::mem::transmute::<extern "system" fn(), CapFn>(f("glMatrixMode")?),
            load_matrix: std::mem::transmute::<extern "system" fn(), LoadMatrixFn>(f("glLoadMatrixf")?),
        })
    }
}

/// A headless OpenGL, with a core and (on demand) a compatibility context.
pub struct Gl {
    egl: Rc<Egl>,
    display: khronos_egl::Display,
    config: khronos_egl::Config,
    core: Option<Ctx>,
    compat: Option<Ctx>,
    /// The context made current last (true: compatibility).
    current: Option<bool>,
    pub renderer: String,
    pub version: String,
}

impl Gl {
    pub fn new() -> Result<Gl, GlError> {
        let egl = unsafe { Egl::load_required() }.map_err(|e| GlError::Unavailable(format!("cannot load libEGL: {e}")))?;
        let egl = Rc::new(egl);
        let display = match egl.upcast::<khronos_egl::EGL1_5>() {
            Some(e15) => unsafe { e15.get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, khronos_egl::DEFAULT_DISPLAY, &[khronos_egl::ATTRIB_NONE]) }.ok(),
            None => None,
        };
        let display = match display {
            Some(d) => d,
            None => unsafe { egl.get_display(khronos_egl::DEFAULT_DISPLAY) }.ok_or_else(|| GlError::Unavailable("no EGL display".into()))?,
        };
        egl.initialize(display).map_err(|e| GlError::Unavailable(format!("eglInitialize: {e}")))?;
        egl.bind_api(khronos_egl::OPENGL_API).map_err(|e| GlError::Unavailable(format!("no desktop OpenGL API: {e}")))?;
        let attrs = [khronos_egl::RENDERABLE_TYPE, khronos_egl::OPENGL_BIT, khronos_egl::SURFACE_TYPE, 0, khronos_egl::NONE];
        let config = egl
            .choose_first_config(display, &attrs)
            .map_err(|e| GlError::Unavailable(format!("eglChooseConfig: {e}")))?
            .ok_or_else(|| GlError::Unavailable("no EGL config for desktop OpenGL".into()))?;
        let mut gl = Gl { egl, display, config, core: None, compat: None, current: None, renderer: String::new(), version: String::new() };
        gl.make_current(false)?;
        let ctx = gl.ctx();
        let (renderer, version) = unsafe { (ctx.get_parameter_string(glow::RENDERER), ctx.get_parameter_string(glow::VERSION)) };
        gl.renderer = renderer;
        gl.version = version;
        Ok(gl)
    }

    fn create_context(&self, compat: bool) -> Result<Ctx, GlError> {
        let profile = if compat { khronos_egl::CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT } else { khronos_egl::CONTEXT_OPENGL_CORE_PROFILE_BIT };
        let mut last = String::new();
        for (major, minor) in [(4, 5), (4, 1), (3, 3)] {
            let attrs = [
                khronos_egl::CONTEXT_MAJOR_VERSION,
                major,
                khronos_egl::CONTEXT_MINOR_VERSION,
                minor,
                khronos_egl::CONTEXT_OPENGL_PROFILE_MASK,
                profile,
                khronos_egl::NONE,
            ];
            match self.egl.create_context(self.display, self.config, None, &attrs) {
                Ok(context) => {
                    self.egl
                        .make_current(self.display, None, None, Some(context))
                        .map_err(|e| GlError::Unavailable(format!("eglMakeCurrent without a surface: {e}")))?;
                    let egl = self.egl.clone();
                    let gl =
                        unsafe { glow::Context::from_loader_function(|s| egl.get_proc_address(s).map_or(std::ptr::null(), |f| f as *const std::ffi::c_void)) };
                    let legacy = if compat { load_legacy(&self.egl) } else { None };
                    let doubles = load_doubles(&self.egl);
                    return Ok(Ctx { context, gl, legacy, doubles });
                }
                Err(e) => last = e.to_string(),
            }
        }
        let which = if compat { "compatibility" } else { "core" };
        Err(GlError::Unavailable(format!("no OpenGL 3.3+ {which}-profile context: {last}")))
    }

    /// Makes a context current. Always calls eglMakeCurrent: wgpu's GL backend, in the same
    /// process, makes its own context current (and releases it) around its work.
    fn make_current(&mut self, compat: bool) -> Result<(), GlError> {
        let slot_empty = if compat { self.compat.is_none() } else { self.core.is_none() };
        if slot_empty {
            let c = self.create_context(compat)?;
            if compat {
                self.compat = Some(c);
            } else {
                self.core = Some(c);
            }
        }
        let ctx = if compat { self.compat.as_ref() } else { self.core.as_ref() };
        let ctx = ctx.ok_or_else(|| GlError::Unavailable("no context".into()))?;
        self.egl.make_current(self.display, None, None, Some(ctx.context)).map_err(|e| GlError::Call(format!("eglMakeCurrent: {e}")))?;
        self.current = Some(compat);
        Ok(())
    }

    fn doubles(&self) -> Option<Doubles> {
        match self.current {
            Some(true) => self.compat.as_ref().and_then(|c| c.doubles),
            Some(false) => self.core.as_ref().and_then(|c| c.doubles),
            None => None,
        }
    }

    fn legacy(&self) -> Option<Legacy> {
        match self.current {
            Some(true) => self.compat.as_ref().and_then(|c| c.legacy),
            _ => None,
        }
    }

    fn ctx(&self) -> &glow::Context {
        let c = match self.current {
            Some(true) => self.compat.as_ref(),
            _ => self.core.as_ref(),
        };
        // A context always exists once `new` succeeded; `core` is made there.
        &c.or(self.core.as_ref()).or(self.compat.as_ref()).expect("a current GL context: every caller runs make_current first").gl
    }
}

impl Drop for Gl {
    fn drop(&mut self) {
        let _ = self.egl.make_current(self.display, None, None, None);
        for c in [self.core.take(), self.compat.take()].into_iter().flatten() {
            let _ = self.egl.destroy_context(self.display, c.context);
        }
        // No eglTerminate: the surfaceless display is the process's one display of that
        // platform, and wgpu's GL backend may be using it too.
    }
}

/// Whether a program needs the compatibility profile (legacy built-ins, GLSL < 1.40).
pub fn needs_compatibility(sources: &[&str]) -> bool {
    sources.iter().any(|s| {
        let mut version = 110;
        let mut compat = false;
        for l in s.lines() {
            let t = l.trim();
            if let Some(rest) = t.strip_prefix("#version") {
                let mut w = rest.split_whitespace();
                version = w.next().and_then(|v| v.parse().ok()).unwrap_or(110);
                compat = w.next() == Some("compatibility");
                break;
            }
        }
        version < 140 || compat
    })
}

struct ActiveUniform {
    location: glow::UniformLocation,
    ty: u32,
    size: i32,
}

/// A linked GL program from the original GLSL.
/// A draw's inputs on the GL side (see [`Gl::prepare`]).
pub struct GlDraw {
    vao: glow::VertexArray,
    vbos: Vec<glow::Buffer>,
    ubos: Vec<(u32, glow::Buffer)>,
    ebo: Option<(glow::Buffer, i32)>,
    count: i32,
    mode: u32,
    /// The fixed-function model-view and projection matrices (compatibility programs).
    matrices: [Vec<f32>; 2],
    compat: bool,
}

pub struct GlProgram {
    program: glow::Program,
    compat: bool,
    uniforms: HashMap<String, ActiveUniform>,
    blocks: Vec<Block>,
}

struct Block {
    binding: u32,
    size: i32,
    members: Vec<(String, i32, i32, i32, u32)>, // name, offset, array stride, matrix stride, type
}

/// A framebuffer: RGBA8 (GL's default framebuffer format), optional depth, optional MSAA.
pub struct GlTarget {
    pub width: u32,
    pub height: u32,
    /// Colour draw buffers (fragment output locations 0..outputs).
    pub outputs: u32,
    fbo: glow::Framebuffer,
    resolve: Option<(glow::Framebuffer, glow::Renderbuffer)>,
    buffers: Vec<glow::Renderbuffer>,
    compat: bool,
}

pub struct GlTexture {
    texture: glow::Texture,
    target: u32,
    compat: bool,
}

fn components(ty: u32) -> usize {
    if let Some((c, r)) = double_shape(ty) {
        return c * r;
    }
    match ty {
        glow::FLOAT | glow::INT | glow::UNSIGNED_INT | glow::BOOL => 1,
        glow::FLOAT_VEC2 | glow::INT_VEC2 | glow::UNSIGNED_INT_VEC2 | glow::BOOL_VEC2 => 2,
        glow::FLOAT_VEC3 | glow::INT_VEC3 | glow::UNSIGNED_INT_VEC3 | glow::BOOL_VEC3 => 3,
        glow::FLOAT_VEC4 | glow::INT_VEC4 | glow::UNSIGNED_INT_VEC4 | glow::BOOL_VEC4 | glow::FLOAT_MAT2 => 4,
        glow::FLOAT_MAT3 => 9,
        glow::FLOAT_MAT4 => 16,
        glow::FLOAT_MAT2x3 | glow::FLOAT_MAT3x2 => 6,
        glow::FLOAT_MAT2x4 | glow::FLOAT_MAT4x2 => 8,
        glow::FLOAT_MAT3x4 | glow::FLOAT_MAT4x3 => 12,
        _ => 1, // samplers
    }
}

/// (columns, rows) of a matrix type.
fn matrix(ty: u32) -> Option<(usize, usize)> {
    Some(match ty {
        glow::FLOAT_MAT2 => (2, 2),
        glow::FLOAT_MAT3 => (3, 3),
        glow::FLOAT_MAT4 => (4, 4),
        glow::FLOAT_MAT2x3 => (2, 3),
        glow::FLOAT_MAT2x4 => (2, 4),
        glow::FLOAT_MAT3x2 => (3, 2),
        glow::FLOAT_MAT3x4 => (3, 4),
        glow::FLOAT_MAT4x2 => (4, 2),
        glow::FLOAT_MAT4x3 => (4, 3),
        _ => return None,
    })
}

fn is_int(ty: u32) -> bool {
    matches!(ty, glow::INT | glow::INT_VEC2 | glow::INT_VEC3 | glow::INT_VEC4 | glow::BOOL | glow::BOOL_VEC2 | glow::BOOL_VEC3 | glow::BOOL_VEC4)
        || !matches!(
            ty,
            glow::FLOAT
                | glow::FLOAT_VEC2
                | glow::FLOAT_VEC3
                | glow::FLOAT_VEC4
                | glow::UNSIGNED_INT
                | glow::UNSIGNED_INT_VEC2
                | glow::UNSIGNED_INT_VEC3
                | glow::UNSIGNED_INT_VEC4
        ) && matrix(ty).is_none()
}

fn is_uint(ty: u32) -> bool {
    matches!(ty, glow::UNSIGNED_INT | glow::UNSIGNED_INT_VEC2 | glow::UNSIGNED_INT_VEC3 | glow::UNSIGNED_INT_VEC4)
}

fn mode(t: Topology) -> u32 {
    match t {
        Topology::Points => glow::POINTS,
        Topology::Lines => glow::LINES,
        Topology::LineStrip => glow::LINE_STRIP,
        Topology::LineLoop => glow::LINE_LOOP,
        Topology::Triangles => glow::TRIANGLES,
        Topology::TriangleStrip => glow::TRIANGLE_STRIP,
        Topology::TriangleFan => glow::TRIANGLE_FAN,
    }
}

impl Gl {
    /// Compiles and links the original GLSL (vertex, fragment).
    pub fn program(&mut self, vs: &str, fs: &str) -> Result<GlProgram, GlError> {
        let compat = needs_compatibility(&[vs, fs]);
        self.make_current(compat)?;
        let gl = self.ctx();
        unsafe {
            let program = gl.create_program().map_err(GlError::Call)?;
            let mut shaders = Vec::new();
            for (kind, src, name) in [(glow::VERTEX_SHADER, vs, "vertex"), (glow::FRAGMENT_SHADER, fs, "fragment")] {
                let s = gl.create_shader(kind).map_err(GlError::Call)?;
                gl.shader_source(s, src);
                gl.compile_shader(s);
                if !gl.get_shader_compile_status(s) {
                    let log = gl.get_shader_info_log(s);
                    gl.delete_shader(s);
                    gl.delete_program(program);
                    return Err(GlError::Compile(format!("the {name} shader does not compile with {}: {}", self.renderer, log.trim())));
                }
                gl.attach_shader(program, s);
                shaders.push(s);
            }
            gl.link_program(program);
            for s in shaders {
                gl.detach_shader(program, s);
                gl.delete_shader(s);
            }
            if !gl.get_program_link_status(program) {
                let log = gl.get_program_info_log(program);
                gl.delete_program(program);
                return Err(GlError::Compile(format!("the program does not link with {}: {}", self.renderer, log.trim())));
            }
            let mut uniforms = HashMap::new();
            for i in 0..gl.get_program_parameter_i32(program, glow::ACTIVE_UNIFORMS) as u32 {
                let Some(au) = gl.get_active_uniform(program, i) else { continue };
                let block = gl.get_active_uniforms_parameter(program, &[i], glow::UNIFORM_BLOCK_INDEX).first().copied().unwrap_or(-1);
                if block >= 0 {
                    continue;
                }
                if let Some(location) = gl.get_uniform_location(program, &au.name) {
                    uniforms.insert(au.name.clone(), ActiveUniform { location, ty: au.utype, size: au.size });
                }
            }
            let mut blocks = Vec::new();
            for b in 0..gl.get_program_parameter_i32(program, glow::ACTIVE_UNIFORM_BLOCKS) as u32 {
                gl.uniform_block_binding(program, b, b);
                let size = gl.get_active_uniform_block_parameter_i32(program, b, glow::UNIFORM_BLOCK_DATA_SIZE);
                // An element of an array of blocks (`Block[2]`): GL lists its members once, as
                // `Block.member` of the first element; glsl-run names them `Block[2].member`.
                let block_name = gl.get_active_uniform_block_name(program, b);
                let element = block_name.strip_suffix(']').and_then(|n| n.split_once('[')).map(|(base, _)| base.to_string());
                let first = match &element {
                    Some(base) => gl.get_uniform_block_index(program, &format!("{base}[0]")).unwrap_or(b),
                    None => b,
                };
                let mut members = Vec::new();
                for i in 0..gl.get_program_parameter_i32(program, glow::ACTIVE_UNIFORMS) as u32 {
                    let bi = gl.get_active_uniforms_parameter(program, &[i], glow::UNIFORM_BLOCK_INDEX).first().copied().unwrap_or(-1);
                    if bi != first as i32 {
                        continue;
                    }
                    let Some(au) = gl.get_active_uniform(program, i) else { continue };
                    let p = |what| gl.get_active_uniforms_parameter(program, &[i], what).first().copied().unwrap_or(0);
                    let name = match element.as_deref().and_then(|base| au.name.strip_prefix(base)?.strip_prefix('.')) {
                        Some(member) => format!("{block_name}.{member}"),
                        None => au.name,
                    };
                    members.push((name, p(glow::UNIFORM_OFFSET), p(glow::UNIFORM_ARRAY_STRIDE), p(glow::UNIFORM_MATRIX_STRIDE), au.utype));
                }
                blocks.push(Block { binding: b, size, members });
            }
            Ok(GlProgram { program, compat, uniforms, blocks })
        }
    }

    pub fn target(&mut self, width: u32, height: u32, samples: u32, depth: bool, compat: bool) -> Result<GlTarget, GlError> {
        self.target_with_outputs(width, height, samples, depth, compat, 1)
    }

    /// A framebuffer with `outputs` colour draw buffers (`COLOR_ATTACHMENT0..`, all drawn to:
    /// fragment output location N goes to draw buffer N), for programs with several outputs.
    pub fn target_with_outputs(&mut self, width: u32, height: u32, samples: u32, depth: bool, compat: bool, outputs: u32) -> Result<GlTarget, GlError> {
        self.make_current(compat)?;
        let gl = self.ctx();
        unsafe {
            let fbo = gl.create_framebuffer().map_err(GlError::Call)?;
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(fbo));
            let mut buffers = Vec::new();
            let rb = |format: u32, attachment: u32| -> Result<glow::Renderbuffer, GlError> {
                let r = gl.create_renderbuffer().map_err(GlError::Call)?;
                gl.bind_renderbuffer(glow::RENDERBUFFER, Some(r));
                if samples > 1 {
                    gl.renderbuffer_storage_multisample(glow::RENDERBUFFER, samples as i32, format, width as i32, height as i32);
                } else {
                    gl.renderbuffer_storage(glow::RENDERBUFFER, format, width as i32, height as i32);
                }
                gl.framebuffer_renderbuffer(glow::FRAMEBUFFER, attachment, glow::RENDERBUFFER, Some(r));
                Ok(r)
            };
            let outputs = outputs.max(1);
            let attachments: Vec<u32> = (0..outputs).map(|i| glow::COLOR_ATTACHMENT0 + i).collect();
            for &a in &attachments {
                buffers.push(rb(glow::RGBA8, a)?);
            }
            gl.draw_buffers(&attachments);
            if depth {
                buffers.push(rb(glow::DEPTH_COMPONENT32F, glow::DEPTH_ATTACHMENT)?);
            }
            if gl.check_framebuffer_status(glow::FRAMEBUFFER) != glow::FRAMEBUFFER_COMPLETE {
                return Err(GlError::Call("the framebuffer is incomplete".into()));
            }
            let resolve = if samples > 1 {
                let f = gl.create_framebuffer().map_err(GlError::Call)?;
                gl.bind_framebuffer(glow::FRAMEBUFFER, Some(f));
                let r = gl.create_renderbuffer().map_err(GlError::Call)?;
                gl.bind_renderbuffer(glow::RENDERBUFFER, Some(r));
                gl.renderbuffer_storage(glow::RENDERBUFFER, glow::RGBA8, width as i32, height as i32);
                gl.framebuffer_renderbuffer(glow::FRAMEBUFFER, glow::COLOR_ATTACHMENT0, glow::RENDERBUFFER, Some(r));
                Some((f, r))
            } else {
                None
            };
            Ok(GlTarget { width, height, outputs, fbo, resolve, buffers, compat })
        }
    }

    pub fn texture(&mut self, d: &TextureDesc, compat: bool) -> Result<GlTexture, GlError> {
        self.make_current(compat)?;
        let gl = self.ctx();
        // A cube map's six faces (+X, -X, +Y, -Y, +Z, -Z) follow each other in `data`, each
        // uploaded as GL stores it (row 0 at t = 0), as WebGPU stores the same bytes.
        let (target, faces) = match d.dim {
            TextureDim::D2 => (glow::TEXTURE_2D, 1),
            TextureDim::Cube => (glow::TEXTURE_CUBE_MAP, 6),
            TextureDim::Rect => (glow::TEXTURE_RECTANGLE, 1),
            TextureDim::D1Array | TextureDim::D2Array => return self.array_texture(d, compat),
            _ => return Err(GlError::Call("only 2D, rectangle, cube and array textures are uploaded to the GL reference".into())),
        };
        let face_bytes = (d.width as usize) * (d.height as usize) * 4;
        if d.data.len() != face_bytes * faces as usize {
            return Err(GlError::Call(format!(
                "texture data has {} bytes; {} face(s) of {}×{} RGBA8 need {}",
                d.data.len(),
                faces,
                d.width,
                d.height,
                face_bytes * faces as usize
            )));
        }
        unsafe {
            let t = gl.create_texture().map_err(GlError::Call)?;
            gl.bind_texture(target, Some(t));
            // A rectangle texture has one level.
            let levels = if d.mipmaps && target != glow::TEXTURE_RECTANGLE { 32 - d.width.max(d.height).leading_zeros() } else { 1 };
            let (mut data, mut w, mut h) = (d.data.clone(), d.width, d.height);
            for level in 0..levels {
                let face = (w as usize) * (h as usize) * 4;
                for f in 0..faces {
                    let image = if faces == 1 { target } else { glow::TEXTURE_CUBE_MAP_POSITIVE_X + f };
                    gl.tex_image_2d(
                        image,
                        level as i32,
                        glow::RGBA8 as i32,
                        w as i32,
                        h as i32,
                        0,
                        glow::RGBA,
                        glow::UNSIGNED_BYTE,
                        glow::PixelUnpackData::Slice(Some(&data[f as usize * face..(f as usize + 1) * face])),
                    );
                }
                if level + 1 < levels {
                    (data, w, h) = glsl_run_inputs::downsample(&data, w, h, faces);
                }
            }
            gl.tex_parameter_i32(target, glow::TEXTURE_MAX_LEVEL, levels as i32 - 1);
            let (min, mag) = match (d.filter, d.mipmaps) {
                (Filter::Nearest, false) => (glow::NEAREST, glow::NEAREST),
                (Filter::Linear, false) => (glow::LINEAR, glow::LINEAR),
                (Filter::Nearest, true) => (glow::NEAREST_MIPMAP_NEAREST, glow::NEAREST),
                (Filter::Linear, true) => (glow::LINEAR_MIPMAP_LINEAR, glow::LINEAR),
            };
            gl.tex_parameter_i32(target, glow::TEXTURE_MIN_FILTER, min as i32);
            gl.tex_parameter_i32(target, glow::TEXTURE_MAG_FILTER, mag as i32);
            let wrap = gl_wrap(d.wrap);
            gl.tex_parameter_i32(target, glow::TEXTURE_WRAP_S, wrap);
            gl.tex_parameter_i32(target, glow::TEXTURE_WRAP_T, wrap);
            if faces == 6 {
                gl.tex_parameter_i32(target, glow::TEXTURE_WRAP_R, wrap);
            }
            Ok(GlTexture { texture: t, target, compat })
        }
    }

    /// A 2D array texture (GL_TEXTURE_2D_ARRAY) or a 1D array texture (GL_TEXTURE_1D_ARRAY:
    /// its layers are the rows of a 2D image), one level, the layers following each other in
    /// `data`.
    fn array_texture(&mut self, d: &TextureDesc, compat: bool) -> Result<GlTexture, GlError> {
        let layers = d.layers.max(1);
        let bytes = (d.width as usize) * (d.height as usize) * (layers as usize) * 4;
        if d.data.len() != bytes || d.dim == TextureDim::D1Array && d.height != 1 {
            return Err(GlError::Call(format!(
                "array texture data has {} bytes; {} layer(s) of {}×{} RGBA8 need {bytes}",
                d.data.len(),
                layers,
                d.width,
                d.height
            )));
        }
        let gl = self.ctx();
        let data = glow::PixelUnpackData::Slice(Some(&d.data));
        unsafe {
            let t = gl.create_texture().map_err(GlError::Call)?;
            let target = if d.dim == TextureDim::D1Array {
                gl.bind_texture(glow::TEXTURE_1D_ARRAY, Some(t));
                gl.tex_image_2d(glow::TEXTURE_1D_ARRAY, 0, glow::RGBA8 as i32, d.width as i32, layers as i32, 0, glow::RGBA, glow::UNSIGNED_BYTE, data);
                glow::TEXTURE_1D_ARRAY
            } else {
                gl.bind_texture(glow::TEXTURE_2D_ARRAY, Some(t));
                gl.tex_image_3d(
                    glow::TEXTURE_2D_ARRAY,
                    0,
                    glow::RGBA8 as i32,
                    d.width as i32,
                    d.height as i32,
                    layers as i32,
                    0,
                    glow::RGBA,
                    glow::UNSIGNED_BYTE,
                    data,
                );
                glow::TEXTURE_2D_ARRAY
            };
            gl.tex_parameter_i32(target, glow::TEXTURE_MAX_LEVEL, 0);
            let filter = match d.filter {
                Filter::Nearest => glow::NEAREST,
                Filter::Linear => glow::LINEAR,
            } as i32;
            gl.tex_parameter_i32(target, glow::TEXTURE_MIN_FILTER, filter);
            gl.tex_parameter_i32(target, glow::TEXTURE_MAG_FILTER, filter);
            let wrap = gl_wrap(d.wrap);
            gl.tex_parameter_i32(target, glow::TEXTURE_WRAP_S, wrap);
            gl.tex_parameter_i32(target, glow::TEXTURE_WRAP_T, wrap);
            Ok(GlTexture { texture: t, target, compat })
        }
    }

    pub fn clear(&mut self, t: &GlTarget, color: Option<[f64; 4]>, depth: Option<f32>) -> Result<(), GlError> {
        self.make_current(t.compat)?;
        let gl = self.ctx();
        unsafe {
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(t.fbo));
            let mut mask = 0;
            if let Some(c) = color {
                gl.clear_color(c[0] as f32, c[1] as f32, c[2] as f32, c[3] as f32);
                mask |= glow::COLOR_BUFFER_BIT;
            }
            if let Some(z) = depth {
                gl.clear_depth_f64(f64::from(z));
                gl.depth_mask(true);
                mask |= glow::DEPTH_BUFFER_BIT;
            }
            if mask != 0 {
                gl.clear(mask);
            }
        }
        Ok(())
    }

    /// One draw with the given uniform values (by GL name; names the program lacks are skipped,
    /// as GL ignores location -1) and texture units: [`Gl::prepare`], [`Gl::submit`],
    /// [`Gl::release`].
    pub fn draw(
        &mut self,
        t: &GlTarget,
        p: &GlProgram,
        input: &VertexInput,
        values: &[(String, UniformValue)],
        units: &[(u32, &GlTexture)],
        state: DrawState,
    ) -> Result<(), GlError> {
        let d = self.prepare(p, input, values)?;
        let r = self.submit(t, p, &d, units, state);
        self.release(d);
        r
    }

    /// Uploads a draw's inputs once (as a hand-written GL program would): uniform values and
    /// blocks, vertex and index buffers in a vertex array object.
    pub fn prepare(&mut self, p: &GlProgram, input: &VertexInput, values: &[(String, UniformValue)]) -> Result<GlDraw, GlError> {
        self.make_current(p.compat)?;
        let legacy = self.legacy();
        let doubles = self.doubles();
        let gl = self.ctx();
        unsafe {
            gl.use_program(Some(p.program));
            for (name, v) in values {
                set_uniform(gl, doubles, p, name, v);
            }
            // The legacy matrix built-ins (`gl_ModelViewMatrix`, `gl_NormalMatrix`, `ftransform()`,
            // ...) are the fixed-function matrix stacks: their tops (identity if not given).
            let matrix = |name: &str| match values.iter().find(|(n, _)| n == name) {
                Some((_, UniformValue::Float(v))) if v.len() == 16 => v.clone(),
                _ => IDENTITY.to_vec(),
            };
            let matrices = [matrix("gl_ModelViewMatrix"), matrix("gl_ProjectionMatrix")];
            let mut ubos = Vec::new();
            for b in &p.blocks {
                let mut bytes = vec![0u8; b.size.max(0) as usize];
                for (name, off, astride, mstride, ty) in &b.members {
                    // In the order they were set: a later value of an element wins.
                    for (n, v) in values {
                        if let Some(k) = block_element(name, n) {
                            write_block(&mut bytes, off.saturating_add((k as i32).saturating_mul(*astride)), *astride, *mstride, *ty, v);
                        }
                    }
                }
                let ubo = gl.create_buffer().map_err(GlError::Call)?;
                gl.bind_buffer(glow::UNIFORM_BUFFER, Some(ubo));
                gl.buffer_data_u8_slice(glow::UNIFORM_BUFFER, &bytes, glow::STATIC_DRAW);
                ubos.push((b.binding, ubo));
            }
            let vao = gl.create_vertex_array().map_err(GlError::Call)?;
            gl.bind_vertex_array(Some(vao));
            let mut vbos = Vec::new();
            for a in &input.attributes {
                // Compatibility built-ins are fed through the client arrays, not generic ones
                // (their enables are vertex array state).
                if let (Some(lg), Some(cap)) = (legacy, legacy_array(&a.name)) {
                    let VertexValues::F32(v) = &a.values else { continue };
                    let vbo = gl.create_buffer().map_err(GlError::Call)?;
                    gl.bind_buffer(glow::ARRAY_BUFFER, Some(vbo));
                    let bytes: Vec<u8> = v.iter().flat_map(|x| x.to_le_bytes()).collect();
                    gl.buffer_data_u8_slice(glow::ARRAY_BUFFER, &bytes, glow::STATIC_DRAW);
                    let n = a.components as i32;
                    match cap {
                        (VERTEX_ARRAY, _) => (lg.vertex)(n.max(2), glow::FLOAT, 0, std::ptr::null()),
                        (NORMAL_ARRAY, _) => (lg.normal)(glow::FLOAT, 0, std::ptr::null()),
                        (COLOR_ARRAY, _) => (lg.color)(n.max(3), glow::FLOAT, 0, std::ptr::null()),
                        (_, unit) => {
                            (lg.client_active_texture)(glow::TEXTURE0 + unit);
                            (lg.tex_coord)(n, glow::FLOAT, 0, std::ptr::null());
                        }
                    }
                    (lg.enable)(cap.0);
                    (lg.client_active_texture)(glow::TEXTURE0);
                    vbos.push(vbo);
                    continue;
                }
                let Some(loc) = gl.get_attrib_location(p.program, &a.name) else { continue };
                let vbo = gl.create_buffer().map_err(GlError::Call)?;
                gl.bind_buffer(glow::ARRAY_BUFFER, Some(vbo));
                let (bytes, int, ty): (Vec<u8>, bool, u32) = match &a.values {
                    VertexValues::F32(v) => (v.iter().flat_map(|x| x.to_le_bytes()).collect(), false, glow::FLOAT),
                    VertexValues::I32(v) => (v.iter().flat_map(|x| x.to_le_bytes()).collect(), true, glow::INT),
                    VertexValues::U32(v) => (v.iter().flat_map(|x| x.to_le_bytes()).collect(), true, glow::UNSIGNED_INT),
                };
                gl.buffer_data_u8_slice(glow::ARRAY_BUFFER, &bytes, glow::STATIC_DRAW);
                let active_type = {
                    let n = gl.get_program_parameter_i32(p.program, glow::ACTIVE_ATTRIBUTES) as u32;
                    (0..n).filter_map(|i| gl.get_active_attribute(p.program, i)).find(|x| x.name == a.name).map(|x| x.atype)
                };
                // A double input (GLSL 4.10) takes doubles (glVertexAttribLPointer): the
                // values widened, each column of a matrix at its own location (two for
                // columns of three or four).
                if let (Some((cols, rows)), VertexValues::F32(v)) = (active_type.and_then(double_shape), &a.values) {
                    // GL leaves the components a 64-bit attribute's data lacks undefined (a
                    // mesh's positions have 3 for a dvec4): they are given as WebGPU gives a
                    // float input's, (0, 0, 0, 1).
                    let given = (a.components as usize).max(1);
                    let per_column = if rows > 2 { 2 } else { 1 };
                    let width = cols * rows;
                    let mut wide: Vec<u8> = Vec::with_capacity(v.len() / given * width * 8);
                    for vertex in v.chunks(given) {
                        for k in 0..width {
                            let x = vertex.get(k).map_or(if k % rows == 3 { 1.0 } else { 0.0 }, |x| f64::from(*x));
                            wide.extend_from_slice(&x.to_le_bytes());
                        }
                    }
                    gl.buffer_data_u8_slice(glow::ARRAY_BUFFER, &wide, glow::STATIC_DRAW);
                    for c in 0..cols {
                        let at = loc + (c * per_column) as u32;
                        gl.enable_vertex_attrib_array(at);
                        gl.vertex_attrib_pointer_f64(at, rows as i32, glow::DOUBLE, (width * 8) as i32, (c * rows * 8) as i32);
                    }
                    vbos.push(vbo);
                    continue;
                }
                gl.enable_vertex_attrib_array(loc);
                let shader_int = {
                    active_type.is_some_and(|atype| {
                        matches!(
                            atype,
                            glow::INT
                                | glow::INT_VEC2
                                | glow::INT_VEC3
                                | glow::INT_VEC4
                                | glow::UNSIGNED_INT
                                | glow::UNSIGNED_INT_VEC2
                                | glow::UNSIGNED_INT_VEC3
                                | glow::UNSIGNED_INT_VEC4
                        )
                    })
                };
                if int && shader_int {
                    gl.vertex_attrib_pointer_i32(loc, a.components as i32, ty, 0, 0);
                } else {
                    gl.vertex_attrib_pointer_f32(loc, a.components as i32, ty, false, 0, 0);
                }
                vbos.push(vbo);
            }
            let ebo = match &input.indices {
                Some(ix) => {
                    let ebo = gl.create_buffer().map_err(GlError::Call)?;
                    gl.bind_buffer(glow::ELEMENT_ARRAY_BUFFER, Some(ebo));
                    let bytes: Vec<u8> = ix.iter().flat_map(|i| i.to_le_bytes()).collect();
                    gl.buffer_data_u8_slice(glow::ELEMENT_ARRAY_BUFFER, &bytes, glow::STATIC_DRAW);
                    Some((ebo, ix.len() as i32))
                }
                None => None,
            };
            gl.bind_vertex_array(None);
            Ok(GlDraw { vao, vbos, ubos, ebo, count: input.count as i32, mode: mode(input.topology), matrices, compat: p.compat })
        }
    }

    /// Draws a prepared draw into `t` with the textures on their units and the GL state, and
    /// waits for it (`glFinish`).
    pub fn submit(&mut self, t: &GlTarget, p: &GlProgram, d: &GlDraw, units: &[(u32, &GlTexture)], state: DrawState) -> Result<(), GlError> {
        self.make_current(p.compat)?;
        let legacy = self.legacy();
        let gl = self.ctx();
        unsafe {
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(t.fbo));
            gl.viewport(0, 0, t.width as i32, t.height as i32);
            gl.use_program(Some(p.program));
            if let Some(lg) = legacy {
                for (mode, m) in [(MODELVIEW, &d.matrices[0]), (PROJECTION, &d.matrices[1])] {
                    (lg.matrix_mode)(mode);
                    (lg.load_matrix)(m.as_ptr());
                }
                (lg.matrix_mode)(MODELVIEW);
            }
            for (binding, ubo) in &d.ubos {
                gl.bind_buffer_base(glow::UNIFORM_BUFFER, *binding, Some(*ubo));
            }
            // Nothing from an earlier draw stays on a unit: an unbound unit reads GL's
            // incomplete texture, as glsl-run's do.
            for unit in 0..32 {
                gl.active_texture(glow::TEXTURE0 + unit);
                for target in [
                    glow::TEXTURE_1D,
                    glow::TEXTURE_2D,
                    glow::TEXTURE_3D,
                    glow::TEXTURE_CUBE_MAP,
                    glow::TEXTURE_2D_ARRAY,
                    glow::TEXTURE_RECTANGLE,
                    glow::TEXTURE_CUBE_MAP_ARRAY,
                ] {
                    gl.bind_texture(target, None);
                }
            }
            for (unit, tex) in units {
                gl.active_texture(glow::TEXTURE0 + unit);
                gl.bind_texture(tex.target, Some(tex.texture));
            }
            gl.active_texture(glow::TEXTURE0);
            gl.bind_vertex_array(Some(d.vao));
            if state.depth_test {
                gl.enable(glow::DEPTH_TEST);
                gl.depth_func(glow::LESS);
            } else {
                gl.disable(glow::DEPTH_TEST);
            }
            match state.cull {
                Cull::None => gl.disable(glow::CULL_FACE),
                Cull::Back | Cull::Front => {
                    gl.enable(glow::CULL_FACE);
                    gl.cull_face(if state.cull == Cull::Back { glow::BACK } else { glow::FRONT });
                }
            }
            match d.ebo {
                Some((_, n)) => gl.draw_elements(d.mode, n, glow::UNSIGNED_INT, 0),
                None => gl.draw_arrays(d.mode, 0, d.count),
            }
            gl.finish();
            let err = gl.get_error();
            gl.bind_vertex_array(None);
            if err != glow::NO_ERROR {
                return Err(GlError::Call(format!("draw failed with GL error 0x{err:04x}")));
            }
        }
        Ok(())
    }

    /// Frees a prepared draw's buffers.
    pub fn release(&mut self, d: GlDraw) {
        if self.make_current(d.compat).is_err() {
            return;
        }
        let gl = self.ctx();
        unsafe {
            gl.delete_vertex_array(d.vao);
            for b in d.vbos.into_iter().chain(d.ubos.into_iter().map(|(_, b)| b)).chain(d.ebo.map(|(b, _)| b)) {
                gl.delete_buffer(b);
            }
        }
    }

    /// Reads the colour buffer (resolved) as an upright image.
    pub fn read(&mut self, t: &GlTarget) -> Result<Image, GlError> {
        self.read_output(t, 0)
    }

    /// Reads draw buffer `location` (what fragment output `location` wrote), resolved, as an
    /// upright image.
    pub fn read_output(&mut self, t: &GlTarget, location: u32) -> Result<Image, GlError> {
        if location >= t.outputs {
            return Err(GlError::Call(format!("the framebuffer has {} draw buffer(s); there is no draw buffer {location}", t.outputs)));
        }
        self.make_current(t.compat)?;
        let gl = self.ctx();
        let mut rows = vec![0u8; (t.width * t.height * 4) as usize];
        unsafe {
            let src = match &t.resolve {
                Some((f, _)) => {
                    gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(t.fbo));
                    gl.read_buffer(glow::COLOR_ATTACHMENT0 + location);
                    gl.bind_framebuffer(glow::DRAW_FRAMEBUFFER, Some(*f));
                    let (w, h) = (t.width as i32, t.height as i32);
                    gl.blit_framebuffer(0, 0, w, h, 0, 0, w, h, glow::COLOR_BUFFER_BIT, glow::NEAREST);
                    *f
                }
                None => t.fbo,
            };
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(src));
            gl.read_buffer(if t.resolve.is_some() { glow::COLOR_ATTACHMENT0 } else { glow::COLOR_ATTACHMENT0 + location });
            gl.pixel_store_i32(glow::PACK_ALIGNMENT, 1);
            gl.read_pixels(0, 0, t.width as i32, t.height as i32, glow::RGBA, glow::UNSIGNED_BYTE, glow::PixelPackData::Slice(Some(&mut rows)));
        }
        Ok(Image::from_bottom_up(t.width, t.height, &rows))
    }

    pub fn delete_texture(&mut self, t: GlTexture) {
        if self.make_current(t.compat).is_err() {
            return;
        }
        unsafe { self.ctx().delete_texture(t.texture) };
    }

    pub fn delete_target(&mut self, t: GlTarget) {
        if self.make_current(t.compat).is_err() {
            return;
        }
        let gl = self.ctx();
        unsafe {
            gl.delete_framebuffer(t.fbo);
            for b in t.buffers {
                gl.delete_renderbuffer(b);
            }
            if let Some((f, r)) = t.resolve {
                gl.delete_framebuffer(f);
                gl.delete_renderbuffer(r);
            }
        }
    }
}

impl GlProgram {
    pub fn compat(&self) -> bool {
        self.compat
    }

    /// Whether `name` (GL's way: `w[3]`, `s.member`, a block member) is an active uniform.
    pub fn has_uniform(&self, name: &str) -> bool {
        lookup(self, name).is_some_and(|(u, i)| i < u.size) || self.blocks.iter().any(|b| b.members.iter().any(|m| block_element(&m.0, name).is_some()))
    }
}

/// Which element of block member `member` (as GL lists it: `w[0]` for an array) the name
/// `name` sets from: 0 for the member itself, `k` for `w[k]`; `None` for another name. (GL
/// lists an array member once, as its element 0; shader_runner sets the others at the
/// member's array stride.)
fn block_element(member: &str, name: &str) -> Option<usize> {
    if member == name {
        return Some(0);
    }
    let base = member.strip_suffix("[0]")?;
    if base == name {
        return Some(0);
    }
    name.strip_prefix(base)?.strip_prefix('[')?.strip_suffix(']')?.parse().ok()
}

/// The client array (and texture unit) feeding a compatibility built-in attribute.
fn legacy_array(name: &str) -> Option<(u32, u32)> {
    Some(match name {
        "gl_Vertex" => (VERTEX_ARRAY, 0),
        "gl_Normal" => (NORMAL_ARRAY, 0),
        "gl_Color" => (COLOR_ARRAY, 0),
        n => (TEXTURE_COORD_ARRAY, n.strip_prefix("gl_MultiTexCoord")?.parse().ok()?),
    })
}

/// The active uniform `name` denotes (`w[3]` is element 3 of the active `w[0]`) and its element.
fn lookup<'p>(p: &'p GlProgram, name: &str) -> Option<(&'p ActiveUniform, i32)> {
    if let Some(u) = p.uniforms.get(name) {
        return Some((u, 0));
    }
    if let Some(u) = p.uniforms.get(&format!("{name}[0]")) {
        return Some((u, 0));
    }
    let (base, idx) = name.strip_suffix(']')?.rsplit_once('[')?;
    let i: i32 = idx.parse().ok()?;
    p.uniforms.get(&format!("{base}[0]")).map(|u| (u, i))
}

unsafe fn set_uniform(gl: &glow::Context, doubles: Option<Doubles>, p: &GlProgram, name: &str, v: &UniformValue) {
    let Some((u, first)) = lookup(p, name) else { return };
    let per = components(u.ty);
    let count = (v.len() / per).min((u.size - first).max(0) as usize);
    if count == 0 {
        return;
    }
    let loc = if first > 0 {
        let (base, _) = name.rsplit_once('[').unwrap_or((name, ""));
        match unsafe { gl.get_uniform_location(p.program, &format!("{base}[{first}]")) } {
            Some(l) => l,
            None => return,
        }
    } else {
        u.location
    };
    let n = count * per;
    if let Some((cols, rows)) = double_shape(u.ty) {
        let d: Vec<f64> = (0..n).map(|i| v.f64_at(i)).collect();
        let Some(fns) = doubles else { return };
        let at = loc.0 as i32;
        unsafe {
            if cols == 1 {
                (fns.vector[rows - 1])(at, count as i32, d.as_ptr());
            } else if let Some((_, f)) = fns.matrix.iter().find(|(shape, _)| *shape == (cols, rows)) {
                f(at, count as i32, 0, d.as_ptr());
            }
        }
        return;
    }
    let f: Vec<f32> = (0..n).map(|i| v.f32_at(i)).collect();
    let i: Vec<i32> = (0..n).map(|k| if matches!(v, UniformValue::Bool(_)) { i32::from(v.truthy(k)) } else { v.i32_at(k) }).collect();
    let u32s: Vec<u32> = (0..n).map(|k| v.u32_at(k)).collect();
    unsafe {
        if let Some((c, r)) = matrix(u.ty) {
            match (c, r) {
                (2, 2) => gl.uniform_matrix_2_f32_slice(Some(&loc), false, &f),
                (3, 3) => gl.uniform_matrix_3_f32_slice(Some(&loc), false, &f),
                (4, 4) => gl.uniform_matrix_4_f32_slice(Some(&loc), false, &f),
                (2, 3) => gl.uniform_matrix_2x3_f32_slice(Some(&loc), false, &f),
                (2, 4) => gl.uniform_matrix_2x4_f32_slice(Some(&loc), false, &f),
                (3, 2) => gl.uniform_matrix_3x2_f32_slice(Some(&loc), false, &f),
                (3, 4) => gl.uniform_matrix_3x4_f32_slice(Some(&loc), false, &f),
                (4, 2) => gl.uniform_matrix_4x2_f32_slice(Some(&loc), false, &f),
                _ => gl.uniform_matrix_4x3_f32_slice(Some(&loc), false, &f),
            }
        } else if is_uint(u.ty) {
            match per {
                1 => gl.uniform_1_u32_slice(Some(&loc), &u32s),
                2 => gl.uniform_2_u32_slice(Some(&loc), &u32s),
                3 => gl.uniform_3_u32_slice(Some(&loc), &u32s),
                _ => gl.uniform_4_u32_slice(Some(&loc), &u32s),
            }
        } else if is_int(u.ty) {
            match per {
                1 => gl.uniform_1_i32_slice(Some(&loc), &i),
                2 => gl.uniform_2_i32_slice(Some(&loc), &i),
                3 => gl.uniform_3_i32_slice(Some(&loc), &i),
                _ => gl.uniform_4_i32_slice(Some(&loc), &i),
            }
        } else {
            match per {
                1 => gl.uniform_1_f32_slice(Some(&loc), &f),
                2 => gl.uniform_2_f32_slice(Some(&loc), &f),
                3 => gl.uniform_3_f32_slice(Some(&loc), &f),
                _ => gl.uniform_4_f32_slice(Some(&loc), &f),
            }
        }
    }
}

fn write_block(bytes: &mut [u8], off: i32, astride: i32, mstride: i32, ty: u32, v: &UniformValue) {
    let per = components(ty);
    let elems = v.len() / per.max(1);
    if let Some((cols, rows)) = double_shape(ty) {
        for e in 0..elems {
            let base = off as usize + e * astride.max(0) as usize;
            for c in 0..per {
                let at = if cols > 1 { base + (c / rows) * mstride as usize + (c % rows) * 8 } else { base + c * 8 };
                if let Some(d) = bytes.get_mut(at..at + 8) {
                    d.copy_from_slice(&v.f64_at(e * per + c).to_le_bytes());
                }
            }
        }
        return;
    }
    for e in 0..elems {
        let base = off as usize + e * astride.max(0) as usize;
        for c in 0..per {
            let at = match matrix(ty) {
                Some((_, rows)) => base + (c / rows) * mstride as usize + (c % rows) * 4,
                None => base + c * 4,
            };
            let k = e * per + c;
            let b = if is_uint(ty) {
                v.u32_at(k).to_le_bytes()
            } else if is_int(ty) {
                if matches!(v, UniformValue::Bool(_)) { i32::from(v.truthy(k)).to_le_bytes() } else { v.i32_at(k).to_le_bytes() }
            } else {
                v.f32_at(k).to_le_bytes()
            };
            if let Some(d) = bytes.get_mut(at..at + 4) {
                d.copy_from_slice(&b);
            }
        }
    }
}

/// GL's wrap mode for a texture's.
fn gl_wrap(w: Wrap) -> i32 {
    (match w {
        Wrap::ClampToEdge => glow::CLAMP_TO_EDGE,
        Wrap::Repeat => glow::REPEAT,
        Wrap::MirroredRepeat => glow::MIRRORED_REPEAT,
    }) as i32
}
