// An array of float varyings (GLSL §4.3.6: varyings may be arrays).
// mesa: accept
#version 110
varying float v[3];
void main() {
    gl_FragColor = vec4(v[0], v[1], v[2], 1.0);
}
