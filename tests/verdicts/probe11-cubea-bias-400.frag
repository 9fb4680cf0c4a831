// texture on samplerCubeArray with a bias. GLSL 4.00 §8.9
// mesa: accept
#version 400
uniform samplerCubeArray s;
in vec4 q;
out vec4 c;
void main() { c = texture(s, q, -1.0); }
