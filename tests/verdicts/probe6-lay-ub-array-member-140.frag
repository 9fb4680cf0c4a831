// A uniform block holding an array. GLSL 1.40 §4.3.5
// mesa: accept
#version 140
uniform B { vec4 a[3]; float f[2]; };
out vec4 color;
void main() { color = a[2] * f[1]; }
