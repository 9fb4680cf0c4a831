// textureProjOffset on sampler2DRect with a vec3. GLSL 1.40 §8.7
// mesa: accept
#version 140
uniform sampler2DRect s;
in vec3 q;
out vec4 c;
void main() { c = textureProjOffset(s, q, ivec2(2, 0)); }
