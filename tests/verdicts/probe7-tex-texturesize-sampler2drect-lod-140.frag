// textureSize(sampler2DRect, int): rectangle textures take no lod. GLSL 1.40 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(12): error: no matching function for call to `textureSize(sampler2DRect, int)'; candidates are:
#version 140
out vec4 c;
uniform sampler2DRect s;
void main() {
    ivec2 z = textureSize(s, 0);
    c = vec4(vec2(z), 0.0, 1.0);
}
