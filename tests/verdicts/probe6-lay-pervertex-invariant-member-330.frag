// An `invariant` gl_Position inside a redeclared gl_PerVertex. GLSL 3.30 §7.1, §4.6.1
// mesa: accept
#version 330

out vec4 color;
void main() { color = vec4(1.0); }
