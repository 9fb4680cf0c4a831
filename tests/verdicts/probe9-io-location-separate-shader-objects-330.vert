// layout(location) on varyings with GL_ARB_separate_shader_objects in 3.30, names differ.
// mesa: accept
#version 330
#extension GL_ARB_separate_shader_objects : require
layout(location = 0) out vec4 a;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    a = vec4(1.0);
}
