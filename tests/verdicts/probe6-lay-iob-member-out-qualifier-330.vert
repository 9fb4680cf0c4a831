// An output block member may repeat the `out` qualifier. GLSL 3.30 §4.3.7
// mesa: accept
#version 330
out V { out vec4 a; } vout;
void main() { vout.a = vec4(1.0); gl_Position = vec4(0.0); }
