// A float declaration as a `while` condition: the condition must be bool (GLSL §6.3 "Iteration")
// mesa: reject: 0:6(9): error: loop condition must be scalar boolean
#version 120
void main() {
    float s = 0.0;
    while (float f = 1.0 - s) { s += 0.25; }
    gl_FragColor = vec4(s);
}
