// a loop bounded by the length() of a sampler array. GLSL 4.00 §4.1.7
// mesa: accept
#version 400
uniform sampler2D s[3];
in vec2 q;
out vec4 c;
void main() { vec4 a = vec4(0.0); for (int i = 0; i < s.length(); ++i) a += texture(s[i], q); c = a; }
