// functions taking sampler2DRect and isampler1DArray called in a vertex shader. GLSL 1.40 §6.1
// mesa: accept
#version 140
uniform sampler2DRect r;
uniform isampler1DArray a;
in vec4 p;
out vec4 v;
vec4 rect(sampler2DRect t, vec2 x) { return textureProj(t, vec3(x, 1.0)) + texelFetchOffset(t, ivec2(x), ivec2(1)); }
vec4 arr(isampler1DArray t, vec2 x) { return vec4(texture(t, x) + texelFetch(t, ivec2(x), 0)); }
void main() { v = rect(r, p.xy) + arr(a, p.zw); gl_Position = p; }
