// `layout(binding = N)` on a sampler in 3.30 is an error. GLSL 3.30 §4.3.8
// mesa: reject: 0:4(8): error: unrecognized layout identifier `binding'
#version 330
layout(binding = 0) uniform sampler2D t;
out vec4 color;
void main() { color = texture(t, vec2(0.5)); }
