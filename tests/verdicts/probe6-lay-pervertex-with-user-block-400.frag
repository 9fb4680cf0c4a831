// A redeclared gl_PerVertex beside a user output block. GLSL 4.00 §7.1, §4.3.7
// mesa: accept
#version 400
in V { vec4 a; } vin;
out vec4 color;
void main() { color = vin.a; }
