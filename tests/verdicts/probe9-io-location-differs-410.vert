// Same name, different locations in the two stages (GLSL 4.10).
// mesa: accept
#version 410
layout(location = 0) out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
