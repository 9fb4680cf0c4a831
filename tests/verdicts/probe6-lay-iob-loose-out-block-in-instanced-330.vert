// A loose vertex output against an instanced fragment input block. GLSL 3.30 §4.3.7
// mesa: reject: error: Input block `V' is not an output of the previous stage
#version 330
out vec4 a;
void main() { a = vec4(1.0); gl_Position = vec4(0.0); }
