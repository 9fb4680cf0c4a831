// An interpolation qualifier on the block itself (`flat out V { ... }`) is an error in 1.50. GLSL 1.50 §4.3.7
// mesa: reject: 0:4(10): error: syntax error, unexpected NEW_IDENTIFIER
#version 150
flat out V { vec4 a; } vout;
void main() { vout.a = vec4(1.0); gl_Position = vec4(0.0); }
