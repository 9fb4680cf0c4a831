// `float f()[3]`: the array size of a return type goes after the type, not after the parameter list (GLSL 1.30 grammar: function_header)
// mesa: reject: 0:5(10): error: syntax error, unexpected '[', expecting ';' or '{'
#version 130
uniform float u;
float f()[3] { return float[3](u, u, u); }
void main() { float a[3] = f(); gl_FragColor = vec4(a[1]); }
