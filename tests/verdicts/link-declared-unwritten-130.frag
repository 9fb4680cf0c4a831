// Vertex output declared and never written, read by the fragment shader (the value is undefined): Mesa's linker decides by the version. GLSL 130 §4.3
// mesa: accept
#version 130
in vec4 v;
out vec4 c;
void main() { c = v; }
