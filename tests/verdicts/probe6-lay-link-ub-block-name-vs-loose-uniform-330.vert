// A block name in one stage equal to a loose uniform's name in the other. GLSL 3.30 §4.3.7
// mesa: accept
#version 330
uniform B { vec4 x; };
void main() { gl_Position = x; }
