// textureGather on a shadow sampler takes no component argument (refZ replaces it). GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: reject: 0:7(6): error: no matching function for call to `textureGather(sampler2DShadow, vec2, float, int)'; candidates are:
#version 400
out vec4 c;
uniform sampler2DShadow s;
void main() {
    c = textureGather(s, vec2(0.5), 0.5, 1);
}
