// A declaration in a `while` condition `while (bool b = ...)` (GLSL §6.3 "Iteration": condition can be a declaration)
// mesa: accept
#version 400
out vec4 c;
void main() {
    float s = 0.0;
    while (bool b = s < 1.0) { s += 0.25; }
    c = vec4(s);
}
