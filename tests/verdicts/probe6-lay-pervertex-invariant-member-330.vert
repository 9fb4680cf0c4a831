// An `invariant` gl_Position inside a redeclared gl_PerVertex. GLSL 3.30 §7.1, §4.6.1
// mesa: accept
#version 330
out gl_PerVertex { invariant vec4 gl_Position; };
void main() { gl_Position = vec4(0.0); }
