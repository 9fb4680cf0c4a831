// textureGradOffset on sampler2DRect. GLSL 1.40 §8.7
// mesa: accept
#version 140
uniform sampler2DRect s;
out vec4 c;
void main() { c = textureGradOffset(s, vec2(4.0), vec2(1.0, 0.0), vec2(0.0, 1.0), ivec2(-1, 1)); }
