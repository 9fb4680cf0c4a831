// A case that falls through into default (GLSL §6.2 "Selection": without a break, control flows into the next label)
// mesa: accept
#version 330
out vec4 c;
uniform int u;
void main() {
    float s = 0.0;
    switch (u) { case 0: s += 0.25; default: s += 0.25; }
    c = vec4(s);
}
