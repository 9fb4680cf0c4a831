// A mat4 vertex input at 0 (takes 0..3) and a vec4 input at 2 overlap. GLSL 3.30 §4.3.8.1
// mesa: accept
#version 330

out vec4 color;
void main() { color = vec4(1.0); }
