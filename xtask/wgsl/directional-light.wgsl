// The lecture's directional-light program written by hand in WGSL: the baseline glsl-run's
// generated WGSL is timed against. Same bindings, vertex locations and std140 layout as the
// translation (so both run through the same wgpu setup), and the same GL conventions in the
// vertex stage (y flipped, clip z from [-w, w] to [0, w]).

struct VertexUniforms {
    mvp: mat4x4<f32>,
    normal_matrix: mat3x3<f32>,
}

struct FragmentUniforms {
    ambient: vec3<f32>,
    light_color: vec3<f32>,
    light_direction: vec3<f32>,
    half_vector: vec3<f32>,
    shininess: f32,
    strength: f32,
}

@group(0) @binding(0) var<uniform> vu: VertexUniforms;
@group(0) @binding(1) var<uniform> fu: FragmentUniforms;

struct Varyings {
    @builtin(position) position: vec4<f32>,
    @location(0) color: vec4<f32>,
    @location(1) normal: vec3<f32>,
}

@vertex
fn vs_main(@location(0) color: vec4<f32>, @location(1) normal: vec3<f32>, @location(2) position: vec4<f32>) -> Varyings {
    var out: Varyings;
    out.color = color;
    out.normal = normalize(vu.normal_matrix * normal);
    let p = vu.mvp * position;
    out.position = vec4<f32>(p.x, -p.y, (p.z + p.w) * 0.5, p.w);
    return out;
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    let diffuse = max(0.0, dot(in.normal, fu.light_direction));
    var specular = max(0.0, dot(in.normal, fu.half_vector));
    if diffuse == 0.0 {
        specular = 0.0;
    } else {
        specular = pow(specular, fu.shininess);
    }
    let scattered = fu.ambient + fu.light_color * diffuse;
    let reflected = fu.light_color * specular * fu.strength;
    let rgb = min(in.color.rgb * scattered + reflected, vec3<f32>(1.0));
    return vec4<f32>(rgb, in.color.a);
}
