// Vertex output and fragment uniform with the same name (link: uniform v not an input; Mesa?).
// mesa: accept
#version 330
uniform vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
