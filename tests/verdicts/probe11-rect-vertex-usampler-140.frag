// usampler2DRect texelFetch and textureSize in a vertex shader. GLSL 1.40 §8.7
// mesa: accept
#version 140
flat in uvec4 v;
out vec4 c;
void main() { c = vec4(v) / 255.0; }
