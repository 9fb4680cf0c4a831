// `break` inside a do-while loop (GLSL 1.40 §6.4 "Jumps")
// mesa: accept
#version 140
out vec4 c;
uniform float u;
void main() { float s = 0.0; do { s += 0.25; if (s > u) break; } while (s < 1.0); c = vec4(s); }
