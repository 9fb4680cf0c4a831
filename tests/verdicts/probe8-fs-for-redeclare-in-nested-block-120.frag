// Redeclaring the for-init variable in a block nested in the loop body: a new scope (GLSL §6.3 "Iteration")
// mesa: accept
#version 120
void main() {
    float s = 0.0;
    for (int i = 0; i < 2; i++) { { int i = 5; s += float(i) * 0.1; } }
    gl_FragColor = vec4(s);
}
