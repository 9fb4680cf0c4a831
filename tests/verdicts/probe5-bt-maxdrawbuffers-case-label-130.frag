// gl_MaxDrawBuffers as a switch case label (a constant integral expression). GLSL 1.30 §7.4 "Built-In Constants"
// mesa: accept
#version 130
void main() {
    int x = int(gl_FragCoord.x);
    float f = 0.0;
    switch (x) {
    case gl_MaxDrawBuffers: f = 1.0; break;
    default: break;
    }
    gl_FragColor = vec4(f);
}
