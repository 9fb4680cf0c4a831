// A `centroid` member of an interface block. GLSL 1.50 §4.3.7
// mesa: accept
#version 150
out V { centroid vec4 a; } vout;
void main() { vout.a = vec4(1.0); gl_Position = vec4(0.0); }
