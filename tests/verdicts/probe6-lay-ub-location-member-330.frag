// `layout(location = N)` on a uniform block member is an error. GLSL 3.30 §4.3.8.3
// mesa: accept
#version 330
uniform B { layout(location = 0) vec4 v; };
out vec4 color;
void main() { color = v; }
