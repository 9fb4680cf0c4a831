// textureGrad(sampler2D, vec2, vec3, vec3): the derivatives of a 2D lookup are vec2. GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(6): error: no matching function for call to `textureGrad(sampler2D, vec2, vec3, vec3)'; candidates are:
#version 330
out vec4 c;
uniform sampler2D s;
void main() {
    c = textureGrad(s, vec2(0.5), vec3(0.01), vec3(0.01));
}
