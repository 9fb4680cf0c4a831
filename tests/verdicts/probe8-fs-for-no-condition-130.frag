// `for (;;)` with a break: the condition is optional (GLSL §6.3 "Iteration")
// mesa: accept
#version 130
void main() { float s = 0.0; for (;;) { s += 0.25; if (s > 0.5) break; } gl_FragColor = vec4(s); }
