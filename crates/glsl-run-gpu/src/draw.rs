//! Framebuffers, vertex input and drawing with OpenGL's state.

use crate::program::{PipelineKey, Program, vertex_columns, view_dimension};
use crate::serial::{Held, OnDevice};
use crate::texture::TextureUnits;
use crate::uniforms::Uniforms;
use crate::{Gpu, GpuError};
use glsl_run_image::Image;
use glsl_run_inputs::{DrawState, Topology, UniformValue, VertexInput, VertexValues};
use wgpu::util::DeviceExt;

/// The built-in uniform (GLSL 4.00) that holds the framebuffer's sample count, by its GL name.
const NUM_SAMPLES: &str = "gl_NumSamples";
/// The built-in uniform glsl-run adds for `gl_FragCoord` with its origin at the upper left: the
/// framebuffer's height (the front end's `conventions::FRAMEBUFFER_HEIGHT`, read from the
/// reflection's name).
const FRAMEBUFFER_HEIGHT: &str = "glsl_run_framebuffer_height";

/// A framebuffer: RGBA8 linear colour (GL's default framebuffer), optionally multisampled,
/// optionally with a depth buffer. Rows are stored GL's way up (row 0 is the bottom).
pub struct Target {
    pub width: u32,
    pub height: u32,
    pub samples: u32,
    color: OnDevice<wgpu::Texture>,
    msaa: Option<OnDevice<wgpu::Texture>>,
    depth: Option<OnDevice<wgpu::Texture>>,
    extra: Vec<OnDevice<wgpu::Texture>>,
    /// A multisampled target's extra attachments resolved (what `read_output` reads), one per
    /// entry of `extra`; empty when single-sampled.
    extra_resolved: Vec<OnDevice<wgpu::Texture>>,
    /// The records of the NaN/infinity sites (`Reflection::site_trace`), made by the first draw
    /// of a program that has sites.
    sites: Option<SiteBuffer>,
    /// A clear not yet done: the next draw does it as its pass's load operation (one pass and
    /// one submission per frame); a read does it first.
    pending: std::cell::Cell<Option<Clear>>,
}

/// The storage buffer the sites of a checked program record into (its layout:
/// `glsl_run_front::SiteTrace`).
struct SiteBuffer {
    buffer: OnDevice<wgpu::Buffer>,
    planes: u32,
    vertices: u32,
    words: u64,
}

/// What the sites recorded, read back from a target (see `glsl_run_front::SiteTrace`): per
/// pixel (row 0 at the bottom, GL's way) and per vertex, two bit planes of `planes` words.
#[derive(Clone, Debug)]
pub struct SiteRecords {
    pub width: u32,
    pub height: u32,
    pub planes: u32,
    pub vertices: u32,
    pub fragment: Vec<u32>,
    pub vertex: Vec<u32>,
}

impl SiteRecords {
    /// Whether site `id` recorded its own condition (`origin`) or an entering NaN/infinity
    /// (`!origin`) at pixel (x, y) (GL's bottom-left origin).
    pub fn at_pixel(&self, id: u32, origin: bool, x: u32, y: u32) -> bool {
        let base = (y * self.width + x) as usize * 2 * self.planes as usize;
        self.bit(&self.fragment, base, id, origin)
    }

    pub fn at_vertex(&self, id: u32, origin: bool, v: u32) -> bool {
        let base = v as usize * 2 * self.planes as usize;
        self.bit(&self.vertex, base, id, origin)
    }

    fn bit(&self, words: &[u32], base: usize, id: u32, origin: bool) -> bool {
        let plane = if origin { 0 } else { self.planes as usize };
        words.get(base + plane + (id / 32) as usize).is_some_and(|w| w & (1 << (id % 32)) != 0)
    }
}

/// Colour and depth values to clear to.
#[derive(Clone, Copy, Debug)]
struct Clear {
    color: Option<[f64; 4]>,
    depth: Option<f32>,
}

impl Target {
    pub fn new(gpu: &Gpu, width: u32, height: u32, samples: u32, depth: bool) -> Result<Target, GpuError> {
        let max = gpu.limits().max_texture_dimension_2d;
        if width == 0 || height == 0 || width > max || height > max {
            return Err(GpuError::Input(format!("window size {width}×{height} is outside 1..={max}")));
        }
        if ![1, 4].contains(&samples) {
            return Err(GpuError::Input(format!("{samples} samples: WebGPU offers 1 or 4")));
        }
        let held = gpu.device.hold();
        let tex = |label: &str, format: wgpu::TextureFormat, count: u32, usage: wgpu::TextureUsages| {
            held.device().create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size: wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
                mip_level_count: 1,
                sample_count: count,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let rt = wgpu::TextureUsages::RENDER_ATTACHMENT;
        let (color, msaa, depth) = held.checked("framebuffer", || {
            (
                tex("glsl-run colour", wgpu::TextureFormat::Rgba8Unorm, 1, rt | wgpu::TextureUsages::COPY_SRC),
                (samples > 1).then(|| tex("glsl-run msaa colour", wgpu::TextureFormat::Rgba8Unorm, samples, rt)),
                depth.then(|| tex("glsl-run depth", wgpu::TextureFormat::Depth32Float, samples, rt)),
            )
        })?;
        let (color, msaa, depth) = (held.keep(color), msaa.map(|t| held.keep(t)), depth.map(|t| held.keep(t)));
        Ok(Target {
            width,
            height,
            samples,
            color,
            msaa,
            depth,
            extra: Vec::new(),
            extra_resolved: Vec::new(),
            sites: None,
            pending: std::cell::Cell::new(None),
        })
    }

    pub fn has_depth(&self) -> bool {
        self.depth.is_some()
    }

    /// The site buffer for `program`, made (zeroed, its header written) on first use: records
    /// for every pixel and for the first `vertices` vertices.
    fn site_buffer(&mut self, held: &Held<'_>, program: &Program, vertices: u32) -> Result<Option<OnDevice<wgpu::Buffer>>, GpuError> {
        let Some(trace) = &program.reflection.site_trace else { return Ok(None) };
        let planes = (trace.sites.len() as u32).div_ceil(32).max(1);
        if let Some(b) = &self.sites
            && b.planes >= planes
        {
            return Ok(Some(b.buffer.clone()));
        }
        let header = u64::from(trace.header_words);
        let fragment_words = u64::from(self.width) * u64::from(self.height) * 2 * u64::from(planes);
        let vertex_words = u64::from(vertices) * 2 * u64::from(planes);
        let words = header + fragment_words + vertex_words;
        let max = held.device().limits().max_storage_buffer_binding_size;
        if words * 4 > max {
            return Err(GpuError::Input(format!(
                "the NaN/infinity records of {} sites at {}×{} need {} MiB, more than this adapter's storage buffers hold ({} MiB): check a smaller window",
                trace.sites.len(),
                self.width,
                self.height,
                (words * 4) >> 20,
                max >> 20
            )));
        }
        let mut contents = vec![0u32; words as usize];
        let head = [self.width, self.height, vertices, planes, trace.header_words, (header + fragment_words) as u32];
        contents[..head.len()].copy_from_slice(&head);
        let bytes: Vec<u8> = contents.iter().flat_map(|w| w.to_le_bytes()).collect();
        let buffer = held.checked("site buffer", || {
            held.device().create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("glsl-run sites"),
                contents: &bytes,
                usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            })
        })?;
        let buffer = held.keep(buffer);
        self.sites = Some(SiteBuffer { buffer: buffer.clone(), planes, vertices, words });
        Ok(Some(buffer))
    }

    /// What the sites of the programs drawn into this target recorded (`None`: no draw had sites).
    pub fn read_sites(&self, gpu: &Gpu) -> Result<Option<SiteRecords>, GpuError> {
        let Some(sites) = &self.sites else { return Ok(None) };
        let held = gpu.device.hold();
        let bytes = sites.words * 4;
        let buf = held.checked("read-back", || {
            held.device().create_buffer(&wgpu::BufferDescriptor {
                label: Some("glsl-run site read-back"),
                size: bytes,
                usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
                mapped_at_creation: false,
            })
        })?;
        let mut enc = held.device().create_command_encoder(&Default::default());
        enc.copy_buffer_to_buffer(&sites.buffer, 0, &buf, 0, bytes);
        held.queue().submit([enc.finish()]);
        let words = map_read(&held, &buf, |data| data.chunks_exact(4).map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect::<Vec<u32>>())?;
        let header = words.get(4).copied().unwrap_or(0) as usize;
        let vertex_start = words.get(5).copied().unwrap_or(0) as usize;
        Ok(Some(SiteRecords {
            width: self.width,
            height: self.height,
            planes: sites.planes,
            vertices: sites.vertices,
            fragment: words.get(header..vertex_start).unwrap_or_default().to_vec(),
            vertex: words.get(vertex_start..).unwrap_or_default().to_vec(),
        }))
    }

    /// Views of the first `n` extra colour attachments (fragment outputs 1..=n), each with the
    /// single-sampled texture it resolves into when the target is multisampled.
    fn extra_views(&mut self, held: &Held<'_>, n: u32) -> Result<Vec<(wgpu::TextureView, Option<wgpu::TextureView>)>, GpuError> {
        let make = |samples: u32, label: &str| {
            held.checked("framebuffer", || {
                held.device().create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: wgpu::Extent3d { width: self.width, height: self.height, depth_or_array_layers: 1 },
                    mip_level_count: 1,
                    sample_count: samples,
                    dimension: wgpu::TextureDimension::D2,
                    format: wgpu::TextureFormat::Rgba8Unorm,
                    usage: if samples == 1 {
                        wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC
                    } else {
                        wgpu::TextureUsages::RENDER_ATTACHMENT
                    },
                    view_formats: &[],
                })
            })
        };
        while (self.extra.len() as u32) < n {
            let texture = make(self.samples, "glsl-run extra colour")?;
            if self.samples > 1 {
                let resolved = make(1, "glsl-run extra colour, resolved")?;
                self.extra_resolved.push(held.keep(resolved));
            }
            self.extra.push(held.keep(texture));
        }
        Ok((0..n as usize)
            .map(|k| (self.extra[k].create_view(&Default::default()), self.extra_resolved.get(k).map(|t| t.create_view(&Default::default()))))
            .collect())
    }

    /// Reads the colour buffer back as an upright image (the one place GL's bottom-up rows are
    /// turned into top-down ones).
    pub fn read(&self, gpu: &Gpu) -> Result<Image, GpuError> {
        let held = gpu.device.hold();
        flush_clear(&held, self);
        self.read_texture(&held, &self.color)
    }

    /// Reads the colour attachment of fragment output `location` (1.., written by programs with
    /// several outputs) of a single-sampled target.
    pub fn read_output(&self, gpu: &Gpu, location: u32) -> Result<Image, GpuError> {
        if location == 0 {
            return self.read(gpu);
        }
        // A multisampled target's outputs are read where they were resolved.
        let attachments = if self.samples == 1 { &self.extra } else { &self.extra_resolved };
        let t =
            attachments.get(location as usize - 1).ok_or_else(|| GpuError::Input(format!("no draw has written fragment output {location} to this target")))?;
        let held = gpu.device.hold();
        flush_clear(&held, self);
        self.read_texture(&held, t)
    }

    fn read_texture(&self, held: &Held<'_>, texture: &wgpu::Texture) -> Result<Image, GpuError> {
        let (buf, bpr) = self.copy_to_readback(held, texture)?;
        wait_mapped(held, &buf)?;
        self.image_from_readback(&buf, bpr)
    }

    /// Copies `texture` into a new mappable buffer (rows padded to 256 bytes: the row pitch is
    /// returned with it) and submits the copy.
    pub(crate) fn copy_to_readback(&self, held: &Held<'_>, texture: &wgpu::Texture) -> Result<(wgpu::Buffer, u32), GpuError> {
        let bpr = (self.width * 4).div_ceil(256) * 256;
        let buf = held.checked("read-back", || {
            held.device().create_buffer(&wgpu::BufferDescriptor {
                label: Some("glsl-run readback"),
                size: u64::from(bpr) * u64::from(self.height),
                usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
                mapped_at_creation: false,
            })
        })?;
        let mut enc = held.device().create_command_encoder(&Default::default());
        enc.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo { texture, mip_level: 0, origin: wgpu::Origin3d::ZERO, aspect: wgpu::TextureAspect::All },
            wgpu::TexelCopyBufferInfo {
                buffer: &buf,
                layout: wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(bpr), rows_per_image: Some(self.height) },
            },
            wgpu::Extent3d { width: self.width, height: self.height, depth_or_array_layers: 1 },
        );
        held.queue().submit([enc.finish()]);
        Ok((buf, bpr))
    }

    /// The upright image in a mapped read-back buffer (rows `bpr` bytes apart), which is unmapped.
    pub(crate) fn image_from_readback(&self, buf: &wgpu::Buffer, bpr: u32) -> Result<Image, GpuError> {
        let row = self.width as usize * 4;
        let rows = read_mapped(buf, |data| {
            let mut rows = Vec::with_capacity(row * self.height as usize);
            for r in 0..self.height as usize {
                rows.extend_from_slice(&data[r * bpr as usize..r * bpr as usize + row]);
            }
            rows
        })?;
        Ok(Image::from_bottom_up(self.width, self.height, &rows))
    }

    /// In a browser: [`Target::read`], awaited on the browser's event loop (a map there
    /// completes only once the page's code has returned to it).
    #[cfg(target_arch = "wasm32")]
    pub async fn read_in_browser(&self, gpu: &Gpu) -> Result<Image, GpuError> {
        let (buf, bpr) = {
            let held = gpu.device.hold();
            flush_clear(&held, self);
            self.copy_to_readback(&held, &self.color)?
        };
        crate::browser::mapped(&buf).await.map_err(|why| GpuError::Rejected { what: "read-back".into(), why })?;
        self.image_from_readback(&buf, bpr)
    }
}

/// Maps a read-back buffer, waits, and hands its bytes to `read` (then unmaps it).
fn map_read<T>(held: &Held<'_>, buf: &wgpu::Buffer, read: impl FnOnce(&[u8]) -> T) -> Result<T, GpuError> {
    wait_mapped(held, buf)?;
    read_mapped(buf, read)
}

/// Maps a read-back buffer and waits until it is mapped.
fn wait_mapped(held: &Held<'_>, buf: &wgpu::Buffer) -> Result<(), GpuError> {
    let slice = buf.slice(..);
    let (tx, rx) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |r| {
        let _ = tx.send(r);
    });
    held.wait_idle().map_err(|e| GpuError::Rejected { what: "read-back".into(), why: e.to_string() })?;
    // Blocking: on a backend that is not serialised another thread's poll may be the one that
    // runs this callback, a moment after our own wait returns.
    match rx.recv() {
        Ok(Ok(())) => Ok(()),
        Ok(Err(e)) => Err(GpuError::Rejected { what: "read-back".into(), why: e.to_string() }),
        Err(_) => Err(GpuError::Rejected { what: "read-back".into(), why: "the map callback never ran".into() }),
    }
}

/// The bytes of a mapped buffer handed to `read`; the buffer is unmapped after.
fn read_mapped<T>(buf: &wgpu::Buffer, read: impl FnOnce(&[u8]) -> T) -> Result<T, GpuError> {
    let data = buf.slice(..).get_mapped_range().map_err(|e| GpuError::Rejected { what: "read-back".into(), why: e.to_string() })?;
    let out = read(&data);
    drop(data);
    buf.unmap();
    Ok(out)
}

/// Vertex data on the device, ready to draw with one program (see [`Gpu::upload`]).
pub struct Uploaded {
    buffers: OnDevice<Vec<wgpu::Buffer>>,
    indices: Option<(OnDevice<wgpu::Buffer>, u32)>,
    count: u32,
    /// The vertices in the buffers (what an index can name).
    vertices: u32,
    topology: Topology,
}

/// GL's primitive order as index lists for WebGPU's list topologies: fans and loops expanded,
/// strips too when flat varyings need each primitive's last vertex moved first (GL's provoking
/// vertex is the last, WebGPU's the first; rotating a triangle keeps its winding).
fn list_indices(topology: Topology, base: &[u32], rotate: bool) -> (Topology, Vec<u32>) {
    let mut out = Vec::with_capacity(base.len() * 3);
    let tri = |out: &mut Vec<u32>, a: u32, b: u32, c: u32| {
        if rotate {
            out.extend_from_slice(&[c, a, b]);
        } else {
            out.extend_from_slice(&[a, b, c]);
        }
    };
    match topology {
        Topology::Triangles => {
            for t in base.chunks_exact(3) {
                tri(&mut out, t[0], t[1], t[2]);
            }
            (Topology::Triangles, out)
        }
        Topology::TriangleStrip => {
            for k in 0..base.len().saturating_sub(2) {
                if k % 2 == 0 {
                    tri(&mut out, base[k], base[k + 1], base[k + 2]);
                } else {
                    tri(&mut out, base[k + 1], base[k], base[k + 2]);
                }
            }
            (Topology::Triangles, out)
        }
        Topology::TriangleFan => {
            for k in 1..base.len().saturating_sub(1) {
                tri(&mut out, base[0], base[k], base[k + 1]);
            }
            (Topology::Triangles, out)
        }
        Topology::Lines => {
            for l in base.chunks_exact(2) {
                if rotate { out.extend_from_slice(&[l[1], l[0]]) } else { out.extend_from_slice(&[l[0], l[1]]) }
            }
            (Topology::Lines, out)
        }
        Topology::LineStrip | Topology::LineLoop => {
            let n = base.len();
            let segs = if topology == Topology::LineLoop && n > 1 { n } else { n.saturating_sub(1) };
            for k in 0..segs {
                let (a, b) = (base[k], base[(k + 1) % n]);
                if rotate { out.extend_from_slice(&[b, a]) } else { out.extend_from_slice(&[a, b]) }
            }
            (Topology::Lines, out)
        }
        Topology::Points => (Topology::Points, base.to_vec()),
    }
}

impl Gpu {
    /// Uploads vertex data for `program`: one buffer per active attribute, matched by name,
    /// missing components filled from (0, 0, 0, 1) as GL does.
    pub fn upload(&self, program: &Program, input: &VertexInput) -> Result<Uploaded, GpuError> {
        let held = self.device.hold();
        let r = &program.reflection;
        let vertices = match &input.indices {
            Some(ix) => ix.iter().copied().max().map_or(0, |m| m + 1),
            None => input.count,
        };
        let mut buffers = Vec::with_capacity(r.attributes.len());
        for a in &r.attributes {
            let (_, rows, cols) = vertex_columns(&a.gl_type).ok_or_else(|| GpuError::Input(format!("attribute `{}` cannot be fed", a.name)))?;
            // All components of a vertex, column after column for a matrix; each column's
            // missing components come from (0, 0, 0, 1), as for any generic attribute.
            let n = rows * cols;
            let src = input.attributes.iter().find(|x| x.name == a.name);
            let int = a.gl_type.starts_with('i');
            let uint = a.gl_type.starts_with('u');
            let mut bytes: Vec<u8> = Vec::with_capacity(vertices as usize * n as usize * 4);
            match src {
                None if !input.constant_missing => {
                    return Err(GpuError::Input(format!("the program reads attribute `{}` ({}), which the vertex data does not provide", a.name, a.gl_type)));
                }
                None => {
                    for _ in 0..vertices.max(1) {
                        for c in 0..n {
                            let v = if c % rows == 3 { 1.0f32 } else { 0.0 };
                            bytes.extend_from_slice(
                                &(if int {
                                    (v as i32).to_le_bytes()
                                } else if uint {
                                    (v as u32).to_le_bytes()
                                } else {
                                    v.to_le_bytes()
                                }),
                            );
                        }
                    }
                }
                Some(x) => {
                    let k = x.components.max(1) as usize;
                    if x.values.len() < vertices as usize * k {
                        return Err(GpuError::Input(format!(
                            "attribute `{}` has {} values; {vertices} vertices of {k} components need {}",
                            a.name,
                            x.values.len(),
                            vertices as usize * k
                        )));
                    }
                    for v in 0..vertices as usize {
                        for c in 0..n as usize {
                            let default = if c % rows as usize == 3 { 1.0f64 } else { 0.0 };
                            let val: f64 = if c < k {
                                match &x.values {
                                    VertexValues::F32(d) => f64::from(d[v * k + c]),
                                    VertexValues::I32(d) => f64::from(d[v * k + c]),
                                    VertexValues::U32(d) => f64::from(d[v * k + c]),
                                }
                            } else {
                                default
                            };
                            let b = if int {
                                (val as i32).to_le_bytes()
                            } else if uint {
                                (val as u32).to_le_bytes()
                            } else {
                                match &x.values {
                                    VertexValues::F32(d) if c < k => d[v * k + c].to_le_bytes(),
                                    _ => (val as f32).to_le_bytes(),
                                }
                            };
                            bytes.extend_from_slice(&b);
                        }
                    }
                }
            }
            if bytes.is_empty() {
                bytes.resize(16, 0);
            }
            buffers.push(held.checked("vertex data", || {
                held.device().create_buffer_init(&wgpu::util::BufferInitDescriptor {
                    label: Some(&a.name),
                    contents: &bytes,
                    usage: wgpu::BufferUsages::VERTEX,
                })
            })?);
        }
        let base: Vec<u32> = match &input.indices {
            Some(ix) => ix.clone(),
            None => (0..input.count).collect(),
        };
        // WebGPU's flat varyings take the first vertex of a primitive; wgpu's GL backend leaves
        // GL's own last-vertex rule in place (it never calls glProvokingVertex), so primitives
        // are rotated everywhere but there.
        let rotate = program.has_flat && self.info.backend != "gl";
        let needs_list = rotate || matches!(input.topology, Topology::TriangleFan | Topology::LineLoop | Topology::LineStrip | Topology::TriangleStrip);
        let (topology, indices) = if needs_list || input.indices.is_some() {
            let (t, ix) = list_indices(input.topology, &base, rotate);
            (t, Some(ix))
        } else {
            (input.topology, None)
        };
        let count = indices.as_ref().map_or(input.count, |i| i.len() as u32);
        let indices = match indices {
            Some(ix) if !ix.is_empty() => Some((
                held.keep(held.checked("vertex data", || {
                    held.device().create_buffer_init(&wgpu::util::BufferInitDescriptor {
                        label: Some("glsl-run indices"),
                        contents: &ix.iter().flat_map(|i| i.to_le_bytes()).collect::<Vec<u8>>(),
                        usage: wgpu::BufferUsages::INDEX,
                    })
                })?),
                ix.len() as u32,
            )),
            _ => None,
        };
        Ok(Uploaded { buffers: held.keep(buffers), indices, count, vertices: input.count, topology })
    }

    /// Clears the colour and/or depth buffer (GL's `glClear` with the current clear values).
    pub fn clear(&self, target: &Target, color: Option<[f64; 4]>, depth: Option<f32>) {
        let old = target.pending.get();
        let depth = if target.depth.is_some() { depth } else { None };
        target.pending.set(Some(Clear { color: color.or(old.and_then(|c| c.color)), depth: depth.or(old.and_then(|c| c.depth)) }));
    }
}

/// Does a pending clear now (before a read).
fn flush_clear(held: &Held<'_>, target: &Target) {
    if let Some(c) = target.pending.take() {
        clear_now(held, target, c.color, c.depth);
    }
}

fn clear_now(held: &Held<'_>, target: &Target, color: Option<[f64; 4]>, depth: Option<f32>) {
    let view = target.color.create_view(&Default::default());
    let msaa_view = target.msaa.as_ref().map(|t| t.create_view(&Default::default()));
    let depth_view = target.depth.as_ref().map(|t| t.create_view(&Default::default()));
    let mut enc = held.device().create_command_encoder(&Default::default());
    {
        let load = match color {
            Some(c) => wgpu::LoadOp::Clear(wgpu::Color { r: c[0], g: c[1], b: c[2], a: c[3] }),
            None => wgpu::LoadOp::Load,
        };
        let (v, resolve) = match &msaa_view {
            Some(m) => (m, Some(&view)),
            None => (&view, None),
        };
        let _pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("glsl-run clear"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: v,
                depth_slice: None,
                resolve_target: resolve,
                ops: wgpu::Operations { load, store: wgpu::StoreOp::Store },
            })],
            depth_stencil_attachment: depth_view.as_ref().map(|d| wgpu::RenderPassDepthStencilAttachment {
                view: d,
                depth_ops: Some(wgpu::Operations {
                    load: match depth {
                        Some(z) => wgpu::LoadOp::Clear(z),
                        None => wgpu::LoadOp::Load,
                    },
                    store: wgpu::StoreOp::Store,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
    }
    held.queue().submit([enc.finish()]);
}

impl Gpu {
    /// Draws `mesh` with `program` into `target` (GL's `glDrawArrays`/`glDrawElements` with the
    /// current uniforms and texture units).
    pub fn draw(
        &self,
        target: &mut Target,
        program: &Program,
        mesh: &Uploaded,
        uniforms: &mut Uniforms,
        units: &TextureUnits,
        state: DrawState,
    ) -> Result<(), GpuError> {
        let held = self.device.hold();
        let key = PipelineKey { topology: mesh.topology, depth: target.depth.as_ref().map(|_| state.depth_test), samples: target.samples, cull: state.cull };
        let pipeline = program.pipeline(&held, key)?;
        let sites = target.site_buffer(&held, program, mesh.vertices)?;
        // GL's `gl_NumSamples` (GLSL 4.00) is the sample count of the framebuffer drawn to.
        if uniforms.reflection().uniforms.iter().any(|u| u.builtin && u.name == NUM_SAMPLES) {
            let samples = i32::try_from(target.samples).unwrap_or(i32::MAX);
            uniforms.set(NUM_SAMPLES, &UniformValue::Int(vec![samples])).map_err(|e| GpuError::Input(e.to_string()))?;
        }
        // glsl-run's own built-in for `layout(origin_upper_left) in vec4 gl_FragCoord;`.
        if uniforms.reflection().uniforms.iter().any(|u| u.builtin && u.name == FRAMEBUFFER_HEIGHT) {
            uniforms.set(FRAMEBUFFER_HEIGHT, &UniformValue::Float(vec![target.height as f32])).map_err(|e| GpuError::Input(e.to_string()))?;
        }
        let bind = self.bind_group(&held, program, uniforms, units, sites.as_ref())?;
        let extra = target.extra_views(&held, program.extra_targets())?;
        let view = target.color.create_view(&Default::default());
        let msaa_view = target.msaa.as_ref().map(|t| t.create_view(&Default::default()));
        let depth_view = target.depth.as_ref().map(|t| t.create_view(&Default::default()));
        let mut enc = held.device().create_command_encoder(&Default::default());
        let clear = target.pending.take();
        let color_load = match clear.and_then(|c| c.color) {
            Some(c) => wgpu::LoadOp::Clear(wgpu::Color { r: c[0], g: c[1], b: c[2], a: c[3] }),
            None => wgpu::LoadOp::Load,
        };
        let depth_load = match clear.and_then(|c| c.depth) {
            Some(z) => wgpu::LoadOp::Clear(z),
            None => wgpu::LoadOp::Load,
        };
        {
            let (v, resolve) = match &msaa_view {
                Some(m) => (m, Some(&view)),
                None => (&view, None),
            };
            let mut colors = vec![Some(wgpu::RenderPassColorAttachment {
                view: v,
                depth_slice: None,
                resolve_target: resolve,
                ops: wgpu::Operations { load: color_load, store: wgpu::StoreOp::Store },
            })];
            for (i, (e, resolved)) in extra.iter().enumerate() {
                let present = program.reflection.fragment_outputs.iter().any(|o| o.location == i as u32 + 1);
                colors.push(present.then_some(wgpu::RenderPassColorAttachment {
                    view: e,
                    depth_slice: None,
                    resolve_target: resolved.as_ref(),
                    // Kept: `Target::read_output` reads them (the non-finite check). glClear
                    // clears every draw buffer; the non-finite flags start at zero.
                    ops: wgpu::Operations {
                        load: match color_load {
                            wgpu::LoadOp::Clear(_) if program.reflection.nonfinite_output == Some(i as u32 + 1) => {
                                wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT)
                            }
                            l => l,
                        },
                        store: wgpu::StoreOp::Store,
                    },
                }));
            }
            let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("glsl-run draw"),
                color_attachments: &colors,
                depth_stencil_attachment: depth_view.as_ref().map(|d| wgpu::RenderPassDepthStencilAttachment {
                    view: d,
                    depth_ops: Some(wgpu::Operations { load: depth_load, store: wgpu::StoreOp::Store }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(&pipeline);
            pass.set_bind_group(0, &*bind, &[]);
            for (i, b) in mesh.buffers.iter().enumerate() {
                pass.set_vertex_buffer(i as u32, b.slice(..));
            }
            match &mesh.indices {
                Some((ib, n)) => {
                    pass.set_index_buffer(ib.slice(..), wgpu::IndexFormat::Uint32);
                    pass.draw_indexed(0..*n, 0, 0..1);
                }
                None => pass.draw(0..mesh.count, 0..1),
            }
        }
        let cmd = held.checked("draw", || enc.finish())?;
        held.queue().submit([cmd]);
        Ok(())
    }

    fn bind_group(
        &self,
        held: &Held<'_>,
        program: &Program,
        uniforms: &mut Uniforms,
        units: &TextureUnits,
        sites: Option<&OnDevice<wgpu::Buffer>>,
    ) -> Result<OnDevice<wgpu::BindGroup>, GpuError> {
        let r = &program.reflection;
        // Device buffers are made once and rewritten only when a value changed.
        let fresh = uniforms.cache.as_ref().is_none_or(|c| c.buffers.len() != uniforms.buffers.len());
        if fresh {
            let bufs: Vec<wgpu::Buffer> = uniforms
                .buffers
                .iter()
                .map(|b| {
                    held.device().create_buffer_init(&wgpu::util::BufferInitDescriptor {
                        label: Some("glsl-run uniforms"),
                        contents: &b.bytes,
                        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                    })
                })
                .collect();
            uniforms.cache = Some(crate::uniforms::GpuCache { buffers: held.keep(bufs), bind: None });
            for b in &mut uniforms.buffers {
                b.dirty = false;
            }
        } else if let Some(c) = &uniforms.cache {
            for (b, buf) in uniforms.buffers.iter_mut().zip(c.buffers.iter()) {
                if b.dirty {
                    held.queue().write_buffer(buf, 0, &b.bytes);
                    b.dirty = false;
                }
            }
        }
        // (texture binding, view, sampler binding, sampler, a depth comparison sampler)
        type Bound = (u32, OnDevice<wgpu::TextureView>, u32, OnDevice<wgpu::Sampler>, bool);
        let mut views: Vec<Bound> = Vec::new();
        for (i, t) in r.textures.iter().enumerate() {
            let unit = uniforms.units.get(i).copied().unwrap_or(0);
            // OpenGL refuses the draw (GL_INVALID_OPERATION) when samplers of different types
            // read the same unit; so does glsl-run, rather than draw something GL would not.
            if let Some(o) =
                r.textures[..i].iter().enumerate().find(|(j, o)| uniforms.units.get(*j).copied().unwrap_or(0) == unit && o.gl_type != t.gl_type).map(|(_, o)| o)
            {
                return Err(GpuError::Input(format!(
                    "samplers `{}` ({}) and `{}` ({}) both read texture unit {unit}; OpenGL refuses such a draw (GL_INVALID_OPERATION): give one of them another unit (in a scene: `[uniforms] {} = 1`)",
                    o.name, o.gl_type, t.name, t.gl_type, t.name
                )));
            }
            let want = view_dimension(&t.dimension);
            // A GL unit holds a texture per target: a sampler reads the unit's texture of its
            // own target (a rectangle sampler the rectangle texture, a 1D array sampler the 1D
            // array texture), never one of another.
            let bound = units.units.get(&unit).filter(|tex| reads_target(tex.dim, &t.gl_type) && t.sample_type == "float");
            if t.sample_type != "float" && units.units.contains_key(&unit) {
                return Err(GpuError::Input(format!(
                    "sampler `{}` ({}) needs a {} texture; glsl-run's textures are RGBA8 colour",
                    t.name, t.gl_type, t.sample_type
                )));
            }
            let (view, sampler) = match bound {
                Some(tex) => (tex.view.clone(), tex.sampler.clone()),
                None => self.fallbacks.get(want, &t.sample_type),
            };
            views.push((t.texture_binding, view, t.sampler_binding, sampler, t.multisampled));
        }
        // The key holds the views and samplers themselves, so none can be freed and another
        // made at its address while the cached bind group refers to it.
        let key: Vec<(OnDevice<wgpu::TextureView>, OnDevice<wgpu::Sampler>)> = views.iter().map(|(_, v, _, s, _)| (v.clone(), s.clone())).collect();
        let Some(cache) = uniforms.cache.as_mut() else { return Err(GpuError::Input("internal error: no uniform buffers".into())) };
        // A checked program's bind group holds its target's site buffer: made for each draw.
        if let Some((id, k, bg)) = &cache.bind
            && sites.is_none()
            && *id == program.id
            && k.len() == key.len()
            && k.iter().zip(&key).all(|(a, b)| OnDevice::same(&a.0, &b.0) && OnDevice::same(&a.1, &b.1))
        {
            return Ok(bg.clone());
        }
        let bufs = &cache.buffers;
        let mut entries: Vec<wgpu::BindGroupEntry<'_>> = Vec::new();
        for (b, buf) in uniforms.buffers.iter().zip(bufs.iter()) {
            entries.push(wgpu::BindGroupEntry { binding: b.binding, resource: buf.as_entire_binding() });
        }
        for (tb, view, sb, sampler, ms) in &views {
            entries.push(wgpu::BindGroupEntry { binding: *tb, resource: wgpu::BindingResource::TextureView(view) });
            if !*ms {
                entries.push(wgpu::BindGroupEntry { binding: *sb, resource: wgpu::BindingResource::Sampler(sampler) });
            }
        }
        if let (Some(buffer), Some(trace)) = (sites, &r.site_trace) {
            entries.push(wgpu::BindGroupEntry { binding: trace.binding, resource: buffer.as_entire_binding() });
        }
        let bg = held.keep(held.checked("bind group", || {
            held.device().create_bind_group(&wgpu::BindGroupDescriptor { label: Some("glsl-run"), layout: &program.on_device.bind_layout, entries: &entries })
        })?);
        cache.bind = Some((program.id, key, bg.clone()));
        Ok(bg)
    }
}

/// Whether a sampler of GL type `gl_type` (`sampler2D`, `isampler1DArray`, ...) reads a
/// texture of dimension `dim`: the texture target its type names.
fn reads_target(dim: crate::TextureDim, gl_type: &str) -> bool {
    let Some(at) = gl_type.find("sampler") else { return false };
    let rest = gl_type[at + "sampler".len()..].trim_end_matches("Shadow");
    match dim {
        crate::TextureDim::D1 => rest == "1D",
        crate::TextureDim::D1Array => rest == "1DArray",
        crate::TextureDim::D2 => rest == "2D",
        crate::TextureDim::D2Array => rest == "2DArray",
        crate::TextureDim::D3 => rest == "3D",
        crate::TextureDim::Cube => rest == "Cube",
        crate::TextureDim::Rect => rest == "2DRect",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn provoking_vertex_rotation_keeps_winding() {
        let (_, ix) = list_indices(Topology::Triangles, &[0, 1, 2], true);
        assert_eq!(ix, [2, 0, 1]);
        let (_, ix) = list_indices(Topology::TriangleStrip, &[0, 1, 2, 3], false);
        assert_eq!(ix, [0, 1, 2, 2, 1, 3]);
        let (_, ix) = list_indices(Topology::TriangleFan, &[0, 1, 2, 3], false);
        assert_eq!(ix, [0, 1, 2, 0, 2, 3]);
    }
}
