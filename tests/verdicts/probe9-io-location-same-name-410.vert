// Same name and location in both stages (GLSL 4.10 §4.4.1).
// mesa: accept
#version 410
layout(location = 1) out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
