// A vertex output and a fragment output with the same name (distinct interfaces; allowed? Mesa).
// mesa: accept
#version 330
out vec4 c;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    c = vec4(1.0);
}
