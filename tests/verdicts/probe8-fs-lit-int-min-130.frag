// `-2147483648`: unary minus on 2147483648 gives INT_MIN (GLSL 1.30 §4.1.3)
// mesa: accept
#version 130
void main() { int k = -2147483648; gl_FragColor = vec4(k < 0 ? 0.5 : 0.25); }
