// Varyings matched by location with different names in the two stages. GLSL 4.10 §4.3.8.1
// mesa: accept
#version 410
layout(location = 0) out vec4 a;
void main() { a = vec4(1.0); gl_Position = vec4(0.0); }
