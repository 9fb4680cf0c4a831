// textureOffset with a vec2 offset: offsets are integer and float does not convert to int. GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(6): error: no matching function for call to `textureOffset(sampler2D, vec2, vec2)'; candidates are:
#version 330
out vec4 c;
uniform sampler2D s;
void main() {
    c = textureOffset(s, vec2(0.5), vec2(1.0));
}
