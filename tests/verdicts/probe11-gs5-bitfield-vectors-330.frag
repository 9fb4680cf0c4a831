// bitfieldInsert, bitfieldExtract and bitfieldReverse on vectors. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform ivec3 a;
uniform uvec2 b;
out vec4 c;
void main() { ivec3 x = bitfieldInsert(a, ivec3(7), 2, 3); uvec2 y = bitfieldReverse(bitfieldExtract(b, 1, 4)); c = vec4(x, float(y.x + y.y)); }
