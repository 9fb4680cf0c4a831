// interpolateAtOffset with GL_ARB_gpu_shader5 under GLSL 1.50. GL_ARB_gpu_shader5
// mesa: accept
#version 150
#extension GL_ARB_gpu_shader5 : require
in vec2 uv;
out vec4 FragColor;
void main() { FragColor = vec4(interpolateAtOffset(uv, vec2(0.5, 0.0)), 0.0, 1.0); }
