// ARB_gpu_shader_fp64 gives GLSL 1.50 the doubles of 4.00 (types, the lf suffix). ARB_gpu_shader_fp64 "Overview"
// mesa: accept
#version 150
#extension GL_ARB_gpu_shader_fp64 : require
uniform double d;
out vec4 colour;
void main() {
    dvec2 v = dvec2(d, 0.5lf);
    colour = vec4(float(v.x + v.y));
}
