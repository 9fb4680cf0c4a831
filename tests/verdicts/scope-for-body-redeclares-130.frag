// A for loop's compound body starts no new scope: redeclaring the loop variable in it is an error. GLSL 1.30 §6.3 "Iteration"
// mesa: reject: 0:6(36): error: `i' redeclared
#version 130
out vec4 colour;
void main() {
    for (int i = 0; i < 2; i++) { int i = 3; }
    colour = vec4(0.0);
}
