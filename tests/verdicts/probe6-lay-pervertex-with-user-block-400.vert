// A redeclared gl_PerVertex beside a user output block. GLSL 4.00 §7.1, §4.3.7
// mesa: accept
#version 400
out gl_PerVertex { vec4 gl_Position; };
out V { vec4 a; } vout;
void main() { vout.a = vec4(1.0); gl_Position = vec4(0.0); }
