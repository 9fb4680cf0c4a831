// Matrix members (`mat3`, `mat2x4`) of an interface block. GLSL 4.10 §4.3.7
// mesa: accept
#version 410
out V { mat3 m; mat2x4 n; } vout;
void main() { vout.m = mat3(1.0); vout.n = mat2x4(1.0); gl_Position = vec4(0.0); }
