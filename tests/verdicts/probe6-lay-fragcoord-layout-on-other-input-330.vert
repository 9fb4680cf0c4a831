// `layout(origin_upper_left)` on a user input is an error: it qualifies gl_FragCoord only. GLSL 3.30 §4.3.8.1
// mesa: reject: 0:4(1): error: layout qualifier `origin_upper_left' can only be applied to fragment shader input `gl_FragCoord'
#version 330
out vec4 v;
void main() { v = vec4(1.0); gl_Position = vec4(0.0); }
