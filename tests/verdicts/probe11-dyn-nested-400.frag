// a sampler-array index computed from another lookup. GLSL 4.00 §4.1.7
// mesa: accept
#version 400
uniform sampler2D s[2];
uniform isampler2D idx;
in vec2 q;
out vec4 c;
void main() { c = texture(s[texelFetch(idx, ivec2(0), 0).x], texture(s[0], q).xy); }
