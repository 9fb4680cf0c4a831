// Two fragment outputs with layout(location 0, 1) (GLSL 3.30 §4.4.2).
// mesa: accept
#version 330
layout(location = 0) out vec4 a;
layout(location = 1) out vec4 b;
void main() {
    a = vec4(1.0);
    b = vec4(0.5);
}
