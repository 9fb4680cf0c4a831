// Varyings matched by location with different types (vec4 out, vec3 in). GLSL 4.10 §4.3.8.1
// mesa: reject: error: vertex shader output `a' declared as type `vec4', but fragment shader input declared as type `vec3'
#version 410
layout(location = 0) in vec3 b;
out vec4 color;
void main() { color = vec4(b, 1.0); }
