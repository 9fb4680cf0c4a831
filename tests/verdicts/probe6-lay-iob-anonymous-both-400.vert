// Output and input blocks without instance names. GLSL 4.00 §4.3.7
// mesa: accept
#version 400
out V { vec4 a; vec2 b; };
void main() { a = vec4(1.0); b = vec2(0.5); gl_Position = vec4(0.0); }
