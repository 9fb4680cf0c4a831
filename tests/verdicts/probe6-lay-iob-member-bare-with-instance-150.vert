// With an instance name, an input block member is not in the global scope. GLSL 1.50 §4.3.7
// mesa: reject: 0:6(23): error: `a' undeclared
#version 150
out V { vec4 a; } vout;
void main() { vout.a = vec4(1.0); gl_Position = vec4(0.0); }
