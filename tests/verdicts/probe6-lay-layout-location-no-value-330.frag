// `layout(location)` without `= N` is an error. GLSL 3.30 §4.3.8
// mesa: reject: 0:4(8): error: unrecognized layout identifier `location'
#version 330
layout(location) out vec4 color;
void main() { color = vec4(1.0); }
