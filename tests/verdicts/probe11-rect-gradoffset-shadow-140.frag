// textureGradOffset on sampler2DRectShadow. GLSL 1.40 §8.7
// mesa: accept
#version 140
uniform sampler2DRectShadow s;
in vec3 q;
out vec4 c;
void main() { c = vec4(textureGradOffset(s, q, vec2(1.0), vec2(1.0), ivec2(1))); }
