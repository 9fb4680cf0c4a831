// A loose vertex output against a fragment input block with a member of that name: blocks match blocks. GLSL 1.50 §4.3.7
// mesa: reject: error: Input block `V' is not an output of the previous stage
#version 150
in V { vec4 a; };
out vec4 color;
void main() { color = a; }
