// A switch on a uint with int case labels `case 1:` (GLSL §6.2 "Selection": label type must match the init-expression; 4.00 allows implicit int -> uint)
// mesa: accept
#version 400
out vec4 c;
uniform uint u;
void main() {
    float s = 0.0;
    switch (u) { case 1: s = 0.5; break; default: s = 0.25; break; }
    c = vec4(s);
}
