// Redeclaring gl_PerVertex with GL_ARB_separate_shader_objects in 3.30. GL_ARB_separate_shader_objects
// mesa: accept
#version 330

out vec4 color;
void main() { color = vec4(1.0); }
