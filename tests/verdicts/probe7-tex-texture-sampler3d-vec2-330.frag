// texture(sampler3D, vec2): the coordinate is vec3. GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(6): error: no matching function for call to `texture(sampler3D, vec2)'; candidates are:
#version 330
out vec4 c;
uniform sampler3D s;
void main() {
    c = texture(s, vec2(0.5));
}
