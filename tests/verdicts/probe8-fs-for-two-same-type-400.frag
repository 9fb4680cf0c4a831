// A for-init that declares two ints `int i = 0, j = 3` (GLSL §6.3 "Iteration")
// mesa: accept
#version 400
out vec4 c;
void main() {
    float s = 0.0;
    for (int i = 0, j = 3; i < j; i++) { s += 0.25; }
    c = vec4(s);
}
