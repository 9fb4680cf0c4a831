// No statement after the last case label: "it is a compile-time error ... if there are no statements between the last case label and the end of the switch" (GLSL 1.30+ §6.2 "Selection")
// mesa: reject: 0:8(47): error: syntax error, unexpected '}'
#version 400
out vec4 c;
uniform int u;
void main() {
    float s = 0.0;
    switch (u) { case 0: s = 0.5; break; case 1: }
    c = vec4(s);
}
