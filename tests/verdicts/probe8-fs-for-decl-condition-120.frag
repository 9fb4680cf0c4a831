// A declaration in a `for` condition `for (...; bool b = i < 3; ...)` (GLSL §6.3 "Iteration")
// mesa: accept
#version 120
void main() {
    float s = 0.0;
    for (int i = 0; bool b = i < 3; i++) { s += 0.25; }
    gl_FragColor = vec4(s);
}
