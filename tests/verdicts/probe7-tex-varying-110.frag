// A sampler declared varying: varyings are float types only. GLSL 1.10 §4.3.6 "Varying"
// mesa: reject: 0:4(1): error: illegal type for a varying variable
#version 110
void main() {
    gl_FragColor = vec4(1.0);
}
