// Redeclaring a while-condition variable in the loop body: the body shares the condition's scope (GLSL §6.3: while ( condition ) statement-no-new-scope)
// mesa: reject: 0:7(34): error: `b' redeclared
#version 410
out vec4 c;
void main() {
    float s = 0.0;
    while (bool b = s < 1.0) { bool b = true; s += b ? 0.5 : 0.25; }
    c = vec4(s);
}
