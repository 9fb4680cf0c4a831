// an array of sampler2DRect indexed by a constant. GLSL 1.40 §4.1.7
// mesa: accept
#version 140
uniform sampler2DRect s[2];
out vec4 c;
void main() { c = texture(s[1], vec2(2.0)) + texelFetch(s[0], ivec2(1)); }
