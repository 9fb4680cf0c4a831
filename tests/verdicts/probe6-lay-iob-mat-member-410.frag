// Matrix members (`mat3`, `mat2x4`) of an interface block. GLSL 4.10 §4.3.7
// mesa: accept
#version 410
in V { mat3 m; mat2x4 n; } vin;
out vec4 color;
void main() { color = vec4(vin.m[0], 1.0) + vin.n[1]; }
