// gl_ClipDistance read without a declaration in GLSL 1.50 core.
// mesa: accept
#version 150
out vec4 c;
void main() {
    c = vec4(gl_ClipDistance[0] + gl_ClipDistance[3], 0.0, 0.0, 1.0);
}
