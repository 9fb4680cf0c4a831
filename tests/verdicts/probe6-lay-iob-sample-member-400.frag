// A `sample` member of an interface block in 4.00. GLSL 4.00 §4.3.7
// mesa: accept
#version 400
in V { sample vec4 a; } vin;
out vec4 color;
void main() { color = vin.a; }
