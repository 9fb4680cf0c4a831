// layout(location) on a vertex output in 3.30 without an extension (error: 4.10 / ARB_separate_shader_objects).
// mesa: reject: 0:4(1): error: shader output explicit location requires GL_ARB_separate_shader_objects extension or GLSL 4.20
#version 330
layout(location = 0) out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
