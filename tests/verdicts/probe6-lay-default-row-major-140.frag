// `layout(row_major) uniform;` sets the default matrix layout for later blocks. GLSL 1.40 §4.3.5.1
// mesa: accept
#version 140
layout(row_major) uniform;
uniform B { mat4 m; };
out vec4 color;
void main() { color = m * vec4(1.0); }
