// Varyings matched by location with different types (vec4 out, vec3 in). GLSL 4.10 §4.3.8.1
// mesa: reject: error: vertex shader output `a' declared as type `vec4', but fragment shader input declared as type `vec3'
#version 410
layout(location = 0) out vec4 a;
void main() { a = vec4(1.0); gl_Position = vec4(0.0); }
