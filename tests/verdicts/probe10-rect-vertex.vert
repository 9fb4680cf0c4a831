// a rectangle lookup in a vertex shader (level 0). GLSL 1.40 §8.7
// mesa: accept
#version 140
uniform sampler2DRect s;
in vec4 p;
out vec4 v;
void main() { v = texture(s, p.xy) + texelFetch(s, ivec2(2)); gl_Position = p; }
