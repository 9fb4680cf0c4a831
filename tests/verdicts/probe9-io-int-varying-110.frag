// An int `varying` in GLSL 1.10 (§4.3.6: only float types).
// mesa: reject: 0:4(1): error: varying variables must be of base type float in GLSL 1.10
#version 110
varying int v;
void main() {
    gl_FragColor = vec4(float(v));
}
