// A uniform block declared inside a function is an error: blocks are global. GLSL 1.40 §4.3.5
// mesa: reject: 0:0(0): error: Interface block `B' must be declared at global scope
#version 140
out vec4 color;
void main() { uniform B { vec4 a; }; color = a; }
