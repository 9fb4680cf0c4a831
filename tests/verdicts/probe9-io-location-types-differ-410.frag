// Matched by location with different names and types (vec4 vs vec3; link error).
// mesa: reject: error: vertex shader output `a' declared as type `vec4', but fragment shader input declared as type `vec3'
#version 410
layout(location = 0) in vec3 b;
out vec4 fragColor;
void main() {
    fragColor = vec4(b, 1.0);
}
