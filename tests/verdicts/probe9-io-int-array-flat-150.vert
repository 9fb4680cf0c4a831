// A flat int array varying (GLSL §4.3.4).
// mesa: accept
#version 150
flat out int v[2];
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v[0] = 1; v[1] = 2;
}
