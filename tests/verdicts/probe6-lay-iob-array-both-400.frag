// Arrays of interface blocks of the same size in both stages. GLSL 4.00 §4.3.7
// mesa: accept
#version 400
in V { vec4 a; } vin[2];
out vec4 color;
void main() { color = vin[0].a + vin[1].a; }
