// Output and input blocks without instance names. GLSL 4.00 §4.3.7
// mesa: accept
#version 400
in V { vec4 a; vec2 b; };
out vec4 color;
void main() { color = a + vec4(b, 0.0, 0.0); }
