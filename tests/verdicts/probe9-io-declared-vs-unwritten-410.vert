// Vertex output declared, never written; fragment shader reads it (allowed, undefined value).
// mesa: accept
#version 410
out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
