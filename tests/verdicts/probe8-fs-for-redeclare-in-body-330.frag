// Redeclaring the for-init variable at the top of the loop body: the body shares the loop's scope (GLSL §6.3: for ( init; cond; expr ) statement-no-new-scope)
// mesa: reject: 0:7(36): error: `i' redeclared
#version 330
out vec4 c;
void main() {
    float s = 0.0;
    for (int i = 0; i < 2; i++) { int i = 5; s += float(i) * 0.1; }
    c = vec4(s);
}
