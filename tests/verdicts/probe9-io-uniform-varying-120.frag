// `uniform varying` (error).
// mesa: reject: 0:4(1): error: duplicate storage qualifier
#version 120
uniform varying vec4 v;
void main() {
    gl_FragColor = v;
}
