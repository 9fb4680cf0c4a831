// Varying declared in both, written by VS, never read by FS (allowed).
// mesa: accept
#version 410
out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
