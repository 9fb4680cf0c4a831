// GL_ARB_gpu_shader5 does not make textureOffset's offset non-constant. ARB_gpu_shader5
// mesa: reject: 0:9(39): error: parameter `in offset' must be a constant expression
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform sampler2D s;
uniform ivec2 o;
in vec2 q;
out vec4 c;
void main() { c = textureOffset(s, q, o); }
