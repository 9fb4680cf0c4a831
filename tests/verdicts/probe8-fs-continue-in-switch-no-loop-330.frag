// `continue` inside a switch that is in no loop: continue only belongs to loops (GLSL §6.4 "Jumps")
// mesa: reject: 0:8(32): error: continue may only appear in a loop
#version 330
out vec4 c;
uniform int u;
void main() {
    float s = 0.0;
    switch (u) { case 0: s = 0.5; continue; default: s = 0.25; }
    c = vec4(s);
}
