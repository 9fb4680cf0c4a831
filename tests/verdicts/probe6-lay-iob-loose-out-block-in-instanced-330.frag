// A loose vertex output against an instanced fragment input block. GLSL 3.30 §4.3.7
// mesa: reject: error: Input block `V' is not an output of the previous stage
#version 330
in V { vec4 a; } vin;
out vec4 color;
void main() { color = vin.a; }
