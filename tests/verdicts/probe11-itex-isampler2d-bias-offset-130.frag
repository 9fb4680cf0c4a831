// textureOffset on isampler2D with a bias. GLSL 1.30 §8.7
// mesa: accept
#version 130
uniform isampler2D s;
in vec2 q;
out vec4 c;
void main() { c = vec4(textureOffset(s, q, ivec2(1), 2.0)); }
