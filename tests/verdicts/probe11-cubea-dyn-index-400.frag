// an array of samplerCubeArray indexed by a uniform. GLSL 4.00 §4.1.7
// mesa: accept
#version 400
uniform samplerCubeArray s[2];
uniform samplerCubeArrayShadow t[2];
uniform int i;
in vec4 q;
out vec4 c;
void main() { c = texture(s[i], q) + vec4(texture(t[1 - i], q, 0.5)); }
