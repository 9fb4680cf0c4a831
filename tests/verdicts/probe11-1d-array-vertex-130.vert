// sampler1DArray and sampler1DArrayShadow lookups in a vertex shader. GLSL 1.30 §8.7
// mesa: accept
#version 130
uniform sampler1DArray s;
uniform sampler1DArrayShadow t;
in vec4 a;
out vec4 v;
void main() { v = texture(s, a.xy) + textureLodOffset(s, a.xy, 0.0, 1) + vec4(texture(t, a.xyz)) + texelFetch(s, ivec2(0, 1), 0); gl_Position = a; }
