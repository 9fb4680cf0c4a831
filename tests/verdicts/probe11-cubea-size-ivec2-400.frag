// textureSize of samplerCubeArray is an ivec3. GLSL 4.00 §8.9
// mesa: reject: 0:6(15): error: initializer of type ivec3 cannot be assigned to variable of type ivec2
#version 400
uniform samplerCubeArray s;
out vec4 c;
void main() { ivec2 z = textureSize(s, 0); c = vec4(z, 0.0, 1.0); }
