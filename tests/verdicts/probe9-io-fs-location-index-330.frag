// layout(location = 0, index = 1) dual-source output (GLSL 3.30 / ARB_blend_func_extended).
// mesa: accept
#version 330
layout(location = 0, index = 0) out vec4 a;
layout(location = 0, index = 1) out vec4 b;
void main() {
    a = vec4(1.0);
    b = vec4(0.5);
}
