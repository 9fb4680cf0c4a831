// layout(location) in the VS only, matched by name in the FS (GLSL 4.10).
// mesa: accept
#version 410
layout(location = 2) out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
