// cube-array lookups in a vertex shader. GLSL 4.00 §8.9
// mesa: accept
#version 400
uniform samplerCubeArray s;
uniform samplerCubeArrayShadow t;
in vec4 a;
out vec4 v;
void main() { v = textureLod(s, a, 2.0) + vec4(texture(t, a, 0.5)) + textureGrad(s, a, vec3(0.0), vec3(0.0)); gl_Position = a; }
