// A switch statement in 1.20: switch and case are reserved keywords until 1.30 (GLSL 1.20 §3.6 "Keywords")
// mesa: reject: 0:7(2): error: illegal use of reserved word `switch'
#version 120
uniform int u;
void main() {
    float s = 0.0;
    switch (u) { case 0: s = 0.5; break; default: s = 0.25; break; }
    gl_FragColor = vec4(s);
}
