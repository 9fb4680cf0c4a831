// texture(sampler2D, vec3): no overload takes a vec3 for a sampler2D. GLSL 4.10 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(6): error: no matching function for call to `texture(sampler2D, vec3)'; candidates are:
#version 410
out vec4 c;
uniform sampler2D s;
void main() {
    c = texture(s, vec3(0.5));
}
