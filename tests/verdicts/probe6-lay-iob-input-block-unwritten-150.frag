// An input block read by the fragment shader with no output block in the vertex shader is a link error. GLSL 1.50 §4.3.7
// mesa: reject: error: Input block `V' is not an output of the previous stage
#version 150
in V { vec4 a; } vin;
out vec4 color;
void main() { color = vin.a; }
