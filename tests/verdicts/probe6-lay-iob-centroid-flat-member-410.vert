// A `flat centroid` member of an interface block. GLSL 4.10 §4.3.7
// mesa: accept
#version 410
out V { flat centroid vec4 a; } vout;
void main() { vout.a = vec4(1.0); gl_Position = vec4(0.0); }
