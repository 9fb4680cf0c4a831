// textureGrad on samplerCubeArray. GLSL 4.00 §8.9
// mesa: accept
#version 400
uniform samplerCubeArray s;
in vec4 q;
out vec4 c;
void main() { c = textureGrad(s, q, dFdx(q.xyz), dFdy(q.xyz)); }
