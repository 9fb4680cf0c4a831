// textureGather on isamplerCubeArray. GLSL 4.00 §8.9.3
// mesa: accept
#version 400
uniform isamplerCubeArray s;
in vec4 q;
out vec4 c;
void main() { c = vec4(textureGather(s, q, 1)); }
