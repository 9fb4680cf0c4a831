//! Textures and texture units: what a sampler uniform's unit points at.

use crate::serial::{Held, OnDevice};
use crate::{Gpu, GpuError};
use glsl_run_inputs::{Filter, TextureDesc, TextureDim, Wrap};
use std::collections::HashMap;

/// An uploaded texture with its sampler (clones share them).
#[derive(Clone)]
pub struct Texture {
    pub(crate) view: OnDevice<wgpu::TextureView>,
    pub(crate) sampler: OnDevice<wgpu::Sampler>,
    pub dim: TextureDim,
}

/// What each texture unit holds (GL's `glActiveTexture` + `glBindTexture`).
#[derive(Clone, Default)]
pub struct TextureUnits {
    pub units: HashMap<u32, Texture>,
}

impl TextureUnits {
    pub fn bind(&mut self, unit: u32, t: Texture) {
        self.units.insert(unit, t);
    }
}

/// What an unbound sampler reads: OpenGL's incomplete texture, (0, 0, 0, 1), of each view
/// dimension and sample type (`float`, `int`, `uint`; `depth` reads 0).
pub(crate) struct Fallbacks {
    pub by_kind: Vec<((wgpu::TextureViewDimension, &'static str), OnDevice<wgpu::TextureView>)>,
    pub sampler: OnDevice<wgpu::Sampler>,
    pub comparison: OnDevice<wgpu::Sampler>,
}

impl Fallbacks {
    /// `cube_arrays`: whether the adapter has cube-map array textures (else none is made).
    pub fn new(held: &Held<'_>, cube_arrays: bool) -> Fallbacks {
        let (device, queue) = (held.device(), held.queue());
        let mut by_kind = Vec::new();
        // An integer sampler reads the bits of (0.0, 0.0, 0.0, 1.0) from an incomplete texture
        // in Mesa (GL leaves the value undefined): 1.0's bits, 0x3f800000, in the alpha.
        let one_bits = 1.0f32.to_bits().to_le_bytes();
        let integer_texel: Vec<u8> = [0u8; 12].into_iter().chain(one_bits).collect();
        let kinds: [(&'static str, wgpu::TextureFormat, Vec<u8>); 4] = [
            ("float", wgpu::TextureFormat::Rgba8Unorm, vec![0, 0, 0, 255]),
            ("sint", wgpu::TextureFormat::Rgba32Sint, integer_texel.clone()),
            ("uint", wgpu::TextureFormat::Rgba32Uint, integer_texel),
            ("depth", wgpu::TextureFormat::Depth32Float, vec![0; 4]),
        ];
        for (kind, format, texel) in kinds.iter().map(|(k, f, t)| (*k, *f, t)) {
            for (vd, dim, layers) in [
                (wgpu::TextureViewDimension::D1, wgpu::TextureDimension::D1, 1),
                (wgpu::TextureViewDimension::D2, wgpu::TextureDimension::D2, 1),
                (wgpu::TextureViewDimension::D2Array, wgpu::TextureDimension::D2, 1),
                (wgpu::TextureViewDimension::D3, wgpu::TextureDimension::D3, 1),
                (wgpu::TextureViewDimension::Cube, wgpu::TextureDimension::D2, 6),
                (wgpu::TextureViewDimension::CubeArray, wgpu::TextureDimension::D2, 6),
            ] {
                let depth = kind == "depth";
                if depth && matches!(dim, wgpu::TextureDimension::D1 | wgpu::TextureDimension::D3) {
                    continue;
                }
                if vd == wgpu::TextureViewDimension::CubeArray && !cube_arrays {
                    continue;
                }
                let t = device.create_texture(&wgpu::TextureDescriptor {
                    label: Some("glsl-run incomplete texture"),
                    size: wgpu::Extent3d { width: 1, height: 1, depth_or_array_layers: layers },
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: dim,
                    format,
                    // Depth: wgpu zero-initialises textures, and 0 is what it should hold.
                    usage: if depth {
                        wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::RENDER_ATTACHMENT
                    } else {
                        wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST
                    },
                    view_formats: &[],
                });
                if !depth {
                    let data: Vec<u8> = texel.iter().copied().cycle().take(texel.len() * layers as usize).collect();
                    queue.write_texture(
                        wgpu::TexelCopyTextureInfo { texture: &t, mip_level: 0, origin: wgpu::Origin3d::ZERO, aspect: wgpu::TextureAspect::All },
                        &data,
                        wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(texel.len() as u32), rows_per_image: Some(1) },
                        wgpu::Extent3d { width: 1, height: 1, depth_or_array_layers: layers },
                    );
                }
                let view = t.create_view(&wgpu::TextureViewDescriptor { dimension: Some(vd), ..Default::default() });
                by_kind.push(((vd, kind), held.keep(view)));
            }
        }
        let sampler = held.keep(device.create_sampler(&wgpu::SamplerDescriptor::default()));
        // GL's default comparison function.
        let comparison = held.keep(device.create_sampler(&wgpu::SamplerDescriptor { compare: Some(wgpu::CompareFunction::LessEqual), ..Default::default() }));
        Fallbacks { by_kind, sampler, comparison }
    }

    /// The incomplete texture for a view dimension and sample type, with a sampler of the
    /// binding type the program declares.
    pub fn get(&self, d: wgpu::TextureViewDimension, sample_type: &str) -> (OnDevice<wgpu::TextureView>, OnDevice<wgpu::Sampler>) {
        let kind = match sample_type {
            "int" => "sint",
            "uint" => "uint",
            "depth" => "depth",
            _ => "float",
        };
        let view = self
            .by_kind
            .iter()
            .find(|((x, k), _)| *x == d && *k == kind)
            .or_else(|| self.by_kind.iter().find(|((x, k), _)| *x == wgpu::TextureViewDimension::D2 && *k == kind))
            .map_or_else(|| self.by_kind[1].1.clone(), |(_, v)| v.clone());
        let sampler = if kind == "depth" { self.comparison.clone() } else { self.sampler.clone() };
        (view, sampler)
    }
}

fn address(w: Wrap) -> wgpu::AddressMode {
    match w {
        Wrap::ClampToEdge => wgpu::AddressMode::ClampToEdge,
        Wrap::Repeat => wgpu::AddressMode::Repeat,
        Wrap::MirroredRepeat => wgpu::AddressMode::MirrorRepeat,
    }
}

impl Gpu {
    pub fn create_texture(&self, d: &TextureDesc) -> Result<Texture, GpuError> {
        let held = self.device.hold();
        let layers = match d.dim {
            TextureDim::Cube => 6,
            TextureDim::D2Array | TextureDim::D1Array | TextureDim::D3 => d.layers.max(1),
            _ => 1,
        };
        if d.dim == TextureDim::D1Array && d.height != 1 {
            return Err(GpuError::Input(format!("a 1D array texture has height 1, not {}", d.height)));
        }
        let expected = (d.width * d.height * layers * 4) as usize;
        if d.width == 0 || d.height == 0 || d.data.len() != expected {
            return Err(GpuError::Input(format!("texture data has {} bytes; {}×{}×{layers} RGBA8 texels need {expected}", d.data.len(), d.width, d.height)));
        }
        let dimension = match d.dim {
            TextureDim::D1 => wgpu::TextureDimension::D1,
            TextureDim::D3 => wgpu::TextureDimension::D3,
            _ => wgpu::TextureDimension::D2,
        };
        let levels = if d.mipmaps && !matches!(d.dim, TextureDim::D1 | TextureDim::D1Array | TextureDim::D3 | TextureDim::Rect) {
            32 - d.width.max(d.height).leading_zeros()
        } else {
            1
        };
        let tex = held.checked("texture", || {
            held.device().create_texture(&wgpu::TextureDescriptor {
                label: Some("glsl-run texture"),
                size: wgpu::Extent3d { width: d.width, height: d.height, depth_or_array_layers: layers },
                mip_level_count: levels,
                sample_count: 1,
                dimension,
                format: wgpu::TextureFormat::Rgba8Unorm,
                usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
                view_formats: &[],
            })
        })?;
        let (mut data, mut w, mut h) = (d.data.clone(), d.width, d.height);
        for level in 0..levels {
            held.queue().write_texture(
                wgpu::TexelCopyTextureInfo { texture: &tex, mip_level: level, origin: wgpu::Origin3d::ZERO, aspect: wgpu::TextureAspect::All },
                &data,
                wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(w * 4), rows_per_image: Some(h) },
                wgpu::Extent3d { width: w, height: h, depth_or_array_layers: layers },
            );
            if level + 1 < levels {
                (data, w, h) = glsl_run_inputs::downsample(&data, w, h, layers);
            }
        }
        let vd = match d.dim {
            TextureDim::D1 => wgpu::TextureViewDimension::D1,
            TextureDim::D2 | TextureDim::Rect => wgpu::TextureViewDimension::D2,
            TextureDim::D2Array | TextureDim::D1Array => wgpu::TextureViewDimension::D2Array,
            TextureDim::D3 => wgpu::TextureViewDimension::D3,
            TextureDim::Cube => wgpu::TextureViewDimension::Cube,
        };
        let view = tex.create_view(&wgpu::TextureViewDescriptor { dimension: Some(vd), ..Default::default() });
        let f = match d.filter {
            Filter::Nearest => wgpu::FilterMode::Nearest,
            Filter::Linear => wgpu::FilterMode::Linear,
        };
        let mip = match d.filter {
            Filter::Nearest => wgpu::MipmapFilterMode::Nearest,
            Filter::Linear => wgpu::MipmapFilterMode::Linear,
        };
        let sampler = held.device().create_sampler(&wgpu::SamplerDescriptor {
            label: Some("glsl-run sampler"),
            address_mode_u: address(d.wrap),
            address_mode_v: address(d.wrap),
            address_mode_w: address(d.wrap),
            mag_filter: f,
            min_filter: f,
            mipmap_filter: mip,
            ..Default::default()
        });
        Ok(Texture { view: held.keep(view), sampler: held.keep(sampler), dim: d.dim })
    }
}
