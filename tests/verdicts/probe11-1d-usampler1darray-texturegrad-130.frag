// textureGrad and textureLod on usampler1DArray. GLSL 1.30 §8.7
// mesa: accept
#version 130
uniform usampler1DArray s;
in vec2 q;
out vec4 c;
void main() { uvec4 t = textureGrad(s, q, 0.1, 0.1) + textureLod(s, q, 1.0); c = vec4(t); }
