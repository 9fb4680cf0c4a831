// layout(location) on varyings with GL_ARB_separate_shader_objects in 3.30, names differ.
// mesa: accept
#version 330
#extension GL_ARB_separate_shader_objects : require
layout(location = 0) in vec4 b;
out vec4 fragColor;
void main() {
    fragColor = b;
}
