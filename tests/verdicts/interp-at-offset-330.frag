// interpolateAtOffset is a GLSL 4.00 function: not declared in 3.30 without GL_ARB_gpu_shader5. GLSL 4.00 §8.13
// mesa: reject: 0:6(32): error: no function with name 'interpolateAtOffset'
#version 330
in vec2 uv;
out vec4 FragColor;
void main() { FragColor = vec4(interpolateAtOffset(uv, vec2(0.5, 0.0)), 0.0, 1.0); }
