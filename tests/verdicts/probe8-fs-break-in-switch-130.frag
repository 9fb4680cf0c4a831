// `break` inside a switch that is in no loop (GLSL 1.30 §6.2 "Selection")
// mesa: accept
#version 130
uniform int u;
void main() {
    float s = 0.0;
    switch (u) { case 0: s = 0.5; break; default: s = 0.25; break; }
    gl_FragColor = vec4(s);
}
