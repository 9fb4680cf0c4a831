// An array of vec4 varyings (GLSL §4.3.6).
// mesa: accept
#version 120
varying vec4 v[2];
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v[0] = vec4(1.0); v[1] = vec4(0.5);
}
