// An array of mat2 varyings (GLSL §4.3.6).
// mesa: accept
#version 150
out mat2 v[2];
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v[0] = mat2(1.0); v[1] = mat2(0.5);
}
