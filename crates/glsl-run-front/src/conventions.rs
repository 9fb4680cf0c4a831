//! The names and numbers glsl-run gives what it adds to a program, in one place: the bindings of
//! the uniform blocks and samplers, the names of the generated blocks, textures and outputs, the
//! WGSL prelude. The runtime reads them back from the reflection, never from here.

/// Bindings (group 0) of the default uniform blocks: the vertex stage's, the fragment stage's.
pub(crate) const DEFAULT_BLOCK_BINDING: [u32; 2] = [0, 1];
/// The first binding of named uniform blocks, then textures and samplers.
pub(crate) const FIRST_BLOCK_BINDING: u32 = 2;
/// Inter-stage locations every WebGPU adapter has (`maxInterStageShaderVariables`): a program
/// whose varyings need more is packed into vec4s, as GL packs them (`link::pack_varyings`).
pub(crate) const INTER_STAGE_LOCATIONS: u32 = 16;
/// The name of packed varying slot `L`.
pub(crate) const PACKED_VARYING: &str = "glsl_run_packed";

/// The texture and sampler bindings a combined sampler `flat` is split into.
pub(crate) fn sampler_binding_names(flat: &str) -> (String, String) {
    (format!("{flat}_texture"), format!("{flat}_sampler"))
}

/// GL's built-in uniform with the framebuffer's sample count (GLSL 4.00): the renderer sets it
/// for each target, by this name, from the reflection.
pub(crate) const NUM_SAMPLES: &str = "gl_NumSamples";
/// The built-in uniform glsl-run adds for `layout(origin_upper_left) in vec4 gl_FragCoord;`
/// (GLSL 1.50 section 4.3.8.1): the framebuffer's height in pixels, which the renderer sets for
/// each target, by this name, from the reflection.
pub(crate) const FRAMEBUFFER_HEIGHT: &str = "glsl_run_framebuffer_height";
/// The location naga's text gives the fragment stage's sample mask, in (`gl_SampleMaskIn`) and
/// out (`gl_SampleMask`): naga's GLSL front end has no name for WGSL's `sample_mask`, so the
/// std140 pass makes these two interface variables that built-in (`ir::sample_mask_builtins`).
pub(crate) const SAMPLE_MASK_LOCATION: u32 = 31;
/// The names of those two interface variables.
pub(crate) const SAMPLE_MASK_IN: &str = "glsl_run_sample_mask_in";
pub(crate) const SAMPLE_MASK_OUT: &str = "glsl_run_sample_mask_out";

/// The fragment output `Options::check_nonfinite` adds.
pub(crate) const NONFINITE_OUTPUT: &str = "glsl_run_nonfinite";

/// The WGSL struct and global of each stage's default uniform block.
pub(crate) fn default_block_names(stage: crate::source::Stage) -> (&'static str, &'static str) {
    match stage {
        crate::source::Stage::Vertex => ("VertexUniforms", "vertex_uniforms"),
        crate::source::Stage::Fragment => ("FragmentUniforms", "fragment_uniforms"),
    }
}

/// The names naga's text gives element `k` of an array of uniform blocks, block and instance
/// (`uniform Block { ... } b[2];` is two blocks: WGSL has no arrays of uniform buffers).
pub(crate) fn block_element_names(block: &str, instance: &str, k: u32) -> (String, String) {
    (format!("glsl_run_{block}_{k}"), format!("glsl_run_{instance}_{k}"))
}

/// Where the samples of a 4-sample pixel lie: the standard pattern WebGPU mandates, as Mesa
/// reports it (measured against llvmpipe: sample 1 is at (0.875, 0.375)).
pub(crate) const SAMPLE_POSITIONS_4: [(f32, f32); 4] = [(0.375, 0.125), (0.875, 0.375), (0.125, 0.625), (0.625, 0.875)];

/// The GLSL (for naga) of where sample `sample` (an `int` expression, evaluated more than
/// once) lies in its pixel: the 4-sample pattern when `gl_NumSamples` is 4, else the centre.
pub(crate) fn sample_position_text(sample: &str) -> String {
    let mut chain = String::new();
    for (k, (x, y)) in SAMPLE_POSITIONS_4.iter().enumerate().take(3) {
        chain.push_str(&format!("{sample} == {k} ? vec2 ( {x} , {y} ) : "));
    }
    let (x, y) = SAMPLE_POSITIONS_4[3];
    chain.push_str(&format!("vec2 ( {x} , {y} )"));
    format!("{NUM_SAMPLES} == 4 ? ( {chain} ) : vec2 ( 0.5 , 0.5 )")
}

/// First line of every fragment stage's WGSL (see where it is added).
pub const FRAGMENT_PRELUDE: &str = "diagnostic(off, derivative_uniformity);\n\n";

/// Appends `v` in decimal without core::fmt (this runs once per array element of a reflected
/// uniform, and once per padding member of a std140 type).
pub(crate) fn push_decimal(s: &mut String, v: u32) {
    let mut digits = [0u8; 10];
    let mut i = digits.len();
    let mut v = v;
    loop {
        i -= 1;
        digits[i] = b'0' + (v % 10) as u8;
        v /= 10;
        if v == 0 {
            break;
        }
    }
    s.extend(digits[i..].iter().map(|&d| char::from(d)));
}
