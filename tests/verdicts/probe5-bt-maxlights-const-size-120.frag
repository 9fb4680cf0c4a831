// const int m = gl_MaxLights + 1 as an array size. GLSL 1.20 §7.4 "Built-In Constants"
// mesa: accept
#version 120
void main() {
    const int m = gl_MaxLights + 1;
    float a[m];
    a[m - 1] = 1.0;
    gl_FragColor = vec4(a[m - 1]);
}
