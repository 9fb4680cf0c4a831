// texelFetch in a vertex shader. GLSL 1.40 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 140
uniform sampler2D s;
void main() {
    gl_Position = texelFetch(s, ivec2(0), 0);
}
