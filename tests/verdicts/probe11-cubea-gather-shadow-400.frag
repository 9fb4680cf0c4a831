// textureGather on samplerCubeArrayShadow with a reference. GLSL 4.00 §8.9.3
// mesa: accept
#version 400
uniform samplerCubeArrayShadow s;
in vec4 q;
out vec4 c;
void main() { c = textureGather(s, q, 0.25); }
