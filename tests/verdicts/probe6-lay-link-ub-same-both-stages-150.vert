// The same uniform block in both stages. GLSL 1.50 §4.3.7
// mesa: accept
#version 150
uniform B { vec4 a; mat4 m; };
void main() { gl_Position = m * a; }
