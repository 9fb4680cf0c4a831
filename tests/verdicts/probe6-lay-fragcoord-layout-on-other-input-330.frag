// `layout(origin_upper_left)` on a user input is an error: it qualifies gl_FragCoord only. GLSL 3.30 §4.3.8.1
// mesa: reject: 0:4(1): error: layout qualifier `origin_upper_left' can only be applied to fragment shader input `gl_FragCoord'
#version 330
layout(origin_upper_left) in vec4 v;
out vec4 color;
void main() { color = v; }
