// Using a for-init variable after the loop: its scope ends with the loop (GLSL §6.3 "Iteration")
// mesa: reject: 0:4(103): error: `i' undeclared
#version 110
void main() { float s = 0.0; for (int i = 0; i < 2; i++) { s += 0.25; } gl_FragColor = vec4(s + float(i)); }
