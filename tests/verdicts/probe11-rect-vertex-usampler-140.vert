// usampler2DRect texelFetch and textureSize in a vertex shader. GLSL 1.40 §8.7
// mesa: accept
#version 140
uniform usampler2DRect s;
in vec4 a;
flat out uvec4 v;
void main() { v = texelFetch(s, textureSize(s) - ivec2(1)); gl_Position = a; }
