// gl_FragDepth passed to an `inout float` parameter. GLSL 4.10 §7.1 "Built-In Language Variables"
// mesa: accept
#version 410
out vec4 c;
void h(inout float x) { x *= 2.0; }
void main() {
    gl_FragDepth = 0.25;
    h(gl_FragDepth);
    c = vec4(1.0);
}
