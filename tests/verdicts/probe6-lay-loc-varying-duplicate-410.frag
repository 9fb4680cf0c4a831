// Two vertex outputs at the same location is an error. GLSL 4.10 §4.3.8.2
// mesa: reject: error: vertex shader has multiple outputs explicitly assigned to location 0 and component 0
#version 410
layout(location = 0) in vec4 a;
out vec4 color;
void main() { color = a; }
