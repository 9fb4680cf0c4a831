// textureGrad(usampler2D, vec2, vec2, vec2) returns uvec4. GLSL 4.00 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 400
out vec4 c;
uniform usampler2D s;
void main() {
    uvec4 r = textureGrad(s, vec2(0.5), vec2(0.01), vec2(0.01));
    c = vec4(r);
}
