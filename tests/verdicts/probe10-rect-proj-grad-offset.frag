// textureProjGradOffset on sampler2DRect with a vec4. GLSL 1.40 §8.7
// mesa: accept
#version 140
uniform sampler2DRect s;
out vec4 c;
void main() { c = textureProjGradOffset(s, vec4(4.0, 4.0, 0.0, 2.0), vec2(1.0, 0.0), vec2(0.0, 1.0), ivec2(1)); }
