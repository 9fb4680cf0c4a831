// textureSize of sampler2DRect is not an ivec3. GLSL 1.40 §8.7
// mesa: reject: 0:6(15): error: initializer of type ivec2 cannot be assigned to variable of type ivec3
#version 140
uniform sampler2DRect s;
out vec4 c;
void main() { ivec3 z = textureSize(s); c = vec4(z, 1.0); }
