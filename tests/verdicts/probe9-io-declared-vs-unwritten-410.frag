// Vertex output declared, never written; fragment shader reads it (allowed, undefined value).
// mesa: accept
#version 410
in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
