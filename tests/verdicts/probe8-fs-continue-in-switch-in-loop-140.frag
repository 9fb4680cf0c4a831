// `continue` inside a switch inside a loop continues the loop (GLSL §6.4 "Jumps")
// mesa: accept
#version 140
out vec4 c;
uniform int u;
void main() {
    float s = 0.0;
    for (int i = 0; i < 3; i++) {
        switch (u + i) { case 0: continue; default: s += 0.25; }
    }
    c = vec4(s);
}
