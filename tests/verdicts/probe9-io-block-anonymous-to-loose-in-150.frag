// VS writes a member of an anonymous output block, FS reads a loose `in` of that name (link: interface block vs variable).
// mesa: accept
#version 150
in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
