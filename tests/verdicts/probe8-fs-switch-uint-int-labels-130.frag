// A switch on a uint with int case labels `case 1:` (GLSL §6.2 "Selection": label type must match the init-expression; 4.00 allows implicit int -> uint)
// mesa: reject: 0:7(20): error: type mismatch with switch init-expression and case label (int != uint)
#version 130
uniform uint u;
void main() {
    float s = 0.0;
    switch (u) { case 1: s = 0.5; break; default: s = 0.25; break; }
    gl_FragColor = vec4(s);
}
