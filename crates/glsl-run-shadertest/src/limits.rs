//! The implementation limits a `[require]` line asks about (`GL_MAX_VARYING_COMPONENTS >= 64`,
//! `INT GL_MAX_DRAW_BUFFERS >= 4`), in OpenGL's units, so a file skips only when glsl-run really
//! has less than it needs, and says which limit and where glsl-run's number comes from.
//!
//! Where wgpu reports the device's own limit it is the answer (inter-stage variables for
//! varyings, the uniform buffer binding size for uniform components, ...); where it does not,
//! OpenGL 3.3's minimum for the limit stands for it (every GL 3.3 implementation has at least
//! that). The OpenGL comparison path (`--compare-gl`) does not query its driver: it answers with
//! the minimums too.

use glsl_run_gpu::Gpu;

/// One limit: its GL name, its value in GL's units, and where the value comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Limit {
    pub name: &'static str,
    pub value: i64,
    pub source: String,
}

/// The limits a `[require]` section can be checked against.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Limits {
    limits: Vec<Limit>,
    /// The device computes with 64-bit floats (`GL_ARB_gpu_shader_fp64`: wgpu's SHADER_F64).
    pub doubles: bool,
    /// The device has cube-map array textures (`GL_ARB_texture_cube_map_array`).
    pub cube_arrays: bool,
}

/// OpenGL 3.3 core's minimum values of its implementation-dependent limits (the specification's
/// tables 6.36 to 6.41), for every `GL_MAX_*` a `.shader_test` for GLSL up to 3.30 asks about.
const GL_3_3_MINIMUMS: &[(&str, i64)] = &[
    ("GL_MAX_VERTEX_ATTRIBS", 16),
    ("GL_MAX_VERTEX_UNIFORM_COMPONENTS", 1024),
    ("GL_MAX_FRAGMENT_UNIFORM_COMPONENTS", 1024),
    ("GL_MAX_VARYING_COMPONENTS", 60),
    // GL 2's name for GL_MAX_VARYING_COMPONENTS (the same enum).
    ("GL_MAX_VARYING_FLOATS", 60),
    ("GL_MAX_VERTEX_OUTPUT_COMPONENTS", 64),
    ("GL_MAX_FRAGMENT_INPUT_COMPONENTS", 128),
    ("GL_MAX_TEXTURE_IMAGE_UNITS", 16),
    ("GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS", 16),
    ("GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS", 48),
    ("GL_MAX_TEXTURE_SIZE", 1024),
    ("GL_MAX_DRAW_BUFFERS", 8),
    ("GL_MAX_COLOR_ATTACHMENTS", 8),
    ("GL_MAX_UNIFORM_BLOCK_SIZE", 16384),
    ("GL_MAX_VERTEX_UNIFORM_BLOCKS", 12),
    ("GL_MAX_FRAGMENT_UNIFORM_BLOCKS", 12),
    ("GL_MAX_COMBINED_UNIFORM_BLOCKS", 36),
    ("GL_MAX_UNIFORM_BUFFER_BINDINGS", 36),
    ("GL_MAX_CLIP_DISTANCES", 8),
    // GL_ARB_get_program_binary is not provided: no binary formats.
    ("GL_NUM_PROGRAM_BINARY_FORMATS", 0),
];

impl Limits {
    /// OpenGL 3.3's minimum for every limit.
    pub fn gl_3_3_minimums() -> Limits {
        Limits {
            limits: GL_3_3_MINIMUMS.iter().map(|&(name, value)| Limit { name, value, source: "OpenGL 3.3's minimum".into() }).collect(),
            doubles: false,
            cube_arrays: false,
        }
    }

    /// The same limits, with or without 64-bit floats.
    pub fn with_doubles(self, doubles: bool) -> Limits {
        Limits { doubles, ..self }
    }

    /// The same limits, with or without cube-map array textures.
    pub fn with_cube_arrays(self, cube_arrays: bool) -> Limits {
        Limits { cube_arrays, ..self }
    }

    /// The limits of glsl-run on this device: the device's own where wgpu reports one, OpenGL
    /// 3.3's minimum elsewhere.
    pub fn of_gpu(gpu: &Gpu) -> Limits {
        let d = gpu.limits();
        let vectors = i64::from(d.max_inter_stage_shader_variables);
        let varyings = (vectors * 4, format!("the device's {vectors} inter-stage variables (wgpu's max_inter_stage_shader_variables) × 4"));
        let binding = i64::try_from(d.max_uniform_buffer_binding_size).unwrap_or(i64::MAX);
        let uniforms = (binding / 4, format!("the device's {binding}-byte uniform buffer binding (wgpu's max_uniform_buffer_binding_size) / 4"));
        let units = i64::from(d.max_sampled_textures_per_shader_stage.min(d.max_samplers_per_shader_stage)).min(i64::from(crate::TEXTURE_UNITS));
        let units_source = format!(
            "the device's sampled textures per stage (wgpu's max_sampled_textures_per_shader_stage), at most the {} units of glsl-run's runner",
            crate::TEXTURE_UNITS
        );
        let size = i64::from(d.max_texture_dimension_2d.min(crate::MAX_SIZE));
        let attachments = i64::from(d.max_color_attachments);
        let mut l = Limits { doubles: gpu.has_doubles(), cube_arrays: gpu.has_cube_arrays(), ..Limits::gl_3_3_minimums() }
            .with("GL_MAX_VARYING_COMPONENTS", varyings.0, &varyings.1)
            .with("GL_MAX_VARYING_FLOATS", varyings.0, &varyings.1)
            .with("GL_MAX_VERTEX_OUTPUT_COMPONENTS", varyings.0, &varyings.1)
            .with("GL_MAX_FRAGMENT_INPUT_COMPONENTS", varyings.0, &varyings.1)
            .with("GL_MAX_VERTEX_UNIFORM_COMPONENTS", uniforms.0, &uniforms.1)
            .with("GL_MAX_FRAGMENT_UNIFORM_COMPONENTS", uniforms.0, &uniforms.1)
            .with("GL_MAX_UNIFORM_BLOCK_SIZE", binding, "the device's uniform buffer binding size (wgpu's max_uniform_buffer_binding_size)")
            .with("GL_MAX_VERTEX_ATTRIBS", i64::from(d.max_vertex_attributes), "the device's vertex attributes (wgpu's max_vertex_attributes)")
            .with("GL_MAX_TEXTURE_IMAGE_UNITS", units, &units_source)
            .with("GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS", units, &units_source)
            .with("GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS", (units * 2).min(i64::from(crate::TEXTURE_UNITS)), &units_source)
            .with("GL_MAX_TEXTURE_SIZE", size, "the device's largest 2D texture (wgpu's max_texture_dimension_2d), at most 8192 in glsl-run's runner")
            .with("GL_MAX_DRAW_BUFFERS", attachments, "the device's colour attachments (wgpu's max_color_attachments)")
            .with("GL_MAX_COLOR_ATTACHMENTS", attachments, "the device's colour attachments (wgpu's max_color_attachments)");
        l.limits.sort_by_key(|x| x.name);
        l
    }

    /// These limits with `name` set to `value` (from `source`); a name not listed is added.
    pub fn with(mut self, name: &'static str, value: i64, source: &str) -> Limits {
        match self.limits.iter_mut().find(|l| l.name == name) {
            Some(l) => {
                l.value = value;
                l.source = source.to_string();
            }
            None => self.limits.push(Limit { name, value, source: source.to_string() }),
        }
        self
    }

    /// The limit of this GL name.
    pub fn get(&self, name: &str) -> Option<&Limit> {
        self.limits.iter().find(|l| l.name == name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn minimums_and_overrides() {
        let l = Limits::gl_3_3_minimums();
        assert_eq!(l.get("GL_MAX_VARYING_COMPONENTS").map(|x| x.value), Some(60));
        assert_eq!(l.get("GL_MAX_FRAGMENT_UNIFORM_COMPONENTS").map(|x| x.value), Some(1024));
        assert_eq!(l.get("GL_MAX_GEOMETRY_OUTPUT_VERTICES"), None);
        let l = l.with("GL_MAX_VARYING_COMPONENTS", 128, "a test");
        assert_eq!(l.get("GL_MAX_VARYING_COMPONENTS").map(|x| (x.value, x.source.as_str())), Some((128, "a test")));
    }
}
