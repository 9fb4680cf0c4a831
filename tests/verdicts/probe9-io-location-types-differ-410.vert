// Matched by location with different names and types (vec4 vs vec3; link error).
// mesa: reject: error: vertex shader output `a' declared as type `vec4', but fragment shader input declared as type `vec3'
#version 410
layout(location = 0) out vec4 a;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    a = vec4(1.0);
}
