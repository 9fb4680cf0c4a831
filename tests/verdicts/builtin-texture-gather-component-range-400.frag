// A textureGather component outside 0 to 3 compiles (Mesa keeps its two low bits; glsl-run warns)
// mesa: accept
#version 400
uniform sampler2D s;
in vec2 p;
out vec4 colour;
void main() {
    colour = textureGather(s, p, 4);
}
