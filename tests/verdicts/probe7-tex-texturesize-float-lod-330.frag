// textureSize with a float lod: the lod is int. GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(12): error: no matching function for call to `textureSize(sampler2D, float)'; candidates are:
#version 330
out vec4 c;
uniform sampler2D s;
void main() {
    ivec2 z = textureSize(s, 0.0);
    c = vec4(vec2(z), 0.0, 1.0);
}
