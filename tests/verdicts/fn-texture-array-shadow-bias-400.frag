// texture(sampler2DArrayShadow, vec4) takes no bias (the bias forms list no sampler2DArrayShadow). GLSL 4.00 §8.9.2 "Texel Lookup Functions"
// mesa: reject: 0:7(16): error: no matching function for call to `texture(sampler2DArrayShadow, vec4, float)'; candidates are:
#version 400
uniform sampler2DArrayShadow s;
out vec4 colour;
void main() {
    colour = vec4(texture(s, vec4(0.5), 1.0));
}
