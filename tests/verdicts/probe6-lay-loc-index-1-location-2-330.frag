// `layout(location = 2, index = 1)`: dual-source outputs beyond GL_MAX_DUAL_SOURCE_DRAW_BUFFERS (1). GLSL 3.30 §4.3.8.2
// mesa: reject: error: output location 2 >= GL_MAX_DUAL_SOURCE_DRAW_BUFFERS with index 1 for second
#version 330
layout(location = 0) out vec4 color;
layout(location = 2, index = 1) out vec4 second;
void main() { color = vec4(1.0); second = vec4(0.5); }
