// Two varyings matched by location with swapped names (GLSL 4.10 §4.4.1).
// mesa: accept
#version 410
layout(location = 0) out vec4 a;
layout(location = 1) out vec4 b;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    a = vec4(1.0); b = vec4(0.5);
}
