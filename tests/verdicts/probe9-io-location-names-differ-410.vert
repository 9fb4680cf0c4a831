// Varyings matched by layout(location) with different names (GLSL 4.10 §4.4.1/§4.3.4: matching by location).
// mesa: accept
#version 410
layout(location = 0) out vec4 a;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    a = vec4(1.0);
}
