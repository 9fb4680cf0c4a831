// A vertex output and a fragment output with the same name (distinct interfaces; allowed? Mesa).
// mesa: accept
#version 330
out vec4 c;
void main() {
    c = vec4(1.0);
}
