// textureGrad(sampler2DRect, vec2, vec2, vec2). GLSL 1.40 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 140
out vec4 c;
uniform sampler2DRect s;
void main() {
    c = textureGrad(s, vec2(1.0), vec2(0.01), vec2(0.01));
}
