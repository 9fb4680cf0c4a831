// GL_ARB_gpu_shader5 integer functions in a vertex shader. ARB_gpu_shader5
// mesa: accept
#version 330
flat in int v;
out vec4 c;
void main() { c = vec4(float(v)); }
