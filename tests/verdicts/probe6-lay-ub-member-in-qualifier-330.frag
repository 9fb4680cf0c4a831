// An `in` qualifier on a uniform block member is an error. GLSL 3.30 §4.3.7
// mesa: reject: 0:4(1): error: uniform/in/out qualifier on interface block member does not match the interface block
#version 330
uniform B { in vec4 a; };
out vec4 color;
void main() { color = a; }
