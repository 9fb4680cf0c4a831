// An output block member may repeat the `out` qualifier. GLSL 3.30 §4.3.7
// mesa: accept
#version 330
in V { in vec4 a; } vin;
out vec4 color;
void main() { color = vin.a; }
