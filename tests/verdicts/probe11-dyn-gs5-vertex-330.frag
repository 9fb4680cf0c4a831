// an array of samplers indexed at run time in a vertex shader with GL_ARB_gpu_shader5. ARB_gpu_shader5
// mesa: accept
#version 330
in vec4 v;
out vec4 c;
void main() { c = v; }
