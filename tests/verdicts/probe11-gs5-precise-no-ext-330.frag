// precise is a reserved word in 3.30 without GL_ARB_gpu_shader5. GLSL 3.30 §3.6
// mesa: reject: 0:6(23): error: syntax error, unexpected BASIC_TYPE_TOK, expecting ',' or ';'
#version 330
uniform vec4 a;
out vec4 c;
void main() { precise vec4 x = a; c = x; }
