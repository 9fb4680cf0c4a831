// An input block with no output block of its block name (members equal) is a link error. GLSL 1.50 §4.3.7
// mesa: reject: error: Input block `W' is not an output of the previous stage
#version 150
in W { vec4 a; } vin;
out vec4 color;
void main() { color = vin.a; }
