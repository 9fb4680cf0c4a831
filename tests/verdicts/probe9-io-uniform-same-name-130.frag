// Vertex output and fragment uniform with the same name (link: uniform v not an input; Mesa?).
// mesa: accept
#version 130
uniform vec4 v;
void main() {
    gl_FragColor = v;
}
