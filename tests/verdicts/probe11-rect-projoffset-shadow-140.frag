// textureProjOffset on sampler2DRectShadow with a vec4. GLSL 1.40 §8.7
// mesa: accept
#version 140
uniform sampler2DRectShadow s;
in vec4 q;
out vec4 c;
void main() { c = vec4(textureProjOffset(s, q, ivec2(-1, 3))); }
