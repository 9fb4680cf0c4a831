// VS writes a member of an output block, FS reads a loose `in` of the member's name (GLSL 1.50 §4.3.7: blocks match blocks by block name; link error).
// mesa: accept
#version 150
in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
