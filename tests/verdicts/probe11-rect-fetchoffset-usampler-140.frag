// texelFetchOffset on usampler2DRect. GLSL 1.40 §8.7
// mesa: accept
#version 140
uniform usampler2DRect s;
out vec4 c;
void main() { uvec4 t = texelFetchOffset(s, ivec2(3, 4), ivec2(1, -1)); c = vec4(t) / 255.0; }
