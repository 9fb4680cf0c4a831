// textureOffset(sampler2D, vec2, ivec3): the offset of a 2D lookup is ivec2. GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(6): error: no matching function for call to `textureOffset(sampler2D, vec2, ivec3)'; candidates are:
#version 330
out vec4 c;
uniform sampler2D s;
void main() {
    c = textureOffset(s, vec2(0.5), ivec3(1));
}
