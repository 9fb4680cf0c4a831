// a sampler2DRect passed to a function. GLSL 1.40 §6.1
// mesa: accept
#version 140
uniform sampler2DRect s;
out vec4 c;
vec4 look(sampler2DRect r, vec2 p) { return texture(r, p) + vec4(textureSize(r), 0.0, 0.0); }
void main() { c = look(s, vec2(3.0)); }
