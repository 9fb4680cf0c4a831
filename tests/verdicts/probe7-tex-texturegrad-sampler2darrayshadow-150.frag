// textureGrad(sampler2DArrayShadow, vec4, vec2, vec2) returns float. GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 150
out vec4 c;
uniform sampler2DArrayShadow s;
void main() {
    c = vec4(textureGrad(s, vec4(0.5, 0.5, 0.0, 0.5), vec2(0.01), vec2(0.01)));
}
