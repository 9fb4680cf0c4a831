// `std140` is not a keyword: a variable may be named so. GLSL 3.30 §3.6
// mesa: accept
#version 330
out vec4 color;
void main() { float std140 = 1.0; color = vec4(std140); }
