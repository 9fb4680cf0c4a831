// `layout(location = 0) uniform;` is not a default declaration GLSL allows. GLSL 3.30 §4.3.8
// mesa: accept
#version 330
layout(location = 0) uniform;
uniform vec4 u;
out vec4 color;
void main() { color = u; }
