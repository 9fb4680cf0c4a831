// VS writes a member of an anonymous output block, FS reads a loose `in` of that name (link: interface block vs variable).
// mesa: accept
#version 150
out Data { vec4 v; };
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
