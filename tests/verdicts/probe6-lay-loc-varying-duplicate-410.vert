// Two vertex outputs at the same location is an error. GLSL 4.10 §4.3.8.2
// mesa: reject: error: vertex shader has multiple outputs explicitly assigned to location 0 and component 0
#version 410
layout(location = 0) out vec4 a;
layout(location = 0) out vec4 b;
void main() { a = vec4(1.0); b = vec4(2.0); gl_Position = vec4(0.0); }
