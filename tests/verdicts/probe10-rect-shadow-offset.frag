// textureOffset on sampler2DRectShadow. GLSL 1.40 §8.7
// mesa: accept
#version 140
uniform sampler2DRectShadow s;
out vec4 c;
void main() { c = vec4(textureOffset(s, vec3(1.0, 1.0, 0.5), ivec2(1))); }
