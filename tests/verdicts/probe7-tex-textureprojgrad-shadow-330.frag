// textureProjGrad(sampler2DShadow, vec4, vec2, vec2) returns float. GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 330
out vec4 c;
uniform sampler2DShadow s;
void main() {
    c = vec4(textureProjGrad(s, vec4(0.5, 0.5, 0.5, 1.0), vec2(0.01), vec2(0.01)));
}
