// A statement before the first case label: "No statements are allowed in a switch statement before the first case statement" (GLSL §6.2 "Selection")
// mesa: reject: 0:8(15): error: syntax error, unexpected IDENTIFIER, expecting CASE or DEFAULT or '}'
#version 400
out vec4 c;
uniform int u;
void main() {
    float s = 0.0;
    switch (u) { s = 0.25; case 0: s += 0.5; break; default: s += 0.25; break; }
    c = vec4(s);
}
