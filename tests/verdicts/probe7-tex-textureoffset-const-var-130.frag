// textureOffset with an offset from a const variable (a constant expression). GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform sampler2D s;
const ivec2 o = ivec2(1, -1);
void main() {
    gl_FragColor = textureOffset(s, vec2(0.5), o);
}
