// A `centroid` member of an interface block. GLSL 1.50 §4.3.7
// mesa: accept
#version 150
in V { centroid vec4 a; } vin;
out vec4 color;
void main() { color = vin.a; }
