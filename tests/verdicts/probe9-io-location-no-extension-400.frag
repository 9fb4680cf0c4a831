// layout(location) on varyings in 4.00 without an extension (error: 4.10).
// mesa: reject: 0:4(1): error: shader output explicit location requires GL_ARB_separate_shader_objects extension or GLSL 4.20
#version 400
layout(location = 0) in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
