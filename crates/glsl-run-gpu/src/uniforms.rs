//! Uniform values by OpenGL name, written into the std140 bytes of each stage's buffer.
//!
//! Names are what `glGetUniformLocation` takes: `Shininess`, `Lights[2].color`, `w[3]` (element
//! 3 of `w`), `w` or `w[0]` (from element 0 on, as `glUniform1fv` with a count), `Block.member`.
//! A sampler's value is its texture unit. A uniform declared in both stages is written to both
//! buffers. Unset uniforms keep their declared initializer, or zero (GL's defaults).

use crate::serial::OnDevice;
use glsl_run_front::{Reflection, Uniform};
use glsl_run_inputs::UniformValue;

#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SetError {
    /// Not a uniform of the program, or one GL would drop as inactive.
    #[error("`{0}` is not an active uniform of the program")]
    Inactive(String),
    #[error("`{name}` is a {ty}: it takes {want} value(s), {got} given")]
    Count { name: String, ty: String, want: usize, got: usize },
    #[error("`{name}` has {size} element(s); element {index} does not exist")]
    Index { name: String, size: u32, index: u32 },
}

/// One uniform buffer's bytes.
#[derive(Clone, Debug)]
pub(crate) struct Buffer {
    pub binding: u32,
    pub bytes: Vec<u8>,
    pub dirty: bool,
}

/// The values of a program's uniforms and samplers.
#[derive(Debug)]
pub struct Uniforms {
    pub(crate) buffers: Vec<Buffer>,
    /// Texture unit of each reflected sampler (same order as `Reflection::textures`).
    pub(crate) units: Vec<u32>,
    reflection: std::sync::Arc<Reflection>,
    /// The device buffers and the last bind group, reused while nothing changes.
    pub(crate) cache: Option<GpuCache>,
}

/// A clone gets its own device buffers (made at its first draw).
impl Clone for Uniforms {
    fn clone(&self) -> Uniforms {
        let mut buffers = self.buffers.clone();
        for b in &mut buffers {
            b.dirty = true;
        }
        Uniforms { buffers, units: self.units.clone(), reflection: self.reflection.clone(), cache: None }
    }
}

/// What [`Uniforms`] keeps on the device between draws.
#[derive(Clone, Debug)]
pub(crate) struct GpuCache {
    pub buffers: OnDevice<Vec<wgpu::Buffer>>,
    /// (program id, texture views and samplers bound) → bind group.
    #[allow(clippy::type_complexity)]
    pub bind: Option<(u64, Vec<(OnDevice<wgpu::TextureView>, OnDevice<wgpu::Sampler>)>, OnDevice<wgpu::BindGroup>)>,
}

fn element_components(u: &Uniform) -> usize {
    let t = u.gl_type.as_ref();
    let n = |s: &str| s.chars().last().and_then(|c| c.to_digit(10)).unwrap_or(1) as usize;
    if let Some(rest) = t.strip_prefix("mat").or_else(|| t.strip_prefix("dmat")) {
        return match rest.split_once('x') {
            Some((c, r)) => c.parse::<usize>().unwrap_or(4) * r.parse::<usize>().unwrap_or(4),
            None => rest.parse::<usize>().map_or(16, |k| k * k),
        };
    }
    if t.contains("vec") { n(t) } else { 1 }
}

fn matrix_shape(u: &Uniform) -> Option<(usize, usize)> {
    let rest = u.gl_type.strip_prefix("mat").or_else(|| u.gl_type.strip_prefix("dmat"))?;
    Some(match rest.split_once('x') {
        Some((c, r)) => (c.parse().ok()?, r.parse().ok()?),
        None => {
            let k = rest.parse().ok()?;
            (k, k)
        }
    })
}

/// `name[3]` → (`name`, Some(3)).
fn split_index(name: &str) -> (&str, Option<u32>) {
    if let Some(open) = name.rfind('[')
        && name.ends_with(']')
        && let Ok(i) = name[open + 1..name.len() - 1].parse::<u32>()
    {
        return (&name[..open], Some(i));
    }
    (name, None)
}

impl Uniforms {
    /// Buffers of the right sizes with every uniform at its initializer or zero, samplers on
    /// unit 0.
    pub fn new(reflection: std::sync::Arc<Reflection>) -> Uniforms {
        let buffers: Vec<Buffer> =
            reflection.uniform_buffers.iter().map(|b| Buffer { binding: b.binding, bytes: vec![0; b.size as usize], dirty: true }).collect();
        let units = reflection.textures.iter().map(|t| t.unit).collect();
        let mut u = Uniforms { buffers, units, reflection: reflection.clone(), cache: None };
        for un in &reflection.uniforms {
            if let Some(d) = &un.default {
                let mut flat = Vec::new();
                flatten_json(d, &mut flat);
                let v = UniformValue::Float(flat.iter().map(|f| *f as f32).collect());
                let v = match un.storage.as_ref() {
                    "f64" => UniformValue::Double(flat.clone()),
                    "i32" => UniformValue::Int(flat.iter().map(|f| *f as i32).collect()),
                    "u32" if un.gl_type.starts_with('b') => UniformValue::Bool(flat.iter().map(|f| *f != 0.0).collect()),
                    "u32" => UniformValue::Uint(flat.iter().map(|f| *f as u32).collect()),
                    _ => v,
                };
                let _ = u.write(un, 0, &v);
            }
        }
        u
    }

    pub fn reflection(&self) -> &Reflection {
        &self.reflection
    }

    /// Whether `name` is an active uniform or sampler of the program.
    pub fn has(&self, name: &str) -> bool {
        self.find(name).is_some() || self.sampler_index(name).is_some()
    }

    fn sampler_index(&self, name: &str) -> Option<usize> {
        self.reflection.textures.iter().position(|t| t.name == name)
    }

    /// The reflected uniform and the element index a GL name denotes.
    fn find(&self, name: &str) -> Option<(&Uniform, u32)> {
        let r = &self.reflection;
        if let Some(u) = r.uniforms.iter().find(|u| u.name == name) {
            return Some((u, 0));
        }
        let (base, index) = split_index(name);
        let with0 = format!("{base}[0]");
        if let Some(u) = r.uniforms.iter().find(|u| u.name == with0 && u.array_size >= 1) {
            return Some((u, index.unwrap_or(0)));
        }
        None
    }

    /// Sets a uniform (or a sampler's texture unit) by GL name.
    pub fn set(&mut self, name: &str, value: &UniformValue) -> Result<(), SetError> {
        if let Some(i) = self.sampler_index(name) {
            if value.len() != 1 {
                return Err(SetError::Count { name: name.into(), ty: self.reflection.textures[i].gl_type.clone(), want: 1, got: value.len() });
            }
            self.units[i] = value.u32_at(0);
            return Ok(());
        }
        let reflection = self.reflection.clone();
        let (u, index) = {
            let (u, i) = self.find(name).ok_or_else(|| SetError::Inactive(name.to_string()))?;
            (u.clone(), i)
        };
        let _ = reflection;
        if index >= u.array_size {
            return Err(SetError::Index { name: name.into(), size: u.array_size, index });
        }
        self.write(&u, index, value)
    }

    fn write(&mut self, u: &Uniform, first: u32, value: &UniformValue) -> Result<(), SetError> {
        let per = element_components(u);
        let n = value.len();
        let max_elems = (u.array_size - first) as usize;
        if n == 0 || !n.is_multiple_of(per) || n / per > max_elems {
            return Err(SetError::Count { name: u.name.to_string(), ty: u.gl_type.to_string(), want: per, got: n });
        }
        let shape = matrix_shape(u);
        let is_bool = u.gl_type.starts_with("bool") || u.gl_type.starts_with("bvec");
        for loc in &u.locations {
            let Some(buf) = self.buffers.iter_mut().find(|b| b.binding == loc.binding) else { continue };
            buf.dirty = true;
            for e in 0..n / per {
                let base = loc.offset as usize + (first as usize + e) * u.array_stride as usize;
                for c in 0..per {
                    // Doubles are 8 bytes a component, everything else 4.
                    let width = if u.storage == "f64" { 8 } else { 4 };
                    let off = match shape {
                        Some((_, rows)) => base + (c / rows) * u.matrix_stride as usize + (c % rows) * width,
                        None => base + c * width,
                    };
                    let i = e * per + c;
                    let bytes: Vec<u8> = if is_bool {
                        u32::from(value.truthy(i)).to_le_bytes().to_vec()
                    } else {
                        match u.storage.as_ref() {
                            "i32" => value.i32_at(i).to_le_bytes().to_vec(),
                            "u32" => value.u32_at(i).to_le_bytes().to_vec(),
                            "f64" => value.f64_at(i).to_le_bytes().to_vec(),
                            _ => value.f32_at(i).to_le_bytes().to_vec(),
                        }
                    };
                    if let Some(dst) = buf.bytes.get_mut(off..off + bytes.len()) {
                        dst.copy_from_slice(&bytes);
                    }
                }
            }
        }
        Ok(())
    }

    /// The texture unit a sampler (by GL name) reads.
    pub fn unit(&self, sampler: &str) -> Option<u32> {
        self.sampler_index(sampler).map(|i| self.units[i])
    }
}

fn flatten_json(v: &serde_json_value::Value, out: &mut Vec<f64>) {
    match v {
        serde_json_value::Value::Number(n) => out.push(n.as_f64().unwrap_or(0.0)),
        serde_json_value::Value::Bool(b) => out.push(if *b { 1.0 } else { 0.0 }),
        serde_json_value::Value::Array(a) => a.iter().for_each(|x| flatten_json(x, out)),
        _ => {}
    }
}

/// The JSON value type the reflection's defaults use.
mod serde_json_value {
    pub use glsl_run_front::JsonValue as Value;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_indices() {
        assert_eq!(split_index("w[3]"), ("w", Some(3)));
        assert_eq!(split_index("Lights[2].color"), ("Lights[2].color", None));
        assert_eq!(split_index("w"), ("w", None));
    }
}
