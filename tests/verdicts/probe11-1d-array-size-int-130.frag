// textureSize of sampler1DArray is not an int. GLSL 1.30 §8.7
// mesa: reject: 0:6(15): error: initializer of type ivec2 cannot be assigned to variable of type int
#version 130
uniform sampler1DArray s;
out vec4 c;
void main() { int a = textureSize(s, 0); c = vec4(float(a)); }
