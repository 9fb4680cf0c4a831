// The vertex shader writes gl_ClipDistance without a declaration.
// mesa: accept
#version 130
void main() {
    gl_Position = vec4(0.0);
    gl_ClipDistance[1] = 0.5;
}
