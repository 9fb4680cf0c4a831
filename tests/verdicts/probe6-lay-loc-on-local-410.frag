// `layout(location = N)` on a local variable is an error. GLSL 4.10 §4.3.8
// mesa: reject: 0:5(15): error: global variable cannot be given an explicit location in fragment shader
#version 410
out vec4 color;
void main() { layout(location = 0) vec4 v = vec4(1.0); color = v; }
