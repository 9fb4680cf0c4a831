// A fragment output array at location 1 (takes 1 and 2). GLSL 4.10 §4.3.8.2
// mesa: accept
#version 410
layout(location = 1) out vec4 color[2];
void main() { color[0] = vec4(1.0); color[1] = vec4(0.5); }
