// Varying declared in both, written by VS, never read by FS (allowed).
// mesa: accept
#version 410
in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = vec4(1.0);
}
