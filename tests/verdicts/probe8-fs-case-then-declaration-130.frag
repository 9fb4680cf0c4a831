// A declaration as the first statement after a case label (GLSL §6.2 "Selection": a switch body is a statement list)
// mesa: accept
#version 130
uniform int u;
void main() {
    float s = 0.0;
    switch (u) {
    case 0:
        float t = 0.5;
        s = t;
        break;
    default:
        s = 0.25;
        break;
    }
    gl_FragColor = vec4(s);
}
