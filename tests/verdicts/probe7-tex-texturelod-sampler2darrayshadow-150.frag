// There is no textureLod for sampler2DArrayShadow. GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(11): error: no matching function for call to `textureLod(sampler2DArrayShadow, vec4, float)'; candidates are:
#version 150
out vec4 c;
uniform sampler2DArrayShadow s;
void main() {
    c = vec4(textureLod(s, vec4(0.5, 0.5, 0.0, 0.5), 0.0));
}
