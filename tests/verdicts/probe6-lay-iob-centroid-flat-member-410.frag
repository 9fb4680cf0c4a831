// A `flat centroid` member of an interface block. GLSL 4.10 §4.3.7
// mesa: accept
#version 410
in V { flat centroid vec4 a; } vin;
out vec4 color;
void main() { color = vin.a; }
