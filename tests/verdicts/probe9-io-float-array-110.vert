// An array of float varyings (GLSL §4.3.6: varyings may be arrays).
// mesa: accept
#version 110
varying float v[3];
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v[0] = 1.0; v[1] = 0.5; v[2] = 0.25;
}
