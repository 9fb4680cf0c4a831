// A mat4 vertex output at 0 (takes 0..3) and a vec4 at 2 overlap. GLSL 4.10 §4.3.8.2
// mesa: reject: error: vertex shader has multiple outputs explicitly assigned to location 2 and component 0
#version 410
layout(location = 0) in mat4 m;
out vec4 color;
void main() { color = m[0]; }
