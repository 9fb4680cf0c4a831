// A loose vertex output against a fragment input block with a member of that name: blocks match blocks. GLSL 1.50 §4.3.7
// mesa: reject: error: Input block `V' is not an output of the previous stage
#version 150
out vec4 a;
void main() { a = vec4(1.0); gl_Position = vec4(0.0); }
