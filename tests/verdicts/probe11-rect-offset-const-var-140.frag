// a const variable is a constant offset of textureOffset on sampler2DRect. GLSL 1.40 §4.3.3
// mesa: accept
#version 140
uniform sampler2DRect s;
const ivec2 o = ivec2(1, 2) - ivec2(2);
out vec4 c;
void main() { c = textureOffset(s, vec2(4.0), o); }
