// A mat4 vertex output at 0 (takes 0..3) and a vec4 at 2 overlap. GLSL 4.10 §4.3.8.2
// mesa: reject: error: vertex shader has multiple outputs explicitly assigned to location 2 and component 0
#version 410
layout(location = 0) out mat4 m;
layout(location = 2) out vec4 w;
void main() { m = mat4(1.0); w = vec4(1.0); gl_Position = vec4(0.0); }
