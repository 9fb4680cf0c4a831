// An int `varying` in GLSL 1.20 (§4.3.6: varyings are float, vectors, matrices only).
// mesa: reject: 0:4(1): error: varying variables must be of base type float in GLSL 1.20
#version 120
varying int v;
void main() {
    gl_FragColor = vec4(float(v));
}
