// an int variable for an out uint parameter (no uint to int conversion). ARB_gpu_shader5, GLSL 4.00 §6.1.1
// mesa: reject: 0:7(22): error: no matching function for call to `set(int)'; candidates are:
#version 330
#extension GL_ARB_gpu_shader5 : require
out vec4 c;
void set(out uint x) { x = 3u; }
void main() { int k; set(k); c = vec4(float(k)); }
