// An array of vec4 varyings (GLSL §4.3.6).
// mesa: accept
#version 120
varying vec4 v[2];
void main() {
    gl_FragColor = v[0] + v[1];
}
