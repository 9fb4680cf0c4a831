// `layout(early_fragment_tests) in;` arrives in 4.20 (GL_ARB_shader_image_load_store): an error in 4.10. GLSL 4.10 §4.3.8
// mesa: accept
#version 410
layout(early_fragment_tests) in;
out vec4 color;
void main() { color = vec4(1.0); }
