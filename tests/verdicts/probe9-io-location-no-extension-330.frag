// layout(location) on a vertex output in 3.30 without an extension (error: 4.10 / ARB_separate_shader_objects).
// mesa: reject: 0:4(1): error: shader output explicit location requires GL_ARB_separate_shader_objects extension or GLSL 4.20
#version 330
in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
