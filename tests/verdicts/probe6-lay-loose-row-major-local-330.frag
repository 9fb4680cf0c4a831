// A layout qualifier on a local variable is an error. GLSL 3.30 §4.3.8
// mesa: reject: 0:5(15): error: uniform block layout qualifiers row_major and column_major may not be applied to variables outside of uniform blocks
#version 330
out vec4 color;
void main() { layout(row_major) mat4 m = mat4(1.0); color = m[0]; }
