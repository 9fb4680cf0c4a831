// Vertex output declared and never written, read by the fragment shader (the value is undefined): Mesa's linker decides by the version. GLSL 130 §4.3
// mesa: accept
#version 130
out vec4 v;
void main() { gl_Position = vec4(0.0, 0.0, 0.0, 1.0); }
