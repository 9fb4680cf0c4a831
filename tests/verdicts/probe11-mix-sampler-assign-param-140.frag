// assigning to a sampler parameter. GLSL 1.40 §4.1.7
// mesa: reject: 0:7(27): error: non-lvalue in assignment
#version 140
uniform sampler2DRect r;
uniform sampler2DRect w;
out vec4 c;
vec4 f(sampler2DRect t) { t = w; return texture(t, vec2(1.0)); }
void main() { c = f(r); }
