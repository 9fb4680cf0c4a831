// Vertex output and fragment uniform with the same name (link: uniform v not an input; Mesa?).
// mesa: accept
#version 330
out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
