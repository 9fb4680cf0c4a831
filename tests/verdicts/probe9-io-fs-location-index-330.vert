// layout(location = 0, index = 1) dual-source output (GLSL 3.30 / ARB_blend_func_extended).
// mesa: accept
#version 330
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
