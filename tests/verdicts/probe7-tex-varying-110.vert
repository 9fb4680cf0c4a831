// A sampler declared varying: varyings are float types only. GLSL 1.10 §4.3.6 "Varying"
// mesa: reject: 0:4(1): error: illegal type for a varying variable
#version 110
varying sampler2D v;
void main() {
    gl_Position = vec4(0.0);
}
