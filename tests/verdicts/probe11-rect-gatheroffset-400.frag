// textureGatherOffset on sampler2DRect. GLSL 4.00 §8.9.3
// mesa: accept
#version 400
uniform sampler2DRect s;
out vec4 c;
void main() { c = textureGatherOffset(s, vec2(4.0), ivec2(1, -1), 2); }
