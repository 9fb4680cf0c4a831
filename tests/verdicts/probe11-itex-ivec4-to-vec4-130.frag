// the ivec4 of texture on isampler2D converts implicitly to vec4. GLSL 1.30 §4.1.10
// mesa: accept
#version 130
uniform isampler2D s;
in vec2 q;
out vec4 c;
void main() { vec4 t = texture(s, q); c = t * 0.5; }
