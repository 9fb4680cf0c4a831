// a sampler2DRectShadow array element passed to a function in 1.40. GLSL 1.40 §6.1
// mesa: accept
#version 140
uniform sampler2DRectShadow s[2];
in vec3 q;
out vec4 c;
float d(sampler2DRectShadow t) { return texture(t, q); }
void main() { c = vec4(d(s[0]), d(s[1]), 0.0, 1.0); }
