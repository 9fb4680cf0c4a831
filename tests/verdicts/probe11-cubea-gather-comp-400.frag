// textureGather with a component on samplerCubeArray. GLSL 4.00 §8.9.3
// mesa: accept
#version 400
uniform samplerCubeArray s;
in vec4 q;
out vec4 c;
void main() { c = textureGather(s, q, 3) + textureGather(s, q); }
