// A do-while loop (GLSL §6.3 "Iteration")
// mesa: accept
#version 110
void main() { float s = 0.0; do { s += 0.25; } while (s < 0.5); gl_FragColor = vec4(s); }
