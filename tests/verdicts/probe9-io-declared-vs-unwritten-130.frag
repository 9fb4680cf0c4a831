// Vertex output declared, never written; fragment shader reads it (allowed, undefined value).
// mesa: accept
#version 130
in vec4 v;
void main() {
    gl_FragColor = v;
}
