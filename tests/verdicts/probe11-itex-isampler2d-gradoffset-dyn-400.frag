// textureGradOffset on an isampler2D array element chosen at run time. GLSL 4.00 §4.1.7
// mesa: accept
#version 400
uniform isampler2D s[2];
uniform int k;
in vec2 q;
out vec4 c;
void main() { c = vec4(textureGradOffset(s[k], q, vec2(0.1), vec2(0.1), ivec2(1)) + texture(s[k], q, 1.0)); }
